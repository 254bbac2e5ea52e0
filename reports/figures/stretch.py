"""Track that is not periodic (ours): one wheel in the time domain over a
finite stretch (wheelrail.stretch, docs/stretch.md) — a transition zone
(ballast stiffness x4 over 10 m, beside an abrupt step) at a few speeds,
and a hanging sleeper (examples/layouts/hanging_sleeper.toml with the
ballast of its sleeper at x = 0 removed, or over a 1 mm gap) — with what the supports carry.
The runs are pool tasks (stretch_cases); the published numbers beside them
come from reports/stretch_literature.toml."""
from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np

import wheelrail as wr

from ..registry import figure
from . import stretch_cases as sc
from .common import (SERVICE_NOTE, Figure, Table, fmt_fixed, mark_service_speed, new_figure,
                     panel_label, png_uri)

LITERATURE = Path(__file__).resolve().parents[1] / "stretch_literature.toml"
SPEEDS = {"full": (20.0, 40.0, 60.0, 80.0), "quick": (40.0, 80.0)}
HANGING_SPEED = 40.0       # m/s: the speed of the hanging sleeper's profile (panel a)
LAYOUTS = ((sc.TRANSITION, "ramp"), (0.0, "step"))
#: sleepers and wheel positions of the open track on either side (m):
#: the wheel starts at -3 m, so the sleepers from -2.4 m were passed whole
SOFT_SIDE = (-2.4, -0.6)


def _speeds(ctx):
    return SPEEDS["quick" if ctx.settings.name == "quick" else "full"]


def _zones(length):
    """(transition zone, stiff open track) as x ranges (m) for a ramp of
    `length` (0: a step at 0)."""
    if length > 0:
        return (0.0, length + 0.3), (length + 0.6, 12.0)
    return (-0.6, 1.8), (3.0, 12.0)


def start(ctx):
    """Start the section's runs on the report's pool (each depends on its
    arguments only)."""
    jobs = {}
    for length, _ in LAYOUTS:
        jobs[("static", length)] = ctx.background(("stretch", "static", length),
                                                  sc.transition_static, length)
        for v in _speeds(ctx):
            jobs[("run", length, v)] = ctx.background(("stretch", "run", length, v),
                                                      sc.transition_run, v, length)
    for v in sorted(set(_speeds(ctx)) | {HANGING_SPEED}):
        for case in sc.HANGING_CASES:
            jobs[("hanging", case, v)] = ctx.background(("stretch", "hanging", case, v),
                                                        sc.hanging_run, case, v)
    return jobs


def _results(ctx):
    if "stretch" not in ctx.cache:
        ctx.cache["stretch"] = {k: f.result() for k, f in start(ctx).items()}
    return ctx.cache["stretch"]


def _within(x, lim):
    return (x >= lim[0] - 1e-9) & (x <= lim[1] + 1e-9)


def _sleepers(r, static):
    """The run's envelope at the sleepers (the static envelope's x)."""
    idx = [int(np.argmin(np.abs(r["x"] - x))) for x in static["x"]]
    return {k: r[k][idx] for k in ("pad_force", "ballast_force")}


def _transition_numbers(res, length, v):
    """Peaks of one run over the transition and the open track beside it."""
    r, st = res[("run", length, v)], res[("static", length)]
    sl = _sleepers(r, st)
    zone, stiff = _zones(length)
    xs = st["x"]
    q_x, q = r["q_x"], r["q"]
    out = {"q_zone": q[_within(q_x, zone)].max(),
           "q_open": max(q[_within(q_x, SOFT_SIDE)].max(), q[_within(q_x, (stiff[0], 12.6))].max())}
    for k in ("ballast_force", "pad_force"):
        z = _within(xs, zone)
        i = int(np.argmax(np.where(z, sl[k], -np.inf)))
        out[k] = sl[k][i]
        out[k + "_at"] = xs[i]
        out[k + "_open"] = sl[k][_within(xs, stiff)].mean()
        out[k + "_dynamic"] = sl[k][i] / st[k][i]
    return out


@figure("S1", "stretch", "A transition zone: ballast stiffness ×4 over 10 m and as a step, "
        "support forces along the track and the contact force against speed")
def fig_transition(ctx, spec=None):
    res = _results(ctx)
    speeds = _speeds(ctx)
    load = wr.Wheel.paper().load
    fig, ax = new_figure(2, 2, height=6.0)
    ax = np.asarray(ax).ravel()
    colors = {v: f"C{i}" for i, v in enumerate(speeds)}
    for a, (length, kind), name in ((ax[0], LAYOUTS[0], "ballast_force"),
                                    (ax[1], LAYOUTS[0], "pad_force"),
                                    (ax[2], LAYOUTS[1], "ballast_force")):
        st = res[("static", length)]
        for v in speeds:
            sl = _sleepers(res[("run", length, v)], st)
            a.plot(st["x"], sl[name] / 1e3, marker="o", ms=2.5, color=colors[v],
                   label=f"{v:g} m/s")
        a.plot(st["x"], st[name] / 1e3, color="k", ls="--", lw=1.0, label="static (0 Hz solver)")
        a.axvspan(0.0, max(length, 0.05), color="0.9", zorder=0, lw=0)
        a.set(xlabel="sleeper position x (m)",
              ylabel=f"largest {'ballast' if name == 'ballast_force' else 'pad'} force (kN)",
              xlim=(-2.6, 12.2))
    ax[0].legend(fontsize=7, ncol=2)
    nums = {(length, v): _transition_numbers(res, length, v) for length, _ in LAYOUTS
            for v in speeds}
    for length, kind in LAYOUTS:
        ax[3].plot(speeds, [nums[(length, v)]["q_zone"] / 1e3 for v in speeds], marker="o",
                   ls="-" if kind == "ramp" else "--", label=f"{kind}: over the transition")
    ax[3].plot(speeds, [nums[(sc.TRANSITION, v)]["q_open"] / 1e3 for v in speeds], marker="s",
               color="0.4", ls=":", label="open track either side")
    ax[3].set(xlabel="speed (m/s)", ylabel="peak contact force (kN)")
    ax[3].legend(fontsize=7)
    mark_service_speed(ax[3])
    for a, t in zip(ax, ("(a) ballast force, ×4 over 10 m", "(b) pad force, ×4 over 10 m",
                         "(c) ballast force, ×4 as a step at x = 0",
                         "(d) contact force against speed")):
        panel_label(a, t)
    fig.tight_layout()
    uri = png_uri(fig)
    rows = []
    for length, kind in LAYOUTS:
        for v in speeds:
            n = nums[(length, v)]
            rows.append([kind, f"{v:g}", fmt_fixed(n["q_zone"] / 1e3, 2),
                         fmt_fixed(n["q_zone"] / n["q_open"], 3),
                         fmt_fixed(n["ballast_force"] / 1e3, 2),
                         fmt_fixed(n["ballast_force_at"], 1),
                         fmt_fixed(n["ballast_force"] / n["ballast_force_open"], 3),
                         fmt_fixed(n["ballast_force_dynamic"], 3),
                         fmt_fixed(n["pad_force"] / 1e3, 2),
                         fmt_fixed(n["pad_force"] / n["pad_force_open"], 3)])
    lo, hi = speeds[0], speeds[-1]
    ramp = {v: nums[(sc.TRANSITION, v)] for v in speeds}
    step = {v: nums[(0.0, v)] for v in speeds}

    def rise(n, key):
        return 100 * (n[key] / n[key + "_open"] - 1)
    q_dev = max(abs(100 * (n["q_zone"] / n["q_open"] - 1)) for n in ramp.values())
    first = [rise(n, "ballast_force") for n in step.values()]
    summary = (f"Over the gradual transition the peak contact force is the open track's "
               f"(within {q_dev:.1f} %) at every speed and the largest ballast force rises with "
               f"speed as it does all along the track ({ramp[lo]['ballast_force'] / 1e3:.1f} → "
               f"{ramp[hi]['ballast_force'] / 1e3:.1f} kN, {lo:g} → {hi:g} m/s); at the step the "
               f"first stiff sleeper carries {min(first):+.0f} to {max(first):+.0f} % more than "
               f"the stiff track beyond and the contact force peaks "
               f"{100 * (step[hi]['q_zone'] / step[hi]['q_open'] - 1):+.1f} % above the open "
               f"track's at {hi:g} m/s.")
    caption = (f"One wheel ({load / 1e3:g} kN, smooth rail) over the causal twin of the soft-pad "
               f"track (0.6 m bays) whose ballast stiffens ×{sc.TRANSITION_FACTOR:g} from x = 0, "
               f"linearly over {sc.TRANSITION:g} m (shaded) or at once; time-domain finite "
               f"stretch, f_max {sc.F_MAX:g} Hz, 10 m absorbing buffers. (a–c) The largest force "
               "each sleeper's ballast and pad carry as the wheel passes, at each speed, beside "
               "the static one of the load standing on that sleeper (the frequency-domain finite "
               "solver at 0 Hz, an independent method). (d) The peak contact force over the "
               "transition and over the open track on either side. On a smooth rail the "
               "constant load hardly feels a gradual transition; what rises with speed is the "
               "whole track's support force (the causal laws stiffen with frequency), and at "
               "a step the first stiff sleepers. " + summary + " " + SERVICE_NOTE)
    cpu = sum(r["cpu"] for r in res.values())
    tables = [Table("Transition zone: peaks against speed",
                    ["layout", "V (m/s)", "peak contact force (kN)", "over the open track's",
                     "largest ballast force (kN)", "at x (m)", "over the stiff track's",
                     "over its static", "largest pad force (kN)", "over the stiff track's"],
                    rows, note=("The transition zone: x from 0 to 10.3 m (ramp), −0.6 to 1.8 m "
                                "(step); the open track: the soft side from −2.4 to −0.6 m and "
                                "the stiff side beyond. The section's runs (transition and "
                                f"hanging sleeper) took {cpu:.1f} s of CPU on the workers."))]
    return Figure(caption, uri, tables, summary=summary)


def _literature():
    with open(LITERATURE, "rb") as fh:
        return tomllib.load(fh)


#: the hanging cases shown against the intact track: key, legend, colour
HANGING_SHOWN = (("removed", "ballast removed", "C1"),
                 ("gap", f"{1e3 * sc.HANGING_GAP:g} mm gap", "C0"))


def _neighbours(res, case, v):
    """Relative rise (hanging / intact - 1) at the sleepers before and
    after the hanging one: ballast force and sleeper displacement."""
    a, b = res[("hanging", "intact", v)], res[("hanging", case, v)]
    i = int(np.argmin(np.abs(a["x"] - sc.HANGING_AT)))
    sleepers = [j for j in range(len(a["x"])) if abs(a["x"][j] - a["x"][i]) > 1e-6
                and abs(abs(a["x"][j] - a["x"][i]) - 0.544) < 1e-3]
    return {k: [b[k][j] / a[k][j] - 1 for j in sleepers] for k in ("ballast_force", "sleeper")}


def _span(rise, k="ballast_force"):
    lo, hi = (f"{100 * v:.0f}" for v in (min(rise[k]), max(rise[k])))
    return f"{lo} %" if lo == hi else f"{lo}–{hi} %"


@figure("S2", "stretch", "A hanging sleeper: each sleeper's ballast force with and without the "
        "void, and the neighbours' increase beside the literature")
def fig_hanging(ctx, spec=None):
    res = _results(ctx)
    speeds = _speeds(ctx)
    lit = _literature()
    f_lit = lit["hanging_sleeper_ballast_force"]["value"]
    d_lit = lit["hanging_sleeper_displacement"]["value"]
    fig, ax = new_figure(1, 2, height=3.6)
    ax = np.asarray(ax).ravel()
    intact = res[("hanging", "intact", HANGING_SPEED)]
    sleeper = np.array([abs((x / 0.544) - round(x / 0.544)) < 1e-6 for x in intact["x"]])
    x = intact["x"][sleeper]
    top = 0.0
    for off, (label, r, color) in zip((-0.12, 0.0, 0.12),
                                      (("intact", intact, "0.55"),
                                       *((lab, res[("hanging", c, HANGING_SPEED)], col)
                                         for c, lab, col in HANGING_SHOWN))):
        ax[0].bar(x + off, r["ballast_force"][sleeper] / 1e3, width=0.12, color=color,
                  label=label if label == "intact" else f"{label} at x = {sc.HANGING_AT:g}")
        top = max(top, r["ballast_force"][sleeper].max() / 1e3)
    ax[0].set(xlabel="sleeper position x (m)", ylabel="largest ballast force (kN)",
              xlim=(-3.0, 3.0), ylim=(0, 1.45 * top))
    ax[0].legend(fontsize=7, loc="upper left", ncol=2)
    rise = {(c, v): _neighbours(res, c, v) for c, _, _ in HANGING_SHOWN for v in speeds}
    for c, lab, col in HANGING_SHOWN:
        for side, ls in ((0, "-"), (1, "--")):
            ax[1].plot(speeds, [100 * rise[c, v]["ballast_force"][side] for v in speeds],
                       marker="o", ls=ls, color=col,
                       label=f"{lab}, {'before' if side == 0 else 'after'} the void")
    ax[1].axhspan(40, 100, color="0.92", zorder=0, lw=0)
    ax[1].axhline(100 * f_lit, color="k", lw=0.8)
    ax[1].text(speeds[0], 100 * f_lit + 2, f"+{100 * f_lit:.0f} % ballast force (published, "
               "1 mm gap)", fontsize=6.5)
    ax[1].set(xlabel="speed (m/s)", ylabel="neighbour's ballast force increase (%)",
              ylim=(0, 150))
    ax[1].legend(fontsize=6.5, loc="upper left")
    for a_, t in zip(ax, (f"(a) ballast force at {HANGING_SPEED:g} m/s",
                          "(b) the neighbours against speed")):
        panel_label(a_, t)
    fig.tight_layout()
    uri = png_uri(fig)
    rows = []
    for v in speeds:
        q0 = res[("hanging", "intact", v)]["q_max"]
        for c, lab, _ in HANGING_SHOWN:
            r = rise[c, v]
            rows.append([f"{v:g}", lab, fmt_fixed(q0 / 1e3, 2),
                         fmt_fixed(res[("hanging", c, v)]["q_max"] / 1e3, 2),
                         *(fmt_fixed(100 * r["ballast_force"][s], 1, signed=True) for s in (0, 1)),
                         *(fmt_fixed(100 * r["sleeper"][s], 1, signed=True) for s in (0, 1))])
    rows.append(["published", "1 mm gap", "–", "–", f"+{100 * f_lit:.0f}", f"+{100 * f_lit:.0f}",
                 f"+{100 * d_lit:.0f}", f"+{100 * d_lit:.0f}"])
    lo, hi = speeds[0], speeds[-1]
    free = res[("hanging", "removed", HANGING_SPEED)]
    sink = abs(float(free["sleeper"][np.argmin(np.abs(free["x"] - sc.HANGING_AT))]))
    summary = (f"Removing one sleeper's ballast raises its neighbours' ballast force by "
               f"{_span(rise['removed', hi])} at {hi:g} m/s ({_span(rise['removed', lo])} at "
               f"{lo:g} m/s); over a {1e3 * sc.HANGING_GAP:g} mm gap that closes under the wheel, "
               f"by {_span(rise['gap', hi])} at {hi:g} m/s ({_span(rise['gap', lo])} at {lo:g} "
               f"m/s); published for a 1 mm gap: +{100 * f_lit:.0f} %. Without its ballast the "
               f"sleeper goes down {1e3 * sink:.1f} mm under the wheel at {HANGING_SPEED:g} m/s, "
               f"{sink / sc.HANGING_GAP:.1f} times the gap.")
    caption = ("One wheel (smooth rail) over the layout examples/layouts/hanging_sleeper.toml "
               "(the stiff-pad track with rail dampers, 0.544 m bays) made causal: intact, with "
               f"the ballast under the sleeper at x = {sc.HANGING_AT:g} removed (it hangs on its "
               f"pad), and with that ballast unilateral over a {1e3 * sc.HANGING_GAP:g} mm gap "
               "(no tension; it carries load once the sleeper has gone down by the gap); "
               f"time-domain finite stretch, f_max {sc.F_MAX:g} Hz. (a) The largest ballast force "
               "of each sleeper. (b) The rise of the ballast force at the two neighbours against "
               "speed, beside the published rise for one hanging sleeper with a 1 mm gap "
               "(Lundqvist & Dahlberg 2005: +70 % ballast force, +40 % displacement; shaded: the "
               "40–100 % often quoted). How much a gap matters depends on how far the sleeper "
               "would sink without its ballast: where that is several times the gap, the gap "
               "closes early in the passage and the sleeper keeps much of its share. One track, "
               "one gap: the rises are this case's, not a general law. " + summary)
    tables = [Table("Hanging sleeper: contact force and the neighbours' increase",
                    ["V (m/s)", "hanging sleeper", "peak contact force, intact (kN)",
                     "hanging (kN)", "ballast force, sleeper before (%)", "after (%)",
                     "sleeper displacement, before (%)", "after (%)"], rows,
                    note="Before / after: the sleepers at x = −0.544 and +0.544 m (the wheel "
                         "travels towards +x). Published: reports/stretch_literature.toml.")]
    return Figure(caption, uri, tables, summary=summary)
