# The summary step: scripts/batch-summary over every mesh (and method), writing the Markdown and
# CSV tables and the HTML report. The mesh list goes through a file: a corpus can be longer than
# a command line.
import os
import subprocess
import sys

sm = snakemake  # noqa: F821
listing = os.path.join(sm.params.out, ".meshes.txt")
with open(listing, "w", encoding="utf-8") as f:
    f.write("".join(p + "\n" for p in sm.params.meshes))
with open(sm.output.md + ".tmp", "w", encoding="utf-8") as md:
    subprocess.run(list(sm.params.command) + ["--html", sm.output.html, "--csv", sm.output.csv, "--list", listing,
                                              sm.params.out], stdout=md, check=True)
os.replace(sm.output.md + ".tmp", sm.output.md)
sys.stdout.write(open(sm.output.md, encoding="utf-8").read())
