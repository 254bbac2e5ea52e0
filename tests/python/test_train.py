"""wr.simulate(track, vehicle=...): the N-wheel runs against independent
references (the single-wheel stepper, the frequency-domain linear solution,
statics, the suspension's rigid and soft limits), the command line and the
vehicle files, and the error paths."""
import json

import numpy as np
import pytest

import wheelrail as wr
from wheelrail import multiwheel_linear as ml
from wheelrail.train import KernelSet
from wheelrail.vehicle import GRAVITY, Vehicle

FAST = dict(step=0.002, memory=0.03, f_max=5000.0)


@pytest.fixture(scope="module")
def track():
    return wr.Track.paper()


@pytest.fixture(scope="module")
def rough():
    return wr.Roughness.paper(seed=3)


def test_wheels_far_apart_are_single_wheel_runs(track, rough):
    # 368 bays (200.192 m): both wheels at bay phase 0, no cross table kept
    a = 368 * track.bay
    res = wr.simulate(track, vehicle=Vehicle.wheels([0.0, a], load=[70e3, 50e3],
                                                    wheel_mass=[800.0, 600.0]),
                      roughness=rough, length=6.0, **FAST)
    k = wr.kernel(track, speed=60.0, **FAST)
    for i, (m, q) in enumerate(((800.0, 70e3), (600.0, 50e3))):
        one = wr.simulate(track, kernel=k, roughness=res.roughness[:, i], length=6.0,
                          wheel=wr.Wheel(mass=m, load=q))
        # both solve the same contact equations to 1e-14 on the same tables
        assert np.max(np.abs(res.contact_force[:, i] - one.contact_force)) < 1e-8 * q
        np.testing.assert_allclose(res.rail_displacement[:, i], one.rail_displacement,
                                   rtol=0, atol=1e-8 * np.abs(one.rail_displacement).max())
    # the rail profile under the leading wheel is the trailing one's a metres on (a
    # separate FFT synthesis of that stretch: equal to its rounding, ~1e-11 relative)
    np.testing.assert_allclose(res.roughness[:, 1], rough.sample(a, res.t.size, 0.002),
                               rtol=0, atol=1e-10 * rough.rms)


def short_bay_track():
    """A track with a 20 mm bay of springs: little sleeper-passing
    (parametric) coupling, so the linear limit is the phase-averaged one."""
    return wr.Track(wr.Rail.paper(), 0.02, [wr.Attachment.spring(0.0, 0.02 * 1.2e8, 0.3)])


def test_linear_limit_matches_the_frequency_domain_solution():
    """A bogie (2.5 m, primary suspension) on a small sinusoidal roughness:
    the fundamental of each wheel's contact force against the discrete
    linear solution on the same tables.  Tolerance 1e-6 (measured 2e-7):
    the Hertz nonlinearity enters at (r0 / delta0)^2 ~ 2e-8, the remaining
    transient of the suspension modes after 1 s and the residual parametric
    coupling of the 20 mm bay below that; the cross tables move it by 3 %."""
    track, V, r0, f = short_bay_track(), 20.0, 1e-8, 100.0
    veh = Vehicle.bogie(spacing=2.5)
    ks = KernelSet(track, veh.offsets, speed=V, step=0.002, memory=0.1, f_max=8000.0)
    n = int(1.2 / ks.dt)
    t = np.arange(n) * ks.dt
    # wheel i meets the profile r0 sin(k x) at x = V t + a_i
    r = np.stack([r0 * np.sin(2 * np.pi * f * (t + a / V)) for a in veh.offsets], axis=1)
    res = wr.simulate(track, vehicle=veh, speed=V, roughness=r, length=n * ks.step,
                      kernel_set=ks)
    m = slice(n - 4000, n)  # 40 periods of 100 steps
    e = np.exp(-2j * np.pi * f * t[m])
    got = 2.0 / 4000 * ((res.contact_force[m] - res.static_loads) * e[:, None]).sum(axis=0)
    sol = ml.solve(ks.tables(), veh, V, [f], dt=ks.dt)
    want = sol.contact_force[0] * (-1j * r0)  # r = Re(-i r0 e^{i w (t + a/V)})
    err = np.max(np.abs(got - want) / np.abs(want))
    # the rail's cross coupling is visible: without the cross tables the answer moves 10x more
    alone = ml.solve({k: v for k, v in ks.tables().items() if k[0] == k[1]}, veh, V, [f],
                     dt=ks.dt).contact_force[0] * (-1j * r0)
    assert err < 1e-6, (got, want)
    assert np.max(np.abs(alone - want) / np.abs(want)) > 10 * err


def test_statics_on_a_smooth_rail(track):
    """Each mean force over whole bays equals its static load and the mean
    deflection the superposition of the moving static deflections (to the
    sleeper-passing modulation's second-order share, 1e-3)."""
    veh = Vehicle.wheels([0.0, 2.5], load=[70e3, 55e3])
    ks = KernelSet(track, veh.offsets, **FAST)
    P = ks.phases
    res = wr.simulate(track, vehicle=veh, length=60 * track.bay, kernel_set=ks)
    last = slice(res.t.size - 20 * P, res.t.size)
    np.testing.assert_allclose(res.contact_force[last].mean(axis=0), [70e3, 55e3], rtol=1e-3)
    S = np.zeros((2, 2))
    for (i, j), (first, K) in ks.tables().items():
        S[i, j] = K.sum(axis=1).mean()
    np.testing.assert_allclose(res.rail_displacement[last].mean(axis=0), S @ [70e3, 55e3],
                               rtol=1e-3)
    # each wheel moves the rail under the other (here up: 2.5 m is past the first zero of
    # the static deflection line)
    assert abs(S[0, 1]) > 1e-3 * S[0, 0] and abs(S[1, 0]) > 1e-3 * S[1, 1]


def _sprung(k, c=0.0, m_body=5000.0):
    """One wheel (800 kg) under a mass on a spring k, loaded 70 kN."""
    K = k * np.array([[1.0, -1.0], [-1.0, 1.0]])
    return Vehicle(np.diag([800.0, m_body]), c / max(k, 1.0) * K, K,
                   [800.0 * GRAVITY, 70e3 - 800.0 * GRAVITY], ["wheel", "body"], [0], [0.0])


def test_rigid_and_soft_primary_suspension_limits(track):
    """k -> infinity: a rigid wheel of the combined mass; k -> 0: the free
    wheelset.  A 60 Hz roughness: the stiff spring's departure is
    m_body w^2 / k = 7e-5 at k = 1e13, the soft one's k / (M w^2) ~ 1e-9
    at k = 100 N/m (its static stretch, 620 m, costs 1e-13 m of rounding)."""
    ks = KernelSet(track, [0.0], **FAST)
    k = wr.kernel(track, **FAST)
    n = 6000
    t = np.arange(n) * ks.dt
    r = 2e-6 * np.sin(2 * np.pi * 60.0 * t)
    for kp, mass, tol in ((1e13, 5800.0, 2e-4), (100.0, 800.0, 1e-6)):
        res = wr.simulate(track, vehicle=_sprung(kp), roughness=r[:, None], length=n * ks.step,
                          kernel_set=ks)
        one = wr.simulate(track, kernel=k, roughness=r, length=n * ks.step,
                          wheel=wr.Wheel(mass=mass, load=70e3))
        dq = np.abs(res.contact_force[:, 0] - one.contact_force).max()
        assert dq < tol * np.abs(one.contact_force - 70e3).max(), (kp, dq)


def test_train_result_per_wheel_analyses(track, rough):
    veh = Vehicle.bogie()
    res = wr.simulate(track, vehicle=veh, roughness=rough, length=10.0, **FAST)
    assert res.contact_force.shape == (5000, 2) == res.rail_displacement.shape
    np.testing.assert_allclose(res.static_loads, 70e3, rtol=1e-9)
    w = res.wheel(veh.leading)
    assert isinstance(w, wr.Result) and w.wheel.load == pytest.approx(70e3)
    np.testing.assert_array_equal(w.x, res.x + 2.5)
    c, ms = w.third_octave("contact_force", skip=0.02)
    assert c.size and np.all(ms > 0)
    s = res.summary(skip=0.02)
    assert [x["wheel"] for x in s["wheels"]] == [0, 1] and s["wheels_count"] == 2
    assert s["wheels"][1]["offset_m"] == 2.5
    fc, A = wr.damper_attenuation(res.wheel(0), res.wheel(1), skip=0.02)
    assert fc.size == A.size


def test_cli_and_vehicle_file_give_identical_runs(tmp_path, cli):
    vf = tmp_path / "wheels.toml"
    vf.write_text("[wheels]\noffsets = [0.0, 2.5]\n")
    out = []
    for args in (["--wheels", "2", "--spacing", "2.5"], ["--vehicle", vf]):
        csv = tmp_path / f"run{len(out)}.csv"
        r = cli("run", "--length", "0.5", "--memory", "0.03", "--fmax", "5000",
                "--roughness", "paper", "-o", csv, *args)
        assert r.returncode == 0, r.stderr
        out.append((csv.read_text(), json.loads(r.stdout)))
    assert out[0][0] == out[1][0]
    header = out[0][0].splitlines()[0].split(",")
    assert header[:4] == ["t_s", "x_m", "contact_force_n_0", "contact_force_n_1"]
    assert [w["offset_m"] for w in out[0][1]["wheels"]] == [0.0, 2.5]
    # and the Python API gives the same numbers
    track = wr.Track.paper()
    res = wr.simulate(track, vehicle=Vehicle.from_toml(vf), roughness=wr.Roughness.paper(),
                      length=0.5, memory=0.03, f_max=5000.0)
    rows = np.loadtxt(tmp_path / "run0.csv", delimiter=",", skiprows=1)
    np.testing.assert_allclose(rows[:, 2:4], res.contact_force, rtol=1e-9)


def test_cli_refusals(tmp_path, cli_refuses):
    assert "--spacing" in cli_refuses("run", "--wheels", "2")
    assert "at least one" in cli_refuses("run", "--wheels", "0", "--spacing", "1")
    bad = tmp_path / "bad.toml"
    bad.write_text("[bogie]\nspacing = -1.0\n")
    assert "bad.toml:2" in cli_refuses("run", "--vehicle", bad)
    assert "either" in cli_refuses("run", "--vehicle", bad, "--wheels", "2", "--spacing", "1")
    # 2.501 m runs at a 1 mm step (it divides the bay and the spacing); 2.5001 m
    # would need 0.1 mm, beyond the default's search (steps down to half)
    assert "nearest" in cli_refuses("run", "--wheels", "2", "--spacing", "2.5001",
                                    "--length", "0.1", "--memory", "0.03", "--fmax", "5000")


def test_error_paths(track):
    veh = Vehicle.wheels([0.0, 2.5])
    with pytest.raises(wr.WrValueError, match="vehicle"):
        wr.simulate(track, vehicle="bogie")
    with pytest.raises(wr.WrValueError, match="nearest is 2.5"):
        wr.simulate(track, vehicle=Vehicle.wheels([0.0, 2.5011]), length=0.1, **FAST)
    ks = KernelSet(track, [0.0, 2.5], **FAST)
    with pytest.raises(wr.WrValueError, match="offsets"):
        wr.simulate(track, vehicle=Vehicle.wheels([0.0, 5.0]), kernel_set=ks, length=0.1)
    with pytest.raises(wr.WrValueError, match="speed"):
        wr.simulate(track, vehicle=veh, kernel_set=ks, speed=50.0, length=0.1)
    with pytest.raises(wr.WrValueError, match="roughness"):
        wr.simulate(track, vehicle=veh, kernel_set=ks, length=0.1, roughness=np.zeros(10))
    with pytest.raises(wr.WrValueError, match="roughness"):
        wr.simulate(track, vehicle=veh, kernel_set=ks, length=0.1, roughness=np.zeros((50, 3)))
    with pytest.raises(wr.WrValueError, match="wheel_roughness"):
        wr.simulate(track, vehicle=veh, kernel_set=ks, length=0.1, wheel_roughness=np.zeros(50))
    with pytest.raises(wr.WrValueError, match="finite"):
        wr.simulate(track, vehicle=veh, kernel_set=ks, length=0.1,
                    roughness=np.full((50, 2), np.nan))
    # a body without springs: no static start
    free = Vehicle(np.eye(2), np.zeros((2, 2)), np.zeros((2, 2)), [1.0, 1.0], ["w", "b"], [0],
                   [0.0])
    with pytest.raises(wr.WrError):
        wr.simulate(track, vehicle=free, length=0.1, **FAST)
