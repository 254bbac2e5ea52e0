"""The publication under a causal law: each Table 1 track beside its causal
twin (wr.Track.paper(..., damping="causal"): every hysteretic spring
replaced by the constant-loss prony law of the same loss factor, docs/
model.md), through the checks and runs the publication reports.  Not a
figure of the publication; its own figures above stay on its law."""
from __future__ import annotations

import warnings

import numpy as np

import wheelrail as wr
from wheelrail.train import KernelSet, simulate as simulate_train
from wheelrail.vehicle import Vehicle

from ..registry import figure
from .common import Figure, Table, fmt_fixed, new_figure, panel_label, png_uri

LAWS = ("hysteretic", "causal")
STYLE = {"hysteretic": dict(color="0.45", ls="--"), "causal": dict(color="C3", ls="-")}
BOGIE = 2.5        # m, the two-axle bogie's wheel spacing
BOGIE_SPEED = 40.0  # m/s: the soft-pad bogie's worst measured case on the hysteretic law


def _track(pad, bay, dampers, law):
    return wr.Track.paper(pad, bay, dampers, damping=law)


def _step_of(step, bay):
    return bay / max(1, round(bay / step))


def _step(s, bay):
    """The settings' step, rounded to divide the bay."""
    return _step_of(s.step, bay)


def _static(track, s):
    """(G(0) bay average m/N, kernel static sum / G(0) - 1) of a slow wheel
    (1 m/s, 2 mm) with a memory of 0.5 s: the twins' slowest creep (tens of
    ms) has died out, and the loads' motion is negligible."""
    xs = (np.arange(16) + 0.5) * track.bay / 16
    g0 = float(np.mean(track.receptance(xs, xs, 0.0).real))
    k = wr.Kernel(track, speed=1.0, step=_step_of(0.002, track.bay), memory=0.5, f_max=5000.0)
    return g0, float(np.mean(k.static_sum)) / g0 - 1


def _retransform_error(track, s, f):
    g = wr.Green(track, track.bay / 2, track.bay / 2, period=s.green_period, f_max=s.green_f_max)
    return np.abs(g.retransform(f) / track.receptance(track.bay / 2, track.bay / 2, f) - 1)


def _kernel(track, s):
    return wr.kernel(track, speed=s.speed, step=_step(s, track.bay), memory=s.memory,
                     f_max=s.f_max)


def _run(track, kernel, rough, length):
    """wr.simulate on `rough` (a seed's excitation or None), its profile
    taken from the worker's samples (reports.tasks.roughness_profile: the
    array wr.simulate would sample, kept for the next run of that seed)."""
    from .. import tasks
    profile = None if rough is None else tasks.roughness_profile(
        rough, int(round(length / kernel.step)), kernel.step)
    return wr.simulate(track, speed=kernel.speed, roughness=profile, length=length, kernel=kernel)


def _bogie(s, law):
    """(std of the pair's forces / the single wheel's, steps without contact,
    passivity, steps) for two rigid wheels BOGIE m apart on the soft pads at
    BOGIE_SPEED; the single wheel runs on the pair's self table."""
    track = _track("soft", 0.544, False, law)
    ks = KernelSet(track, [0.0, BOGIE], speed=BOGIE_SPEED, step=0.004, memory=s.memory,
                   f_max=min(s.f_max, BOGIE_SPEED / 0.004))
    alone = KernelSet.from_tables({(0, 0): ks.table(0, 0)}, [0.0], ks.dt, ks.step)
    kw = dict(speed=BOGIE_SPEED, length=s.rough_length)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", wr.StabilityWarning)  # its flags are shown in the table
        two = simulate_train(track, Vehicle.wheels([0.0, BOGIE]), kernel_set=ks, **kw)
        one = simulate_train(track, Vehicle.wheels([0.0]), kernel_set=alone, **kw)
    n = int(round(min(10.0, s.rough_length / 3) / one.step))
    ratio = float(two.contact_force[-n:].std(axis=0).max() / one.contact_force[-n:, 0].std())
    return ratio, int(two.lost_contact_steps.sum()), two.passivity, two.t.size


def _band_edges(fc, A):
    """The lowest and highest band with a positive attenuation, 100 Hz - 2 kHz."""
    sel = (fc >= 100) & (fc <= 2000) & (A > 0)
    return (float(fc[sel].min()), float(fc[sel].max())) if sel.any() else (np.nan, np.nan)


def _grid(s):
    return np.geomspace(s.f_lo, s.f_hi, min(s.receptance_points, 400))


def _checks(s, law, pad):
    """A pool task (settings in, numbers out): the track checks of one law
    and pad at 0.544 m (receptance, static sum, re-transform error)."""
    t = _track(pad, 0.544, False, law)
    f = _grid(s)
    return {"G": t.receptance(0.272, 0.272, f), "static": _static(t, s),
            "err": _retransform_error(t, s, f)}


def _numbers(s, bay, smooth, r0, r1):
    """The section's numbers of one bay from its runs: the smooth run's
    harmonics (None: not run), the damper attenuation of the rough runs
    without (r0) and with (r1) dampers, r0's RMS at 0.544 m."""
    out = {}
    if smooth is not None:
        last = s.steady_bays * int(round(bay / smooth.step))   # whole bays
        # SimulationResult.harmonics's computation, which a sweep's CaseResult lacks
        _, C = wr.spectra.harmonics(smooth.contact_force[smooth.t.size - last:], smooth.fs,
                                    s.steady_bays, 3)
        out["harm"] = (float(np.abs(C[1])), float(np.abs(C[2])),
                       float(smooth.rail_displacement[-last:].mean()))
    out["att"] = wr.damper_attenuation(r0, r1, "contact_force", skip=s.skip)
    if bay == 0.544:
        out["rms"] = float(r0.contact_force[r0.steady(s.skip)].std())
    return out


def _causal_runs(s, pad, bay):
    """A pool task (settings in, numbers out): the causal twin's runs of one
    bay and pad (smooth at 0.544 m; rough with and without dampers, seed
    ``settings.seed``) reduced to _numbers."""
    rough = wr.Excitation(kind="rough", seed=s.seed)  # the paper roughness of that seed
    t = _track(pad, bay, False, "causal")
    k = _kernel(t, s)
    smooth = _run(t, k, None, s.smooth_bays * 0.544) if bay == 0.544 else None
    r0 = _run(t, k, rough, s.rough_length)
    td = _track(pad, bay, True, "causal")
    r1 = _run(td, _kernel(td, s), rough, s.rough_length)
    return _numbers(s, bay, smooth, r0, r1)


def _sweep_numbers(ctx, pad, bay):
    """_numbers of Table 1's own track from the report's sweep, which ran
    the same cases (same kernel, roughness and length: the same numbers)."""
    def get(dampers, kind):
        return ctx.result(pad, bay, dampers, kind=kind)
    return _numbers(ctx.settings, bay, get(False, "smooth") if bay == 0.544 else None,
                    get(False, "rough"), get(True, "rough"))


#: the (pad, bay) runs: both pads at 0.544 m, the stiff pad's long bay
RUNS = (("stiff", 0.544), ("soft", 0.544), ("stiff", 0.594))
#: the (law, pad) track checks at 0.544 m
CHECKS = tuple((law, pad) for law in LAWS for pad in ("stiff", "soft"))


def start(ctx):
    """Start the section's independent tasks (on the report's pool, if any):
    the causal twins' runs and both laws' track checks; the hysteretic
    runs are the sweep's."""
    s = ctx.settings
    runs = {job: ctx.background(("causal", job), _causal_runs, s, *job) for job in RUNS}
    checks = {job: ctx.background(("causal-checks", job), _checks, s, *job) for job in CHECKS}
    bogies = {law: ctx.background(("causal-bogie", law), _bogie, s, law) for law in LAWS}
    return runs, checks, bogies


def _compute(ctx):
    """The section's numbers from its tasks (each depends on the settings
    only) and from the sweep (the hysteretic runs)."""
    if "causal" in ctx.cache:
        return ctx.cache["causal"]
    runs, checks, bogies = start(ctx)
    d = {"f": _grid(ctx.settings), "G": {}, "static": {}, "err": {}, "harm": {}, "rms": {},
         "att": {}, "bogie": {}}
    for (law, pad), fut in checks.items():
        for name, v in fut.result().items():
            d[name][(law, pad)] = v
    for law in LAWS:
        for pad, bay in RUNS:
            out = dict(runs[(pad, bay)].result() if law == "causal" else
                       _sweep_numbers(ctx, pad, bay))
            d["att"][(law, pad, bay)] = out.pop("att")
            for name, v in out.items():
                d[name][(law, pad)] = v
    d["bogie"] = {law: fut.result() for law, fut in bogies.items()}
    ctx.cache["causal"] = d
    return d


def _conclusions(d):
    """(claim, hysteretic, causal, survives) rows for the damper conclusions."""
    rows = []
    edges = {law: _band_edges(*d["att"][(law, "stiff", 0.544)]) for law in LAWS}
    soft = {law: _band_edges(*d["att"][(law, "soft", 0.544)]) for law in LAWS}
    peak = {k: float(np.max(v[1][(v[0] >= 400) & (v[0] <= 2000)])) for k, v in d["att"].items()}
    low = {k: float(np.min(v[1][(v[0] >= 200) & (v[0] <= 630)])) for k, v in d["att"].items()}

    def pair(fn):
        return [fn(law) for law in LAWS]
    nom = wr.spectra.nominal
    rows.append(["1. damper band (contact force, stiff / soft, 0.544 m)",
                 *pair(lambda L: f"{nom(edges[L][0]):g}–{nom(edges[L][1]):g} / "
                                 f"{nom(soft[L][0]):g}–{nom(soft[L][1]):g} Hz")])
    rows.append(["2. stiff pads: largest reduction",
                 *pair(lambda L: f"{peak[(L, 'stiff', 0.544)]:.2f} dB")])
    rows.append(["3. soft pads: largest reduction (over the stiff pads')",
                 *pair(lambda L: f"{peak[(L, 'soft', 0.544)]:.2f} dB "
                                 f"({peak[(L, 'soft', 0.544)] / peak[(L, 'stiff', 0.544)]:.2f})")])
    rows.append(["4. long bay (0.594 m), stiff: largest reduction",
                 *pair(lambda L: f"{peak[(L, 'stiff', 0.594)]:.2f} dB")])
    rows.append(["5. lower edge (200–630 Hz), stiff 0.544 m: most negative",
                 *pair(lambda L: f"{low[(L, 'stiff', 0.544)]:+.2f} dB")])
    rows.append(["6. effectiveness against speed", "not run here", "not run here"])
    ok = [edges["causal"][0] >= 200,
          peak[("causal", "stiff", 0.544)] > 2.0,
          peak[("causal", "soft", 0.544)] < peak[("causal", "stiff", 0.544)],
          peak[("causal", "stiff", 0.594)] > peak[("causal", "stiff", 0.544)],
          low[("causal", "stiff", 0.544)] < 0]
    for r, k in zip(rows, ok + [None]):
        r.append("–" if k is None else ("yes" if k else "no"))
    return rows, ok


@figure("C1", "causal", "The causal twins beside Table 1: receptance, re-transform, statics, "
        "runs and the soft-pad bogie")
def fig_causal(ctx, spec=None):
    d = _compute(ctx)
    f = d["f"]
    fig, ax = new_figure(1, 3, height=3.6)
    ax = np.asarray(ax).ravel()
    for law in LAWS:
        for pad, lw in (("stiff", 1.2), ("soft", 0.8)):
            ax[0].loglog(f, np.abs(d["G"][(law, pad)]), lw=lw, label=f"{pad}, {law}", **STYLE[law])
            ax[1].loglog(f, np.maximum(d["err"][(law, pad)], 1e-6), lw=lw, **STYLE[law])
        fc, A = d["att"][(law, "stiff", 0.544)]
        ax[2].semilogx(fc, A, marker="o", ms=3, lw=1.2, label=f"stiff 0.544 m, {law}", **STYLE[law])
        fc, A = d["att"][(law, "soft", 0.544)]
        ax[2].semilogx(fc, A, marker="s", ms=3, lw=0.8, label=f"soft 0.544 m, {law}", **STYLE[law])
    ax[0].set(xlabel="frequency (Hz)", ylabel="|G| mid-span (m/N)")
    ax[1].set(xlabel="frequency (Hz)", ylabel="|re-transform / G − 1|")
    ax[2].set(xlabel="one-third-octave band (Hz)", ylabel="damper attenuation, contact force (dB)")
    ax[2].axhline(0, color="k", lw=0.6)
    ax[0].legend(fontsize=7)
    ax[2].legend(fontsize=7)
    for a, t in zip(ax, ("(a) receptance", "(b) Figure 7 check", "(c) dampers, 60 m/s")):
        panel_label(a, t)
    fig.tight_layout()
    uri = png_uri(fig)
    band = (f >= 1000) & (f <= 2500)
    rows = []
    for pad in ("stiff", "soft"):
        for law in LAWS:
            g0, bias = d["static"][(law, pad)]
            h1, h2, wmean = d["harm"][(law, pad)]
            rows.append([pad, law, f"{g0:.4g}", fmt_fixed(100 * bias, 1, signed=True),
                         fmt_fixed(100 * float(np.median(d["err"][(law, pad)][band])), 2),
                         f"{wmean * 1e3:.4f}", f"{wmean / (70e3 * g0):.4f}",
                         f"{h1 / 1e3:.3f}", f"{h2 / 1e3:.3f}", f"{d['rms'][(law, pad)] / 1e3:.2f}"])
    brows = [[law, f"{r:.2f}", f"{lost} of {n}", f"{p.relative:+.2e} at {p.frequency:.0f} Hz"]
             for law, (r, lost, p, n) in d["bogie"].items()]
    crows, ok = _conclusions(d)
    tables = [
        Table("Table 1's tracks (0.544 m, no dampers) and their causal twins",
              ["pad", "law", "G(0) (m/N)", "slow kernel's static sum − G(0) (%)",
               "re-transform error, median 1–2.5 kHz (%)", "mean rail deflection, smooth (mm)",
               "over Q₀ G(0)", "contact force, 1st harmonic (kN)", "2nd harmonic (kN)",
               "RMS contact force, rough (kN)"], rows,
              note="The static sum of a slow wheel (1 m/s, memory 0.5 s); the main speed, smooth "
                   "rail, for the deflection and the harmonics (the twins' creep outlasts the "
                   "memory and the wheel's stay over a point, so at speed the mean deflection "
                   "falls short of Q₀ G(0)); one roughness "
                   "seed for the RMS; the report's settings (quick: coarser step, shorter memory "
                   "and runs)."),
        Table(f"Two wheels {BOGIE} m apart on the soft pads at {BOGIE_SPEED:g} m/s, smooth rail",
              ["law", "force std / one wheel's", "steps without contact",
               "passivity margin (relative)"], brows),
        Table("The publication's conclusions under each law (contact force, 60 m/s, one seed)",
              ["claim", "hysteretic", "causal twin", "holds on the twin"], crows)]
    bh, bc = d["bogie"]["hysteretic"], d["bogie"]["causal"]
    summary = (f"On the causal twins the kernel's static sum is within "
               f"{max(abs(d['static'][('causal', p)][1]) for p in ('stiff', 'soft')) * 100:.2f} % "
               f"of G(0) (hysteretic: +{d['static'][('hysteretic', 'soft')][1] * 100:.1f} % soft), "
               f"the soft-pad bogie's force spread is {bc[0]:.2f}x the single wheel's "
               f"({bh[0]:.0f}x hysteretic), and {sum(ok)} of the {len(ok)} damper conclusions "
               "checked here hold.")
    caption = ("Each of Table 1's tracks beside its causal twin (dashed grey: the publication's "
               "hysteretic law; solid: the constant-loss prony twin; thick: stiff pads, thin: "
               "soft). (a) The mid-span receptance "
               "(Figure 5's view): the twin matches near the reference frequency and stiffens "
               "with frequency, as a causal law with a near-constant loss must. (b) The Figure 7 "
               "check: the Green's function's re-transform against the receptance. (c) The "
               "dampers' contact-force attenuation per band (Figures 16 and 19's view). "
               + summary)
    return Figure(caption, uri, tables, summary=summary)
