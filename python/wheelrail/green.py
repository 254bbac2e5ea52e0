"""Time-domain Green's functions and the moving-wheel kernel table."""
from __future__ import annotations

import math
import os
import warnings

import numpy as np

from . import checks, defaults, errors
from ._native import (NativeObject, as_double_array, check_error, dptr, dptr_out, errmsg_of,
                      ffi, lib, new_error)
from .memory import require
from .track import Track

TWO_PI = 2.0 * math.pi

#: least share of the static receptance G(0) that a kernel's static sum
#: must reach at every phase.  A converged memory gives 1.0 to 1.2 (above
#: 1 where the moving load amplifies); at 60 m/s on the paper track a
#: memory of 1 ms gives 0.35 (contact force RMS 24 kN instead of 11 kN)
#: and 0.1 ms 0.04 (98 kN); 10 ms gives 1.0.
SHORT_MEMORY_SHARE = 0.8


def _lags(memory, speed, step):
    """Lags of a kernel table, M + 1 (a float when it is beyond any int, so
    that memory.require refuses it with the numbers instead of an
    OverflowError: speed = 1e308 m/s)."""
    lags = memory * speed / step
    return math.ceil(lags) + 1 if lags < 1e300 else math.inf


#: below this share of the critical speed the moving static deflection is
#: close to the static one (the check's premise); nearer the critical speed
#: and above it the sum is not compared
SHORT_MEMORY_SPEEDS = 0.7


def check_memory(track, static_sum, phases, memory, speed, critical_speed=0.0, stacklevel=3):
    """Warn (errors.ShortMemoryWarning, with the numbers) when the static
    sum of a kernel table is below SHORT_MEMORY_SHARE of the track's static
    receptance G(0) at some phase: the memory is too short.  Only below
    SHORT_MEMORY_SPEEDS of the critical speed (m/s; 0 or NaN: unknown)."""
    if track is None or not np.isfinite(memory):
        return
    if critical_speed > 0 and not speed < SHORT_MEMORY_SPEEDS * critical_speed:
        return
    # at most 16 phases across the cell (the share varies little along it;
    # each G(0) costs a receptance evaluation)
    pick = np.unique(np.linspace(0, len(phases) - 1, min(len(phases), 16)).round().astype(int))
    phases = np.asarray(phases)[pick]
    try:
        g0 = np.array([track.receptance(x, x, [0.0])[0].real for x in phases])
    except errors.WrError:  # no static receptance (e.g. a free rail): nothing to compare
        return
    if not (np.isfinite(g0).all() and (g0 > 0).all()):
        return
    share = np.asarray(static_sum)[pick] / g0
    i = int(np.argmin(share))
    if share[i] < SHORT_MEMORY_SHARE:
        warnings.warn(errors.ShortMemoryWarning(
            f"memory = {memory:g} s at speed = {speed:g} m/s is too short: the kernel's static "
            f"sum is {share[i]:.3g} of the static receptance G(0) = {g0[i]:.4g} m/N (phase "
            f"x = {phases[i]:.4g} m; a converged memory gives about 1); the run would be "
            "wrong. Use the default memory or memory='auto'"), stacklevel=stacklevel)


def _grid(cfg, period, f_max):
    lib.wr_grid_config_init(cfg)
    if period is not None:
        cfg.period = checks.number(period, "period", positive=True, unit="s")
    if f_max is not None:
        cfg.f_max = checks.number(f_max, "f_max", positive=True, unit="Hz")


class Green(NativeObject):
    """g(x, xi, t) of one receiver/source pair (m/(N s)).

    The frequency grid has step 1/period Hz up to f_max Hz (see wr_green.h:
    midpoint grid, closed-form shear-wave tail and hysteretic head).
    Threads sharing one Green take turns; ``close()`` frees it early.
    """

    def __init__(self, track, x: float, xi: float, period: float = defaults.GRID["period"],
                 f_max: float = defaults.GRID["f_max"]):
        checks.instance(track, Track, "track")
        x, xi = checks.number(x, "x", unit="m"), checks.number(xi, "xi", unit="m")
        cfg = ffi.new("wr_grid_config *")
        _grid(cfg, period, f_max)
        err = new_error()
        h = lib.wr_green_create(track._handle, cfg, err)
        if h == ffi.NULL:
            check_error(err.status or lib.WR_ENOMEM, err)
        self._own(h, lib.wr_green_destroy, "Green", exclusive=True,
                  errmsg=errmsg_of(lib.wr_green_errmsg))
        self._track = track  # keep the track alive
        self.x, self.xi = x, xi
        self._native.call(lib.wr_green_set_pair, self.x, self.xi)
        nf, nt, dt = ffi.new("size_t *"), ffi.new("size_t *"), ffi.new("double *")
        with self._native.use() as g:
            lib.wr_green_size(g, nf, nt, dt)
        self.n_freq, self.n_time, self.dt = nf[0], nt[0], dt[0]
        self.period = float(cfg.period)

    def samples(self):
        """(t, g): one period on the FFT grid, -T/2 <= t < T/2, sorted, before
        truncation."""
        out = np.empty(self.n_time)
        self._native.call(lib.wr_green_samples, dptr_out(out))
        n = self.n_time
        t = np.arange(n) * self.dt
        t[n // 2:] -= n * self.dt
        order = np.argsort(t)
        return t[order], out[order]

    def __call__(self, t, truncate: bool = True):
        """g at times t (s); truncated by the Heaviside step unless truncate=False."""
        tt = as_double_array(t, "t")
        flat = np.ascontiguousarray(tt.ravel())
        out = np.empty(flat.size)
        self._native.call(lib.wr_green_eval, flat.size, dptr(flat), 1 if truncate else 0,
                          dptr_out(out))
        return out.reshape(tt.shape)

    def retransform(self, f_hz, truncate: bool = True):
        """Ghat(f) = int g(t) e^{-i w t} dt of the truncated (default) or
        two-sided g, complex128 in m/N: compare with track.receptance."""
        f = as_double_array(f_hz, "f_hz")
        w = np.ascontiguousarray(TWO_PI * f.ravel())
        out = np.empty(w.size, dtype=np.complex128)
        self._native.call(lib.wr_green_retransform, w.size, dptr(w), 1 if truncate else 0,
                          dptr_out(out))
        return out.reshape(f.shape)


def green_time(track, x, xi, t, truncate: bool = True, period: float = defaults.GRID["period"],
               f_max: float = defaults.GRID["f_max"]):
    """g(x, xi, t) in m/(N s) at times t (s) for one pair (x, xi) in m."""
    return Green(track, x, xi, period=period, f_max=f_max)(t, truncate=truncate)


def _config(speed, step, memory, f_max, period, adjust_step, threads):
    """A checked wr_kernel_config of Kernel's and KernelWaves' arguments."""
    cfg = ffi.new("wr_kernel_config *")
    lib.wr_kernel_config_init(cfg)
    cfg.speed = checks.number(speed, "speed", positive=True, unit="m/s")
    cfg.step = checks.number(step, "step", positive=True, unit="m")
    cfg.memory = checks.number(memory, "memory", positive=True, unit="s")
    cfg.adjust_step = 1 if checks.flag(adjust_step, "adjust_step") else 0
    cfg.threads = (checks.integer(threads, "threads", minimum=1, maximum=64)
                   if threads is not None else max(1, min(os.cpu_count() or 1, 64)))
    cfg.grid.f_max = checks.number(f_max, "f_max", positive=True, unit="Hz")
    if period is not None:
        cfg.grid.period = checks.number(period, "period", positive=True, unit="s")
    return cfg


class KernelWaves(NativeObject):
    """The speed-independent half of a Kernel build (wr_kernel_waves): the
    Bloch data of every frequency of the grid at the phases p * step of
    `track`, computed once and passed as ``Kernel(..., waves=w)`` to the
    kernels of any speed with the same track, step, grid (memory's
    automatic period, or `period`) and f_max; anything else is refused with
    the parameter named.  Those kernels are bit-identical to ones built
    without it.  ``.nbytes``: the memory held (about 39 MB for the paper's
    272 phases at 15 kHz and 0.1 s), freed by close() or when collected.
    Read-only once made: threads may share it."""

    def __init__(self, track, step=defaults.KERNEL["step"], memory=defaults.KERNEL["memory"],
                 f_max=defaults.KERNEL["grid"]["f_max"], period=None, adjust_step=False,
                 threads=None):
        checks.instance(track, Track, "track")
        cfg = _config(defaults.KERNEL["speed"], step, memory, f_max, period, adjust_step, threads)
        # N frequencies x P phases x (R, S) x 2 waves, complex
        n_freq = math.ceil(cfg.grid.f_max * (cfg.grid.period or Kernel.auto_period(cfg.memory)))
        require(64 * n_freq * math.ceil(track.bay / cfg.step),
                f"the waves of {n_freq} frequencies (memory = {cfg.memory:g} s, f_max = "
                f"{cfg.grid.f_max:g} Hz, step = {cfg.step:g} m)")
        err = new_error()
        h = lib.wr_kernel_waves_create(track._handle, cfg, err)
        if h == ffi.NULL:
            check_error(err.status or lib.WR_ENOMEM, err)
        self._own(h, lib.wr_kernel_waves_destroy, "KernelWaves", exclusive=False)
        self.track = track  # the waves refer to this handle: keep it alive
        with self._native.use() as wh:
            self.nbytes = int(lib.wr_kernel_waves_bytes(wh))


class Kernel(NativeObject):
    """The moving-wheel kernel table: ``.table[p, k]`` (m/N) is the rail
    deflection at the wheel at bay phase p due to a unit (hat-function)
    contact force k steps earlier, k steps behind.  ``.dt`` (s), ``.step``
    (m), ``.phases`` (m, the wheel positions in the bay), ``.speed``.
    ``close()`` frees the C table early (``.table`` is a copy and stays).

    Fine steps: ``phase_spacing`` (m) spaces the rows computed exactly,
    the others being interpolated in bay phase (wr_kernel.h, "Fine
    steps"); 0 chooses: every row exact up to WR_KERNEL_EXACT_PHASES rows
    per bay, else 2 mm.  ``builtin_product=True`` uses libwr's own matrix
    product instead of BLAS (the table of a core-only build).

    ``waves``: a KernelWaves of this track, step and grid, computed once for
    every speed: the same table bit for bit, built faster."""

    def __init__(self, track, speed=defaults.KERNEL["speed"], step=defaults.KERNEL["step"],
                 memory=defaults.KERNEL["memory"], f_max=defaults.KERNEL["grid"]["f_max"],
                 period=None, adjust_step=False, threads=None,
                 phase_spacing=defaults.KERNEL["phase_spacing"], builtin_product=False, waves=None):
        checks.instance(track, Track, "track")
        if waves is not None:
            checks.instance(waves, KernelWaves, "waves")
        cfg = _config(speed, step, memory, f_max, period, adjust_step, threads)
        cfg.phase_spacing = checks.number(phase_spacing, "phase_spacing", nonnegative=True, unit="m")
        cfg.builtin_product = 1 if checks.flag(builtin_product, "builtin_product") else 0
        # the table P x (M + 1) exists three times: in libwr, as .table and in
        # every stepper made from it (libwr caps one copy at 2 GiB)
        phases = math.ceil(track.bay / cfg.step)
        lags = _lags(cfg.memory, cfg.speed, cfg.step)
        require(3 * 8 * phases * lags, f"a kernel table of {phases} x {lags} (memory = "
                                       f"{cfg.memory:g} s, speed = {cfg.speed:g} m/s, "
                                       f"step = {cfg.step:g} m)")
        err = new_error()
        if waves is None:
            h = lib.wr_kernel_create(track._handle, cfg, err)
        else:
            with waves._native.use() as wh:
                h = lib.wr_kernel_create_with(track._handle, wh, cfg, err)
        if h == ffi.NULL:
            check_error(err.status or lib.WR_ENOMEM, err)
        self._adopt(h, track)
        used = ffi.new("wr_kernel_config *")
        with self._native.use() as kh:
            lib.wr_kernel_get_config(kh, used)
        self.speed = cfg.speed
        self.period, self.f_max, self.memory = used.grid.period, used.grid.f_max, used.memory
        self.phase_spacing = used.phase_spacing
        with self._native.use() as kh:
            v_cr = float(lib.wr_kernel_critical_speed(kh))
        check_memory(track, self.static_sum, self.phases, self.memory, self.speed, v_cr)

    def _adopt(self, h, track):
        """Own the C kernel h; copy its table, dt, step and phases."""
        self._own(h, lib.wr_kernel_destroy, "Kernel", exclusive=True)
        self._track = track  # keep the track alive (None for a user's table)
        P, L = ffi.new("int *"), ffi.new("int *")
        dt, st = ffi.new("double *"), ffi.new("double *")
        with self._native.use() as kh:
            lib.wr_kernel_size(kh, P, L, dt, st)
            buf = ffi.buffer(lib.wr_kernel_table(kh), P[0] * L[0] * 8)
            self.table = np.frombuffer(buf, dtype=np.float64).reshape(P[0], L[0]).copy()
        self.dt, self.step = dt[0], st[0]
        self.table.flags.writeable = False
        self.phases = np.arange(P[0]) * self.step

    @classmethod
    def from_table(cls, table, dt: float, step: float) -> "Kernel":
        """A Kernel from your own table [P, M+1] (m/N), e.g. another rail
        model: dt (s) per step, step (m) of travel; speed = step / dt, memory
        = M dt, period and f_max NaN (no inversion)."""
        dt = checks.number(dt, "dt", positive=True, unit="s")
        step = checks.number(step, "step", positive=True, unit="m")
        tab = np.ascontiguousarray(as_double_array(table, "table"))
        if tab.ndim != 2 or tab.size == 0:
            raise checks.invalid(f"table: expected a non-empty 2-D array, got shape {tab.shape}")
        err = new_error()
        h = lib.wr_kernel_from_table(tab.shape[0], tab.shape[1], dt, step, dptr(tab), err)
        if h == ffi.NULL:
            check_error(err.status or lib.WR_EINVAL, err)
        k = cls.__new__(cls)
        k._adopt(h, None)
        k.speed = step / dt
        k.period = k.f_max = float("nan")
        k.memory = (tab.shape[1] - 1) * k.dt
        return k

    @staticmethod
    def auto_period(memory: float) -> float:
        """The grid period (s) a kernel of this memory uses when period=None:
        memory + 0.05 s (wr_kernel_auto_period, the one home of the rule)."""
        return float(lib.wr_kernel_auto_period(float(memory)))

    @property
    def static_sum(self):
        """sum_k K[p, k] per phase (m/N): times Q0, the moving static deflection."""
        return self.table.sum(axis=1)
