"""Sweeps: run many independent moving-wheel cases, in parallel, anywhere.

    import wheelrail as wr
    cases = [wr.Case(wr.Track.paper("stiff", 0.544, dampers=d), speed=v, kind="rough", seed=1)
             for d in (False, True) for v in (40.0, 60.0, 80.0)]
    results = wr.sweep(cases)                  # local process pool, os.cpu_count() workers
    results[0].contact_force                   # N, one value per step

    # a cluster: any concurrent.futures.Executor works, e.g. Dask's
    from dask.distributed import Client
    with Client("tcp://scheduler:8786") as client:
        results = wr.sweep(cases, executor=client.get_executor())

A ``Case`` is a plain, picklable description (the track as its parameters,
never a libwr handle), so it travels to any worker process or machine.
Results come back in the order of ``cases`` and do not depend on the
executor or on the number of workers: each case is computed by the same
deterministic code from its description alone (the kernel table does not
depend on its thread count, and a seed fixes the roughness bit for bit).

Cases that share a kernel (same track, speed, step, memory, f_max) are sent
to a worker together, which builds the kernel once (the expensive part) and
runs them one after the other: a smooth and a rough run of one track cost
one kernel.

Anything with a ``run()`` method that returns a picklable value may also be
listed (user-defined task types); it is run as its own task.

The default pool starts its workers with multiprocessing's "forkserver" (or
"spawn"), so a script that calls ``wr.sweep`` at top level needs the usual
``if __name__ == "__main__":`` guard, as for any process pool.
"""
from __future__ import annotations

import concurrent.futures as cf
import ctypes
import dataclasses
import multiprocessing
import os
import time
from typing import Any, Callable, Sequence

import numpy as np

from . import checks, defaults, errors
from ._native import lib
from .checks import invalid as _invalid
from .contact import RunArrays, Wheel
from .contact import kernel as make_kernel
from .simulation import simulate
from .track import Attachment, Rail, Track
from .train import KernelSet, common_step
from .vehicle import Vehicle
from .trackfile import load_track, parse_track

__all__ = ["Case", "CaseFailure", "CaseResult", "Excitation", "SweepError", "TrackSpec", "sweep"]

KINDS = ("smooth", "rough")


# ---------------------------------------------------------------- track description
@dataclasses.dataclass(frozen=True)
class TrackSpec:
    """A picklable, hashable description of a ``wr.Track`` (rail, bay,
    attachments, name): what a worker needs to rebuild the track.

    ``TrackSpec.of(x)`` accepts a ``wr.Track``, a ``TrackSpec``, a dict
    ``{"pad": "stiff", "bay": 0.544, "dampers": True}`` (a paper track), or a
    path to a track file (TOML).  ``spec.build()`` makes the ``wr.Track``.
    """

    rail: Rail
    bay: float
    attachments: tuple
    name: str = "custom track"

    @classmethod
    def of(cls, track) -> "TrackSpec":
        if isinstance(track, TrackSpec):
            return track
        if isinstance(track, Track):
            return cls(track.rail, float(track.bay), tuple(track.attachments), track.name)
        if isinstance(track, dict):
            return cls.of(Track.paper(**track))
        if isinstance(track, (str, os.PathLike)):
            return cls.of(load_track(track))
        raise _invalid(f"track = {track!r}: expected a wr.Track, a TrackSpec, a dict of "
                       "Track.paper arguments or a track file path")

    @classmethod
    def paper(cls, pad="stiff", bay=defaults.TRACK["bay"], dampers=False) -> "TrackSpec":
        return cls.of(Track.paper(pad=pad, bay=bay, dampers=dampers))

    @classmethod
    def from_toml_text(cls, text: str, name="<track>") -> "TrackSpec":
        return cls.of(parse_track(text, name))

    def build(self) -> Track:
        return Track(self.rail, self.bay, self.attachments, name=self.name)

    @property
    def has_dampers(self) -> bool:
        return any(isinstance(a, Attachment) and a.kind == "damper" for a in self.attachments)


# ---------------------------------------------------------------- case
def _roughness_options(opts):
    """Roughness.paper overrides as a sorted tuple of (name, float) pairs."""
    if isinstance(opts, dict):
        opts = sorted(opts.items(), key=lambda kv: str(kv[0]))
    if isinstance(opts, (str, bytes)) or not hasattr(opts, "__iter__"):
        raise _invalid(f"roughness_options = {checks.shown(opts)}: expected a dict or pairs "
                       "(name, value)")
    out = []
    for item in opts:
        if not (isinstance(item, tuple) and len(item) == 2 and isinstance(item[0], str)):
            raise _invalid(f"roughness_options: {checks.shown(item)} is not a pair (name, value)")
        out.append((item[0], checks.number(item[1], f"roughness_options[{item[0]!r}]")))
    return tuple(out)


@dataclasses.dataclass(frozen=True)
class Excitation:
    """What excites the wheel besides the sleepers' parametric excitation:
    kind "smooth" (nothing more) or "rough" (the publication's roughness
    PSD, realisation ``seed``, with ``roughness_options`` overrides of
    ``Roughness.paper()``, e.g. (("d_omega", 0.01),))."""

    kind: str = "smooth"
    seed: int = defaults.ROUGHNESS["seed"]
    roughness_options: tuple = ()

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen)
        checks.choice(self.kind, "kind", KINDS)
        set_("seed", checks.integer(self.seed, "seed", minimum=0, maximum=2**64 - 1))
        set_("roughness_options", _roughness_options(self.roughness_options))

    def roughness(self):
        """The wr.Roughness of a rough excitation (None for a smooth one)."""
        if self.kind != "rough":
            return None
        from .roughness import Roughness
        return Roughness.paper(seed=self.seed, **dict(self.roughness_options))


# The flattened keywords of the first Case, still accepted: they change the
# corresponding field of the case's wheel or excitation.
_WHEEL_KEYWORDS = {"wheel_mass": "mass", "hertz": "hertz", "load": "load"}
_EXCITATION_KEYWORDS = ("kind", "seed", "roughness_options")


@dataclasses.dataclass(frozen=True, init=False)
class Case:
    """One moving-wheel run (SI units): ``wr.simulate`` arguments as data.

    track     a wr.Track, TrackSpec, paper dict or TOML path (stored as a TrackSpec)
    speed     m/s
    wheel     a wr.Wheel (default: the publication's, Table 1)
    excitation  an Excitation: kind "smooth" or "rough", seed, roughness_options
    length    run length, m (the wheel travels from x = 0)
    step      travel per step, m (must divide the bay unless adjust_step)
    memory    kernel memory, s
    f_max     highest frequency of the kernel's Fourier inversion, Hz
    start     "static" or "rest" (see wr.simulate)
    adjust_step  round the step so that the bay is a whole number of steps
                 (and, with a vehicle, every wheel offset too)
    label     free text carried to the result
    source    any excitation source, added to the excitation's roughness: a
              wr.Roughness, a defect of any kind (wr.WheelFlat, wr.DippedJoint,
              wr.Corrugation, ..., wr.MeasuredProfile) or a sum of them; on
              the rail, or on the wheel (a one-wheel case)
    vehicle   a wr.Vehicle: its wheels run together (wheelrail.train); the
              rail's excitation is shared, delayed by each wheel's offset;
              ``wheel`` then gives only the radius of the sources that need one
    wheel_sources  with a vehicle: one entry per wheel, each None or a
              wheel-borne source (its own flat, polygon, measured profile)

    Sources and vehicles are values (they pickle as their arguments), so
    every kind of run travels to any worker.

    The keywords ``kind``, ``seed``, ``roughness_options`` (of the
    excitation) and ``wheel_mass``, ``hertz``, ``load`` (of the wheel) are
    accepted too, in the first Case's positional order, and read back as
    properties.
    """

    track: Any
    speed: float
    wheel: Wheel
    excitation: Excitation
    length: float
    step: float
    memory: float
    f_max: float
    start: str
    adjust_step: bool
    label: str
    # values compared by ==, left out of the hash (a Vehicle is not hashable)
    source: Any = dataclasses.field(hash=False)
    vehicle: Any = dataclasses.field(hash=False)
    wheel_sources: Any = dataclasses.field(hash=False)

    def __init__(self, track, speed=defaults.KERNEL["speed"], kind=None, seed=None,
                 length=100.0, step=defaults.KERNEL["step"], memory=defaults.KERNEL["memory"],
                 f_max=defaults.KERNEL["grid"]["f_max"], start="static", wheel_mass=None,
                 hertz=None, load=None, adjust_step=False, roughness_options=None, label="", *,
                 wheel=None, excitation=None, source=None, vehicle=None, wheel_sources=None):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen)
        set_("track", TrackSpec.of(track))
        for name, v in (("speed", speed), ("length", length), ("step", step),
                        ("memory", memory), ("f_max", f_max)):
            set_(name, checks.number(v, name, positive=True))
        checks.choice(start, "start", ("static", "rest"))
        set_("start", start)
        set_("adjust_step", checks.flag(adjust_step, "adjust_step"))
        if not isinstance(label, str):
            raise _invalid(f"label = {checks.shown(label)}: expected a string")
        set_("label", label)
        wheel = checks.instance(wheel, Wheel, "wheel") if wheel is not None else Wheel()
        old = {_WHEEL_KEYWORDS[k]: v for k, v in
               (("wheel_mass", wheel_mass), ("hertz", hertz), ("load", load)) if v is not None}
        set_("wheel", dataclasses.replace(wheel, **old) if old else wheel)
        excitation = checks.instance(excitation, Excitation, "excitation") \
            if excitation is not None else Excitation()
        old = {k: v for k, v in zip(_EXCITATION_KEYWORDS, (kind, seed, roughness_options))
               if v is not None}
        set_("excitation", dataclasses.replace(excitation, **old) if old else excitation)
        set_("source", _source(source, "source"))
        set_("vehicle", checks.instance(vehicle, Vehicle, "vehicle")
             if vehicle is not None else None)
        set_("wheel_sources", _wheel_sources(wheel_sources, self.vehicle))
        if self.vehicle is not None and self.source is not None \
                and getattr(self.source, "on_wheel", False):
            raise _invalid(f"source = {self.source!r} rides on a wheel; with a vehicle give it "
                           "as wheel_sources=[...] (one entry per wheel)")

    kind = property(lambda self: self.excitation.kind, doc="the excitation's kind")
    seed = property(lambda self: self.excitation.seed, doc="the roughness seed")
    roughness_options = property(lambda self: self.excitation.roughness_options,
                                 doc="overrides of Roughness.paper()")
    wheel_mass = property(lambda self: self.wheel.mass, doc="the wheel's mass, kg")
    hertz = property(lambda self: self.wheel.hertz, doc="the Hertz constant, N/m^1.5")
    load = property(lambda self: self.wheel.load, doc="the static load, N")

    @property
    def kernel_key(self) -> tuple:
        """Cases with equal keys share one kernel table (a vehicle's: one
        kernel set, which depends on the wheel offsets)."""
        offsets = None if self.vehicle is None else tuple(self.vehicle.offsets)
        return (self.track, self.speed, self.step, self.memory, self.f_max, self.adjust_step,
                offsets)

    def replace(self, **changes) -> "Case":
        return dataclasses.replace(self, **changes)

    def describe(self) -> str:
        s = f"{self.track.name}, {self.speed:g} m/s, {self.kind}"
        if self.kind == "rough":
            s += f" (seed {self.seed})"
        if self.source is not None:
            s += f" + {self.source!r}"
        if self.vehicle is not None:
            s += f", {self.vehicle.name}"
        return s + (f" [{self.label}]" if self.label else "")

    # ------------------------------------------------------------ running
    def build_kernel(self, track: Track | None = None, threads: int | None = None, waves=None):
        """The case's table: a wr.Kernel, or with a vehicle a
        wheelrail.train.KernelSet for its offsets.  `waves`: a wr.KernelWaves
        of `track` at the case's step, memory and f_max (single wheel only;
        the same table, built faster)."""
        track = track if track is not None else self.track.build()
        if self.vehicle is None:
            extra = {} if waves is None else {"waves": waves}
            return make_kernel(track, speed=self.speed, step=self.step, memory=self.memory,
                               f_max=self.f_max, adjust_step=self.adjust_step, threads=threads,
                               **extra)
        if waves is not None:
            raise _invalid("waves: a kernel set (a vehicle's case) cannot use wr.KernelWaves")
        offsets = self.vehicle.offsets
        step = common_step(track.bay, offsets, self.step) if self.adjust_step else self.step
        return KernelSet(track, offsets, speed=self.speed, step=step, memory=self.memory,
                         f_max=self.f_max, threads=threads)

    def roughness(self):
        """The rail's excitation: the excitation's roughness (None for a
        smooth one) plus the case's source, if any."""
        rough = self.excitation.roughness()
        if self.source is None:
            return rough
        return self.source if rough is None else rough + self.source

    def run(self, kernel=None, track: Track | None = None, threads: int | None = None):
        """Run this case in the current process: a CaseResult."""
        track = track if track is not None else self.track.build()
        t0 = time.perf_counter()
        if kernel is None:
            kernel = self.build_kernel(track, threads=threads)
            kernel_seconds = time.perf_counter() - t0
        else:
            kernel_seconds = 0.0
        t1 = time.perf_counter()
        common = dict(speed=self.speed, roughness=self.roughness(), length=self.length,
                      step=kernel.step, memory=self.memory, start=self.start, f_max=self.f_max,
                      threads=threads)
        if self.vehicle is None:
            res = simulate(track, wheel=self.wheel, kernel=kernel, **common)
        else:
            res = simulate(track, vehicle=self.vehicle, kernel_set=kernel,
                           wheel_roughness=self.wheel_sources, wheel_radius=self.wheel.radius,
                           **common)
        return CaseResult.from_run(self, res, kernel_seconds, time.perf_counter() - t1)


def _source(source, name):
    """An excitation source (anything that samples), or None."""
    if source is None:
        return None
    if not callable(getattr(source, "sample", None)):
        raise _invalid(f"{name} = {checks.shown(source)}: expected an excitation source "
                       "(wr.Roughness, wr.WheelFlat, wr.DippedJoint, ..., or a sum of them)")
    return source


def _wheel_sources(sources, vehicle):
    """One source (or None) per wheel of the vehicle, as a tuple; None."""
    if sources is None:
        return None
    if vehicle is None:
        raise _invalid("wheel_sources: only with a vehicle (a one-wheel case takes its wheel's "
                       "source as source=)")
    if isinstance(sources, (str, bytes)) or not hasattr(sources, "__len__") \
            or len(sources) != vehicle.n_wheels:
        raise _invalid(f"wheel_sources = {checks.shown(sources)}: expected one entry per wheel "
                       f"({vehicle.n_wheels})")
    return tuple(_source(s, f"wheel_sources[{i}]") for i, s in enumerate(sources))


@dataclasses.dataclass
class CaseResult(RunArrays):
    """The outcome of one Case: arrays per step (SI) and bookkeeping.

    t (s), x (m, wheel position), contact_force (N), rail_displacement (m),
    wheel_displacement (m), roughness (m, at the wheel); dt (s), step (m),
    speed (m/s), lost_contact_steps, summary (dict from wr.simulate),
    kernel_seconds (0 when the kernel was shared with an earlier case of
    the same task) and run_seconds (wall times, the only fields that vary
    between runs).
    """

    case: Case = None
    summary: dict = None
    kernel_seconds: float = 0.0
    run_seconds: float = 0.0

    @classmethod
    def from_run(cls, case, res, kernel_seconds=0.0, run_seconds=0.0):
        arrays = {}
        for name in cls.ARRAYS:
            a = getattr(res, name, None)
            arrays[name] = np.zeros(0) if a is None else np.array(a, dtype=np.float64, copy=True)
        summary = res.summary() if hasattr(res, "summary") else {}
        lost = np.asarray(res.lost_contact_steps)
        return cls(case=case, dt=float(res.dt), step=float(res.step), speed=float(res.speed),
                   lost_contact_steps=int(lost) if lost.ndim == 0 else lost.copy(),
                   summary=dict(summary), kernel_seconds=float(kernel_seconds),
                   run_seconds=float(run_seconds), **arrays)

    @property
    def n_wheels(self) -> int:
        """1, or a vehicle case's wheels (the arrays' columns)."""
        return 1 if self.contact_force.ndim == 1 else self.contact_force.shape[1]

    def wheel(self, i: int) -> "CaseResult":
        """Wheel i's part of a vehicle case (1-D arrays; x is the wheel's
        own position); the result itself for a one-wheel case (i = 0)."""
        i = checks.integer(i, "i", minimum=0, maximum=self.n_wheels - 1)
        if self.contact_force.ndim == 1:
            return self
        own = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        for name in self.QUANTITIES + ("roughness",):
            own[name] = own[name][:, i]
        own.update(x=self.x + self.case.vehicle.offsets[i],
                   lost_contact_steps=int(self.lost_contact_steps[i]))
        return CaseResult(**own)

    def window(self, t_from=0.0, t_to=None):
        """Index slice of the steps with t_from <= t < t_to (s)."""
        i0 = int(np.searchsorted(self.t, t_from - 0.5 * self.dt))
        i1 = self.t.size if t_to is None else int(np.searchsorted(self.t, t_to - 0.5 * self.dt))
        return slice(i0, i1)

    def same_numbers(self, other: "CaseResult") -> bool:
        """True if every array and count is bit-identical to other's."""
        return (np.array_equal(self.lost_contact_steps, other.lost_contact_steps)
                and all(np.array_equal(getattr(self, n), getattr(other, n)) for n in self.ARRAYS))


# ---------------------------------------------------------------- the sweep
@dataclasses.dataclass(frozen=True)
class CaseFailure:
    """A case of a sweep that could not be run: its index in ``cases``, its
    description and why (the exception's type and message).  Picklable
    (strings only), so that it comes back from any worker."""

    index: int
    case: str
    error: str
    message: str

    def __str__(self):
        return f"cases[{self.index}] ({self.case}): {self.error}: {self.message}"


class SweepError(errors.WrRuntimeError):
    """Some cases of a sweep failed; the others ran.  ``.results`` holds
    every result in the order of the cases, a CaseFailure for each failed
    one; ``.failures`` the CaseFailure list."""

    def __init__(self, results, failures):
        head = f"{len(failures)} of {len(results)} sweep cases failed (the others ran: " \
               "SweepError.results): "
        super().__init__(head + "; ".join(str(f) for f in failures), lib.WR_EINVAL)
        self.results, self.failures = results, failures


def _describe(case) -> str:
    try:
        return case.describe() if isinstance(case, Case) else repr(case)
    except Exception:  # a user task whose repr fails must not hide the real error
        return type(case).__name__


def _failure(index, case, exc) -> CaseFailure:
    return CaseFailure(index, _describe(case), type(exc).__name__, str(exc))


def _run_task(items, threads):
    """Worker entry point: one kernel group of Cases, or one generic task.
    Returns [(index, result or CaseFailure), ...]: a failing case is
    reported, not raised, so that the other cases still run."""
    index0, first = items[0]
    if not isinstance(first, Case):
        try:
            return [(index0, first.run())]
        except Exception as e:
            return [(index0, _failure(index0, first, e))]
    try:
        track = first.track.build()
        t0 = time.perf_counter()
        kernel = first.build_kernel(track, threads=threads)
    except Exception as e:  # no kernel: every case of the group fails, each named
        return [(index, _failure(index, case, e)) for index, case in items]
    kernel_seconds = time.perf_counter() - t0
    out = []
    for i, (index, case) in enumerate(items):
        try:
            r = case.run(kernel=kernel, track=track, threads=threads)
        except Exception as e:
            out.append((index, _failure(index, case, e)))
            continue
        r.kernel_seconds = kernel_seconds if i == 0 else 0.0
        out.append((index, r))
    return out


def _tasks(cases):
    """Group cases by kernel key, in order of first appearance."""
    groups, order = {}, []
    for i, c in enumerate(cases):
        if isinstance(c, Case):
            key = ("case", c.kernel_key)
        elif callable(getattr(c, "run", None)):
            key = ("task", i)
        else:
            raise _invalid(f"cases[{i}] = {c!r}: expected a wr.Case or an object with run()")
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append((i, c))
    return [groups[k] for k in order]


def keep_freed_memory():
    """A worker's initializer: with glibc, keep the memory it frees for its
    next allocation instead of handing it back to the system and faulting
    it in again (mallopt M_TRIM_THRESHOLD 512 MiB, M_MMAP_THRESHOLD 256 MiB).
    A worker allocates and frees tables and work arrays of 5-40 MB for every
    kernel and run; the page faults were about a third of a contact
    stepper's set-up.  Only where memory comes from: no number changes.
    Elsewhere (no mallopt) nothing is done."""
    try:
        libc = ctypes.CDLL(None)
        libc.mallopt(-1, 512 << 20)  # M_TRIM_THRESHOLD (glibc malloc.h)
        libc.mallopt(-3, 256 << 20)  # M_MMAP_THRESHOLD
    except (OSError, AttributeError):
        pass


def default_executor(workers: int | None = None) -> cf.Executor:
    """A local process pool of ``workers`` (default os.cpu_count()) processes.
    On POSIX the workers are forked from a server that has imported
    wheelrail once (multiprocessing "forkserver"); elsewhere "spawn".  The
    workers keep the memory they free (keep_freed_memory)."""
    n = workers or os.cpu_count() or 1
    methods = multiprocessing.get_all_start_methods()
    if "forkserver" in methods:
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(["wheelrail", "wheelrail.sweep"])
    else:
        ctx = multiprocessing.get_context("spawn")
    return cf.ProcessPoolExecutor(max_workers=n, mp_context=ctx, initializer=keep_freed_memory)


def sweep(cases: Sequence, executor: cf.Executor | None = None, *, workers: int | None = None,
          threads: int | None = None,
          progress: Callable[[int, int, Any], None] | None = None) -> list:
    """Run ``cases`` (wr.Case, or objects with a ``run()`` method) and return
    their results in the same order (CaseResult for a Case).

    executor  any concurrent.futures.Executor (a ProcessPoolExecutor, a
              ThreadPoolExecutor, ``dask.distributed.Client(...).get_executor()``,
              ...); it is not shut down.  Default: a local process pool of
              ``workers`` processes (os.cpu_count()), shut down on return; with
              workers=1 the cases run in this process, without a pool.
    threads   kernel-building threads per task (default 1 in a pool, where the
              tasks already fill the cores; os.cpu_count() when run in this
              process).  Results do not depend on it.
    progress  called in this process as progress(done, total, result) after
              each case completes (in completion order).

    A case that fails (a bad combination of settings, a singular track)
    does not stop the others: every case is run, and then, if any failed,
    SweepError is raised naming each failed case and why; its ``.results``
    hold the results of the others (a CaseFailure in each failed place).
    An interrupt (KeyboardInterrupt) cancels the remaining tasks.
    """
    if isinstance(cases, (str, bytes)) or not hasattr(cases, "__iter__"):
        raise _invalid(f"cases = {checks.shown(cases)}: expected a sequence of wr.Case")
    cases = list(cases)
    if workers is not None:
        workers = checks.integer(workers, "workers", minimum=1)
    if threads is not None:
        threads = checks.integer(threads, "threads", minimum=1, maximum=64)
    if executor is not None and not callable(getattr(executor, "submit", None)):
        raise _invalid(f"executor = {checks.shown(executor)}: expected a "
                       "concurrent.futures.Executor (an object with submit())")
    tasks = _tasks(cases)
    results: list = [None] * len(cases)
    done = 0

    def record(pairs):
        nonlocal done
        for index, r in pairs:
            results[index] = r
            done += 1
            if progress is not None:
                progress(done, len(cases), r)

    if not cases:
        return results
    if executor is None and (workers == 1 or len(tasks) == 1):
        th = threads or os.cpu_count() or 1
        for t in tasks:
            record(_run_task(t, th))
        return _checked(results)
    own = executor is None
    pool = default_executor(min(workers or os.cpu_count() or 1, len(tasks))) if own else executor
    th = threads or 1
    futures = []
    try:
        futures = [pool.submit(_run_task, t, th) for t in tasks]
        for fut in cf.as_completed(futures):
            record(fut.result())
    except BaseException:
        for f in futures:
            f.cancel()
        raise
    finally:
        if own:
            pool.shutdown(wait=True, cancel_futures=True)
    return _checked(results)


def _checked(results):
    failures = [r for r in results if isinstance(r, CaseFailure)]
    if failures:
        raise SweepError(results, failures)
    return results
