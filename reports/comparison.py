"""Every number of the publication beside this report's: the inputs
(Table 1), the numbers its Section 3 states (the only ones counted), and the
consistency checks we derive (identities any code satisfies, shown as
such).  The publication's values are read from published.toml (numbers
only, each with its figure; ``identity`` marks a derived check); this
module computes ours from the sweep (through reports.analysis) and judges
every row by the one rule of reports.yardstick.  A row that differs names
its known reason, or points at the Differences section.
"""
from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np

import wheelrail as wr

from . import analysis, yardstick
from .figures.common import Table, fmt, fmt_fixed, fmt_hz

PUBLISHED = Path(__file__).resolve().with_name("published.toml")

#: Known reasons for differences, by id prefix (no numbers: those are computed).
REASONS = {
    "rough.": "a property of one realisation; the publication does not give its seed",
    "steady.stiff.q": "unexplained: the steady-state harmonics are below the publication's "
                      "(see Differences; tested in Figures 20–21)",
    "steady.stiff.z": "unexplained: the steady-state harmonics are below the publication's "
                      "(see Differences; tested in Figures 20–21)",
    "steady.stiff.w": "unexplained: the steady-state harmonics are below the publication's "
                      "(see Differences; tested in Figures 20–21)",
    "steady.soft.": "unexplained: the steady-state harmonics are below the publication's "
                    "(see Differences; tested in Figures 20–21)",
    "steady.red.": "harmonics inside the stated range are amplified, or its edges differ (ours: "
                   "the harmonics the dampers change by more than the yardstick's 0.5 dB)",
    "find.retransform": "the truncated Green's function loses the response before t = 0 (see "
                        "Differences)",
    "find.iso": "Table 1's PSD lies above the limit spectrum (Figure 3(b))",
    "rand.stiff.w_mean": "the Heaviside truncation's static bias (see Differences)",
    "rand.soft.w_mean": "the Heaviside truncation's static bias (see Differences)",
    "rand.": "outside the spread over realisations; not explained here (see Differences)",
    "att.stiff": "unexplained: about half the publication's attenuation at the pinned–pinned band "
                 "with stiff pads (see Differences; tested in Figures 20–21)",
    "att.soft": "the publication's values are one realisation; see the spread",
    "speed.best": "unexplained (see Differences); see also whether the best speed can be told "
                  "apart (Figure 19)",
    "rec.": "resonance read off the publication's plot",
}


def load():
    with open(PUBLISHED, "rb") as fh:
        return tomllib.load(fh)


# ---------------------------------------------------------------- our values
class Value:
    """Our value: a number (or a (low, high) range) with its seed spread."""

    def __init__(self, value, text, sd=None):
        self.value, self.text, self.sd = value, text, sd


def _seeds(ctx, values, scale, digits=4):
    v = np.asarray(values) * scale
    sd = float(v.std(ddof=1)) if v.size > 1 else 0.0
    return Value(float(v.mean()), f"{fmt(v.mean(), digits)} ± {fmt(sd, 2)}", sd)


def _harm(ctx, pad, bay, attr, h, scale):
    f, amp = analysis.harmonics(ctx, analysis.smooth_key(ctx, pad, bay, False), attr)
    return Value(float(amp[h] * scale), fmt(amp[h] * scale, 4))


def _extremum(ctx, pad, kind, lo, hi):
    ex = [e for e in analysis.receptance_extrema(ctx, pad, 0.544, False)
          if e[0] == kind and lo <= e[1] < hi]
    return Value(ex[0][1], fmt_hz(ex[0][1])) if ex else Value(None, "–")


def _harmonic_change(ctx, pad, bay):
    """(f_h, change in dB of the rail-displacement harmonics h >= 1 that the
    dampers bring, positive = reduction)."""
    f, a0 = analysis.harmonics(ctx, analysis.smooth_key(ctx, pad, bay, False), "rail_displacement")
    _, a1 = analysis.harmonics(ctx, analysis.smooth_key(ctx, pad, bay, True), "rail_displacement")
    return f[1:], 20 * np.log10(a0[1:] / a1[1:])


def _reduced_range(ctx, pad, bay, stated=None):
    """(low, high) frequency of the rail-displacement harmonics the dampers
    reduce by more than the yardstick, with the harmonics amplified by more
    than it inside the stated range (the smooth runs have no seed spread)."""
    f, red = _harmonic_change(ctx, pad, bay)
    fh = f[red > yardstick.DB_TOL]
    if fh.size == 0:
        return Value(None, "none")
    lo, hi = stated if stated else (fh.min(), fh.max())
    inside = (f >= lo / (1 + yardstick.PLOT_TOL)) & (f <= hi * (1 + yardstick.PLOT_TOL))
    amp = [(float(x), float(-r)) for x, r in zip(f[inside], red[inside]) if r < -yardstick.DB_TOL]
    text = f"{fmt_hz(fh.min())}–{fmt_hz(fh.max())}"
    if amp:
        text += "; amplified inside: " + ", ".join(f"{fmt_hz(x)} Hz +{fmt_fixed(d, 1)} dB"
                                                   for x, d in amp)
    v = Value((float(fh.min()), float(fh.max())), text)
    v.amplified = amp
    return v


def _retransform_median(ctx):
    """Median |Ĝ − G| / |G| (%) per band at 1–2.5 kHz, without and with dampers."""
    meds = [analysis.retransform_bands(ctx, "stiff", 0.544, d)[1] for d in (False, True)]
    lo = min(float(np.nanmin(m)) for m in meds) * 100
    hi = max(float(np.nanmax(m)) for m in meds) * 100
    return Value((lo, hi), f"{fmt_fixed(lo, 0)}–{fmt_fixed(hi, 0)} % (median per band)")


def _retransform_low(ctx):
    """The lowest frequency where the re-transform is within the 5 % reading
    tolerance of the exact receptance (without dampers): below it, it departs."""
    f, G, Gh = analysis.retransform(ctx, "stiff", 0.544, False)
    err = np.abs(Gh - G) / np.abs(G)
    ok = np.flatnonzero(err <= yardstick.REL_TOL)
    if ok.size == 0:
        return Value(None, "never within 5 %")
    i = int(ok[0])
    lo = f[:i]
    return Value(float(f[i]), f"{fmt_hz(f[i])} Hz (difference {fmt_fixed(100 * err[:i].min(), 0)}–"
                              f"{fmt_fixed(100 * err[:i].max(), 0)} % below)" if lo.size else fmt_hz(f[i]))


def _iso_excess(ctx):
    """(min, max) dB of the roughness level above the ISO 3095 limit, over the
    limit's bands, with the count of bands above."""
    ex = analysis.roughness_above_limit(ctx)
    v = Value((float(ex.min()), float(ex.max())),
              f"{fmt_fixed(ex.min(), 1, True)} to {fmt_fixed(ex.max(), 1, True)} dB; above in "
              f"{int((ex > 0).sum())} of {ex.size} bands (ISO 3095:2013)")
    return v


def _crossing(ctx):
    """Frequency above which every rail harmonic exceeds the wheel's (stiff)."""
    key = analysis.smooth_key(ctx, "stiff", 0.544, False)
    f, w = analysis.harmonics(ctx, key, "rail_displacement")
    _, z = analysis.harmonics(ctx, key, "wheel_displacement")
    above = w[1:] > z[1:]
    for h in range(above.size):
        if above[h:].all():
            lo = f[h] if h > 0 else 0.0
            return Value((float(lo), float(f[h + 1])),
                         f"between {fmt_hz(lo)} and {fmt_hz(f[h + 1])}")
    return Value(None, "never")


def _attenuation(ctx, pad, bay, attr, lo, hi, increase=False):
    c, A = analysis.attenuation_seeds(ctx, pad, bay, attr)
    nominal = wr.spectra.nominal(c)
    mean, sd, _ = analysis.stats(A)
    sel = np.flatnonzero((nominal >= lo) & (nominal <= hi))
    y = -mean[sel] if increase else mean[sel]
    i = sel[int(np.argmax(y))]
    v = -mean[i] if increase else mean[i]
    return Value(float(v), f"{fmt_fixed(v, 2, True)} ± {fmt_fixed(sd[i], 2)} ({nominal[i]:g} Hz)",
                 float(sd[i]))


def _pp_at(ctx, bay, attr, speed):
    if speed not in ctx.settings.speeds:
        return Value(None, f"– ({speed:g} m/s not run in this preset)")
    A = analysis.pp_series(ctx, bay, attr)[:, list(ctx.settings.speeds).index(speed)]
    sd = float(A.std(ddof=1)) if A.size > 1 else 0.0
    return Value(float(A.mean()), f"{fmt_fixed(A.mean(), 2, True)} ± {fmt_fixed(sd, 2)}", sd)


def _best(ctx, bay, stated):
    """Our best speed (contact force, p–p band); .equal: the stated speed's
    attenuation cannot be told from the best's by the yardstick (paired)."""
    s = ctx.settings
    k = analysis.best_speed(ctx, bay, "contact_force")[0]
    kw = analysis.best_speed(ctx, bay, "rail_displacement")[0]
    A = analysis.pp_series(ctx, bay, "contact_force")
    v = Value(float(s.speeds[k]), f"Q: {s.speeds[k]:g}, w: {s.speeds[kw]:g}")
    v.equal = None
    if stated in s.speeds:
        j = list(s.speeds).index(stated)
        m, sd, there = yardstick.effect(A[:, k] - A[:, j])
        v.equal = not there
        v.text += (f" (Q at {stated:g}: {fmt_fixed(m, 2)} ± {fmt_fixed(sd, 2)} dB below the best, "
                   + ("within" if v.equal else "beyond") + " the yardstick)") if k != j else ""
    return v


def _profile_stats(ctx):
    def compute():
        s = ctx.settings
        x = np.arange(int(round(s.profile_length / 0.002))) * 0.002
        means, rmss = [], []
        for seed in s.seeds:
            m, r = wr.Roughness.sample_stats(wr.Roughness.paper(seed=seed).profile(x))
            means.append(m)
            rmss.append(r)
        return np.array(means), np.array(rmss)
    return analysis._cached(ctx, ("profile_stats",), compute)


def ours(ctx, item):
    """Our Value for one published result (by its id)."""
    i, s = item["id"], ctx.settings
    parts = i.split(".")
    if i == "rough.mean":
        v = _seeds(ctx, _profile_stats(ctx)[0], 1e6, 3)
        v.scale = float(np.mean(_profile_stats(ctx)[1])) * 1e6  # the RMS: "≈ 0" is relative to it
        return v
    if i == "rough.rms":
        return _seeds(ctx, _profile_stats(ctx)[1], 1e6)
    if i == "rough.band":
        c = wr.Roughness.paper(seed=s.seed).config
        lo, hi = s.speed * c.omega_min / 2 / math.pi, s.speed * c.omega_max / 2 / math.pi
        return Value((lo, hi), f"{fmt_hz(lo)}–{fmt_hz(hi)}")
    if i == "rec.track":
        return _extremum(ctx, "stiff", "resonance", 30.0, 200.0)
    if i == "rec.pads":
        return _extremum(ctx, "stiff", "resonance", 300.0, 800.0)
    if i == "rec.anti":
        return _extremum(ctx, "stiff", "anti-resonance", 100.0, 400.0)
    if i == "rec.pp":
        f = ctx.pinned_pinned(0.544)[0]
        return Value(f, fmt_hz(f))
    if i == "rec.anti_soft":
        return _extremum(ctx, "soft", "anti-resonance", 60.0, 300.0)
    if i.startswith("steady.f1."):
        bay = 0.544 if parts[2] == "544" else 0.594
        return Value(s.speed / bay, fmt(s.speed / bay, 4))
    if parts[0] == "steady" and parts[2] in ("z1", "w1", "q1", "q2"):
        attr = {"z": "wheel_displacement", "w": "rail_displacement", "q": "contact_force"}[parts[2][0]]
        scale = 1e-3 if attr == "contact_force" else 1e6
        return _harm(ctx, parts[1], 0.544, attr, int(parts[2][1]), scale)
    if i == "steady.stiff.ratio":
        z = _harm(ctx, "stiff", 0.544, "wheel_displacement", 1, 1.0).value
        w = _harm(ctx, "stiff", 0.544, "rail_displacement", 1, 1.0).value
        return Value(z / w, fmt(z / w, 4))
    if i == "steady.stiff.qz":
        f, z = analysis.harmonics(ctx, analysis.smooth_key(ctx, "stiff", 0.544, False),
                                  "wheel_displacement")
        q = _harm(ctx, "stiff", 0.544, "contact_force", 1, 1.0).value
        r = q / (wr.Wheel.paper().mass * (2 * math.pi * f[1]) ** 2 * z[1])
        return Value(r, fmt(r, 5))
    if i == "steady.stiff.cross":
        return _crossing(ctx)
    if parts[0] == "steady" and parts[1] == "red":
        return _reduced_range(ctx, parts[2], 0.544 if parts[3] == "544" else 0.594, item["value"])
    if i == "find.retransform":
        return _retransform_median(ctx)
    if i == "find.retransform_low":
        return _retransform_low(ctx)
    if i == "find.iso":
        return _iso_excess(ctx)
    if parts[0] == "rand":
        pad, q = parts[1], parts[2]
        if q == "res":
            f, df = analysis.resonance_peak(ctx, pad, 0.544)
            return Value(f, f"{fmt_hz(f)} (± {fmt_fixed(df / 2, 1)})")
        attr = {"w": "rail_displacement", "z": "wheel_displacement", "q": "contact_force"}[q[0]]
        st = analysis.run_stats(ctx, pad, 0.544, False, attr)
        scale = 1e-3 if attr == "contact_force" else 1e6
        return _seeds(ctx, st["mean" if q.endswith("mean") else "rms"], scale)
    if parts[0] == "att":
        pad, bay = parts[1], 0.544 if parts[2] == "544" else 0.594
        attr = "rail_displacement" if parts[3] == "w" else "contact_force"
        lo, hi = item["bands"]
        return _attenuation(ctx, pad, bay, attr, lo, hi, increase=parts[3] == "qinc")
    if i.startswith("speed.pp."):
        nominal = ctx.pinned_pinned(0.544 if parts[2] == "544" else 0.594)[1]
        return Value(float(nominal), f"{nominal:g}")
    if i.startswith("speed.best."):
        bay = 0.544 if parts[2] == "544" else 0.594
        if len(parts) == 3:
            return _best(ctx, bay, item["value"])
        return _pp_at(ctx, bay, "contact_force" if parts[3] == "q" else "rail_displacement",
                      item["speed"])
    raise KeyError(f"published result {i!r}: no computation for it")


# ---------------------------------------------------------------- rows
def _difference(item, v):
    """(difference text, agrees by the yardstick?)."""
    pub, unit, approx = item["value"], item["unit"], item.get("approx", False)
    if v.value is None:
        return "–", False
    if item.get("near_zero"):  # a mean that should vanish: small against the RMS
        return (f"{fmt_fixed(100 * abs(v.value) / v.scale, 1)} % of the RMS",
                abs(v.value) <= yardstick.REL_TOL * v.scale)
    if item.get("kind") == "statement":  # "close": within the reading tolerance of zero
        lo, hi = v.value if isinstance(v.value, tuple) else (v.value, v.value)
        tol = yardstick.DB_TOL if unit == "dB" else 100 * yardstick.REL_TOL
        worst = max(abs(lo), abs(hi))
        return f"{fmt_fixed(worst, 1)} {unit} at worst (tolerance {tol:g} {unit})", worst <= tol
    if item["id"] == "steady.stiff.cross":
        lo, hi = v.value
        tol = yardstick.bound(pub, unit)
        inside = lo - tol <= pub <= hi + tol
        return ("stated value inside ours" if inside else "stated value outside ours"), inside
    if item["id"].startswith("speed.best.") and item["id"].count(".") == 2:
        same = v.value == pub or bool(getattr(v, "equal", False))
        return (f"{v.value - pub:+g} m/s".replace("-", "−")), same
    if isinstance(pub, list) or isinstance(v.value, tuple):
        p = pub if isinstance(pub, list) else [pub, pub]
        o = v.value if isinstance(v.value, tuple) else (v.value, v.value)
        rel = [(x - y) / y for x, y in zip(o, p)]
        ok = all(yardstick.agrees(x, y, unit, approx=approx) for x, y in zip(o, p))
        ok &= not getattr(v, "amplified", None)
        return " / ".join(f"{100 * r:+.1f} %".replace("-", "−") for r in rel), ok
    ok = yardstick.agrees(v.value, pub, unit, v.sd, approx)
    if unit == "dB":
        return f"{fmt_fixed(v.value - pub, 2, True)} dB", ok
    if pub == 0:
        return f"{v.value - pub:+.3g}", ok
    return f"{100 * (v.value - pub) / pub:+.1f} %".replace("-", "−"), ok


def _bound_text(item, v):
    """The yardstick's bound for this row, in words."""
    pub, unit = item["value"], item["unit"]
    if v.value is None or isinstance(pub, list) or item.get("kind") == "statement":
        return "reading tolerance" + (" (≈, 10 %)" if item.get("approx") else "")
    b = yardstick.bound(pub, unit, v.sd, item.get("approx", False))
    spread = v.sd and yardstick.SPREAD * v.sd >= yardstick.tolerance(pub, unit, item.get("approx"))
    return f"± {fmt(b, 2)} {unit}".rstrip() + (" (2 s.d.)" if spread else "")


def _reason(item, ok):
    if ok:
        return ""
    for prefix, reason in REASONS.items():
        if item["id"].startswith(prefix):
            return reason
    return "not explained here (see Differences)"


def _pub_text(item):
    if item.get("kind") == "statement":
        return f"“{item['claim']}” (no number)"
    v = item["value"]
    text = "–".join(f"{x:g}" for x in v) if isinstance(v, list) else f"{v:g}"
    return ("≈ " if item.get("approx") else "") + text


def row_id(item) -> str:
    return "row-" + item["id"].replace(".", "-")


def judged_rows(ctx, data=None):
    """[(item, ours, difference text, agrees?)] for every published result."""
    data = data or load()
    out = []
    for item in data["result"]:
        v = ours(ctx, item)
        diff, ok = _difference(item, v)
        out.append((item, v, diff, ok if v.value is not None else None))
    return out


def results_table(ctx, data=None, judged=None):
    """The numbers the publication states (identities left out): the only
    rows the verdict counts take."""
    judged = judged or judged_rows(ctx, data)
    rows, ids = [], []
    n = len(ctx.settings.seeds)
    for item, v, diff, ok in judged:
        if item.get("identity"):
            continue
        unit = item["unit"]
        verdict = "not computed in this preset" if ok is None else yardstick.verdict(ok)
        rows.append([item["source"], item["quantity"] + (f" ({unit})" if unit else ""),
                     _pub_text(item) + (f" [{item['note']}]" if item.get("note") else ""), v.text,
                     diff, _bound_text(item, v), verdict, _reason(item, ok is not False)])
        ids.append(row_id(item))
    agree = sum(r[6] == yardstick.AGREES for r in rows)
    return Table("Every number of the publication beside this report's", [
        "source", "quantity", "publication", f"this report (± s.d. over {n} seeds)", "difference",
        "agrees within", "verdict", "why it differs"], rows, row_ids=ids,
        note=f"{agree} of {len(rows)} stated numbers and statements agree. {yardstick.RULE} "
             "≈: a value the publication reads off its own plot. Attenuation: the largest over the "
             "bands named, seed mean (band in brackets). Frequency ranges: the harmonics the "
             "dampers reduce by more than 0.5 dB, and those they amplify by more than 0.5 dB "
             "inside the stated range (a range with an amplified harmonic inside differs).")


def derived_table(ctx, data=None, judged=None):
    """The consistency checks: identities any code satisfies (not counted)."""
    judged = judged or judged_rows(ctx, data)
    rows, ids = [], []
    for item, v, diff, ok in judged:
        if not item.get("identity"):
            continue
        rows.append([item["source"], item["quantity"], _pub_text(item), v.text, diff,
                     item["identity"], "holds" if ok else ("–" if ok is None else "fails")])
        ids.append(row_id(item))
    return Table("Consistency checks (identities, not counted as agreement)",
                 ["source", "quantity", "publication", "this report", "difference",
                  "why it must hold", "check"], rows, row_ids=ids,
                 note="Numbers that follow from the inputs or from another row whatever the "
                      "dynamics (V/l, Q₀, the wavenumber range, the band of a stated frequency), "
                      "and two ratios the publication does not state but its numbers imply; "
                      "judged by the same yardstick, shown so that a failure would be seen.")


# ---------------------------------------------------------------- inputs
def _inputs_used(ctx):
    """name -> the value libwr uses (in the publication's unit)."""
    stiff = ctx.track("stiff", 0.544, True)
    soft = ctx.track("soft", 0.594, True)
    rail = stiff.rail
    sl = dict(stiff.attachments[0].params)
    dm = dict(stiff.attachments[1].params)
    w = wr.Wheel.paper()
    rc = wr.Roughness.paper(seed=ctx.settings.seed).config
    return {
        "wheel mass M_w": w.mass,
        "Hertz constant C_H": w.hertz / 1e9,
        "static load Q0": w.load / 1e3,
        "rail mass per length m": rail.rho * rail.area,
        "rail density rho": rail.rho,
        "Young's modulus E": rail.E / 1e9,
        "shear modulus G": rail.G / 1e9,
        "rail loss factor eta": rail.eta,
        "cross-section area S": rail.area,
        "second moment of area I": rail.second_moment,
        "shear coefficient kappa": rail.kappa,
        "half-sleeper mass M_t": sl["m_sleeper"],
        "rail pad stiffness k_p, soft / stiff": [dict(soft.attachments[0].params)["k_pad"] / 1e6,
                                                 sl["k_pad"] / 1e6],
        "rail pad loss factor": sl["eta_pad"],
        "ballast stiffness k_b": sl["k_ballast"] / 1e6,
        "ballast loss factor": sl["eta_ballast"],
        "sleeper bay l, short / long": [stiff.bay, soft.bay],
        "damper masses M1 / M2": [dm["m1"], dm["m2"]],
        "damper stiffnesses k1 / k2": [dm["k1"] / 1e6, dm["k2"] / 1e6],
        "damper loss factors eta1 / eta2": [dm["eta1"], dm["eta2"]],
        "roughness PSD K_r": rc.kr,
        "roughness PSD Omega_0": rc.omega0,
        "roughness PSD exponent n": rc.n,
        "wavenumber range Omega_min / Omega_max": [rc.omega_min, rc.omega_max],
        "wavenumber step": rc.d_omega,
        "time step at 60 m/s": ctx.settings.step / 60.0 * 1e3,
    }


def inputs_table(ctx, data=None):
    data = data or load()
    used = _inputs_used(ctx)
    rows = []
    for item in data["input"]:
        pub, ours_ = item["value"], used[item["name"]]
        fmt_v = lambda v: " / ".join(f"{x:.6g}" for x in v) if isinstance(v, list) else f"{v:.6g}"  # noqa: E731
        # 5e-4: the printed rounding of ρS (49.4 for 49.39) passes, 0.595 against 0.594 does not
        same = np.allclose(np.atleast_1d(pub), np.atleast_1d(ours_), rtol=5e-4)
        rows.append([item["name"], fmt_v(pub), fmt_v(ours_), item["unit"],
                     "same" if same else (item.get("note") or "differs")])
    return Table("Table 1 of the publication: the inputs, and the values libwr uses",
                 ["parameter", "publication", "used here", "unit", "check"], rows,
                 note=f"ρS = {used['rail mass per length m']:.2f} kg/m, printed rounded. The time step is "
                      "the report's travel per step at 60 m/s (a preset with a coarser step differs).")
