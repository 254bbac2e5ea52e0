"""What this project does differently from the publication and why, and
the differences that remain unexplained: paragraphs whose numbers are
computed here (from the analyses and the comparison), never typed in."""
from __future__ import annotations

import numpy as np

import wheelrail as wr

from . import analysis, comparison
from . import multiwheel as mw
from .context import case_key
from .figures.common import Table, fmt, fmt_fixed


def _static_bias(ctx):
    rows, out = [], {}
    for pad in ("stiff", "soft"):
        key = case_key(pad, 0.544, False, ctx.settings.speed, "smooth")
        r = ctx.results[key]
        w = float(r.rail_displacement[ctx.steady(r)].mean())
        w0 = analysis.static_deflection(ctx.track(pad, 0.544, False))
        out[pad] = (w, w0)
        rows.append([pad, fmt(w * 1e6, 4), fmt(w0 * 1e6, 4), f"{100 * (w / w0 - 1):+.1f} %".replace("-", "−")])
    tab = Table("Mean rail displacement on a smooth rail against the static deflection (bay 0.544 m, "
                "no dampers)", ["pad", "moving, mean (μm)", "static, Q₀ G(0) bay mean (μm)", "excess"],
                rows)
    # the excess does not grow with speed: not the moving load's dynamic amplification
    w0 = out["stiff"][1]
    speed_rows, excess = [], []
    for v in ctx.settings.speeds:
        m = analysis.run_stats(ctx, "stiff", 0.544, False, "rail_displacement", v)["mean"]
        excess.append(100 * (m.mean() / w0 - 1))
        speed_rows.append([f"{v:g}", fmt(m.mean() * 1e6, 4), f"{excess[-1]:+.2f} %".replace("-", "−")])
    speed_tab = Table(f"Mean rail displacement against speed (stiff pad, bay 0.544 m, rough runs, seed "
                      f"mean over {len(ctx.settings.seeds)})", ["V (m/s)", "mean (μm)", "excess over static"],
                      speed_rows)
    return [tab, speed_tab], out, (min(excess), max(excess), excess[0], excess[-1])


def _passivity(ctx):
    """{track name: (largest margin / |A00|, at Hz)} of the bogie's rail
    coupling with the truncated tables (Figure 29(c)), and the causal ones."""
    out = {}
    data = mw.runs(ctx)
    for (pad, dmp), d in data.items():
        c = wr.spectra.centres(wr.spectra.band_numbers(31.5, 1600.0))
        for tag, dd in (("", d), (", causal tables", d.get("causal"))):
            if dd is None:
                continue
            f, mg = mw.rail_margin(ctx, dd, c)
            k = int(np.argmax(mg))
            out[f"{pad}, {'with' if dmp else 'without'} dampers{tag}"] = (float(mg[k]), float(f[k]))
    return out


def _passivity_section(ctx):
    margins = _passivity(ctx)
    feeding = {k: v for k, v in margins.items() if v[0] > 0}
    rows = [[k, fmt(m, 3), fmt(f, 4), "no" if m > 0 else "yes"] for k, (m, f) in margins.items()]
    text = (f"With two wheels on one rail the truncated method's coupling between them is not "
            f"passive on {sum('causal' not in k for k in feeding)} of "
            f"{sum('causal' not in k for k in margins)} tracks "
            + (f"({', '.join(f'{k}: margin {fmt(m, 3)} |A₀₀| at {fmt(f, 4)} Hz' for k, (m, f) in feeding.items())})"
               if feeding else "") +
            ": the rail can feed energy into the wheels' loop, which the publication's single "
            "wheel never meets. The cause is the Heaviside truncation of the hysteretic damping's "
            "non-causal response, the same that biases the static part; the causal tables "
            "(g_c(t) = H(t)(g(t) − g(−t))) are passive. Figure 29(c) plots the margins.")
    return {"id": "diff-passivity", "title": "Several wheels: the truncated method is not passive",
            "text": [text], "tables": [Table("Largest passivity margin of the bogie's rail coupling",
                                             ["track", "largest margin / |A₀₀|", "at (Hz)", "passive"],
                                             rows)]}, feeding, margins


def findings(ctx, judged):
    """[(sentence with its number, anchor)]: what this project found against
    or beyond the publication."""
    by_id = {item["id"]: (item, v) for item, v, _, _ in judged}
    out = []
    _, v = by_id["find.retransform"]
    out.append((f"Figure 7: the re-transformed receptance differs from Eq. 8 by {v.text} in the "
                "1–2.5 kHz bands, where the dampers act; the publication calls it quite close",
                "row-find-retransform"))
    _, v = by_id["find.retransform_low"]
    out.append((f"Figure 7: the re-transform first comes within 5 % of Eq. 8 at {v.text}, not "
                "only below 20 Hz as the publication says", "row-find-retransform_low"))
    _, v = by_id["find.iso"]
    lo, hi = v.value
    out.append((f"Figure 3(b): Table 1's roughness level minus the ISO 3095 limit is "
                f"{fmt_fixed(lo, 1, True)} to {fmt_fixed(hi, 1, True)} dB per band ({v.text.split('; ')[1]}); "
                "the publication calls it very close to the maximum allowed", "row-find-iso"))
    bias = {p: _static_bias_pct(ctx, p) for p in ("stiff", "soft")}
    out.append((f"The Heaviside truncation biases the mean rail displacement by "
                f"{fmt_fixed(bias['stiff'], 1, True)} % (stiff) and {fmt_fixed(bias['soft'], 1, True)} % "
                "(soft) above the static deflection, and the publication's means carry the same "
                "bias", "diff-static"))
    _, feeding, margins = _passivity_section(ctx)
    truncated = [k for k in margins if "causal" not in k]
    out.append((f"Several wheels: the truncated method's rail coupling is not passive on "
                f"{sum(k in feeding for k in truncated)} of {len(truncated)} tracks "
                f"({', '.join(k for k in truncated if k in feeding)}); the causal tables are "
                "passive", "diff-passivity"))
    readings = ctx.cache.get("readings_outcome")
    if readings:
        out.append((readings, "fig21"))
    return out


def _static_bias_pct(ctx, pad):
    r = ctx.results[case_key(pad, 0.544, False, ctx.settings.speed, "smooth")]
    w = float(r.rail_displacement[ctx.steady(r)].mean())
    return 100 * (w / analysis.static_deflection(ctx.track(pad, 0.544, False)) - 1)


def sections(ctx):
    """[{'id', 'title', 'text': [paragraphs], 'tables': [...]}]."""
    s = ctx.settings
    bias_tabs, bias, (ex_lo, ex_hi, ex_first, ex_last) = _static_bias(ctx)
    ex = {p: 100 * (w / w0 - 1) for p, (w, w0) in bias.items()}
    rt = {d: analysis.retransform_bands(ctx, "stiff", 0.544, d) for d in (False, True)}
    fc = rt[False][0]
    lo = min(float(np.nanmin(m)) for _, m in rt.values()) * 100
    hi = max(float(np.nanmax(m)) for _, m in rt.values()) * 100
    data = comparison.load()
    items = {it["id"]: it for it in data["result"]}
    harm = []
    for i in ("steady.stiff.z1", "steady.stiff.w1", "steady.stiff.q1", "steady.stiff.q2",
              "steady.soft.z1", "steady.soft.w1", "steady.soft.q1"):
        v = comparison.ours(ctx, items[i])
        harm.append(100 * (1 - v.value / items[i]["value"]))
    att = []
    for i in ("att.stiff.544.w", "att.stiff.544.q", "att.stiff.594.w", "att.stiff.594.q"):
        v = comparison.ours(ctx, items[i])
        att.append(v.value / items[i]["value"])
    pub_ex = {p: 100 * (items[f"rand.{p}.w_mean"]["value"] * 1e-6 / bias[p][1] - 1)
              for p in ("stiff", "soft")}
    best = [comparison.ours(ctx, items[i]).text for i in ("speed.best.544", "speed.best.594")]
    pub_best = [f"{items[i]['value']:g}" for i in ("speed.best.544", "speed.best.594")]
    done = [
        {"id": "diff-kernel", "title": "The moving-source kernel",
         "text": ["The rail deflection under the wheel is the convolution of the contact-force history "
                  "with the Green's function from the force's position at the earlier time to the wheel's "
                  "position now, g(Vt, Vτ, t − τ). The publication's Eq. 16 prints the fixed-point "
                  "function g(Vt, Vt, t − τ). The project runs both (Figure 21): "
                  + ctx.cache.get("eq16_sentence", "the fixed-point run is in Figure 21") +
                  "; the moving-source form is kept for the paper cases. The kernel table is exact "
                  "for a bay holding a whole number of steps."], "tables": []},
        {"id": "diff-static", "title": "The Heaviside truncation's static bias",
         "text": [f"Dropping the response the hysteretic model predicts before t = 0 changes the static "
                  f"part of g: on a smooth rail the mean rail displacement exceeds the static deflection "
                  f"under Q₀ by {fmt_fixed(ex['stiff'], 1)} % (stiff pads) and {fmt_fixed(ex['soft'], 1)} % "
                  f"(soft pads) at {s.speed:g} m/s. From {min(s.speeds):g} to {max(s.speeds):g} m/s the "
                  f"excess lies between {fmt_fixed(ex_lo, 1)} and {fmt_fixed(ex_hi, 1)} % (stiff pads, "
                  "rough runs)" + ("; it does not grow with speed, as the moving load's dynamic "
                  "amplification would on approaching a critical speed, so it is not that. "
                  if ex_first >= ex_last - 0.1 * abs(ex_first) else
                  "; it grows with speed, so part of it may be the moving load's dynamic "
                  "amplification. ") +
                  "The mean displacements of the tables below carry this "
                  f"bias; so do the publication's: its mean rail displacements on the rough rail exceed "
                  f"the same static deflections by {fmt_fixed(pub_ex['stiff'], 1)} % (stiff) and "
                  f"{fmt_fixed(pub_ex['soft'], 1)} % (soft)."],
         "tables": bias_tabs},
        {"id": "diff-retransform", "title": "The re-transform error in the dampers' band",
         "text": [f"Transforming the truncated g back gives a receptance that departs from the exact one "
                  f"by {fmt_fixed(lo, 0)}–{fmt_fixed(hi, 0)} % (median per one-third-octave band) in the "
                  f"{fc[0]:g}–{fc[-1]:g} Hz bands (Figure 7), inside the band where the dampers work; the publication "
                  "calls the two curves close. This error enters the moving-wheel results through the "
                  "kernel."], "tables": []},
        {"id": "diff-unexplained", "title": "Differences that remain unexplained",
         "text": [f"The steady-state harmonics of Figures 8–9 are {fmt_fixed(min(harm), 0)}–"
                  f"{fmt_fixed(max(harm), 0)} % below the publication's, while their ratios agree "
                  "(z₁/w₁ in the table above).",
                  f"With stiff pads the dampers' largest attenuation is {fmt_fixed(min(att), 2)}–"
                  f"{fmt_fixed(max(att), 2)} times the publication's dB (rail displacement and contact "
                  "force, both bays).",
                  f"The best speeds: publication {pub_best[0]} m/s (bay 0.544 m) and {pub_best[1]} m/s "
                  f"(0.594 m); this report {best[0]} and {best[1]} m/s.",
                  "The spread over realisations (error bars) and the convergence table bound what the "
                  "roughness realisation and the numerical settings can contribute to these three."],
         "tables": []},
        _passivity_section(ctx)[0],
        {"id": "explaining-differences", "title": "Explaining the remaining differences",
         "text": ["Whether a physically plausible track explains them is tested in the section "
                  "“Why our numbers differ from the publication's” (Figures 20 and 21, listed in the "
                  "contents): "
                  "a track fitted to the publication's stated receptance features, and the harmonics, "
                  "mean displacement and damper attenuations it then predicts, beside the "
                  "sensitivities of the harmonics to each parameter; and alternative readings of "
                  "the support model (the full sleeper mass, viscous instead of hysteretic damping, "
                  "pad and ballast swapped or in parallel, a finite row of supports), each run "
                  "beside Table 1. The publication's cases above "
                  "stay those of its Table 1; the variants are shown only there, labelled as such."],
         "tables": []},
    ]
    return done
