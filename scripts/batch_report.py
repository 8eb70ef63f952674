"""The HTML report of a batch: one self-contained page (no network, thumbnails inlined as data
URIs) with a sortable table of every mesh and method, failed runs in red with their message.

Used by scripts/batch-summary --html (the summary step of Makefile.pipeline's batch and of the
Snakemake workflow). page(rows) takes batch-summary's row dictionaries.

The page reports its own state for tests and tools, like lq-view: an element
<pre id="lq-state"> holding JSON {"ready", "rows", "thumbnails", "thumbnails_loaded",
"failed"} once every thumbnail has loaded or failed.
"""
import base64
import html
import json
import os
import re
import time

# (key, heading, kind): kind "num" sorts numerically, "text" alphabetically.
COLUMNS = [
    ("thumbnail", "quad mesh", None),
    ("mesh", "mesh", "text"),
    ("method", "method", "text"),
    ("status", "status", "text"),
    ("faces_in", "faces in", "num"),
    ("quads", "quads", "num"),
    ("quad_fraction", "quad fraction", "num"),
    ("irregular", "irregular vertices", "num"),
    ("genus", "genus in → out", "num"),
    ("hausdorff", "Hausdorff / diagonal", "num"),
    ("time", "time (s)", "num"),
    ("peak_mb", "peak memory (MB)", "num"),
    ("error", "message", "text"),
]

STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }
h1 { font-size: 1.4em; margin: 0 0 .2em; }
.meta { color: #666; margin-bottom: 1em; }
table { border-collapse: collapse; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; vertical-align: middle; }
td.text, th.text { text-align: left; }
th { background: #eee; position: sticky; top: 0; cursor: pointer; user-select: none; white-space: nowrap; }
th.sorted-asc::after { content: " ▲"; } th.sorted-desc::after { content: " ▼"; }
tr.failed td { background: #fdd; color: #900; }
tr.degraded td { background: #ffe9c7; }
tr.first-of-mesh td { border-top: 2px solid #888; }
td.thumb { padding: 1px; width: 150px; text-align: center; }
td.thumb img { width: 150px; height: 112px; object-fit: contain; display: block; }
td.error { max-width: 36em; text-align: left; font-size: 12px; }
.summary td, .summary th { cursor: default; }
"""

# Sorting keeps it dependency-free: a click sorts by that column (again: reversed), numbers by
# their data-v value, empty cells last; the state element is filled when the thumbnails are done.
SCRIPT = """
(function () {
  const table = document.getElementById('batch');
  const body = table.tBodies[0];
  table.querySelectorAll('th[data-kind]').forEach(function (th, _) {
    th.addEventListener('click', function () {
      const col = Array.prototype.indexOf.call(th.parentNode.children, th);
      const kind = th.dataset.kind;
      const desc = th.classList.contains('sorted-asc');
      table.querySelectorAll('th').forEach(function (h) { h.classList.remove('sorted-asc', 'sorted-desc'); });
      th.classList.add(desc ? 'sorted-desc' : 'sorted-asc');
      const rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        const x = a.cells[col].dataset.v, y = b.cells[col].dataset.v;
        if (x === '' || x === undefined) return (y === '' || y === undefined) ? 0 : 1;
        if (y === '' || y === undefined) return -1;
        const c = kind === 'num' ? parseFloat(x) - parseFloat(y) : x.localeCompare(y);
        return desc ? -c : c;
      });
      rows.forEach(function (r) { r.classList.remove('first-of-mesh'); body.appendChild(r); });
    });
  });
  // ?sort=KEY (or KEY-desc): sorted by that column on load, e.g. for a saved view.
  const want = new URLSearchParams(location.search).get('sort');
  if (want) {
    const key = want.replace(/-desc$/, '');
    const th = table.querySelector('th[data-key="' + key + '"]');
    if (th) { th.click(); if (want.endsWith('-desc')) th.click(); }
  }
  const imgs = Array.prototype.slice.call(document.querySelectorAll('img.thumb'));
  function report() {
    const loaded = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
    const done = imgs.every(function (i) { return i.complete; });
    const state = {ready: done, rows: body.rows.length, thumbnails: imgs.length, thumbnails_loaded: loaded,
                   failed: body.querySelectorAll('tr.failed').length};
    document.getElementById('lq-state').textContent = JSON.stringify(state);
    if (!done) setTimeout(report, 50);
  }
  report();
})();
"""


def _fmt(x):
    if x is None or x == "":
        return ""
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, float):
        return "%.4g" % x
    return str(x)


def _thumbnail(path):
    """An <img> with the PNG inlined, or '' when there is none."""
    try:
        with open(path, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
    except OSError:
        return ""
    return '<img class="thumb" alt="%s" src="data:image/png;base64,%s">' % (html.escape(os.path.basename(path)), data)


def _failed(status):
    return not (status == "ok" or status == "degraded")


def _cells(row):
    """(key, text, sort value, css class) of each column of one row."""
    genus_in, genus_out = row.get("genus_in"), row.get("genus_out")
    genus = "" if genus_in is None and genus_out is None else "%s → %s" % (_fmt(genus_in), _fmt(genus_out))
    time_s = row.get("wall_s") if row.get("wall_s") is not None else row.get("seconds")
    values = dict(row, genus=genus, time=time_s)
    out = []
    for key, _, kind in COLUMNS:
        if key == "thumbnail":
            out.append((key, _thumbnail(row.get("thumbnail", "")), None, "thumb"))
            continue
        v = values.get(key)
        if key == "genus":
            sort = "" if genus_out is None else str(genus_out)
            out.append((key, html.escape(genus), sort, "num"))
            continue
        text = html.escape(_fmt(v))
        numeric = isinstance(v, (int, float)) and not isinstance(v, bool)
        sort = _fmt(v) if kind == "text" else repr(v) if numeric else ""
        out.append((key, text, sort, "error" if key == "error" else kind))
    return out


def _method_summary(rows):
    """One line per method: meshes finished (ok or degraded) / failed, median Hausdorff, total time."""
    lines = []
    for method in dict.fromkeys(r["method"] for r in rows):
        rs = [r for r in rows if r["method"] == method]
        ok = [r for r in rs if not _failed(r["status"])]
        hd = sorted(r["hausdorff"] for r in ok if isinstance(r.get("hausdorff"), (int, float)))
        t = [r.get("wall_s") if r.get("wall_s") is not None else r.get("seconds") for r in rs]
        t = [x for x in t if isinstance(x, (int, float))]
        lines.append("<tr><td class=text>%s</td><td>%d</td><td>%d</td><td>%s</td><td>%s</td></tr>" % (
            html.escape(method), len(ok), len(rs) - len(ok),
            _fmt(hd[len(hd) // 2]) if hd else "", _fmt(round(sum(t), 1)) if t else ""))
    return ("<table class=summary><thead><tr><th class=text>method</th><th>finished</th><th>failed</th>"
            "<th>median Hausdorff</th><th>total time (s)</th></tr></thead><tbody>%s</tbody></table>" % "".join(lines))


def page(rows, title="batch"):
    """The whole HTML page of the batch as a string."""
    head = "".join('<th class="%s" data-key="%s"%s>%s</th>' % (kind or "", key, ' data-kind="%s"' % kind if kind else "",
                                                               html.escape(h))
                   for key, h, kind in COLUMNS)
    body = []
    prev_mesh = None
    for row in rows:
        cls = ["failed" if _failed(row["status"]) else "degraded" if row["status"] == "degraded" else "ok"]
        if row["mesh"] != prev_mesh and prev_mesh is not None:
            cls.append("first-of-mesh")
        prev_mesh = row["mesh"]
        tds = "".join('<td class="%s" data-key="%s"%s>%s</td>' % (c, k, "" if v is None else ' data-v="%s"' % html.escape(v), t)
                      for k, t, v, c in _cells(row))
        body.append('<tr class="%s" data-mesh="%s" data-method="%s" data-status="%s">%s</tr>' % (
            " ".join(cls), html.escape(row["mesh"]), html.escape(row["method"]), html.escape(row["status"]), tds))
    n_meshes = len(dict.fromkeys(r["mesh"] for r in rows))
    return """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>lodquad batch: %(title)s</title>
<style>%(style)s</style></head>
<body>
<h1>lodquad batch: %(title)s</h1>
<div class="meta">%(n)d meshes, %(rows)d runs; written %(when)s. Click a heading to sort.
Hausdorff: symmetric, as a fraction of the input's bounding-box diagonal; time: wall seconds of all
stages; peak memory: the largest resident set of a stage.</div>
%(summary)s
<p></p>
<table id="batch"><thead><tr>%(head)s</tr></thead><tbody>
%(body)s
</tbody></table>
<pre id="lq-state" hidden>{"ready": false}</pre>
<script>%(script)s</script>
</body></html>
""" % {"title": html.escape(title), "style": STYLE, "n": n_meshes, "rows": len(rows),
       "when": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "summary": _method_summary(rows),
       "head": head, "body": "\n".join(body), "script": SCRIPT}


def state_of(dom):
    """The page's state (the JSON of #lq-state) from a DOM dump, or None."""
    m = re.search(r'<pre id="lq-state"[^>]*>(.*?)</pre>', dom, re.S)
    return json.loads(html.unescape(m.group(1))) if m else None
