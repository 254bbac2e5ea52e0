"""Figures 5-7: the rail point receptance at mid-span (stiff pads, bay
0.544 m) without and with dampers, its time-domain Green's function, and
the receptance recomputed from the truncated Green's function."""
from __future__ import annotations

import numpy as np

import wheelrail as wr

from .. import analysis
from ..registry import figure
from .common import (C_WITH, C_WITHOUT, Figure, Table, fmt, fmt_db, fmt_hz, fmt_sci,
                     new_figure, panel_label, png_uri)

PAD, BAY = "stiff", 0.544
CASES = ((False, "(a) without dampers", C_WITHOUT), (True, "(b) with dampers", C_WITH))


def _grid(s):
    return np.geomspace(s.f_lo, s.f_hi, s.receptance_points)


def _name(kind, f, bay):
    """A physical name for an extremum of the mid-span receptance."""
    if kind == "resonance":
        if f < 200:
            return "track on ballast (rail + sleeper mass)"
        if f < 800:
            return "rail on the pads"
        if f < 1600:
            return "pinned–pinned"
        return "resonance"
    return "anti-resonance (sleeper)" if f < 300 else "anti-resonance"


@figure("5", "track", "Rail point receptance at mid-span, stiff pad, bay 0.544 m")
def fig5(ctx, spec=None):
    s = ctx.settings
    f = _grid(s)
    x = BAY / 2
    fig, ax = new_figure(2, 2, height=5.2, sharex=True)
    rows = []
    data = {}
    for col, (d, title, colour) in enumerate(CASES):
        t = ctx.track(PAD, BAY, d)
        G = t.receptance(x, x, f)
        data[d] = (t, G)
        ax[0][col].loglog(f, np.abs(G), color=colour)
        ax[0][col].set_ylabel("|G| (m/N)")
        panel_label(ax[0][col], title)
        ax[1][col].semilogx(f, np.degrees(np.angle(G)), color=colour)
        panel_label(ax[1][col], f"{title}: phase")
        ax[1][col].set_ylabel("phase (°)")
        ax[1][col].set_xlabel("frequency (Hz)")
        ax[1][col].set_ylim(-185, 5)
        ax[1][col].set_yticks([-180, -135, -90, -45, 0])
        for kind, fr, v in analysis.extrema(t, x, f, G):
            rows.append([("with" if d else "without"), _name(kind, fr, BAY), fmt_hz(fr), fmt_sci(v)])
            ax[0][col].plot([fr], [v], "v" if kind != "resonance" else "^", color="k", ms=4)
    for a in ax[0]:
        lo = min(np.abs(data[False][1]).min(), np.abs(data[True][1]).min())
        hi = max(np.abs(data[False][1]).max(), np.abs(data[True][1]).max())
        a.set_ylim(lo / 1.5, hi * 1.5)
    fig.tight_layout()
    uri = png_uri(fig)
    # the pinned-pinned peak without dampers and what the dampers make of it
    f_pp, band, _ = ctx.pinned_pinned(BAY)
    g_nd = abs(complex(data[False][0].receptance(x, x, f_pp)))
    g_d = abs(complex(data[True][0].receptance(x, x, f_pp)))
    pp = Table("At the pinned–pinned frequency", ["quantity", "value"], [
        ["f_pp without dampers (Hz)", fmt_hz(f_pp)],
        ["|G(f_pp)| without (m/N)", fmt_sci(g_nd)],
        ["|G(f_pp)| with (m/N)", fmt_sci(g_d)],
        ["reduction by the dampers (dB)", fmt_db(20 * np.log10(g_nd / g_d))],
        ["static receptance G(0) (m/N)", fmt_sci(abs(complex(data[False][0].receptance(x, x, 0.0))))],
    ])
    ext = Table("Resonances and anti-resonances of |G|", ["dampers", "extremum", "f (Hz)", "|G| (m/N)"], rows)
    return Figure("Magnitude and phase of G(x, x, f) at x = l/2 for the infinite periodic track, "
                  "without (a) and with (b) rail dampers. Markers: resonances (▲) and "
                  "anti-resonances (▼), refined by golden-section search.",
                  uri, [ext, pp],
                  summary=f"Pinned–pinned resonance at {fmt_hz(f_pp)} Hz without dampers; the dampers "
                          f"lower |G| there by {fmt_db(20 * np.log10(g_nd / g_d))} dB")


@figure("6", "track", "Time-domain Green's function at mid-span before truncation")
def fig6(ctx, spec=None):
    s = ctx.settings
    fig, ax = new_figure(1, 2, height=3.1, sharey=True)
    rows = []
    for col, (d, title, colour) in enumerate(CASES):
        t = ctx.track(PAD, BAY, d)
        g = wr.Green(t, BAY / 2, BAY / 2, period=s.green_period, f_max=s.green_f_max)
        tt, gg = g.samples()
        sel = (tt >= -0.1) & (tt <= 0.1)
        a = ax[0][col]
        a.plot(tt[sel] * 1e3, gg[sel] * 1e6, color=colour, lw=0.8)
        a.axvline(0, color="0.3", lw=0.6)
        a.set_xlabel("time t (ms)")
        panel_label(a, title)
        neg = tt < 0
        g0 = float(g([1e-12])[0])
        i = int(np.argmax(np.abs(gg)))
        e_neg = np.sum(gg[neg] ** 2) / np.sum(gg ** 2)
        rows.append(["with" if d else "without", fmt_sci(g0), fmt_sci(gg[i]), f"{tt[i] * 1e3:.3f}",
                     fmt_sci(np.abs(gg[neg]).max()), fmt(100 * e_neg, 3)])
    ax[0][0].set_ylabel("g(l/2, l/2, t) (μm/(N·s))")
    fig.tight_layout()
    uri = png_uri(fig)
    tab = Table("Time-domain Green's function at mid-span",
                ["dampers", "g(0⁺)", "max |g|", "at t (ms)", "max |g|, t < 0", "energy at t < 0 (%)"],
                rows, note="Units m/(N·s). The response at t < 0 (the hysteretic model is not causal) "
                           "is what the Heaviside truncation drops.")
    return Figure("g(x, x, t) at x = l/2 for −0.1 s ≤ t ≤ 0.1 s, the inverse Fourier transform of the "
                  "receptance of Figure 5 before the Heaviside truncation, without (a) and with (b) "
                  "dampers.", uri, [tab],
                  summary=f"The response before t = 0, which the truncation drops, holds {rows[0][5]} % "
                          f"(without dampers) and {rows[1][5]} % (with) of the energy of g")


@figure("7", "track", "Receptance recomputed from the truncated Green's function")
def fig7(ctx, spec=None):
    s = ctx.settings
    fig, ax = new_figure(2, 2, height=5.2, sharex=True)
    rows = []
    for col, (d, title, colour) in enumerate(CASES):
        f, G, Gh = analysis.retransform(ctx, PAD, BAY, d)
        a, p = ax[0][col], ax[1][col]
        a.loglog(f, np.abs(G), color="0.2", lw=1.6, label="original G")
        a.loglog(f, np.abs(Gh), color=colour, lw=1.0, ls="--", label="from truncated g")
        a.set_ylabel("|G| (m/N)")
        a.legend(loc="lower left")
        panel_label(a, title)
        panel_label(p, f"{title}: phase")
        p.semilogx(f, np.degrees(np.angle(G)), color="0.2", lw=1.6)
        p.semilogx(f, np.degrees(np.angle(Gh)), color=colour, lw=1.0, ls="--")
        p.set_ylabel("phase (°)")
        p.set_xlabel("frequency (Hz)")
        err = np.abs(Gh - G) / np.abs(G)
        for lo, hi in ((s.f_lo, 20.0), (20.0, 200.0), (200.0, 1000.0), (1000.0, s.f_hi)):
            sel = (f >= lo) & (f <= hi)
            i = np.flatnonzero(sel)[np.argmax(err[sel])]
            rows.append(["with" if d else "without", f"{lo:g}–{hi:g}", fmt(100 * np.median(err[sel]), 3),
                         fmt(100 * err[i], 3), fmt_hz(f[i])])
    fig.tight_layout()
    uri = png_uri(fig)
    tab = Table("Relative difference |Ĝ − G| / |G|",
                ["dampers", "band (Hz)", "median (%)", "max (%)", "at f (Hz)"], rows,
                note="Ĝ is the transform of the truncated g (t ≥ 0); the publication finds the two close "
                     "except below about 20 Hz and near the track's anti-resonance.")
    bands_tab = []
    worst = 0.0
    for d in (False, True):
        fc, med = analysis.retransform_bands(ctx, PAD, BAY, d)
        worst = max(worst, float(np.nanmax(med)))
        bands_tab.append(["with" if d else "without"] + [fmt(100 * m, 3) for m in med])
    tab2 = Table(f"Median |Ĝ − G| / |G| (%) per one-third-octave band, {fc[0]:g}–{fc[-1]:g} Hz",
                 ["dampers"] + [f"{v:g}" for v in fc], bands_tab,
                 note="The dampers' working band: this error enters the moving-wheel results.")
    return Figure("The receptance Ĝ(f) = ∫₀^∞ g(t) e^(−iωt) dt of the truncated time function against the "
                  "original G(f), without (a) and with (b) dampers.", uri, [tab, tab2],
                  summary=f"Ĝ departs from G below 20 Hz and, by up to {fmt(100 * worst, 3)} % "
                          f"(median per band), at {fc[0]:g}–{fc[-1]:g} Hz")
