"""Figures 12-16: the wheel on the random roughness at the main speed: time
series and amplitude spectra, one-third-octave mean-square spectra without
and with dampers, and the dampers' attenuation per band with its spread
over the roughness realisations (seeds)."""
from __future__ import annotations

import numpy as np

import wheelrail as wr

from .. import analysis
from ..registry import figure
from .common import (BAY_COLOR, C_WITH, C_WITHOUT, QMAP, QUANTITIES, Figure, Table,
                     band_axis, fmt, fmt_fixed, new_figure, panel_label, png_uri, pm)


@figure("13", "random", "Random roughness at {speed:g} m/s, {pad} pad, bay {bay:g} m, no dampers",
        pad="soft", bay=0.544)
@figure("12", "random", "Random roughness at {speed:g} m/s, {pad} pad, bay {bay:g} m, no dampers",
        pad="stiff", bay=0.544)
def fig_series(ctx, spec):
    pad, bay = dict(spec.params)["pad"], dict(spec.params)["bay"]
    s = ctx.settings
    r = ctx.result(pad, bay, False)
    fig, ax = new_figure(3, 2, height=6.6, gridspec_kw={"width_ratios": [1.1, 1]})
    win = r.window(s.skip, s.skip + s.series_window)
    rows = []
    for row, (attr, label, sc, unit, _, _) in enumerate(QUANTITIES):
        y = getattr(r, attr)
        a = ax[row][0]
        a.plot(r.t[win], y[win] * sc, color=C_WITHOUT, lw=0.7, label=label)
        a.set_ylabel(f"{label.split()[-1]} ({unit})")
        panel_label(a, f"({'abc'[row]}) {label}")
        if row == 2:
            a.set_xlabel("time t (s)")
        f, amp = r.amplitude_spectrum(attr, skip=s.skip, window=s.window, segment=s.segment)
        b = ax[row][1]
        keep = (f >= 10) & (f <= 2500)
        b.loglog(f[keep], amp[keep] * sc, color=C_WITHOUT, lw=0.5, label=f"{label}, spectrum")
        b.set_ylabel(f"amplitude ({unit})")
        panel_label(b, f"({'def'[row]}) amplitude spectrum")
        if row == 2:
            b.set_xlabel("frequency (Hz)")
        st = analysis.run_stats(ctx, pad, bay, False, attr)
        tsc, tunit = (1e6, "μm") if unit == "mm" else (1.0, "N")
        seg = y[ctx.rough_window(r)]
        rows.append([label, fmt(seg.mean() * tsc, 4), fmt(seg.std() * tsc, 4),
                     f"{fmt(st['rms'].mean() * tsc, 4)} ± {fmt(st['rms'].std(ddof=1) * tsc, 2)}",
                     fmt(seg.min() * tsc, 4), fmt(seg.max() * tsc, 4), tunit])
    rr = r.roughness[ctx.rough_window(r)]
    rows.append(["roughness at the wheel r", fmt(rr.mean() * 1e6, 3), fmt(rr.std() * 1e6, 4), "–",
                 fmt(rr.min() * 1e6, 4), fmt(rr.max() * 1e6, 4), "μm"])
    fig.tight_layout()
    uri = png_uri(fig)
    n = len(s.seeds)
    tab = Table(f"Random roughness, {pad} pad, bay {bay} m, {s.speed:g} m/s, no dampers",
                ["quantity", "mean", f"RMS, seed {s.seed}", f"RMS, {n} seeds (mean ± s.d.)", "min",
                 "max", "unit"], rows,
                note=f"After the first {s.skip:g} s of a {s.rough_length:g} m run (seed {s.seed}); "
                     f"RMS of the fluctuation about the mean; steps without contact: "
                     f"{r.lost_contact_steps}.")
    q = analysis.run_stats(ctx, pad, bay, False, "contact_force")["rms"]
    return Figure(f"Time series ({s.series_window:g} s shown) and single-sided amplitude spectra of the "
                  f"rail displacement, wheel displacement and contact force (spectra of the fluctuation "
                  f"about the mean after the start-up, seed {s.seed}; "
                  f"{wr.spectra.estimator(s.window, s.segment)}, power scaling).", uri, [tab],
                  summary=f"RMS contact force {fmt(q.mean() / 1e3, 4)} ± {fmt(q.std(ddof=1) / 1e3, 2)} kN "
                          f"over {n} seeds; mean contact force {rows[2][1]} N")


@figure("15", "random", "One-third-octave mean-square spectra at {speed:g} m/s, bay {bay:g} m, "
        "without and with dampers", bay=0.594)
@figure("14", "random", "One-third-octave mean-square spectra at {speed:g} m/s, bay {bay:g} m, "
        "without and with dampers", bay=0.544)
def fig_bands(ctx, spec):
    bay = dict(spec.params)["bay"]
    s = ctx.settings
    fig, ax = new_figure(3, 2, height=7.4, sharex=True)
    levels, summary = {}, []
    c = None
    for col, pad in enumerate(("stiff", "soft")):
        for row, (attr, label, _, _, ref, lname) in enumerate(QUANTITIES):
            a = ax[row][col]
            tot = {}
            for d, colour, name, m in ((False, C_WITHOUT, "without dampers", "o"),
                                       (True, C_WITH, "with dampers", "s")):
                c, Ls = analysis.band_levels_seeds(ctx, pad, bay, d, attr, ref=ref)
                mean, sd, _ = analysis.stats(Ls)
                levels[(pad, d, attr)] = (mean, sd)
                tot[d] = np.array([np.sum(10 ** (L / 10)) for L in Ls]) * ref ** 2
                a.errorbar(c, mean, yerr=sd, marker=m, ms=3.5, color=colour, label=name, capsize=2,
                           lw=1.0, elinewidth=0.8)
            band_axis(a, c, wr.spectra.labels(c))
            a.set_ylabel(f"level ({lname})")
            panel_label(a, f"({'abcdef'[2 * row + col]}) {label}, {pad} pad")
            if row == 2:
                a.set_xlabel("one-third-octave band (Hz)")
            u, sc = ("μm", 1e6) if ref == 1e-6 else ("N", 1.0)
            red = 10 * np.log10(tot[False] / tot[True])
            summary.append([pad, label, fmt(np.sqrt(tot[False]).mean() * sc, 4),
                            fmt(np.sqrt(tot[True]).mean() * sc, 4), u,
                            pm(red.mean(), red.std(ddof=1) if red.size > 1 else 0.0, 2)])
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.legend(*ax[0][0].get_legend_handles_labels(), loc="upper center", ncol=2, frameon=False)
    uri = png_uri(fig)
    labels = wr.spectra.labels(c)
    n = len(s.seeds)
    span = f"{labels[0]}–{labels[-1]} Hz"
    tables = [Table(f"RMS in the {span} bands (mean over {n} seeds)",
                    ["pad", "quantity", "without", "with", "unit", "reduction (dB, ± s.d.)"], summary)]
    for attr, label, _, _, ref, lname in QUANTITIES:
        tables.append(Table(f"Band levels of the {label} ({lname}, mean ± s.d. over {n} seeds)",
                            ["band (Hz)", "stiff, without", "stiff, with", "soft, without", "soft, with"],
                            [[labels[i]] + [pm(levels[(p, d, attr)][0][i], levels[(p, d, attr)][1][i],
                                               signed=False)
                                            for p in ("stiff", "soft") for d in (False, True)]
                             for i in range(len(c))], collapsed=True))
    sd_all = np.concatenate([levels[k][1] for k in levels])
    return Figure(f"Levels of the mean square per one-third-octave band ({span}) of the rail "
                  "displacement, wheel displacement and contact force, stiff (a, c, e) and soft (b, d, f) pads: "
                  f"mean over {n} roughness realisations, bars ± one standard deviation of a single "
                  f"{s.rough_length:g} m run; {wr.spectra.estimator(s.window, s.segment)}.", uri, tables,
                  summary=f"Band levels vary by {fmt_fixed(np.median(sd_all), 2)} dB (median standard "
                          f"deviation over seeds) from one {s.rough_length:g} m realisation to another")


@figure("16", "random", "Attenuation by the rail dampers at {speed:g} m/s")
def fig16(ctx, spec=None):
    s = ctx.settings
    configs = [(p, b) for p in ("stiff", "soft") for b in (0.544, 0.594)]
    # the publication's panels: rows rail displacement, contact force;
    # columns stiff, soft pads; both bays in each panel
    fig, ax = new_figure(2, 2, height=6.4, sharey=True, sharex=True)
    att = {}
    c = None
    for row, attr in enumerate(("rail_displacement", "contact_force")):
        for col, pad in enumerate(("stiff", "soft")):
            a = ax[row][col]
            for k, bay in enumerate((0.544, 0.594)):
                c, A = analysis.attenuation_seeds(ctx, pad, bay, attr)
                mean, sd, half = analysis.stats(A)
                att[(pad, bay, attr)] = (mean, sd, half)
                shift = 10 ** (0.012 * (k - 0.5))  # side by side within the band
                a.errorbar(c * shift, mean, yerr=sd, ls="-", marker="o" if k == 0 else "s",
                           ms=3, color=BAY_COLOR[bay], label=f"bay {bay} m", capsize=1.5,
                           elinewidth=0.7, lw=1.0)
            a.axhline(0, color="0.3", lw=0.7)
            band_axis(a, c, wr.spectra.labels(c))
            if row == 1:
                a.set_xlabel("one-third-octave band (Hz)")
            if col == 0:
                a.set_ylabel("attenuation (dB)")
            panel_label(a, f"({'abcd'[2 * row + col]}) {QMAP[attr][1]}, {pad} pads")
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.legend(*ax[0][0].get_legend_handles_labels(), loc="upper center", ncol=2, frameon=False)
    uri = png_uri(fig)
    labels = wr.spectra.labels(c)
    n = len(s.seeds)
    summary = []
    for p, b in configs:
        i_pp = analysis.pp_index(ctx, c, b)
        for attr in ("rail_displacement", "contact_force"):
            mean, sd, half = att[(p, b, attr)]
            i = int(np.argmax(mean))
            summary.append([f"{p}, {b}", QMAP[attr][1], f"{labels[i]}", pm(mean[i], sd[i], 2),
                            f"{labels[i_pp]}", pm(mean[i_pp], sd[i_pp], 2), fmt_fixed(half[i_pp], 2)])
    tables = [Table(f"Largest attenuation and attenuation at the pinned–pinned band (dB, mean ± s.d. "
                    f"over {n} seeds)",
                    ["pad, bay (m)", "quantity", "best band (Hz)", "A (dB)", "p–p band (Hz)", "A (dB)",
                     "90 % half-width of the mean (dB)"], summary)]
    for attr in ("rail_displacement", "contact_force"):
        tables.append(Table(f"Attenuation of the {QMAP[attr][1]} per band (dB, mean ± s.d.)",
                            ["band (Hz)"] + [f"{p}, {b}" for p, b in configs],
                            [[labels[i]] + [pm(att[(p, b, attr)][0][i], att[(p, b, attr)][1][i], 2)
                                            for p, b in configs]
                             for i in range(len(c))], collapsed=True))
    best = max(summary, key=lambda r: float(r[5].split(" ±")[0].replace("−", "-")))
    return Figure("A = 10 log₁₀(X²_without / X²_with) per one-third-octave band of the rail displacement "
                  "(a, b) and the contact force (c, d), stiff (a, c) and soft (b, d) pads, both bays in "
                  f"each panel (positive: the dampers reduce the quantity); mean over {n} roughness realisations (the same with and without "
                  "dampers), bars ± one standard deviation; markers of one band are drawn side by side.",
                  uri, tables,
                  summary=f"At the pinned–pinned band the largest mean attenuation is {best[5]} dB "
                          f"({best[1]}, {best[0]} m, {best[4]} Hz band)")
