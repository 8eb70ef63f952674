#!/usr/bin/env python3
"""The workflow through a real scheduler: scripts/slurm-local starts a one-node SLURM cluster
(munge, slurmctld, slurmd) in a temporary folder, Snakemake runs the corpus with the profile
workflow/profiles/slurm (every mesh a SLURM job), one job is cancelled by the scheduler while it
runs and is retried with more resources, the outputs and the summary are checked, and the
daemons are shut down. When the daemons cannot start here, the test fails with their reason.

usage: tests/batch/cluster_test.py --bin BUILD/bin"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import time

import batch_support as t


def alive(pidfile):
    try:
        os.kill(int(open(pidfile).read().strip()), 0)
        return True
    except (OSError, ValueError):
        return False


def cancel_when_running(env, mark, name, limit=300):
    """Wait until the hanging first attempt of NAME's job has started, then scancel it -> job id."""
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline:
        if os.path.exists(mark):
            q = subprocess.run(["squeue", "-h", "-o", "%i %j"], env=env, capture_output=True, text=True).stdout
            ids = [line.split()[0] for line in q.splitlines() if line.split()[1:] == ["lq-mesh-" + name]]
            if ids:
                subprocess.run(["scancel", ids[0]], env=env, check=True)
                return ids[0]
        time.sleep(1)
    return None


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    a = p.parse_args()
    if not shutil.which("snakemake"):
        t.fail("snakemake not installed (Debian package snakemake: scripts/install-deps)")
    work = t.temp_dir("cluster")
    cluster = os.path.join(work, "cluster")
    meshes = t.corpus(os.path.join(work, "meshes"))
    # bumpy's lq-field hangs on its first call (the job the scheduler will cancel), then is real.
    mark = os.path.join(work, "first-field-call")
    hang = os.path.join(work, "field-hangs-once")
    with open(hang, "w") as f:
        f.write("#!/bin/sh\nif [ ! -e %s ]; then touch %s; exec sleep 600; fi\nexec %s/lq-field \"$@\"\n" % (mark, mark, a.bin))
    os.chmod(hang, 0o755)
    listing = os.path.join(work, "corpus.txt")
    with open(listing, "w") as f:
        f.write("meshes/bumpy.off S=10%% FIELD_TOOL=%s\nmeshes/cube.obj S=20%%\nmeshes/broken.obj\n" % hang)
    out = os.path.join(work, "out")

    tool = os.path.join(t.TOP, "scripts", "slurm-local")
    r = t.run([tool, "start", cluster], timeout=180)
    if r.returncode != 0:
        t.run([tool, "stop", cluster])
        t.fail("the SLURM daemons did not start: %s" % r.stderr.strip())
    env = dict(os.environ, SLURM_CONF=os.path.join(cluster, "slurm.conf"))
    try:
        began = time.monotonic()
        cmd = ["snakemake", "-s", os.path.join(t.TOP, "workflow", "Snakefile"),
               "--profile", os.path.join(t.TOP, "workflow", "profiles", "slurm"), "--directory", work,
               "--config", "list=" + listing, "out=" + out, "bin=" + a.bin, "thumbnails=0",
               "resources={mem_mb: {base: 200, per_kface: 10}}"]
        sys.stderr.write("+ %s\n" % " ".join(cmd))
        log = open(os.path.join(work, "snakemake.log"), "w+")
        proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)
        cancelled = cancel_when_running(env, mark, "bumpy")
        t.check(cancelled is not None, "bumpy's first job started and was cancelled")
        rc = proc.wait(timeout=1500)
        seconds = time.monotonic() - began
        log.seek(0)
        text = log.read()
        if not t.check(rc == 0, "snakemake through SLURM finished (exit %d)" % rc):
            sys.stderr.write(text[-4000:])
        sys.stderr.write("cluster_test: the workflow took %.1f s through SLURM\n" % seconds)
        t.check("with external jobid" in text, "the jobs were submitted to SLURM")
        rows = {x["mesh"]: x for x in t.read_csv(os.path.join(out, "summary.csv"))} \
            if os.path.exists(os.path.join(out, "summary.csv")) else {}
        t.check(sorted(rows) == ["broken.obj", "bumpy.off", "cube.obj"], "a summary row per mesh: %s" % sorted(rows))
        for mesh in ("bumpy.off", "cube.obj"):
            t.check(rows.get(mesh, {}).get("status") in ("ok", "degraded"), "%s finished: %s" % (mesh, rows.get(mesh)))
        t.check(rows.get("broken.obj", {}).get("status") == "failed: normals", "broken.obj failed at normals")
        t.check(os.path.exists(os.path.join(out, "report.html")), "the report is written")
        # The retry: bumpy's job ran twice (the cancelled attempt and the one that finished),
        # the second with twice the memory; every job left its SLURM log.
        job = t.load_json(os.path.join(out, ".bumpy.job.json")) if os.path.exists(os.path.join(out, ".bumpy.job.json")) else {}
        t.check(job.get("mem_mb") == int(2 * (200 + 10 * 2496 / 1000)), "the retry asked for twice the memory: %s" % job)
        logs = glob.glob(os.path.join(work, ".snakemake", "slurm-logs", "*.log"))
        t.check(len(logs) == 4, "4 SLURM jobs (3 meshes, 1 retry): %d logs" % len(logs))
        ctld = open(os.path.join(cluster, "log", "slurmctld.log")).read()
        t.check(("JobId=%s" % cancelled) in ctld, "slurmctld saw the cancelled job %s" % cancelled)
    finally:
        r = t.run([tool, "stop", cluster])
    t.check(r.returncode == 0, "slurm-local stop: %s" % r.stderr)
    for pidfile in ("slurmctld.pid", "slurmd.pid", "munge/munged.pid"):
        t.check(not alive(os.path.join(cluster, pidfile)), "%s is stopped" % pidfile)
    return t.finish("cluster_test")


if __name__ == "__main__":
    sys.exit(main())
