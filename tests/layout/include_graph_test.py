#!/usr/bin/env python3
"""The build graph is the include graph: every module of libcommon (and formats/) declares in
CMake exactly the modules and external libraries its sources and headers include.

A module that includes another's header without declaring it builds only by accident (through a
third module's dependencies) and breaks when that one changes; a declared dependency nothing
includes costs build time and compile flags (CGAL's -frounding-math) for nothing.

usage: include_graph_test.py [SOURCE_DIR]   (default: the checkout this file is in)
Exit status 0 when every module matches, 1 with one line per mismatch otherwise."""
import pathlib
import re
import sys

# External libraries as CMake names them, and the includes that mean them. Eigen and Threads
# are everywhere (through lq_util) and are not checked.
EXTERNAL = {
    "CGAL::CGAL": re.compile(r"#\s*include\s*<CGAL/"),
    "OpenMeshCore": re.compile(r"#\s*include\s*<OpenMesh/"),
    "lq_cholmod": re.compile(r"#\s*include\s*[<\"](cholmod\.h|Eigen/CholmodSupport)"),
    "nlohmann_json::nlohmann_json": re.compile(r"#\s*include\s*[<\"]nlohmann/"),
    "OpenSSL::Crypto": re.compile(r"#\s*include\s*<openssl/"),
}
UNCHECKED = {"Eigen3::Eigen", "Threads::Threads"}
MODULE_INCLUDE = re.compile(r"#\s*include\s*[<\"]lq/([a-z_]+)/")


def declared_modules(root):
    """{target: set of declared dependencies} from libcommon's lq_module() calls and lq_formats."""
    out = {}
    text = (root / "libcommon" / "CMakeLists.txt").read_text()
    for name, deps in re.findall(r"^lq_module\((\w+)\s+DEPS\s+([^)]*)\)", text, re.M):
        out["lq_" + name] = set(deps.split())
    text = (root / "formats" / "CMakeLists.txt").read_text()
    m = re.search(r"target_link_libraries\(lq_formats\s+PUBLIC\s+([^)]*)\)", text)
    out["lq_formats"] = set(m.group(1).split())
    return out


def source_dirs(root, target):
    if target == "lq_formats":
        return [root / "formats" / "src", root / "formats" / "include" / "lq" / "formats"]
    name = target[len("lq_"):]
    return [root / "libcommon" / "src" / name, root / "libcommon" / "include" / "lq" / name]


def included(root, target):
    """{dependency: first file that includes it} over the target's sources and headers."""
    own = target[len("lq_"):]
    out = {}
    for d in source_dirs(root, target):
        for f in sorted(d.rglob("*")) if d.is_dir() else []:
            if f.suffix not in (".h", ".hpp", ".cpp"):
                continue
            text = f.read_text(errors="replace")
            for mod in MODULE_INCLUDE.findall(text):
                if mod != own:
                    out.setdefault("lq_" + mod, f.relative_to(root))
            for lib, pattern in EXTERNAL.items():
                if pattern.search(text):
                    out.setdefault(lib, f.relative_to(root))
    return out


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
    problems = []
    for target, deps in sorted(declared_modules(root).items()):
        inc = included(root, target)
        for dep, where in sorted(inc.items()):
            if dep not in deps:
                problems.append(f"{target}: {where} includes {dep}, which {target} does not declare")
        for dep in sorted(deps - set(inc) - UNCHECKED):
            problems.append(f"{target}: declares {dep}, which none of its files includes")
    for p in problems:
        print(p)
    print(f"{len(problems)} mismatches between the include graph and the build graph")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
