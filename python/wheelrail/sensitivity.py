"""Elasticities e = d ln q / d ln p of model outputs q with respect to model
parameters p: a 1 % change of p changes q by about e %.

    import wheelrail as wr
    s = wr.sensitivity(wr.Track.paper("stiff", 0.544),
                       ["pinned_pinned.f_hz", "antiresonance1.f_hz", "decay_rate@1000"],
                       ["rail.E", "sleeper.k_pad", "sleeper.m_sleeper"])
    s.elasticity          # (quantities, params)
    print(s.to_csv())

Quantities: ``wheelrail.quantities`` (receptance features, decay rate per
band, smooth-rail harmonics, RMS, band levels, damper attenuation).
Parameters: ``wheelrail.params`` (rail.E ... bay, <kind>.<param> from the
attachment table, wheel.mass/hertz/load).

Method.  Central differences in ln p: e = (ln q(p e^h) - ln q(p e^-h)) / 2h.
The error of that estimate is (h^2/6) d^3 ln q / d(ln p)^3 plus the noise of
q divided by h.  The step h = 0.01 (p changed by +-1 %) balances the two:
the outputs vary with ln p on scales of order 0.1 or more (a resonance level
changes over its half-power width, a relative width ~ the loss factors
0.1-0.6), so the truncation error is ~ 1e-4/6/0.01 ~ 2e-3 of e at worst,
while the receptance features are refined to 1e-10 and the runs are
deterministic, so their noise over h is ~1e-8.  Every elasticity is
computed again with h/2 (unless check=False); since the truncation error falls as h^2, the two
differ by 3/4 of the error of the first, and ``error`` reports 4/3 of that
difference.  ``converged`` is False where that estimate exceeds
``tolerance`` (absolute 0.01, or 2 % of |e|): then the quantity is not a
smooth function of p at that scale (e.g. a feature that changed identity).

Every evaluation (2 steps, or 1 without the check, x 2 signs x parameters
+ the base point) is a task
of ``wr.sweep``: run in parallel on its executor, identical tasks computed
once, and runs that share a kernel built once.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import checks, params as P, quantities as Q
from .checks import invalid
from .contact import RunArrays
from .evaluation import (FeatureOptions, StaticTask, point_case, reduce_run, without_dampers)
from .sweep import Case, TrackSpec, sweep
from .track import Track

__all__ = ["Sensitivity", "sensitivity", "STEP"]

#: default step in ln p (see the module doc)
STEP = 0.01
#: |e(h) - e(h/2)| * 4/3 allowed: absolute, relative
TOLERANCE = (0.01, 0.02)


@dataclasses.dataclass
class Sensitivity:
    """Result of wr.sensitivity.  Arrays are (len(quantities), len(params)).

    elasticity   d ln q / d ln p with step ``step`` (nan: q undefined at a
                 perturbed point, e.g. a feature that vanished)
    check        the same with step/2
    error        estimated error of ``elasticity`` (4/3 |elasticity - check|)
    converged    error within the tolerance (absolute 0.01 or 2 %)
    values       q at the base point (Hz, m/N, dB/m, N, m or dB)
    base         p at the base point (SI)
    """

    quantities: list
    params: list
    elasticity: np.ndarray
    check: np.ndarray
    error: np.ndarray
    converged: np.ndarray
    values: np.ndarray
    base: np.ndarray
    step: float

    def rows(self):
        """(quantity, parameter, elasticity, check, error) per pair."""
        for i, q in enumerate(self.quantities):
            for j, p in enumerate(self.params):
                yield q, p, self.elasticity[i, j], self.check[i, j], self.error[i, j]

    def to_csv(self) -> str:
        lines = ["quantity,parameter,elasticity,elasticity_half_step,error_estimate"]
        for q, p, e, c, err in self.rows():
            lines.append(f"{q},{p},{e:.6g},{c:.6g},{err:.3g}")
        return "\n".join(lines) + "\n"

    def heatmap(self, path, title=None):
        """Write a heat map of the elasticities (PNG, via matplotlib;
        written atomically)."""
        from .sensitivity_plot import heatmap
        heatmap(self, path, title)


def _template(case, track):
    if case is None:
        return Case(track, length=30 * track.bay)
    if isinstance(case, dict):
        return Case(track, **case)
    checks.instance(case, Case, "case", "a wr.Case (its track is replaced) or a dict of its fields")
    return case.replace(track=track)


def _tasks_of(point, qs, template, fopts, bands, lines, base_bay):
    """The sweep tasks of one evaluation point (track, wheel fields)."""
    track, wheel = point
    spec = TrackSpec.of(track)
    tasks = {}
    sources = {q.source for q in qs}
    if sources & {"features", "decay"}:
        tasks["static"] = StaticTask(spec, fopts if "features" in sources else None,
                                     tuple(bands) if "decay" in sources else (), lines)
    if "smooth" in sources:
        tasks["smooth"] = point_case(template, spec, wheel, base_bay).replace(kind="smooth")
    if sources & {"rough", "attenuation"}:
        tasks["rough"] = point_case(template, spec, wheel, base_bay).replace(kind="rough")
    if "attenuation" in sources:
        tasks["rough0"] = point_case(template, without_dampers(spec), wheel,
                                     base_bay).replace(kind="rough")
    return tasks


def _outputs(results, qs):
    """{source: {key: value}} of one point from its task results."""
    out = dict(results["static"]) if "static" in results else {}
    by = {}
    for q in qs:
        by.setdefault(q.source, []).append(q.key)
    if "smooth" in by:
        out["smooth"] = reduce_run("smooth", results["smooth"], by["smooth"])
    if "rough" in by:
        out["rough"] = reduce_run("rough", results["rough"], by["rough"])
    if "attenuation" in by:
        a1 = reduce_run("rough", results["rough"], by["attenuation"])
        a0 = reduce_run("rough", results["rough0"], by["attenuation"])
        out["attenuation"] = {k: a0[k] - a1[k] for k in a1}  # dB: level without - with
    return out


def _given(base_runs, base_tasks):
    """{task: result} of the base point's runs given by the caller."""
    if base_runs is None:
        return {}
    if not isinstance(base_runs, dict):
        raise invalid(f"base_runs = {checks.shown(base_runs)}: expected a dict "
                      "{'smooth' | 'rough' | 'rough0': CaseResult}")
    out = {}
    for name, r in base_runs.items():
        if name not in ("smooth", "rough", "rough0"):
            raise invalid(f"base_runs: key {name!r}: expected 'smooth', 'rough' or 'rough0'")
        if name in base_tasks:  # a run the quantities do not need is ignored
            checks.instance(r, RunArrays, f"base_runs[{name!r}]", "a run result (wr.sweep)")
            out[base_tasks[name]] = r
    return out


def _base_value(q, out):
    v = out.get(q.source, {}).get(q.key)
    return float("nan") if v is None else float(v)


def sensitivity(track, quantities, params=None, *, case=None, step: float = STEP,
                features: FeatureOptions | dict | None = None, lines_per_band: int = 64,
                executor=None, workers: int | None = None, progress=None,
                base_runs: dict | None = None, check: bool = True) -> Sensitivity:
    """Elasticities d ln q / d ln p (see the module doc).

    track       a wr.Track (or anything wr.TrackSpec.of accepts)
    quantities  names (list or comma-separated; wheelrail.quantities)
    params      names (wheelrail.params); default every parameter of the
                track and the wheel (wheelrail.params.names_of)
    case        the moving-wheel run for run quantities: a wr.Case (its track
                is replaced) or a dict of wr.Case fields; default 60 m/s over
                30 bays, Table 1 wheel.  Rough quantities use kind="rough"
                with its seed, harmonics kind="smooth"; attenuation runs the
                track with and without its dampers on the same roughness.
    step        h in ln p (default 0.01, i.e. +-1 %); also computed with h/2
    check       compute the h/2 check (default); False halves the runs and
                leaves ``check`` and ``error`` NaN and ``converged`` False
                (not checked), for callers that only show the elasticities
    features    where the receptance features are searched (FeatureOptions
                or a dict of its fields: x, xi, fmin, fmax, n)
    executor, workers, progress   as for wr.sweep
    base_runs   runs of the base point already made elsewhere (e.g. in a
                larger sweep), reused instead of run again: {"smooth" |
                "rough" | "rough0": CaseResult}, each the result of the case
                this function would run there (the track, the case's fields;
                "rough0": the track without its dampers).  Only their
                numbers are read.
    """
    track = TrackSpec.of(track).build() if not isinstance(track, Track) else track
    qs = Q.parse_list(quantities)
    ps = P.parse_list(P.names_of(track) if params is None else params, track)
    h = checks.number(step, "step", positive=True)
    steps = (h, 0.5 * h) if checks.flag(check, "check") else (h,)
    if h > 0.2:
        raise invalid(f"step = {h:g}: at most 0.2 in ln p (a central difference over a factor "
                      f"{math.exp(2 * h):.3g} is no derivative)")
    if isinstance(features, dict):
        features = FeatureOptions(**features)
    fopts = features or FeatureOptions()
    if any(q.source == "attenuation" for q in qs) and not track.has_dampers:
        raise invalid("attenuation quantities need a track with dampers (they compare the "
                      "track with and without them)")
    template = _template(case, track)
    bands = sorted({q.key[0] for q in qs if q.source == "decay"})
    wheel0 = {f: getattr(template, f) for f in P.WHEEL.values()}

    points = [(track, wheel0)]
    for hh in steps:
        for p in ps:
            for sign in (1.0, -1.0):
                points.append(P.apply(track, [(p, math.exp(sign * hh))], wheel0))
    per_point = [_tasks_of(pt, qs, template, fopts, bands, lines_per_band, track.bay)
                 for pt in points]
    given = _given(base_runs, per_point[0])
    unique = [t for t in dict.fromkeys(t for tasks in per_point for t in tasks.values())
              if t not in given]
    results = dict(zip(unique, sweep(unique, executor=executor, workers=workers,
                                     progress=progress)))
    results.update(given)
    outs = [_outputs({k: results[t] for k, t in tasks.items()}, qs) for tasks in per_point]

    nq, npar = len(qs), len(ps)
    logs = np.array([[q.log_value(o) for q in qs] for o in outs[1:]])  # (2 steps or 1) x 2 npar, nq
    logs = logs.reshape(len(steps), npar, 2, nq)
    e = np.full((2, nq, npar), np.nan)  # e[1] stays NaN without the check
    for s, hh in enumerate(steps):
        e[s] = ((logs[s, :, 0, :] - logs[s, :, 1, :]) / (2.0 * hh)).T
    err = 4.0 / 3.0 * np.abs(e[0] - e[1])
    ok = err <= np.maximum(TOLERANCE[0], TOLERANCE[1] * np.abs(e[0]))  # NaN (no check): False
    return Sensitivity(
        quantities=[q.name for q in qs], params=[p.name for p in ps],
        elasticity=e[0], check=e[1], error=err, converged=ok & np.isfinite(e[0]),
        values=np.array([_base_value(q, outs[0]) for q in qs]),
        base=np.array([P.get(p, track, template) for p in ps]), step=h)
