"""The one rule every verdict of the report uses.

A computed value agrees with a stated one when their difference is within
the larger of

* twice the run-to-run spread of the computed value (the sample standard
  deviation over the roughness realisations): the publication's numbers
  come from one realisation with no seed given, so one of ours may lie
  anywhere in that spread; and
* the reading tolerance: 5 % of a magnitude or frequency, 0.5 dB of a
  level or attenuation, 10 % of a value the publication itself reads off
  its own plot ("≈").

An effect (a reduction, an amplification, a difference between two cases)
is there when it exceeds the same bound: twice its spread over the seeds
(paired when the two cases share the realisations) and 0.5 dB.  Both the
comparison tables and the conclusions use these functions only, so every
row and every conclusion is judged the same way.
"""
from __future__ import annotations

import numpy as np

#: relative tolerance of a stated magnitude or frequency
REL_TOL = 0.05
#: relative tolerance of a value the publication reads off its own plot
PLOT_TOL = 0.10
#: tolerance of a level or attenuation (dB): a tenth of the 5 dB effects at stake
DB_TOL = 0.5
#: spread factor: the stated value may be any one realisation of ours
SPREAD = 2.0

AGREES, DIFFERS = "agrees", "differs"
REPRODUCED, NOT_REPRODUCED, PARTLY = "reproduced", "not reproduced", "partly reproduced"

RULE = (f"One yardstick for every verdict: a value agrees when it differs from the publication's "
        f"by no more than the larger of {SPREAD:g} standard deviations over the roughness "
        f"realisations and the reading tolerance ({100 * REL_TOL:g} % for magnitudes and "
        f"frequencies, {DB_TOL:g} dB for levels and attenuations, {100 * PLOT_TOL:g} % for values "
        f"the publication reads off its own plots, ≈); an effect (a reduction, an increase, a "
        f"difference between two cases) is there when it exceeds {SPREAD:g} standard deviations "
        f"of its own (paired) spread and {DB_TOL:g} dB. The conclusions are judged by the same "
        "rule.")


def tolerance(stated, unit, approx=False) -> float:
    """The reading tolerance of a stated value (absolute, in its unit)."""
    if unit == "dB":
        return DB_TOL
    return (PLOT_TOL if approx else REL_TOL) * abs(float(stated))


def bound(stated, unit, sd=0.0, approx=False) -> float:
    """How far ours may lie from ``stated`` and still agree."""
    return max(SPREAD * float(sd or 0.0), tolerance(stated, unit, approx))


def agrees(ours, stated, unit, sd=0.0, approx=False) -> bool:
    return abs(float(ours) - float(stated)) <= bound(stated, unit, sd, approx)


def verdict(ok: bool) -> str:
    return AGREES if ok else DIFFERS


def effect(values_db) -> tuple:
    """(mean, sd, present?) of an effect in dB given per seed: present when
    the mean exceeds SPREAD sd and DB_TOL."""
    v = np.atleast_1d(np.asarray(values_db, float))
    sd = float(v.std(ddof=1)) if v.size > 1 else 0.0
    m = float(v.mean())
    return m, sd, abs(m) > max(SPREAD * sd, DB_TOL)


def larger(a_db, b_db) -> str:
    """'a', 'b' or 'equal': which of two per-seed dB series (the same seeds)
    is larger by the yardstick (paired)."""
    m, _, there = effect(np.asarray(a_db, float) - np.asarray(b_db, float))
    return "equal" if not there else ("a" if m > 0 else "b")


def conclusion(n_hold: int, n_cases: int) -> str:
    if n_hold == n_cases:
        return REPRODUCED
    return PARTLY if n_hold > 0 else NOT_REPRODUCED


def css_class(text) -> str:
    """The colour class of a verdict cell ('' for other cells): the page
    colours verdicts and keeps their words, so colour is never alone."""
    t = str(text)
    if t.startswith((AGREES, REPRODUCED, "holds")):
        return "v-ok"
    if t.startswith(PARTLY):
        return "v-part"
    if t.startswith((DIFFERS, NOT_REPRODUCED, "fails")):
        return "v-bad"
    return ""
