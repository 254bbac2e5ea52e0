"""Radiation efficiencies (wheelrail.radiation): the 2D boundary elements
against the closed forms of a pulsating and an oscillating circular
cylinder, sigma_n = 2 / (pi ka |H_n'(ka)|^2), to 1e-4 (360 constant panels:
the collocation error is O((k h)^2), observed 1e-5), including the
irregular frequencies of the direct formulation (J_0(ka) = 0 at 2.405,
J_1(ka) = 0 at 3.832) that the CHIEF points remove; the baffled piston's
low-frequency limit k^2 S / (2 pi) and its high-frequency limit 1; the
rail section's area and the convergence of its efficiency with the panel
length; the wheel's approximation is the n = 1 closed form itself."""
import numpy as np
import pytest

from wheelrail import errors, radiation as R

A = 0.1


@pytest.mark.parametrize("ka", [0.5, 2.4048, 3.8317, 6.0])
def test_cylinders_against_closed_forms(ka):
    cyl = R.circle(A, 360)
    f = ka / A * R.C_AIR / (2 * np.pi)
    for motion, n in (("pulsating", 0), ("vertical", 1)):
        got = R.efficiency(cyl, [f], motion, panel_len=1.0)[0]
        assert got == pytest.approx(R.cylinder_efficiency(ka, n), rel=1e-4), motion


def test_chief_points_matter_at_an_irregular_frequency():
    # without interior points the direct formulation is singular at J0(ka) = 0
    cyl = R.circle(A, 360)
    bare = R.Section(cyl.vertices, ())
    f = 2.404825557695773 / A * R.C_AIR / (2 * np.pi)
    good = R.efficiency(cyl, [f], "pulsating", panel_len=1.0)[0]
    bad = R.efficiency(bare, [f], "pulsating", panel_len=1.0)[0]
    exact = R.cylinder_efficiency(2.404825557695773, 0)
    assert abs(good / exact - 1) < 1e-4
    assert abs(bad / exact - 1) > 10 * abs(good / exact - 1)


def test_piston_limits():
    a, b = 1.25, 0.25
    k = 2 * np.pi * 5.0 / R.C_AIR
    assert R.piston_efficiency([5.0], a, b)[0] == pytest.approx(k * k * a * b / (2 * np.pi), rel=1e-3)
    assert R.piston_efficiency([8000.0], a, b)[0] == pytest.approx(1.0, abs=0.01)


def test_rail_section_and_convergence():
    sec = R.rail_49e1()
    assert sec.area == pytest.approx(62.9e-4, rel=0.05)   # EN 13674-1: 62.92 cm^2
    f = [250.0, 1000.0, 3000.0]
    fine = R.efficiency(sec, f, panel_len=0.004)
    coarse = R.efficiency(sec, f, panel_len=0.008)
    assert np.all(np.abs(coarse / fine - 1) < 0.03)          # O(h): 1.5 % observed
    assert np.all((fine > 0) & (fine < 3))


def test_rail_efficiency_is_cached_and_ground_changes_it():
    f = [500.0]
    a = R.rail_efficiency(f)
    a[0] = -1.0                                               # the cache hands out copies
    assert R.rail_efficiency(f)[0] > 0
    assert R.rail_efficiency(f, ground_y=-0.01)[0] != pytest.approx(R.rail_efficiency(f)[0])


def test_bad_motion():
    with pytest.raises(errors.WrValueError, match="motion = 'twist'"):
        R.efficiency(R.circle(A, 16), [100.0], "twist")


def test_rail_power_equals_far_field_flux():
    # second method for a section without a closed form: the surface power
    # 1/2 Re sum p conj(v_n) ds against the far-field intensity |p|^2 / 2
    # integrated over a circle of radius 40 m (rho = c = 1), the field
    # evaluated from the same surface solution by the representation
    # formula.  3e-3: the two differ by the discretisation error of the
    # panels at the section's corners (1.3e-3 at 4 mm, 4e-4 at 2 mm,
    # 2.9e-3 at 8 mm: it converges), far above the circle's quadrature and
    # near-field terms at 40 m.
    sec = R.rail_49e1()
    for f in (800.0, 2500.0):
        k = 2 * np.pi * f / R.C_AIR
        p, vn, ln = R._solve(sec, k, R._MOTIONS["vertical"], 0.004, None)
        surface = 0.5 * np.real(np.sum(p * np.conj(vn) * ln))
        a, b = sec.panels(0.004)
        th = 2 * np.pi * np.arange(720) / 720
        pts = 40.0 * np.column_stack([np.cos(th), np.sin(th)]) + np.array([0.0, 0.075])
        S, D = R._kernels(k, pts, a, b)
        pf = D @ p - S @ (1j * k * vn)
        flux = 0.5 * np.sum(np.abs(pf) ** 2) * 40.0 * 2 * np.pi / 720
        assert flux == pytest.approx(surface, rel=3e-3), f
