"""Named model parameters: how sensitivity studies and fits address a number
of a track (rail, bay, attachments) or of the wheel, read it and set it.

Names (all SI, see ``wr.Rail``, ``wr.Wheel`` and the attachment table):

    rail.E  rail.G  rail.kappa  rail.rho  rail.area  rail.second_moment  rail.eta
    bay                     the cell length; attachment positions scale with it
                            (a mid-bay damper stays at mid-bay)
    <kind>.<param>          that parameter of every attachment of the kind,
                            e.g. sleeper.k_pad, damper.m1 (kinds and parameter
                            names from the C attachment table, KIND_FIELDS)
    <kind>[i].<param>       the i-th attachment of that kind only (x order)
    <param>                 short form when exactly one kind of the track has
                            that parameter, e.g. k_pad, eta_ballast, m1
    <kind>.<law param><spring>   a parameter of a spring's damping law, e.g.
                            sleeper.tau_pad, damper.c1, sleeper.alpha_ballast;
                            prony columns: sleeper.k_branch_pad scales every
                            strength (its value: their sum), sleeper.tau_branch_pad
                            every relaxation time (its value: their geometric mean)

A spring's stiffness (sleeper.k_pad, rail.E) scales the whole spring: the
stiffnesses of its law too (k_inf, the branch strengths), so that a causal
law keeps its shape and its passivity (k_inf >= k).
    wheel.mass  wheel.hertz  wheel.load     the moving wheel (run quantities)

A parameter set is applied to a ``Point``: a track and the wheel fields of
a ``wr.Case`` (mass, Hertz constant, load), so that static quantities and
moving-wheel runs see the same model.
"""
from __future__ import annotations

import dataclasses
import math
import re

from .checks import invalid

from .laws import LAW_COLUMNS, LAW_PARAMS, Law
from .track import KIND_FIELDS, KIND_SPRINGS, RAIL_SCALARS, Rail, Track, spring_names

__all__ = ["RAIL", "WHEEL", "Parameter", "parse", "parse_list", "names_of", "get", "apply"]

RAIL = RAIL_SCALARS
#: wheel parameter -> wr.Case field
WHEEL = {"mass": "wheel_mass", "hertz": "hertz", "load": "load"}

_ATT = re.compile(r"^([a-z_]+)(?:\[(\d+)\])?\.([A-Za-z_0-9]+)$")


@dataclasses.dataclass(frozen=True)
class Parameter:
    """One addressed parameter: ``group`` is "rail", "bay", "wheel" or an
    attachment kind; ``field`` the name within it; ``index`` the attachment
    of that kind (None: all of them)."""

    group: str
    field: str
    index: int | None = None

    @property
    def name(self) -> str:
        if self.group == "bay":
            return "bay"
        idx = "" if self.index is None else f"[{self.index}]"
        return f"{self.group}{idx}.{self.field}"

    def __str__(self):
        return self.name


def _law_fields(att) -> dict:
    """{field: (spring, law parameter or column)} of att's non-hysteretic laws."""
    out = {}
    for spring, law in att.laws:
        suffix = KIND_SPRINGS[att.kind][spring_names(att.kind).index(spring)]
        for n in LAW_PARAMS[law.name] + LAW_COLUMNS[law.name]:
            out[n + suffix] = (spring, n)
    return out


def _fields(att) -> tuple:
    return tuple(KIND_FIELDS[att.kind]) + tuple(_law_fields(att))


def _law_value(law: Law, name) -> float:
    if name in LAW_PARAMS[law.name]:
        return law.get(name)
    col = [b[LAW_COLUMNS[law.name].index(name)] for b in law.branches]
    if name.startswith("k"):
        return float(sum(col))
    return float(math.exp(sum(math.log(v) for v in col) / len(col)))


def _scale_law(law: Law, name, factor) -> Law:
    """law with one parameter, or one whole branch column, times factor."""
    if name in LAW_PARAMS[law.name]:
        return dataclasses.replace(law, params=tuple((n, v * factor if n == name else v)
                                                     for n, v in law.params))
    j = LAW_COLUMNS[law.name].index(name)
    return dataclasses.replace(law, branches=tuple(
        tuple(v * factor if i == j else v for i, v in enumerate(b)) for b in law.branches))


def _members(track, p):
    """Indices (in track.attachments) of the attachments that p addresses."""
    idx = [i for i, a in enumerate(track.attachments) if a.kind == p.group]
    if p.index is not None:
        if p.index >= len(idx):
            raise invalid(f"parameter {p.name}: the track has {len(idx)} {p.group} attachment(s)")
        idx = [idx[p.index]]
    if not idx:
        raise invalid(f"parameter {p.name}: the track has no {p.group} attachment")
    return idx


def parse(name, track: Track) -> Parameter:
    """The Parameter called ``name`` (see the module doc), checked against
    ``track``: unknown names and parameters the track lacks are refused."""
    if not isinstance(name, str):
        raise invalid(f"parameter {name!r}: expected a name such as 'sleeper.k_pad'")
    text = name.strip()
    if text == "bay":
        return Parameter("bay", "bay")
    if "." not in text:
        kinds = sorted({a.kind for a in track.attachments if text in _fields(a)})
        if len(kinds) != 1:
            why = "no attachment of the track has it" if not kinds else \
                f"ambiguous between {', '.join(kinds)}"
            raise invalid(f"parameter {name!r}: {why}; use kind.param, rail.X, wheel.X or bay")
        return Parameter(kinds[0], text)
    m = _ATT.match(text)
    if not m:
        raise invalid(f"parameter {name!r}: expected group.field, e.g. rail.E or sleeper.k_pad")
    group, index, field = m.group(1), m.group(2), m.group(3)
    if group == "rail":
        if field not in RAIL or index is not None:
            raise invalid(f"parameter {name!r}: rail parameters are {', '.join(RAIL)}")
        return Parameter("rail", field)
    if group == "wheel":
        if field not in WHEEL or index is not None:
            raise invalid(f"parameter {name!r}: wheel parameters are {', '.join(WHEEL)}")
        return Parameter("wheel", field)
    if group not in KIND_FIELDS:
        raise invalid(f"parameter {name!r}: {group!r} is not rail, wheel, bay or an attachment "
                      f"kind ({', '.join(KIND_FIELDS)})")
    p = Parameter(group, field, None if index is None else int(index))
    if field not in KIND_FIELDS[group]:
        laws = sorted({f for a in track.attachments if a.kind == group for f in _law_fields(a)})
        if field not in laws:
            raise invalid(f"parameter {name!r}: {group} parameters are "
                          f"{', '.join(KIND_FIELDS[group] + tuple(laws))}")
        for i in _members(track, p):
            if field not in _law_fields(track.attachments[i]):
                raise invalid(f"parameter {name!r}: a {group} of the track has no such law "
                              f"parameter (address one attachment with {group}[i])")
    _members(track, p)
    return p


def parse_list(names, track: Track) -> list:
    """Parameters from a list of names or a comma-separated string; no repeats."""
    if isinstance(names, str):
        names = [n for n in names.split(",") if n.strip()]
    out = [n if isinstance(n, Parameter) else parse(n, track) for n in names]
    if not out:
        raise invalid("params: empty; name at least one parameter")
    seen = set()
    for p in out:
        if p.name in seen:
            raise invalid(f"params: {p.name} named twice")
        seen.add(p.name)
    return out


def names_of(track: Track, wheel: bool = True) -> list:
    """Every parameter of ``track`` (rail, bay, each kind's parameters; the
    wheel's with wheel=True): what a full sensitivity study covers."""
    out = [f"rail.{f}" for f in RAIL] + ["bay"]
    for kind in dict.fromkeys(a.kind for a in track.attachments):
        if kind != "measured":  # a table, not scalars to perturb
            out += [f"{kind}.{f}" for f in KIND_FIELDS[kind]]
            same = [_law_fields(a) for a in track.attachments if a.kind == kind]
            out += [f"{kind}.{f}" for f in same[0] if all(f in o for o in same)]
    return out + ([f"wheel.{f}" for f in WHEEL] if wheel else [])


def get(p: Parameter, track: Track, case=None) -> float:
    """Current value of p (for an attachment group: the first addressed one)."""
    if p.group == "bay":
        return float(track.bay)
    if p.group == "rail":
        return float(getattr(track.rail, p.field))
    if p.group == "wheel":
        if case is None:
            return {"mass": 800.0, "hertz": 118.6e9, "load": 70e3}[p.field]
        return float(getattr(case, WHEEL[p.field]))
    att = track.attachments[_members(track, p)[0]]
    if p.field in KIND_FIELDS[att.kind]:
        return float(att.get(p.field))
    spring, name = _law_fields(att)[p.field]
    return _law_value(att.law(spring), name)


def _scaled(att, factor):
    laws, fields = dict(att.laws), _law_fields(att)
    for field, f in factor.items():
        if field in fields:
            spring, name = fields[field]
            laws[spring] = _scale_law(laws[spring], name, f)
        for spring, suffix in zip(spring_names(att.kind), KIND_SPRINGS[att.kind]):
            if field == "k" + suffix and spring in laws:  # the whole spring scales
                laws[spring] = laws[spring].scaled(stiffness=f)
    return dataclasses.replace(att, params=tuple((n, float(v * factor.get(n, 1.0)))
                                              for n, v in att.params),
                               laws=tuple((s, laws[s]) for s, _ in att.laws))


def apply(track: Track, changes, case_fields=None):
    """(new Track, wheel fields) with each (Parameter, factor) of ``changes``
    multiplied in: values scale, they are not set, so that a group of
    attachments with different values keeps its pattern.  ``case_fields`` is
    the dict of wr.Case wheel fields to update (a copy is returned)."""
    rail = track.rail
    bay = track.bay
    atts = list(track.attachments)
    wheel = dict(case_fields or {})
    for p, factor in changes:
        if p.group == "bay":
            bay = float(bay * factor)
        elif p.group == "rail":
            rail = dataclasses.replace(rail, **{p.field: float(getattr(rail, p.field) * factor)})
            if p.field == "E":  # the law of E scales with it (its moduli are in Pa)
                rail = dataclasses.replace(rail, law=rail.law.scaled(stiffness=factor))
        elif p.group == "wheel":
            key = WHEEL[p.field]
            wheel[key] = float(wheel.get(key, get(p, track)) * factor)
        else:
            for i in _members(track, p):
                atts[i] = _scaled(atts[i], {p.field: factor})
    if bay != track.bay:
        atts = [a.with_x(float(a.x * bay / track.bay)) for a in atts]
    return Track(rail, bay, atts, name=track.name), wheel
