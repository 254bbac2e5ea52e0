"""Finite-track layout files (TOML), read by ``FiniteTrack.from_toml`` and
``wheelrail receptance --layout FILE``.  Also described in
docs/finite_layout.md; examples/layouts/hanging_sleeper.toml is an example.

    name = "hanging sleeper"   # optional

    [track]                    # optional: a periodic track, in the track-file
    [track.cell]               #   format (name, [track.rail], [track.cell],
    bay = 0.544                #   [[track.attachment]] with x in the cell).
    [[track.attachment]]       #   It fills the stretch (stretch.bays) and
    kind = "sleeper"           #   continues it beyond "periodic" ends.  When
    x = 0.0                    #   absent, the caller's track is used (the
    k_pad = 300e6              #   command line's --pad/--bay/--dampers/--track).
    eta_pad = 0.3
    m_sleeper = 131.0
    k_ballast = 40e6
    eta_ballast = 0.6

    [stretch]                  # required; either
    bays = 20                  #   cells first_bay .. first_bay + bays - 1 of
    first_bay = -10            #   the track (first_bay optional, default 0),
                               #   in the track's coordinates (cell n starts
                               #   at n * bay); or
    # x_start = 0.0            #   explicit limits, m (then only [[attachment]]
    # x_end = 5.0              #   tables put attachments on the stretch)
    max_element = 0.3          # optional, m: longest element (round-off only)

    [ends]                     # optional
    left = "periodic"          # periodic | free | pinned | clamped; default
    right = "periodic"         #   periodic with a track, free without

    [[modify]]                 # optional, with bays: changes to the filled
    at = 0.0                   #   attachments; select one by position (m,
                               #   within 1e-6 m) or by index = N (x order)
    k_pad = 1e3                # new values of its parameters, or x (move it),
    # remove = true            #   or remove = true alone; and a spring's
    # law_pad = "prony"        #   law with the track file's keys (law_pad,
    # k_branch_pad = [...]     #   k_branch_pad, tau_branch_pad, c_pad, ...):
    # tau_branch_pad = [...]   #   without law_pad they change the current law
    # ballast_gap = 1e-3       # a sleeper's ballast as a unilateral contact
                               #   with this gap (m; time domain only)

    [[attachment]]             # optional: extra attachments, absolute x (m)
    kind = "damper"            #   with every key of the kind (as in a track file)
    x = 0.1
    ...

    [rail]                     # optional: rail of the stretch (default: the
                               #   track's rail, else Table 1); keys as [track.rail]

    [[random_spacing]]         # optional, with bays: the attachments filled
    x_start = 3.0              #   in [x_start, x_end) replaced by the track's
    x_end = 12.0               #   sleeper at random positions: gaps spacing +
    spacing = 0.6              #   spacing_std z (m, z standard normal within
    spacing_std = 0.03         #   +-3), libwr's generator from seed (an
    seed = 1                   #   integer >= 0): the same file, the same track

Unknown keys, missing keys and wrong types raise WrValueError naming the key.
"""
import dataclasses
import math
import re
import tomllib

from . import errors
from ._native import lib
from .finite import END_KINDS, FiniteTrack, fill_periodic, random_spacing
from .laws import LAW_COLUMNS, LAW_PARAMS, LAWS, Law
from .track import (KIND_COLUMNS, KIND_FIELDS, KIND_SPRINGS, RAIL_SCALARS, Attachment, Rail,
                    Track, spring_names)
from .trackfile import parse_track, read_bytes, show

TOP_KEYS = {"name", "track", "stretch", "ends", "modify", "attachment", "rail",
            "random_spacing"}
RANDOM_KEYS = {"x_start", "x_end", "spacing", "spacing_std", "seed"}
STRETCH_KEYS = {"bays", "first_bay", "x_start", "x_end", "max_element"}
END_NAMES = ("periodic",) + tuple(END_KINDS)
AT_TOL = 1e-6  # m
GAP_KEY = "ballast_gap"  # a sleeper's unilateral ballast (m), time domain only


def _fail(path, msg):
    raise errors.WrValueError(f"{path}: {msg}", lib.WR_EINVAL)


def _keys(keys) -> str:
    return ", ".join(sorted(show(k) for k in keys))


def _number(path, where, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        _fail(path, f"{where}.{key} = {value!r}: expected a number")
    try:
        v = float(value)
    except OverflowError:  # an integer beyond the range of double
        _fail(path, f"{where}.{key} = {value!r}: too large")
    if not math.isfinite(v):
        _fail(path, f"{where}.{key} = {value!r}: must be finite")
    return v


def _column(path, where, kind, key, value):
    if not isinstance(value, list):
        _fail(path, f"{where}.{key} = {value!r}: expected an array of numbers (a {kind} "
              f"attachment's {key} column)")
    return [_number(path, where, f"{key}[{i}]", v) for i, v in enumerate(value)]


def parse_attachment(path, where, item) -> Attachment:
    """One [[attachment]] table of a layout (absolute x, so not a track
    file's cell: see the module docstring); the keys are the kind's
    parameters and table columns from the C attachment table, the values
    are checked again by the C library when the stretch is built."""
    if not isinstance(item, dict):
        _fail(path, f"{where} must be a table")
    kind = item.get("kind")
    if not isinstance(kind, str) or kind not in KIND_FIELDS:
        _fail(path, f"{where}.kind = {show(kind) if isinstance(kind, str) else repr(kind)}: "
              f"expected one of {', '.join(KIND_FIELDS)}")
    want = set(KIND_FIELDS[kind]) | set(KIND_COLUMNS[kind]) | {"kind", "x"}
    have = set(item) - law_keys(kind)
    if have - want:
        _fail(path, f"unknown key(s) in {where} ({kind}): {_keys(have - want)}")
    if want - have:
        _fail(path, f"missing key(s) in {where} ({kind}): {_keys(want - have)}")
    params = {k: _number(path, where, k, item[k]) for k in KIND_FIELDS[kind]}
    x = _number(path, where, "x", item["x"])
    table = None
    if KIND_COLUMNS[kind]:
        cols = [_column(path, where, kind, c, item[c]) for c in KIND_COLUMNS[kind]]
        for c, col in zip(KIND_COLUMNS[kind][1:], cols[1:]):
            if len(col) != len(cols[0]):
                _fail(path, f"{where}.{c} has {len(col)} values, {KIND_COLUMNS[kind][0]} has "
                      f"{len(cols[0])}: the columns of a {kind} table must have the same length")
        table = list(zip(*cols))
    att = Attachment.make(kind, x, table=table, **params)
    for spring, law in spring_laws(path, where, att, item).items():
        att = att.with_law(spring, law)
    return att


def law_keys(kind) -> set:
    """Every law key a spring of `kind` may take in a layout (as in a track
    file): law<suffix>, each law parameter<suffix> and column<suffix>."""
    names = {n for law in LAWS for n in LAW_PARAMS[law] + LAW_COLUMNS[law]} | {"law"}
    return {n + suffix for suffix in KIND_SPRINGS[kind] for n in names}


def _law_of(path, where, att, spring, suffix, item):
    """The law of one spring from its keys in `item`, or None when it has
    none.  law<suffix> names the law and then every parameter (and both
    branch columns) must be given; without it the keys change the spring's
    current law, and a column given alone keeps the current branch count."""
    names = {n for law in LAWS for n in LAW_PARAMS[law] + LAW_COLUMNS[law]}
    given = {n for n in names if n + suffix in item}
    if f"law{suffix}" not in item and not given:
        return None
    base = att.law(spring)
    if f"law{suffix}" in item:
        name = item[f"law{suffix}"]
        if not isinstance(name, str) or name not in LAWS:
            _fail(path, f"{where}.law{suffix} = {name!r}: expected one of {', '.join(LAWS)}")
        base = base if base.name == name else None
    elif base.is_hysteretic:
        _fail(path, f"{where}: {_keys(n + suffix for n in given)} need law{suffix} (the "
              f"{spring or att.kind} spring is under the hysteretic law)")
    else:
        name = base.name
    own = set(LAW_PARAMS[name]) | set(LAW_COLUMNS[name])
    if given - own:
        _fail(path, f"{where}: {_keys(n + suffix for n in given - own)} not key(s) of the "
              f"{name} law (it takes {_keys(n + suffix for n in own) or 'none'})")
    params = {}
    for n in LAW_PARAMS[name]:
        if n in given:
            params[n] = _number(path, where, n + suffix, item[n + suffix])
        elif base is not None:
            params[n] = base.get(n)
        else:
            _fail(path, f"{where}: missing {n}{suffix} (a {name} law's parameter)")
    cols = []
    for j, n in enumerate(LAW_COLUMNS[name]):
        if n in given:
            cols.append(_column(path, where, f"{name} law", n + suffix, item[n + suffix]))
        elif base is not None:
            cols.append([b[j] for b in base.branches])
        else:
            _fail(path, f"{where}: missing {n}{suffix} (a {name} law's column)")
    if cols and any(len(c) != len(cols[0]) for c in cols):
        _fail(path, f"{where}: " + ", ".join(f"{n}{suffix} has {len(c)} values"
                                            for n, c in zip(LAW_COLUMNS[name], cols)) +
              ": a law's branch columns must have the same length")
    try:
        return Law.make(name, branches=zip(*cols) if cols else (), **params)
    except errors.WrError as e:
        raise type(e)(f"{path}: {where}: {e}", e.status) from None


def spring_laws(path, where, att, item) -> dict:
    """{spring: Law} for the springs of att whose law keys appear in item."""
    out = {}
    for spring, suffix in zip(spring_names(att.kind), KIND_SPRINGS[att.kind]):
        law = _law_of(path, where, att, spring, suffix, item)
        if law is not None:
            out[spring] = law
    return out


# A table header line: [name] or [[name]] with an optional comment.
_HEADER = re.compile(r"^[ \t]*(\[\[?)[ \t]*([A-Za-z0-9_.-]+)[ \t]*\]\]?[ \t]*(#.*)?$")
_TRACK_HEADERS = {"[track": "", "[track.rail": "[rail]", "[track.cell": "[cell]",
                  "[[track.attachment": "[[attachment]]"}


def track_text(text: str):
    """The [track] part of a layout as a track file for the C reader, or
    None when the layout has no [track] header.  Its headers lose the
    "track." prefix ([track] itself becomes an empty line, so that its keys,
    e.g. name, are top-level keys) and every other line becomes empty, so the
    C reader's line numbers are the layout file's."""
    out, inside, found = [], False, False
    for line in text.split("\n"):
        m = _HEADER.match(line.rstrip("\r"))
        if m:
            key = m.group(1) + m.group(2)
            inside = key in _TRACK_HEADERS
            found |= inside
            out.append(_TRACK_HEADERS[key] if inside else "")
        else:
            out.append(line if inside else "")
    return "\n".join(out) if found else None


# Integers in layout files (bay counts and indices) beyond this are not a
# layout (and would overflow C int or float conversions further on).
INT_MAX = 2**31 - 1


def _integer(path, where, key, value):
    if isinstance(value, bool) or not isinstance(value, int):
        _fail(path, f"{where}.{key} = {value!r}: expected an integer")
    if abs(value) > INT_MAX:
        _fail(path, f"{where}.{key} = {value!r}: too large (|value| <= {INT_MAX})")
    return value


def _table(path, data, key):
    value = data.get(key, {})
    if not isinstance(value, dict):
        _fail(path, f"[{key}] must be a table")
    return value


def _array_of_tables(path, data, key):
    items = data.get(key, [])
    if not isinstance(items, list) or not all(isinstance(i, dict) for i in items):
        _fail(path, f"{key} must be an array of tables ([[{key}]])")
    return items


def _unknown(path, where, table, allowed):
    bad = set(table) - set(allowed)
    if bad:
        _fail(path, f"unknown key(s) in {where}: {_keys(bad)}")


def _rail(path, tab):
    fields = set(RAIL_SCALARS)
    _unknown(path, "[rail]", tab, fields)
    return Rail(**{k: _number(path, "rail", k, v) for k, v in tab.items()})


def _gap(path, where, kind, value) -> float:
    """A ballast_gap key: a sleeper's only, a finite number >= 0 (m)."""
    if kind != "sleeper":
        _fail(path, f"{where}.{GAP_KEY}: a {kind} has no ballast (only a sleeper takes a gap)")
    gap = _number(path, where, GAP_KEY, value)
    if gap < 0:
        _fail(path, f"{where}.{GAP_KEY} = {value!r} m: must be >= 0")
    return gap


def _modifications(path, items, filled, gaps):
    """[[modify]] tables -> {index: changes or None} over the filled list;
    their ballast gaps into gaps {index: gap}."""
    out = {}
    for i, item in enumerate(items):
        where = f"modify[{i}]"
        if ("index" in item) == ("at" in item):
            _fail(path, f"{where}: give exactly one of index (integer) or at (m)")
        if "index" in item:
            idx = _integer(path, where, "index", item["index"])
            if not 0 <= idx < len(filled):
                _fail(path, f"{where}.index = {idx}: the stretch has {len(filled)} attachments "
                      f"(0 .. {len(filled) - 1})")
        else:
            at = _number(path, where, "at", item["at"])
            hits = [j for j, a in enumerate(filled) if abs(a.x - at) <= AT_TOL]
            if not hits:
                _fail(path, f"{where}.at = {at!r} m: no attachment of the stretch there "
                      f"(within {AT_TOL:g} m)")
            idx = hits[0]
        if idx in out or idx in gaps:
            _fail(path, f"{where}: attachment {idx} (x = {filled[idx].x:g} m) is modified twice")
        att = filled[idx]
        changes = {k: v for k, v in item.items() if k not in ("index", "at")}
        if GAP_KEY in changes:
            gaps[idx] = _gap(path, where, att.kind, changes.pop(GAP_KEY))
            if "remove" in changes:
                _fail(path, f"{where}: remove = true cannot be combined with {GAP_KEY}")
            if not changes:
                continue
        if "remove" in changes:
            if changes["remove"] is not True:
                _fail(path, f"{where}.remove = {changes['remove']!r}: expected true")
            if len(changes) > 1:
                _fail(path, f"{where}: remove = true cannot be combined with "
                      f"{', '.join(sorted(set(changes) - {'remove'}))}")
            out[idx] = None
            continue
        allowed = set(KIND_FIELDS[att.kind]) | {"x"} | law_keys(att.kind)
        _unknown(path, f"{where} (a {att.kind})", changes, allowed)
        if not changes:
            _fail(path, f"{where}: nothing to change (give parameters, x, or remove = true)")
        out[idx] = _modified(path, where, att, changes)
    return out


def _modified(path, where, att, changes) -> Attachment:
    """att with the [[modify]] changes applied: parameters, x and laws (a
    spring not named keeps its law)."""
    laws = spring_laws(path, where, att, changes)
    params = {k: _number(path, where, k, v) for k, v in changes.items()
              if k in KIND_FIELDS[att.kind]}
    x = _number(path, where, "x", changes["x"]) if "x" in changes else att.x
    values = dict(att.params)
    values.update(params)
    new = dataclasses.replace(att, x=x, params=tuple(sorted(values.items())))
    for spring, law in laws.items():
        new = new.with_law(spring, law)
    return new


def _random_regions(path, items, track, atts, modified):
    """The filled attachments with each [[random_spacing]] region's replaced
    by the track's sleeper at random positions (wr_finite_random_spacing).
    An attachment a [[modify]] selects may not lie in a region."""
    sleepers = [a for a in track.attachments if a.kind == "sleeper"]
    spans = []
    for i, item in enumerate(items):
        where = f"random_spacing[{i}]"
        _unknown(path, where, item, RANDOM_KEYS)
        missing = RANDOM_KEYS - set(item)
        if missing:
            _fail(path, f"missing key(s) in {where}: {_keys(missing)}")
        if not sleepers:
            _fail(path, f"{where}: the track's cell has no sleeper to place")
        lo, hi = (_number(path, where, k, item[k]) for k in ("x_start", "x_end"))
        seed = item["seed"]
        if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**64:
            _fail(path, f"{where}.seed = {item['seed']!r}: expected an integer in [0, 2^64)")
        for a, b in spans:
            if lo < b and a < hi:
                _fail(path, f"{where}: [{lo:g}, {hi:g}) m overlaps another region [{a:g}, {b:g})")
        for x in modified:
            if lo <= x < hi:
                _fail(path, f"{where}: [{lo:g}, {hi:g}) m replaces the attachment at x = {x:g} m "
                      "that a [[modify]] changes")
        spans.append((lo, hi))
        try:
            xs = random_spacing(lo, hi, _number(path, where, "spacing", item["spacing"]),
                                _number(path, where, "spacing_std", item["spacing_std"]), seed)
        except errors.WrError as e:
            raise type(e)(f"{path}: {where}: {e}", e.status) from None
        atts = [a for a in atts if not lo <= a.x < hi] + [sleepers[0].with_x(float(x)) for x in xs]
    return sorted(atts, key=lambda a: a.x)


def _toml(text: str, path):
    """Parse a layout's TOML; syntax errors become WrValueError naming the path."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise errors.WrValueError(f"{path}: invalid TOML: {e}", lib.WR_EINVAL) from None
    except RecursionError:  # arrays or inline tables nested thousands deep
        raise errors.WrValueError(f"{path}: invalid TOML: arrays or tables nested too deeply",
                                  lib.WR_EINVAL) from None
    except ValueError as e:  # e.g. an integer with more digits than Python converts
        raise errors.WrValueError(f"{path}: invalid TOML: {e}", lib.WR_EINVAL) from None


def _layout_track(text: str, data: dict, path) -> Track:
    """The layout's [track], read by the C track-file reader."""
    tt = track_text(text)
    if tt is None or not isinstance(data["track"], dict):
        _fail(path, "[track] must be written as [track], [track.rail], [track.cell] and "
              "[[track.attachment]] tables (as in a track file)")
    track = parse_track(tt, f"{path}: in [track]")
    # tables the C reader did not see (e.g. [track.colour]) are refused here
    _unknown(path, "[track]", data["track"], {"name", "rail", "cell", "attachment"})
    return track


def parse_layout(text, path="<layout>", track: Track | None = None) -> FiniteTrack:
    """Build a FiniteTrack from the TOML text (str or bytes) of a layout
    file; ``track`` is the periodic track used when there is no [track]
    table."""
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as e:
            raise errors.WrValueError(f"{path}: not UTF-8 text: {e.reason} at byte {e.start}",
                                      lib.WR_EINVAL) from None
    data = _toml(text, path)
    _unknown(path, "the layout (top level)", data, TOP_KEYS)
    name = data.get("name")
    if name is not None and not isinstance(name, str):
        _fail(path, f"name = {name!r}: expected a string")
    if "track" in data:
        track = _layout_track(text, data, path)
    rail = _rail(path, _table(path, data, "rail")) if "rail" in data else \
        (track.rail if track is not None else Rail())

    if "stretch" not in data:
        _fail(path, "missing [stretch] table (bays = N, or x_start and x_end)")
    st = _table(path, data, "stretch")
    _unknown(path, "[stretch]", st, STRETCH_KEYS)
    max_element = _number(path, "stretch", "max_element", st["max_element"]) \
        if "max_element" in st else None
    modify_items = _array_of_tables(path, data, "modify")
    if "bays" in st:
        if "x_start" in st or "x_end" in st:
            _fail(path, "[stretch]: give bays (and first_bay) or x_start and x_end, not both")
        if track is None:
            _fail(path, "stretch.bays needs a periodic track: add a [track] table")
        bays = _integer(path, "stretch", "bays", st["bays"])
        if bays < 1:
            _fail(path, f"stretch.bays = {bays}: must be >= 1")
        first = _integer(path, "stretch", "first_bay", st.get("first_bay", 0))
        filled = fill_periodic(track, bays, first)
        gapped = {}
        mods = _modifications(path, modify_items, filled, gapped)
        atts = fill_periodic(track, bays, first, mods)
        gaps = [((mods[i] if i in mods else filled[i]).x, g) for i, g in sorted(gapped.items())]
        atts = _random_regions(path, _array_of_tables(path, data, "random_spacing"), track, atts,
                               [filled[i].x for i in set(mods) | set(gapped)])
        x_start, x_end = first * track.bay, (first + bays) * track.bay
    else:
        if "first_bay" in st:
            _fail(path, "stretch.first_bay is only meaningful with stretch.bays")
        for key in ("x_start", "x_end"):
            if key not in st:
                _fail(path, f"missing stretch.{key} (m), or give stretch.bays")
        if modify_items:
            _fail(path, "[[modify]] needs stretch.bays (it changes the filled attachments); "
                  "list attachments with [[attachment]] instead")
        if "random_spacing" in data:
            _fail(path, "[[random_spacing]] needs stretch.bays (it places the track's sleeper)")
        x_start = _number(path, "stretch", "x_start", st["x_start"])
        x_end = _number(path, "stretch", "x_end", st["x_end"])
        atts, gaps = [], []
    for i, item in enumerate(_array_of_tables(path, data, "attachment")):
        if GAP_KEY in item:
            item = dict(item)
            gaps.append((_number(path, f"attachment[{i}]", "x", item.get("x")),
                         _gap(path, f"attachment[{i}]", item.get("kind"), item.pop(GAP_KEY))))
        atts.append(parse_attachment(path, f"attachment[{i}]", item))

    ends = _table(path, data, "ends")
    _unknown(path, "[ends]", ends, {"left", "right"})
    sides = {}
    for side in ("left", "right"):
        kind = ends.get(side, "periodic" if track is not None else "free")
        if not isinstance(kind, str) or kind not in END_NAMES:
            _fail(path, f"ends.{side} = {kind!r}: expected one of {', '.join(END_NAMES)}")
        if kind == "periodic":
            if track is None:
                _fail(path, f"ends.{side} = \"periodic\" needs a periodic track: add [track]")
            sides[side] = track
        else:
            sides[side] = kind
    try:
        return FiniteTrack(rail, atts, x_start, x_end, left=sides["left"], right=sides["right"],
                           max_element=max_element, name=name or str(path), ballast_gaps=gaps)
    except errors.WrError as e:
        raise type(e)(f"{path}: {e}", e.status) from None


def load_layout(path, track: Track | None = None) -> FiniteTrack:
    """Read a layout file (see the module docstring)."""
    return parse_layout(read_bytes(path, "layout file"), str(path), track=track)
