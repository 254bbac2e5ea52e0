"""The memory limit: requests are estimated and refused before allocating.

Every request whose memory grows with an argument (finite-track bays and
layouts, run length, receptance grids, kernel tables, roughness components
and samples, command-line output) is estimated first, and one that would need
more than the limit raises WrMemoryError with the estimate, instead of
growing until the operating system kills the process.

The limit is, by priority:

1. ``wr.set_memory_limit(value)`` in this process (None: back to the default);
2. the environment variable ``WHEELRAIL_MEMORY_LIMIT`` (inherited by sweep
   worker processes and the command line, where ``--memory-limit`` sets it);
3. by default half of the physical memory (os.sysconf), or 4 GiB where that
   is unknown.

A value is a number of bytes, a size with a binary suffix (``"512M"``,
``"8G"``, ``"1.5T"``; K, M, G, T = 1024^1..4, an optional "iB"/"B"), or a
percentage of the physical memory (``"80%"``).  ``"0"`` or ``"none"``
disables the check.  The estimates are the dominant allocations measured on
the real code (documented where each is made), accurate to tens of percent:
the limit is a guard against impossible requests, not an accounting tool.
"""
from __future__ import annotations

import math
import numbers
import os

from . import errors
from ._wr import lib  # not _native, which imports this module

__all__ = ["memory_limit", "set_memory_limit", "parse_size", "require", "physical_memory",
           "ENV", "DEFAULT_FRACTION"]

ENV = "WHEELRAIL_MEMORY_LIMIT"
DEFAULT_FRACTION = 0.5
_FALLBACK = 4 << 30
_UNITS = {"": 1, "K": 1 << 10, "M": 1 << 20, "G": 1 << 30, "T": 1 << 40}

_limit = None  # set by set_memory_limit; None: environment or default


def _invalid(message):
    return errors.WrValueError(message, lib.WR_EINVAL)


def physical_memory():
    """Physical memory in bytes, or None where the system does not say."""
    try:
        n = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (AttributeError, ValueError, OSError):
        return None
    return n if n > 0 else None


def parse_size(value, name="memory limit"):
    """Bytes (int, 0 = no limit) from a number or a size text (see the module)."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        try:
            v = float(value)
        except OverflowError:  # an int beyond any double, e.g. 10**400
            raise _invalid(f"{name} = an integer of {len(str(abs(int(value))))} digits: too "
                           "large (at most about 1e308 bytes; 0 for no limit)") from None
        if not (math.isfinite(v) and v >= 0):
            raise _invalid(f"{name} = {value!r}: expected a size >= 0 in bytes")
        return int(v)
    if not isinstance(value, str):
        raise _invalid(f"{name} = {value!r}: expected bytes, a size such as '8G' or a "
                       "percentage such as '50%'")
    text = value.strip().upper()
    if text in ("0", "NONE", "OFF"):
        return 0
    try:
        if text.endswith("%"):
            pct = float(text[:-1])
            if not (math.isfinite(pct) and 0 < pct <= 100):
                raise ValueError
            return int(pct / 100.0 * (physical_memory() or _FALLBACK))
        for suffix in ("IB", "B"):
            if text.endswith(suffix) and text[:-len(suffix)][-1:] in "KMGT":
                text = text[:-len(suffix)]
                break
        unit = text[-1] if text[-1:] in "KMGT" else ""
        v = float(text[:-1] if unit else text) * _UNITS[unit]
        if not (math.isfinite(v) and v >= 0):
            raise ValueError
        return int(v)
    except (ValueError, IndexError):
        raise _invalid(f"{name} = {value!r}: expected bytes, a size such as '8G' or a "
                       "percentage such as '50%'") from None


def set_memory_limit(value):
    """Set this process's limit (see the module docstring); None restores the
    default.  Returns the previous setting (None if there was none)."""
    global _limit
    previous = _limit
    _limit = None if value is None else parse_size(value)
    return previous


def memory_limit() -> int:
    """The limit in bytes now in force (0: no limit)."""
    if _limit is not None:
        return _limit
    env = os.environ.get(ENV)
    if env:
        return parse_size(env, ENV)
    return int(DEFAULT_FRACTION * (physical_memory() or _FALLBACK))


def _fmt(n):
    if n >= 1 << 60:  # absurd requests (a 400-digit bay count) stay printable
        return f"{float(min(n, 1e308)):.3g} bytes"
    for unit, size in (("TiB", 1 << 40), ("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{int(n)} bytes"


def require(nbytes, what):
    """Raise WrMemoryError if `what` (a phrase naming the request and its
    size argument) would need more than the limit: call before allocating."""
    limit = memory_limit()
    if limit and nbytes > limit:
        raise errors.WrMemoryError(
            f"{what} needs about {_fmt(nbytes)}, more than the memory limit {_fmt(limit)} "
            f"(wr.set_memory_limit(), ${ENV} or --memory-limit to change it)", lib.WR_ENOMEM)
