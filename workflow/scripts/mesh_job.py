# The job of one mesh: Makefile.pipeline for that mesh, then a record of how make ended. A mesh
# that fails (exit status of make non-zero) is a result, not a job failure: the summary reads its
# stage and message from the Makefile's files.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from job_common import run_command, write_record  # noqa: E402

sm = snakemake  # noqa: F821 (set by Snakemake's script directive)
env = dict(os.environ, OMP_NUM_THREADS=str(sm.threads))
rc, seconds = run_command(list(sm.params.make), env=env)
write_record(sm.output[0], {
    "mesh": sm.input[0], "make_exit": rc, "status": "ok" if rc == 0 else "failed", "seconds": round(seconds, 3),
    "faces": sm.params.faces, "threads": sm.threads,
    "mem_mb": getattr(sm.resources, "mem_mb", None), "runtime_min": getattr(sm.resources, "runtime", None),
})
