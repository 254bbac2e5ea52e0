"""Vehicle files (TOML), read by ``Vehicle.from_toml`` and ``wheelrail run
--vehicle FILE``; docs/vehicle.md describes them.  Either a builder table
(its keys are the builder's keywords, wheelrail.vehicle.Vehicle.wheels,
.bogie, .two_bogies; missing keys take the defaults):

    name = "bogie"             # optional
    [bogie]                    # or [wheels] (offsets = [...]) or [two_bogies]
    spacing = 2.5              # m
    primary_stiffness = 1.2e6  # N/m per wheel

or the matrix form (what ``Vehicle.to_toml`` writes):

    name = "my vehicle"
    dofs = ["wheel 0", "frame"]
    mass = [[800.0, 0.0], [0.0, 1300.0]]        # kg (kg m^2 for rotations)
    damping = [[1.5e4, -1.5e4], [-1.5e4, 1.5e4]] # N s/m
    stiffness = [[1.2e6, -1.2e6], [-1.2e6, 1.2e6]]  # N/m
    force = [7845.32, 62154.68]                 # N, static (gravity, dead loads)

    [[wheel]]                  # one per wheel
    dof = "wheel 0"            # a name from dofs
    offset = 0.0               # m along the rail (larger = further ahead)
    hertz = 1.186e11           # N/m^1.5, optional (default the publication's)

Unknown, missing and mistyped keys and bad values are WrValueError naming
the file, the line and the key.
"""
from __future__ import annotations

import re
import tomllib

import numpy as np

from . import errors, inputfile
from ._native import lib
from .trackfile import read_bytes, show, toml_string
from .vehicle import BUILDERS, DEFAULTS, Vehicle, builder_keys

MATRIX_KEYS = ("dofs", "mass", "damping", "stiffness", "force")
WHEEL_KEYS = {"dof", "offset", "hertz"}
UNITS = {"mass": "kg (kg m^2 for rotations)", "damping": "N s/m (N m s for rotations)",
         "stiffness": "N/m (N m for rotations)", "force": "N, static (gravity, dead loads)"}

_HEADER = re.compile(r"^[ \t]*(\[\[?)[ \t]*([A-Za-z0-9_.-]+)[ \t]*\]\]?[ \t]*(#.*)?$")
_KEY = re.compile(r"^[ \t]*([A-Za-z0-9_-]+)[ \t]*=")


def key_lines(text: str) -> dict:
    """{"table.key" or "table[i].key" or "key": line number (1-based)} of
    the keys of a TOML text, and {"[table]": line} of its headers, for
    messages (the text is valid TOML when this is called)."""
    out, table, counts = {}, "", {}
    for n, line in enumerate(text.split("\n"), 1):
        m = _HEADER.match(line)
        if m:
            name = m.group(2)
            if m.group(1) == "[[":
                counts[name] = counts.get(name, -1) + 1
                table = f"{name}[{counts[name]}]"
            else:
                table = name
            out.setdefault(f"[{table}]", n)
            continue
        m = _KEY.match(line)
        if m:
            out.setdefault(f"{table}.{m.group(1)}" if table else m.group(1), n)
    return out


class _Reader:
    def __init__(self, where, text):
        self.where, self.lines = where, key_lines(text)

    def fail(self, key, message):
        line = self.lines.get(key) or self.lines.get(f"[{key}]")
        at = f"{self.where}:{line}" if line else self.where
        raise errors.WrValueError(f"{at}: {message}", lib.WR_EINVAL)

    def wrap(self, key, call):
        """call(), with a WrValueError from the Vehicle checks given the
        line of `key` (their message names the parameter)."""
        try:
            return call()
        except errors.WrValueError as e:
            self.fail(key, str(e))


def _number_or_list(r, key, v):
    ok = lambda x: isinstance(x, (int, float)) and not isinstance(x, bool)  # noqa: E731
    if ok(v) or (isinstance(v, list) and v and all(ok(x) for x in v)):
        return v
    r.fail(key, f"{key} = {show(repr(v))}: expected a number or an array of numbers")


def parse_vehicle(text, where: str = "<vehicle>") -> Vehicle:
    """A Vehicle from the text (str or bytes) of a vehicle file."""
    raw = inputfile.decode(bytes(text), "vehicle file", where) \
        if isinstance(text, (bytes, bytearray)) else text
    try:
        data = tomllib.loads(raw)
    except tomllib.TOMLDecodeError as e:
        raise errors.WrValueError(f"{where}: {e}", lib.WR_EINVAL) from None
    r = _Reader(where, raw)
    name = data.get("name")
    if name is not None and not isinstance(name, str):
        r.fail("name", f"name = {show(repr(name))}: expected a string")
    forms = [k for k in BUILDERS if k in data] + (["matrices"] if any(k in data for k in MATRIX_KEYS)
                                                    else [])
    if len(forms) != 1:
        r.fail("", "expected exactly one of the tables [" + "], [".join(BUILDERS)
               + "] or the matrix form (" + ", ".join(MATRIX_KEYS) + ", [[wheel]])"
               + (f"; found {', '.join(forms)}" if forms else "")
               + "".join(f"; unknown key {show(k)}" for k in data
                         if not forms and k not in ("name", "wheel")))
    form = forms[0]
    allowed = {"name", form} if form != "matrices" else {"name", "wheel", *MATRIX_KEYS}
    for k in data:
        if k not in allowed:
            r.fail(k if k in r.lines else f"[{k}]" if f"[{k}]" in r.lines else "",
                   f"unknown key {show(k)} (the {form} form takes "
                   + ", ".join(sorted(allowed)) + ")")
    if form != "matrices":
        tab = data[form]
        if not isinstance(tab, dict):
            r.fail(form, f"{form} must be a table ([{form}])")
        keys = builder_keys(form)
        for k, v in tab.items():
            if k not in keys:
                r.fail(f"{form}.{k}", f"unknown key {form}.{show(k)} (expected "
                       + ", ".join(keys) + ")")
            if k != "car_body":
                _number_or_list(r, f"{form}.{k}", v)
        # the first bad key in file order carries the line
        for k in tab:
            try:
                BUILDERS[form](**{k: tab[k]})
            except errors.WrValueError as e:
                r.fail(f"{form}.{k}", f"[{form}] {e}")
            except TypeError:
                pass
        return r.wrap(f"[{form}]", lambda: BUILDERS[form](**tab, name=name))
    missing = [k for k in MATRIX_KEYS if k not in data]
    if missing:
        r.fail("", f"missing key(s) of the matrix form: {', '.join(missing)}")
    wheels = data.get("wheel")
    if not isinstance(wheels, list) or not wheels or not all(isinstance(w, dict) for w in wheels):
        r.fail("wheel", "expected one or more [[wheel]] tables (dof, offset, hertz)")
    for i, w in enumerate(wheels):
        for k in w:
            if k not in WHEEL_KEYS:
                r.fail(f"wheel[{i}].{k}", f"unknown key wheel[{i}].{show(k)} (expected dof, "
                       "offset, hertz)")
        for k in ("dof", "offset"):
            if k not in w:
                r.fail(f"[wheel[{i}]]", f"wheel[{i}]: missing key {k}")
        if not isinstance(w["dof"], (str, int)) or isinstance(w["dof"], bool):
            r.fail(f"wheel[{i}].dof", f"wheel[{i}].dof = {show(repr(w['dof']))}: expected a "
                   "dof name")
    for k in MATRIX_KEYS[1:]:
        _matrix_type(r, k, data[k], 1 if k == "force" else 2)
    dofs = data["dofs"]
    n = len(dofs) if isinstance(dofs, list) else 0
    args = {k: data[k] for k in MATRIX_KEYS}
    # check piecewise so a message carries the line of its key
    r.wrap("dofs", lambda: Vehicle(np.eye(max(n, 1)), np.zeros((max(n, 1),) * 2),
                                   np.zeros((max(n, 1),) * 2), np.zeros(max(n, 1)),
                                   dofs, [0], [0.0]))
    for k in ("mass", "damping", "stiffness", "force"):
        trial = {"mass": np.eye(n), "damping": np.zeros((n, n)), "stiffness": np.zeros((n, n)),
                 "force": np.zeros(n)}
        trial[k] = data[k]
        r.wrap(k, lambda: Vehicle(trial["mass"], trial["damping"], trial["stiffness"],
                                  trial["force"], dofs, [0], [0.0]))
    for i, w in enumerate(wheels):
        for k in ("dof", "offset", "hertz"):
            if k in w:
                one = {"dof": 0, "offset": 0.0, "hertz": DEFAULTS["hertz"], k: w[k]}
                r.wrap(f"wheel[{i}].{k}", lambda: Vehicle(
                    np.eye(n), np.zeros((n, n)), np.zeros((n, n)), np.zeros(n), dofs,
                    [one["dof"]], [one["offset"]], [one["hertz"]]))
    return r.wrap("[wheel[0]]", lambda: Vehicle(
        args["mass"], args["damping"], args["stiffness"], args["force"], dofs,
        [w["dof"] for w in wheels], [w["offset"] for w in wheels],
        [w.get("hertz", DEFAULTS["hertz"]) for w in wheels], name))


def _matrix_type(r, key, value, ndim):
    num = lambda x: isinstance(x, (int, float)) and not isinstance(x, bool)  # noqa: E731
    ok = isinstance(value, list) and (all(num(x) for x in value) if ndim == 1 else
                                      all(isinstance(row, list) and all(num(x) for x in row)
                                          for row in value))
    if not ok:
        r.fail(key, f"{key}: expected " + ("an array of numbers" if ndim == 1 else
                                           "an array of rows of numbers"))


def load_vehicle(path) -> Vehicle:
    """Read a vehicle file (see parse_vehicle); messages start with the path."""
    return parse_vehicle(read_bytes(path, "vehicle file"), str(path))


def _row(values):
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


def dump_vehicle(v: Vehicle) -> str:
    """The vehicle as TOML in the matrix form (reads back to an equal vehicle)."""
    lines = [f"name = {toml_string(v.name)}",
             "dofs = [" + ", ".join(toml_string(d) for d in v.dofs) + "]"]
    for k in ("mass", "damping", "stiffness"):
        a = getattr(v, k)
        lines.append(f"{k} = [  # {UNITS[k]}")
        lines += [f"  {_row(row)}," for row in a]
        lines.append("]")
    lines.append(f"force = {_row(v.force)}  # {UNITS['force']}")
    for d, a, h in zip(v.wheel_dofs, v.offsets, v.hertz):
        lines += ["", "[[wheel]]", f"dof = {toml_string(v.dofs[d])}",
                  f"offset = {a!r}  # m along the rail", f"hertz = {h!r}  # N/m^1.5"]
    return "\n".join(lines) + "\n"
