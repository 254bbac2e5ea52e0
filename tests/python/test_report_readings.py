"""The alternative readings of the model (report Figure 21): each variant is
what its label claims, and the measured-impedance route the viscous and
parallel readings take reproduces the library's own sleeper."""
import sys

import numpy as np
import pytest

import wheelrail as wr


@pytest.fixture
def rd(root):
    sys.path.insert(0, root)
    try:
        from reports import context
        from reports.figures import readings
        from reports.settings import QUICK
        yield readings, context.Context(QUICK)
    finally:
        sys.path.remove(root)


def _sleeper(track, i=0):
    return dict([a for a in track.attachments if a.kind == "sleeper"][i].params)


def test_full_sleeper_reading_has_the_whole_sleeper_and_nothing_else_changed(rd):
    readings, ctx = rd
    base = _sleeper(ctx.track("stiff", 0.544, False))
    t = readings.variants(ctx)["full_sleeper"][1]
    got = _sleeper(t)
    assert got["m_sleeper"] == 262.0 == 2 * base["m_sleeper"]
    assert {k: v for k, v in got.items() if k != "m_sleeper"} == \
        {k: v for k, v in base.items() if k != "m_sleeper"}
    assert all(a.kind == "sleeper" for a in t.attachments)


def test_swapped_reading_exchanges_pad_and_ballast(rd):
    readings, ctx = rd
    base = _sleeper(ctx.track("stiff", 0.544, False))
    got = _sleeper(readings.variants(ctx)["swapped"][1])
    assert (got["k_pad"], got["eta_pad"]) == (base["k_ballast"], base["eta_ballast"])
    assert (got["k_ballast"], got["eta_ballast"]) == (base["k_pad"], base["eta_pad"])
    assert got["m_sleeper"] == base["m_sleeper"]


def test_viscous_reading_equals_the_hysteretic_support_at_the_reference_frequency(rd):
    readings, ctx = rd
    base = ctx.track("stiff", 0.544, False)
    f_ref = wr.receptance_features(base)["resonance1"].f_hz
    t = readings.variants(ctx)["viscous"][1]
    assert all(a.kind == "measured" for a in t.attachments)
    k_hyst, k_visc = base.attachment_stiffness(0, [f_ref, 3 * f_ref]), \
        t.attachment_stiffness(0, [f_ref, 3 * f_ref])
    # f_ref is a row of the table, so only round-off separates them there
    assert k_visc[0] == pytest.approx(k_hyst[0], rel=1e-12)
    # and the damping law differs elsewhere: the dashpot's loss grows with f
    assert abs(k_visc[1] / k_hyst[1] - 1) > 0.05
    # static stiffness: pad and ballast in series (a dashpot adds nothing at f = 0)
    p = _sleeper(base)
    k0 = p["k_pad"] * p["k_ballast"] / (p["k_pad"] + p["k_ballast"])
    assert t.attachment_stiffness(0, [0.0])[0] == pytest.approx(k0, rel=1e-12)


def test_parallel_reading_static_stiffness_is_the_sum(rd):
    readings, ctx = rd
    p = _sleeper(ctx.track("stiff", 0.544, False))
    t = readings.variants(ctx)["parallel"][1]
    assert t.attachment_stiffness(0, [0.0])[0] == pytest.approx(p["k_pad"] + p["k_ballast"],
                                                                rel=1e-12)


def test_measured_table_of_the_hysteretic_sleeper_reproduces_the_library(rd):
    """The route of the viscous and parallel readings, checked on the one
    support the library also models itself: the series formula tabulated at
    TABLE_ROWS frequencies gives the library's K(f) and receptance between
    the rows (linear interpolation error ~1e-6, see readings.TABLE_ROWS)."""
    readings, ctx = rd
    base = ctx.track("stiff", 0.544, False)

    def K(p, w):
        sgn = 1j * np.sign(w)
        return readings._series(p["k_pad"] * (1 + sgn * p["eta_pad"]),
                                p["k_ballast"] * (1 + sgn * p["eta_ballast"]), p["m_sleeper"], w)
    t = readings._measured(base, "tabulated", K, readings._table_f(ctx, 1.0))
    f = np.array([33.3, 101.7, 447.1, 1234.5])  # between rows
    np.testing.assert_allclose(t.attachment_stiffness(0, f), base.attachment_stiffness(0, f),
                               rtol=1e-5)
    np.testing.assert_allclose(t.receptance(0.272, 0.272, f), base.receptance(0.272, 0.272, f),
                               rtol=1e-5)


def test_a_long_finite_row_converges_to_the_infinite_track(rd):
    readings, ctx = rd
    base = ctx.track("stiff", 0.544, False)
    f = np.array([110.3, 220.6])
    for end in ("free", "pinned"):
        mid, sl = readings.finite_receptance(base, 80, end, f)
        # 80 bays: the waves reflected at the ends travel 2 x 40 bays and come back
        # ~1e-6 of the direct response (decay rate x 43 m); 1e-4 leaves room for it
        np.testing.assert_allclose(mid, base.receptance(0.272, 0.272, f), rtol=1e-4)
        np.testing.assert_allclose(sl, base.receptance(0.0, 0.0, f), rtol=1e-4)


def test_damped_readings_keep_the_dampers_and_change_the_sleepers_alike(rd):
    """The attenuation of a reading compares it with and without dampers:
    only the dampers may differ between the two."""
    readings, ctx = rd
    damped = ctx.track("stiff", 0.544, True)
    dampers = [a for a in damped.attachments if a.kind == "damper"]
    assert dampers
    plain, with_d = readings.variants(ctx, False), readings.variants(ctx, True)
    for k in plain:
        assert [a for a in with_d[k][1].attachments if a.kind == "damper"] == dampers, k
        assert [a for a in with_d[k][1].attachments if a.kind != "damper"] == \
            list(plain[k][1].attachments), k


def test_fixed_point_kernel_of_eq16_is_checked_against_the_moving_table(root):
    """Eq. 16 as printed: lag 0 is the moving table's (source and receiver
    coincide), the hat quadrature gives libwr's own moving table at the first
    lags within 1 % (its frequency sum stops at 1/dt: the neglected sinc^2
    lobes), and the phase spline is within 1e-2 of an exact row."""
    sys.path.insert(0, root)
    try:
        from reports import context, untried
        from reports.figures.explain import _case
        from reports.settings import QUICK
        ctx = context.Context(QUICK)
        t = ctx.track("stiff", 0.544, False)
        moving, fixed, (interp_err, quad_err) = untried.fixed_point_kernel(_case(ctx, t), t)
    finally:
        sys.path.remove(root)
    assert fixed.table.shape == moving.table.shape
    assert np.array_equal(fixed.table[:, 0], moving.table[:, 0])
    assert quad_err < 0.01 and interp_err < 0.01
    # the fixed point forgets that the source moves: at lag 1 (one step apart) nearly the
    # same, further back the receiver's own response, not the one at the earlier source
    assert fixed.table[0, 1] == pytest.approx(moving.table[0, 1], rel=0.05)
    assert not np.allclose(fixed.table[:, 200:], moving.table[:, 200:], rtol=0.05, atol=0.0)


def test_damper_readings_scale_or_move_the_damper_only(root):
    sys.path.insert(0, root)
    try:
        from reports import context, untried
        from reports.settings import QUICK
        base = context.Context(QUICK).track("stiff", 0.544, True)
        readings = untried.damper_readings(base)
    finally:
        sys.path.remove(root)
    d0 = [dict(a.params) for a in base.attachments if a.kind == "damper"][0]
    x0 = [a.x for a in base.attachments if a.kind == "damper"][0]
    for key, scale in (("per_damper", 2.0), ("per_track", 0.5)):
        d = [dict(a.params) for a in readings[key][1].attachments if a.kind == "damper"][0]
        for n in ("m1", "m2", "k1", "k2"):
            assert d[n] == pytest.approx(scale * d0[n], rel=1e-15)
        assert (d["eta1"], d["eta2"]) == (d0["eta1"], d0["eta2"])  # frequencies and losses kept
    q = [a for a in readings["quarter"][1].attachments if a.kind == "damper"][0]
    assert q.x == pytest.approx(base.bay / 4) and x0 == pytest.approx(base.bay / 2)
    assert [a.kind for a in readings["quarter"][1].attachments] == [a.kind for a in base.attachments]
