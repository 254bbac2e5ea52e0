"""Plausible mistakes on the Python API that used to give a silent wrong
answer, a traceback or an impossible result: each now a typed error (or a
named warning) with the numbers."""
import warnings

import numpy as np
import pytest

import wheelrail as wr
from wheelrail import multiwheel_linear as ml
from wheelrail.vehicle import Vehicle

SMALL = dict(f_max=2000.0)


def test_a_memory_typed_in_ms_as_s_warns_with_the_static_sum():
    track = wr.Track.paper()
    with pytest.warns(wr.errors.ShortMemoryWarning,
                      match=r"memory = 0.001 s at speed = 60 m/s is too short: the kernel's static "
                            r"sum is 0.3\d+ of the static receptance G\(0\)"):
        wr.kernel(track, memory=1e-3, **SMALL)
    with warnings.catch_warnings():
        warnings.simplefilter("error", wr.errors.ShortMemoryWarning)
        k = wr.kernel(track, memory=0.02, **SMALL)  # converged within 1 %: no warning
        # above the critical speed (236 m/s) the moving deflection is no static one:
        # not compared (the sum is about 0 there)
        wr.kernel(track, speed=1500.0, memory=0.004, f_max=3000.0)
    g0 = track.receptance(0.0, 0.0, [0.0])[0].real
    # converged: 1 up to the moving-load amplification (1.0 to 1.2 seen)
    assert 0.95 < k.static_sum[0] / g0 < 1.25


def test_a_short_memory_warns_in_a_vehicle_run_too():
    with pytest.warns(wr.errors.ShortMemoryWarning, match="memory = 0.001 s"):
        wr.train.KernelSet(wr.Track.paper(), [0.0, 2.5], memory=1e-3, **SMALL)


def test_linear_solution_refuses_tables_of_fewer_wheels():
    K = np.full((4, 10), 1e-10)
    two = {(0, 0): (0, K), (1, 1): (0, K), (0, 1): (5, K), (1, 0): (5, K)}
    four = Vehicle.wheels([0.0, 2.5, 10.0, 12.5])
    with pytest.raises(wr.WrValueError, match=r"no own table \(i, i\) for wheel\(s\) \[2, 3\]: "
                                              r"the tables are of 2 wheel\(s\), the vehicle has 4"):
        ml.solve(two, four, 60.0, [100.0], dt=1e-4)
    with pytest.raises(wr.WrValueError, match=r"key \(0, 7\)"):
        ml.solve({**two, (0, 7): (0, K)}, Vehicle.wheels([0.0, 2.5]), 60.0, [100.0], dt=1e-4)


def test_vehicle_default_step_divides_the_bay_and_the_offsets_at_1_m_per_s():
    track, bogie = wr.Track.paper(), Vehicle.bogie()
    step = wr.train.default_step(track, bogie, 1.0)
    assert step <= 0.002
    for length in (track.bay, 2.5):
        assert length / step == pytest.approx(round(length / step), abs=1e-6)
    res = wr.simulate(track, vehicle=bogie, speed=1.0, length=4 * step, memory=0.05, **SMALL)
    assert res.step == step and np.all(res.contact_force > 0)


@pytest.mark.parametrize("call,error,match", [
    (lambda: wr.simulate(wr.Track.paper(), speed=1e308, length=0.6), wr.WrMemoryError,
     "speed = 1e\\+308 m/s"),
    (lambda: wr.kernel(wr.Track.paper(), speed=1e308), wr.WrMemoryError, "speed = 1e\\+308"),
    (lambda: wr.set_memory_limit(10 ** 400), wr.WrValueError, "integer of 401 digits: too large"),
])
def test_huge_numbers_are_refused_without_overflow_error(call, error, match):
    with pytest.raises(error, match=match):
        call()


@pytest.mark.parametrize("build,match", [
    (lambda: Vehicle.wheels([0.0, 0.002]), r"0.002 m apart, closer than 0.3 m"),
    (lambda: Vehicle(mass=[[1000 + 5j]], damping=[[0.0]], stiffness=[[0.0]], force=[1e4],
                     dofs=["w"], wheel_dofs=[0], offsets=[0.0]), "mass: complex entries"),
    (lambda: Vehicle.bogie().receptance([np.nan]), r"f_hz\[0\] = nan"),
    (lambda: Vehicle.bogie().receptance([-5.0]), r"f_hz\[0\] = -5.0"),
    # a body pulled up by 100 kN more than its weight lifts the wheel under it
    (lambda: Vehicle(mass=np.diag([1000.0, 100.0]), damping=np.zeros((2, 2)),
                     stiffness=[[1e6, -1e6], [-1e6, 1e6]], force=[-1e5, 3e4], dofs=["b", "w"],
                     wheel_dofs=[1], offsets=[0.0]).static_loads(),
     r"wheel 0 \(dof 'w'\) would carry -7e\+04 N: .* lift it off the rail"),
])
def test_impossible_vehicles_are_refused(build, match):
    with pytest.raises(wr.WrValueError, match=match):
        build()


def test_summary_refuses_a_skip_beyond_the_run():
    res = wr.simulate(wr.Track.paper(), length=0.3, memory=0.02, **SMALL)
    with pytest.raises(wr.WrValueError, match=r"skip = 1e\+06 s: the run lasts 0.005 s"):
        res.summary(skip=1e6)
    assert np.isfinite(res.summary(skip=0.004)["contact_force_rms_n"])


def test_a_failing_sweep_case_is_named_and_the_others_run():
    t = wr.Track.paper()
    ok = wr.Case(t, length=0.3, memory=0.02, **SMALL)
    bad = ok.replace(step=0.0021, label="odd step")
    with pytest.raises(wr.SweepError, match=r"1 of 3 sweep cases failed.*cases\[1\] \(.*\[odd "
                                            r"step\]\): WrValueError: step = 0.0021 m") as info:
        wr.sweep([ok, bad, ok.replace(speed=50.0)], workers=1)
    kinds = [type(r) for r in info.value.results]
    assert kinds == [wr.CaseResult, wr.CaseFailure, wr.CaseResult]
    assert info.value.failures[0].index == 1
    assert info.value.results[2].speed == 50.0
