"""The time-domain stretch (wheelrail.stretch) against references that are
not time-stepping models: a constant load crossing a step in the
foundation stiffness against the sine-series solution of the
Euler-Bernoulli beam on a Kelvin foundation (wheelrail.moving_load_step,
docs/stretch_validation.md), and a transition zone (ballast x4 over 10 m)
against the frequency-domain finite solver's statics, with the support
forces' growth with speed."""
import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest

import wheelrail as wr
from wheelrail.moving_load_beam import Beam
from wheelrail.moving_load_step import stiffness_step_response
from wheelrail.stretch import Stretch

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from reports.figures import stretch_cases as sc  # noqa: E402  (the report's transition)

SPACING = 0.1            # m: discrete springs standing for the smeared foundation
K_SOFT, K_STIFF = 50e6, 200e6   # N/m^2, the step reference's case
DAMPING = 5e4            # N s/m^2, uniform (the series needs it so)
LOAD = 1e5               # N


def _euler_bernoulli_rail():
    """The paper's rail with EI and rho A kept, the shear stiffness 5000 x
    and the rotary inertia 50 x smaller: an Euler-Bernoulli beam to the
    reference's accuracy (kappa G A / (EI beta^2) ~ 1e6)."""
    r = wr.Rail.paper()
    return dataclasses.replace(r, G=100 * r.G, rho=r.rho / 50, area=50 * r.area, eta=0.0)


def _springs(x0, x1, k):
    """Springs of k * SPACING every SPACING m, each at the middle of the
    strip it stands for, so that the smeared step sits at x = 0."""
    law = wr.Law.viscous(DAMPING * SPACING)
    return [wr.Attachment.spring(x, k * SPACING, 0.0).with_law("", law)
            for x in np.arange(x0 + SPACING / 2, x1 - 1e-9, SPACING)]


@pytest.fixture(scope="module")
def step_layout():
    rail = _euler_bernoulli_rail()
    # pinned ends 10 m beyond the travel: the damping (decay 1/(2.4 ms)) has
    # removed what the start sends there before it comes back
    atts = _springs(-14.0, 0.0, K_SOFT) + _springs(0.0, 14.0, K_STIFF)
    return rail, wr.FiniteTrack(rail, atts, -14.0, 14.0, left="pinned", right="pinned")


@pytest.mark.parametrize("speed, tol", [(100.0, 3e-3), (400.0, 3e-3)])
def test_constant_load_over_a_stiffness_step_is_the_series_solution(step_layout, speed, tol):
    """A light wheel (0.2 kg: its inertia force m V^2 w'' stays below
    0.3 % of the load at 400 m/s) is a constant load; the rail under it,
    over +-4 m of the step, against the series.  Measured: 9e-4 of the
    peak deflection at 100 m/s, 8e-4 at 400 m/s (0.05 m elements, 2 mm
    steps); the springs' ripple is (beta d)^4 ~ 1e-4 of it.  At 400 m/s the
    dynamics change the deflection by 22 % of the peak against a slow load,
    so the tolerance resolves them a hundred times over."""
    rail, layout = step_layout
    step, x0 = 0.002, -8.0
    n = int(round(14.0 / step))
    dt = step / speed
    model = Stretch(layout, dt=dt, speed=speed, f_max=min(2000.0, 0.12 / dt), element=0.05,
                    wheels=[{"x0": x0, "mass": 0.2, "load": LOAD}])
    out = model.run(n)
    x = x0 + step * np.arange(1, n + 1)
    sel = np.flatnonzero((x > -4.0) & (x < 4.0))[::10]
    beam = Beam(rail.E * rail.second_moment, rail.rho * rail.area)
    ref = stiffness_step_response(x[sel], beam, K_SOFT, K_STIFF, DAMPING, speed, load=LOAD)
    peak = ref.deflection.max()
    assert np.abs(out["rail"][sel, 0] - ref.deflection).max() < tol * peak
    assert np.abs(out["force"][:, 0] - LOAD).max() < 0.005 * LOAD   # a constant load
    if speed == 400.0:  # the check is not blind to the speed
        slow = stiffness_step_response(x[sel], beam, K_SOFT, K_STIFF, DAMPING, 5.0, load=LOAD)
        assert np.abs(slow.deflection - ref.deflection).max() > 50 * tol * peak


@pytest.fixture(scope="module")
def transition():
    return {v: sc.transition_run(v) for v in (10.0, 40.0, 80.0)}, sc.transition_static()


def _at_sleepers(run, static, name):
    idx = [int(np.argmin(np.abs(run["x"] - x))) for x in static["x"]]
    return run[name][idx]


def test_slow_wheel_over_the_transition_loads_the_supports_as_the_static_solver(transition):
    """At 10 m/s the ballast and pad forces each sleeper carries are the
    frequency-domain finite solver's static ones with the load on it
    (measured 1.8-2.4 % above: the causal laws' relaxation, their slowest
    time 16 ms, is not yet complete while the wheel is over a sleeper)."""
    runs, static = transition
    passed = static["x"] >= -2.4          # the sleepers the wheel passed whole
    for name in ("ballast_force", "pad_force"):
        ratio = _at_sleepers(runs[10.0], static, name)[passed] / static[name][passed]
        assert np.all((ratio > 1.0) & (ratio < 1.035)), (name, ratio)
    # the transition itself: the static share of the stiff side is larger
    assert static["ballast_force"][-1] > 1.2 * static["ballast_force"][0]


def test_transition_support_and_contact_forces_grow_with_speed(transition):
    runs, static = transition
    zone = (static["x"] >= 0.0) & (static["x"] <= 10.3)
    peak = {v: _at_sleepers(r, static, "ballast_force")[zone].max() for v, r in runs.items()}
    dyn = {v: (_at_sleepers(r, static, "ballast_force")[zone] / static["ballast_force"][zone]).max()
           for v, r in runs.items()}
    q = {v: r["q_max"] for v, r in runs.items()}
    assert peak[10.0] < peak[40.0] < peak[80.0]
    assert dyn[80.0] > 1.15            # measured 1.34 (1.02 at 10 m/s)
    assert q[10.0] < q[40.0] < q[80.0]
    assert q[80.0] > 1.04 * wr.Wheel.paper().load   # measured 74.5 kN on 70 kN
