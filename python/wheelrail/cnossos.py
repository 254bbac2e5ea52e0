"""CNOSSOS-EU railway source data from rolling-noise results: the track
transfer function L_H,TR,i and the vehicle transfer function L_H,VEH,i in
the directive's 24 one-third-octave bands (50 Hz .. 10 kHz), written as CSV
and as JSON in the layout of NoiseModelling's railway coefficient files
(``{"Track": {"TrackTransfer": {id: {..., "Spectre": [24 values]}}},
"Vehicle": {"Transfer": {...}}}``), so a noise-mapping code that reads those
files can take a computed track or wheel in place of a tabulated one.

The directive's own track transfer functions (Directive (EU) 2015/996,
Annex II, Appendix G, as transcribed in NoiseModelling's
RailwayCnossosEU_2020.json) for concrete mono-block and bi-block sleepers
on soft, medium and stiff pads are in DIRECTIVE_TRACKS for comparison.
"""
from __future__ import annotations

import csv
import json

import numpy as np

from . import checks
from .noise import NoiseResult, band_centres

__all__ = ["DIRECTIVE_TRACKS", "write_csv", "write_json", "json_layout", "bands"]

DIRECTIVE_TRACKS = {
    ("mono-block", "soft"): (53.3, 59.3, 67.2, 75.9, 79.2, 81.8, 84.2, 88.6, 91.0, 94.5, 97.0, 99.2,
                             104.0, 107.1, 108.3, 108.5, 109.7, 110.0, 110.0, 110.0, 110.3, 110.0,
                             110.1, 110.6),
    ("mono-block", "medium"): (50.9, 57.8, 66.5, 76.8, 80.9, 83.3, 85.8, 90.0, 91.6, 93.9, 95.6,
                               97.4, 101.7, 104.4, 106.0, 106.8, 108.3, 108.9, 109.1, 109.4, 109.9,
                               109.9, 110.3, 111.0),
    ("mono-block", "stiff"): (50.1, 57.2, 66.3, 77.2, 81.6, 84.0, 86.5, 90.7, 92.1, 94.3, 95.8,
                              97.0, 100.3, 102.5, 104.2, 105.4, 107.1, 107.9, 108.2, 108.7, 109.4,
                              109.7, 110.4, 111.4),
    ("bi-block", "soft"): (50.9, 56.6, 64.3, 72.3, 75.4, 78.5, 81.8, 86.6, 89.1, 91.9, 94.5, 97.5,
                           104.0, 107.9, 108.9, 108.8, 109.8, 110.2, 110.1, 110.1, 110.3, 109.9,
                           110.0, 110.4),
    ("bi-block", "stiff"): (49.8, 55.9, 64.0, 72.5, 75.9, 79.4, 84.4, 89.7, 90.2, 90.2, 90.8, 93.1,
                            97.9, 101.1, 103.4, 105.4, 107.7, 108.5, 108.7, 109.1, 109.6, 109.6,
                            109.9, 110.6),
}


def bands():
    """The directive's band centres (Hz): 50 .. 10 000."""
    return band_centres(17, 40)


def _check(res: NoiseResult):
    if len(res.freq) != 24 or not np.allclose(res.freq, bands()):
        raise checks.invalid("CNOSSOS-EU output needs the 24 bands 50 Hz .. 10 kHz "
                             f"(settings k_first=17, k_last=40), got {len(res.freq)} bands")


def write_csv(path, results: dict):
    """One row per band: freq, then L_H,TR and L_H,VEH of every named result."""
    for r in results.values():
        _check(r)
    names = list(results)
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["freq_hz"] + [f"{n} L_H,TR (dB)" for n in names]
                   + [f"{n} L_H,VEH (dB)" for n in names])
        for i, fc in enumerate(bands()):
            w.writerow([f"{fc:.6g}"] + [f"{results[n].lh_track[i]:.2f}" for n in names]
                       + [f"{results[n].lh_vehicle[i]:.2f}" for n in names])


def json_layout(results: dict, reference="libwr rolling-noise model") -> dict:
    """NoiseModelling-style dictionary: TrackTransfer and Vehicle Transfer
    entries numbered from 100 (clear of the directive's own ids)."""
    track, vehicle = {}, {}
    for i, (name, r) in enumerate(results.items()):
        _check(r)
        entry = {"Default": "false", "Reference": reference, "Description": name,
                 "Speed": r.speed}
        track[str(100 + i)] = {**entry, "Sleeper": None, "Railpad": None,
                               "Spectre": [round(float(v), 2) for v in r.lh_track]}
        vehicle[str(100 + i)] = {**entry, "WheelDiameter": None, "WheelDiameterCode": None,
                                 "Spectre": [round(float(v), 2) for v in r.lh_vehicle]}
    return {"Track": {"TrackTransfer": track}, "Vehicle": {"Transfer": vehicle}}


def write_json(path, results: dict, **kw):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(json_layout(results, **kw), f, indent=1)
