"""Rolling noise of the publication's eight tracks at 60 m/s (ours: the
publication stops at vibration): sound power of rail, sleepers and wheel per
band, the dampers' reduction beside the decay-rate estimate, the contact
filters against the CNOSSOS-EU table, and the track transfer functions
against the directive's pad classes.  Model and assumptions: docs/noise.md."""
from __future__ import annotations


import numpy as np

import wheelrail as wr
from wheelrail import cnossos, contact_filter as cf
from wheelrail.noise import NoiseSettings, reduction, rolling_noise

from ..registry import figure
from .common import C_WITH, C_WITHOUT, Figure, Table, fmt_fixed, new_figure, panel_label, png_uri

PADS = ("stiff", "soft")
BAYS = (0.544, 0.594)
SPEED = 60.0


def _quick(ctx):
    return getattr(ctx.settings, "name", "") == "quick"


def _settings(ctx):
    quick = _quick(ctx)
    # quick: 8 mm panels (1.5 % off in sigma, 0.07 dB) and fewer lines
    return NoiseSettings(lines=2, positions=2, rail_panel=0.008) if quick else NoiseSettings()


def _all(settings):
    """A pool task: the rolling noise of the eight paper tracks, in one
    process because the rail's radiation efficiency, the same for every
    track, is most of the first track's time and is cached per process."""
    return {(p, b, d): rolling_noise(wr.Track.paper(p, bay=b, dampers=d), speed=SPEED,
                                     settings=settings) for p, b, d in TRACKS}


#: the eight paper tracks
TRACKS = tuple((p, b, d) for p in PADS for b in BAYS for d in (False, True))


def start(ctx):
    """Start the eight tracks' rolling noise (on the report's pool, if any:
    the results depend on the tracks' parameters and the settings only)."""
    return ctx.background(("noise",), _all, _settings(ctx))


def _results_of(ctx):
    """{(pad, bay, dampers): NoiseResult} of the eight paper tracks."""
    return start(ctx).result()


@figure("N1", "noise", "Rolling noise at 60 m/s: sound power per axle of rail, sleepers and wheel")
def fig_power(ctx, spec=None):
    res = _results_of(ctx)
    fig, ax = new_figure(2, 2, height=5.8, sharex=True, sharey=True)
    rows = []
    for i, p in enumerate(PADS):
        for j, b in enumerate(BAYS):
            a = ax[i][j]
            for d, colour in ((False, C_WITHOUT), (True, C_WITH)):
                r = res[(p, b, d)]
                tag = "with" if d else "without"
                a.semilogx(r.freq, r.lw_rail, color=colour, label=f"rail, {tag} dampers")
                a.semilogx(r.freq, r.lw_sleeper, color=colour, ls="--", label=f"sleepers, {tag}")
                a.semilogx(r.freq, r.lw_wheel, color=colour, ls=":", label=f"wheel, {tag}")
                t = r.totals()
                rows.append([p, f"{b}", tag, fmt_fixed(t["lw_rail_a"]), fmt_fixed(t["lw_sleeper_a"]),
                             fmt_fixed(t["lw_wheel_a"]), fmt_fixed(t["lw_total_a"]), fmt_fixed(t["lp_eq_a"])])
            a.set_ylim(40, 125)
            a.grid(True, which="both", alpha=0.3)
            panel_label(a, f"({'abcd'[2 * i + j]}) {p} pad, bay {b} m")
            if j == 0:
                a.set_ylabel("L_W per axle (dB re 1 pW)")
            if i == 1:
                a.set_xlabel("one-third-octave band (Hz)")
    ax[0][0].legend(loc="lower center", fontsize=6, ncol=2)
    fig.tight_layout()
    head = res[("stiff", 0.544, False)].totals()
    return Figure(
        "Sound power per axle (two wheels, two rails) per one-third-octave band, rail (BEM radiation "
        "of a 49E1 outline), half-sleepers (baffled pistons) and wheel (rigid, rim as an oscillating "
        "cylinder), for the ISO 3095 limit roughness and the 2D contact filter at 60 m/s; pass-by "
        "L_Aeq over a 4-axle train at 7.5 m, 1.2 m above the rail.",
        png_uri(fig),
        [Table("A-weighted totals (dB(A))", ["pad", "bay (m)", "dampers", "rail L_WA", "sleepers L_WA",
                                             "wheel L_WA", "total L_WA", "pass-by L_pAeq"], rows)],
        summary=f"stiff pads, bay 0.544 m, no dampers: total {head['lw_total_a']:.1f} dB(A) per axle, "
                f"rail {head['lw_rail_a']:.1f} dB(A)")


@figure("N2", "noise", "What the dampers buy: sound power reduction and 10 lg(DR_with / DR_without)")
def fig_reduction(ctx, spec=None):
    res = _results_of(ctx)
    fig, ax = new_figure(1, 2, height=3.4, sharey=True)
    rows, band_rows = [], []
    for j, b in enumerate(BAYS):
        a = ax[0][j]
        for p, ls in (("stiff", "-"), ("soft", "--")):
            red = reduction(res[(p, b, False)], res[(p, b, True)])
            f = res[(p, b, False)].freq
            lines = 16 if _quick(ctx) else 64
            dr0 = ctx.track(p, b, False).decay_rate(bands=list(f[(f >= 100) & (f <= 5000)]),
                                                    lines_per_band=lines)
            dr1 = ctx.track(p, b, True).decay_rate(bands=list(dr0.band_hz), lines_per_band=lines)
            est = 10 * np.log10(dr1.decay_rate_db_per_m / dr0.decay_rate_db_per_m)
            a.semilogx(f, red["rail"], color=C_WITH, ls=ls, label=f"rail L_W, {p}")
            a.semilogx(f, red["total"], color="k", ls=ls, lw=0.8, label=f"total L_W, {p}")
            a.semilogx(dr0.band_hz, est, color=C_WITHOUT, ls=ls, marker="o", ms=3,
                       label=f"10 lg(DR ratio), {p}")
            r0 = res[(p, b, False)]
            est_rail = r0.lw_rail.copy()
            est_rail[(f >= 100) & (f <= 5000)] -= est            # the estimate applied to the rail
            est_a = r0.a_total(r0.lw_rail) - r0.a_total(est_rail)
            rows.append([p, f"{b}", fmt_fixed(red["rail_a"], 2), fmt_fixed(est_a, 2),
                         fmt_fixed(red["track_a"], 2), fmt_fixed(red["total_a"], 2)])
            for fk, rr, e in zip(dr0.band_hz, red["rail"][(f >= 100) & (f <= 5000)], est):
                band_rows.append([p, f"{b}", f"{fk:g}", fmt_fixed(rr, 2), fmt_fixed(e, 2)])
        a.grid(True, which="both", alpha=0.3)
        panel_label(a, f"({'ab'[j]}) bay {b} m")
        a.set_xlabel("one-third-octave band (Hz)")
    ax[0][0].set_ylabel("reduction (dB)")
    ax[0][0].legend(fontsize=6)
    fig.tight_layout()
    s = rows[0]
    return Figure(
        "Reduction of the rail's and the total sound power per band by the rail dampers, beside the "
        "usual estimate 10 lg(DR_with / DR_without) from the EN 15461 decay rates of the same tracks. "
        "The estimate assumes the rail power is proportional to the squared point velocity over the "
        "decay rate, and that the point velocity does not change.",
        png_uri(fig),
        [Table("Dampers' reduction in dB(A) at 60 m/s", ["pad", "bay (m)", "rail", "rail, DR estimate",
                                                          "rail + sleepers", "total"], rows),
         Table("Per band: rail power reduction and the decay-rate estimate (dB)",
               ["pad", "bay (m)", "band (Hz)", "rail L_W", "10 lg DR ratio"], band_rows, collapsed=True)],
        summary=f"stiff pads, bay {s[1]} m: the dampers cut the rail's power by {s[2]} dB(A) "
                f"(decay-rate estimate {s[3]} dB(A)), the total by {s[5]} dB(A)")


@figure("N3", "noise", "Contact filters and the CNOSSOS-EU track transfer functions")
def fig_cnossos(ctx, spec=None):
    res = _results_of(ctx)
    fig, ax = new_figure(1, 2, height=3.4)
    a = ax[0][0]
    lam, a3 = cf.cnossos_filter(50, 920)
    patch = cf.hertz_patch(50e3, 0.46, 0.3)
    a.semilogx(lam * 1e3, a3, "k-o", ms=3, label="CNOSSOS-EU, 50 kN, 920 mm")
    a.semilogx(lam * 1e3, cf.band_filter(lam, patch.a), color=C_WITHOUT, label="1D (Hertz pressure)")
    a.semilogx(lam * 1e3, cf.band_filter(lam, patch.a, patch.b), color=C_WITH,
               label="2D (isotropic roughness)")
    a.set_xlim(lam[-1] * 1e3, 300)
    a.set_ylim(-40, 2)
    a.invert_xaxis()
    a.set_xlabel("wavelength (mm)")
    a.set_ylabel("contact filter (dB)")
    a.grid(True, which="both", alpha=0.3)
    a.legend(fontsize=6)
    panel_label(a, "(a)")
    b = ax[0][1]
    f = cnossos.bands()
    rows = []
    for bay, ls in zip(BAYS, ("-", "--")):
        diff = res[("soft", bay, False)].lh_track - res[("stiff", bay, False)].lh_track
        b.semilogx(f, diff, color=C_WITH, ls=ls, label=f"ours, bay {bay} m")
    dir_diff = (np.array(cnossos.DIRECTIVE_TRACKS[("mono-block", "soft")])
                - np.array(cnossos.DIRECTIVE_TRACKS[("mono-block", "stiff")]))
    b.semilogx(f, dir_diff, "k-o", ms=3, label="directive, mono-block")
    b.set_xlabel("one-third-octave band (Hz)")
    b.set_ylabel("L_H,TR soft − stiff (dB)")
    b.grid(True, which="both", alpha=0.3)
    b.legend(fontsize=6)
    panel_label(b, "(b)")
    fig.tight_layout()
    ours = res[("soft", 0.594, False)]
    hard, soft = (cnossos.DIRECTIVE_TRACKS[("mono-block", c)] for c in ("stiff", "soft"))
    for i, fk in enumerate(f):
        rows.append([f"{fk:.0f}", fmt_fixed(res[("stiff", 0.594, False)].lh_track[i]),
                     fmt_fixed(ours.lh_track[i]), fmt_fixed(hard[i]), fmt_fixed(soft[i])])
    mid = (f >= 400) & (f <= 2000)
    return Figure(
        "(a) Contact filter level per wavelength band for a 50 kN wheel load on a 920 mm wheel: the 1D "
        "pressure-weighted average, the 2D filter for isotropic roughness, and the CNOSSOS-EU table A3. "
        "(b) Soft-minus-stiff difference of the track transfer function L_H,TR (no dampers) against the "
        "directive's mono-block soft and hard pad classes.",
        png_uri(fig),
        [Table("L_H,TR per band, bay 0.594 m, no dampers (dB re 1 pW per 1 um)",
               ["band (Hz)", "ours, stiff", "ours, soft", "directive, hard pad", "directive, soft pad"],
               rows, collapsed=True)],
        summary=f"between 400 Hz and 2 kHz soft pads raise L_H,TR by "
                f"{np.mean((ours.lh_track - res[('stiff', 0.594, False)].lh_track)[mid]):.1f} dB on average "
                f"(the directive's classes: {np.mean(dir_diff[mid]):.1f} dB)")
