"""The runs and analyses of the several-wheels section:
one wheel, a two-axle bogie and two bogies under a car body on the stiff-
and soft-pad tracks (bay 0.544 m) without and with dampers, at the main
speed on the random roughness (seed ``settings.seed``), and the linear
frequency-domain solution on the same kernel tables
(wheelrail.multiwheel_linear, discrete version).

Cost: one kernel set per track (the two bogies' four wheels; the bogie's
and the single wheels' tables are its subsets, since a table depends on
the offsets only through their difference), at a 4 mm step and a 5 kHz
grid (the section's resolution: the 1600 Hz band is 40 steps per period
and far below the grid limit), then 2 + 4 + 4 runs per track.
"""
from __future__ import annotations

import time

import numpy as np

import wheelrail as wr
from wheelrail import multiwheel_linear as ml
from wheelrail.train import KernelSet
from wheelrail.train import simulate as simulate_train

PADS = ("stiff", "soft")
BAY = 0.544
#: the section's step (m) and grid limit (Hz), or the settings' when coarser
STEP, F_MAX = 0.004, 5000.0
SPACING, BOGIE_DISTANCE = 2.5, 19.0  # m, the builders' defaults
CONFIGS = ("one wheel", "bogie", "two bogies")
#: frequencies per band of the linear solution's band integrals (log-spaced)
LINES_PER_BAND = 24
#: highest frequency of the passivity margin (Hz): the discrete tables'
#: z-transform departs from the continuous receptance as (w dt)^2 / 12,
#: 4 % at 1.25 kHz with the section's 4 mm step at 60 m/s
MARGIN_F_MAX = 1250.0


def resolution(s):
    """(step m, f_max Hz, memory s) of the section's runs."""
    return max(STEP, s.step), min(F_MAX, s.f_max), s.memory


def _on_grid(a, step):
    return round(a / step) * step


def vehicles(s):
    """{config: wr.Vehicle}: the publication's wheel; a bogie; two bogies
    under a car body (each wheel loaded 70 kN); offsets on the step grid."""
    step = resolution(s)[0]
    a, d = _on_grid(SPACING, step), _on_grid(BOGIE_DISTANCE, step)
    return {"one wheel": wr.Vehicle.wheels([0.0]), "bogie": wr.Vehicle.bogie(spacing=a),
            "two bogies": wr.Vehicle.two_bogies(spacing=a, bogie_distance=d, car_body=True)}


def wheel_label(config, vehicle, i):
    if config == "one wheel":
        return "one wheel"
    return f"{config}, {'leading' if i == vehicle.leading else 'trailing'}"


def shown_wheels(vehicle):
    """The leading and trailing wheels (indices)."""
    return (vehicle.leading,) if vehicle.n_wheels == 1 else (vehicle.leading, vehicle.trailing)


def _subset(ks, wheels):
    tabs = {(a, b): ks.table(i, j) for a, i in enumerate(wheels) for b, j in enumerate(wheels)}
    tabs = {k: v for k, v in tabs.items() if v[1].shape[1]}
    return KernelSet.from_tables(tabs, [ks.offsets[i] for i in wheels], ks.dt, ks.step)


def runs(ctx):
    """{(pad, dampers): data} with data = {"sets": {config: KernelSet},
    "runs": {config: TrainResult}, "single": [TrainResult per wheel of the
    two bogies: the one wheel on that wheel's roughness], "times": ...};
    cached on the context."""
    if "multiwheel" in ctx.cache:
        return ctx.cache["multiwheel"]
    s = ctx.settings
    step, f_max, memory = resolution(s)
    veh = vehicles(s)
    four = veh["two bogies"]
    rough = roughness(ctx)
    out = {}
    for pad in PADS:
        for d in (False, True):
            track = ctx.track(pad, BAY, d)
            t0 = time.perf_counter()
            ks = KernelSet(track, four.offsets, speed=s.speed, step=step, memory=memory,
                           f_max=f_max)
            t_set = time.perf_counter() - t0
            sets = {"two bogies": ks, "bogie": _subset(ks, [0, 1]), "one wheel": _subset(ks, [0])}
            t1 = time.perf_counter()
            res = {c: simulate_train(track, veh[c], speed=s.speed, roughness=rough,
                                     length=s.rough_length, kernel_set=sets[c])
                   for c in CONFIGS}
            r4 = res["two bogies"].roughness
            single = [res["one wheel"]] + [
                simulate_train(track, veh["one wheel"], speed=s.speed, roughness=r4[:, i],
                               length=s.rough_length, kernel_set=sets["one wheel"])
                for i in range(1, four.n_wheels)]
            out[(pad, d)] = {"sets": sets, "runs": res, "single": single, "track": track,
                             "times": (t_set, time.perf_counter() - t1)}
            if any(unstable(ctx, out[(pad, d)], c) for c in CONFIGS[1:]):
                out[(pad, d)]["causal"] = _causal_bogie(ctx, track, veh, rough)
    ctx.cache["multiwheel"] = out
    return out


def _causal_bogie(ctx, track, veh, rough):
    """The bogie and the single wheel on causal tables (KernelSet causal=True),
    for a track where the truncated tables' runs are unstable."""
    s = ctx.settings
    step, f_max, memory = resolution(s)
    t0 = time.perf_counter()
    ks = KernelSet(track, veh["bogie"].offsets, speed=s.speed, step=step, memory=memory,
                   f_max=f_max, causal=True)
    sets = {"bogie": ks, "one wheel": _subset(ks, [0])}
    res = {c: simulate_train(track, veh[c], speed=s.speed, roughness=rough,
                             length=s.rough_length, kernel_set=sets[c])
           for c in ("one wheel", "bogie")}
    single = [res["one wheel"], simulate_train(
        track, veh["one wheel"], speed=s.speed, roughness=res["bogie"].roughness[:, 1],
        length=s.rough_length, kernel_set=sets["one wheel"])]
    return {"sets": sets, "runs": res, "single": single, "track": track,
            "times": (time.perf_counter() - t0, 0.0)}


def _bands(s, run, i, attr):
    return run.wheel(i).third_octave(attr, skip=s.skip, window=s.window, segment=s.segment)


def bands(ctx, run, i, attr):
    """(centres, mean square) of wheel i of a run after the start-up."""
    return _bands(ctx.settings, run, i, attr)


def single_for(data, config, i):
    """The one-wheel run on the roughness wheel i of `config` meets."""
    return data["single"][i]  # the bogie's wheels are the two bogies' first two


def effect(ctx, data, config, i, attr):
    """(centres, dB): the interaction effect on wheel i of `config`, 10
    log10 of its band mean square over the one wheel's on the same roughness."""
    c, ms = bands(ctx, data["runs"][config], i, attr)
    _, one = bands(ctx, single_for(data, config, i), 0, attr)
    return c, 10 * np.log10(ms / one)


def linear_solution(ctx, data, config, centres, vehicle=None):
    """The linear discrete solution of `config` (or of `vehicle` on its
    tables) on LINES_PER_BAND log-spaced lines per band: (edges, f, sol)."""
    veh = vehicle or data["runs"][config].vehicle
    key = ("multiwheel-linear", id(data), config, veh.name)
    if key not in ctx.cache:
        ks = data["sets"][config]
        lo, hi = wr.spectra.edges(wr.spectra.band_numbers(centres[0], centres[-1]))
        f = np.concatenate([np.geomspace(a, b, LINES_PER_BAND) for a, b in zip(lo, hi)])
        ctx.cache[key] = ((lo, hi), ml.solve(ks.tables(), veh, ctx.settings.speed, f, dt=ks.dt))
    return ctx.cache[key]


def linear_bands(ctx, data, config, attr, centres, vehicle=None):
    """Mean square per band (array (bands, N)) of the linear discrete
    solution on the same tables: the band integral of |T|^2 S(Omega)."""
    key = ("multiwheel-bands", id(data), config, (vehicle or data["runs"][config].vehicle).name,
           attr)
    if key not in ctx.cache:
        (lo, hi), sol = linear_solution(ctx, data, config, centres, vehicle)
        ctx.cache[key] = np.array([sol.mean_square(attr, roughness(ctx), a * (1 - 1e-12),
                                                   b * (1 + 1e-12)) for a, b in zip(lo, hi)])
    return ctx.cache[key]


class SampledOnce:
    """A wr.Roughness whose profiles are sampled once per (x0, n, step):
    the section's four tracks run the same vehicles at one step, so they
    meet the same profiles, and sampling one costs about a run.  The
    arrays are those of Roughness.sample (the same call); everything else
    is the roughness's own."""

    def __init__(self, rough):
        self._rough, self._memo = rough, {}

    def sample(self, x0, n, *step):
        key = (float(x0), int(n), *(float(v) for v in step))
        if key not in self._memo:
            self._memo[key] = self._rough.sample(x0, n, *step)
        return self._memo[key].copy()  # the caller's own, as Roughness.sample gives

    def __getattr__(self, name):
        return getattr(self._rough, name)


def roughness(ctx):
    """The section's roughness (seed settings.seed), built once."""
    if "multiwheel-roughness" not in ctx.cache:
        ctx.cache["multiwheel-roughness"] = SampledOnce(wr.Roughness.paper(seed=ctx.settings.seed))
    return ctx.cache["multiwheel-roughness"]


def linear_effect(ctx, data, config, i, attr, centres):
    """The interaction effect of the linear solution (dB per band)."""
    multi = linear_bands(ctx, data, config, attr, centres)[:, i]
    one = linear_bands(ctx, data, "one wheel", attr, centres)[:, 0]
    return 10 * np.log10(multi / one)


def decay_per_wavelength(track, centres):
    """(decay dB/m, wavelength m) of the propagating Bloch wave, averaged
    over each band's lines (wr.decay.propagation); no wavelength (nan) for
    a band not wholly in a pass band."""
    lo, hi = wr.spectra.edges(wr.spectra.band_numbers(centres[0], centres[-1]))
    dec, lam = [], []
    for fl, fh in zip(lo, hi):
        p = track.propagation(np.geomspace(fl, fh, 16))
        dec.append(float(np.mean(p.decay_db_per_m[:, 0])))
        k = float(np.mean(p.phase_rad[:, 0])) / track.bay  # rad/m
        # below the cut-on the wave does not propagate: no wavelength
        lam.append(2 * np.pi / k if np.all(p.pass_band) and k > 0 else np.nan)
    return np.array(dec), np.array(lam)


def suspension_effect(ctx, data, config, attr, centres):
    """The largest |10 log10| per band (dB) between the linear solution of
    `config` and of rigid wheels (the publication's) at the same offsets:
    how much of the interaction effect is the suspension's."""
    veh = data["runs"][config].vehicle
    a = linear_bands(ctx, data, config, attr, centres)
    b = linear_bands(ctx, data, config, attr, centres, wr.Vehicle.wheels(veh.offsets))
    return float(np.max(np.abs(10 * np.log10(a / b))))


def growth(run, skip):
    """RMS of the contact force in the last quarter of a run over that in
    the quarter after the start-up (max over the wheels): about 1 for a
    stationary random response, large for a growing oscillation."""
    q = run.contact_force[int(np.ceil(skip / run.dt)):]
    n = q.shape[0] // 4
    return float(np.max(q[-n:].std(axis=0) / q[:n].std(axis=0)))


#: a run is unstable when its contact force's RMS grows by more than this
#: from its first to its last quarter, or exceeds the single wheel's on the
#: same roughness by more than this (a limit cycle reached early); stable
#: runs stay within a few dB of the single wheel (Figure 27)
GROWTH_LIMIT = 2.0


def rms_ratio(ctx, data, config):
    """Largest RMS contact force of a wheel over the single wheel's on its roughness."""
    run, sl = data["runs"][config], slice(int(np.ceil(ctx.settings.skip / data["runs"][config].dt)),
                                         None)
    return max(float(run.contact_force[sl, i].std() / data["single"][i].contact_force[sl, 0].std())
               for i in range(run.n_wheels))


def unstable(ctx, data, config):
    return (growth(data["runs"][config], ctx.settings.skip) > GROWTH_LIMIT
            or rms_ratio(ctx, data, config) > GROWTH_LIMIT)


def rail_margin(ctx, data, centres):
    """(f, margin / |A_00|) of the bogie's discrete rail receptance (cached:
    the figure and the differences section ask for the same)."""
    ks = data["sets"]["bogie"]
    f = np.geomspace(centres[0] / 1.12, min(centres[-1] * 1.12, MARGIN_F_MAX), 400)
    key = ("multiwheel-margin", id(ks), f.tobytes())
    if key not in ctx.cache:
        A = ml.rail_from_tables(ks.tables(), 2, ks.dt, f)
        ctx.cache[key] = (ks, f, ml.passivity_margin(A) / np.abs(A[:, 0, 0]))  # ks kept: its id stays its own
    return ctx.cache[key][1].copy(), ctx.cache[key][2].copy()


#: the refinement of the section's convergence check: step halved, grid doubled
REFINE = 2.0


def _fine_effect(s, pad, dampers):
    """A pool task (settings in, numbers out): the bogie's interaction
    effect on its leading wheel at REFINE times the section's resolution:
    (centres, dB, (step, f_max))."""
    step, f_max, memory = resolution(s)
    veh = vehicles(s)
    track = wr.Track.paper(pad=pad, bay=BAY, dampers=dampers)
    lead = veh["bogie"].leading
    fine_step, fine_f = step / REFINE, f_max * REFINE
    ks = KernelSet(track, veh["bogie"].offsets, speed=s.speed, step=fine_step, memory=memory,
                   f_max=fine_f)
    rough = wr.Roughness.paper(seed=s.seed)
    two = simulate_train(track, veh["bogie"], speed=s.speed, roughness=rough,
                         length=s.rough_length, kernel_set=ks)
    one = simulate_train(track, veh["one wheel"], speed=s.speed, roughness=rough,
                         length=s.rough_length, kernel_set=_subset(ks, [0]))
    c, ms = _bands(s, two, lead, "contact_force")
    _, ms1 = _bands(s, one, 0, "contact_force")
    return c, 10 * np.log10(ms / ms1), (fine_step, fine_f)


def start_convergence(ctx, pad="stiff", dampers=True):
    """Start the refined runs of convergence() (on the report's pool, if any)."""
    return ctx.background(("multiwheel-fine", pad, dampers), _fine_effect, ctx.settings, pad,
                          dampers)


def convergence(ctx, pad="stiff", dampers=True):
    """The bogie's interaction effect on its leading wheel's contact force
    per band at the section's resolution and at REFINE times finer step and
    higher grid limit (the one-wheel reference refined alike), on a track
    where the bogie is stable: (centres, effect coarse dB, effect fine dB,
    (step, f_max) coarse, (step, f_max) fine)."""
    def compute():
        s = ctx.settings
        step, f_max, _ = resolution(s)
        data = runs(ctx)[(pad, dampers)]
        c, coarse = effect(ctx, data, "bogie", vehicles(s)["bogie"].leading, "contact_force")
        _, fine, refined = start_convergence(ctx, pad, dampers).result()
        return c, coarse, fine, (step, f_max), refined
    key = ("multiwheel-convergence", pad, dampers)
    if key not in ctx.cache:
        ctx.cache[key] = compute()
    return ctx.cache[key]
