"""Check libwr.f90 against the C headers: a drift in a struct, a prototype
or a constant fails (make test-fortran).

Read both sides (the headers with libwr/tools/wrapi.py, the module with the
small reader below, which knows the layout libwr.f90 is written in) and
require:
  - coverage: every function of wr.h, wr_contact.h, wr_source.h and wr_train.h, the kernel and grid
    functions (wr_kernel_*, wr_grid_*) of wr_green.h / wr_kernel.h, every
    struct they take, every enum constant of wr.h, wr_contact.h and wr_source.h and the
    integer macros the module uses;
  - structs: the same fields in the same order, each of the interoperable
    Fortran type of the C type (double -> real(c_double), int ->
    integer(c_int), size_t -> integer(c_size_t), T -> type(T), pointers ->
    type(c_ptr)) with the same array length;
  - functions: bind(c) to the same name, the same parameter names in the
    same order, scalars by value, handles as type(c_ptr), value, other
    pointers either by reference with a matching type and intent (const ->
    intent(in), else out/inout) or as type(c_ptr), value (nullable), and
    the matching result (void -> subroutine, pointer -> type(c_ptr));
  - constants: each WR_* parameter has the C value.
With --sizes BUILD_DIR it also compiles a C and a Fortran program that
print sizeof / c_sizeof of every struct and compares the two.

Usage: python3 libwr/fortran/check_interface.py [--sizes DIR] [MODULE.f90]
"""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "libwr", "tools"))
import wrapi  # noqa: E402

SCALAR = {"double": "real(c_double)", "int": "integer(c_int)", "size_t": "integer(c_size_t)",
          "uint64_t": "integer(c_int64_t)", "char": "character(kind=c_char)"}


# ------------------------------------------------------------ Fortran side
class FDecl:
    def __init__(self, spec, attrs, name, dims):
        self.spec, self.attrs, self.name, self.dims = spec, attrs, name, dims

    def intent(self):
        for a in self.attrs:
            m = re.fullmatch(r"intent\((in|out|inout)\)", a)
            if m:
                return m.group(1)
        return None


def split_top(text, sep=","):
    out, depth, cur = [], 0, ""
    for ch in text:
        depth += ch == "("
        depth -= ch == ")"
        if ch == sep and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += ch
    out.append(cur)
    return [s.strip() for s in out if s.strip()]


def logical_lines(path):
    with open(path, encoding="utf-8") as f:
        raw = f.read().splitlines()
    lines, cur = [], ""
    for l in raw:
        l = re.sub(r"!.*$", "", l) if '"' not in l else l  # no '!' inside our strings
        l = l.strip()
        if l.endswith("&"):
            cur += l[:-1] + " "
            continue
        cur += l
        if cur.strip():
            lines.append(" ".join(cur.split()).lower() if "bind(c" not in cur
                         else " ".join(cur.split()))
        cur = ""
    return lines


def parse_decl(line):
    """'real(c_double), intent(in) :: x(*), y' -> [FDecl]."""
    head, _, names = line.partition("::")
    parts = split_top(head)
    spec, attrs = parts[0].replace(" ", "").lower(), [a.replace(" ", "").lower() for a in parts[1:]]
    out = []
    for n in split_top(names):
        m = re.fullmatch(r"(\w+)\s*(?:\((.*)\))?(?:\s*=\s*(.*))?", n)
        dims = [d.strip() for d in m.group(2).split(",")] if m.group(2) else []
        d = FDecl(spec, attrs, m.group(1).lower(), dims)
        d.value = m.group(3)
        out.append(d)
    return out


def parse_module(path):
    lines = logical_lines(path)
    types, procs, params = {}, {}, {}
    i = 0
    while i < len(lines):
        l = lines[i]
        low = l.lower()
        if low == "contains":  # the helper procedures: not part of the binding
            break
        m = re.fullmatch(r"type\s*,\s*bind\(c\)\s*::\s*(\w+)", low)
        if m:
            fields, i = [], i + 1
            while not lines[i].lower().startswith("end type"):
                fields += parse_decl(lines[i])
                i += 1
            types[m.group(1)] = fields
        m = re.fullmatch(r"(function|subroutine)\s+(\w+)\s*\((.*?)\)\s*bind\(c,\s*name=\"(\w+)\"\)", l,
                         re.I)
        if m:
            kind, name, args, cname = m.group(1).lower(), m.group(2).lower(), m.group(3), m.group(4)
            decls, i = {}, i + 1
            while not lines[i].lower().startswith("end " + kind):
                if "::" in lines[i] and not lines[i].lower().startswith("import"):
                    for d in parse_decl(lines[i]):
                        decls[d.name] = d
                i += 1
            procs[name] = dict(kind=kind, cname=cname, args=[a.strip().lower() for a in args.split(",")
                                                              if a.strip()], decls=decls)
        if "parameter" in low and "::" in low:
            for d in parse_decl(l):
                params[d.name.upper()] = int(d.value)
        i += 1
    return types, procs, params


# ------------------------------------------------------------ the checks
def required_functions():
    inc = wrapi.INCLUDE
    fns = wrapi.functions([os.path.join(inc, h)
                           for h in ("wr.h", "wr_contact.h", "wr_source.h", "wr_train.h")])
    for h in ("wr_green.h", "wr_kernel.h"):
        p = os.path.join(inc, h)
        if os.path.exists(p):
            fns += [f for f in wrapi.functions([p]) if f.name.startswith(("wr_kernel_", "wr_grid_"))]
    return fns


def expect_spec(base, structs, opaque, enums):
    if base in structs:
        return f"type({base})"
    if base in opaque:
        return "type(c_ptr)"
    if base in enums:
        return "integer(c_int)"
    return SCALAR.get(base)


def check(module):
    errors = []
    ftypes, fprocs, fparams = parse_module(module)
    structs, opaque = wrapi.structs(), set(wrapi.handles())
    enum_types = set(wrapi.enums())
    consts = {k: v for vals in wrapi.enums().values() for k, v in vals.items()}
    consts.update(wrapi.defines())

    def dims_match(cdims, fdims, what):
        if len(cdims) != len(fdims):
            errors.append(f"{what}: C dimensions {cdims}, Fortran {fdims}")
            return
        for c, f in zip(cdims, fdims):
            cv = consts.get(c, None) if not c.isdigit() else int(c)
            fv = fparams.get(f.upper(), None) if not f.isdigit() else int(f)
            if f != "*" and (cv is None or cv != fv):
                errors.append(f"{what}: C length {c} = {cv}, Fortran {f} = {fv}")

    # functions
    fns = required_functions()
    cby = {f.name: f for f in wrapi.functions()}
    for fn in fns:
        if fn.name not in fprocs:
            errors.append(f"{fn.name}: declared in the headers, missing from the module")
    needed_structs = set()
    for name, pr in fprocs.items():
        fn = cby.get(name)
        if fn is None:
            errors.append(f"{name}: in the module but no header declares it")
            continue
        if pr["cname"] != fn.name:
            errors.append(f"{name}: bound to C name {pr['cname']!r}")
        cargs = [p.name.lower() for p in fn.params]
        if pr["args"] != cargs:
            errors.append(f"{name}: parameters ({', '.join(pr['args'])}), C has ({', '.join(cargs)})")
            continue
        for p in fn.params:
            d = pr["decls"].get(p.name.lower())
            what = f"{name}({p.name})"
            if d is None:
                errors.append(f"{what}: not declared")
                continue
            spec = expect_spec(p.base, structs, opaque, enum_types)
            if p.base in structs:
                needed_structs.add(p.base)
            byref = p.pointers or p.dims
            if not byref:
                if spec is None or d.spec != spec or "value" not in d.attrs:
                    errors.append(f"{what}: C {p.ctype} wants {spec}, value; got {d.spec} {d.attrs}")
            elif d.spec == "type(c_ptr)" and "value" in d.attrs:
                pass  # nullable pointer passed as c_ptr: always interoperable
            elif p.base in opaque:
                errors.append(f"{what}: handle {p.ctype} wants type(c_ptr), value")
            elif p.pointers > 1 or spec is None or d.spec != spec or "value" in d.attrs:
                errors.append(f"{what}: C {p.ctype} * wants {spec} by reference; got {d.spec} {d.attrs}")
            else:
                want = ("in",) if p.const else ("out", "inout")
                if d.intent() not in want:
                    errors.append(f"{what}: C {'const ' if p.const else ''}pointer wants intent"
                                  f"({'/'.join(want)}), got {d.intent()}")
                if p.dims:
                    dims_match(p.dims, d.dims, what)
        ret = fn.ret
        if ret.base == "void" and not ret.pointers:
            if pr["kind"] != "subroutine":
                errors.append(f"{name}: returns void in C: must be a subroutine")
        else:
            r = pr["decls"].get(name)
            spec = "type(c_ptr)" if ret.pointers else expect_spec(ret.base, structs, opaque, enum_types)
            if ret.base in structs and not ret.pointers:
                needed_structs.add(ret.base)
            if pr["kind"] != "function" or r is None or r.spec != spec:
                errors.append(f"{name}: C returns {ret.ctype}: want a function of {spec}, got "
                              f"{pr['kind']} {r.spec if r else None}")

    # structs (and the structs they contain)
    todo = sorted(needed_structs | set(ftypes))
    seen = set()
    while todo:
        s = todo.pop()
        if s in seen:
            continue
        seen.add(s)
        if s not in structs:
            errors.append(f"type {s}: no C struct of that name")
            continue
        if s not in ftypes:
            errors.append(f"struct {s}: used by the bound functions, missing from the module")
            continue
        cf, ff = structs[s], ftypes[s]
        if [c.name.lower() for c in cf] != [f.name for f in ff]:
            errors.append(f"struct {s}: fields ({', '.join(c.name for c in cf)}), module has "
                          f"({', '.join(f.name for f in ff)})")
            continue
        for c, f in zip(cf, ff):
            what = f"{s}.{c.name}"
            spec = "type(c_ptr)" if c.pointers else expect_spec(c.base, structs, opaque, enum_types)
            if c.base in structs and not c.pointers:
                todo.append(c.base)
            if f.spec != spec:
                errors.append(f"{what}: C {c.ctype} wants {spec}, module has {f.spec}")
            dims_match(c.dims, f.dims, what)

    # constants
    inc = wrapi.INCLUDE
    req = {k for vals in wrapi.enums([os.path.join(inc, h) for h in ("wr.h", "wr_contact.h",
                                                                      "wr_source.h")]).values()
           for k in vals}
    req |= {"WR_ERRMSG_SIZE", "WR_ATTACHMENT_MAX_PARAMS"}
    for k in sorted(req - set(fparams)):
        errors.append(f"{k}: C constant missing from the module")
    for k, v in sorted(fparams.items()):
        if k not in consts:
            errors.append(f"{k}: module parameter with no C constant of that name")
        elif consts[k] != v:
            errors.append(f"{k}: module says {v}, C says {consts[k]}")
    return errors, sorted(seen & set(ftypes)), len(fprocs)


def check_sizes(module, types, outdir):
    """sizeof in C == c_sizeof in Fortran for every bound struct."""
    os.makedirs(outdir, exist_ok=True)
    c = os.path.join(outdir, "sizes_c.c")
    f = os.path.join(outdir, "sizes_f.f90")
    with open(c, "w") as h:
        h.write('#include <stdio.h>\n#include "wr.h"\nint main(void)\n{\n')
        for t in types:
            h.write(f'    printf("{t} %zu\\n", sizeof({t}));\n')
        h.write("    return 0;\n}\n")
    with open(f, "w") as h:
        h.write("program sizes\n  use libwr\n  implicit none\n")
        for t in types:
            h.write(f"  type({t}) :: v_{t}\n")
        for t in types:
            h.write(f"  print '(a, 1x, i0)', '{t}', c_sizeof(v_{t})\n")
        h.write("end program sizes\n")
    cc = os.environ.get("CC", "cc")
    fc = os.environ.get("FC", "gfortran")
    subprocess.run([cc, "-std=c99", "-I", wrapi.INCLUDE, c, "-o", c[:-2]], check=True)
    subprocess.run([fc, "-std=f2008", "-J", outdir, module, f, "-o", f[:-4]], check=True)
    got_c = subprocess.run([c[:-2]], capture_output=True, text=True, check=True).stdout.split()
    got_f = subprocess.run([f[:-4]], capture_output=True, text=True, check=True).stdout.split()
    errors = []
    for (tc, sc), (tf, sf) in zip(zip(got_c[::2], got_c[1::2]), zip(got_f[::2], got_f[1::2])):
        if tc != tf or sc != sf:
            errors.append(f"sizeof({tc}) = {sc} in C, c_sizeof = {sf} in Fortran")
    return errors


def main(argv):
    args = argv[1:]
    sizes = None
    if args[:1] == ["--sizes"]:
        sizes, args = args[1], args[2:]
    module = args[0] if args else os.path.join(HERE, "libwr.f90")
    errors, types, nproc = check(module)
    if sizes and not errors:
        errors += check_sizes(module, types, sizes)
    for e in errors:
        print(f"FAIL {os.path.relpath(module)}: {e}")
    if errors:
        return 1
    print(f"ok   {os.path.relpath(module)}: {nproc} functions, {len(types)} structs and the constants "
          f"match the headers{' (sizes compiled and compared)' if sizes else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
