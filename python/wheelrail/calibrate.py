"""Fit track parameters to measurements: ``wr.fit_track``.

    import wheelrail as wr
    meas = wr.ReceptanceData(f_hz, G_measured, x=0.272)        # complex, m/N
    fit = wr.fit_track(start_track, [meas, wr.DecayRateData(bands, dr)],
                       ["k_pad", "eta_pad", "k_ballast", "eta_ballast"],
                       bounds={"k_pad": (50e6, 2e9)})
    fit.track, fit.values, fit.sigma, fit.correlation, fit.warnings

Method.  The unknowns are theta = ln(p / p_start) (a stiffness and a loss
factor are then on the same footing, and every parameter stays positive);
SciPy's trust-region reflective ``least_squares`` minimises the sum of the
squared residuals of all data (``wheelrail.fitdata``: differences of
logarithms times the weights) within the bounds, which become bounds on
theta.  The Jacobian J at the solution gives the covariance of theta,
    C = s^2 (J^T J)^-1,   s^2 = sum r^2 / (m - n),
the data's scatter s estimated from the residuals themselves (m residuals,
n parameters), so that unweighted data need no noise level; ``sigma`` is p
times the standard deviation of theta (a relative error, to first order).

Identifiability.  J (columns per ln p: dimensionless, comparable as they
are) is decomposed (SVD).  A singular value below ``IDENTIFIABLE`` (1e-6) of the largest means that
some combination of parameters does not change the residuals: that
combination is reported by name and its parameters get an infinite
uncertainty (e.g. rail.kappa and rail.G, which enter the model only as
kappa G).  A correlation above ``CORRELATED`` (0.95) in magnitude is
reported too: the data fix a combination much better than each parameter.
Both are issued as ``wheelrail.calibrate.IdentifiabilityWarning`` and kept
in ``FitResult.warnings``.
"""
from __future__ import annotations

import dataclasses
import math
import time
import warnings

import numpy as np

from . import checks, params as P
from .checks import invalid
from .fitdata import DecayRateData, FeatureData, ReceptanceData, as_data_list
from .track import Track

__all__ = ["FitResult", "FitWarning", "IdentifiabilityWarning", "fit_track", "ReceptanceData",
           "DecayRateData", "FeatureData"]

#: smallest relative singular value of the Jacobian (in ln p) taken as identifiable
IDENTIFIABLE = 1e-6
#: correlation magnitude above which a pair is reported
CORRELATED = 0.95
#: default bounds: the start value divided and multiplied by this
DEFAULT_RANGE = 10.0
#: default limit of the estimated duration of a fit, s
TIME_LIMIT = 300.0
#: iterations of a typical fit, for the estimate of its duration (four
#: paper-track parameters from a start within a factor 2: 16 iterations,
#: 37 s for 3000 frequencies at 0.14 s per evaluation, estimate 25 s)
TYPICAL_ITERATIONS = 20


def estimated_seconds(seconds_per_evaluation: float, n_params: int) -> float:
    """Estimated duration of a fit: each iteration evaluates the model once
    and twice per parameter for the 3-point Jacobian."""
    return seconds_per_evaluation * (2 * n_params + 1) * TYPICAL_ITERATIONS


class FitWarning(UserWarning):
    """A fit result to be used with care (wr.fit_track)."""


class IdentifiabilityWarning(FitWarning):
    """Some fitted parameters are not determined by the data."""


@dataclasses.dataclass
class FitResult:
    """Outcome of wr.fit_track.

    track        the fitted wr.Track
    params       parameter names; start, values, sigma (SI, 1 s.d.), at_bound
    sigma_log    s.d. of ln p (relative uncertainty); inf where not identifiable
    correlation  (n, n) correlation matrix of the parameters (nan in the rows
                 and columns of parameters that are not identifiable)
    residuals    the weighted log residuals at the solution, one array per data item
    scatter      s, the residuals' RMS corrected for the fitted parameters
    cost, success, message, nfev   from scipy.optimize.least_squares
    singular_values  of the Jacobian in ln p, relative to the largest
    warnings     identifiability messages (also issued as IdentifiabilityWarning)
                 and, if the optimiser stopped early, that (FitWarning)
    """

    track: Track
    params: list
    start: np.ndarray
    values: np.ndarray
    sigma: np.ndarray
    sigma_log: np.ndarray
    correlation: np.ndarray
    residuals: list
    scatter: float
    cost: float
    success: bool
    message: str
    nfev: int
    singular_values: np.ndarray
    at_bound: np.ndarray
    warnings: list
    data: list
    start_track: Track

    def table(self) -> str:
        """Parameters, start, fitted value and uncertainty as text lines."""
        lines = [f"{'parameter':<22} {'start':>12} {'fitted':>12} {'sigma':>10}"]
        for i, n in enumerate(self.params):
            flag = "  (at a bound)" if self.at_bound[i] else ""
            lines.append(f"{n:<22} {self.start[i]:12.6g} {self.values[i]:12.6g} "
                         f"{self.sigma[i]:10.3g}{flag}")
        return "\n".join(lines)


def _bounds(ps, start, bounds):
    bounds = dict(bounds or {})
    names = {p.name for p in ps}
    lo, hi = np.empty(len(ps)), np.empty(len(ps))
    for i, p in enumerate(ps):
        key = next((k for k in bounds if k == p.name or k == p.field and p.name.endswith("." + k)),
                   None)
        if key is None:
            lo[i], hi[i] = start[i] / DEFAULT_RANGE, start[i] * DEFAULT_RANGE
            continue
        pair = bounds.pop(key)
        try:
            a, b = (checks.number(v, f"bounds[{key!r}]", positive=True) for v in pair)
        except TypeError:
            raise invalid(f"bounds[{key!r}] = {checks.shown(pair)}: expected (low, high)") from None
        if not a < start[i] < b:
            raise invalid(f"bounds[{key!r}] = ({a:g}, {b:g}): the start value {start[i]:g} must "
                          "lie strictly inside")
        lo[i], hi[i] = a, b
    if bounds:
        raise invalid(f"bounds: {', '.join(map(repr, bounds))} not among the fitted parameters "
                      f"({', '.join(sorted(names))})")
    return np.log(lo / start), np.log(hi / start)


def _identifiability(ps, jac):
    """(sigma multiplier per parameter (inf where unidentifiable),
    correlation, relative singular values, messages)."""
    # No column scaling: the unknowns are ln p, all dimensionless, so a
    # column's size is the parameter's real leverage (scaling would blow a
    # parameter of negligible effect up to a well-determined one).
    n = len(ps)
    msgs = []
    u, s, vt = np.linalg.svd(jac, full_matrices=False)
    rel = s / s[0] if s.size and s[0] > 0 else np.zeros_like(s)
    keep = rel > IDENTIFIABLE
    vk = vt[keep]
    cov = (vk.T / s[keep] ** 2) @ vk  # pseudo-inverse of J^T J
    free = np.zeros(n, dtype=bool)
    for k in np.flatnonzero(~keep):
        v = vt[k]
        involved = [i for i in range(n) if abs(v[i]) > 0.1]
        free[involved] = True
        if len(involved) == 1:
            msgs.append(f"not identifiable: the data hardly depend on {ps[involved[0]].name} "
                        f"(relative singular value {rel[k]:.1e}); leave it out of the fit")
        elif involved:
            combo = " ".join(f"{'+' if v[i] > 0 else '-'} {abs(v[i]):.2f} ln {ps[i].name}"
                             for i in involved)
            combo = combo[2:] if combo.startswith("+ ") else "-" + combo[2:]
            msgs.append(f"not identifiable: the data do not change along {combo} "
                        f"(relative singular value {rel[k]:.1e}); "
                        f"{', '.join(ps[i].name for i in involved)} cannot be fitted together")
    sd = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = cov / np.outer(sd, sd)
    corr[~np.isfinite(corr)] = 0.0
    np.fill_diagonal(corr, 1.0)
    for i in range(n):
        for j in range(i + 1, n):
            if abs(corr[i, j]) > CORRELATED and not (free[i] or free[j]):
                msgs.append(f"strongly correlated: {ps[i].name} and {ps[j].name} "
                            f"(correlation {corr[i, j]:+.3f}); the data fix a combination of them "
                            "much better than each")
    sd[free] = np.inf
    # the pseudo-inverse says nothing about a direction the data do not
    # see: correlations with such parameters are undefined (nan)
    corr[free, :] = np.nan
    corr[:, free] = np.nan
    corr[free, free] = 1.0
    return sd, corr, rel, msgs


def fit_track(track, data, params, bounds=None, *, max_evaluations: int = 200,
              tolerance: float = 1e-8, warn: bool = True,
              time_limit: float | None = TIME_LIMIT) -> FitResult:
    """Least-squares fit of ``params`` of ``track`` to ``data`` (see the
    module doc).

    track    the start: a wr.Track (its values are the starting point)
    data     a ReceptanceData, DecayRateData or FeatureData, or a list of them
    params   parameter names (wheelrail.params; list or comma-separated);
             wheel parameters are refused (they enter no track data)
    bounds   {name: (low, high)} in SI, around the start value; default
             start / 10 .. start * 10
    max_evaluations  of the residuals (each costs the receptance, decay
             rate or feature search of all data)
    tolerance        ftol = xtol = gtol of least_squares
    warn     issue the identifiability messages as IdentifiabilityWarning
    time_limit  s: the fit is refused (WrValueError with the estimate) when
             its estimated duration exceeds this (see estimated_seconds);
             None for no limit
    """
    try:
        from scipy.optimize import least_squares
    except ImportError:  # pragma: no cover - scipy is pinned in requirements.txt
        raise invalid("wr.fit_track needs SciPy: pip install 'wheelrail[calibrate]'") from None
    checks.instance(track, Track, "track")
    items = as_data_list(data)
    ps = P.parse_list(params, track)
    for p in ps:
        if p.group == "wheel":
            raise invalid(f"parameter {p.name}: the wheel does not enter track data; fit track "
                          "parameters only")
    max_evaluations = checks.integer(max_evaluations, "max_evaluations", minimum=1)
    tolerance = checks.number(tolerance, "tolerance", positive=True)
    m = sum(d.size for d in items)
    if m <= len(ps):
        raise invalid(f"data: {m} residual(s) for {len(ps)} parameter(s); need more data than "
                      "parameters (the scatter is estimated from the rest)")
    start = np.array([P.get(p, track) for p in ps])
    lo, hi = _bounds(ps, start, bounds)

    def model(theta):
        t, _ = P.apply(track, list(zip(ps, np.exp(theta))))
        return t

    def residuals(theta):
        t = model(theta)
        return np.concatenate([d.residuals(t) for d in items])

    if time_limit is not None:
        time_limit = checks.number(time_limit, "time_limit", positive=True, unit="s")
        t0 = time.perf_counter()
        residuals(np.zeros(len(ps)))
        estimate = estimated_seconds(time.perf_counter() - t0, len(ps))
        if estimate > time_limit:
            raise invalid(f"data: {m} residuals for {len(ps)} parameter(s): one evaluation of the "
                          f"model took {time.perf_counter() - t0:.3g} s, so the fit would take "
                          f"about {estimate:.0f} s, above time_limit = {time_limit:g} s; thin the "
                          "data (fewer frequencies), fit fewer parameters or raise time_limit")

    res = least_squares(residuals, np.zeros(len(ps)), bounds=(lo, hi), method="trf",
                        jac="3-point", x_scale=1.0, ftol=tolerance, xtol=tolerance,
                        gtol=tolerance, max_nfev=max_evaluations)
    fitted = model(res.x)
    fitted.name = f"{track.name} (fitted)"
    r = res.fun
    scatter = math.sqrt(float(r @ r) / (m - len(ps)))
    sd_unit, corr, rel, msgs = _identifiability(ps, res.jac)
    sd_log = scatter * sd_unit
    at_bound = res.active_mask != 0
    for i in np.flatnonzero(at_bound):
        msgs.append(f"{ps[i].name} ended at a bound: its uncertainty assumes it is free")
    if warn:
        for msg in msgs:
            warnings.warn(msg, IdentifiabilityWarning, stacklevel=2)
    if not res.success:
        msgs.append(f"the optimiser stopped before converging: {res.message}")
        if warn:
            warnings.warn(msgs[-1], FitWarning, stacklevel=2)
    values = start * np.exp(res.x)
    split = np.cumsum([d.size for d in items])[:-1]
    return FitResult(
        track=fitted, params=[p.name for p in ps], start=start, values=values,
        sigma=values * sd_log, sigma_log=sd_log, correlation=corr,
        residuals=np.split(r, split), scatter=scatter, cost=float(res.cost),
        success=bool(res.success), message=str(res.message), nfev=int(res.nfev),
        singular_values=rel, at_bound=at_bound, warnings=msgs, data=items, start_track=track)
