"""Helpers of the batch tests (tests/batch/*_test.py): a small corpus of real meshes, running
commands with their output kept for the failure message, reading the report page in headless
Chromium, and checks that say what was expected and what was found."""
import csv
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FAILURES = []
TEMP_DIRS = []


def check(ok, message):
    """Record a failed expectation (the test goes on, and fails at the end)."""
    if not ok:
        FAILURES.append(message)
        sys.stderr.write("FAILED: %s\n" % message)
    return ok


def finish(name):
    if FAILURES:
        sys.stderr.write("%s: %d check(s) failed (work folders kept: %s)\n" % (name, len(FAILURES), " ".join(TEMP_DIRS)))
        return 1
    for d in TEMP_DIRS:
        shutil.rmtree(d, ignore_errors=True)
    sys.stderr.write("%s: all checks passed\n" % name)
    return 0


def fail(message):
    """Stop the test now: a precondition (a daemon, a tool) is missing."""
    sys.stderr.write("FAILED: %s\n" % message)
    sys.exit(1)


def temp_dir(tag):
    # No '_' or other unsafe names: the folder goes into make rules.
    d = tempfile.mkdtemp(prefix="lq-%s-" % tag)
    TEMP_DIRS.append(d)
    return d


def run(cmd, cwd=None, env=None, timeout=1800):
    """-> CompletedProcess with text stdout/stderr."""
    sys.stderr.write("+ %s\n" % " ".join(cmd))
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)


def corpus(folder):
    """Two small real meshes and one that every tool refuses; -> their paths."""
    os.makedirs(folder, exist_ok=True)
    paths = [os.path.join(folder, n) for n in ("bumpy.off", "cube.obj", "broken.obj")]
    shutil.copy(os.path.join(TOP, "tests", "data", "bumpy_small_2k.off"), paths[0])
    with open(paths[1], "w") as f:  # a unit cube, 2 triangles per side
        f.write("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n")
    with open(paths[2], "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")  # index out of range
    return paths


def read_csv(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def chromium_dom(page, query=""):
    """The DOM of a page after its scripts ran (headless Chromium, as scripts/render-png runs it)."""
    chromium = shutil.which("chromium")
    if not chromium:
        fail("chromium not installed (scripts/install-viewer-deps)")
    profile = tempfile.mkdtemp(prefix="lq-chromium-")
    try:
        r = run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--disable-extensions", "--user-data-dir=" + profile, "--virtual-time-budget=10000", "--dump-dom",
                 "file://" + os.path.abspath(page) + query], timeout=180)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    if r.returncode != 0:
        fail("chromium failed on %s: %s" % (page, r.stderr[-500:]))
    return r.stdout


def page_state(dom):
    m = re.search(r'<pre id="lq-state"[^>]*>(.*?)</pre>', dom, re.S)
    return json.loads(html.unescape(m.group(1))) if m else None


def page_rows(dom):
    """(data-mesh, data-method, data-status, class, row html) of every table row, in page order."""
    return [(html.unescape(m.group(2)), html.unescape(m.group(3)), html.unescape(m.group(4)), m.group(1), m.group(0))
            for m in re.finditer(r'<tr class="([^"]*)" data-mesh="([^"]*)" data-method="([^"]*)" '
                                 r'data-status="([^"]*)">.*?</tr>', dom, re.S)]
