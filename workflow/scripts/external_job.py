# The job of one mesh through one comparison remesher (scripts/run-external); like mesh_job.py, a
# failed run is recorded (by run-external) and only a killed job fails.
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from job_common import run_command, write_record  # noqa: E402

sm = snakemake  # noqa: F821
os.makedirs(os.path.dirname(sm.output[0]), exist_ok=True)
rc, seconds = run_command(list(sm.params.command))
write_record(sm.output[0], {"mesh": sm.input.mesh, "exit": rc, "seconds": round(seconds, 3), "faces": sm.params.faces})
