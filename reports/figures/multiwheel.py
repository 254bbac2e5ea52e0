"""Figures 26-29: several wheels on one rail.  One wheel, a
two-axle bogie and two bogies under a car body, stiff and soft pads, at the
main speed on the random roughness: band spectra under the leading and
trailing wheels, the interaction effect per band (time domain beside the
linear frequency-domain solution), the dampers' attenuation per case, and
where the interaction matters (spacing against the decay per wavelength).
The runs: reports.multiwheel."""
from __future__ import annotations

import numpy as np
from matplotlib.ticker import LogFormatter, NullFormatter

import wheelrail as wr

from .. import multiwheel as mw
from ..registry import figure
from .common import Figure, Table, band_axis, fmt, fmt_fixed, new_figure, panel_label, png_uri

QUANTS = (("contact_force", "contact force Q", 1.0, "dB re 1 N", 1e-3, "kN"),
          ("rail_displacement", "rail displacement w", 1e-6, "dB re 1 μm", 1e6, "μm"))
COLOR = {"one wheel": "0.15", "bogie": "#1f5fa8", "two bogies": "#d4541b"}
#: an interaction effect "matters" above this (dB): about the scatter of a
#: band level between roughness realisations of one 100 m run (Figure 14)
MATTERS_DB = 1.0


def _style(config, vehicle, i, unstable=False):
    return dict(color=COLOR[config], ls="-" if i == vehicle.leading else "--",
                marker="x" if unstable else "o" if config != "two bogies" else "s", ms=3,
                lw=0.6 if unstable else 1.0)


def _label(ctx, data, config, vehicle, i):
    return mw.wheel_label(config, vehicle, i) + (" (unstable)" if mw.unstable(ctx, data, config)
                                                 else "")


def _band_panel(a, c, ylabel, title, bottom, zero=False):
    """Finish a panel over the one-third-octave bands."""
    if zero:
        a.axhline(0, color="0.3", lw=0.7)
    band_axis(a, c, wr.spectra.labels(c))
    a.set_ylabel(ylabel)
    panel_label(a, title)
    if bottom:
        a.set_xlabel("one-third-octave band (Hz)")


def _finish(fig, ax, top, ncol, fontsize):
    """Lay out, put every panel's legend entries (each once) on top, render."""
    fig.tight_layout(rect=(0, 0, 1, top))
    seen = {}
    for a in fig.axes:
        for h, lab in zip(*a.get_legend_handles_labels()):
            seen.setdefault(lab, h)
    fig.legend(list(seen.values()), list(seen), loc="upper center", ncol=ncol,
               frameon=False, fontsize=fontsize)
    return png_uri(fig)


def _causal_note(ctx, data, table):
    """What the causal tables give where the truncated ones are unstable."""
    pads = [pad for (pad, d), v in data.items() if "causal" in v and not d]
    if not pads:
        return ""
    big = max(float(np.max(np.abs(e))) for k, e in table.items() if k[2] == "causal")
    one = {pad: data[(pad, False)]["causal"]["runs"]["one wheel"] for pad in pads}
    ref = {pad: data[(pad, False)]["runs"]["one wheel"] for pad in pads}
    dq = max(abs(20 * np.log10(one[p].contact_force[:, 0].std()
                               / ref[p].contact_force[:, 0].std())) for p in pads)
    return (f" Purple (triangles), the {' and '.join(pads)} pad: the bogie on causal tables "
            "(wr.KernelSet(causal=True), every table from g_c(t) = H(t)(g(t) − g(−t)), passive) "
            f"is stable, with an interaction effect of at most {fmt_fixed(big, 1)} dB; against "
            "the single wheel on causal tables too, whose RMS contact force differs from the "
            f"truncated model's by {fmt_fixed(dq, 1)} dB (the damping law's share).")


#: the bogie on causal tables, where the truncated tables' runs are unstable
C_CAUSAL = "#8e44ad"


def _mark_omitted(ax, causal):
    ax.set_title("unstable runs omitted" + (", purple: causal tables" if causal else ""),
                 loc="right", fontsize=7)


def _instability_note(ctx, data):
    """A sentence on the unstable runs (or none)."""
    bad = [(pad, d, c) for (pad, d), v in data.items() for c in mw.CONFIGS
           if mw.unstable(ctx, v, c)]
    if not bad:
        return ""
    cases = sorted({f"{pad} pad {'with' if d else 'without'} dampers" for pad, d, _ in bad})
    g = max(mw.rms_ratio(ctx, data[(p, d)], c) for p, d, c in bad)
    return (f" Several wheels on the {' and '.join(cases)} are unstable (crosses): an "
            "oscillation near the pinned–pinned frequency grows to a limit cycle with loss of "
            f"contact, up to ×{g:.1f} the single wheel's RMS contact force, while the single "
            "wheel is stable. The rail's coupling between the wheels is not passive there "
            "(Figure 29c): the time-domain model truncates the hysteretic damping's Green's "
            "function to t ≥ 0 (Figure 7), which between wheels a few metres apart, where only "
            "the rail's loss factor damps the waves, feeds energy into the wheels' loop; this is "
            "an artefact of the damping law, not a prediction: those runs are not plotted (their "
            "numbers stay in the tables, marked unstable).")


def _resolution_note(s):
    step, f_max, memory = mw.resolution(s)
    veh = mw.vehicles(s)
    b, t = veh["bogie"], veh["two bogies"]
    return (f"{s.speed:g} m/s, roughness seed {s.seed}, {s.rough_length:g} m runs (the first "
            f"{s.skip:g} s dropped), step {step * 1e3:g} mm, memory {memory:g} s, grid to "
            f"{f_max:g} Hz; bogie wheelbase {b.offsets[1] - b.offsets[0]:g} m (primary suspension "
            f"{wr.vehicle.DEFAULTS['primary_stiffness'] / 1e6:g} MN/m per wheel), two bogies "
            f"{t.offsets[2] - t.offsets[0]:g} m apart under a car body on a secondary suspension")


@figure("26", "multiwheel", "Band spectra under the leading and trailing wheels: one wheel, a "
        "bogie, two bogies ({speed:g} m/s, no dampers)")
def fig_spectra(ctx, spec):
    s = ctx.settings
    data = mw.runs(ctx)
    fig, ax = new_figure(2, 2, height=6.4, sharex=True)
    c = None
    for col, pad in enumerate(mw.PADS):
        d = data[(pad, False)]
        for row, (attr, label, ref, lname, _, _) in enumerate(QUANTS):
            a = ax[row][col]
            for config in mw.CONFIGS:
                res = d["runs"][config]
                bad = mw.unstable(ctx, d, config)
                if bad:  # an artefact, not a result: its numbers stay in the table
                    if config == "bogie":
                        _mark_omitted(a, "causal" in d)
                    if config == "bogie" and "causal" in d:
                        cres = d["causal"]["runs"]["bogie"]
                        for i in mw.shown_wheels(cres.vehicle):
                            c, ms = mw.bands(ctx, cres, i, attr)
                            a.plot(c, 10 * np.log10(ms / ref ** 2), color=C_CAUSAL, marker="^", ms=3,
                                   lw=1.2, ls="-" if i == cres.vehicle.leading else "--",
                                   label=mw.wheel_label("bogie", cres.vehicle, i) + ", causal tables")
                    continue
                for i in mw.shown_wheels(res.vehicle):
                    c, ms = mw.bands(ctx, res, i, attr)
                    a.plot(c, 10 * np.log10(ms / ref ** 2),
                           label=_label(ctx, d, config, res.vehicle, i),
                           **_style(config, res.vehicle, i, bad))
            _band_panel(a, c, f"level ({lname})", f"({'abcd'[row + 2 * col]}) {label}, {pad} pad",
                        row == 1)
    uri = _finish(fig, ax, 0.92, 3, 8)
    rows = []
    for pad in mw.PADS:
        for dmp in (False, True):
            d = data[(pad, dmp)]
            for config in mw.CONFIGS:
                res = d["runs"][config]
                for i in mw.shown_wheels(res.vehicle):
                    w = res.wheel(i)
                    sl = w.steady(s.skip)
                    rows.append([pad, "with" if dmp else "without",
                                 _label(ctx, d, config, res.vehicle, i),
                                 fmt(w.contact_force[sl].mean() / 1e3, 5),
                                 fmt(res.static_loads[i] / 1e3, 5),
                                 fmt(w.contact_force[sl].std() / 1e3, 4),
                                 fmt(w.rail_displacement[sl].mean() * 1e6, 4),
                                 fmt(w.rail_displacement[sl].std() * 1e6, 4),
                                 str(w.lost_contact_steps)])
    tab = Table("Means and RMS of the fluctuation under the leading and trailing wheels",
                ["pad", "dampers", "wheel", "mean Q (kN)", "static load (kN)", "RMS Q (kN)",
                 "mean w (μm)", "RMS w (μm)", "steps without contact"], rows,
                note="The mean rail displacement under a wheel of a bogie is its own moving static "
                     "deflection plus the others' at its distance (the superposition the static "
                     "start uses).")
    lead = {cfg: next(r for r in rows if r[0] == "stiff" and r[1] == "without"
                      and r[2].startswith(cfg) and ("leading" in r[2] or cfg == "one wheel"))
            for cfg in mw.CONFIGS}
    t_set = sum(v["times"][0] for v in data.values())
    t_run = sum(v["times"][1] for v in data.values())
    return Figure(f"Levels of the mean square per one-third-octave band of the contact force "
                  f"(a, c) and the rail displacement under the wheel (b, d), stiff (a, b) and soft "
                  f"(c, d) pads, bay {mw.BAY} m, without dampers: the publication's single wheel, "
                  f"the leading (solid) and trailing (dashed) wheels of a bogie and of two bogies; "
                  f"{_resolution_note(s)}. The section's kernel sets took {t_set:.1f} s and its "
                  f"runs {t_run:.1f} s." + _instability_note(ctx, data), uri, [tab],
                  summary=f"RMS contact force on the stiff pad: one wheel {lead['one wheel'][5]} kN, "
                          f"bogie leading wheel {lead['bogie'][5]} kN, two bogies leading wheel "
                          f"{lead['two bogies'][5]} kN")


@figure("27", "multiwheel", "The interaction effect per band: wheels of a bogie and of two "
        "bogies against one wheel on the same roughness")
def fig_effect(ctx, spec):
    s = ctx.settings
    data = mw.runs(ctx)
    fig, ax = new_figure(2, 2, height=6.4, sharex=True, sharey="row")
    rows, diffs, c = [], [], None
    table = {}
    for col, pad in enumerate(mw.PADS):
        d = data[(pad, False)]
        for row, (attr, label, *_rest) in enumerate(QUANTS):
            a = ax[row][col]
            for config in mw.CONFIGS[1:]:
                res = d["runs"][config]
                bad = mw.unstable(ctx, d, config)
                if bad and config == "bogie":
                    _mark_omitted(a, "causal" in d)
                for i in mw.shown_wheels(res.vehicle):
                    c, e = mw.effect(ctx, d, config, i, attr)
                    lin = mw.linear_effect(ctx, d, config, i, attr, c)
                    table[(pad, attr, config, i)] = (e, lin, bad)
                    if bad:  # an artefact, not a result: in the table only
                        continue
                    st = _style(config, res.vehicle, i, bad)
                    name = mw.wheel_label(config, res.vehicle, i)
                    a.plot(c, e, label=name + " (run)", **st)
                    a.plot(c, lin, color=st["color"], ls=":" if st["ls"] == "-" else "-.", lw=0.9,
                           label=name + " (linear)")
                    diffs.append(e - lin)
            if "causal" in d:
                cd = d["causal"]
                for i in mw.shown_wheels(cd["runs"]["bogie"].vehicle):
                    _, e = mw.effect(ctx, cd, "bogie", i, attr)
                    table[(pad, attr, "causal", i)] = e
                    a.plot(c, e, color=C_CAUSAL, lw=1.3, marker="^", ms=3,
                           ls="-" if i == cd["runs"]["bogie"].vehicle.leading else "--",
                           label=mw.wheel_label("bogie", cd["runs"]["bogie"].vehicle, i)
                           + ", causal tables (run)")
            _band_panel(a, c, "interaction effect (dB)",
                        f"({'abcd'[row + 2 * col]}) {label}, {pad} pad", row == 1, zero=True)
    uri = _finish(fig, ax, 0.9, 4, 7)
    labels = wr.spectra.labels(c)
    veh = mw.vehicles(s)
    keys = [(config, i) for config in mw.CONFIGS[1:] for i in mw.shown_wheels(veh[config])]
    tables = []
    for pad in mw.PADS:
        for attr, label, *_ in QUANTS:
            tables.append(Table(
                f"Interaction effect on the {label}, {pad} pad (dB; run / linear solution)",
                ["band (Hz)"] + [mw.wheel_label(cf, veh[cf], i) for cf, i in keys],
                [[labels[b]] + [f"{fmt_fixed(table[(pad, attr, cf, i)][0][b], 1, True)} / "
                                f"{fmt_fixed(table[(pad, attr, cf, i)][1][b], 1, True)}"
                                + (" (unstable)" if table[(pad, attr, cf, i)][2] else "")
                                for cf, i in keys] for b in range(len(c))], collapsed=True))
    dall = np.abs(np.concatenate(diffs))
    susp = max(mw.suspension_effect(ctx, data[(pad, False)], cf, attr, c)
               for pad in mw.PADS for attr, *_ in QUANTS for cf in mw.CONFIGS[1:])
    big = max(((pad, attr, cf, i, float(np.max(np.abs(table[(pad, attr, cf, i)][0]))))
               for pad in mw.PADS for attr, *_ in QUANTS for cf, i in keys
               if not table[(pad, attr, cf, i)][2]), key=lambda r: r[-1])
    return Figure(
        "The interaction effect 10 log₁₀(X²_i / X²_one) per one-third-octave band: wheel i of a "
        "bogie or of two bogies against the publication's single wheel run on the roughness that "
        "wheel meets (so the realisation cancels), without dampers; markers the time-domain runs "
        "(nonlinear Hertz contact), thin lines the linear frequency-domain solution on the same "
        "kernel tables (wheelrail.multiwheel_linear: phase-averaged tables, linearised contact, "
        "the vehicle's exact discrete receptance). It includes the suspension's effect: in the "
        "linear solution the vehicles differ from rigid wheels at the same offsets by at most "
        f"{fmt_fixed(susp, 2)} dB in these bands. "
        f"Run and linear solution differ by {fmt_fixed(np.median(dall), 2)} dB (median) and "
        f"{fmt_fixed(np.max(dall), 1)} dB (largest) over the bands of the stable runs; a run's "
        f"band estimate scatters as one {s.rough_length:g} m realisation does (Figure 14)."
        + _instability_note(ctx, data) + " The linear solution of an unstable system is no "
        "steady state either: its peak there marks the near-zero of the loop's determinant."
        + _causal_note(ctx, data, table),
        uri, tables,
        summary=f"The largest interaction effect of a stable run is {fmt_fixed(big[-1], 1)} dB "
                f"({big[0]} pad, "
                f"{dict((q[0], q[1]) for q in QUANTS)[big[1]]}, "
                f"{mw.wheel_label(big[2], veh[big[2]], big[3])} wheel)")


@figure("28", "multiwheel", "Attenuation by the rail dampers under each wheel: one wheel, a "
        "bogie, two bogies")
def fig_dampers(ctx, spec):
    data = mw.runs(ctx)
    fig, ax = new_figure(2, 2, height=6.4, sharex=True, sharey="row")
    att, c = {}, None
    for col, pad in enumerate(mw.PADS):
        for row, (attr, label, *_r) in enumerate(QUANTS):
            a = ax[row][col]
            for config in mw.CONFIGS:
                r0 = data[(pad, False)]["runs"][config]
                r1 = data[(pad, True)]["runs"][config]
                if mw.unstable(ctx, data[(pad, False)], config) or \
                        mw.unstable(ctx, data[(pad, True)], config):
                    continue  # no attenuation of a limit cycle
                for i in mw.shown_wheels(r0.vehicle):
                    c, A = wr.damper_attenuation(r0.wheel(i), r1.wheel(i), attr,
                                                 skip=ctx.settings.skip)
                    att[(pad, attr, config, i)] = A
                    a.plot(c, A, label=mw.wheel_label(config, r0.vehicle, i),
                           **_style(config, r0.vehicle, i))
            _band_panel(a, c, "attenuation (dB)", f"({'abcd'[row + 2 * col]}) {label}, {pad} pad",
                        row == 1, zero=True)
    uri = _finish(fig, ax, 0.92, 3, 8)
    labels = wr.spectra.labels(c)
    veh = mw.vehicles(ctx.settings)
    keys = [(cf, i) for cf in mw.CONFIGS for i in mw.shown_wheels(veh[cf])]
    rows = []
    for pad in mw.PADS:
        for attr, label, *_ in QUANTS:
            for cf, i in keys:
                if (pad, attr, cf, i) not in att:
                    rows.append([pad, label, mw.wheel_label(cf, veh[cf], i), "–", "unstable", "–"])
                    continue
                A = att[(pad, attr, cf, i)]
                b = int(np.argmax(A))
                one = att[(pad, attr, "one wheel", 0)]
                rows.append([pad, label, mw.wheel_label(cf, veh[cf], i), labels[b],
                             fmt_fixed(A[b], 1, True), fmt_fixed(A[b] - one[b], 1, True)])
    tab = Table("Largest attenuation per wheel and its change from the single wheel's in that band",
                ["pad", "quantity", "wheel", "band (Hz)", "A (dB)", "A − A(one wheel) (dB)"], rows)
    band_tabs = [Table(f"Attenuation of the {label}, {pad} pad (dB per band)",
                       ["band (Hz)"] + [mw.wheel_label(cf, veh[cf], i) for cf, i in keys],
                       [[labels[b]] + [fmt_fixed(att[(pad, attr, cf, i)][b], 1, True)
                                       if (pad, attr, cf, i) in att else "unstable"
                                       for cf, i in keys] for b in range(len(c))], collapsed=True)
                 for pad in mw.PADS for attr, label, *_ in QUANTS]
    change = max((r for r in rows if r[5] != "–"),
                 key=lambda r: abs(float(r[5].replace("−", "-"))))
    skipped = sorted({(r[0], r[2].split(",")[0]) for r in rows if r[4] == "unstable"})
    skipped = [f"the {cf} on the {pad} pad" for pad, cf in skipped]
    return Figure("A = 10 log₁₀(X²_without / X²_with) per one-third-octave band under each wheel "
                  "(same roughness with and without dampers; positive: the dampers reduce the "
                  "quantity), for the single wheel and the leading (solid) and trailing (dashed) "
                  "wheels of a bogie and of two bogies."
                  + (f" Not shown: {', '.join(skipped)}, unstable without dampers "
                     "(Figures 26 and 29c): the dampers' loss near the pinned–pinned frequency "
                     "makes the several-wheel runs stable again." if skipped else ""),
                  uri, [tab] + band_tabs,
                  summary=f"The wheels' interaction changes the dampers' largest attenuation by at "
                          f"most {change[5]} dB ({change[0]} pad, {change[1]}, {change[2]} wheel)")


@figure("29", "multiwheel", "Where the interaction matters: the decay over the wheel spacing")
def fig_where(ctx, spec):
    s = ctx.settings
    data = mw.runs(ctx)
    veh = mw.vehicles(s)
    fig, ax = new_figure(1, 3, height=3.9)
    a, b, m = ax[0]
    c = None
    points = []
    spacing = veh["bogie"].offsets[1] - veh["bogie"].offsets[0]
    inter = veh["two bogies"].offsets[2] - veh["two bogies"].offsets[1]
    colours = {"stiff": "#1f5fa8", "soft": "#d4541b"}
    margins = {}
    for pad in mw.PADS:
        for dmp in (False, True):
            d = data[(pad, dmp)]
            c, _ = mw.bands(ctx, d["runs"]["one wheel"], 0, "contact_force")
            dec, lam = mw.decay_per_wavelength(d["track"], c)
            name = f"{pad}, {'with' if dmp else 'without'} dampers"
            style = dict(color=colours[pad], ls="--" if dmp else "-")
            a.semilogy(c, dec, marker="o", ms=3, label=name, **style)
            lead = veh["bogie"].leading
            if not mw.unstable(ctx, d, "bogie"):
                e = np.abs(mw.effect(ctx, d, "bogie", lead, "contact_force")[1])
                points.append((dec * spacing, e))
                b.scatter(dec * spacing, e, s=12, marker="s" if dmp else "o",
                          color=colours[pad], label=name)
            f, mg = mw.rail_margin(ctx, d, c)
            margins[name] = (f, mg)
            m.semilogx(f, mg, label=name, **style)
            if "causal" in d:
                f, mg = mw.rail_margin(ctx, d["causal"], c)
                margins[name + ", causal tables"] = (f, mg)
                m.semilogx(f, mg, color="0.1", lw=1.0, ls=":", label=name + ", causal tables")
    band_axis(a, c, wr.spectra.labels(c), every=2)
    a.set_xlabel("band (Hz)")
    a.set_ylabel("decay (dB/m)")
    panel_label(a, "(a) decay of the wave")
    a.legend(fontsize=6)
    b.set_xscale("log")
    b.set_yscale("log")
    for axis in (b.xaxis, b.yaxis):
        axis.set_major_formatter(LogFormatter(labelOnlyBase=False, minor_thresholds=(0, 0)))
        axis.set_minor_formatter(NullFormatter())
    b.axhline(MATTERS_DB, color="0.4", lw=0.8, ls=":")
    b.set_xlabel(f"decay over {spacing:g} m (dB)")
    b.set_ylabel("|interaction effect| on Q (dB)")
    panel_label(b, "(b) bogie, leading wheel")
    lo, hi = b.get_ylim()
    b.set_ylim(lo / 8, hi)  # room for the legend below the points
    b.legend(fontsize=6, loc="lower left")
    m.axhline(0, color="0.3", lw=0.7)
    m.set_xlabel("frequency (Hz)")
    m.set_ylabel("passivity margin / |A₀₀|")
    panel_label(m, f"(c) passivity, {spacing:g} m")
    lo, hi = m.get_ylim()
    m.set_ylim(lo - 0.9 * (hi - lo), hi)  # room for the legend below the curves
    m.legend(fontsize=6, loc="lower left")
    fig.tight_layout()
    uri = png_uri(fig)
    allx = np.concatenate([p[0] for p in points])
    ally = np.concatenate([p[1] for p in points])
    matters = allx[ally > MATTERS_DB]
    limit = float(np.max(matters)) if matters.size else float("nan")
    quiet = ally[allx > 2 * limit] if matters.size else ally
    rows = []
    labels = wr.spectra.labels(c)
    for pad in mw.PADS:
        for dmp in (False, True):
            dec, lam = mw.decay_per_wavelength(data[(pad, dmp)]["track"], c)
            rows += [[pad, "with" if dmp else "without", labels[j], fmt(dec[j], 3),
                      fmt(lam[j], 3), fmt(dec[j] * lam[j], 3), fmt(dec[j] * spacing, 3),
                      fmt(dec[j] * inter, 3)] for j in range(len(c))]
    tab = Table("Decay of the propagating wave per band (wr.decay.propagation, the Bloch wave's "
                "decay per metre averaged over the band; no wavelength below the cut-on)",
                ["pad", "dampers", "band (Hz)", "decay (dB/m)", "wavelength (m)",
                 "decay per wavelength (dB)", f"over {spacing:g} m (dB)",
                 f"over {inter:g} m (dB)"], rows, collapsed=True)
    m_rows = []
    for name, (f, mg) in margins.items():
        k = int(np.argmax(mg))
        m_rows.append([name, fmt(mg[k], 3), fmt(f[k], 4),
                       "yes" if mg[k] > 0 else "no"])
    m_tab = Table("Largest passivity margin of the rail between the bogie's wheels (largest "
                  "eigenvalue of the anti-Hermitian part of the discrete A_rail over |A₀₀|; "
                  "positive: the coupling can feed energy into the wheels' loop)",
                  ["track", "largest margin / |A₀₀|", "at (Hz)", "not passive"], m_rows)
    feeding = [r[0] for r in m_rows if r[3] == "yes"]
    causal = [r for r in m_rows if "causal" in r[0]]
    return Figure(
        "(a) The decay per metre of the propagating bending wave of the four tracks, per band "
        "(the Bloch wave of Figure D2; the measured-style decay rate is Figure D1; the table "
        "gives it per wavelength); (b) the size of the "
        "interaction effect on the contact force of the bogie's leading wheel in each band "
        "(Figure 27, stable runs) against the decay over the wheelbase (decay per metre × "
        "spacing); (c) the passivity margin of the rail's receptance matrix between the two "
        "wheels (wheelrail.multiwheel_linear.passivity_margin of the kernel set's phase-averaged "
        "tables). The wheels interact where little of a wheel's wave is lost on the way to the "
        f"next: an effect above {MATTERS_DB:g} dB (dotted, about the band scatter of one "
        f"realisation) occurs only where the decay over the spacing is at most {fmt(limit, 3)} dB"
        + (f"; beyond twice that the effect is at most {fmt_fixed(float(np.max(quiet)), 2)} dB. "
           if quiet.size else ". ") + "Between the bogies "
        f"({inter:g} m) the decay is {inter / spacing:.1f} times that over the wheelbase, so the "
        "second bogie matters only in the bands of the lowest decay. "
        + (f"The coupling is not passive ({', '.join(feeding)}) in the bands where its margin "
           "is positive (table), necessary for, not proof of, an instability; the soft-pad runs "
           "without dampers are unstable there (Figure 26). The cause is the causal truncation "
           "of the hysteretic damping, not the wheels' motion: the margin is the same at 20 m/s "
           "as at 60 m/s and positive for stationary loads too (the tests). Shown up to "
           f"{mw.MARGIN_F_MAX:g} Hz, where the tables' z-transform is within a few per cent of "
           "the continuous receptance."
           + (" Dotted black: the causal tables (wr.KernelSet(causal=True)), passive "
              f"({'; '.join(r[0] + ': largest margin ' + r[1] + ' |A₀₀|' for r in causal)}), "
              "on which the bogie is stable "
              "(Figure 27)." if causal else "") if feeding else
           "The coupling is passive on every track."),
        uri, [tab, m_tab],
        summary=f"The interaction exceeds {MATTERS_DB:g} dB only where the decay over the wheel "
                f"spacing is below {fmt(limit, 3)} dB"
                + (f"; the rail's coupling is not passive on the {', '.join(feeding)} track"
                   + ("s" if len(feeding) > 1 else "") if feeding else ""))
