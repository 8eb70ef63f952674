#!/usr/bin/env python3
"""The Snakemake workflow (workflow/Snakefile) run locally with --cores 2 on a list of meshes with
per-mesh settings and two comparison remeshers (one that works, one that fails): every mesh and
method gets its row in the summary with the stage and message of a failure, the per-mesh settings
and the per-stage limits reach the Makefile, the resources come from the face count, a second run
does nothing, and strict=1 fails the run while still writing the report.

usage: tests/batch/workflow_test.py --bin BUILD/bin"""
import argparse
import os
import shutil
import sys

import batch_support as t


def snakemake(work, listing, out, bin_dir, *extra):
    smooth = "%s/lq-smooth -q --iterations 3 {in} -o {out}" % bin_dir
    return t.run(["snakemake", "-s", os.path.join(t.TOP, "workflow", "Snakefile"), "--cores", "2", "--directory", work,
                  "--config", "list=" + listing, "out=" + out, "bin=" + bin_dir, "thumbnails=0", "TIMEOUT=900",
                  "external={smooth: '%s', broken: 'echo remesher gave up >&2; exit 3'}" % smooth,
                  "resources={mem_mb: {base: 100, per_kface: 10}, runtime: {base: 2, per_kface: 1}}"] + list(extra))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    a = p.parse_args()
    if not shutil.which("snakemake"):
        t.fail("snakemake not installed (Debian package snakemake: scripts/install-deps)")
    work = t.temp_dir("workflow")
    meshes = t.corpus(os.path.join(work, "meshes"))
    listing = os.path.join(work, "corpus.txt")
    with open(listing, "w") as f:
        f.write("# a mesh, then its own settings\nmeshes/bumpy.off S=10%\nmeshes/cube.obj S=20% SIGMA=0\n"
                "meshes/broken.obj\n")
    out = os.path.join(work, "out")
    r = snakemake(work, listing, out, a.bin)
    if not t.check(r.returncode == 0, "the workflow finishes although meshes fail (exit %d)" % r.returncode):
        t.fail(r.stderr[-3000:])
    rows = {(x["mesh"], x["method"]): x for x in t.read_csv(os.path.join(out, "summary.csv"))}
    t.check(len(rows) == 9, "3 meshes x (ours, smooth, broken) rows: %s" % sorted(rows))
    for mesh in ("bumpy.off", "cube.obj"):
        ours = rows.get((mesh, "ours"), {})
        t.check(ours.get("status") in ("ok", "degraded"), "%s ours finished: %s" % (mesh, ours.get("status")))
        t.check(int(ours.get("quads") or 0) > 0, "%s has quads: %s" % (mesh, ours.get("quads")))
        sm = rows.get((mesh, "smooth"), {})
        t.check(sm.get("status") == "ok" and sm.get("faces_out") not in ("", None),
                "%s through the smoothing template is scored: %s" % (mesh, sm))
        br = rows.get((mesh, "broken"), {})
        t.check(br.get("status") == "failed: broken" and "remesher gave up" in br.get("error", ""),
                "%s through the failing template: %s" % (mesh, br))
    bad = rows.get(("broken.obj", "ours"), {})
    t.check(bad.get("status") == "failed: normals" and "refers to vertex 9" in bad.get("error", ""),
            "broken.obj fails at normals with lq-normals' message: %s" % bad)
    t.check("no target edge length" in rows.get(("broken.obj", "smooth"), {}).get("error", ""),
            "a comparison of a mesh we could not read says why")
    t.check(os.path.exists(os.path.join(out, "report.html")), "the report is written")

    # Per-mesh settings and the limits reach Makefile.pipeline.
    for name, fraction, sigma in (("bumpy", 0.10, None), ("cube", 0.20, 0.0)):
        n = t.load_json(os.path.join(out, name + ".normals.json"))
        s, diag = n["parameters"]["target_edge_length"], n["stats"]["bbox_diagonal"]
        t.check(abs(s - fraction * diag) < 1e-9 * diag, "%s: s = %g of the diagonal (got %g / %g)" % (name, fraction, s, diag))
        if sigma is not None:
            t.check(n["parameters"]["sigma"] == sigma, "%s: SIGMA=0 from its list line: %s" % (name, n["parameters"]["sigma"]))
        rec = t.load_json(os.path.join(out, ".%s.field.run.json" % name))
        t.check(rec.get("timeout_s") == 900, "%s: TIMEOUT=900 applies to its stages: %s" % (name, rec))
    # Resources from the face count: 100 + 10 per 1000 faces MB, 2 + 1 per 1000 faces minutes.
    for name, faces in (("bumpy", 2496), ("cube", 12)):
        job = t.load_json(os.path.join(out, ".%s.job.json" % name))
        t.check(job.get("faces") == faces, "%s: %d faces counted: %s" % (name, faces, job))
        t.check(job.get("mem_mb") == int(100 + 10 * faces / 1000), "%s: mem_mb from the faces: %s" % (name, job))
        t.check(job.get("runtime_min") == max(1, int(2 + faces / 1000 + 0.999)), "%s: runtime from the faces: %s" % (name, job))

    r = snakemake(work, listing, out, a.bin)
    t.check(r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, "a second run does nothing")
    os.remove(os.path.join(out, "report.html"))
    r = snakemake(work, listing, out, a.bin, "strict=1")
    t.check(r.returncode != 0, "strict=1 fails the run when a mesh failed (exit %d)" % r.returncode)
    t.check("broken.obj failed: normals" in r.stderr, "strict=1 names the failed mesh")
    t.check(os.path.exists(os.path.join(out, "report.html")), "strict=1 still writes the report")
    t.check(not os.path.exists(os.path.join(out, ".strict.ok")), "strict=1 leaves no ok marker")
    return t.finish("workflow_test")


if __name__ == "__main__":
    sys.exit(main())
