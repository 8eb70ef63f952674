#!/usr/bin/env python3
"""The HTML batch report of `make -f Makefile.pipeline batch`, opened in headless Chromium: the page
loads and reports ready, shows one row per mesh (the failed one in red with the tool's message),
every finished mesh has its thumbnail inlined and loaded, and a column sorts.

usage: tests/batch/report_test.py --bin BUILD/bin"""
import argparse
import os
import re
import sys

import batch_support as t


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bin", required=True)
    a = p.parse_args()
    work = t.temp_dir("report")
    meshes = t.corpus(os.path.join(work, "meshes"))
    out = os.path.join(work, "out")
    r = t.run(["make", "--no-print-directory", "-f", os.path.join(t.TOP, "Makefile.pipeline"), "-j2", "batch",
               "DIR=" + os.path.dirname(meshes[0]), "OUT=" + out, "S=10%", "BIN=" + a.bin])
    t.check(r.returncode != 0, "a failed mesh fails the batch (exit %d)" % r.returncode)
    page = os.path.join(out, "report.html")
    if not os.path.exists(page):
        t.fail("no %s\n%s\n%s" % (page, r.stdout, r.stderr))
    text = open(page, encoding="utf-8").read()
    t.check(not re.search(r'(src|href)="(?!data:)', text), "the page is self-contained (no src/href but data: URIs)")

    dom = t.chromium_dom(page)
    state = t.page_state(dom)
    t.check(state is not None and state.get("ready"), "the page reports ready: %s" % state)
    state = state or {}
    t.check(state.get("rows") == 3, "3 rows, one per mesh: %s" % state)
    t.check(state.get("failed") == 1, "1 failed row: %s" % state)
    t.check(state.get("thumbnails") == 2 and state.get("thumbnails_loaded") == 2,
            "the 2 finished meshes have a loaded thumbnail: %s" % state)
    rows = {m: (status, cls, row) for m, _, status, cls, row in t.page_rows(dom)}
    t.check(sorted(rows) == ["broken.obj", "bumpy.off", "cube.obj"], "a row per mesh: %s" % sorted(rows))
    for name in ("bumpy", "cube"):
        status, cls, row = rows.get(name + ".off" if name == "bumpy" else name + ".obj", ("", "", ""))
        t.check(status in ("ok", "degraded") and "failed" not in cls, "%s finished: %s" % (name, status))
        t.check('<img class="thumb"' in row, "%s's row shows its thumbnail" % name)
        png = os.path.join(out, name + ".thumb.png")
        t.check(os.path.exists(png) and open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "%s is a PNG" % png)
    status, cls, row = rows.get("broken.obj", ("", "", ""))
    t.check(status == "failed: normals" and "failed" in cls.split(), "broken.obj failed at normals, in red: %s %s"
            % (status, cls))
    t.check("refers to vertex 9" in row, "broken.obj's row carries lq-normals' message")
    t.check("0 → 0" in rows.get("cube.obj", ("", "", ""))[2], "the cube's genus in → out is 0 → 0")

    # Sorting: by quads ascending (empty cells last), then descending.
    order = [m for m, *_ in t.page_rows(t.chromium_dom(page, "?sort=quads"))]
    counts = {}
    for m, (_, _, row) in rows.items():
        q = re.search(r'data-key="quads" data-v="(\d+)"', row)
        counts[m] = int(q.group(1)) if q else None
    want = sorted([m for m in counts if counts[m] is not None], key=lambda m: counts[m]) + ["broken.obj"]
    t.check(order == want, "?sort=quads orders the rows by quads (empty last): %s, want %s (%s)" % (order, want, counts))
    order = [m for m, *_ in t.page_rows(t.chromium_dom(page, "?sort=quads-desc"))]
    t.check(order[:2] == want[:2][::-1], "?sort=quads-desc reverses them: %s" % order)
    return t.finish("report_test")


if __name__ == "__main__":
    sys.exit(main())
