"""Spectra of results: amplitude spectrum, harmonic amplitudes, mean square per
one-third-octave band (IEC 61260-1 base-ten bands), levels and attenuation.

    import wheelrail as wr
    centres, ms = wr.spectra.third_octave(force, fs=30000.0)   # 31.5 .. 1600 Hz
    wr.spectra.labels(centres)                                 # ['31.5', '40', ...]
    A = wr.spectra.attenuation(ms_without, ms_with)            # dB, > 0: quieter

Bands: band number k has the exact mid-band value 10**(k/10) and edges
10**((2k -+ 1)/20), in the unit of ``fs`` (Hz for time series, 1/m along the
rail); k = 15 is the 31.5 Hz band, k = 30 the 1000 Hz band (IEC's index is
k - 30).

Windows.  ``amplitude`` and ``third_octave`` take ``window``:
"rectangular" (the default here: exact for records holding whole periods,
where Parseval holds bin by bin) or "hann" (the periodic Hann window,
w_n = (1 - cos 2 pi n / N) / 2, for records that are not periodic: a
random run, a profile).  A rectangular window on a non-periodic record
leaks its large low-frequency content into every band above it (sidelobes
falling as 1/f^2 in power); Hann sidelobes fall as 1/f^6.  Power
correction: the windowed bin mean squares are divided by mean(w^2)
(0.375 for Hann), so that band mean squares of a random record are
calibrated in expectation (Parseval in expectation: white noise of
variance s^2 gives s^2 times the band's share of the bandwidth); a tone
keeps its mean square a^2/2 in its band whenever its main lobe (+-2
bins) lies in the band.  ``segment`` (samples) turns on Welch averaging:
segments of that length overlapping by ``overlap`` (default 1/2), each
detrended and windowed, their mean squares averaged (resolution fs /
segment).  ``detrend``: None (default), "mean" or "linear" (least-squares
line), applied per segment before the window.  Under the periodic Hann
window a constant offset leaks only into bins 0 and 1 and a linear trend
(smooth once windowed) hardly at all; under the rectangular window a
trend is a jump at the record's ends that leaks into every bin (as 1/f^2
in power): remove it with "linear".  The RunArrays methods of
a run (``res.third_octave``, ``res.amplitude_spectrum``) use Hann by
default; ``harmonics`` always uses the rectangular window, exact for an
integer number of periods.

All functions are reentrant.  FFTW's planner is not, but libwr serialises
its own planning with an internal lock, so workspaces may be created and
destroyed from any thread (``FFTW_PLANNER_LOCK`` is no longer needed).
"""
from __future__ import annotations

import functools
import math
import threading

import numpy as np

from .checks import invalid as _invalid
from ._native import (as_double_array, check, check_error, dptr, dptr_out, ffi, lib,
                      new_error)

#: Kept for code written against earlier versions: libwr now serialises FFTW
#: planning itself (an internal mutex around every planner call), so
#: wheelrail no longer takes this lock and callers need not either.
FFTW_PLANNER_LOCK = threading.RLock()

__all__ = ["third_octave", "amplitude", "dft", "window", "WINDOWS", "DETRENDS", "estimator", "harmonics", "attenuation", "level",
           "band_numbers", "centres", "edges", "nominal", "labels", "FFTW_PLANNER_LOCK"]


def series(signal, name="signal"):
    """A 1-D, non-empty, finite float64 array (raises WrValueError)."""
    x = as_double_array(signal, name)
    if x.ndim != 1:
        raise _invalid(f"{name}: expected a 1-D array, got shape {x.shape}")
    if x.size == 0:
        raise _invalid(f"{name}: empty array")
    return x


def positive(value, name):
    """A positive finite float (raises WrValueError)."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise _invalid(f"{name} = {value!r}: expected a number") from None
    if not (math.isfinite(v) and v > 0):
        raise _invalid(f"{name} = {v}: must be positive and finite")
    return v


class _Workspace:
    """One libwr spectrum workspace (an FFTW plan for one length)."""

    def __init__(self, n):
        err = new_error()
        h = lib.wr_spectrum_create(n, err)  # libwr serialises the FFTW planner
        if h == ffi.NULL:
            check_error(err.status or lib.WR_ENOMEM, err)
        self.h = ffi.gc(h, lib.wr_spectrum_destroy)
        self.n = n

    def msg(self):
        return ffi.string(lib.wr_spectrum_errmsg(self.h)).decode(errors="replace")


_THREAD = threading.local()


def _workspace(n):
    """The calling thread's workspace for length n, kept for the next call
    of that length (a plan costs about 1 ms at 50 000 points, as much as the
    transform; FFTW_ESTIMATE plans the same transform every time, so the
    numbers do not change).  A workspace is used by one thread at a time:
    hence one per thread."""
    cache = getattr(_THREAD, "spaces", None)
    if cache is None:
        cache = _THREAD.spaces = {}
    if n not in cache:
        if len(cache) >= 8:  # a few lengths recur; bound the memory
            cache.clear()
        cache[n] = _Workspace(n)
    return cache[n]


# ------------------------------------------------------------------ bands
def band_numbers(fmin=31.5, fmax=1600.0):
    """Band numbers k of the bands from the one containing ``fmin`` to the one
    containing ``fmax`` (nominal or exact mid-band values)."""
    k0, k1 = _band_number(fmin, "fmin"), _band_number(fmax, "fmax")
    if k0 > k1:
        raise _invalid(f"fmin = {fmin}, fmax = {fmax}: need fmin <= fmax")
    return np.arange(k0, k1 + 1)


def _band_number(f, name):
    f = positive(f, name)
    k = ffi.new("int *")
    check(lib.wr_band_index(f, k))
    return k[0]


def _ks(values, name):
    """Band numbers of mid-band values (any shape)."""
    v = as_double_array(values, name)
    out = np.empty(v.shape, dtype=int)
    for i, f in np.ndenumerate(v):
        out[i] = _band_number(f, name)
    return out


def centres(k):
    """Exact mid-band values 10**(k/10) of band numbers k."""
    return np.vectorize(lambda kk: _edges(int(kk))[1], otypes=[float])(np.asarray(k))


def edges(k):
    """(lower, upper) edges of band numbers k."""
    kk = np.asarray(k)
    lo = np.vectorize(lambda j: _edges(int(j))[0], otypes=[float])(kk)
    hi = np.vectorize(lambda j: _edges(int(j))[2], otypes=[float])(kk)
    return lo, hi


def _edges(k):
    buf = ffi.new("double[3]")
    st = lib.wr_band_edges(k, buf, buf + 1, buf + 2)
    if st != lib.WR_OK:
        raise _invalid(f"band {k}: band numbers must be within +-3000")
    return buf[0], buf[1], buf[2]


def nominal(values):
    """Nominal mid-band values (IEC 61260-1 Annex E: 31.5, 40, ..., 1600)
    of mid-band values given exactly or nominally (any shape)."""
    ks = _ks(values, "values")
    return np.vectorize(lambda kk: lib.wr_band_nominal(int(kk)), otypes=[float])(ks)


def labels(values):
    """Nominal labels as strings: '31.5', '1000', '1600', '0.315'."""
    return [np.format_float_positional(v, trim="-") for v in np.atleast_1d(nominal(values))]


# ------------------------------------------------------------------ spectra
def _frequencies(n, fs):
    return np.arange(n // 2 + 1) * (fs / n)


#: Window names accepted by amplitude and third_octave.
WINDOWS = ("rectangular", "hann")
#: Detrending applied to each segment before the window.
DETRENDS = ("mean", "linear", None)


def window(name, n):
    """The window of length n: "rectangular" (ones) or "hann" (periodic,
    DFT-even: w_k = (1 - cos(2 pi k / n)) / 2, whose 50 %-overlapped copies
    add up to a constant)."""
    n = _count(n, "n")
    if name == "rectangular":
        return np.ones(n)
    if name == "hann":
        return 0.5 - 0.5 * np.cos(2.0 * np.pi * np.arange(n) / n)
    raise _invalid(f"window = {name!r}: expected one of {', '.join(WINDOWS)}")


@functools.lru_cache(maxsize=16)
def _window(name, n):
    """window(name, n), read-only and kept (the segments of every record of
    one length share it)."""
    w = window(name, n)
    w.setflags(write=False)
    return w


def estimator(window="hann", segment=None, overlap=0.5, fs=None, n=None):
    """A one-line description of a spectral estimator, for reports: the
    window, its power correction, segments and resolution."""
    if window not in WINDOWS:
        raise _invalid(f"window = {window!r}: expected one of {', '.join(WINDOWS)}")
    text = ("rectangular window (no correction)" if window == "rectangular" else
            "periodic Hann window, power-corrected (bin mean squares divided by mean(w²) = 0.375)")
    length = segment if segment is not None else n
    if segment is None:
        text = "periodogram, one segment, " + text
    else:
        text = f"Welch average of {segment}-sample segments overlapping {100 * overlap:g} %, " + text
    if fs is not None and length:
        text += f"; resolution {fs / length:.3g} Hz ({length} samples at {fs:.6g} Hz)"
    return text


def _detrended(x, detrend):
    if detrend is None:
        return x
    if detrend == "mean":
        return x - x.mean()
    if detrend == "linear":
        t = np.arange(x.size, dtype=np.float64) - 0.5 * (x.size - 1)
        den = float(np.dot(t, t))
        slope = float(np.dot(t, x)) / den if den > 0 else 0.0
        return x - x.mean() - slope * t
    raise _invalid(f"detrend = {detrend!r}: expected 'mean', 'linear' or None")


def _segments(x, window_name, segment, overlap, detrend):
    """([detrended segments], window or None for one rectangular segment
    of the whole record)."""
    if segment is None:
        length = x.size
    else:
        length = _count(segment, "segment")
        if length > x.size:
            raise _invalid(f"segment = {length}: longer than the series ({x.size} samples)")
    try:
        ov = float(overlap)
    except (TypeError, ValueError):
        raise _invalid(f"overlap = {overlap!r}: expected a number in [0, 1)") from None
    if not 0.0 <= ov < 1.0:
        raise _invalid(f"overlap = {ov}: expected a number in [0, 1)")
    w = _window(window_name, length)
    hop = max(1, int(round(length * (1.0 - ov))))
    starts = range(0, x.size - length + 1, hop)
    segs = [_detrended(x[s:s + length], detrend) for s in starts]
    return segs, (None if window_name == "rectangular" else w)


def dft(signal, fs):
    """One-sided DFT X_k = sum x_n exp(-2 pi i k n / N): (f, X complex128)."""
    x = series(signal)
    fs = positive(fs, "fs")
    w = _workspace(x.size)
    X = np.empty(x.size // 2 + 1, dtype=np.complex128)
    check(lib.wr_spectrum_dft(w.h, dptr(x), dptr_out(X)), w.msg)
    return _frequencies(x.size, fs), X


def amplitude(signal, fs, window="rectangular", scaling="power", segment=None, overlap=0.5,
              detrend=None):
    """Single-sided amplitude spectrum: (f, amp) with f = k fs / L, k = 0..L/2
    (L = len(signal), or ``segment`` with Welch averaging).

    scaling "power": amp[k]^2 / 2 is the bin's mean square (0 < k < L/2),
    so the squares add up to the mean square (exactly with the rectangular
    window, in expectation with Hann); "amplitude": a cosine of amplitude a
    at a bin frequency reads a (Hann: bins divided by the coherent gain 1/2;
    between bins it reads up to 1.42 dB low).  With the rectangular window
    the two coincide.  amp[0] is the mean of what the detrending leaves
    (the signal's mean with detrend=None and the rectangular window).  Windows,
    segments and detrending: see the module docstring."""
    x = series(signal)
    fs = positive(fs, "fs")
    if scaling not in ("power", "amplitude"):
        raise _invalid(f"scaling = {scaling!r}: expected 'power' or 'amplitude'")
    segs, w = _segments(x, window, segment, overlap, detrend)
    n = segs[0].size
    ws = _workspace(n)
    amp = np.empty(n // 2 + 1)
    if w is None and len(segs) == 1:  # rectangular, one segment: the exact DFT amplitudes
        check(lib.wr_spectrum_amplitude(ws.h, dptr(segs[0]), dptr_out(amp)), ws.msg)
        return _frequencies(n, fs), amp
    if w is None:
        gain = 1.0
    else:
        gain = float(np.mean(w)) if scaling == "amplitude" else math.sqrt(float(np.mean(w * w)))
    power = np.zeros(n // 2 + 1)
    for seg in segs:
        check(lib.wr_spectrum_amplitude(ws.h, dptr(seg if w is None else seg * w), dptr_out(amp)),
              ws.msg)
        power += amp * amp
    return _frequencies(n, fs), np.sqrt(power / len(segs)) / gain


def harmonics(signal, fs, periods, count):
    """Harmonic amplitudes of a periodic steady state holding exactly
    ``periods`` periods: (f_h, C_h) for h = 0..count-1, with
    x(t) = Re sum C_h exp(+i h w0 t); |C_h| is the amplitude, C_0 the mean."""
    x = series(signal)
    fs = positive(fs, "fs")
    periods, count = _count(periods, "periods"), _count(count, "count")
    w = _workspace(x.size)
    c = np.empty(count, dtype=np.complex128)
    check(lib.wr_spectrum_harmonics(w.h, dptr(x), periods, count, dptr_out(c)), w.msg)
    return np.arange(count) * (periods * fs / x.size), c


def _count(v, name):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
        raise _invalid(f"{name} = {v!r}: expected a positive integer")
    return int(v)


def third_octave(signal, fs, fmin=31.5, fmax=1600.0, window="rectangular", segment=None,
                 overlap=0.5, detrend=None):
    """Mean square per one-third-octave band from the band containing
    ``fmin`` to the one containing ``fmax``: (centres, mean_square), centres
    the exact mid-band values (``labels(centres)`` gives '31.5' ...).  With
    the rectangular window and one segment the band mean squares add up to
    the mean square of the content between the outer band edges exactly;
    with Hann, in expectation (power correction 1 / mean(w^2)).  Windows,
    Welch segments and detrending: see the module docstring."""
    x = series(signal)
    fs = positive(fs, "fs")
    ks = band_numbers(fmin, fmax)
    segs, w = _segments(x, window, segment, overlap, detrend)
    ws = _workspace(segs[0].size)
    ms = np.empty(ks.size)
    total = np.zeros(ks.size)
    for seg in segs:
        y = seg if w is None else seg * w
        check(lib.wr_spectrum_bands(ws.h, dptr(y), fs, int(ks[0]), int(ks[-1]), dptr_out(ms)),
              ws.msg)
        total += ms
    if w is None and len(segs) == 1:
        return centres(ks), ms
    norm = 1.0 if w is None else float(np.mean(w * w))
    return centres(ks), total / (len(segs) * norm)


def attenuation(without, with_):
    """Attenuation per band A = 10 log10(X2_without / X2_with), dB (positive:
    the "with" case is quieter)."""
    a = series(without, "without")
    b = series(with_, "with_")
    if a.shape != b.shape:
        raise _invalid(f"without {a.shape} and with_ {b.shape}: shapes differ")
    out = np.empty(a.size)
    err = new_error()
    check_error(lib.wr_band_attenuation(a.size, dptr(a), dptr(b), dptr_out(out), err), err)
    return out


def level(mean_square, ref):
    """Level 10 log10(ms / ref**2), dB re ``ref`` (e.g. 1e-6 m for dB re 1 um)."""
    a = series(mean_square, "mean_square")
    out = np.empty(a.size)
    err = new_error()
    check_error(lib.wr_band_level(a.size, dptr(a), positive(ref, "ref"), dptr_out(out), err), err)
    return out
