# Defaults of the Snakemake workflow (workflow/Snakefile). Every key can be set on the command
# line: snakemake -s workflow/Snakefile --cores 2 --config dir=meshes/ out=batch-out S=1%

# The meshes: exactly one of
dir: ""        # a folder: every .obj .off .ply .stl in it (as make's batch DIR=)
list: ""       # a file of mesh paths, one a line, each optionally followed by settings of that
               # mesh, e.g. "scans/head.ply S=1% SIGMA=0" ('#' starts a comment; relative paths
               # are from the list's folder)
out: batch-out # output folder: the Makefile's OUT/NAME.* files, summary.md/.csv, report.html
bin: build/bin # the lq-* tools (relative to the repository)

# Makefile.pipeline's variables, with its meanings (make -f Makefile.pipeline help).
S: "2%"
QUADS: ""
SIGMA: ""
RELAX: 1
NORMALS_FLAGS: ""
FIELD_FLAGS: ""
PARAM_FLAGS: ""
EXTRACT_FLAGS: ""
RELAX_FLAGS: ""
STATS_FLAGS: ""
# NORMALS_TOOL ... STATS_TOOL: swap a stage's tool (default: the one in bin)
TIMEOUT: ""    # seconds per stage
MEMORY: ""     # address space per stage, e.g. 8G

thumbnails: true   # a picture of every quad mesh in the report (needs chromium)
strict: false      # true: the run exits non-zero when a mesh failed (after writing the report)

# Comparison runs: NAME: 'COMMAND' as scripts/compare --external takes it, placeholders {in}
# (the input mesh), {out} (the OBJ to write), {s} (our run's target edge length, model units),
# {quads} (QUADS, if set). Each mesh also runs through each of them; the report shows them
# side by side. Example: instant: 'instant-meshes {in} -o {out} -s {s}'
external: {}

# Resources a job asks its scheduler for, from the mesh's face count (F): mem_mb and runtime
# (minutes) are base + per_kface * F / 1000, multiplied by the attempt number (--retries).
# threads: 1 + F // faces_per_thread, at most max. The defaults cover the peak resident memory
# and several times the wall time measured on ../shared/data at S=2% on a loaded 2-core machine.
resources:
  mem_mb: {base: 300, per_kface: 4}
  runtime: {base: 5, per_kface: 0.05}
  threads: {max: 2, faces_per_thread: 100000}
