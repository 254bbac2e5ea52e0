"""Defect files: a list of excitation sources in TOML (wheelrail run --defects).

    wheel_radius = 0.46            # m, optional: the run's wheel radius

    [[source]]
    type = "flat"                  # WheelFlat: length, shape, rounded_length, position
    length = 0.05
    position = 1.0

    [[source]]
    type = "joint"                 # DippedJoint: angle (rad), length, position, rolled
    angle = 0.01
    length = 0.6
    position = 20.0

    [[source]]
    type = "measured"              # MeasuredProfile.from_csv: file (relative to this
    file = "rail.csv"              # file), on, method, unit, position, rolled
    unit = "mm"

Types: every kind of the source table (wheelrail.sourcekinds; flat,
joint, step (height, position, rolled), dip (depth, length, position,
rolled), measured, corrugation (amplitude, wavelength, count, position,
rolled), wheel_polygon (order, amplitude, position), ...) with the keys of
its class, and roughness (the publication's random roughness: seed).
Lengths in metres, angles in radians, as the Python classes.  An unknown
type or key, a missing key or a bad value raises WrValueError naming the
file, the source's number (from 1) and the key.
"""
from __future__ import annotations

import os
import tomllib

from . import checks, defects, errors, inputfile
from ._native import lib

__all__ = ["SOURCE_TYPES", "load_defects", "parse_defects"]

# type: (class or None, required keys, optional keys): the source table's
# kinds with their classes' keys, and the random roughness
SOURCE_TYPES = {**{name: (cls, *cls.file_keys) for name, cls in defects.CLASSES.items()},
                "roughness": (None, (), ("seed",))}


def _make(kind, keys, base):
    cls = SOURCE_TYPES[kind][0]
    if hasattr(cls, "from_defect_file"):
        return cls.from_defect_file(keys, base)
    if kind == "roughness":
        from .roughness import Roughness
        return Roughness.paper(**({"seed": checks.integer(keys["seed"], "seed", minimum=0)}
                                  if "seed" in keys else {}))
    return SOURCE_TYPES[kind][0](**keys)


def parse_defects(text: str, where: str = "<defects>", base: str = "."):
    """(sources as one wr.SourceSum or a single source, wheel_radius or
    None) from the TOML text; `base` is the folder of relative CSV paths."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise checks.invalid(f"{where}: not valid TOML: {e}") from None
    extra = sorted(set(doc) - {"source", "wheel_radius"})
    if extra:
        raise checks.invalid(f"{where}: unknown key {extra[0]!r}; expected 'wheel_radius' and "
                             "[[source]] tables")
    radius = None
    if "wheel_radius" in doc:
        try:
            radius = checks.number(doc["wheel_radius"], "wheel_radius", positive=True, unit="m")
        except errors.WrValueError as e:
            raise checks.invalid(f"{where}: {e}") from None
    items = doc.get("source")
    if not isinstance(items, list) or not items:
        raise checks.invalid(f"{where}: no [[source]] tables (a defect file lists its sources)")
    out = []
    for i, item in enumerate(items, 1):
        tag = f"{where}: source {i}"
        if not isinstance(item, dict):
            raise checks.invalid(f"{tag}: expected a [[source]] table")
        kind = item.get("type")
        if kind not in SOURCE_TYPES:
            raise checks.invalid(f"{tag}: type = {checks.shown(kind)}: expected one of "
                                 f"{', '.join(repr(k) for k in SOURCE_TYPES)}")
        _, need, opt = SOURCE_TYPES[kind]
        keys = {k: v for k, v in item.items() if k != "type"}
        for k in keys:
            if k not in need + opt:
                raise checks.invalid(f"{tag} ({kind}): unknown key {k!r}; expected "
                                     f"{', '.join(need + opt)}")
        for k in need:
            if k not in keys:
                raise checks.invalid(f"{tag} ({kind}): missing key {k!r}")
        try:
            out.append(_make(kind, keys, base))
        except errors.WrIOError as e:
            raise errors.WrIOError(f"{tag} ({kind}): {e}", lib.WR_EIO) from None
        except errors.WrValueError as e:
            raise checks.invalid(f"{tag} ({kind}): {e}") from None
    try:
        total = out[0] if len(out) == 1 else defects.SourceSum(out)
    except errors.WrValueError as e:
        raise checks.invalid(f"{where}: {e}") from None
    return total, radius


def load_defects(path):
    """parse_defects of a file (relative CSV paths from its folder)."""
    text = inputfile.read_text(path, "defect file", inputfile.CONFIG_MAX)
    return parse_defects(text, str(path), os.path.dirname(os.path.abspath(path)))
