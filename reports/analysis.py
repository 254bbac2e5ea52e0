"""Analyses shared by several figures and tables, cached on the context:
band spectra of runs, the dampers' attenuation per seed and over seeds,
harmonic amplitudes of the steady state, RMS statistics over seeds.

Every function takes the report Context; results are cached in
``ctx.cache`` under the case key and the arguments, so a band spectrum
used by Figures 14, 16, 17 and the comparison table is computed once.
Rough-run spectra use the settings' window (Hann by default, see
wr.spectra) on the fluctuation about the mean after the start-up.
"""
from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np

import wheelrail as wr

from .context import case_key

#: Two-sided 90 % Student t quantiles t_{0.95, n-1} for n seeds (n = 2..10):
#: the half-width of a 90 % interval of a mean is t s / sqrt(n).
T90 = {2: 6.314, 3: 2.920, 4: 2.353, 5: 2.132, 6: 2.015, 7: 1.943, 8: 1.895, 9: 1.860,
       10: 1.833}


def _cached(ctx, key, compute):
    if key not in ctx.cache:
        ctx.cache[key] = compute()
    return ctx.cache[key]


def rough_key(ctx, pad, bay, dampers, speed=None, seed=None, variant=""):
    s = ctx.settings
    return case_key(pad, bay, dampers, s.speed if speed is None else speed, "rough",
                    s.seed if seed is None else seed, variant)


def bands(ctx, key, attr, fmin=31.5, fmax=1600.0):
    """(centres, mean square) of a rough run after the start-up."""
    def compute():
        r = ctx.results[key]
        s = ctx.settings
        return r.third_octave(attr, fmin=fmin, fmax=fmax, skip=s.skip, window=s.window,
                              segment=s.segment)
    return _cached(ctx, ("bands", key, attr, fmin, fmax), compute)


def attenuation(ctx, pad, bay, attr, speed=None, fmin=31.5, fmax=1600.0, seed=None, variant=""):
    """(centres, A dB) of the dampers for one seed (same realisation in both)."""
    c, without = bands(ctx, rough_key(ctx, pad, bay, False, speed, seed, variant), attr, fmin, fmax)
    _, with_ = bands(ctx, rough_key(ctx, pad, bay, True, speed, seed, variant), attr, fmin, fmax)
    return c, wr.spectra.attenuation(without, with_)


def attenuation_seeds(ctx, pad, bay, attr, speed=None, fmin=31.5, fmax=1600.0):
    """(centres, A[seed, band]) over every seed of the settings."""
    def compute():
        rows = [attenuation(ctx, pad, bay, attr, speed, fmin, fmax, seed)
                for seed in ctx.settings.seeds]
        return rows[0][0], np.array([a for _, a in rows])
    return _cached(ctx, ("att_seeds", pad, bay, attr, speed, fmin, fmax), compute)


def stats(values, axis=0):
    """(mean, sample standard deviation, 90 % half-width of the mean) over
    the seeds (axis 0)."""
    v = np.asarray(values, dtype=float)
    n = v.shape[axis]
    mean = v.mean(axis=axis)
    sd = v.std(axis=axis, ddof=1) if n > 1 else np.zeros_like(mean)
    half = T90.get(n, 1.645) * sd / math.sqrt(n) if n > 1 else np.full_like(mean, np.nan)
    return mean, sd, half


def band_levels_seeds(ctx, pad, bay, dampers, attr, speed=None, ref=1.0):
    """(centres, level dB[seed, band]) of one track over every seed."""
    def compute():
        rows = [bands(ctx, rough_key(ctx, pad, bay, dampers, speed, seed), attr)
                for seed in ctx.settings.seeds]
        return rows[0][0], np.array([10 * np.log10(ms / ref ** 2) for _, ms in rows])
    return _cached(ctx, ("levels", pad, bay, dampers, attr, speed, ref), compute)


def run_stats(ctx, pad, bay, dampers, attr, speed=None):
    """{'mean': [...], 'rms': [...]} per seed of a rough case after the start-up
    (rms: of the fluctuation about the mean)."""
    def compute():
        means, rmss = [], []
        for seed in ctx.settings.seeds:
            r = ctx.results[rough_key(ctx, pad, bay, dampers, speed, seed)]
            y = getattr(r, attr)[r.window(ctx.settings.skip)]
            means.append(float(y.mean()))
            rmss.append(float(y.std()))
        return {"mean": np.array(means), "rms": np.array(rmss)}
    return _cached(ctx, ("run_stats", pad, bay, dampers, attr, speed), compute)


def harmonics(ctx, key, attr):
    """(f_h, |C_h|) for h = 0..H-1 of a smooth run's last steady bays
    (rectangular window over whole bays: exact for the periodic state)."""
    def compute():
        r = ctx.results[key]
        s = ctx.settings
        x = getattr(r, attr)[ctx.steady(r)]
        f, c = wr.spectra.harmonics(x, r.fs, s.steady_bays, s.harmonics)
        return f, np.abs(c)
    return _cached(ctx, ("harmonics", key, attr), compute)


def smooth_key(ctx, pad, bay, dampers, variant=""):
    return case_key(pad, bay, dampers, ctx.settings.speed, "smooth", None, variant)


def pp_index(ctx, centres, bay):
    """Index of the pinned-pinned band of `bay` among band centres."""
    centre = ctx.pinned_pinned(bay)[2]
    return int(np.argmin(np.abs(np.asarray(centres) - centre)))


def static_deflection(track, load=70e3):
    """Q0 times the static point receptance, averaged over the bay (m)."""
    x = np.linspace(0.0, track.bay, 33)[:-1]
    return load * float(np.mean(track.receptance(x, x, 0.0).real))


def retransform(ctx, pad, bay, dampers):
    """(f, G, Ĝ) at mid-span on the receptance grid: Ĝ is the transform of
    the Heaviside-truncated Green's function (Figure 7)."""
    def compute():
        s = ctx.settings
        t = ctx.track(pad, bay, dampers)
        f = np.geomspace(s.f_lo, s.f_hi, s.receptance_points)
        G = t.receptance(bay / 2, bay / 2, f)
        g = wr.Green(t, bay / 2, bay / 2, period=s.green_period, f_max=s.green_f_max)
        return f, G, g.retransform(f, truncate=True)
    return _cached(ctx, ("retransform", pad, bay, dampers), compute)


#: The bands (Hz) where the re-transform error is reported: where the dampers work.
RETRANSFORM_BANDS = (1000.0, 2500.0)


def retransform_bands(ctx, pad, bay, dampers, fmin=RETRANSFORM_BANDS[0], fmax=RETRANSFORM_BANDS[1]):
    """(nominal band centres, median |Ĝ - G| / |G| per one-third-octave band),
    for the bands up to the receptance grid's upper end."""
    fmax = min(fmax, ctx.settings.f_hi / 1.12)
    f, G, Gh = retransform(ctx, pad, bay, dampers)
    ks = wr.spectra.band_numbers(fmin, fmax)
    lo, hi = wr.spectra.edges(ks)
    err = np.abs(Gh - G) / np.abs(G)
    med = np.array([np.median(err[(f >= a) & (f < b)]) if np.any((f >= a) & (f < b)) else np.nan
                    for a, b in zip(lo, hi)])
    return wr.spectra.nominal(wr.spectra.centres(ks)), med


def roughness_above_limit(ctx):
    """The roughness level of Table 1's PSD minus the ISO 3095:2013 limit
    (dB) in each band of the limit spectrum (Figure 3(b))."""
    def compute():
        lam, L = wr.Roughness.paper(seed=ctx.settings.seed).level_bands()
        iso = {round(float(v), 5): float(l) for v, l in zip(*wr.Roughness.iso3095_limit())}
        nominal = [round(float(wr.spectra.nominal(v)), 5) for v in lam]
        return np.array([level - iso[v] for v, level in zip(nominal, L) if v in iso])
    return _cached(ctx, ("roughness_above_limit",), compute)


def extrema(track, x, f, G):
    """Resonances (|G| maxima) and anti-resonances (minima) of the point
    receptance at x on the grid f, refined: [(kind, f, |G|)] by frequency."""
    from .figures.common import local_extrema, refine_extremum
    a = np.abs(G)
    peaks, dips = local_extrema(f, a)
    g = lambda fr: abs(complex(track.receptance(x, x, fr)))  # noqa: E731
    out = []
    for idx, maximum, kind in ((peaks, True, "resonance"), (dips, False, "anti-resonance")):
        for i in idx:
            fr, v = refine_extremum(g, f[i - 1], f[i + 1], maximum=maximum)
            out.append((kind, fr, v))
    return sorted(out, key=lambda e: e[1])


def receptance_extrema(ctx, pad, bay, dampers):
    """extrema() of the mid-span point receptance on the report's grid."""
    def compute():
        s = ctx.settings
        t = ctx.track(pad, bay, dampers)
        f = np.geomspace(s.f_lo, s.f_hi, s.receptance_points)
        return extrema(t, bay / 2, f, t.receptance(bay / 2, bay / 2, f))
    return _cached(ctx, ("extrema", pad, bay, dampers), compute)


def resonance_peak(ctx, pad, bay, attr="contact_force", f_lo=20.0, f_hi=100.0, segment_s=0.25):
    """Frequency (Hz) of the largest seed-averaged Welch amplitude of a rough
    run's fluctuation between f_lo and f_hi: the wheel-rail resonance."""
    def compute():
        s = ctx.settings
        power = None
        for seed in s.seeds:
            r = ctx.results[rough_key(ctx, pad, bay, False, None, seed)]
            seg = int(round(segment_s / r.dt))
            f, amp = r.amplitude_spectrum(attr, skip=s.skip, window="hann", segment=seg)
            power = amp ** 2 if power is None else power + amp ** 2
        sel = (f >= f_lo) & (f <= f_hi)
        return float(f[sel][np.argmax(power[sel])]), float(f[1] - f[0])
    return _cached(ctx, ("resonance", pad, bay, attr, f_lo, f_hi), compute)


#: Bands (Hz) of the speed study's attenuation, as in the publication's Figure 18.
SPEED_BANDS = (100.0, 1600.0)


def pp_series(ctx, bay, attr, pad="stiff"):
    """A[seed, speed] at the pinned-pinned band of `bay` over the settings' speeds."""
    def compute():
        cols = []
        for v in ctx.settings.speeds:
            c, A = attenuation_seeds(ctx, pad, bay, attr, v, fmin=SPEED_BANDS[0], fmax=SPEED_BANDS[1])
            cols.append(A[:, pp_index(ctx, c, bay)])
        return np.array(cols).T
    return _cached(ctx, ("pp_series", pad, bay, attr), compute)


def best_speed(ctx, bay, attr, pad="stiff"):
    """(index of the best speed by the seed mean, index of the runner-up,
    mean paired difference, its 90 % half-width, distinguishable?).  The
    seeds are shared by all speeds, so the difference is paired: the best
    speed is distinguishable when the mean difference exceeds the half-width
    of its 90 % Student-t interval."""
    A = pp_series(ctx, bay, attr, pad)
    mean = A.mean(axis=0)
    order = np.argsort(mean)[::-1]
    k = int(order[0])
    k2 = int(order[1]) if order.size > 1 else k
    diff = A[:, k] - A[:, k2]
    n = diff.size
    half = T90.get(n, 1.645) * diff.std(ddof=1) / math.sqrt(n) if n > 1 else float("nan")
    return k, k2, float(diff.mean()), half, bool(diff.mean() > half)


# ---------------------------------------------------------------- discrete defects
#: the track of the defects section (the convergence study's): stiff pad, bay 0.544 m
DEFECT_PAD, DEFECT_BAY = "stiff", 0.544
#: the longest travel step of the defect runs (m): the report's own step
DEFECT_STEP_MAX = 0.002


def defect_step(ctx, speed, bay=DEFECT_BAY):
    """The travel step (m) of a defect run at `speed`: the longest divisor of
    the bay not above min(2 mm, V * defect_dt)."""
    target = min(DEFECT_STEP_MAX, speed * ctx.settings.defect_dt)
    return bay / math.ceil(bay / target * (1 - 1e-12))


def defect_kernel(ctx, pad, bay, dampers, speed, step=None):
    """The kernel of a defect run (memory settings.defect_memory), built once
    per track, speed and step and shared by every defect figure."""
    s = ctx.settings
    # a given step is snapped to the bay's divisor (as the kernel would use
    # it), so that 0.002 and 0.544 / 272 share one kernel
    step = defect_step(ctx, speed, bay) if step is None else bay / round(bay / step)
    return _cached(ctx, ("defect_kernel", pad, bay, dampers, float(speed), float(step)),
                   lambda: wr.kernel(ctx.track(pad, bay, dampers), speed=speed, step=step,
                                     memory=s.defect_memory, f_max=s.f_max,
                                     waves=defect_waves(ctx, pad, bay, dampers, step)))


def defect_waves(ctx, pad, bay, dampers, step):
    """The wr.KernelWaves the defect kernels of one track and step share
    at every speed (the same tables, their speed-independent half once)."""
    s = ctx.settings
    return _cached(ctx, ("defect_waves", pad, bay, dampers, float(step)),
                   lambda: wr.KernelWaves(ctx.track(pad, bay, dampers), step=step,
                                          memory=s.defect_memory, f_max=s.f_max))


def defect_run(ctx, name, pad, bay, dampers, speed, roughness, length, step=None):
    """A cached run over a defect: `name` identifies the excitation (with the
    track, speed and step); roughness is a profile source or an array."""
    k = defect_kernel(ctx, pad, bay, dampers, speed, step)
    return _cached(ctx, ("defect_run", name, pad, bay, dampers, float(speed), float(k.step), length),
                   lambda: wr.simulate(ctx.track(pad, bay, dampers), speed=speed,
                                       roughness=roughness, length=length, kernel=k))


LITERATURE = Path(__file__).resolve().with_name("literature.toml")


def literature():
    """The wider literature's published values (reports/literature.toml)."""
    with open(LITERATURE, "rb") as fh:
        return tomllib.load(fh)


def lumped(ctx, pad=DEFECT_PAD, bay=DEFECT_BAY, dampers=False):
    """The Jenkins lumped track (wr.impactref.lumped_track) of a paper track."""
    return _cached(ctx, ("lumped", pad, bay, dampers),
                   lambda: wr.impactref.lumped_track(ctx.track(pad, bay, dampers)))


def lumped_causal(ctx, pad=DEFECT_PAD, bay=DEFECT_BAY, dampers=False):
    """The lumped track of the causal receptance the defect kernels hold
    (wr.impactref.causal_receptance at settings.defect_memory)."""
    def compute():
        s = ctx.settings
        G = wr.impactref.causal_receptance(ctx.track(pad, bay, dampers), memory=s.defect_memory,
                                        f_max=s.f_max)
        return wr.impactref.lumped_from_receptance(lambda f: complex(G(np.atleast_1d(f))[0]),
                                                wr.Wheel.paper().mass)
    return _cached(ctx, ("lumped_causal", pad, bay, dampers), compute)


def joint_geometry(ctx, speed):
    """(lead, ramp, tail) lengths (m) of the dipped joint (wr.DippedJoint of
    length 2 ramp centred at lead + ramp) at `speed`: level rail, then each
    ramp lasting settings.joint_periods periods of the P2 mode (so that the
    oscillation the ramp's start excites has decayed to a few per cent at
    the joint), then 1.5 periods after the joint."""
    period = 1.0 / lumped(ctx).frequency
    return 0.1, ctx.settings.joint_periods * period * speed, 1.5 * period * speed


#: the time steps (s) of the P1 check: P1 rises and falls within about a
#: quarter of a millisecond, so it needs steps of tens of microseconds
P1_STEPS = (40e-6, 20e-6)
#: the window after the joint where P1 is sought (s): before the P2 peak
P1_WINDOW = 1.5e-3


def p1_study(ctx):
    """P1 of one dipped joint (the largest angle at the middle speed): the
    unfiltered contact-force peak within P1_WINDOW after the joint, at each
    of P1_STEPS, and P2 of the same runs.  [(dt, step, P1 N, P2 N, t of P1 after the joint s)]."""
    def compute():
        s = ctx.settings
        v = s.joint_speeds[len(s.joint_speeds) // 2]
        a = max(s.joint_angles)
        wheel, lt = wr.Wheel.paper(), lumped(ctx)
        lead, ramp, tail = joint_geometry(ctx, v)
        t_joint = (lead + ramp) / v
        out = []
        for dt in P1_STEPS:
            step = DEFECT_BAY / math.ceil(DEFECT_BAY / (v * dt))
            n = int(math.ceil((lead + 2 * ramp + tail) / step))
            r = wr.DippedJoint(a, 2 * ramp, lead + ramp).for_wheel(wheel).sample(0.0, n, step)
            res = defect_run(ctx, f"joint {a:g} P1", DEFECT_PAD, DEFECT_BAY, False, v, r, n * step,
                             step=step)
            idx = np.flatnonzero((res.t >= t_joint) & (res.t <= t_joint + P1_WINDOW))
            q = res.contact_force
            peaks = [i for i in idx[1:-1] if q[i] > q[i - 1] and q[i] >= q[i + 1]]
            i = peaks[0] if peaks else None  # None: the force rises to P2 without a P1 peak
            out.append((res.dt, step, float(q[i]) if i is not None else None,
                        wr.impactref.p2_peak(q, res.dt, t_joint, lt.frequency),
                        float(res.t[i] - t_joint) if i is not None else None))
        return v, a, out
    return _cached(ctx, ("p1_study",), compute)


def p2_study(ctx):
    """The dipped joints of Figure 25: per speed and angle, our P2 (the
    low-passed contact force after the joint, wr.impactref.p2_peak), the P2
    of the formula's own lumped model on the same profile (scipy), and the
    formula with our lumped track and with Jenkins' British Rail track."""
    def compute():
        s = ctx.settings
        lt = lumped(ctx)
        br = literature()["jenkins1974"]
        lt_br = wr.impactref.LumpedTrack(br["track_mass_kg"], br["track_stiffness_n_per_m"],
                                      br["track_damping_n_s_per_m"], float("nan"))
        wheel = wr.Wheel.paper()
        lt_causal = lumped_causal(ctx)
        rows = []
        for v in s.joint_speeds:
            lead, ramp, tail = joint_geometry(ctx, v)
            step = defect_step(ctx, v)
            n = int(math.ceil((lead + 2 * ramp + tail) / step))
            t_joint = (lead + ramp) / v
            for a in s.joint_angles:
                joint = wr.DippedJoint(a, 2 * ramp, lead + ramp).for_wheel(wheel)
                r = joint.sample(0.0, n, step)  # the wheel-centre path (rolled over the V)
                res = defect_run(ctx, f"joint {a:g}", DEFECT_PAD, DEFECT_BAY, False, v, r, n * step)
                # the formula's own model at the middle angle only (each
                # integration costs ~0.3 s; it is within 1 % of the formula at
                # every angle, tests/python/test_impact.py)
                mid = a == s.joint_angles[len(s.joint_angles) // 2]
                q_l = wr.impactref.lumped_response(wheel, r, step, v, lt, rtol=1e-5)[0] if mid else None
                rows.append({
                    "speed": v, "angle": a, "step": step,
                    "ours": wr.impactref.p2_peak(res.contact_force, res.dt, t_joint, lt.frequency),
                    "lumped": (wr.impactref.p2_peak(q_l, step / v, t_joint, lt.frequency)
                               if mid else None),
                    "formula": wr.impactref.jenkins_p2(a, v, wheel, lt),
                    "formula_causal": wr.impactref.jenkins_p2(a, v, wheel, lt_causal),
                    "formula_br": wr.impactref.jenkins_p2(a, v, wheel, lt_br),
                    "lost": int(res.lost_contact_steps)})
        return rows
    return _cached(ctx, ("p2_study",), compute)


def small_dip(ctx, pad):
    """The shallow cosine dip of Figure 25 (1 um deep, 0.5 m long, at
    settings.dip_speed): (t, our fluctuation, the linear solution with the
    causal receptance, with the exact one).  The fluctuation is the run
    minus the smooth run of the same kernel (the sleepers' parametric
    excitation removed)."""
    def compute():
        v = ctx.settings.dip_speed
        step = defect_step(ctx, v)
        n = int(round(2.0 / step))
        r = wr.LocalDip(1e-6, 0.5, 0.85).sample(0.0, n, step)  # 1 um, 0.5 m, from 0.6 m
        track = ctx.track(pad, DEFECT_BAY, False)
        run = defect_run(ctx, "cosine dip 1 um 0.5 m", pad, DEFECT_BAY, False, v, r, n * step)
        base = defect_run(ctx, "smooth", pad, DEFECT_BAY, False, v, None, n * step)
        dq = run.contact_force - base.contact_force
        return (run.t, dq, wr.impactref.linear_force(track, None, r, step, v),
                wr.impactref.linear_force(track, None, r, step, v, causal=False))
    return _cached(ctx, ("small_dip", pad), compute)


#: travel (m) at which the first flat reaches the contact: more than half a
#: revolution, so that whole revolutions centred on the flats fit in the run
FLAT_POSITION = 1.5
#: the worn (rounded) flat is this many times the fresh flat's length, with
#: its depth (wr.WheelFlat shape "rounded")
ROUNDED_FACTOR = 2.0
FLAT_SHAPES = ("sharp", "rounded")


def flat_source(ctx, shape):
    s = ctx.settings
    if shape == "sharp":
        return wr.WheelFlat(s.flat_length, position=FLAT_POSITION)
    return wr.WheelFlat(s.flat_length, shape="rounded", rounded_length=ROUNDED_FACTOR * s.flat_length,
                        position=FLAT_POSITION)


def flat_run(ctx, shape, speed, pad=DEFECT_PAD, dampers=False, step=None):
    """A run over settings.flat_revolutions passages of the flat (the first
    at FLAT_POSITION, the run ending half a revolution after the last)."""
    src = flat_source(ctx, shape)
    length = FLAT_POSITION + (ctx.settings.flat_revolutions - 0.5) * src.period
    return defect_run(ctx, f"flat {shape}", pad, DEFECT_BAY, dampers, speed, src, length, step)


def flat_sweep(ctx, shape):
    """[(speed, step, impact_summary)] of the flat over settings.flat_speeds."""
    return _cached(ctx, ("flat_sweep", shape), lambda: [
        (v, flat_run(ctx, shape, v).step, flat_run(ctx, shape, v).impact_summary())
        for v in ctx.settings.flat_speeds])


def flat_convergence(ctx, shape="sharp"):
    """[(step, dt, impact_summary)] at settings.flat_conv_speed over the steps
    settings.flat_conv_steps (each its own kernel)."""
    v = ctx.settings.flat_conv_speed
    return _cached(ctx, ("flat_conv", shape), lambda: [
        (st, flat_run(ctx, shape, v, step=st).dt, flat_run(ctx, shape, v, step=st).impact_summary())
        for st in ctx.settings.flat_conv_steps])


def flat_lumped(ctx, shape, speed):
    """Peak contact force (N) over the first flat of the wheel on the lumped
    track (wr.impactref.lumped_response, scipy), the same path as input."""
    def compute():
        res = flat_run(ctx, shape, speed)
        src = flat_source(ctx, shape)
        n = int(round((FLAT_POSITION + 0.5 * src.period) / res.step))
        r = src.sample(0.0, n, res.step)
        q, _ = wr.impactref.lumped_response(wr.Wheel.paper(), r, res.step, speed, lumped(ctx),
                                            rtol=1e-6)
        return float(q.max()), int(np.count_nonzero(q == 0))
    return _cached(ctx, ("flat_lumped", shape, speed), compute)


def flat_loss_speed(ctx, shape):
    """The speed (m/s) above which a wheel following the flat's path on a
    rigid rail needs more downward acceleration than its load gives
    (Q0 / M): sharp, the path's curvature 1/R at the flat's edges; rounded,
    the cosine's d/2 (2 pi / L_r)^2 at its centre."""
    w = wr.Wheel.paper()
    g = w.load / w.mass
    src = flat_source(ctx, shape)
    if shape == "sharp":
        return math.sqrt(g * w.radius)
    lr = ROUNDED_FACTOR * ctx.settings.flat_length
    return lr / (2 * math.pi) * math.sqrt(2 * g / src.depth)


def revolution_spectrum(ctx, shape, speed):
    """(f Hz, single-sided amplitude N, f_rev Hz) of the contact force over
    the run's whole revolutions centred on the flats (rectangular window:
    the revolution-periodic part falls on bins settings.flat_revolutions
    apart, up to the mismatch of under one step between a revolution and a
    whole number of steps)."""
    def compute():
        res = flat_run(ctx, shape, speed)
        src = flat_source(ctx, shape)
        revs = ctx.settings.flat_revolutions
        i0 = int(round((FLAT_POSITION - 0.5 * src.period) / res.step))
        n = int(round(revs * src.period / res.step))
        x = res.contact_force[i0:i0 + n]
        amp = 2 * np.abs(np.fft.rfft(x - x.mean())) / n
        return np.fft.rfftfreq(n, res.dt), amp, src.passing_frequency(speed)
    return _cached(ctx, ("rev_spectrum", shape, speed), compute)
