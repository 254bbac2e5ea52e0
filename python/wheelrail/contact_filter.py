"""The Hertz contact patch and the contact filter of rolling noise.

Patch.  A wheel of rolling radius R_w on a rail head of transverse radius
R_r (both bodies otherwise straight) has relative curvatures A = 1/(2 R_w)
along the track and B = 1/(2 R_r) across it.  Hertz's theory gives an
ellipse of semi-axes a (along) and b (across) whose eccentricity e solves
B/A = [E(e)/(1 - e^2) - K(e)] / [K(e) - E(e)] (a the larger semi-axis, in
the direction of the smaller curvature), with a^3 = 3 P (K - E) /
(2 pi E* e^2 A), the approach delta = 3 P K / (2 pi a E*) and the linearised
stiffness dP/d delta = 3 P / (2 delta); E* = E / (2 (1 - nu^2)) for two steel
bodies.  K, E are complete elliptic integrals of modulus e.  Equal
curvatures give the circle a^3 = 3 P R / (4 E*).

Filters.  The contact responds to the roughness averaged over the patch with
the Hertz pressure sqrt(1 - x^2/a^2 - y^2/b^2) as weight; its transform at
wavenumbers (kx, ky) is H(u) = 3 j1(u) / u = 3 (sin u - u cos u) / u^3,
u = sqrt((kx a)^2 + (ky b)^2).
  - One-dimensional (roughness fully correlated across the patch, ky = 0):
    |H(kx a)|^2.
  - Two-dimensional (in the manner of Remington's model): the roughness is
    an isotropic random surface whose 1D (along-track) spectrum falls as
    kx^-p, so its 2D spectrum falls as |k|^-(p+1); the effective 1D
    spectrum is the 2D one times |H|^2 integrated over ky, divided by the 1D
    spectrum:
        |H2(kx)|^2 = int w(t) |H(kx a sqrt(1 + (b t / a)^2))|^2 dt / int w(t) dt,
        w(t) = (1 + t^2)^(-(p+1)/2),  t = ky / kx.
    Limits (tested): both are 1 as ka -> 0; H2 -> H1 as b -> 0 and as
    p -> infinity; |H2|^2 <= |H1|^2 at every kx (the lateral averaging only
    removes roughness).
The level of a filter is 10 lg |H|^2 (dB, <= 0), added to the roughness
level in the same wavelength band.

The CNOSSOS-EU contact filter table A_3 (Directive (EU) 2015/996, Annex II,
Appendix, as transcribed in NoiseModelling's railway coefficients file
RailwayCnossosEU_2020.json) is given for comparison by ``cnossos_filter``.
"""
from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np

from . import checks, radiation

__all__ = ["Patch", "hertz_patch", "filter_1d", "filter_2d", "band_filter", "level_db", "CNOSSOS_WAVELENGTHS",
           "CNOSSOS_FILTERS", "cnossos_filter"]

E_STEEL = 2.1e11
NU_STEEL = 0.3


@dataclasses.dataclass(frozen=True)
class Patch:
    """Hertz ellipse: semi-axes a (along the track) and b (across), m;
    approach delta (m); linearised stiffness k (N/m); load P (N)."""

    a: float
    b: float
    delta: float
    stiffness: float
    load: float


def _ellipk_e(e):
    special = radiation.scipy_special()
    m = e * e
    return special.ellipk(m), special.ellipe(m)


def _eccentricity(ratio):
    """e with [E/(1-e^2) - K] / [K - E] = ratio >= 1 (brentq on e)."""
    radiation.scipy_special()           # the clear error when SciPy is missing
    from scipy import optimize

    def g(e):
        K, E = _ellipk_e(e)
        return (E / (1 - e * e) - K) / (K - E) - ratio
    if ratio == 1.0:
        return 0.0
    return optimize.brentq(g, 1e-6, 1 - 1e-15, xtol=1e-15, rtol=1e-15)


def hertz_patch(load, wheel_radius=0.46, rail_radius=0.3, E=E_STEEL, nu=NU_STEEL) -> Patch:
    """The Hertz patch of a steel wheel (rolling radius, m) on a rail head
    (transverse radius, m) under the normal load (N)."""
    P = checks.number(load, "load", positive=True, unit="N")
    Rw = checks.number(wheel_radius, "wheel_radius", positive=True, unit="m")
    Rr = checks.number(rail_radius, "rail_radius", positive=True, unit="m")
    Es = E / (2 * (1 - nu * nu))
    A, B = 1 / (2 * Rw), 1 / (2 * Rr)
    lo, hi = min(A, B), max(A, B)
    e = _eccentricity(hi / lo)
    if e < 1e-5:
        major = (3 * P / (8 * Es * lo)) ** (1 / 3)   # circle
        Kd = math.pi / 2
    else:
        K, E_ = _ellipk_e(e)
        major = (3 * P * (K - E_) / (2 * math.pi * Es * e * e * lo)) ** (1 / 3)
        Kd = K
    minor = major * math.sqrt(1 - e * e)
    delta = 3 * P * Kd / (2 * math.pi * major * Es)
    a, b = (major, minor) if A <= B else (minor, major)
    return Patch(a=a, b=b, delta=delta, stiffness=1.5 * P / delta, load=P)


def _H2(u):
    """|3 j1(u)/u|^2, with its series near 0."""
    u = np.asarray(u, float)
    out = np.ones_like(u)
    big = u > 1e-3
    ub = u[big]
    out[big] = (3 * (np.sin(ub) - ub * np.cos(ub)) / ub ** 3) ** 2
    small = ~big
    out[small] = (1 - u[small] ** 2 / 10) ** 2
    return out


def filter_1d(k, a):
    """|H|^2 of the one-dimensional filter at wavenumbers k (rad/m)."""
    return _H2(np.asarray(k, float) * float(a))


@functools.lru_cache(maxsize=8)
def _theta_rule(n):
    th, wt = np.polynomial.legendre.leggauss(n)
    return 0.5 * np.pi * th, 0.5 * np.pi * wt


def filter_2d(k, a, b, slope=2.0, n=96):
    """|H2|^2 of the two-dimensional filter (isotropic roughness whose 1D
    spectrum falls as k^-slope, slope > 0) at wavenumbers k (rad/m).
    t = tan(theta) substitution on (-pi/2, pi/2), Gauss-Legendre with n points."""
    p = checks.number(slope, "slope", positive=True)
    th, wt = _theta_rule(int(n))
    t = np.tan(th)
    w = wt * (1 + t * t) ** (-(p + 1) / 2) * (1 + t * t)   # dt = (1 + t^2) dtheta
    k = np.atleast_1d(np.asarray(k, float))
    u = np.outer(k * a, np.sqrt(1 + (b * t / a) ** 2))
    return (_H2(u) @ w) / np.sum(w)


def band_filter(lambdas, a, b=None, slope=2.0, points=16):
    """Band level (dB) of the filter in one-third-octave wavelength bands
    centred on lambdas (m): |H|^2 averaged over `points` wavenumbers
    spaced evenly in log k across each band, weighted by the band power
    of a k^-slope roughness (k^(1 - slope) per log k); 1D when b is None."""
    lam = np.atleast_1d(np.asarray(lambdas, float))
    s = (np.arange(points) + 0.5) / points - 0.5            # within (-1/2, 1/2) band
    k = 2 * np.pi / lam[:, None] * 10.0 ** (0.1 * s[None, :])
    w = k ** (1 - slope)
    flat = k.ravel()
    h = filter_1d(flat, a) if b is None else filter_2d(flat, a, b, slope)
    h = h.reshape(k.shape)
    return level_db(np.sum(w * h, axis=1) / np.sum(w, axis=1))


def level_db(h2):
    """10 lg |H|^2, dB."""
    return 10 * np.log10(np.maximum(np.asarray(h2, float), 1e-300))


# Wavelength bands of the CNOSSOS-EU tables: 2000 mm down to 0.8 mm (35 bands).
CNOSSOS_WAVELENGTHS = tuple(10.0 ** (0.3 - 0.1 * i) for i in range(35))
CNOSSOS_FILTERS = {
    # (wheel load kN, wheel diameter mm): A_3 in dB per wavelength band
    (50, 360): (0.0,) * 14 + (-0.1, -0.2, -0.3, -0.6, -1.0, -1.8, -3.2, -5.4, -8.7, -12.2, -16.7,
                              -17.7, -17.8, -20.7, -22.1, -22.8, -24.0, -24.5, -24.7, -27.0, -27.8),
    (50, 680): (0.0,) * 13 + (-0.1, -0.2, -0.3, -0.7, -1.2, -2.0, -4.1, -6.0, -9.2, -13.8, -17.2,
                              -17.7, -18.6, -21.5, -22.3, -23.1, -24.4, -24.5, -25.0, -28.0, -28.8,
                              -29.6),
    (25, 920): (0.0,) * 14 + (-0.1, -0.3, -0.5, -1.1, -1.8, -3.3, -5.3, -7.9, -12.8, -16.8, -17.7,
                              -18.2, -20.5, -22.0, -22.8, -24.2, -24.5, -25.0, -27.4, -28.2, -29.0),
    (50, 920): (0.0,) * 12 + (-0.1, -0.1, -0.3, -0.6, -1.1, -1.3, -3.5, -5.3, -8.0, -12.0, -16.8,
                              -17.7, -18.0, -21.5, -21.8, -22.8, -24.0, -24.5, -25.0, -27.3, -28.1,
                              -28.9, -29.7),
    (100, 920): (0.0,) * 11 + (-0.1, -0.2, -0.3, -0.6, -1.0, -1.8, -3.2, -5.4, -8.7, -12.2, -16.7,
                               -17.7, -17.8, -20.7, -22.1, -22.8, -24.0, -24.5, -24.7, -27.0,
                               -27.8, -28.6, -29.4, -30.2),
}


def cnossos_filter(load_kn, diameter_mm):
    """(wavelengths m, A_3 dB) of the directive's table for one of its
    (load kN, diameter mm) cases: (25|50|100, 920), (50, 680), (50, 360)."""
    key = (int(load_kn), int(diameter_mm))
    if key not in CNOSSOS_FILTERS:
        raise checks.invalid(f"(load, diameter) = {key}: the table has {sorted(CNOSSOS_FILTERS)}")
    return np.array(CNOSSOS_WAVELENGTHS), np.array(CNOSSOS_FILTERS[key])
