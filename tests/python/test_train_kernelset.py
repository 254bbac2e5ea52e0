"""wr.KernelSet: the Python side of wr_kernel_set_* (self tables as wr.kernel's,
round trip through from_tables, errors) and the cross tables against the
independent stationary-load receptance of wheelrail.multiwheel_linear."""
import numpy as np
import pytest

import wheelrail as wr
from wheelrail import multiwheel_linear as ml
from wheelrail.train import KernelSet

SMALL = dict(speed=60.0, step=0.004, memory=0.03, f_max=5000.0)


@pytest.fixture(scope="module")
def track():
    return wr.Track.paper()


@pytest.fixture(scope="module")
def pair(track):
    return KernelSet(track, [0.0, 2.176], **SMALL)


def test_self_tables_are_the_kernels_rows_at_each_wheels_phase(track, pair):
    k = wr.kernel(track, **SMALL)
    P = k.table.shape[0]
    for i, a in enumerate(pair.offsets):
        first, K = pair.table(i, i)
        A = int(round(a / k.step))
        assert first == 0
        np.testing.assert_array_equal(K, k.table[(np.arange(P) + A) % P])
    assert (pair.phases, pair.lags, pair.dt, pair.step) == (P, k.table.shape[1], k.dt, k.step)
    assert pair.n_wheels == 2 and pair.offsets == (0.0, 2.176)
    assert pair.bytes >= 4 * 8 * P * k.table.shape[1] * 0.5


def test_from_tables_round_trip(pair):
    tabs = pair.tables()
    again = KernelSet.from_tables(tabs, pair.offsets, pair.dt, pair.step)
    for key, (first, K) in tabs.items():
        f2, K2 = again.table(*key)
        assert f2 == first
        np.testing.assert_array_equal(K2, K)


def test_offsets_off_the_step_are_refused_with_the_nearest_multiple(track):
    with pytest.raises(wr.WrValueError, match="2.5") as e:
        KernelSet(track, [0.0, 2.502], **SMALL)  # 625.5 steps of 4 mm


def test_bad_arguments(track):
    with pytest.raises(wr.WrValueError, match="offsets"):
        KernelSet(track, [], **SMALL)
    with pytest.raises(wr.WrValueError, match="tolerance"):
        KernelSet(track, [0.0], tolerance=-1.0, **SMALL)
    with pytest.raises(wr.WrValueError, match="tables"):
        KernelSet.from_tables({}, [0.0], 1e-4, 0.004)
    with pytest.raises(wr.WrValueError, match="i = 2"):
        KernelSet(track, [0.0], **SMALL).table(2, 0)


def test_cross_tables_tend_to_the_stationary_receptance_at_first_order_in_speed(track):
    """Independent check of the cross tables: the z-transform of their
    phase average against the causal stationary-load receptance between
    the wheels (multiwheel_linear, from wr.Green).  The difference is the
    loads' motion, first order in V: from 60 to 20 m/s it falls ~3x below
    the track resonance; the self tables agree to the discretisation."""
    a = [0.0, 2.176]
    f = np.array([100.0, 200.0])
    ref = ml.rail_receptance(track, a, f, phases=8, causal=True)
    err = {}
    for V in (60.0, 20.0):
        ks = KernelSet(track, a, speed=V, step=0.002, memory=0.1, f_max=5000.0)
        d = ml.rail_from_tables(ks.tables(), 2, ks.dt, f)
        err[V] = np.abs(d[:, 0, 1] - ref[:, 0, 1]) / np.abs(ref[:, 0, 1])
        if V == 20.0:
            assert np.max(np.abs(d[:, 0, 0] - ref[:, 0, 0]) / np.abs(ref[:, 0, 0])) < 0.02
    ratio = err[60.0] / err[20.0]
    assert np.all((2.0 < ratio) & (ratio < 4.5)), (err, ratio)


def test_causal_tables_are_passive_where_the_truncated_ones_are_not():
    """causal=True (g_c = H(t)(g(t) - g(-t)), wr_train.h) reaches the C set:
    on the soft pads without dampers its bogie coupling is passive near the
    pinned-pinned frequency, the truncated model's is not (docs/vehicle.md),
    and its self table is not wr.kernel's."""
    track = wr.Track.paper("soft", 0.544)
    f = np.linspace(850.0, 1050.0, 41)
    opts = dict(speed=60.0, step=0.004, memory=0.05, f_max=5000.0)
    margin = {}
    for causal in (False, True):
        ks = KernelSet(track, [0.0, 2.5], causal=causal, **opts)
        assert ks.causal is causal
        margin[causal] = ml.passivity_margin(ml.rail_from_tables(ks.tables(), 2, ks.dt, f)).max()
    assert margin[False] > 0 > margin[True], margin
    k = wr.kernel(track, **opts)
    K = KernelSet(track, [0.0], causal=True, **opts).table(0, 0)[1]
    assert np.abs(K - k.table).max() > 1e-3 * np.abs(k.table).max()
    with pytest.raises(wr.WrValueError, match="causal"):
        KernelSet(track, [0.0], causal=1, **opts)


def test_cross_precision_reaches_the_stepper():
    """cross_precision (wr_train.h, "Cross-table precision"): the set keeps it,
    its tables stay the double ones, and a bogie's contact forces stay
    within the documented bounds of the double tables' run (single 1e-6,
    int16 2e-5 of the static load; measured 4e-8 and 5e-6 in C).  The causal
    twin of the paper's track: passive tables, no warning."""
    track = wr.Track.paper(damping="causal")
    veh = wr.Vehicle.bogie(spacing=2.5)
    opts = dict(speed=60.0, step=0.002, memory=0.01, f_max=5000.0)
    force, cross = {}, {}
    for prec in KernelSet.PRECISIONS:
        ks = KernelSet(track, veh.offsets, cross_precision=prec, **opts)
        assert ks.cross_precision == prec
        cross[prec] = ks.table(1, 0)[1]
        res = wr.simulate(track, vehicle=veh, speed=60.0, roughness=wr.Roughness.paper(seed=2),
                          length=2.0, kernel_set=ks)
        force[prec], load = res.contact_force, res.static_loads.max()
    np.testing.assert_array_equal(cross["single"], cross["double"])
    np.testing.assert_array_equal(cross["int16"], cross["double"])
    for prec, bound in (("single", 1e-6), ("int16", 2e-5)):
        assert 0 < np.abs(force[prec] - force["double"]).max() < bound * load, prec
    assert KernelSet(track, [0.0], **opts).cross_precision == "single"


@pytest.mark.parametrize("bad", ["half", 16, None, "Single"])
def test_cross_precision_refused(track, bad):
    with pytest.raises(wr.errors.WrValueError, match="cross_precision"):
        KernelSet(track, [0.0, 2.5], cross_precision=bad, **SMALL)
