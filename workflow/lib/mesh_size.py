"""The face count of a mesh file, read cheaply (a header, or one pass over an OBJ), so that a
scheduler can be told each job's resources before the job runs."""
import os
import struct


def _off_faces(path):
    with open(path, "rb") as f:
        tokens = []
        for raw in f:
            line = raw.split(b"#", 1)[0].split()
            tokens += line
            if tokens and tokens[0].upper().endswith(b"OFF"):
                if len(tokens) >= 3:
                    return int(tokens[2])
            elif tokens:
                return None
    return None


def _ply_faces(path):
    with open(path, "rb") as f:
        for raw in f:
            words = raw.split()
            if words[:2] == [b"element", b"face"] and len(words) == 3:
                return int(words[2])
            if words[:1] == [b"end_header"]:
                return None
    return None


def _stl_faces(path):
    size = os.path.getsize(path)
    with open(path, "rb") as f:
        head = f.read(84)
        if len(head) == 84:
            (n,) = struct.unpack("<I", head[80:84])
            if 84 + 50 * n == size:
                return n
        f.seek(0)
        return sum(chunk.count(b"facet normal") for chunk in iter(lambda: f.read(1 << 22), b""))


def _obj_faces(path):
    """Lines starting with 'f ' (a chunk boundary is handled by keeping the previous last byte)."""
    n, prev = 0, b"\n"
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 22), b""):
            n += (prev + chunk).count(b"\nf ")
            prev = chunk[-1:]
    return n


READERS = {".off": _off_faces, ".ply": _ply_faces, ".stl": _stl_faces, ".obj": _obj_faces}


def face_count(path):
    """Faces of the mesh at path; when the file cannot be read as its kind, an estimate from its
    size (about 40 bytes a face), so that a broken file still gets modest resources."""
    reader = READERS.get(os.path.splitext(path)[1].lower())
    try:
        n = reader(path) if reader else None
    except (OSError, ValueError, struct.error):
        n = None
    if n is None or n < 0:
        try:
            n = os.path.getsize(path) // 40
        except OSError:
            n = 0
    return n
