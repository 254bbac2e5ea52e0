"""Several wheels on one rail under a linear vehicle (wr_train.h).

    v = wr.Vehicle.bogie(spacing=2.5)
    res = wr.simulate(track, vehicle=v, speed=60.0, roughness=wr.Roughness.paper(seed=1),
                      length=100.0)
    res.contact_force            # N, array (steps, wheels)
    res.wheel(res.vehicle.leading).third_octave("contact_force")   # one wheel as a wr.Result

Roughness: the rail's profile (a wr.Roughness, rail defect sources such
as wr.DippedJoint, their sum, or an array) is sampled from x = 0 under the
trailing wheel (the smallest offset), so wheel i meets it at
x + a_i - min(a); ``wheel_roughness`` adds each wheel's own (a wheel flat,
out-of-roundness): steps x wheels values (m, positive downward), or a list
with one entry per wheel, each None, a wheel source such as
wr.WheelFlat(0.05) or a 1-D array.  A wheel source given as the rail's
profile is refused (it would be shared by every wheel).  Sources that
need the wheel radius take ``wheel_radius`` (default wr.Wheel's).  The kernel set's tables
(self and cross, wr_kernel_set_create) are the expensive part: pass
``kernel_set=wr.KernelSet(...)`` to reuse them.
"""
from __future__ import annotations

import dataclasses
import math
import os
import time

import numpy as np

from . import checks, defaults, errors
from ._native import (NativeObject, as_double_array, check_error, dptr, dptr_out, errmsg_of, ffi,
                      lib, new_error)
from .contact import (DEFAULT_STEP, RUN_BYTES_PER_STEP, STARTS, Result, RunRecord, Wheel,
                      _divisor_step, check_run_arguments, dt_limit)
from .green import _lags, check_memory
from .memory import require
from .stability import Passivity
from . import stability
from .track import Track
from .vehicle import Vehicle


class KernelSet(NativeObject):
    """The kernel tables of N wheels at `offsets` (m, multiples of the
    step): ``.table(i, j)`` = (lag_first, K) with K[p, k - lag_first] the
    rail deflection under wheel i at reference phase p per unit hat force
    of wheel j k steps earlier (m/N); self tables are wr.kernel's rows
    shifted by the wheel's phase, cross tables keep the lags above
    ``tolerance`` x max |K_ii| (wr_train.h, "Memory per pair").

    causal=True: every table (self ones too) from the causal time function
    g_c(t) = H(t) (g(t) - g(-t)) instead of the hysteretic g(t) truncated at
    t = 0 (wr_kernel_create's model): passive, so coupled wheels stay stable
    where the truncated tables feed energy into their loop (the soft pads
    without dampers, docs/vehicle.md); the self tables then differ from
    wr.kernel's.

    cross_precision: how a stepper on the set stores and streams the cross
    tables (wr_train.h, "Cross-table precision"): "single" (the default;
    forces within 1e-7 of the load of "double"'s), "double" (the tables as
    built; twice the bytes), "int16" (each row scaled to 16-bit integers
    with the rounding error carried along the lags: a third fewer bytes
    than single, forces within 1e-5 of the load).  ``.table()`` and the
    passivity scan always read the double tables."""

    PRECISIONS = ("single", "double", "int16")

    def __init__(self, track, offsets, speed=defaults.KERNEL["speed"], step=DEFAULT_STEP,
                 memory=defaults.KERNEL["memory"], f_max=defaults.KERNEL["grid"]["f_max"],
                 period=None, tolerance=None, causal=False, threads=None,
                 cross_precision="single"):
        checks.instance(track, Track, "track")
        prec = self.PRECISIONS.index(checks.choice(cross_precision, "cross_precision",
                                                   self.PRECISIONS))
        offs = _offsets(offsets)
        cfg = ffi.new("wr_kernel_config *")
        lib.wr_kernel_config_init(cfg)
        cfg.speed = checks.number(speed, "speed", positive=True, unit="m/s")
        cfg.step = checks.number(step, "step", positive=True, unit="m")
        cfg.memory = checks.number(memory, "memory", positive=True, unit="s")
        cfg.threads = (checks.integer(threads, "threads", minimum=1, maximum=64)
                       if threads is not None else max(1, min(os.cpu_count() or 1, 64)))
        cfg.grid.f_max = checks.number(f_max, "f_max", positive=True, unit="Hz")
        if period is not None:
            cfg.grid.period = checks.number(period, "period", positive=True, unit="s")
        scfg = ffi.new("wr_kernel_set_config *")
        lib.wr_kernel_set_config_init(scfg)
        if tolerance is not None:
            scfg.tolerance = checks.number(tolerance, "tolerance", nonnegative=True)
        scfg.causal = 1 if checks.flag(causal, "causal") else 0
        scfg.cross_precision = (lib.WR_CROSS_SINGLE, lib.WR_CROSS_DOUBLE, lib.WR_CROSS_INT16)[prec]
        # every pair may keep all lags, and the stepper copies them
        phases = math.ceil(track.bay / cfg.step)
        lags = _lags(cfg.memory, cfg.speed, cfg.step)
        require(2 * 8 * phases * lags * len(offs) ** 2,
                f"the kernel tables of {len(offs)} wheels ({phases} x {lags} each)")
        arr = np.ascontiguousarray(offs)
        err = new_error()
        h = lib.wr_kernel_set_create(track._handle, cfg, len(offs), dptr(arr), scfg, err)
        if h == ffi.NULL:
            check_error(err.status or lib.WR_ENOMEM, err)
        self._adopt(h, track)
        self.speed, self.memory, self.tolerance = cfg.speed, cfg.memory, scfg.tolerance
        self.causal = bool(scfg.causal)
        _, own = self.table(0, 0)  # a wheel's own table: the single-wheel kernel's
        check_memory(track, own.sum(axis=1), np.arange(self.phases) * self.step, self.memory,
                     self.speed, self.critical_speed)

    def _adopt(self, h, track):
        self._own(h, lib.wr_kernel_set_destroy, "KernelSet", exclusive=False)
        self._track = track
        P, L, dt, st = ffi.new("int *"), ffi.new("int *"), ffi.new("double *"), ffi.new("double *")
        with self._native.use() as s:
            lib.wr_kernel_set_size(s, P, L, dt, st)
            self.n_wheels = int(lib.wr_kernel_set_wheels(s))
            self.offsets = tuple(float(lib.wr_kernel_set_offset(s, i))
                                 for i in range(self.n_wheels))
            self.bytes = int(lib.wr_kernel_set_bytes(s))
            self.cross_precision = self.PRECISIONS[(lib.WR_CROSS_SINGLE, lib.WR_CROSS_DOUBLE,
                                                    lib.WR_CROSS_INT16).index(
                int(lib.wr_kernel_set_cross_precision(s)))]
            v_cr = float(lib.wr_kernel_critical_speed(lib.wr_kernel_set_kernel(s)))
        self.phases, self.lags, self.dt, self.step = P[0], L[0], dt[0], st[0]
        self.critical_speed = v_cr or float("nan")

    @classmethod
    def from_tables(cls, tables, offsets, dt: float, step: float) -> "KernelSet":
        """A set from your own tables {(i, j): (lag_first, K[P, lags])} (m/N);
        a missing pair has no table; self pairs need lag_first 0."""
        offs = _offsets(offsets)
        N = len(offs)
        dt = checks.number(dt, "dt", positive=True, unit="s")
        step = checks.number(step, "step", positive=True, unit="m")
        first, lags = ffi.new("int[]", N * N), ffi.new("int[]", N * N)
        ptrs = ffi.new("double *[]", N * N)
        keep, P = [], None
        for (i, j), (lf, K) in tables.items():
            i = checks.integer(i, "table receiver", minimum=0, maximum=N - 1)
            j = checks.integer(j, "table source", minimum=0, maximum=N - 1)
            a = np.ascontiguousarray(as_double_array(K, f"tables[({i}, {j})]"))
            if a.ndim != 2 or a.shape[1] == 0 or (P is not None and a.shape[0] != P):
                raise checks.invalid(f"tables[({i}, {j})]: expected [P, lags] with the same P "
                                     f"for every pair, got shape {a.shape}")
            P = a.shape[0]
            first[i * N + j] = checks.integer(lf, f"lag_first of ({i}, {j})", minimum=0)
            lags[i * N + j] = a.shape[1]
            ptrs[i * N + j] = ffi.from_buffer("double[]", a)
            keep.append(a)
        if P is None:
            raise checks.invalid("tables: no table given")
        arr = np.ascontiguousarray(offs)
        err = new_error()
        h = lib.wr_kernel_set_from_tables(N, dptr(arr), P, dt, step, first, lags, ptrs, err)
        if h == ffi.NULL:
            check_error(err.status or lib.WR_EINVAL, err)
        k = cls.__new__(cls)
        k._adopt(h, None)
        k.speed, k.memory, k.tolerance, k.causal = step / dt, float("nan"), float("nan"), None
        return k

    def table(self, i: int, j: int):
        """(lag_first, K) of receiver i, source j (a copy); K has shape
        (P, 0) for a pair without a table."""
        i = checks.integer(i, "i", minimum=0, maximum=self.n_wheels - 1)
        j = checks.integer(j, "j", minimum=0, maximum=self.n_wheels - 1)
        first, lags = ffi.new("int *"), ffi.new("int *")
        with self._native.use() as s:
            ptr = lib.wr_kernel_set_table(s, i, j, first, lags)
            if ptr == ffi.NULL or lags[0] == 0:
                return 0, np.zeros((self.phases, 0))
            n = self.phases * lags[0]
            K = np.frombuffer(ffi.buffer(ptr, 8 * n), dtype=np.float64).reshape(
                self.phases, lags[0]).copy()
        return int(first[0]), K

    def passivity(self) -> "Passivity":
        """The tables' passivity scan (wr_kernel_set_passivity): the largest
        margin of their phase-averaged receptance over 20 Hz <= f <= 1/(4 dt)
        (m/N, <= 0 passive), where, and relative to the largest |A_ii|."""
        out, err = ffi.new("wr_passivity *"), new_error()
        with self._native.use() as s:
            check_error(lib.wr_kernel_set_passivity(s, out, err), err)
        return Passivity.of(out)

    def tables(self) -> dict:
        """{(i, j): (lag_first, K)} of the pairs with a table."""
        out = {}
        for i in range(self.n_wheels):
            for j in range(self.n_wheels):
                lf, K = self.table(i, j)
                if K.shape[1]:
                    out[(i, j)] = (lf, K)
        return out


def _offsets(offsets):
    if isinstance(offsets, str) or not hasattr(offsets, "__len__") or len(offsets) == 0:
        raise checks.invalid(f"offsets = {checks.shown(offsets)}: expected a non-empty list (m)")
    return np.array([checks.number(a, f"offsets[{i}]", unit="m") for i, a in enumerate(offsets)])


def _vehicle_config(vehicle: Vehicle):
    """(wr_vehicle_config *, keep-alive arrays)."""
    keep = [np.ascontiguousarray(vehicle.mass), np.ascontiguousarray(vehicle.damping),
            np.ascontiguousarray(vehicle.stiffness), np.ascontiguousarray(vehicle.force)]
    wd = ffi.new("int[]", list(vehicle.wheel_dofs))
    cfg = ffi.new("wr_vehicle_config *")
    cfg.dofs, cfg.wheels = vehicle.n_dofs, vehicle.n_wheels
    cfg.mass, cfg.damping, cfg.stiffness, cfg.force = (dptr(a) for a in keep)
    cfg.wheel_dof = wd
    return cfg, keep + [wd]


def _create(set_handle, vehicle: Vehicle, vcfg, tcfg, dt, err):
    """The stepper on the linear vehicle, or on the bump-stop vehicle when
    the vehicle has bump stops (wr_vehicle_bumpstop_model)."""
    if not vehicle.bump_stops:
        return lib.wr_train_create(set_handle, vcfg, tcfg, err)
    stops = ffi.new("wr_bump_stop[]", len(vehicle.bump_stops))
    for i, b in enumerate(vehicle.bump_stops):
        stops[i].dof_a, stops[i].dof_b, stops[i].gap, stops[i].stiffness = b
    model = ffi.new("wr_vehicle_model *")
    st = lib.wr_vehicle_bumpstop_model(vcfg, len(vehicle.bump_stops), stops, dt, model, err)
    if st:
        check_error(st, err)
    return lib.wr_train_create_model(set_handle, model, tcfg, err)


def _train_config(vehicle: Vehicle, start: str):
    h = ffi.new("double[]", list(vehicle.hertz))
    cfg = ffi.new("wr_train_config *")
    cfg.hertz, cfg.start, cfg.phase0 = h, STARTS[start], 0
    return cfg, h


@dataclasses.dataclass
class TrainResult(RunRecord):
    """One run of several wheels: the fields of every run (RunRecord) with
    arrays (steps, wheels) in SI units and lost_contact_steps per wheel,
    plus the vehicle and the static loads; ``.wheel(i)`` (or ``.view(i)``)
    is wheel i's run as a wr.Result (spectra, third_octave, summary,
    damper_attenuation work on it)."""

    vehicle: Vehicle = None
    static_loads: np.ndarray = None

    def _series(self, quantity, skip):
        if self.n_wheels != 1:
            raise checks.invalid(f"{quantity}: a run of {self.n_wheels} wheels; take one wheel "
                                 "first: res.wheel(i) (a wr.Result)")
        return super()._series(quantity, skip)[:, 0]

    def wheel(self, i: int) -> Result:
        """Wheel i's run as a single-wheel wr.Result (x is the wheel's own
        position, the reference x plus its offset)."""
        i = checks.integer(i, "i", minimum=0, maximum=self.n_wheels - 1)
        v = self.vehicle
        d = v.wheel_dofs[i]
        wheel = Wheel(mass=float(v.mass[d, d]), hertz=v.hertz[i], load=float(self.static_loads[i]))
        own = {name: getattr(self, name) for name in RunRecord.common_fields()}
        for name in RunRecord.QUANTITIES + ("roughness",):
            own[name] = own[name][:, i]
        own.update(x=self.x + v.offsets[i], lost_contact_steps=int(self.lost_contact_steps[i]))
        return Result(**own, wheel=wheel)

    view = wheel

    def summary(self, skip: float = 0.0) -> dict:
        """The run's settings and, under "wheels", each wheel's summary
        (wr.Result.summary) with its offset and static load."""
        out = {"steps": int(self.t.size), "wheels_count": self.n_wheels, "dt_s": self.dt,
               "step_m": self.step, "speed_m_per_s": self.speed, "start": self.start,
               "vehicle": self.vehicle.name, "critical_speed_m_per_s": self.critical_speed,
               "near_critical_speed": bool(self.near_critical),
               "kernel_time_s": self.kernel_time, "run_time_s": self.run_time,
               **stability.summary_fields(self.flags, self.passivity, self.lost_contact_steps),
               "wheels": []}
        for i in range(self.n_wheels):
            s = self.wheel(i).summary(skip)
            for k in ("steps", "dt_s", "step_m", "speed_m_per_s", "start", "kernel_time_s",
                      "run_time_s", "critical_speed_m_per_s", "near_critical_speed",
                      *stability.summary_fields(0, None, 0)):
                s.pop(k)
            out["wheels"].append({"wheel": i, "offset_m": self.vehicle.offsets[i],
                                  "static_load_n": float(self.static_loads[i]), **s})
        return out


def default_step(track, vehicle: Vehicle, speed: float) -> float:
    """2 mm, or shorter where the stepper needs it: dt within 0.7 of the
    rigid-rail limit of the lightest wheel dof (wr.contact.dt_limit), the
    step dividing the bay and the wheel offsets (common_step).
    wr_train_create checks the real limit."""
    wheels = [Wheel(mass=float(vehicle.mass[d, d]), hertz=h, load=max(q, 1.0))
              for d, h, q in zip(vehicle.wheel_dofs, vehicle.hertz, vehicle.static_loads())]
    dt = min(DEFAULT_STEP / speed, 0.7 * min(dt_limit(w) for w in wheels))
    return common_step(track.bay, vehicle.offsets, speed * dt)


def common_step(bay, offsets, longest):
    """The longest step <= `longest` that divides the bay and of which every
    offset is a multiple (wr_kernel_set_create requires both), among bay / n
    down to half the bay's own divisor (at most twice the steps: the cost
    stays that of the default); the bay's divisor alone if there is none
    (the kernel set then refuses, naming the offset and its nearest
    multiple)."""
    first = _divisor_step(bay, longest)
    n0 = int(round(bay / first))
    a = np.asarray(offsets, dtype=float)
    for n in range(n0, 2 * n0 + 1):
        step = bay / n
        if np.all(np.abs(a - np.round(a / step) * step) <= 1e-10 * np.maximum(step, np.abs(a))):
            return step
    return first


def _on_wheel(source) -> bool:
    """Whether a defect source (or any part of a sum) rides on the wheel:
    the side the C source table gives its kind, or a measured profile's own
    side (Source.on_wheel); a wr.Roughness or an array is the rail's."""
    return bool(getattr(source, "on_wheel", False))


def _wheel_rows(wheel_roughness, n, step, N, wheel):
    """(n, N) of each wheel's own roughness: an array or one entry per wheel."""
    if isinstance(wheel_roughness, (list, tuple)):
        if len(wheel_roughness) != N:
            raise checks.invalid(f"wheel_roughness: expected one entry per wheel ({N}), got "
                                 f"{len(wheel_roughness)}")
        w = np.zeros((n, N))
        for i, e in enumerate(wheel_roughness):
            if e is None:
                continue
            if hasattr(e, "sample"):
                e = e.for_wheel(wheel) if hasattr(e, "for_wheel") else e
                w[:, i] = np.asarray(e.sample(0.0, n, step), dtype=np.float64)
                continue
            a = as_double_array(e, f"wheel_roughness[{i}]")
            if a.ndim != 1 or a.size < n:
                raise checks.invalid(f"wheel_roughness[{i}]: expected a 1-D array of at least "
                                     f"{n} samples, got shape {a.shape}")
            w[:, i] = a[:n]
        return w
    w = as_double_array(wheel_roughness, "wheel_roughness")
    if w.ndim != 2 or w.shape[1] != N or w.shape[0] < n:
        raise checks.invalid(f"wheel_roughness: expected {n} x {N} values (steps x wheels), "
                             f"got shape {w.shape}")
    return w[:n]


def _roughness(roughness, wheel_roughness, n, step, vehicle, wheel):
    """(n, N) roughness under each wheel (see the module docstring)."""
    N = vehicle.n_wheels
    shift = [int(round((a - min(vehicle.offsets)) / step)) for a in vehicle.offsets]
    span = max(shift)
    if hasattr(roughness, "for_wheel"):   # a wr.defects source or sum
        if _on_wheel(roughness):
            raise checks.invalid(
                f"roughness: {roughness!r} rides on a wheel; in a vehicle run the rail's profile "
                "is shared by every wheel (delayed by its offset), so give a wheel's own flat or "
                "profile as wheel_roughness=[...] (one entry per wheel)")
        roughness = roughness.for_wheel(wheel)
    if roughness is None:
        r = np.zeros((n, N))
    elif hasattr(roughness, "sample"):
        line = np.asarray(roughness.sample(0.0, n + span, step), dtype=np.float64)
        r = np.stack([line[s:s + n] for s in shift], axis=1)
    else:
        a = as_double_array(roughness, "roughness")
        if a.ndim == 1:
            if a.size < n + span:
                raise checks.invalid(
                    f"roughness: a rail profile needs {n + span} samples (the run's {n} steps "
                    f"plus the wheels' span of {span} steps), got {a.size}")
            r = np.stack([a[s:s + n] for s in shift], axis=1)
        elif a.ndim == 2 and a.shape[1] == N and a.shape[0] >= n:
            r = a[:n].copy()
        else:
            raise checks.invalid(f"roughness: expected a rail profile (1-D) or one column per "
                                 f"wheel ({n} x {N}), got shape {a.shape}")
    if wheel_roughness is not None:
        r = r + _wheel_rows(wheel_roughness, n, step, N, wheel)
    return np.ascontiguousarray(r)


def run(track, vehicle: Vehicle, speed: float = defaults.KERNEL["speed"], roughness=None,
             length: float = 100.0, step=None, memory: float = defaults.KERNEL["memory"],
             start: str = "static", f_max: float = defaults.KERNEL["grid"]["f_max"],
             kernel_set: KernelSet | None = None, tolerance=None, causal: bool = False,
             threads=None, wheel_roughness=None, wheel_radius=None) -> TrainResult:
    """Run `vehicle`'s wheels over `length` m of `track` at `speed` m/s
    (the several-wheel engine of wr.simulate; see the module docstring;
    the arguments as wr.simulate's).  step None:
    2 mm, or shorter at low speeds (default_step); the offsets must be
    multiples of the step (refused with the nearest multiple).
    kernel_set: a prebuilt KernelSet for these offsets, speed and step.
    causal: build the tables from the causal time function (KernelSet)."""
    checks.instance(vehicle, Vehicle, "vehicle")
    speed, length, checked = check_run_arguments(
        speed, length, DEFAULT_STEP if step is None else step, start)
    if kernel_set is None:
        checks.instance(track, Track, "track")
        step = default_step(track, vehicle, speed) if step is None else checked
        require(RUN_BYTES_PER_STEP * vehicle.n_wheels * length / step,
                f"a run of length = {length:g} m at step = {step:g} m, {vehicle.n_wheels} wheels")
        t0 = time.perf_counter()
        kernel_set = KernelSet(track, vehicle.offsets, speed=speed, step=step, memory=memory,
                               f_max=f_max, tolerance=tolerance, causal=causal, threads=threads)
        t_kernel = time.perf_counter() - t0
    else:
        checks.instance(kernel_set, KernelSet, "kernel_set")
        t_kernel = 0.0
        if kernel_set.n_wheels != vehicle.n_wheels or any(
                not math.isclose(a, b, abs_tol=1e-12) for a, b in
                zip(kernel_set.offsets, vehicle.offsets)):
            raise checks.invalid(f"kernel_set was built for offsets {list(kernel_set.offsets)}, "
                                 f"the vehicle has {list(vehicle.offsets)}")
        if not (math.isclose(kernel_set.speed, speed, rel_tol=1e-12) and
                (step is None or math.isclose(kernel_set.step, checked, rel_tol=1e-9))):
            raise checks.invalid(f"kernel_set was built for speed {kernel_set.speed} m/s, step "
                                 f"{kernel_set.step} m; asked for speed {speed} m/s, step {step} m")
    n = int(round(length / kernel_set.step))
    if n < 1:
        raise checks.invalid(f"length = {length} m is shorter than one step")
    N = vehicle.n_wheels
    require(RUN_BYTES_PER_STEP * N * n, f"a run of {n} steps x {N} wheels")
    wheel = Wheel() if wheel_radius is None else Wheel(radius=wheel_radius)
    r = _roughness(roughness, wheel_roughness, n, kernel_set.step, vehicle, wheel)
    vcfg, keep_v = _vehicle_config(vehicle)
    tcfg, keep_t = _train_config(vehicle, start)
    err = new_error()
    with kernel_set._native.use() as s:
        h = _create(s, vehicle, vcfg, tcfg, kernel_set.dt, err)
    if h == ffi.NULL:
        check_error(err.status or lib.WR_EINVAL, err)
    train = _Train(h)
    Q, w, z = np.empty((n, N)), np.empty((n, N)), np.empty((n, N))
    loads = np.empty(N)
    t1 = time.perf_counter()
    train._native.call(lib.wr_train_run, n, dptr(r), dptr_out(Q), dptr_out(w), dptr_out(z))
    t_run = time.perf_counter() - t1
    with train._native.use() as th:
        check_error(lib.wr_train_static_loads(th, dptr_out(loads)), err)
        lost = np.array([lib.wr_train_lost_steps(th, i) for i in range(N)], dtype=np.int64)
        flags = int(lib.wr_train_flags(th))
        passivity = stability.of_stepper(th, lib.wr_train_passivity)
    stability.warn(flags, passivity, lost)
    del keep_v, keep_t
    steps = np.arange(n)
    return TrainResult(t=steps * kernel_set.dt, x=steps * kernel_set.step, contact_force=Q,
                       rail_displacement=w, wheel_displacement=z, roughness=r, dt=kernel_set.dt,
                       step=kernel_set.step, speed=kernel_set.speed, vehicle=vehicle,
                       static_loads=loads, lost_contact_steps=lost, start=start,
                       kernel_time=t_kernel, run_time=t_run, track=track,
                       critical_speed=kernel_set.critical_speed,
                       near_critical=bool(flags & lib.WR_INFO_NEAR_CRITICAL), flags=flags,
                       passivity=passivity)


#: the old name of this engine: call wr.simulate(track, vehicle=...)
simulate = errors.deprecated(run, "wheelrail.train.simulate", "wr.simulate(track, vehicle=...)")


class _Train(NativeObject):
    def __init__(self, h):
        self._own(h, lib.wr_train_destroy, "train stepper", exclusive=True,
                  errmsg=errmsg_of(lib.wr_train_errmsg))
