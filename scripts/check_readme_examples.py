#!/usr/bin/env python3
"""Checks that the README's examples are the example files the wrappers'
tests run: every `<!-- example: PATH -->` line must be followed by a fenced
block holding exactly PATH's text, and every PATH given here must have one.

  check_readme_examples.py README.md [PATH...]
"""
import os
import re
import sys


def blocks(readme):
    """{path: text of the fenced block after its marker}."""
    found = {}
    pattern = re.compile(r"^<!-- example: (\S+) -->\n```[\w#+-]*\n(.*?)^```$", re.M | re.S)
    for m in pattern.finditer(readme):
        found[m.group(1)] = m.group(2)
    return found


def main(argv):
    readme_path, required = argv[1], argv[2:]
    root = os.path.dirname(os.path.abspath(readme_path))
    with open(readme_path) as f:
        readme = f.read()
    found = blocks(readme)
    markers = len(re.findall(r"^<!-- example: ", readme, re.M))
    problems = []
    if markers != len(found):
        problems.append("%d example markers but %d are followed by a fenced block"
                        % (markers, len(found)))
    for path in required:
        if path not in found:
            problems.append("%s: no '<!-- example: %s -->' block in the README" % (path, path))
    for path, text in sorted(found.items()):
        with open(os.path.join(root, path)) as f:
            if f.read() != text:
                problems.append("%s: the README's block differs from the file" % path)
    for p in problems:
        print("check_readme_examples: " + p, file=sys.stderr)
    if not problems:
        print("README examples: %d, each the same text as its file" % len(found))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
