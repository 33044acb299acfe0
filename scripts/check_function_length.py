#!/usr/bin/env python3
"""No function in src/ over 80 lines unless it is a data table
(docs/architecture.md, "Style"). A function is counted from the first line of
its signature to its closing brace, as clang-format lays it out; member
functions defined inside a class are not counted. Prints each long function and
exits 1; prints the longest and exits 0 when there is none.

usage: scripts/check_function_length.py [REPOSITORY_ROOT] [--max N]
"""
import os
import re
import sys

MAX_LINES = 80
# Functions that are data tables: one entry a row, nothing to split.
DATA_TABLES = {
    ("src/body/pose_library.cpp", "spec_for"),
}


def code_of(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//")[0]


def signature_start(lines, i):
    j = i
    while j > 0:
        prev = lines[j - 1]
        code = code_of(prev).rstrip()
        if not prev.strip() or prev.lstrip().startswith(("//", "#", "/*", "*")):
            break
        if code.endswith((";", "}", "{")) or code.endswith(":") and not code.endswith("::"):
            break
        j -= 1
    return j


def functions(path):
    """(first line, last line, name) of each function at namespace scope."""
    lines = open(path, encoding="utf-8", errors="replace").read().split("\n")
    stack, out, in_comment = [], [], False
    for i, line in enumerate(lines):
        code = code_of(line)
        if in_comment:
            if "*/" not in code:
                continue
            code, in_comment = code.split("*/", 1)[1], False
        if "/*" in code and "*/" not in code.split("/*", 1)[1]:
            code, in_comment = code.split("/*", 1)[0], True
        for ch in code:
            if ch == "{":
                if stack and stack[-1][0] != "namespace":
                    stack.append(("inner", i))
                    continue
                j = signature_start(lines, i)
                sig = " ".join(x.strip() for x in lines[j:i + 1])
                if re.match(r'(namespace\b|extern\b)', sig):
                    kind = "namespace"
                elif (re.match(r'(template\s*<.*>\s*)?(struct|class|enum|union)\b', sig)
                      or "=" in sig.split("(")[0] or "(" not in sig):
                    kind = "type"
                else:
                    kind = "function"
                stack.append((kind, j))
            elif ch == "}" and stack:
                kind, j = stack.pop()
                if kind == "function":
                    sig = " ".join(x.strip() for x in lines[j:j + 3])
                    m = re.search(r'([A-Za-z_][A-Za-z_0-9:~]*)\s*\(', sig)
                    out.append((j + 1, i + 1, m.group(1) if m else "?"))
    return out


def main():
    args = sys.argv[1:]
    limit = MAX_LINES
    if "--max" in args:
        k = args.index("--max")
        limit = int(args[k + 1])
        del args[k:k + 2]
    root = os.path.abspath(args[0] if args else os.path.join(os.path.dirname(__file__), ".."))
    found = []
    for dirpath, _, names in os.walk(os.path.join(root, "src")):
        for name in sorted(names):
            if name.endswith((".cpp", ".h")):
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                for first, last, fn in functions(path):
                    found.append((last - first + 1, rel, first, fn))
    found.sort(key=lambda f: (-f[0], f[1], f[2]))
    long = [f for f in found if f[0] > limit and (f[1], f[3].split("::")[-1]) not in DATA_TABLES]
    for n, rel, first, fn in long:
        print(f"{rel}:{first}: {fn} is {n} lines (at most {limit} unless a data table)")
    top = next((f for f in found if (f[1], f[3].split("::")[-1]) not in DATA_TABLES), None)
    print(f"check_function_length: {len(found)} functions, {len(long)} over {limit} lines"
          + (f"; the longest: {top[3]} ({top[0]} lines, {top[1]})" if top else ""))
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
