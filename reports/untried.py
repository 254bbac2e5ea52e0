"""Readings of the publication that earlier versions of this report did not
run, for its two large misses (the steady-state harmonics, the stiff-pad
damper attenuation):

* Eq. 16 as printed: the fixed-point kernel g(Vt, Vt, t − τ), the
  receiver's own Green's function at every lag, instead of the moving
  source g(Vt, Vτ, t − τ) of its Eq. 14 (which libwr implements).  The
  table K[p][k] = ∫ g(x_p, x_p, s) φ(s − kΔt) ds is built here from the
  receptance and run through wr.Kernel.from_table;
* the rail-damper parameters read per damper (a pair on each rail per bay:
  twice Table 1's masses and stiffnesses), per track (the two rails share
  Table 1's damper: half on each rail), and the damper placed at a quarter
  of the bay instead of mid-span.

Checks: the fixed-point table's lag 0 is the moving table's (source and
receiver coincide at lag 0); the same quadrature applied to the moving
source reproduces libwr's own table at the first lags; the phase
interpolation is checked at a phase it did not use.
"""
from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline

import wheelrail as wr

#: exact rows of the fixed-point table per bay (every other row is a cubic
#: spline in the phase: g(x, x, t) is smooth in x between the sleepers)
FIXED_ROWS = 17
#: lags of the moving table checked against the same quadrature
CHECK_LAGS = 8


def _grid(kernel):
    """Midpoint frequency grid f_n = (n + 1/2)/T (Hz) with T = N Δt: twice the
    memory plus margin (the midpoint sum is anti-periodic, valid for
    |t| < T/2), up to the first zero of the hat's transform, 1/Δt."""
    n = int(np.ceil(2.0 * (kernel.memory + 0.05) / kernel.dt))
    period = n * kernel.dt
    return (np.arange(n) + 0.5) / period, 1.0 / period


def hat_integrals(track, x, xi, lags, kernel):
    """∫ g(x, xi, s) φ(s − kΔt) ds for k in ``lags`` (all >= 1: whole hats, on
    which the truncation does nothing): 2 Σ Re[G(f) Δt sinc²(fΔt) e^{iωkΔt}] Δf,
    summed by one FFT (t_k = kΔt on the grid of T = NΔt)."""
    f, df = _grid(kernel)
    n = f.size
    c = track.receptance(x, xi, f) * kernel.dt * np.sinc(f * kernel.dt) ** 2
    k = np.asarray(lags, int)
    s = n * np.fft.ifft(c)[k] * np.exp(1j * np.pi * k / n)  # the half-step shift of the midpoints
    return 2.0 * df * np.real(s)


def fixed_point_table(track, kernel):
    """(table [P, M+1], interpolation check, quadrature check) of Eq. 16's
    kernel on ``kernel``'s grid (its lag 0 taken from ``kernel``)."""
    P, M1 = kernel.table.shape
    lags = np.arange(1, M1)
    rows = np.unique(np.round(np.linspace(0, P, FIXED_ROWS)).astype(int))
    exact = np.array([hat_integrals(track, p * kernel.step, p * kernel.step, lags, kernel)
                      for p in rows])
    # rows[-1] == P is the next sleeper: the same point as phase 0
    spline = CubicSpline(rows, exact, axis=0)
    table = np.empty((P, M1))
    table[:, 0] = kernel.table[:, 0]
    table[:, 1:] = spline(np.arange(P))
    # a phase between two exact rows, computed exactly
    p_mid = int((rows[1] + rows[2]) // 2)
    direct = hat_integrals(track, p_mid * kernel.step, p_mid * kernel.step, lags, kernel)
    interp_err = float(np.max(np.abs(table[p_mid, 1:] - direct)) / np.max(np.abs(direct)))
    # the same quadrature with the source moving: libwr's own table at lags 1..CHECK_LAGS
    k = np.arange(1, CHECK_LAGS + 1)
    mov = np.array([hat_integrals(track, 0.0, -kk * kernel.step, [kk], kernel)[0] for kk in k])
    quad_err = float(np.max(np.abs(mov - kernel.table[0, k])) / np.max(np.abs(kernel.table[0, k])))
    return table, interp_err, quad_err


def fixed_point_kernel(case, track):
    """(moving kernel, Eq. 16 kernel, checks) for a case's grid."""
    moving = case.build_kernel(track)
    table, interp_err, quad_err = fixed_point_table(track, moving)
    return moving, wr.Kernel.from_table(table, moving.dt, moving.step), (interp_err, quad_err)


def _dampers(track, scale=1.0, x=None):
    """``track`` with each damper's masses and stiffnesses times ``scale``
    (the frequencies kept) and, if given, at ``x`` in the bay."""
    atts = []
    for a in track.attachments:
        if a.kind == "damper":
            p = dict(a.params)
            for n in ("m1", "m2", "k1", "k2"):
                p[n] *= scale
            a = wr.Attachment.make("damper", a.x if x is None else x, **p)
        atts.append(a)
    return atts


def damper_readings(track):
    """{key: (label, track with dampers)} of the damper readings."""
    bay = track.bay
    out = {}
    for key, label, scale, x in (
            ("per_damper", "per damper: a pair per bay (×2)", 2.0, None),
            ("per_track", "per track: half on each rail (×0.5)", 0.5, None),
            ("quarter", "at a quarter of the bay", 1.0, bay / 4)):
        out[key] = (label, wr.Track(track.rail, bay, _dampers(track, scale, x),
                                    name=f"{track.name} ({label})"))
    return out
