"""The excitation sources from Python: sums, the wheel radius, simulate,
bad input (one message naming the field per bad value), measured CSVs."""
import math

import numpy as np
import pytest

import wheelrail as wr


def test_sources_add_and_are_deterministic(rough):
    f = wr.WheelFlat(0.03, position=0.4)
    j = wr.DippedJoint(0.01, 0.5, position=2.0)
    d = wr.LocalDip(1e-4, 0.05, position=3.0)
    total = f + j + d + rough
    assert isinstance(total, wr.SourceSum) and len(total.parts) == 4
    a = total.sample(0.0, 2000, 0.002)
    b = f.sample(0.0, 2000, 0.002) + j.sample(0.0, 2000, 0.002) + d.sample(0.0, 2000, 0.002) \
        + rough.sample(0.0, 2000, 0.002)
    assert np.max(np.abs(a - b)) < 1e-18
    assert np.array_equal(a, (f + j + d + rough).sample(0.0, 2000, 0.002))   # bit for bit
    assert np.array_equal((rough + f).sample(0, 100, 0.002), (f + rough).sample(0, 100, 0.002))
    s = sum([f, j, d])
    assert np.array_equal(s.sample(0, 500, 0.01), (f + j + d).sample(0, 500, 0.01))
    assert f.sample(0, 0, 0.002).size == 0


def test_wheel_radius_default_and_binding():
    assert wr.Wheel().radius == 0.46 == wr.defects.WHEEL_RADIUS
    with pytest.raises(wr.WrValueError, match="wheel radius = -1.0"):
        wr.Wheel(radius=-1.0)
    f = wr.WheelFlat(0.05)
    big = f.for_wheel(wr.Wheel(radius=0.5))
    assert big.effective_radius == 0.5 and big.depth == pytest.approx(0.5 - math.sqrt(0.25 - 0.05**2 / 4))
    assert f.for_wheel(wr.Wheel()) is f
    with pytest.raises(wr.WrValueError, match="radius = 0.45 m differs from the run's wheel radius"):
        wr.WheelFlat(0.05, radius=0.45).for_wheel(wr.Wheel())
    # rail sources that are not rolled do not care
    raw = wr.DippedJoint(0.01, 0.5, rolled=False)
    assert raw.for_wheel(wr.Wheel(radius=0.3)) is raw


@pytest.mark.parametrize("make, needle", [
    (lambda: wr.WheelFlat(-0.05), "flat: length = -0.05 m: must be positive"),
    (lambda: wr.WheelFlat(0.0), "flat: length = 0.0 m: must be positive"),
    (lambda: wr.WheelFlat(float("nan")), "flat: length = nan m: must be finite"),
    (lambda: wr.WheelFlat(1.0), "flat: length = 1 m: too large (at most 0.3 m"),
    (lambda: wr.WheelFlat(0.25, radius=0.1), "flat: length = 0.25 m: a chord must be shorter than the wheel diameter"),
    (lambda: wr.WheelFlat(0.05, radius=0.0), "flat: radius = 0.0 m: must be positive"),
    (lambda: wr.WheelFlat(0.05, shape="square"), "flat: shape = 'square'"),
    (lambda: wr.WheelFlat(0.05, shape="rounded", rounded_length=5.0), "rounded_length = 5 m"),
    (lambda: wr.WheelFlat(0.05, rounded_length=0.1), "is for shape='rounded' only"),
    (lambda: wr.DippedJoint(0.0, 0.5), "joint: angle = 0.0 rad: must be positive"),
    (lambda: wr.DippedJoint(0.01, -0.5), "joint: length = -0.5 m"),
    (lambda: wr.DippedJoint(3.0, 0.5), "joint: angle = 3 rad: too large (at most 0.1 rad"),
    (lambda: wr.RailStep(0.0), "step: height = 0 m: must be nonzero"),
    (lambda: wr.RailStep(float("inf")), "step: height = inf m: must be finite"),
    (lambda: wr.LocalDip(1e-4, 0.0), "dip: length = 0.0 m: must be positive"),
    (lambda: wr.LocalDip(-1e-4, 0.05), "dip: depth = -0.0001 m: must be positive"),
    (lambda: wr.MeasuredProfile([0.0], [0.0]), "measured: 1 point(s): needs at least 2"),
    (lambda: wr.MeasuredProfile([], []), "measured: 0 point(s)"),
    (lambda: wr.MeasuredProfile([0, 2, 1], [0, 0, 0]), "x[2] = 1 m is not above x[1] = 2 m"),
    (lambda: wr.MeasuredProfile([0, 1], [0, float("nan")]), "measured: z: values must be finite"),
    (lambda: wr.MeasuredProfile([0, 5], [0, 0], on="wheel"), "must lie in [0, 2 pi radius"),
    (lambda: wr.MeasuredProfile([0, 1], [0, 0], method="spline"), "measured: method = 'spline'"),
    (lambda: wr.MeasuredProfile([0, 1], [0, 0], method="pchip", rolled=True), "method='linear'"),
    (lambda: wr.MeasuredProfile([0, 1], [0, 0], on="wheel", rolled=True), "is for rail profiles"),
    (lambda: wr.LocalDip(1e-4, 0.04, rolled=1), "dip: rolled = 1: expected True or False"),
    (lambda: wr.DippedJoint(0.01, 0.5, 1.0) + wr.DippedJoint(0.01, 0.5, 1.3), "sources overlap"),
    (lambda: wr.RailStep(0.001, 1.0) + wr.DippedJoint(0.01, 0.5, 1.2), "sources overlap"),
    (lambda: wr.WheelFlat(0.05) + 3, "expected an excitation source"),
    (lambda: np.zeros(3) + wr.WheelFlat(0.05), "expected an excitation source"),
])
def test_bad_input_is_refused_naming_the_field(make, needle):
    with pytest.raises(wr.WrValueError) as exc:
        make()
    assert needle in str(exc.value)
    assert isinstance(exc.value, ValueError)


def test_apart_rail_defects_add():
    # a step up and, later, a joint on the raised rail: the joint's zone
    # starts after the step's climb ends, so they superpose exactly
    s = wr.RailStep(0.001, 1.0) + wr.DippedJoint(0.01, 0.5, 2.0)
    z = s.sample(2.0, 1, 1.0)[0]
    assert z == pytest.approx(-0.001 + wr.DippedJoint(0.01, 0.5, 2.0).sample(2.0, 1, 1.0)[0])


def test_sample_refuses_bad_arguments():
    f = wr.WheelFlat(0.05)
    for args, needle in [((0, 10, 0.0), "step = 0.0 m: must be positive"),
                         ((float("nan"), 10, 0.002), "x0 = nan m"),
                         ((0, -1, 0.002), "n (samples) = -1")]:
        with pytest.raises(wr.WrValueError, match=needle.replace("(", r"\(").replace(")", r"\)")):
            f.sample(*args)


def test_csv_reader(tmp_path):
    p = tmp_path / "rail.csv"
    p.write_text("x_mm,z_mm\n# measured\n0,0\n10,0.1\n\n20,0\n")
    m = wr.MeasuredProfile.from_csv(p, unit="mm", position=1.0)
    assert m.x.tolist() == [0.0, 0.01, 0.02] and m.z[1] == pytest.approx(1e-4)
    assert m.sample(1.005, 1, 1)[0] == pytest.approx(0.5e-4)
    cases = [("0,0\n1,0\n1,0.1\n", "line 3: position 1 is not above the previous line's 1"),
             ("0,0\n1,abc\n", "line 2: '1,abc': expected two numbers"),
             ("0,0\n1,2,3\n", "line 2: 3 columns"),
             ("0,0\n1,nan\n", "line 2: '1,nan': values must be finite"),
             ("x,z\n", "0 data line(s)"),
             ("", "0 data line(s)"),
             ("x,z\n0,0\n", "1 data line(s)")]
    for text, needle in cases:
        p.write_text(text)
        with pytest.raises(wr.WrValueError) as exc:
            wr.MeasuredProfile.from_csv(p)
        assert needle in str(exc.value) and str(p) in str(exc.value)
    with pytest.raises(wr.WrIOError):
        wr.MeasuredProfile.from_csv(tmp_path / "missing.csv")


@pytest.fixture(scope="module")
def flat_kernel(track):
    return wr.kernel(track, speed=20.0, step=0.002, memory=0.05)


def test_simulate_accepts_sources_and_binds_the_wheel_radius(track, flat_kernel):
    flat = wr.WheelFlat(0.02, position=0.6)
    wheel = wr.Wheel(radius=0.5)
    res = wr.simulate(track, speed=20.0, roughness=flat, length=1.2, kernel=flat_kernel,
                      wheel=wheel)
    # the run's input is the flat on the run's wheel (radius 0.5, not the default)
    assert np.array_equal(res.roughness, flat.for_wheel(wheel).sample(0.0, res.t.size, res.step))
    assert res.roughness.max() == pytest.approx(0.5 - math.sqrt(0.25 - 1e-4), rel=1e-6)
    arr = wr.simulate(track, speed=20.0, roughness=res.roughness, length=1.2, kernel=flat_kernel,
                      wheel=wheel)
    assert np.array_equal(arr.contact_force, res.contact_force)
    # the flat's drop unloads the wheel, its far edge strikes: the peak is above the static load
    assert res.contact_force.max() > 1.5 * wheel.load
    with pytest.raises(wr.WrValueError, match="differs from the run's wheel radius"):
        wr.simulate(track, speed=20.0, roughness=wr.WheelFlat(0.02, radius=0.46), length=1.2,
                    kernel=flat_kernel, wheel=wheel)


def test_passing_frequency():
    f = wr.WheelFlat(0.05)
    assert f.passing_frequency(30.0) == pytest.approx(30.0 / f.period)
    assert f.passing_frequency(30.0) == pytest.approx(30.0 / (2 * math.pi * 0.46), rel=1e-5)
    assert math.isnan(wr.DippedJoint(0.01, 0.5).passing_frequency(30.0))


def test_huge_requests_are_refused_before_allocating():
    with pytest.raises(wr.WrMemoryError, match="a source sample of n = 10000000000000 values"):
        wr.WheelFlat(0.05).sample(0.0, 10**13, 0.002)


def test_sources_are_shared_between_threads():
    from concurrent.futures import ThreadPoolExecutor
    src = wr.DippedJoint(0.02, 0.4, 1.0) + wr.MeasuredProfile([0, 0.1, 0.2], [0, 1e-4, 0],
                                                             position=2.0, rolled=True)
    want = src.sample(0.0, 20000, 1.5e-4)
    with ThreadPoolExecutor(4) as ex:
        got = list(ex.map(lambda _: src.sample(0.0, 20000, 1.5e-4), range(8)))
    assert all(np.array_equal(g, want) for g in got)
