"""Measured data from CSV files for ``wheelrail fit`` (and scripts).

Receptance: a header line, then one row per frequency, with the columns
    f_hz,re_m_per_n,im_m_per_n[,weight]     complex (what `wheelrail receptance` writes)
    f_hz,abs_m_per_n[,weight]                magnitude only
Decay rate:
    band_hz,decay_rate_db_per_m[,weight]     (what `wheelrail decay-rate` writes)
Column order is free; unknown columns are errors, as are empty cells and
text where a number belongs (the message names the file, line and column).
"""
from __future__ import annotations

import csv
import io
import math

import numpy as np

from . import inputfile
from .checks import invalid
from .fitdata import DecayRateData, ReceptanceData

__all__ = ["read_receptance_csv", "read_decay_rate_csv"]


def _read(path, required_sets, optional=("weight",)):
    """(columns dict name -> array) of a CSV whose header is one of
    required_sets (plus optional columns)."""
    text = inputfile.read_text(path, "measured data", inputfile.DATA_MAX,
                              inputfile.DATA_EXPANSION)
    rows = [r for r in csv.reader(io.StringIO(text, newline=""))
            if r and any(c.strip() for c in r)]
    if not rows:
        raise invalid(f"{path}: empty file (expected a header line)")
    header = [c.strip() for c in rows[0]]
    names = set(header)
    if len(names) != len(header):
        raise invalid(f"{path}: line 1: a column is named twice")
    match = [s for s in required_sets if set(s) <= names and names <= set(s) | set(optional)]
    if not match:
        want = " or ".join(",".join(s) for s in required_sets)
        raise invalid(f"{path}: line 1: columns {','.join(header)}; expected {want}"
                      f" (optionally {','.join(optional)})")
    cols = {n: [] for n in header}
    for ln, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise invalid(f"{path}: line {ln}: {len(row)} values for {len(header)} columns")
        for n, cell in zip(header, row):
            try:
                v = float(cell)
            except ValueError:
                raise invalid(f"{path}: line {ln}, column {n}: {cell.strip()!r} is not a "
                              "number") from None
            if math.isnan(v):
                raise invalid(f"{path}: line {ln}, column {n}: NaN")
            cols[n].append(v)
    return {n: np.array(v) for n, v in cols.items()}


def read_receptance_csv(path, x=None, xi=None) -> ReceptanceData:
    """ReceptanceData from a CSV file (see the module doc); x, xi in m."""
    c = _read(path, [("f_hz", "re_m_per_n", "im_m_per_n"), ("f_hz", "abs_m_per_n")])
    magnitude = "abs_m_per_n" in c
    g = c["abs_m_per_n"] if magnitude else c["re_m_per_n"] + 1j * c["im_m_per_n"]
    return ReceptanceData(c["f_hz"], g, x=x, xi=xi, magnitude=magnitude,
                          weight=c.get("weight", 1.0), label=str(path))


def read_decay_rate_csv(path) -> DecayRateData:
    """DecayRateData from a CSV file (see the module doc)."""
    c = _read(path, [("band_hz", "decay_rate_db_per_m")])
    return DecayRateData(c["band_hz"], c["decay_rate_db_per_m"], weight=c.get("weight", 1.0),
                         label=str(path))
