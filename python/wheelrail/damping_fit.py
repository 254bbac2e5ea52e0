"""A damping law fitted to a measured complex dynamic stiffness K(f), as a
laboratory gives it for a rail pad (EN 13146-9: storage and loss stiffness
at a series of frequencies) or as a fitted track element's stiffness:

    fit = wr.fit_damping(f_hz, K, law="prony", branches=4)
    fit.k, fit.law          # static stiffness (N/m) and the law: a spring's k_pad and law
    fit.sigma, fit.residuals

Passive by construction (every law's stiffness and loss >= 0 at every
frequency, as wheelrail.Law's checks require):

* ``prony``  K = k + sum_j k_j z_j / (1 + z_j), z_j = i w tau_j, with tau_j
  log-spaced over the data's band (``prony_times``: 1 / (2 pi f) from the
  highest to the lowest frequency) is linear in (k, k_j): non-negative
  least squares (scipy.optimize.nnls) on the real and imaginary parts.
* ``viscous`` K = k + i w c and ``zener`` K = (k + k_inf z^a)/(1 + z^a)
  by bounded least squares (scipy.optimize.least_squares): k, c >= 0;
  k > 0, k_inf = k + dk with dk >= 0, log tau free, 0 < a < 1.

Every residual is relative, (K_fit - K) / |K| (real and imaginary parts),
so a decade of stiffness weighs as much as another.  The parameter
uncertainties are the linearised ones, sigma^2 = s^2 diag((J^T J)^-1) with
J the Jacobian of those residuals at the fit and s^2 = RSS / (2 n - p),
the data's scatter estimated from the fit itself (for NNLS, J is the design
matrix, and a parameter at its bound 0 gets the sigma of the free fit).
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import checks
from .laws import Law

LAWS = ("prony", "zener", "viscous")
MAX_BRANCHES = 16   # wr.h's WR_LAW_MAX_BRANCHES


@dataclasses.dataclass(frozen=True)
class DampingFit:
    """A fitted law: ``k`` the static stiffness K(0) (N/m), ``law`` the
    wheelrail.Law (give both to a spring: Attachment.with_law(spring, law,
    k_<spring>=k)); ``values``/``sigma`` {parameter: value / one standard
    deviation} in the law's vocabulary (k, c, k_inf, tau, alpha, k_branch_j);
    ``residuals`` (K_fit - K) / |K| per frequency (complex) and ``rms`` its
    root mean square over the real and imaginary parts."""

    k: float
    law: Law
    values: dict
    sigma: dict
    residuals: np.ndarray
    rms: float
    f_hz: np.ndarray

    def stiffness(self, f_hz) -> np.ndarray:
        """K(f) of the fitted law (N/m, complex)."""
        return self.law.stiffness(self.k, f_hz)


def prony_times(f_hz, branches: int) -> np.ndarray:
    """The relaxation times (s) a prony fit uses: ``branches`` log-spaced
    from 1 / (2 pi f_max) to 1 / (2 pi f_min) of the data (one per decade
    or so is what a band can resolve; a single branch sits at the band's
    geometric centre)."""
    f = np.asarray(f_hz, dtype=float)
    lo, hi = 1.0 / (2 * math.pi * f.max()), 1.0 / (2 * math.pi * f.min())
    if branches == 1:
        return np.array([math.sqrt(lo * hi)])
    return np.geomspace(lo, hi, branches)


def _check_data(f_hz, K):
    f = np.asarray(f_hz, dtype=float).ravel() if np.ndim(f_hz) else np.array([float(f_hz)])
    k = np.asarray(K, dtype=np.complex128).ravel()
    if f.size != k.size:
        raise checks.invalid(f"f_hz and K: {f.size} frequencies but {k.size} stiffnesses")
    for name, a in (("f_hz", f), ("K", k)):
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            raise checks.invalid(f"{name}[{bad[0]}] = {a[bad[0]]}: must be finite")
    bad = np.flatnonzero(f <= 0)
    if bad.size:
        raise checks.invalid(f"f_hz[{bad[0]}] = {f[bad[0]]} Hz: frequencies must be positive")
    if np.unique(f).size != f.size:
        raise checks.invalid("f_hz: frequencies must be distinct")
    bad = np.flatnonzero(np.abs(k) == 0)
    if bad.size:
        raise checks.invalid(f"K[{bad[0]}] = 0: the relative residuals need |K| > 0")
    return f, k


def _stack(z):
    return np.concatenate([z.real, z.imag])


def _covariance(J, r, p):
    """s^2 (J^T J)^-1 with s^2 = RSS / (m - p); pinv for a rank-deficient J,
    on the columns scaled to unit norm (the parameters' units differ by
    many decades, which pinv's relative cut would otherwise mistake for
    rank deficiency)."""
    m = J.shape[0]
    s2 = float(r @ r) / max(m - p, 1)
    norm = np.linalg.norm(J, axis=0)
    norm[norm == 0] = 1.0
    Jn = J / norm[None, :]
    return s2 * np.linalg.pinv(Jn.T @ Jn) / np.outer(norm, norm)


def _fit_prony(f, K, branches):
    from scipy.optimize import nnls
    w = 2 * math.pi * f
    tau = prony_times(f, branches)
    z = 1j * w[:, None] * tau[None, :]
    basis = np.concatenate([np.ones((f.size, 1)), z / (1 + z)], axis=1)   # K = basis @ [k, k_j]
    A = np.concatenate([basis.real, basis.imag]) / np.concatenate([np.abs(K)] * 2)[:, None]
    b = _stack(K / np.abs(K))
    x, _ = nnls(A, b)
    r = A @ x - b
    sig = np.sqrt(np.diag(_covariance(A, r, x.size)))
    names = ["k"] + [f"k_branch_{j}" for j in range(branches)]
    law = Law.prony(x[1:], tau)
    return x[0], law, dict(zip(names, x)), dict(zip(names, sig))


def _fit_nonlinear(f, K, law_name):
    from scipy.optimize import least_squares
    w = 2 * math.pi * f
    scale = np.abs(K)
    k_lo = float(np.min(K.real)) if np.min(K.real) > 0 else float(np.min(np.abs(K)))
    if law_name == "viscous":
        names = ["k", "c"]
        x0 = [max(k_lo, 1e-12), max(float(np.median(K.imag / w)), 0.0)]
        lower, upper = [0.0, 0.0], [np.inf, np.inf]

        def model(x):
            return x[0] + 1j * w * x[1]
    else:  # zener; x = (k, dk = k_inf - k, log tau, alpha)
        names = ["k", "k_inf", "tau", "alpha"]
        x0 = [max(k_lo, 1e-12), max(float(np.max(K.real)) - k_lo, 1e-3 * k_lo),
              math.log(1.0 / (2 * math.pi * math.sqrt(f.min() * f.max()))), 0.5]
        lower, upper = [0.0, 0.0, -np.inf, 1e-6], [np.inf, np.inf, np.inf, 1 - 1e-6]

        def model(x):
            za = (1j * w * math.exp(x[2])) ** x[3]
            return (x[0] + (x[0] + x[1]) * za) / (1 + za)
    xs = np.array([abs(v) if v != 0 else 1.0 for v in x0])   # parameter scales

    def resid(u):
        return _stack((model(u * xs) - K) / scale)
    sol = least_squares(resid, np.array(x0) / xs, bounds=(np.array(lower) / xs,
                                                         np.array(upper) / xs), x_scale="jac")
    x = sol.x * xs
    cov = _covariance(sol.jac / xs[None, :], sol.fun, x.size)   # in x's units
    sig = np.sqrt(np.diag(cov))
    if law_name == "viscous":
        values, sigma = dict(zip(names, x)), dict(zip(names, sig))
        return x[0], Law.viscous(x[1]), values, sigma
    # back to the law's parameters: k_inf = k + dk, tau = e^{log tau}
    J = np.eye(4)
    J[1, 0] = 1.0
    J[2, 2] = math.exp(x[2])
    cov = J @ cov @ J.T
    values = {"k": x[0], "k_inf": x[0] + x[1], "tau": math.exp(x[2]), "alpha": x[3]}
    sigma = dict(zip(names, np.sqrt(np.diag(cov))))
    return x[0], Law.zener(values["k_inf"], values["tau"], values["alpha"]), values, sigma


def fit_damping(f_hz, K, law: str = "prony", branches: int = 4) -> DampingFit:
    """Fit a passive damping law to the complex dynamic stiffness K (N/m)
    measured at frequencies f_hz (Hz, positive, distinct): see the module
    docstring.  branches: the number of prony branches (1 .. 16; the data
    need at least as many frequencies as parameters)."""
    checks.choice(law, "law", LAWS)
    f, k = _check_data(f_hz, K)
    branches = checks.integer(branches, "branches", minimum=1, maximum=MAX_BRANCHES)
    p = {"prony": branches + 1, "viscous": 2, "zener": 4}[law]
    if f.size < p:  # fewer and the fit has no residual left to estimate its scatter from
        raise checks.invalid(f"f_hz: {f.size} frequencies are too few for a {law} law with {p} "
                             f"parameters (at least {p})")
    if law == "prony":
        k0, fitted, values, sigma = _fit_prony(f, k, branches)
    else:
        k0, fitted, values, sigma = _fit_nonlinear(f, k, law)
    if not k0 > 0:
        raise checks.invalid(f"fit_damping: the fitted static stiffness is {k0:g} N/m; a spring "
                             "needs k > 0 (do the data reach low enough frequencies?)")
    fitted.check(k0, "fitted law")
    res = (fitted.stiffness(k0, f) - k) / np.abs(k)
    rms = float(np.sqrt(np.mean(_stack(res) ** 2)))
    return DampingFit(float(k0), fitted, {n: float(v) for n, v in values.items()},
                      {n: float(v) for n, v in sigma.items()}, res, rms, f)
