"""Figures 17-19: the speed study (stiff pads, both bays): band spectra of
the rail displacement and the contact force, the dampers' attenuation per
band, and the attenuation at the pinned-pinned band against speed, with
the spread over the roughness realisations and whether the best speed can
be told apart from the runner-up."""
from __future__ import annotations

import matplotlib
import numpy as np

import wheelrail as wr

from .. import analysis
from ..registry import figure
from .common import (QMAP, SERVICE_NOTE, Figure, Table, band_axis, fmt, fmt_fixed, mark_service_speed,
                     new_figure, panel_label, png_uri, pm)

PAD = "stiff"
#: Figure 19's colours: one per quantity (both in each bay's panel)
ATTR_COLOR = {"rail_displacement": "#1f5fa8", "contact_force": "#d4541b"}
BAYS = (0.544, 0.594)
ATTRS = ("rail_displacement", "contact_force")


def _colours(speeds):
    cmap = matplotlib.colormaps["viridis"]
    n = max(1, len(speeds) - 1)
    return {v: cmap(0.9 * i / n) for i, v in enumerate(speeds)}


@figure("17", "speed", "Rail displacement and contact force spectra, stiff pads, "
        "{speed_lo:g}–{speed_hi:g} m/s")
def fig17(ctx, spec=None):
    s = ctx.settings
    col_of = _colours(s.speeds)
    fig, ax = new_figure(2, 2, height=6.0, sharex=True)
    rows = []
    c = None
    for j, bay in enumerate(BAYS):
        for i, attr in enumerate(ATTRS):
            a = ax[i][j]
            ref, lname = QMAP[attr][4], QMAP[attr][5]
            for v in s.speeds:
                for d, ls in ((False, "-"), (True, "--")):
                    c, ms = analysis.bands(ctx, analysis.rough_key(ctx, PAD, bay, d, v), attr)
                    a.plot(c, 10 * np.log10(ms / ref ** 2), ls=ls, color=col_of[v], lw=1.0,
                           label=f"{v:g} m/s" + (", with dampers" if d else ""))
            band_axis(a, c, wr.spectra.labels(c))
            a.set_ylabel(f"level ({lname})")
            panel_label(a, f"({'abcd'[2 * i + j]}) {QMAP[attr][1]}, bay {bay} m")
            if i == 1:
                a.set_xlabel("one-third-octave band (Hz)")
        for v in s.speeds:
            row = [f"{bay}", f"{v:g}"]
            for attr in ATTRS:
                sc = 1e6 if attr != "contact_force" else 1.0
                for d in (False, True):
                    _, ms = analysis.bands(ctx, analysis.rough_key(ctx, PAD, bay, d, v), attr)
                    row.append(fmt(np.sqrt(ms.sum()) * sc, 4))
            rows.append(row)
    h = [matplotlib.lines.Line2D([], [], color="k", ls="-", label="without dampers"),
         matplotlib.lines.Line2D([], [], color="k", ls="--", label="with dampers")]
    hs, ls = ax[0][0].get_legend_handles_labels()
    keep = [k for k, lab in enumerate(ls) if "with dampers" not in lab]
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.legend([hs[k] for k in keep] + h, [ls[k] for k in keep] + [x.get_label() for x in h],
               loc="lower center", ncol=len(keep) + 2, fontsize=7.5, frameon=False)
    uri = png_uri(fig)
    tab = Table(f"RMS in the 31.5–1600 Hz bands, stiff pads (seed {s.seed})",
                ["bay (m)", "V (m/s)", "w without (μm)", "w with (μm)", "Q without (N)", "Q with (N)"], rows)
    return Figure("One-third-octave levels of the rail displacement and the contact force for each speed "
                  f"(colour), without (solid) and with (dashed) dampers, bays {BAYS[0]} m (a, c) and "
                  f"{BAYS[1]} m (b, d); roughness seed {s.seed}.", uri, [tab],
                  summary=f"The RMS contact force without dampers rises from {rows[0][4]} N at "
                          f"{s.speeds[0]:g} m/s to {rows[len(s.speeds) - 1][4]} N at {s.speeds[-1]:g} m/s "
                          f"(bay {BAYS[0]} m)")


F_LO, F_HI = analysis.SPEED_BANDS


@figure("18", "speed", "Attenuation by the dampers, stiff pads, {speed_lo:g}–{speed_hi:g} m/s "
        "({f_lo:g}–{f_hi:g} Hz)", f_lo=F_LO, f_hi=F_HI)
def fig18(ctx, spec=None):
    s = ctx.settings
    col_of = _colours(s.speeds)
    fig, ax = new_figure(2, 2, height=6.2, sharex=True, sharey=True)
    att = {}
    c = None
    for j, bay in enumerate(BAYS):
        for i, attr in enumerate(ATTRS):
            a = ax[i][j]
            for k, v in enumerate(s.speeds):
                c, A = analysis.attenuation_seeds(ctx, PAD, bay, attr, v, fmin=F_LO, fmax=F_HI)
                mean, sd, half = analysis.stats(A)
                att[(bay, attr, v)] = (mean, sd)
                shift = 10 ** (0.008 * (k - 0.5 * (len(s.speeds) - 1)))
                a.errorbar(c * shift, mean, yerr=sd, marker="o", ms=2.5, color=col_of[v],
                           label=f"{v:g} m/s", lw=0.9, elinewidth=0.6, capsize=1.2)
            a.axhline(0, color="0.3", lw=0.7)
            band_axis(a, c, wr.spectra.labels(c))
            panel_label(a, f"({'abcd'[2 * i + j]}) {QMAP[attr][1]}, bay {bay} m")
            if j == 0:
                a.set_ylabel("attenuation (dB)")
            if i == 1:
                a.set_xlabel("one-third-octave band (Hz)")
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    hs, ls = ax[0][0].get_legend_handles_labels()
    fig.legend(hs, ls, loc="lower center", ncol=len(hs), fontsize=7.5, frameon=False)
    uri = png_uri(fig)
    labels = wr.spectra.labels(c)
    summary = []
    for v in s.speeds:
        row = [f"{v:g}"]
        for bay in BAYS:
            for attr in ATTRS:
                mean, sd = att[(bay, attr, v)]
                k = int(np.argmax(mean))
                row.append(f"{pm(mean[k], sd[k], 2)} ({labels[k]})")
        summary.append(row)
    n = len(s.seeds)
    tables = [Table(f"Largest mean attenuation per speed, dB ± s.d. over {n} seeds (band, Hz)",
                    ["V (m/s)"] + [f"{'w' if a == 'rail_displacement' else 'Q'}, {b} m"
                                   for b in BAYS for a in ATTRS], summary)]
    for bay in BAYS:
        for attr in ATTRS:
            tables.append(Table(f"Attenuation of the {QMAP[attr][1]}, bay {bay} m (dB, mean ± s.d.)",
                                ["band (Hz)"] + [f"{v:g} m/s" for v in s.speeds],
                                [[labels[i]] + [pm(att[(bay, attr, v)][0][i], att[(bay, attr, v)][1][i], 2)
                                                for v in s.speeds]
                                 for i in range(len(c))], collapsed=True))
    sd_all = np.concatenate([att[k][1] for k in att])
    return Figure("Attenuation per one-third-octave band of the rail displacement and the contact force "
                  f"for each speed, bays {BAYS[0]} m (a, c) and {BAYS[1]} m (b, d): mean over {n} "
                  "roughness realisations, bars ± one standard deviation; markers of one band side by "
                  "side.", uri, tables,
                  summary=f"The attenuation per band varies by {fmt_fixed(np.median(sd_all), 2)} dB "
                          f"(median standard deviation over seeds) between realisations")


@figure("19", "speed", "Attenuation at the pinned–pinned band against speed")
def fig19(ctx, spec=None):
    s = ctx.settings
    fig, ax = new_figure(1, 2, height=3.6, sharey=True)
    series = {}
    # the publication's panels: one per bay, both quantities in each
    for j, bay in enumerate(BAYS):
        a = ax[0][j]
        nominal = ctx.pinned_pinned(bay)[1]
        for k, attr in enumerate(ATTRS):
            A = analysis.pp_series(ctx, bay, attr)
            mean, sd, half = analysis.stats(A)
            series[(bay, attr)] = (mean, sd, half)
            v = np.array(s.speeds) + 0.6 * (k - 0.5)
            colour = ATTR_COLOR[attr]
            a.errorbar(v, mean, yerr=sd, fmt="o-", color=colour, capsize=2.5, label=QMAP[attr][1])
            kb = analysis.best_speed(ctx, bay, attr)[0]
            a.plot([v[kb]], [mean[kb]], "*", color=colour, ms=11, label=f"best speed, {QMAP[attr][1]}")
        a.set_xlabel("wheel speed V (m/s)")
        panel_label(a, f"({'ab'[j]}) bay {bay} m, {nominal:g} Hz band")
        mark_service_speed(a)
    ax[0][0].set_ylabel("attenuation at the pinned–pinned band (dB)")
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    hs, ls = ax[0][0].get_legend_handles_labels()
    keep = [i for i, lab in enumerate(ls) if not lab.startswith("best")]
    fig.legend([hs[i] for i in keep], [ls[i] for i in keep], loc="upper center", ncol=2, frameon=False)
    uri = png_uri(fig)
    n = len(s.seeds)
    cols = ["V (m/s)"]
    for bay in BAYS:
        nominal = ctx.pinned_pinned(bay)[1]
        cols += [f"w, {bay} m ({nominal:g} Hz)", f"Q, {bay} m ({nominal:g} Hz)"]
    rows = [[f"{v:g}"] + [pm(series[(b, a)][0][i], series[(b, a)][1][i], 2) for b in BAYS for a in ATTRS]
            for i, v in enumerate(s.speeds)]
    best, verdicts = ["best speed (seed mean)"], []
    for b in BAYS:
        for a in ATTRS:
            k, k2, d, half, ok = analysis.best_speed(ctx, b, a)
            best.append(f"{s.speeds[k]:g} m/s")
            verdicts.append([f"{b}", QMAP[a][1], f"{s.speeds[k]:g}", f"{s.speeds[k2]:g}",
                             f"{fmt_fixed(d, 2, True)} ± {fmt_fixed(half, 2)}",
                             "yes" if ok else "no: cannot be told apart"])
    rows.append(best)
    tab = Table(f"Attenuation at the pinned–pinned band (dB, mean ± s.d. over {n} seeds)", cols, rows)
    tab2 = Table("Can the best speed be told from the runner-up?",
                 ["bay (m)", "quantity", "best (m/s)", "runner-up (m/s)",
                  "paired difference (dB, ± 90 % half-width)", "distinguishable"], verdicts,
                 note=f"Paired over the {n} seeds (the same realisations at every speed): the best speed "
                      "is distinguishable when the mean difference exceeds the half-width of its 90 % "
                      "Student-t interval.")
    pp = ", ".join(f"{ctx.pinned_pinned(b)[1]:g} Hz band for bay {b} m" for b in BAYS)
    k0 = analysis.best_speed(ctx, BAYS[0], "contact_force")
    return Figure(f"Attenuation by the dampers in the band of the pinned–pinned resonance ({pp}) of the "
                  f"rail displacement and the contact force, bay {BAYS[0]} m (a) and {BAYS[1]} m (b): mean "
                  f"over {n} roughness realisations, bars ± one standard deviation; stars: the best speed "
                  f"by the mean. {SERVICE_NOTE}", uri, [tab, tab2],
                  summary=f"Bay {BAYS[0]} m, contact force: best at {s.speeds[k0[0]]:g} m/s, "
                          f"{'distinguishable' if k0[4] else 'not distinguishable'} from "
                          f"{s.speeds[k0[1]]:g} m/s over {n} seeds")
