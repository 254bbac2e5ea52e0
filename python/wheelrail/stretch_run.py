"""``wr.simulate(layout, ...)``: one wheel over a finite, non-periodic
stretch in the time domain (wheelrail.stretch, docs/stretch.md), with the
same arguments and the same result type as a run on the periodic track.

    layout = wr.FiniteTrack.from_toml("examples/layouts/hanging_sleeper.toml",
                                      track=wr.Track.paper("stiff", 0.6, damping="causal"))
    res = wr.simulate(layout, speed=40.0, roughness=wr.Roughness.paper(seed=1))
    res.contact_force, res.supports["pad_force"]      # N per step; (max, min) per support

The positions are absolute (the layout's coordinates): the wheel starts at
``x0`` (default 2 m into the stretch) and a rail-borne source is sampled
where the wheel is, so a joint or a dip placed at x = 5 m is met there (a
random wr.Roughness, being stationary, is sampled from its own origin).
"""
from __future__ import annotations

import dataclasses

import numpy as np

from . import checks
from .contact import Result, Wheel, _roughness_array
from .finite import FiniteTrack
from .simulation import simulate
from .stretch import QUANTITIES, Stretch
from .train import TrainResult, _roughness
from .vehicle import Vehicle

DEFAULT_STEP = 0.002         # m of travel per step, as the periodic runs
# the step must keep Newmark's period error (w dt)^2/12 within the 5 % the
# stretch accepts at f_max: w dt <= 0.775, i.e. f_max <= 0.123 / dt
F_MAX_PER_DT = 0.12
F_MAX_DEFAULT = 5000.0       # Hz, as the periodic kernels
END_CLEARANCE = 2.0          # m kept from each end of the stretch by default


@dataclasses.dataclass
class StretchResult(Result):
    """A wr.Result over a finite stretch, plus what the track carries:
    ``supports`` {x, and per quantity (max, min) over the run} for every
    support (pad_force, ballast_force in N, positive in compression; rail,
    sleeper, mass2 in m), and the model's size (``info``)."""

    supports: dict = None
    info: dict = None


@dataclasses.dataclass
class StretchTrainResult(TrainResult):
    """A vehicle's run over a finite stretch: a wr.TrainResult (arrays
    (steps, wheels); x the vehicle's reference point, wheel i at x +
    offsets[i]) plus ``supports`` and ``info`` as in StretchResult."""

    supports: dict = None
    info: dict = None


def _rail_input(roughness, wheel, x0, n, step):
    """The input per step.  A wr.defects source (or sum) is sampled at the
    wheel's absolute positions x0 + (k + 1) step, so it is met where it
    lies; anything else (None, a stationary wr.Roughness, an array) as the
    periodic run takes it."""
    if hasattr(roughness, "for_wheel"):
        sampled = roughness.for_wheel(wheel).sample(x0 + step, n, step)
        return np.ascontiguousarray(sampled, dtype=np.float64)
    return _roughness_array(roughness, n, step, wheel)


@simulate.register(FiniteTrack)
def run(layout, speed: float = 40.0, roughness=None, length=None, step=None,
        wheel: Wheel | None = None, start: str = "static", f_max=None, *, x0=None,
        element=None, vehicle=None, **periodic_only) -> StretchResult:
    """Run one wheel over `length` m of the finite stretch `layout` (a
    wr.FiniteTrack whose laws are causal) at `speed` m/s; see the module
    docstring.  `step` (m, default 2 mm) sets dt = step / speed; `f_max`
    (Hz, default min(5 kHz, 0.12 / dt)) the frequency the elements and the
    step must resolve; `element` the rail element length (m, automatic)."""
    if periodic_only:
        names = ", ".join(sorted(periodic_only))
        raise checks.invalid(f"{names}: a setting of the periodic kernel method, not of a run "
                             f"over a finite stretch (wr.FiniteTrack)")
    if vehicle is not None:
        return _run_vehicle(layout, checks.instance(vehicle, Vehicle, "vehicle"), speed,
                            roughness, length, step, start, f_max, x0, element)
    speed = checks.number(speed, "speed", positive=True, unit="m/s")
    step = checks.number(DEFAULT_STEP if step is None else step, "step", positive=True, unit="m")
    wheel = Wheel.paper() if wheel is None else checks.instance(wheel, Wheel, "wheel")
    dt = step / speed
    f_max = min(F_MAX_DEFAULT, F_MAX_PER_DT / dt) if f_max is None else f_max
    x0 = layout.x_start + END_CLEARANCE if x0 is None else checks.number(x0, "x0", unit="m")
    if length is None:
        length = layout.x_end - END_CLEARANCE - x0
    length = checks.number(length, "length", unit="m")
    n = int(round(length / step))
    if n < 1:
        raise checks.invalid(f"length = {length:g} m: no step of {step:g} m fits between "
                             f"x0 = {x0:g} m and the stretch's end {layout.x_end:g} m")
    if x0 + n * step > layout.x_end:
        raise checks.invalid(f"length = {length:g} m from x0 = {x0:g} m leaves the stretch "
                             f"(it ends at x = {layout.x_end:g} m)")
    r = _rail_input(roughness, wheel, x0, n, step)
    model = Stretch(layout, dt=dt, speed=speed, f_max=f_max, element=element, start=start,
                    wheels=[{"x0": x0, "mass": wheel.mass, "load": wheel.load,
                             "hertz": wheel.hertz}])
    out = model.run(n, r)   # a zero input is a smooth rail
    k = np.arange(1, n + 1)
    envelope = model.envelope()
    supports = {"x": model.support_x.copy(), **{q: envelope[q] for q in QUANTITIES}}
    info = model.info()
    return StretchResult(t=k * dt, x=x0 + k * step, contact_force=out["force"][:, 0],
                         rail_displacement=out["rail"][:, 0],
                         wheel_displacement=out["wheel"][:, 0],
                         roughness=r, dt=dt, step=step,
                         speed=speed, lost_contact_steps=int(info["lost_steps"]), start=start,
                         track=layout, flags=int(out["flags"]), wheel=wheel,
                         supports=supports, info=info)


def _lost_per_wheel(force):
    """Steps in which each wheel's contact force is zero: the stretch counts
    steps in which any wheel is off the rail (its `lost_steps`), the result
    reports them wheel by wheel, as the periodic several-wheel run does."""
    return np.count_nonzero(force == 0, axis=0).astype(np.int64)


def _run_vehicle(layout, vehicle, speed, roughness, length, step, start, f_max, x0, element):
    """A vehicle's wheels over the stretch: x0 is the vehicle's reference
    point (its offset 0; default: its rearmost wheel 2 m into the stretch)."""
    speed = checks.number(speed, "speed", positive=True, unit="m/s")
    step = checks.number(DEFAULT_STEP if step is None else step, "step", positive=True, unit="m")
    lo, hi = min(vehicle.offsets), max(vehicle.offsets)
    dt = step / speed
    f_max = min(F_MAX_DEFAULT, F_MAX_PER_DT / dt) if f_max is None else f_max
    x0 = layout.x_start + END_CLEARANCE - lo if x0 is None else checks.number(x0, "x0", unit="m")
    if length is None:
        length = layout.x_end - END_CLEARANCE - hi - x0
    length = checks.number(length, "length", unit="m")
    n = int(round(length / step))
    if n < 1 or x0 + lo < layout.x_start or x0 + hi + n * step > layout.x_end:
        raise checks.invalid(f"length = {length:g} m from x0 = {x0:g} m: the vehicle (wheels "
                             f"at {lo:g} .. {hi:g} m from x0) must stay on the stretch "
                             f"[{layout.x_start:g}, {layout.x_end:g}] m")
    r = np.ascontiguousarray(_roughness(roughness, None, n, step, vehicle, Wheel()))
    model = Stretch(layout, dt=dt, speed=speed, f_max=f_max, element=element, start=start,
                    wheels=[{"x0": x0 + a} for a in vehicle.offsets], vehicle=vehicle)
    out = model.run(n, r)
    k = np.arange(1, n + 1)
    envelope = model.envelope()
    info = model.info()
    supports = {"x": model.support_x.copy(), **{q: envelope[q] for q in QUANTITIES}}
    return StretchTrainResult(t=k * dt, x=x0 + k * step, contact_force=out["force"],
                              rail_displacement=out["rail"], wheel_displacement=out["wheel"],
                              roughness=r, dt=dt, step=step, speed=speed, vehicle=vehicle,
                              static_loads=vehicle.static_loads(), start=start, track=layout,
                              lost_contact_steps=_lost_per_wheel(out["force"]),
                              flags=int(out["flags"]), supports=supports, info=info)
