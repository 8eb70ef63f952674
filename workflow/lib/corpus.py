"""The meshes of a workflow run: every mesh of config["dir"], or the lines of config["list"], each
with the Makefile.pipeline settings that apply to it, and the job resources estimated from its
face count."""
import collections
import functools
import os
import re
import subprocess

from mesh_size import face_count

# A path goes into make rules and shell commands (Makefile.pipeline refuses anything else).
SAFE_PATH = re.compile(r"[A-Za-z0-9._+/-]+")
SAFE_LABEL = re.compile(r"[A-Za-z0-9_-]+")
# The Makefile variables a config (or a list line) may set, with the Makefile's meanings.
MAKE_VARS = ["S", "QUADS", "SIGMA", "RELAX", "NORMALS_FLAGS", "FIELD_FLAGS", "PARAM_FLAGS", "EXTRACT_FLAGS",
             "RELAX_FLAGS", "STATS_FLAGS", "NORMALS_TOOL", "FIELD_TOOL", "PARAM_TOOL", "EXTRACT_TOOL", "RELAX_TOOL",
             "STATS_TOOL", "TIMEOUT", "MEMORY"]
# Per mesh (a list line): not RELAX, which decides which files the summary reads for every mesh.
MESH_VARS = [v for v in MAKE_VARS if v != "RELAX"]

Mesh = collections.namedtuple("Mesh", "name path settings")


@functools.lru_cache(maxsize=None)
def faces(path):
    """The face count, read once per process and only for the meshes whose jobs are scheduled
    (a cluster job parses the workflow again; it must not read the whole corpus)."""
    return face_count(path)


class CorpusError(Exception):
    pass


def safe_path(p):
    return bool(SAFE_PATH.fullmatch(p)) and not p.startswith("-")


def _from_dir(folder, top):
    """Safe mesh paths of a folder (scripts/pipeline-meshes, as the make batch), and the refused."""
    tool = os.path.join(top, "scripts", "pipeline-meshes")
    listed = subprocess.run([tool, "list", folder], capture_output=True, text=True, check=True).stdout.split()
    refused = subprocess.run([tool, "refused", folder], capture_output=True, text=True).stderr.strip()
    return [(os.path.abspath(p), {}) for p in listed], [l for l in refused.splitlines() if l]


def _from_list(path):
    """Lines 'MESH [VAR=VALUE]...'; '#' starts a comment; relative paths are from the list's folder."""
    entries, refused = [], []
    base = os.path.dirname(os.path.abspath(path))
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            mesh = os.path.join(base, words[0])
            if not safe_path(words[0]) or not safe_path(mesh):
                refused.append("%s:%d: refused %r: a mesh path may hold only letters, digits and . _ + - /"
                               % (path, number, words[0]))
                continue
            settings = {}
            for w in words[1:]:
                key, eq, value = w.partition("=")
                if not eq or key not in MESH_VARS:
                    raise CorpusError("%s:%d: %r: a setting is VAR=VALUE with VAR one of %s"
                                      % (path, number, w, " ".join(MESH_VARS)))
                settings[key] = value
            entries.append((mesh, settings))
    return entries, refused


def meshes(config, top):
    """-> (OrderedDict name -> Mesh, list of refusal messages). Raises CorpusError."""
    folder, listing = str(config.get("dir") or ""), str(config.get("list") or "")
    if bool(folder) == bool(listing):
        raise CorpusError("give exactly one of --config dir=FOLDER or list=FILE")
    if folder and not os.path.isdir(folder):
        raise CorpusError("dir=%s: no such folder" % folder)
    if listing and not os.path.isfile(listing):
        raise CorpusError("list=%s: no such file" % listing)
    entries, refused = _from_dir(folder, top) if folder else _from_list(listing)
    out = collections.OrderedDict()
    for path, settings in entries:
        name = os.path.splitext(os.path.basename(path))[0]
        if name in out:
            raise CorpusError("two meshes share the name %s (%s, %s): they would write the same OUT/%s.* files"
                              % (name, out[name].path, path, name))
        out[name] = Mesh(name, path, settings)
    return out, refused


def make_vars(config, mesh):
    """The VAR=VALUE arguments of one mesh's make run: the config's, then the list line's."""
    values = {v: config.get(v) for v in MAKE_VARS}
    values.update(mesh.settings)
    return ["%s=%s" % (k, "" if v is None else v) for k, v in values.items() if v not in (None, "")]


def externals(config):
    """The comparison remeshers: label -> command template ({in} {out} {s} {quads})."""
    ext = config.get("external") or {}
    if not isinstance(ext, dict):
        raise CorpusError("external: a mapping NAME: 'COMMAND {in} {out} {s}'")
    for label in ext:
        if not SAFE_LABEL.fullmatch(str(label)) or label == "ours":
            raise CorpusError("external: %r: a name of letters, digits, _ and - (not 'ours')" % label)
    return {str(k): str(v) for k, v in ext.items()}


class Resources:
    """Per-job resources from the face count: memory and time grow linearly, and each retry
    (attempt 2, 3, ...) asks for that much more, for jobs killed by the scheduler's limits."""

    def __init__(self, conf):
        self.c = conf or {}

    def _linear(self, key, faces, default_base, default_per_kface):
        c = self.c.get(key) or {}
        return float(c.get("base", default_base)) + float(c.get("per_kface", default_per_kface)) * faces / 1000.0

    def mem_mb(self, faces, attempt=1):
        return int(self._linear("mem_mb", faces, 300, 4) * attempt)

    def runtime(self, faces, attempt=1):
        return max(1, int(self._linear("runtime", faces, 5, 0.05) * attempt + 0.999))

    def threads(self, faces):
        c = self.c.get("threads") or {}
        per = max(1, int(c.get("faces_per_thread", 100000)))
        return max(1, min(int(c.get("max", 2)), 1 + faces // per))
