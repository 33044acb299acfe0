#!/usr/bin/env python3
"""The layering check (docs/architecture.md, "Layers"): every quoted #include of
src/, bindings/, apps/, examples/, tests/ and fuzz/ against the table of allowed
folder dependencies below. Data flows one way: a stage reads the layers under it
and the stages before it, never a later stage. Prints each violation and exits 1;
prints a one-line summary and exits 0 when there is none.

usage: scripts/check_layers.py [REPOSITORY_ROOT]
"""
import os
import re
import sys

# Each folder of src/ and the folders its files may include (besides their own
# and seat.h). The order is the data flow: body -> importance -> fit ->
# optimize -> subdivide -> metrics over the shared layers core, geometry, grid.
LAYERS = {
    "core": [],
    "body": ["core"],
    "importance": ["core", "body"],
    "geometry": ["core"],
    "grid": ["core", "geometry"],
    "fit": ["core", "body", "importance", "geometry", "grid"],
    "optimize": ["core", "body", "geometry", "grid"],
    "subdivide": ["core", "body", "geometry", "grid"],
    "metrics": ["core", "body", "importance", "geometry", "grid"],
    # the printable solid: made from a finished seat's surface, read by the shim
    "solid": ["core", "geometry", "grid"],
}
# src/pipeline orchestrates every stage; bindings/c may read all of src/.
LAYERS["pipeline"] = sorted(LAYERS)
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def quoted_includes(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1)


def allowed_src(folder, target):
    """Whether src/<folder> (or src/pipeline.* for folder None) may include target."""
    if target == "seat.h":
        return True
    top = target.split("/")[0] if "/" in target else None
    return folder is not None and (top == folder or top in LAYERS[folder])


def check_src(root, rel, errors):
    parts = rel.split("/")
    folder = parts[1] if len(parts) > 2 else None
    if folder not in LAYERS:
        where = f"folder src/{folder}" if folder else "a file directly in src/"
        errors.append(f"{rel}: {where} is not in the layer table (scripts/check_layers.py)")
        return
    for number, target in quoted_includes(os.path.join(root, rel)):
        if not allowed_src(folder, target):
            where, may = f"src/{folder}", ", ".join(LAYERS[folder])
            errors.append(f"{rel}:{number}: includes \"{target}\": {where} may include only "
                          f"its own folder, seat.h and {may or 'nothing else'}")


def check_host(root, rel, errors, may_include_src):
    """apps/, examples/, tests/, fuzz/: seat.h, their own files, and src/ where allowed."""
    here = os.path.dirname(os.path.join(root, rel))
    for number, target in quoted_includes(os.path.join(root, rel)):
        if target == "seat.h" or os.path.exists(os.path.join(here, target)):
            continue
        if may_include_src and os.path.exists(os.path.join(root, "src", target)):
            continue
        if rel.startswith("tests/") and os.path.exists(os.path.join(root, "tests", target)):
            continue
        if rel.startswith("bindings/c/") and target.startswith("bindings/c/"):
            continue
        errors.append(f"{rel}:{number}: includes \"{target}\": only seat.h and its own files "
                      f"are allowed here")


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                           os.path.join(os.path.dirname(__file__), ".."))
    errors, files = [], 0
    for top in ["src", "bindings", "apps", "examples", "tests", "fuzz"]:
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if not name.endswith((".c", ".cpp", ".h", ".hpp")):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, name), root).replace(os.sep, "/")
                files += 1
                if top == "src":
                    check_src(root, rel, errors)
                elif top == "bindings":
                    # the C shim reads src/; other bindings are hosts of seat.h
                    check_host(root, rel, errors, may_include_src=rel.startswith("bindings/c/"))
                else:
                    # internal tests check a stage from inside; everything else is a host
                    check_host(root, rel, errors, may_include_src=rel.startswith("tests/internal/"))
    for e in errors:
        print(e)
    print(f"check_layers: {files} files, {len(errors)} violations")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
