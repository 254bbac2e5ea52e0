"""Figures 8-11: the steady state on a smooth rail at the main speed (the
parametric excitation by the sleepers): time histories over two bays with
the sleepers marked, and the harmonic amplitudes of the sleeper-passing
frequency V/l."""
from __future__ import annotations

import numpy as np

from .. import analysis
from ..registry import figure
from .common import (C_WITH, C_WITHOUT, Figure, Table, fmt, fmt_db, fmt_hz, mark_sleepers, new_figure,
                     panel_label, png_uri)

QUANTITIES = (  # attribute, label, plot scale, plot unit, table scale, table unit
    ("rail_displacement", "rail displacement w", 1e3, "mm", 1e6, "μm"),
    ("wheel_displacement", "wheel displacement z", 1e3, "mm", 1e6, "μm"),
    ("contact_force", "contact force Q", 1e-3, "kN", 1.0, "N"),
)


def steady(ctx, r, attr):
    return getattr(r, attr)[ctx.steady(r)]


def harmonics(ctx, pad, bay, dampers, attr):
    """(f_h, |C_h|) of the main-speed smooth run (cached in reports.analysis)."""
    return analysis.harmonics(ctx, analysis.smooth_key(ctx, pad, bay, dampers), attr)


@figure("9", "steady", "Steady state at {speed:g} m/s on a smooth rail, {pad} pad, bay {bay:g} m, "
        "no dampers", pad="soft", bay=0.544)
@figure("8", "steady", "Steady state at {speed:g} m/s on a smooth rail, {pad} pad, bay {bay:g} m, "
        "no dampers", pad="stiff", bay=0.544)
def fig_history(ctx, spec):
    pad, bay = dict(spec.params)["pad"], dict(spec.params)["bay"]
    s = ctx.settings
    r = ctx.result(pad, bay, False, kind="smooth")
    fig, ax = new_figure(3, 2, height=6.6, gridspec_kw={"width_ratios": [1.15, 1]})
    sl = ctx.steady(r)
    P = int(round(bay / r.step))
    two = slice(sl.stop - 2 * P, sl.stop + 1)
    xs = r.x[two] - r.x[sl.stop - 2 * P]
    table_rows = {}
    for row, (attr, label, sc, unit, tsc, tunit) in enumerate(QUANTITIES):
        y = getattr(r, attr)
        a = ax[row][0]
        a.plot(xs, y[two] * sc, color=C_WITHOUT)
        mark_sleepers(a, bay, 2 * bay, label=(row == 0))
        a.set_ylabel(f"{label.split()[-1]} ({unit})")
        panel_label(a, f"({'ace'[row]}) {label}")
        if row == 2:
            a.set_xlabel("wheel position from a sleeper (m)")
        f, amp = harmonics(ctx, pad, bay, False, attr)
        b = ax[row][1]
        b.vlines(f[1:], 0, amp[1:] * tsc, color=C_WITHOUT, lw=2.2)
        b.set_yscale("log")
        b.set_ylim(max(amp[1:].min() * tsc / 3, amp[1:].max() * tsc * 1e-6), amp[1:].max() * tsc * 3)
        b.set_xlim(0, f[-1] + f[1])
        b.set_ylabel(f"amplitude ({tunit})")
        panel_label(b, f"({'bdf'[row]}) harmonics of V/l")
        if row == 2:
            b.set_xlabel("frequency (Hz)")
        seg = steady(ctx, r, attr)
        table_rows[attr] = (seg.mean() * tsc, np.ptp(seg) * tsc, amp * tsc, f)
    # the legend above the panels, never on a curve
    fig.tight_layout(rect=(0, 0, 1, 0.965))
    fig.legend(*ax[0][0].get_legend_handles_labels(), loc="upper center", ncol=2, frameon=False)
    uri = png_uri(fig)
    f = table_rows["contact_force"][3]
    cols = ["", "f (Hz)"] + [f"{q[1].split()[-1]} ({q[5]})" for q in QUANTITIES]
    rows = [["mean", "0"] + [fmt(table_rows[q[0]][0], 4) for q in QUANTITIES],
            ["peak-to-peak", "–"] + [fmt(table_rows[q[0]][1], 4) for q in QUANTITIES]]
    for h in range(1, len(f)):
        rows.append([f"h = {h}", fmt_hz(f[h])] + [fmt(table_rows[q[0]][2][h], 3) for q in QUANTITIES])
    track = ctx.track(pad, bay, False)
    w_static = analysis.static_deflection(track)
    notes = (f"Steady state over the last {s.steady_bays} bays of a {s.smooth_bays}-bay run. Static "
             f"deflection under Q₀ (bay average): {w_static * 1e6:.1f} μm; mean rail displacement "
             f"while moving: {table_rows['rail_displacement'][0]:.1f} μm.")
    tab = Table(f"Steady state, {pad} pad, bay {bay} m, {s.speed:g} m/s", cols, rows, note=notes)
    amp_q = table_rows["contact_force"][2]
    return Figure(f"Rail displacement, wheel displacement and contact force over the last two bays "
                  f"(sleepers dashed) and their harmonic amplitudes; fundamental V/l = "
                  f"{fmt_hz(s.speed / bay)} Hz.", uri, [tab],
                  summary=f"Contact-force harmonics {fmt(amp_q[1], 4)} N at {fmt_hz(f[1])} Hz and "
                          f"{fmt(amp_q[2], 4)} N at {fmt_hz(f[2])} Hz; mean rail displacement "
                          f"{fmt(table_rows['rail_displacement'][0], 4)} μm")


@figure("11", "steady", "Steady-state spectra at {speed:g} m/s, bay {bay:g} m, without and with "
        "dampers", bay=0.594)
@figure("10", "steady", "Steady-state spectra at {speed:g} m/s, bay {bay:g} m, without and with "
        "dampers", bay=0.544)
def fig_dampers(ctx, spec):
    bay = dict(spec.params)["bay"]
    s = ctx.settings
    fig, ax = new_figure(3, 2, height=6.6, sharex=True)
    amps = {}
    for col, pad in enumerate(("stiff", "soft")):
        for row, (attr, label, _, _, tsc, tunit) in enumerate(QUANTITIES):
            a = ax[row][col]
            for k, (d, colour, name) in enumerate(((False, C_WITHOUT, "without dampers"),
                                                   (True, C_WITH, "with dampers"))):
                f, amp = harmonics(ctx, pad, bay, d, attr)
                amps[(pad, d, attr)] = amp * tsc
                width = 0.36 * f[1]
                a.bar(f[1:] + (k - 0.5) * width, amp[1:] * tsc, width=width, color=colour, label=name)
            a.set_yscale("log")
            a.set_ylabel(f"amplitude ({tunit})")
            panel_label(a, f"({'abcdef'[2 * row + col]}) {label}, {pad} pad")
            if row == 2:
                a.set_xlabel("frequency (Hz)")
    fig.tight_layout(rect=(0, 0, 1, 0.965))
    fig.legend(*ax[0][0].get_legend_handles_labels(), loc="upper center", ncol=2, frameon=False)
    uri = png_uri(fig)
    f = np.arange(s.harmonics) * s.speed / bay
    tables = []
    for attr, label, _, _, tsc, tunit in QUANTITIES[::-1]:
        rows = [[f"h = {h}", fmt_hz(f[h])] + [fmt(amps[(pad, d, attr)][h], 3)
                                              for pad in ("stiff", "soft") for d in (False, True)]
                for h in range(1, s.harmonics)]
        tables.append(Table(f"Harmonic amplitudes of the {label} ({tunit})",
                            ["", "f (Hz)", "stiff, without", "stiff, with", "soft, without", "soft, with"],
                            rows, collapsed=(attr != "contact_force")))
    q0, q1 = amps[("stiff", False, "contact_force")], amps[("stiff", True, "contact_force")]
    h = 1 + int(np.argmax(20 * np.log10(q0[1:] / q1[1:])))
    return Figure(f"Harmonic amplitudes (multiples of V/l = {fmt_hz(s.speed / bay)} Hz) of the rail "
                  f"displacement, wheel displacement and contact force on a smooth rail, stiff (a, c, e) and "
                  f"soft (b, d, f) pads.", uri, tables,
                  summary=f"Stiff pads: the dampers reduce the contact-force harmonics most at "
                          f"{fmt_hz(f[h])} Hz, by {fmt_db(20 * np.log10(q0[h] / q1[h]))} dB")
