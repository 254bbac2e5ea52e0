"""Raw layer: the cffi module plus the one `check` that turns a libwr status
into an exception carrying the C message, array helpers, and `Handle`, the
one owner of every libwr handle held by a Python object."""
import contextlib
import math
import threading
import weakref

import numpy as np

from ._wr import ffi, lib
from . import errors
from .memory import require

_BY_STATUS = {
    lib.WR_EINVAL: errors.WrValueError,
    lib.WR_ENOMEM: errors.WrMemoryError,
    lib.WR_ESINGULAR: errors.WrSingularError,
    lib.WR_ENOTREADY: errors.WrRuntimeError,
    lib.WR_EINTERNAL: errors.WrRuntimeError,
    lib.WR_EIO: errors.WrIOError,
}


def raise_status(status, message):
    """Raise the exception class that matches a negative status."""
    text = message or ffi.string(lib.wr_strerror(status)).decode()
    cls = _BY_STATUS.get(status, errors.WrError)
    raise cls(text, status)


def check(status, message_fn=None):
    """Return status if >= 0, else raise with message_fn() (the handle's message)."""
    if status >= 0:
        return status
    msg = message_fn() if message_fn is not None else ""
    raise_status(status, msg)


def new_error():
    """A fresh wr_error for constructors."""
    return ffi.new("wr_error *")


def error_message(err):
    return ffi.string(err.message).decode(errors="replace")


def check_error(status, err):
    """check() for functions that fill a wr_error."""
    if status < 0:
        raise_status(status, error_message(err))
    return status


def as_double_array(a, name):
    """A C-contiguous float64 copy/view of `a`, rejecting what cannot be used."""
    arr = np.asarray(a)
    if arr.dtype.kind not in "iuf":
        raise errors.WrValueError(f"{name}: expected real numbers, got dtype {arr.dtype}", lib.WR_EINVAL)
    arr = np.ascontiguousarray(arr, dtype=np.float64).reshape(arr.shape)  # keep 0-d as 0-d
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].flat[0]
        raise errors.WrValueError(f"{name}: values must be finite, got {bad}", lib.WR_EINVAL)
    return arr


def dptr(arr):
    """cffi pointer to a contiguous float64 (or complex128) numpy array."""
    return ffi.from_buffer("double[]", arr, require_writable=False)


def dptr_out(arr):
    return ffi.from_buffer("double[]", arr, require_writable=True)


def version():
    return ffi.string(lib.wr_version()).decode()


def _same_pairs_per_group(xs, xis, n_groups):
    """True when the sorted pairs (xs, xis) are n_groups equal runs of
    equal length: every frequency has the same receivers and sources, the
    same bits (so that -0.0 and 0.0 are not taken for each other)."""
    if xs.size % n_groups:
        return False
    m = xs.size // n_groups
    for a in (xs, xis):
        rows = a.view(np.int64).reshape(n_groups, m)
        if not (rows == rows[0]).all():
            return False
    return True


def receptance_pairs(x, xi, f_hz, rotation, call, call_grid=None):
    """Broadcast x, xi (m) and f_hz (Hz) and evaluate a receptance in groups
    of equal frequency (sorted by source within a group, so that a solver
    re-uses its per-frequency and per-source set-up).  ``call(omega, xs, xis,
    out, rot)`` fills ``out`` (and ``rot`` unless it is None) for one group,
    omega in rad/s.  Returns the complex128 array(s) of the broadcast shape.

    ``call_grid(omegas, xs, xis, out, rot)``, if given, fills out[f * n + j]
    for every frequency omegas[f] and pair j: used when every frequency has
    the same pairs (a grid of frequencies at given points), one call instead
    of one per frequency, with the same calls in the same order underneath
    (the library's receptance loops over the frequencies as this does)."""
    xa, xia, fa = as_double_array(x, "x"), as_double_array(xi, "xi"), as_double_array(f_hz, "f_hz")
    try:
        shape = np.broadcast_shapes(xa.shape, xia.shape, fa.shape)
    except ValueError:
        raise errors.WrValueError(f"x, xi, f_hz: shapes {xa.shape}, {xia.shape}, {fa.shape} do not "
                                  "broadcast", lib.WR_EINVAL) from None
    # measured ~75 bytes per point: 3 raveled inputs, sort order, outputs
    require(80 * (2 if rotation else 1) * math.prod(shape),
            f"a receptance grid of {math.prod(shape)} points")
    xb, xib, fb = np.broadcast_arrays(xa, xia, fa)
    shape = xb.shape
    xf, xif, ff = (np.ascontiguousarray(a.ravel()) for a in (xb, xib, fb))
    out = np.empty(xf.size, dtype=np.complex128)
    rot = np.empty(xf.size, dtype=np.complex128) if rotation else None
    if xf.size:
        order = np.lexsort((xif, ff))  # by frequency, then source
        fs = ff[order]
        starts = np.flatnonzero(np.r_[True, fs[1:] != fs[:-1]])
        ends = np.r_[starts[1:], fs.size]
        xs, xis = xf[order], xif[order]

        def fill(idx, evaluate):
            o = np.empty(idx.size, dtype=np.complex128)
            r = np.empty(idx.size, dtype=np.complex128) if rotation else None
            evaluate(o, r)
            out[idx] = o
            if rotation:
                rot[idx] = r

        if call_grid is not None and starts.size > 1 and _same_pairs_per_group(xs, xis, starts.size):
            m = ends[0]
            fill(order, lambda o, r: call_grid(2.0 * np.pi * fs[starts], xs[:m], xis[:m], o, r))
        else:
            for s, e in zip(starts, ends):
                fill(order[s:e], lambda o, r: call(2.0 * np.pi * fs[s], xs[s:e], xis[s:e], o, r))
    if rotation:
        return out.reshape(shape), rot.reshape(shape)
    return out.reshape(shape)


class Handle:
    """Owns one libwr handle for a Python object and makes misuse from
    several threads safe: a use after ``close()`` raises WrRuntimeError,
    and the handle is destroyed only when the last call in flight returns
    (a count of users), so ``close()`` during a call in another thread can
    neither crash that call nor change its result.

    ``exclusive=True`` (every handle with per-call state: samplers, solvers,
    FFT workspaces) also serialises the calls with a re-entrant lock, as
    libwr requires ("used by one thread at a time"), so two threads sharing
    one object get the numbers one thread would.  ``exclusive=False`` is for
    handles libwr documents as immutable (a roughness, a track), which
    threads use in parallel.  ``depends`` are Handles that libwr requires to
    outlive this one (a sampler's roughness): each counts this handle as a
    user until it is destroyed, so closing the parent first is safe too.

    ``errmsg(ptr)`` returns the handle's last C message for `call`.  Without
    close(), the handle is destroyed when the Handle is garbage-collected.
    """

    __slots__ = ("what", "exclusive", "_ptr", "_errmsg", "_state", "_calls", "_users",
                 "_closed", "_finalizer", "__weakref__")

    def __init__(self, ptr, destroy, what, *, exclusive, errmsg=None, depends=()):
        self.what = what
        self.exclusive = bool(exclusive)
        self._errmsg = errmsg
        self._state = threading.Lock()       # guards _users and _closed only
        self._calls = threading.RLock() if exclusive else None
        self._users = 0
        self._closed = False
        deps = []
        try:
            for d in depends:
                d._enter()
                deps.append(d)
        except BaseException:
            _destroy(ptr, destroy, deps)
            raise
        self._ptr = ptr
        self._finalizer = weakref.finalize(self, _destroy, ptr, destroy, tuple(deps))
        self._finalizer.atexit = False       # as ffi.gc: the OS reclaims at exit

    @property
    def closed(self) -> bool:
        return self._closed

    def _enter(self):
        with self._state:
            if self._closed:
                raise errors.WrRuntimeError(f"{self.what} is closed", lib.WR_ENOTREADY)
            self._users += 1

    def _leave(self):
        with self._state:
            self._users -= 1
            last = self._closed and self._users == 0
        if last:
            self._finalizer()

    @contextlib.contextmanager
    def use(self):
        """``with handle.use() as ptr:`` the raw pointer, valid in the block
        (under the call lock when exclusive)."""
        self._enter()
        try:
            if self._calls is None:
                yield self._ptr
            else:
                with self._calls:
                    yield self._ptr
        finally:
            self._leave()

    def call(self, fn, *args):
        """``fn(ptr, *args)`` for a libwr function returning a status;
        raises with the handle's message on a negative status."""
        with self.use() as ptr:
            status = fn(ptr, *args)
            if status < 0:
                raise_status(status, self._errmsg(ptr) if self._errmsg else "")
            return status

    def close(self):
        """Refuse new calls; destroy now, or when the calls in flight end.
        Idempotent."""
        with self._state:
            self._closed = True
            last = self._users == 0
        if last:
            self._finalizer()


def _destroy(ptr, destroy, deps):
    destroy(ptr)
    for d in deps:
        d._leave()


def errmsg_of(fn):
    """An errmsg(ptr) for Handle from a libwr wr_<noun>_errmsg function."""
    return lambda ptr: ffi.string(fn(ptr)).decode(errors="replace")


class NativeObject:
    """Base of the Python classes that own a libwr handle in ``self._native``
    (a Handle): ``close()`` frees it early, ``with obj:`` closes on exit;
    any use after close raises WrRuntimeError (see Handle)."""

    _native: Handle = None

    def _own(self, ptr, destroy, what, *, exclusive, errmsg=None, depends=()):
        self._native = Handle(ptr, destroy, what, exclusive=exclusive, errmsg=errmsg,
                              depends=depends)

    @property
    def closed(self) -> bool:
        return self._native is None or self._native.closed

    def close(self):
        """Free the C handle now (idempotent); calls in other threads that
        already started finish first, later calls raise WrRuntimeError."""
        if self._native is not None:
            self._native.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
