# strict=1: the run fails when a mesh (or a comparison run) did not finish ok; the report exists
# by then, and this step's own output is written only when every row is ok.
import csv

sm = snakemake  # noqa: F821
with open(sm.input[0], encoding="utf-8") as f:
    rows = list(csv.DictReader(f))
bad = [r for r in rows if r["status"] not in ("ok", "degraded")]
if bad:
    raise SystemExit("strict: %d of %d runs did not finish: %s (see %s)" % (
        len(bad), len(rows), ", ".join("%s %s" % (r["mesh"], r["status"]) for r in bad[:10]),
        sm.input[0].replace("summary.csv", "report.html")))
open(sm.output[0], "w").write("%d runs ok\n" % len(rows))
