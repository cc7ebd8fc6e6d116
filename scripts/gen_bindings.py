#!/usr/bin/env python3
"""Generates, from include/umesh.h (itself generated from src/ffi by cbindgen):

  include/umesh_c.f90   the Fortran 2003 module `umesh_c`: every constant, every struct as a
                        bind(C) derived type, and a bind(C) interface for every function
  docs/API.md           the API reference: every function with its comment, every struct

Both are committed; scripts/test.sh regenerates them and fails when they differ, so neither
can miss a function of the header. Usage: python3 scripts/gen_bindings.py [--check]
"""
import re
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
header = (root / "include" / "umesh.h").read_text()


def clean_comment(c):
    lines = []
    for line in c.splitlines():
        line = line.strip()
        line = re.sub(r"^/\*\*?", "", line)
        line = re.sub(r"\*/$", "", line)
        line = re.sub(r"^\* ?", "", line)
        lines.append(line.rstrip())
    while lines and not lines[0]:
        lines.pop(0)
    while lines and not lines[-1]:
        lines.pop()
    return lines


# Items in header order: (comment, declaration), for the comments at file level only.
items = []
i = 0
while True:
    c = header.find("/**", i)
    if c < 0:
        break
    ce = header.index("*/", c) + 2
    comment = clean_comment(header[c:ce])
    j = ce
    while header[j].isspace():
        j += 1
    if header.startswith("#define", j):
        e = header.index("\n", j)
        items.append((comment, header[j:e]))
        i = e
        continue
    # The declaration runs to the next ';' outside braces, skipping the comments inside.
    depth, k = 0, j
    while k < len(header):
        if header.startswith("/*", k):
            k = header.index("*/", k) + 2
            continue
        ch = header[k]
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif ch == ";" and depth == 0:
            break
        k += 1
    items.append((comment, header[j : k + 1]))
    i = k + 1

defines = []  # (name, value, comment)
enums = []  # (name, [(variant, value, comment)])
structs = []  # (name, [(ctype, field, comment)], comment)
opaque = []
functions = []  # (ret, name, [(ctype, arg)], comment, text)

for comment, decl in items:
    d = decl.strip()
    if d.startswith("#define"):
        _, name, value = d.split(None, 2)
        defines.append((name, value.strip(), comment))
    elif d.startswith("typedef enum"):
        name = re.search(r"}\s*(\w+)\s*;", d).group(1)
        body = d[d.index("{") + 1 : d.rindex("}")]
        variants = []
        for vm in re.finditer(r"(/\*\*.*?\*/)?\s*(\w+)\s*=\s*(-?\d+)", body, re.S):
            variants.append((vm.group(2), vm.group(3), clean_comment(vm.group(1) or "")))
        enums.append((name, variants, comment))
    elif d.startswith("typedef struct") and "{" in d:
        name = re.search(r"}\s*(\w+)\s*;", d).group(1)
        body = d[d.index("{") + 1 : d.rindex("}")]
        fields = []
        for fm in re.finditer(r"(/\*\*.*?\*/)\s*([^;]+);", body, re.S):
            text = " ".join(fm.group(2).split())
            fp = re.match(r"(.*)\(\*(\w+)\)\((.*)\)", text)
            if fp:
                fields.append(("funptr", fp.group(2), clean_comment(fm.group(1))))
            else:
                fmatch = re.match(r"(.*?)(\w+)(\[\d+\])?$", text)
                if not fmatch:
                    raise SystemExit(f"gen_bindings: cannot read the field {text!r} of {name}")
                ctype = fmatch.group(1).strip() + (fmatch.group(3) or "")
                fields.append((ctype, fmatch.group(2), clean_comment(fm.group(1))))
        structs.append((name, fields, comment))
    elif d.startswith("typedef struct"):
        opaque.append((d.split()[2], comment))
    elif d.startswith("typedef"):
        m = re.match(r"typedef\s+(\w+)\s+(\w+);", d)
        defines.append((m.group(2), "typedef " + m.group(1), comment))
    elif "(" in d:
        text = " ".join(d.rstrip(";").split())
        m = re.match(r"(.*?)(\w+)\((.*)\)$", text)
        if not m:
            raise SystemExit(f"gen_bindings: cannot read the declaration {text!r}")
        ret, name, args = m.group(1).strip(), m.group(2), m.group(3)
        arglist = []
        if args.strip() and args.strip() != "void":
            for a in args.split(","):
                a = a.strip()
                am = re.match(r"(.*?)(\w+)$", a)
                arglist.append((am.group(1).strip(), am.group(2)))
        functions.append((ret, name, arglist, comment, text))

typedef_int = {n for n, v, _ in defines if v.startswith("typedef int32_t")}

# ---------------------------------------------------------------- Fortran


def f_scalar(ctype):
    t = ctype.replace("const ", "").strip()
    if t in ("int32_t",) or t in typedef_int:
        return "integer(c_int32_t)"
    if t == "int64_t":
        return "integer(c_int64_t)"
    if t == "uint64_t":
        return "integer(c_int64_t)"  # Fortran has no unsigned type; the bits are the same
    if t == "double":
        return "real(c_double)"
    if t.startswith("enum "):
        return "integer(c_int)"
    return None


def f_field(ctype):
    am = re.match(r"(.*)\[(\d+)\]$", ctype)
    if am:
        return f_field(am.group(1)) + f", dimension({am.group(2)})"
    if ctype == "funptr":
        return "type(c_funptr)"
    if "*" in ctype:
        return "type(c_ptr)"
    s = f_scalar(ctype)
    if s:
        return s
    raise SystemExit(f"gen_bindings: no Fortran type for field type {ctype!r}")


def wrap(line, indent):
    """Free-form Fortran lines of at most 100 characters, continued with '&'."""
    out = []
    while len(line) > 100:
        cut = line.rfind(", ", 0, 96)
        if cut < 0:
            break
        out.append(line[: cut + 1] + " &")
        line = " " * (indent + 4) + line[cut + 2 :]
    out.append(line)
    return out


def comment_lines(lines, indent):
    return [(" " * indent + "! " + l).rstrip() for l in lines]


f = []
f.append("! Generated by scripts/gen_bindings.py from include/umesh.h; do not edit.")
f.append("! SPDX-License-Identifier: MIT OR Apache-2.0")
f.append("!")
f.append("! The C ABI of umesh for Fortran 2003: every constant, every struct of the header as a")
f.append("! bind(C) derived type, and one bind(C) interface per C function, with the C names.")
f.append("! Pointers are type(c_ptr) passed by value (c_loc of an array, c_null_ptr for NULL), so")
f.append("! indices are 0-based here as in C. Module `umesh` (umesh.f90) builds the Fortran-array,")
f.append("! 1-based procedures on top of this one.")
f.append("module umesh_c")
f.append("  use, intrinsic :: iso_c_binding")
f.append("  implicit none")
f.append("  public")
f.append("")
for name, value, comment in defines:
    if value.startswith("typedef"):
        continue
    f.extend(comment_lines(comment, 2))
    f.append(f"  integer(c_int32_t), parameter :: {name} = {value}")
for name, variants, comment in enums:
    f.extend(comment_lines(comment, 2))
    for v, val, c in variants:
        f.extend(comment_lines(c, 2))
        f.append(f"  integer(c_int), parameter :: {v} = {val}")
f.append("")
for name, fields, comment in structs:
    f.extend(comment_lines(comment, 2))
    f.append(f"  type, bind(C) :: {name}")
    for ctype, field, c in fields:
        f.extend(comment_lines(c, 4))
        f.extend(wrap(f"    {f_field(ctype)} :: {field}", 4))
    f.append(f"  end type {name}")
    f.append("")
f.append("  interface")
for ret, name, args, comment, text in functions:
    f.append("")
    f.extend(comment_lines(["C: " + text + ";"], 4))
    names = ", ".join(a for _, a in args)
    if ret == "void":
        head = f"    subroutine {name}({names}) bind(C, name=\"{name}\")"
    else:
        head = f"    function {name}({names}) bind(C, name=\"{name}\")"
    f.extend(wrap(head, 4))
    f.append("      import")
    f.append("      implicit none")
    for ctype, a in args:
        if "*" in ctype:
            f.append(f"      type(c_ptr), value :: {a}")
        else:
            s = f_scalar(ctype)
            if not s:
                raise SystemExit(f"gen_bindings: no Fortran type for argument {ctype!r} of {name}")
            f.append(f"      {s}, value :: {a}")
    if ret != "void":
        if "*" in ret:
            f.append(f"      type(c_ptr) :: {name}")
        elif ret.startswith("struct "):
            f.append(f"      type({ret.split()[1]}) :: {name}")
        else:
            f.append(f"      {f_scalar(ret)} :: {name}")
        f.append(f"    end function {name}")
    else:
        f.append(f"    end subroutine {name}")
f.append("  end interface")
f.append("end module umesh_c")
fortran = "\n".join(f) + "\n"

# ---------------------------------------------------------------- API.md

md = []
md.append("# umesh C API reference")
md.append("")
md.append("Generated by `scripts/gen_bindings.py` from `include/umesh.h`; do not edit. The")
md.append("conventions (status codes, ownership, the last error, threads) are in the header's")
md.append("opening comment; every function below says its own. The C++ wrapper is")
md.append("`include/umesh.hpp`; the Fortran modules are `include/umesh_c.f90` (these functions, as")
md.append("bind(C) interfaces) and `include/umesh.f90` (Fortran arrays, 1-based).")
md.append("")
md.append("## Functions")
md.append("")
for ret, name, args, comment, text in functions:
    md.append(f"### `{name}`")
    md.append("")
    md.append("```c")
    md.append(text + ";")
    md.append("```")
    md.append("")
    md.extend(comment)
    md.append("")
md.append("## Types")
md.append("")
for name, comment in opaque:
    md.append(f"### `{name}` (opaque handle)")
    md.append("")
    md.extend(comment)
    md.append("")
for name, fields, comment in structs:
    md.append(f"### `{name}`")
    md.append("")
    md.extend(comment)
    md.append("")
    md.append("| field | type | meaning |")
    md.append("|---|---|---|")
    for ctype, field, c in fields:
        md.append(f"| `{field}` | `{ctype}` | {' '.join(c).replace('|', '/')} |")
    md.append("")
for name, variants, comment in enums:
    md.append(f"### `{name}`")
    md.append("")
    md.extend(comment)
    md.append("")
    md.append("| value | name | meaning |")
    md.append("|---|---|---|")
    for v, val, c in variants:
        md.append(f"| {val} | `{v}` | {' '.join(c)} |")
    md.append("")
md.append("## Constants")
md.append("")
md.append("| name | value | meaning |")
md.append("|---|---|---|")
for name, value, comment in defines:
    md.append(f"| `{name}` | `{value}` | {' '.join(comment).replace('|', '/')} |")
md.append("")
api = "\n".join(md)

outputs = {root / "include" / "umesh_c.f90": fortran, root / "docs" / "API.md": api}
if "--check" in sys.argv:
    stale = [str(p.relative_to(root)) for p, text in outputs.items() if not p.exists() or p.read_text() != text]
    if stale:
        print("stale (run python3 scripts/gen_bindings.py and commit): " + ", ".join(stale), file=sys.stderr)
        sys.exit(1)
    print(f"current: {len(functions)} functions, {len(structs)} structs")
else:
    for p, text in outputs.items():
        p.write_text(text)
    print(f"wrote {len(functions)} functions, {len(structs)} structs")
