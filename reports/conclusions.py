"""The publication's six conclusions and its other claims (Sections 3.3,
3.4), each checked by the one rule of reports.yardstick: an effect is
there when it exceeds twice its spread over the seeds and 0.5 dB, and two
cases differ when their paired difference (the same realisations) does.
A conclusion holds in a case when its effect is there; the verdict counts
the cases ("reproduced" in all, "partly" in some)."""
from __future__ import annotations

import numpy as np

import wheelrail as wr

from . import analysis, comparison, yardstick as ys
from .figures.common import Table, fmt_fixed

PADS, BAYS = ("stiff", "soft"), (0.544, 0.594)
ATTRS = ("rail_displacement", "contact_force")
SHORT = {"rail_displacement": "w", "contact_force": "Q", "wheel_displacement": "z"}


def _att(ctx, pad, bay, attr):
    """(nominal band centres, A[seed, band] in dB)."""
    c, A = analysis.attenuation_seeds(ctx, pad, bay, attr)
    return wr.spectra.nominal(c), A


def _peak(ctx, pad, bay, attr):
    """Per seed, the attenuation in the band of the largest mean (dB), and that band."""
    nominal, A = _att(ctx, pad, bay, attr)
    k = int(np.argmax(A.mean(axis=0)))
    return A[:, k], nominal[k]


def _db(m, sd):
    return f"{fmt_fixed(m, 1, True)} ± {fmt_fixed(sd, 1)} dB"


def c1_range(ctx, item):
    """The band where the dampers act (effect in w or Q, either bay): edges
    against the stated ones (their reading tolerance: 10 %, round numbers)."""
    holds, parts = 0, []
    for pad, key in (("stiff", "stiff_from"), ("soft", "soft_from")):
        nominal, act = None, None
        for bay in BAYS:
            for attr in ATTRS:
                nominal, A = _att(ctx, pad, bay, attr)
                there = np.array([ys.effect(A[:, k])[2] for k in range(nominal.size)])
                act = there if act is None else act | there
        idx = np.flatnonzero(act)
        if idx.size == 0:
            parts.append(f"{pad}: nowhere")
            continue
        lo, hi = nominal[idx[0]], nominal[idx[-1]]
        want = item[key]
        ok_lo = want[0] / (1 + ys.PLOT_TOL) <= lo <= want[1] * (1 + ys.PLOT_TOL)
        ok_hi = hi >= item["up_to"] / (1 + ys.PLOT_TOL)
        holds += ok_lo + ok_hi
        parts.append(f"{pad}: {lo:g}–{hi:g} Hz (lower edge {'agrees' if ok_lo else 'differs'}, "
                     f"upper edge {'agrees' if ok_hi else 'differs'})")
    pub = (f"stiff from {item['stiff_from'][0]:g}–{item['stiff_from'][1]:g} Hz, soft from "
           f"{item['soft_from'][0]:g}–{item['soft_from'][1]:g} Hz, to nearly {item['up_to']:g} Hz")
    return pub, "; ".join(parts) + " (bands where the attenuation of w or Q is an effect)", \
        ys.conclusion(holds, 4), f"{holds} of 4 edges"


def c2_stiff(ctx, item):
    holds, parts = 0, []
    for bay in BAYS:
        for attr in ATTRS:
            a, band = _peak(ctx, "stiff", bay, attr)
            m, sd, there = ys.effect(a)
            holds += there and m > 0
            parts.append(f"{SHORT[attr]} {bay} m: {_db(m, sd)} at {band:g} Hz")
    return "–", "largest reduction, stiff: " + ", ".join(parts) + \
        " (its size is about half the publication's: the attenuation rows)", \
        ys.conclusion(holds, 4), f"{holds} of 4"


def c3_soft(ctx, item):
    holds, parts = 0, []
    for bay in BAYS:
        for attr in ATTRS:
            stiff, soft = _peak(ctx, "stiff", bay, attr)[0], _peak(ctx, "soft", bay, attr)[0]
            which = ys.larger(stiff, soft)
            holds += which == "a"
            m, sd, _ = ys.effect(stiff - soft)
            parts.append(f"{SHORT[attr]} {bay} m: stiff − soft {_db(m, sd)}")
    return "–", "; ".join(parts) + " (largest reductions, paired over the seeds)", \
        ys.conclusion(holds, 4), f"{holds} of 4"


def _bay_pairs(ctx):
    """[(pad, attr, long − short per seed)] of the largest reductions."""
    return [(pad, attr, _peak(ctx, pad, 0.594, attr)[0] - _peak(ctx, pad, 0.544, attr)[0])
            for pad in PADS for attr in ATTRS]


def c4_long_bay(ctx, item, shorter=False):
    holds, parts = 0, []
    for pad, attr, d in _bay_pairs(ctx):
        m, sd, there = ys.effect(d)
        holds += there and ((m < 0) if shorter else (m > 0))
        parts.append(f"{pad} {SHORT[attr]}: long − short {_db(m, sd)}")
    return "–", "; ".join(parts) + " (largest reductions, paired)", ys.conclusion(holds, 4), \
        f"{holds} of 4"


def c5_amplify(ctx, item):
    holds, parts = 0, []
    for pad in PADS:
        for bay in BAYS:
            nominal, A = _att(ctx, pad, bay, "contact_force")
            mean = A.mean(axis=0)
            kmax = int(np.argmax(mean))
            if kmax == 0:
                parts.append(f"{pad} {bay} m: no band below the largest reduction")
                continue
            k = int(np.argmin(mean[:kmax]))
            m, sd, there = ys.effect(-A[:, k])
            holds += there and m > 0
            parts.append(f"{pad} {bay} m: {_db(m, sd)} at {nominal[k]:g} Hz")
    return "–", "largest increase of Q below the band of largest reduction: " + "; ".join(parts), \
        ys.conclusion(holds, 4), f"{holds} of 4"


def c6_speed(ctx, item):
    s = ctx.settings
    holds, parts = 0, []
    for bay in BAYS:
        A = analysis.pp_series(ctx, bay, "contact_force")
        k = int(np.argmax(A.mean(axis=0)))
        falls = k < A.shape[1] - 1 and ys.larger(A[:, k], A[:, -1]) == "a"
        rises = k > 0 and ys.larger(A[:, k], A[:, 0]) == "a"
        holds += falls and rises
        parts.append(f"{bay} m: best {s.speeds[k]:g} m/s, "
                     f"{'above' if rises else 'not above'} {s.speeds[0]:g} m/s and "
                     f"{'above' if falls else 'not above'} {s.speeds[-1]:g} m/s by the yardstick")
    return "–", "; ".join(parts) + " (contact force, p–p band)", ys.conclusion(holds, 2), \
        f"{holds} of 2"


def q_above_w(ctx, claim):
    s = ctx.settings
    pairs = [(b, v) for b in BAYS for v in range(len(s.speeds))]
    A = {(b, a): analysis.pp_series(ctx, b, a) for b in BAYS for a in ATTRS}
    more = sum(ys.larger(A[(b, "contact_force")][:, v], A[(b, "rail_displacement")][:, v]) == "a"
               for b, v in pairs)
    return "–", f"Q above w at the p–p band beyond the yardstick in {more} of {len(pairs)} (bay, " \
                "speed) pairs", ys.conclusion(more, len(pairs)), f"{more} of {len(pairs)}"


def wheel_little(ctx, claim):
    """Band by band: the wheel displacement's attenuation is an effect where
    the contact force's is (the rigid wheel follows the force)."""
    holds, parts = 0, []
    for pad in PADS:
        for bay in BAYS:
            nominal, A = _att(ctx, pad, bay, "wheel_displacement")
            effects = [(nominal[k], *ys.effect(A[:, k])[:2]) for k in range(nominal.size)
                       if ys.effect(A[:, k])[2]]
            holds += not effects
            if effects:
                hi = max(effects, key=lambda e: e[1])
                lo = min(effects, key=lambda e: e[1])
                parts.append(f"{pad} {bay} m: {len(effects)} bands change, "
                             f"{fmt_fixed(hi[1], 1, True)} dB at {hi[0]:g} Hz, "
                             f"{fmt_fixed(lo[1], 1, True)} dB at {lo[0]:g} Hz")
            else:
                parts.append(f"{pad} {bay} m: no band changes")
    return "–", "wheel displacement, band by band: " + "; ".join(parts) + \
        " (the overall RMS barely changes: Figures 14–15)", ys.conclusion(holds, 4), f"{holds} of 4"


CONCLUSIONS = {1: c1_range, 2: c2_stiff, 3: c3_soft, 4: c4_long_bay, 5: c5_amplify, 6: c6_speed}
CLAIMS = {"speed.q_above_w": q_above_w, "wheel.little": wheel_little,
          "bay.shorter": lambda ctx, c: c4_long_bay(ctx, c, shorter=True)}


def judged(ctx, data=None):
    """[(id, number or source, claim, publication, ours, verdict, count)]."""
    data = data or comparison.load()
    out = []
    for c in data["conclusion"]:
        out.append((f"concl-{c['n']}", str(c["n"]), c["claim"], *CONCLUSIONS[c["n"]](ctx, c)))
    for c in data.get("claim", []):
        out.append((f"claim-{c['id'].replace('.', '-')}", c["source"], c["claim"],
                    *CLAIMS[c["id"]](ctx, c)))
    return out


def table(ctx, data=None, rows=None):
    rows = rows or judged(ctx, data)
    n = len(ctx.settings.seeds)
    return Table("The publication's conclusions and claims, checked one by one",
                 ["#", "claim (paraphrased)", "publication", f"this report (seed mean ± s.d. over {n})",
                  "verdict", "cases that hold"],
                 [[r[1], r[2], r[3], r[4], r[5], r[6]] for r in rows], row_ids=[r[0] for r in rows],
                 note=ys.RULE + " A conclusion is reproduced when it holds in every case it names, "
                      "partly when in some.")
