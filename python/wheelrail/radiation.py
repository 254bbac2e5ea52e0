"""Sound radiation efficiencies for rolling noise: the rail's vertical
radiation from a two-dimensional boundary-element solution of its section,
the half-sleeper as a baffled rectangular piston, and the wheel's radial
motion (a stated approximation).

Radiation efficiency.  sigma = W / (rho c <v_n^2> S): the radiated power
over that of the same surface and mean-square normal velocity radiating as
plane waves.  For a section moving rigidly with vertical velocity V the
normal velocity is V n_y, so per unit length W' = rho c sigma V^2
sum n_y^2 ds (the "vertical perimeter" ``Section.vertical_perimeter``, pi a
for a circle of radius a), with V^2 the mean square.

Boundary elements.  Exterior Helmholtz problem in 2D with the direct
integral equation (1/2) p(x) = int [p dG/dn - G dp/dn] ds on straight
constant panels collocated at their midpoints, G = (i/4) H0(kr) (time
factor e^{-i w t}), dp/dn = i w rho v_n; the log singularity of the self
panel integrated exactly (subtraction of (2i/pi) ln s), the others by
Gauss-Legendre; CHIEF points inside the section (rows of the interior
identity, solved by least squares) remove the irregular frequencies of the
direct formulation.  A rigid ground at y = ground_y is included by the
image Green's function G(x, y) + G(x, y').

Checks (tests/python/test_radiation.py): a pulsating and an oscillating
circular cylinder against sigma_n = 2 / (pi ka |H_n'(ka)|^2), to 1e-4,
including the irregular frequencies ka = 2.405 and 3.832; the baffled
piston's low-frequency limit k^2 S / (2 pi).

The 49E1 outline is a polygon from the section's published main dimensions
(height 149 mm, foot 125 mm, head 67 mm, web 14 mm; area within 5 % of the
62.9 cm^2 of EN 13674-1): an approximation of the rolled shape, enough for
a radiation efficiency (which depends on the overall size and shape).
"""
from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
from . import errors

__all__ = ["Section", "rail_49e1", "circle", "efficiency", "cylinder_efficiency",
           "rail_efficiency", "piston_efficiency", "wheel_efficiency"]

C_AIR = 343.0     # speed of sound, m/s (20 degrees C)
RHO_AIR = 1.21    # density of air, kg/m^3


@dataclasses.dataclass(frozen=True)
class Section:
    """A closed polygon (vertices counter-clockwise, m) and CHIEF points
    strictly inside it."""

    vertices: tuple
    chief: tuple
    name: str = "section"

    def panels(self, max_len):
        """Panel end points (n, 2) and (n, 2): every edge cut into pieces no
        longer than max_len."""
        v = np.asarray(self.vertices, float)
        a, b = [], []
        for i in range(len(v)):
            p, q = v[i], v[(i + 1) % len(v)]
            m = max(1, int(math.ceil(np.hypot(*(q - p)) / max_len)))
            s = np.arange(m + 1) / m
            pts = p + np.outer(s, q - p)
            a.append(pts[:-1])
            b.append(pts[1:])
        return np.vstack(a), np.vstack(b)

    @property
    def area(self) -> float:
        v = np.asarray(self.vertices, float)
        x, y = v[:, 0], v[:, 1]
        return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))

    @property
    def vertical_perimeter(self) -> float:
        """sum n_y^2 ds over the outline, m (pi a for a circle)."""
        a, b = self.panels(np.inf)
        d = b - a
        return float(np.sum(d[:, 0] ** 2 / np.hypot(d[:, 0], d[:, 1])))


def circle(radius, n=720):
    """A regular n-gon inscribed in a circle (the checks' cylinder)."""
    t = 2 * np.pi * np.arange(n) / n
    v = radius * np.column_stack([np.cos(t), np.sin(t)])
    rng = np.random.default_rng(7)  # fixed seed: deterministic CHIEF points
    r = radius * np.sqrt(rng.uniform(0.05, 0.6, 8))
    a = rng.uniform(0, 2 * np.pi, 8)
    chief = np.column_stack([r * np.cos(a), r * np.sin(a)])
    return Section(tuple(map(tuple, v)), tuple(map(tuple, chief)), f"circle r={radius}")


def rail_49e1():
    """The 49E1 outline (m), foot on y = 0, symmetric about x = 0."""
    half = [(62.5, 0.0), (62.5, 10.5), (7.0, 30.0), (7.0, 101.0), (33.5, 112.0),
            (33.5, 141.0), (22.0, 148.0), (0.0, 149.0)]
    right = [(x / 1000, y / 1000) for x, y in half]
    # counter-clockwise: bottom centre, right side up, top, left side down
    verts = _dedupe([(0.0, 0.0)] + right + [(-x, y) for x, y in reversed(right[:-1])])
    chief = ((0.0, 0.005), (0.03, 0.006), (-0.03, 0.006), (0.0, 0.06), (0.0, 0.13),
             (0.015, 0.125), (-0.02, 0.12), (0.002, 0.09))
    return Section(tuple(verts), chief, "49E1 (polygon)")


def _dedupe(verts):
    out = []
    for p in verts:
        if not out or np.hypot(p[0] - out[-1][0], p[1] - out[-1][1]) > 1e-12:
            out.append(p)
    if np.hypot(out[0][0] - out[-1][0], out[0][1] - out[-1][1]) < 1e-12:
        out.pop()
    return out


def scipy_special():
    """scipy.special, or a clear error: the noise modules need SciPy (an
    optional dependency of the package: pip install 'wheelrail[noise]')."""
    try:
        from scipy import special
    except ImportError:  # pragma: no cover - scipy is pinned in requirements.txt
        raise errors.WrValueError("rolling noise needs SciPy: pip install 'wheelrail[noise]'") from None
    return special


_GT, _GW = np.polynomial.legendre.leggauss(6)
_ST, _SW = np.polynomial.legendre.leggauss(16)


def _self_single(k, h):
    """int_{-h}^{h} (i/4) H0(k|s|) ds, the log singularity exact."""
    special = scipy_special()
    h = np.asarray(h, float)[..., None]
    s = 0.5 * h * (_ST + 1)
    w = 0.5 * h * _SW
    j = np.sum(w * special.j0(k * s), axis=-1)
    y = (np.sum(w * (special.y0(k * s) - (2 / np.pi) * np.log(s)), axis=-1)
         + (2 / np.pi) * (h[..., 0] * np.log(h[..., 0]) - h[..., 0]))
    return 0.25j * 2 * (j + 1j * y)


def _kernels(k, x, a, b, image_y=None):
    """S[i, j] = int_j G ds, D[i, j] = int_j dG/dn_y ds at points x (m, 2)
    by 6-point Gauss-Legendre: the free-field Green's function, or only its
    image part (ground at y = image_y)."""
    special = scipy_special()
    d = b - a
    ln = np.hypot(d[:, 0], d[:, 1])
    n = np.column_stack([d[:, 1], -d[:, 0]]) / ln[:, None]
    y = a[None, :, None, :] + 0.5 * (_GT[None, None, :, None] + 1) * d[None, :, None, :]
    wts = 0.5 * ln[None, :, None] * _GW[None, None, :]
    if image_y is not None:
        y[..., 1] = 2 * image_y - y[..., 1]
        n = n * np.array([1.0, -1.0])
    r_vec = y - x[:, None, None, :]
    r = np.hypot(r_vec[..., 0], r_vec[..., 1])
    kr = k * r   # real argument: H_n = J_n + i Y_n from the fast real Bessel functions
    S = np.sum(wts * 0.25j * (special.j0(kr) + 1j * special.y0(kr)), axis=2)
    rn = np.sum(r_vec * n[None, :, None, :], axis=-1)
    D = np.sum(wts * 0.25j * (-k) * (special.j1(kr) + 1j * special.y1(kr)) * rn / r, axis=2)
    return S, D


def _normals(a, b):
    d = b - a
    ln = np.hypot(d[:, 0], d[:, 1])
    return np.column_stack([d[:, 1], -d[:, 0]]) / ln[:, None], ln


def _solve(section, k, vn_of_normal, panel_len, ground_y):
    """Surface pressure p (rho = c = 1, omega = k) for the normal velocity
    vn_of_normal(n), and the panels' velocities, normals and lengths."""
    a, b = section.panels(panel_len)
    n, ln = _normals(a, b)
    mid = 0.5 * (a + b)
    pts = np.vstack([mid, np.asarray(section.chief, float).reshape(-1, 2)])
    S, D = _kernels(k, pts, a, b)
    idx = np.arange(len(a))
    S[idx, idx] = _self_single(k, 0.5 * ln)   # exact log singularity
    D[idx, idx] = 0.0                          # r is normal to n on a straight panel
    if ground_y is not None:
        Si, Di = _kernels(k, pts, a, b, ground_y)
        S, D = S + Si, D + Di
    vn = vn_of_normal(n)
    q = 1j * k * vn                      # dp/dn = i omega rho v_n
    A = -D
    A[idx, idx] += 0.5
    # least squares by the normal equations: the CHIEF-augmented matrix is
    # well conditioned, and LAPACK's SVD least squares is slow under
    # multithreaded BLAS on a loaded machine
    AH = A.conj().T
    p = np.linalg.solve(AH @ A, AH @ (-S @ q))
    return p, vn, ln


_MOTIONS = {"vertical": lambda n: n[:, 1], "pulsating": lambda n: np.ones(len(n))}


def efficiency(section, freqs, motion="vertical", c=C_AIR, panel_len=None, ground_y=None):
    """Radiation efficiency per frequency (Hz) of `section` for rigid
    vertical motion ("vertical") or uniform normal velocity ("pulsating"),
    free field or above a rigid ground at y = ground_y (m)."""
    if motion not in _MOTIONS:
        raise errors.WrValueError(f"motion = {motion!r}: expected 'vertical' or 'pulsating'")
    out = []
    for f in np.atleast_1d(np.asarray(freqs, float)):
        k = 2 * np.pi * f / c
        h = panel_len or min(0.004, 2 * np.pi / k / 12)  # 4 mm: ~1 % from the limit (O(h))
        p, vn, ln = _solve(section, k, _MOTIONS[motion], h, ground_y)
        power = 0.5 * np.real(np.sum(p * np.conj(vn) * ln))
        ref = 0.5 * np.sum(np.abs(vn) ** 2 * ln)
        out.append(power / ref)
    return np.array(out)


def cylinder_efficiency(ka, n):
    """Closed form for the n-th circumferential mode of an infinite
    cylinder: 2 / (pi ka |H_n'(ka)|^2) (n = 0 pulsating, 1 oscillating)."""
    special = scipy_special()
    ka = np.asarray(ka, float)
    return 2.0 / (np.pi * ka * np.abs(special.h1vp(n, ka)) ** 2)


@functools.lru_cache(maxsize=32)
def _rail_cached(section, freqs, ground_y, panel_len):
    return efficiency(section, np.array(freqs), "vertical", panel_len=panel_len, ground_y=ground_y)


def rail_efficiency(freqs, section=None, ground_y=None, panel_len=None):
    """The rail's vertical radiation efficiency at freqs (Hz), computed
    once per (section, frequencies, ground, panel length) and cached."""
    section = section or rail_49e1()
    return _rail_cached(section, tuple(float(f) for f in np.atleast_1d(freqs)), ground_y,
                        panel_len).copy()


@functools.lru_cache(maxsize=64)
def _gauss(n):
    return np.polynomial.legendre.leggauss(n)


def piston_efficiency(freqs, length, width, c=C_AIR, n=48):
    """Cached wrapper of _piston (one computation per geometry and bands)."""
    return _piston_cached(tuple(float(f) for f in np.atleast_1d(freqs)), float(length), float(width),
                          float(c), int(n)).copy()


@functools.lru_cache(maxsize=32)
def _piston_cached(freqs, length, width, c, n):
    return _piston(np.array(freqs), length, width, c, n)


def _piston(freqs, length, width, c=C_AIR, n=48):
    """A rigid rectangular piston in an infinite baffle (the half-sleeper's
    top face): sigma = (2k / (pi a b)) int_0^a int_0^b (a - u)(b - w)
    sin(k r) / r du dw, r = sqrt(u^2 + w^2) (the Rayleigh integral reduced
    by the rectangle's autocorrelation; sin(kr)/r is regular at r = 0).
    Gauss-Legendre with n points per wavelength-scaled piece."""
    a, b = float(length), float(width)
    res = []
    for f in np.atleast_1d(np.asarray(freqs, float)):
        k = 2 * np.pi * f / c
        nu = max(n, int(4 * k * a / np.pi) + 8)
        nw = max(n, int(4 * k * b / np.pi) + 8)
        tu, wu = _gauss(nu)
        tw, ww = _gauss(nw)
        u, w = 0.5 * a * (tu + 1), 0.5 * b * (tw + 1)
        U, W = np.meshgrid(u, w, indexing="ij")
        r = np.hypot(U, W)
        g = k * np.sinc(k * r / np.pi)        # sin(kr)/r
        val = np.einsum("i,j,ij->", 0.5 * a * wu * (a - u), 0.5 * b * ww * (b - w), g)
        res.append(2 * k / (np.pi * a * b) * val)
    return np.array(res)


def wheel_efficiency(freqs, radius, c=C_AIR):
    """The wheel's radial (vertical in-plane) motion, approximated by the
    rim as a cylinder of the wheel's radius oscillating across its axis:
    the n = 1 closed form (end effects and the web ignored)."""
    ka = 2 * np.pi * np.asarray(freqs, float) / c * float(radius)
    return cylinder_efficiency(ka, 1)
