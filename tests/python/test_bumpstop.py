"""Bump stops on a vehicle (Vehicle.with_bump_stops, the C bump-stop
vehicle behind the stepper's vehicle interface): the linear vehicle when
the stops are never reached (bit for bit), a different but finite run when
they close, statics that still carry the weight, and the argument checks."""
import numpy as np
import pytest

import wheelrail as wr
from wheelrail.train import KernelSet
from wheelrail.vehicle import BumpStop, Vehicle

FAST = dict(step=0.002, memory=0.01, f_max=5000.0)


@pytest.fixture(scope="module")
def setup():
    track = wr.Track.paper()
    veh = Vehicle.bogie()
    return track, veh, KernelSet(track, veh.offsets, **FAST), wr.Roughness.paper(seed=3)


def _run(setup, veh):
    track, _, ks, rough = setup
    return wr.simulate(track, vehicle=veh, roughness=rough, length=3.0, kernel_set=ks)


def test_stops_never_reached_are_the_linear_vehicle(setup):
    veh = setup[1]
    far = veh.with_bump_stops([("bogie bounce", "wheel 0", 1.0, 1e7),
                               ("bogie bounce", "wheel 1", 1.0, 1e7)])
    a, b = _run(setup, veh), _run(setup, far)
    assert np.array_equal(a.contact_force, b.contact_force)
    assert np.array_equal(a.wheel_displacement, b.wheel_displacement)


def test_closed_stops_change_the_run_and_keep_the_statics(setup):
    veh = setup[1]
    # the frame sinks (bogie load / primary springs) below the wheels; a
    # stop with a gap of half that closes under the static load
    x = np.linalg.solve(veh.stiffness[2:, 2:], veh.force[2:])
    gap = 0.5 * x[0]
    stiff = veh.with_bump_stops([(2, 0, gap, 5e6), (2, 1, gap, 5e6)])
    a, b = _run(setup, veh), _run(setup, stiff)
    assert np.all(np.isfinite(b.contact_force))
    weight = veh.force.sum()
    # the loads carry the whole weight (each within the sleeper-phase load transfer)
    assert b.static_loads.sum() == pytest.approx(weight, rel=1e-9)
    assert not np.array_equal(a.contact_force, b.contact_force)


def test_bump_stop_arguments():
    veh = Vehicle.bogie()
    assert veh.with_bump_stops([("bogie bounce", None, 0.01, 1e6)]).bump_stops == (
        BumpStop(2, -1, 0.01, 1e6),)
    for bad, text in [([(0, 0, 0.01, 1e6)], "dof_a = dof_b"),
                      ([("nope", 0, 0.01, 1e6)], "'nope': not a dof"),
                      ([(2, 0, -0.01, 1e6)], "gap"),
                      ([(2, 0, 0.01, 0.0)], "stiffness"),
                      ([(2, 0, 0.01)], "expected (dof_a"),
                      ([(2, 0, 0.01, 1e6)] * 5, "at most 4")]:
        with pytest.raises(wr.errors.WrError, match=text.replace("(", r"\(")):
            veh.with_bump_stops(bad)
