"""The defects section: impact forces from wheel flats and dipped
joints on the stiff-pad track (bay 0.544 m), and their checks.

Figure 25 validates the time-domain model on discrete defects: a shallow
cosine dip against the linear frequency-domain solution, and dipped joints
against the P2 formula of Jenkins et al. (1974), whose lumped track (mass,
stiffness, damping) is derived from our track's receptance
(wr.impactref.lumped_track), beside the formula's own lumped model integrated
by scipy and the formula with the British Rail track usually quoted with it
(reports/literature.toml)."""
from __future__ import annotations

import numpy as np

from .. import analysis
from ..registry import figure
from .common import (C_WITH, C_WITHOUT, SERVICE_NOTE, Figure, Table, fmt, mark_service_speed,
                     new_figure, panel_label, png_uri)
from .readings import _pct


@figure("25", "defects", "Validation on discrete defects: a shallow dip against the linear "
        "solution, dipped joints against the P2 formula of Jenkins et al. (1974)")
def fig_validation(ctx, spec):
    s = ctx.settings
    lt, ltc = analysis.lumped(ctx), analysis.lumped_causal(ctx)
    rows = analysis.p2_study(ctx)
    fig, ax = new_figure(1, 2, height=3.5)
    a = ax[0][0]
    errs = {}
    for pad, c in (("stiff", C_WITHOUT), ("soft", C_WITH)):
        t, dq, lin, hyst = analysis.small_dip(ctx, pad)
        peak = np.max(np.abs(lin))
        errs[pad] = (np.max(np.abs(dq - lin)) / peak, np.max(np.abs(dq - hyst)) / peak)
        sel = (t > 0.02) & (t < 0.1)
        a.plot(t[sel] * 1e3, dq[sel], color=c, lw=1.6, label=f"{pad} pad: time domain")
        a.plot(t[sel] * 1e3, lin[sel], color="k", lw=0.8, ls="--",
               label="linear, causal receptance" if pad == "stiff" else None)
        a.plot(t[sel] * 1e3, hyst[sel], color="0.5", lw=0.8, ls=":",
               label="linear, exact receptance" if pad == "stiff" else None)
    a.set_xlabel("time (ms)")
    a.set_ylabel("contact force fluctuation (N)")
    lo, hi = a.get_ylim()
    a.set_ylim(lo, hi + 0.9 * (hi - lo))  # room for the legend above the curves
    a.legend(loc="upper right", fontsize=6.5, ncol=1)
    panel_label(a, f"(a) 1 μm cosine dip, 0.5 m, {s.dip_speed:g} m/s")

    b = ax[0][1]
    for k, ang in enumerate(s.joint_angles):
        sel = [r for r in rows if r["angle"] == ang]
        v = [r["speed"] for r in sel]
        col = f"C{k}"
        b.plot(v, [r["ours"] * 1e-3 for r in sel], "o-", color=col, label=f"{ang * 1e3:g} mrad: ours")
        lm = [(r["speed"], r["lumped"] * 1e-3) for r in sel if r["lumped"] is not None]
        if lm:
            b.plot(*zip(*lm), "s", color=col, mfc="none", ms=8, label="lumped model (scipy)")
        b.plot(v, [r["formula"] * 1e-3 for r in sel], "--", color=col,
               label="formula, our lumped track" if k == 0 else None)
        b.plot(v, [r["formula_br"] * 1e-3 for r in sel], ":", color=col,
               label="formula, BR track" if k == 0 else None)
    b.set_xlabel("speed (m/s)")
    b.set_ylabel("P2 (kN)")
    b.legend(loc="upper left", fontsize=7)
    panel_label(b, "(b) dipped joint P2")
    fig.tight_layout()
    uri = png_uri(fig)

    dev = [r["ours"] / r["formula"] - 1 for r in rows]
    dev_l = [r["lumped"] / r["formula"] - 1 for r in rows if r["lumped"] is not None]
    dev_c = [r["ours"] / r["formula_causal"] - 1 for r in rows]
    tab = Table("Dipped-joint P2: ours (the contact force low-passed at "
                f"{analysis.wr.impactref.P2_CUT:g} f_P2, its largest value after the joint), the "
                "formula's lumped model on the same profile (scipy), and the formula with our "
                "lumped track, with the lumped track of the kernel's causal receptance and with "
                "the British Rail track",
                ["V (m/s)", "2α (mrad)", "step (mm)", "ours (kN)", "lumped model (kN)",
                 "formula (kN)", "ours / formula", "formula, causal track (kN)",
                 "formula, BR track (kN)", "lost-contact steps"],
                [[fmt(r["speed"], 3), fmt(r["angle"] * 1e3, 2), fmt(r["step"] * 1e3, 3),
                  fmt(r["ours"] * 1e-3, 4),
                  fmt(r["lumped"] * 1e-3, 4) if r["lumped"] is not None else "–",
                  fmt(r["formula"] * 1e-3, 4),
                  f"×{r['ours'] / r['formula']:.3f}", fmt(r["formula_causal"] * 1e-3, 4),
                  fmt(r["formula_br"] * 1e-3, 4), str(r["lost"])] for r in rows])
    lt_tab = Table("The lumped tracks of the formula (per wheel)",
                   ["track", "mass M_t (kg)", "stiffness K_t (MN/m)", "damping C_t (kN s/m)",
                    "matched at (Hz)"],
                   [["ours: bay-averaged receptance", fmt(lt.mass, 4), fmt(lt.stiffness * 1e-6, 4),
                     fmt(lt.damping * 1e-3, 4), fmt(lt.frequency, 4)],
                    ["ours: the kernel's causal receptance", fmt(ltc.mass, 3),
                     fmt(ltc.stiffness * 1e-6, 4), fmt(ltc.damping * 1e-3, 4), fmt(ltc.frequency, 4)],
                    ["British Rail (Jenkins et al. 1974, as usually quoted)", "245", "150", "55.4", "–"]],
                   note="K_t = 1/Re G(0); M_t and C_t make K_t − M_t ω² + iωC_t equal to 1/G at "
                        "ω² = K_t/(M_u + M_t), M_u = 800 kg (the wheel): wr.impactref.lumped_track."
                        + _negative_mass_note(lt, ltc))
    v1, a1, p1 = analysis.p1_study(ctx)
    p1_tab = Table(f"P1 of one dipped joint ({a1 * 1e3:g} mrad at {v1:g} m/s, one case): the first "
                   f"peak of the unfiltered contact force within {analysis.P1_WINDOW * 1e3:g} ms "
                   "after the joint, at two time steps",
                   ["Δt (μs)", "step (mm)", "P1 (kN)", "P1 after the joint (ms)", "P2 (kN)"],
                   [[fmt(dt * 1e6, 3), fmt(st * 1e3, 3), fmt(q1 * 1e-3, 4) if q1 else "no peak",
                     fmt(t1 * 1e3, 3) if t1 is not None else "–", fmt(q2 * 1e-3, 4)]
                    for dt, st, q1, q2, t1 in p1])
    p1_text = (f" P1 (one case, {a1 * 1e3:g} mrad at {v1:g} m/s, steps of "
               f"{p1[0][0] * 1e6:g} and {p1[-1][0] * 1e6:g} μs): "
               + (f"{fmt(p1[-1][2] * 1e-3, 4)} kN, {fmt(p1[-1][4] * 1e3, 2)} ms after the joint, "
                  f"changing by {_pct(p1[-1][2] / p1[0][2] - 1)} with the step halved"
                  if p1[-1][2] and p1[0][2] else "no peak before P2 at these steps") + ".")
    caption = (
        f"(a) The contact-force fluctuation over a 1 μm deep, 0.5 m long cosine dip at "
        f"{s.dip_speed:g} m/s (the run minus the smooth run with the same kernel) against the "
        f"linear frequency-domain solution Q(ω) = −r(ω)/(a_H + a_w + a_r(ω)) with the bay-averaged "
        f"receptance: with the causal receptance the kernel holds (the transform of the "
        f"Heaviside-truncated Green's function) they differ by {100 * errs['stiff'][0]:.1f} % "
        f"(stiff pad) and {100 * errs['soft'][0]:.1f} % (soft pad) of the peak, the motion of the "
        f"wheel along the bay (the receptance varies by ±2 % over a bay below 100 Hz) and the Hertz "
        f"nonlinearity (ΔQ/6Q₀ ≈ 10⁻⁴) being neglected in the linear solution; with the exact "
        f"hysteretic receptance by {100 * errs['stiff'][1]:.0f} / {100 * errs['soft'][1]:.0f} %: "
        f"the hysteretic damping is not causal, and the time-domain model is. "
        f"(b) P2 of dipped joints (wr.DippedJoint, the wheel-centre path over a V of two ramps of "
        f"{s.joint_periods:g} P2 periods each after level rail; step {rows[0]['step'] * 1e3:g} mm) against the formula of Jenkins et al. (1974). The "
        f"formula's own lumped model (one mass on a spring and dashpot under the wheel, Hertz "
        f"contact, scipy; at {s.joint_angles[len(s.joint_angles) // 2] * 1e3:g} mrad) gives {_pct(min(dev_l))} to {_pct(max(dev_l))} of the formula, so its "
        f"first-order damping term and the rigid-contact momentum sharing cost little here; ours is "
        f"{_pct(min(dev))} to {_pct(max(dev))} of it (of the formula with the causal lumped track: "
        f"{_pct(min(dev_c))} to {_pct(max(dev_c))}). The lumped track is exact at the P2 "
        f"frequency only: our rail spreads the load over several sleepers with frequency-dependent "
        f"mass and damping, and the time-domain model holds the causal receptance, whose static "
        f"stiffness is {fmt(ltc.stiffness * 1e-6, 3)} MN/m against the exact "
        f"{fmt(lt.stiffness * 1e-6, 3)} MN/m. With the British Rail track (stiffer, less damped) "
        f"the formula gives {fmt(rows[-1]['formula_br'] * 1e-3, 3)} kN at the largest case instead "
        f"of {fmt(rows[-1]['formula'] * 1e-3, 3)} kN: the track parameters, not the formula, set "
        f"P2." + p1_text)
    return Figure(caption, uri, [tab, lt_tab, p1_tab],
                  summary=f"Shallow dip within {100 * max(e[0] for e in errs.values()):.1f} % of "
                          f"the linear solution; dipped-joint P2 {_pct(min(dev))} to "
                          f"{_pct(max(dev))} of the Jenkins formula")


def _negative_mass_note(*tracks):
    """A lumped track's mass comes out negative when the receptance at the
    P2 frequency is stiffer than K_t alone would be: the formula then
    takes M_t < 0 at face value (sqrt(M_u/(M_u + M_t)) > 1), which the note
    says instead of hiding."""
    neg = [lt for lt in tracks if lt.mass < 0]
    if not neg:
        return ""
    return (" A negative M_t (" + ", ".join(f"{fmt(lt.mass, 3)} kg" for lt in neg) + ") is no "
            "physical mass: the track's dynamic stiffness at the matching frequency exceeds K_t, "
            "so the fit needs −M_t ω² > 0; the formula is fed it as it is, which raises its "
            "√(M_u/(M_u + M_t)) above 1, and is then an extrapolation of the lumped model.")


#: the speeds (m/s) of Figure 22's force histories (those of the sweep)
HISTORY_SPEEDS = (10.0, 30.0, 60.0, 120.0)


def _histories(ctx):
    s = ctx.settings
    return [v for v in HISTORY_SPEEDS if v in s.flat_speeds] or list(s.flat_speeds)


@figure("22", "defects", "A wheel flat of {flat_length:g} m: the wheel-centre path against the "
        "flat's raw depth, and the contact force over the flat at several speeds")
def fig_flat_histories(ctx, spec):
    s = ctx.settings
    fig, ax = new_figure(1, 2, height=3.5)
    a = ax[0][0]
    sharp, rounded = (analysis.flat_source(ctx, k) for k in analysis.FLAT_SHAPES)
    half = s.flat_length * analysis.ROUNDED_FACTOR / 2
    u = np.linspace(-1.2 * half, 1.2 * half, 801)
    x0 = analysis.FLAT_POSITION
    a.plot(u * 1e3, sharp.sample(x0 + u[0], u.size, u[1] - u[0]) * 1e3, color=C_WITHOUT, lw=1.8,
           label="sharp: wheel-centre path (the input)")
    a.plot(u * 1e3, sharp.profile(u) * 1e3, color=C_WITHOUT, lw=1.0, ls="--",
           label="sharp: raw profile depth")
    a.plot(u * 1e3, rounded.sample(x0 + u[0], u.size, u[1] - u[0]) * 1e3, color=C_WITH, lw=1.8,
           label=f"rounded, {analysis.ROUNDED_FACTOR * s.flat_length * 1e3:g} mm (path = profile)")
    a.invert_yaxis()
    a.set_xlabel("distance from the flat's centre (mm)")
    a.set_ylabel("drop, positive down (mm)")
    a.legend(loc="lower center", fontsize=7)
    panel_label(a, "(a) the input of the contact model")

    b = ax[0][1]
    peaks = {}
    for k, v in enumerate(_histories(ctx)):
        res = analysis.flat_run(ctx, "sharp", v)
        t_c = analysis.FLAT_POSITION / v
        sel = (res.t > t_c - 0.004) & (res.t < t_c + 0.012)
        b.plot((res.t[sel] - t_c) * 1e3, res.contact_force[sel] * 1e-3, color=f"C{k}", lw=1.1,
               label=f"{v:g} m/s")
        peaks[v] = res.impact_summary()
    b.axhline(70.0, color="0.4", lw=0.8, ls=":")
    b.set_xlabel("time from the flat's centre at the contact (ms)")
    b.set_ylabel("contact force (kN)")
    b.legend(loc="upper right", fontsize=7)
    panel_label(b, f"(b) sharp {s.flat_length * 1e3:g} mm flat, stiff pad")
    fig.tight_layout()
    uri = png_uri(fig)
    d = sharp.depth
    rows = [[fmt(v, 3), fmt(analysis.flat_run(ctx, "sharp", v).step * 1e3, 3),
             fmt(p["peak_force"] * 1e-3, 4), fmt(p["impact_factor"], 3), str(p["loss_count"]),
             fmt(p["loss_duration"] * 1e3, 3)] for v, p in peaks.items()]
    tab = Table("Impacts over the sharp flat (all passages of the run)",
                ["V (m/s)", "step (mm)", "peak force (kN)", "impact factor", "losses of contact",
                 "loss duration (ms, total)"], rows)
    caption = (
        f"(a) A fresh (sharp) flat of {s.flat_length * 1e3:g} mm on a wheel of radius "
        f"{wr_radius():g} m: its raw profile depth (a chord, deepest {fmt(d * 1e3, 3)} mm at the "
        f"centre, with sharp edges) is not what the point contact sees; the wheel rolling over a "
        f"rigid rail pivots on the flat's leading edge and then on its trailing edge, so its "
        f"centre drops smoothly from the edges (curvature 1/R) to the same depth at the centre, "
        f"where the path has a kink of slope change L/R = {s.flat_length / wr_radius() * 1e3:.0f} "
        f"mrad: the impact. The worn flat ({analysis.ROUNDED_FACTOR:g}× longer, the same depth) "
        f"is the raised cosine of the literature. (b) The contact force over the first passage of "
        f"the sharp flat at {', '.join(f'{v:g}' for v in peaks)} m/s: below the speed where the "
        f"wheel can follow the path (≈ {analysis.flat_loss_speed(ctx, 'sharp'):.1f} m/s) the "
        f"impact is at the kink; above it the wheel leaves the rail over the flat (zero force) and "
        f"lands on the rail beyond the centre, then rings at the P2 frequency.")
    big = max(peaks, key=lambda v: peaks[v]["peak_force"])
    return Figure(caption, uri, [tab],
                  summary=f"Largest peak {fmt(peaks[big]['peak_force'] * 1e-3, 3)} kN at {big:g} m/s "
                          f"(impact factor {peaks[big]['impact_factor']:.2f})")


def wr_radius():
    return analysis.wr.Wheel.paper().radius


@figure("23", "defects", "Peak contact force against speed over a sharp and a worn wheel flat, "
        "with loss of contact and the step convergence")
def fig_flat_speed(ctx, spec):
    s = ctx.settings
    fig, ax = new_figure(1, 2, height=3.5)
    a, b = ax[0][0], ax[0][1]
    tables, found = [], {}
    for shape, col in zip(analysis.FLAT_SHAPES, (C_WITHOUT, C_WITH)):
        rows = analysis.flat_sweep(ctx, shape)
        v = np.array([r[0] for r in rows])
        pk = np.array([r[2]["peak_force"] for r in rows]) * 1e-3
        lost = np.array([r[2]["loss_count"] > 0 for r in rows])
        dur = np.array([r[2]["loss_duration"] for r in rows]) * 1e3
        a.plot(v, pk, "-", color=col, lw=1.2)
        if (~lost).any():
            a.plot(v[~lost], pk[~lost], "o", color=col, label=f"{shape}: in contact")
        if lost.any():
            a.plot(v[lost], pk[lost], "o", color=col, mfc="white", label=f"{shape}: contact lost")
        b.plot(v, dur / s.flat_revolutions, "o-", color=col, label=shape)
        vl = analysis.flat_loss_speed(ctx, shape)
        a.axvline(vl, color=col, lw=0.8, ls=":")
        first = v[lost].min() if lost.any() else float("nan")
        found[shape] = (v, pk, lost, vl, first)
        # the lumped track below the loss of contact of the worn flat only: it
        # lacks the rail's local mass that the sharp flat's kink excites
        ref = [analysis.flat_lumped(ctx, shape, x) for x in v if x <= 10.0] if shape == "rounded" else []
        if ref:
            a.plot(v[v <= 10.0], [q * 1e-3 for q, _ in ref], "x", color=col, ms=8,
                   label=f"{shape}: lumped track (scipy)")
        tables.append([[shape, fmt(r[0], 3), fmt(r[1] * 1e3, 3), fmt(r[2]["peak_force"] * 1e-3, 4),
                        fmt(r[2]["min_force"] * 1e-3, 3), str(r[2]["loss_count"]),
                        fmt(r[2]["loss_duration"] * 1e3, 3), fmt(r[2]["longest_loss"] * 1e3, 3)]
                       for r in rows])
    # the peer code ROSE on the sharp flat (stored numbers, one passage;
    # docs/validation_defects.md section 5): no ROSE run in the report
    rose = analysis.literature()["rose_peer"]
    rv = np.array(rose["speeds_m_per_s"])
    rp = np.array(rose["peak_force_n"]) * 1e-3
    a.plot(rv, rp, "s", color=C_WITHOUT, mfc="none", ms=7, label="sharp: ROSE (one passage)")
    a.set_xlabel("speed (m/s)")
    a.set_ylabel("peak contact force (kN)")
    a.legend(loc="upper left", fontsize=7)
    panel_label(a, "(a) peak force (dotted: geometric loss speed)")
    b.set_xlabel("speed (m/s)")
    b.set_ylabel("loss of contact per passage (ms)")
    b.legend(loc="upper right", fontsize=7)
    panel_label(b, "(b) loss of contact")
    for axis in (a, b):
        mark_service_speed(axis)
    fig.tight_layout()
    uri = png_uri(fig)
    sweep_tab = Table(f"The flats against speed ({s.flat_revolutions} passages per run, stiff pad, "
                      "bay 0.544 m)",
                      ["flat", "V (m/s)", "step (mm)", "peak (kN)", "minimum (kN)",
                       "losses of contact", "loss duration (ms, total)", "longest loss (ms)"],
                      tables[0] + tables[1])
    conv = analysis.flat_convergence(ctx)
    ref = conv[-1][2]
    conv_tab = Table(f"Step convergence of the sharp flat at {s.flat_conv_speed:g} m/s (the finest "
                     "step the current kernel affords in the report's budget is the reference)",
                     ["step (mm)", "Δt (μs)", "peak (kN)", "peak change", "loss duration (ms)",
                      "losses of contact"],
                     [[fmt(st * 1e3, 3), fmt(dt * 1e6, 4), fmt(p["peak_force"] * 1e-3, 5),
                       _pct(p["peak_force"] / ref["peak_force"] - 1), fmt(p["loss_duration"] * 1e3, 4),
                       str(p["loss_count"])] for st, dt, p in conv])
    rose_tab = Table("The sharp flat in the peer code ROSE (reports/literature.toml rose_peer: one "
                     "passage, 32 elements per bay, viscous pad and ballast matched to our loss "
                     "factors at 1 kHz and 46.8 Hz)",
                     ["V (m/s)", "ROSE peak (kN)", "ROSE minimum (kN)"],
                     [[fmt(v, 3), fmt(p * 1e-3, 4), fmt(m * 1e-3, 3)]
                      for v, p, m in zip(rose["speeds_m_per_s"], rose["peak_force_n"],
                                         rose["min_force_n"])])
    sh, ro = found["sharp"], found["rounded"]
    # ROSE below ours, at the speeds both ran (quoted from these two tables)
    below = [1 - p / sh[1][list(sh[0]).index(x)] for x, p in zip(rv, rp) if x in list(sh[0])]
    rose_text = (f"its peaks are {100 * min(below):.1f}–{100 * max(below):.1f} % below ours at the "
                 f"{len(below)} speeds both ran" if below else "no speed in common with ours")
    low = [analysis.flat_lumped(ctx, "rounded", x)[0] for x in ro[0] if x <= 10.0]
    ours_low = [p for x, p in zip(ro[0], ro[1]) if x <= 10.0]
    dev = [o / (q * 1e-3) - 1 for o, q in zip(ours_low, low)]
    caption = (
        f"(a) Peak contact force of the sharp {s.flat_length * 1e3:g} mm flat and of the worn flat "
        f"({analysis.ROUNDED_FACTOR * s.flat_length * 1e3:g} mm, the same depth) against speed; "
        f"open symbols: contact was lost. No study found in the search corpora states numbers for a "
        f"case we could rebuild (reports/literature.toml lists what was searched and found), so "
        f"the comparison is with the shape every study reports, with references computed "
        f"here and with the peer code ROSE run once on the same case (squares: its stored peaks "
        f"over one passage, ours being the largest of {s.flat_revolutions}; it keeps contact at "
        f"5 m/s and loses it from 10 m/s as we do, and {rose_text}, "
        f"docs/validation_defects.md). The shape is there: a low-speed peak set by the flat's geometry (the kink of the "
        f"sharp flat's path; the worn flat's curvature), loss of contact from "
        f"{sh[4]:g} m/s (sharp) and {ro[4]:g} m/s (worn) on — the geometric estimates, where a "
        f"wheel following the path would need more downward acceleration than its load gives, are "
        f"{sh[3]:.1f} and {ro[3]:.1f} m/s (dotted) — and a rise with speed above. Below the loss of "
        f"contact the worn flat is within {_pct(min(dev))} to {_pct(max(dev))} of the wheel on the "
        f"lumped track of Figure 25 integrated by scipy (crosses); the sharp flat's kink excites the "
        f"rail's local mass, which the lumped track lacks, so it is no reference there. A rigid rail "
        f"is no reference here: its undamped wheel-on-Hertz-spring keeps bouncing after a loss of "
        f"contact. (b) Loss of contact per passage. The step table shows the peak and the loss "
        f"duration converged at the report's step. {SERVICE_NOTE}")
    conv_dev = max(abs(p["peak_force"] / ref["peak_force"] - 1) for _, _, p in conv)
    return Figure(caption, uri, [sweep_tab, conv_tab, rose_tab],
                  summary=f"Contact lost from {sh[4]:g} m/s (sharp) and {ro[4]:g} m/s (worn); the "
                          f"peak changes by at most {100 * conv_dev:.1f} % over the steps")


@figure("24", "defects", "Rail dampers and impact forces; the spectrum of a flat-induced force")
def fig_flat_dampers(ctx, spec):
    s = ctx.settings
    v = s.damper_speed
    fig, ax = new_figure(1, 2, height=3.5)
    a = ax[0][0]
    rows, peaks, late = [], {}, {}
    for pad, ls in (("stiff", "-"), ("soft", "--")):
        for d, col in ((False, C_WITHOUT), (True, C_WITH)):
            res = analysis.flat_run(ctx, "sharp", v, pad=pad, dampers=d)
            p = res.impact_summary()
            peaks[(pad, d)] = p
            t_c = analysis.FLAT_POSITION / v
            sel = (res.t > t_c - 0.003) & (res.t < t_c + 0.02)
            a.plot((res.t[sel] - t_c) * 1e3, res.contact_force[sel] * 1e-3, color=col, ls=ls, lw=1.1,
                   label=f"{pad} pad, {'with' if d else 'without'} dampers")
            first = res.impacts()[0]
            late[(pad, d)] = (first.time - t_c) * 1e3
            rows.append([pad, "with" if d else "without", fmt(p["peak_force"] * 1e-3, 4),
                         fmt(late[(pad, d)], 3), fmt(p["min_force"] * 1e-3, 3), str(p["loss_count"]),
                         fmt(p["loss_duration"] * 1e3, 3)])
    a.set_xlabel("time from the flat's centre (ms)")
    a.set_ylabel("contact force (kN)")
    a.legend(loc="upper right", fontsize=7)
    panel_label(a, f"(a) sharp flat at {v:g} m/s")

    b = ax[0][1]
    f, amp, f_rev = analysis.revolution_spectrum(ctx, "sharp", v)
    sel = (f > 0) & (f <= 1500.0)
    b.semilogy(f[sel], amp[sel] * 1e-3, color="0.65", lw=0.6, label="every bin")
    h = np.arange(1, int(1500.0 / f_rev) + 1)
    b.plot(h * f_rev, np.interp(h * f_rev, f, amp) * 1e-3, "o-", ms=2.5, lw=0.9, color=C_WITH,
           label=f"harmonics h V/(2πR), f₁ = {f_rev:.2f} Hz")
    f_sl = v / analysis.DEFECT_BAY
    for k in range(1, int(1500.0 / f_sl) + 1):
        b.axvline(k * f_sl, color="0.5", lw=0.7, ls=":")
    b.set_xlabel("frequency (Hz)")
    b.set_ylabel("amplitude (kN)")
    lo, hi = b.get_ylim()
    b.set_ylim(lo, hi * 30)  # room for the legend
    b.legend(loc="upper right", fontsize=7)
    panel_label(b, "(b) force spectrum (dotted: h V/l)")
    fig.tight_layout()
    uri = png_uri(fig)
    tab = Table(f"The sharp flat at {v:g} m/s on the paper tracks (bay 0.544 m)",
                ["pad", "dampers", "peak (kN)", "first impact after the flat's centre (ms)",
                 "minimum (kN)", "losses of contact", "loss duration (ms)"], rows)
    i1 = int(np.argmin(np.abs(f - f_rev)))
    env = np.interp(h * f_rev, f, amp)
    env_peak = float(h[int(np.argmax(env))] * f_rev)  # where the plotted envelope peaks
    change = {pad: peaks[(pad, True)]["peak_force"] / peaks[(pad, False)]["peak_force"] - 1
              for pad in ("stiff", "soft")}
    soft_vs_stiff = peaks[("soft", False)]["peak_force"] / peaks[("stiff", False)]["peak_force"] - 1
    caption = (
        f"(a) The contact force over the sharp {s.flat_length * 1e3:g} mm flat at {v:g} m/s on the "
        f"stiff and the soft pads, without and with the rail dampers. The dampers change the peak by "
        f"{_pct(change['stiff'])} (stiff pads) and {_pct(change['soft'])} (soft pads): the impact "
        f"lasts a fraction of a millisecond, shorter than a period of the dampers' mass-spring "
        f"systems, which act on the ringing after it. In this one case the pads matter more: the "
        f"soft pads give {_pct(soft_vs_stiff)} (one flat at one speed, not a general rule), because the rail, statically deflected more on them, springs up "
        f"behind the unloading wheel and keeps contact down to the path's kink (first impact "
        f"{fmt(late[('soft', False)], 2)} ms after the flat's centre), which then strikes with the "
        f"full velocity change V L/R; on the stiff pads contact is lost before the kink and the "
        f"wheel lands beyond it ({fmt(late[('stiff', False)], 2)} ms) with less. (b) The amplitude spectrum of the "
        f"contact force over {s.flat_revolutions} whole revolutions (rectangular window): the flat "
        f"excites every harmonic of the revolution frequency V/(2πR) = {f_rev:.2f} Hz "
        f"(first harmonic {fmt(amp[i1] * 1e-3, 3)} kN), their envelope shaped by the wheel–track "
        f"system: it peaks at {env_peak:.0f} Hz, above the lumped track's P2 frequency "
        f"{analysis.lumped(ctx).frequency:.0f} Hz (the flat's short impact excites the rail's "
        f"local modes more than the P2 mode), beside the sleeper-passing harmonics V/l.")
    return Figure(caption, uri, [tab],
                  summary=f"Rail dampers change the flat's peak force by {_pct(change['stiff'])} "
                          f"(stiff) and {_pct(change['soft'])} (soft pads) at {v:g} m/s")
