#!/usr/bin/env python3
"""The ABI of seat.h as a list of lines, the one source of truth the wrappers
(bindings/csharp, bindings/python, bindings/rust) are checked against.

The header is parsed for names and types; a small C program generated from
the parse and compiled against the same header gives every struct size, field
offset, array length and constant value, so the numbers are the C compiler's.
The function list must equal docs/symbols.txt (and, given --library, the
library's `nm -D` exports), so the parser cannot miss a function. Anything in
the header this parser does not understand is an error, never skipped.

Line kinds (docs/bindings.md explains the vocabulary):
  const NAME = VALUE                     enum constants and numeric #defines;
                                         a floating-point one as double:BITS,
                                         its IEEE 754 bits in hex (exact in
                                         every language)
  macro NAME(ARITY)                      function-like #defines
  opaque NAME                            handle types
  callback NAME: RET (ARG, ...)          function-pointer typedefs
  struct NAME: size N
  field STRUCT.NAME @OFFSET: TYPE
  function NAME: RET (ARG, ...)
Types drop `const` and resolve scalar typedefs (seat_status_t is int32_t).

  abi_manifest.py [--header H] [--symbols S] [--library L]    print the manifest
  abi_manifest.py ... --compare WRAPPER.txt [--wrapper NAME]  diff a wrapper's
      manifest (same format) against the header's; exit status 1 on a difference
"""
import argparse
import os
import re
import struct as binary
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_HEADER = os.path.join(ROOT, "include", "seat.h")
DEFAULT_SYMBOLS = os.path.join(ROOT, "docs", "symbols.txt")
# Object-like macros that are not part of what a wrapper declares.
IGNORED_DEFINES = {"SEAT_H", "SEAT_API"}
SCALARS = {"int8_t", "uint8_t", "int16_t", "uint16_t", "int32_t", "uint32_t", "int64_t",
           "uint64_t", "float", "double", "char", "void"}


class ParseError(Exception):
    pass


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", lambda m: " " + "\n" * m.group(0).count("\n"), text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def split_preprocessor(text):
    """Returns (directives, code): logical #-lines and the C code outside them,
    dropping the `extern "C"` lines inside #ifdef __cplusplus."""
    directives, code, skip = [], [], 0
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        line = lines[i]
        while line.endswith("\\") and i + 1 < len(lines):
            i += 1
            line = line[:-1] + " " + lines[i]
        i += 1
        stripped = line.strip()
        if stripped.startswith("#"):
            body = re.sub(r"^#\s*", "", stripped)
            if skip:
                skip += 1 if body.startswith("if") else -1 if body.startswith("endif") else 0
            elif body == "ifdef __cplusplus":
                skip = 1
            directives.append(body)
        elif not skip:
            code.append(line)
    return directives, "\n".join(code)


def parse_defines(directives):
    consts, macros = [], []
    for d in directives:
        m = re.match(r"define\s+(\w+)(\(([^)]*)\))?\s*(.*)$", d)
        if not m or m.group(1) in IGNORED_DEFINES:
            continue
        name, has_args, args, value = m.group(1), m.group(2), m.group(3), m.group(4).strip()
        if not name.startswith("SEAT_"):
            raise ParseError("#define %s: not a SEAT_ name" % name)
        if has_args:
            arity = len([a for a in args.split(",") if a.strip()])
            macros.append((name, arity))
        elif value:
            if '"' in value:  # printed as a number it would be an address
                raise ParseError("#define %s %s: string constants are not read; teach "
                                 "abi_manifest.py and the wrappers this one" % (name, value))
            consts.append(name)
    return consts, macros


def statements(code):
    """Top-level statements, split at ';' outside braces."""
    out, depth, cur = [], 0, []
    for ch in code:
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth < 0:
                raise ParseError("unbalanced '}'")
        if ch == ";" and depth == 0:
            out.append(" ".join("".join(cur).split()))
            cur = []
        else:
            cur.append(ch)
    rest = " ".join("".join(cur).split())
    if rest:
        raise ParseError("text after the last ';': %r" % rest[:80])
    return out


def split_decl(decl):
    """'const seat_body_t* body' -> ('seat_body_t*', 'body'); 'double x[3]' ->
    ('double[]', 'x'); a declaration without a name gives name None."""
    decl = re.sub(r"\bconst\b", " ", decl)
    decl = re.sub(r"\s*\*\s*", "* ", decl).strip()
    array = re.search(r"\[([^\]]+)\]\s*$", decl)
    if array:
        decl = decl[:array.start()].strip()
    tokens = decl.split()
    if not tokens:
        raise ParseError("empty declaration")
    name = None
    if len(tokens) > 1 and re.match(r"^[A-Za-z_]\w*$", tokens[-1]):
        name = tokens.pop()
    ctype = "".join(tokens) if all(t.endswith("*") for t in tokens[1:]) else None
    if ctype is None or not re.match(r"^[A-Za-z_]\w*\**$", ctype):
        raise ParseError("declaration not understood: %r" % decl)
    return (ctype + "[]" if array else ctype), name


def parse_params(text):
    text = text.strip()
    if text in ("", "void"):
        return []
    return [split_decl(p)[0] for p in text.split(",")]


class Header:
    def __init__(self, path):
        with open(path) as f:
            directives, code = split_preprocessor(strip_comments(f.read()))
        self.path = path
        self.define_consts, self.macros = parse_defines(directives)
        self.aliases, self.opaque, self.callbacks = {}, [], []
        self.structs, self.enum_consts, self.functions = [], [], []
        for st in statements(code):
            self._statement(st)

    def _statement(self, st):
        m = re.match(r"^typedef struct (\w+) \{(.*)\} (\w+)$", st)
        if m:
            fields = []
            for f in m.group(2).split(";"):
                if f.strip():
                    if "{" in f or "(" in f or "," in f:
                        raise ParseError("struct %s: field not understood: %r" % (m.group(3), f))
                    ctype, name = split_decl(f)
                    if name is None:
                        raise ParseError("struct %s: unnamed field %r" % (m.group(3), f))
                    fields.append((name, ctype))
            self.structs.append((m.group(3), fields))
            return
        m = re.match(r"^typedef struct (\w+) (\w+)$", st)
        if m:
            self.opaque.append(m.group(2))
            return
        m = re.match(r"^typedef (.+?) \(\s*\*\s*(\w+)\s*\)\s*\((.*)\)$", st)
        if m:
            self.callbacks.append((m.group(2), split_decl(m.group(1))[0], parse_params(m.group(3))))
            return
        m = re.match(r"^typedef (\w+) (\w+)$", st)
        if m and m.group(1) in SCALARS:
            self.aliases[m.group(2)] = m.group(1)
            return
        m = re.match(r"^enum \{(.*)\}$", st)
        if m:
            for entry in m.group(1).split(","):
                name = entry.split("=")[0].strip()
                if name:
                    if not re.match(r"^SEAT_\w+$", name):
                        raise ParseError("enum constant not understood: %r" % entry)
                    self.enum_consts.append(name)
            return
        m = re.match(r"^SEAT_API (.+?)\b(seat_\w+) ?\((.*)\)$", st)
        if m:
            self.functions.append((m.group(2), split_decl(m.group(1))[0], parse_params(m.group(3))))
            return
        raise ParseError("statement not understood: %r" % st[:120])

    def resolve(self, ctype):
        base = ctype.rstrip("*[]")
        return self.aliases.get(base, base) + ctype[len(base):]


def measure(header, cc):
    """Compiles and runs a program that prints sizes, offsets, array lengths
    and constant values, all evaluated by the C compiler."""
    lines = ["#include <stddef.h>", "#include <stdint.h>", "#include <stdio.h>",
             "#include <string.h>", '#include "%s"' % os.path.basename(header.path),
             "#define SEAT_IS_REAL(x) _Generic((x), float: 1, double: 1, long double: 1, "
             "default: 0)",
             "static void constant(const char* name, int real, long long integer, double d) {",
             "  uint64_t bits;",
             "  memcpy(&bits, &d, sizeof bits);",
             '  if (real) printf("const %s = double:%016llx\\n", name, (unsigned long long)bits);',
             '  else printf("const %s = %lld\\n", name, integer);',
             "}", "int main(void) {"]
    for name in header.define_consts + header.enum_consts:
        lines.append('  constant("%s", SEAT_IS_REAL(%s), (long long)(%s), (double)(%s));'
                     % (name, name, name, name))
    for struct, fields in header.structs:
        lines.append('  printf("size %s %%zu\\n", sizeof(%s));' % (struct, struct))
        for name, ctype in fields:
            lines.append('  printf("offset %s.%s %%zu\\n", offsetof(%s, %s));'
                         % (struct, name, struct, name))
            if ctype.endswith("[]"):
                member = "((%s*)0)->%s" % (struct, name)
                lines.append('  printf("length %s.%s %%zu\\n", sizeof %s / sizeof %s[0]);'
                             % (struct, name, member, member))
    lines += ["  return 0;", "}"]
    with tempfile.TemporaryDirectory() as tmp:
        src, exe = os.path.join(tmp, "abi_measure.c"), os.path.join(tmp, "abi_measure")
        with open(src, "w") as f:
            f.write("\n".join(lines) + "\n")
        cmd = [cc, "-std=c11", "-I", os.path.dirname(os.path.abspath(header.path)), src, "-o", exe]
        built = subprocess.run(cmd, capture_output=True, text=True)
        if built.returncode != 0:
            raise ParseError("the measuring program did not compile:\n" + built.stderr)
        out = subprocess.run([exe], capture_output=True, text=True, check=True).stdout
    values = {}
    for line in out.splitlines():
        kind, key, *rest = line.replace(" = ", " ").split()
        values[(kind, key)] = rest[0] if rest[0].startswith("double:") else int(rest[0])
    return values


def read_symbols(path):
    with open(path) as f:
        return sorted({l.strip() for l in f if l.strip() and not l.startswith("#")})


def library_symbols(path):
    out = subprocess.run(["nm", "-D", "--defined-only", path], capture_output=True, text=True,
                         check=True).stdout
    names = {l.split()[-1].split("@")[0] for l in out.splitlines() if l.split()}
    return sorted(n for n in names if n != "SEAT_0")


def check_functions(header, symbols, library):
    declared = sorted(name for name, _, _ in header.functions)
    problems = []
    lists = [("docs/symbols.txt (%s)" % symbols, read_symbols(symbols))]
    if library:
        lists.append(("the library's exports (%s)" % library, library_symbols(library)))
    for label, names in lists:
        for n in sorted(set(declared) - set(names)):
            problems.append("%s declares %s, which %s lacks" % (header.path, n, label))
        for n in sorted(set(names) - set(declared)):
            problems.append("%s lists %s, which %s does not declare" % (label, n, header.path))
    if problems:
        raise ParseError("\n".join(problems))


def signature(header, ret, params):
    return "%s (%s)" % (header.resolve(ret), ", ".join(header.resolve(p) for p in params))


def manifest(header_path=DEFAULT_HEADER, symbols=DEFAULT_SYMBOLS, library=None, cc=None):
    header = Header(header_path)
    check_functions(header, symbols, library)
    v = measure(header, cc or os.environ.get("CC", "cc"))
    consts = header.define_consts + header.enum_consts
    out = ["const %s = %s" % (n, v[("const", n)]) for n in consts]
    out += ["macro %s(%d)" % m for m in header.macros]
    out += ["opaque %s" % n for n in header.opaque]
    out += ["callback %s: %s" % (n, signature(header, r, p)) for n, r, p in header.callbacks]
    for struct, fields in header.structs:
        out.append("struct %s: size %d" % (struct, v[("size", struct)]))
        for name, ctype in fields:
            key = "%s.%s" % (struct, name)
            t = header.resolve(ctype)
            if t.endswith("[]"):
                t = "%s[%d]" % (t[:-2], v[("length", key)])
            out.append("field %s @%d: %s" % (key, v[("offset", key)], t))
    out += ["function %s: %s" % (n, signature(header, r, p)) for n, r, p in header.functions]
    return sorted(out)


def readable(line):
    """A line with a double constant's value beside its bits."""
    m = re.search(r"= double:([0-9a-f]{16})$", line)
    if not m:
        return line
    return "%s  (%r)" % (line, binary.unpack(">d", bytes.fromhex(m.group(1)))[0])


def compare(expected, actual, wrapper="the wrapper"):
    """A report of the lines only one side has ('' when they agree)."""
    missing = sorted(set(expected) - set(actual))
    extra = sorted(set(actual) - set(expected))
    if not missing and not extra:
        return ""
    report = ["%s does not match seat.h (docs/bindings.md, 'After an ABI change'):" % wrapper]
    report += ["  seat.h has, %s lacks:   %s" % (wrapper, readable(l)) for l in missing]
    report += ["  %s has, seat.h lacks:   %s" % (wrapper, readable(l)) for l in extra]
    return "\n".join(report)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--header", default=os.environ.get("SEAT_ABI_HEADER", DEFAULT_HEADER))
    ap.add_argument("--symbols", default=os.environ.get("SEAT_ABI_SYMBOLS", DEFAULT_SYMBOLS))
    ap.add_argument("--library", help="also compare the functions with this library's exports")
    ap.add_argument("--compare", metavar="FILE", help="a wrapper's manifest to check")
    ap.add_argument("--wrapper", default="the wrapper", help="its name, for the report")
    args = ap.parse_args()
    try:
        lines = manifest(args.header, args.symbols, args.library)
    except ParseError as e:
        print("abi_manifest: %s" % e, file=sys.stderr)
        return 2
    if not args.compare:
        print("\n".join(lines))
        return 0
    with open(args.compare) as f:
        theirs = [l.rstrip("\n") for l in f if l.strip()]
    report = compare(lines, theirs, args.wrapper)
    if report:
        print(report)
        return 1
    print("%s matches seat.h: %d declarations (%s)" % (args.wrapper, len(lines), args.header))
    return 0


if __name__ == "__main__":
    sys.exit(main())
