"""Shared command-line options and output helpers."""
import contextlib
import json
import math
import sys

from .. import defaults
from ..atomicfile import atomic_open, check_target
from ..track import DAMPINGS, Track

STDOUT = "-"


def add_track_options(p):
    """--pad/--bay/--dampers/--track: one of the paper cases or a TOML file."""
    p.add_argument("--pad", choices=["stiff", "soft"], default="stiff", help="paper pad (default stiff)")
    p.add_argument("--bay", type=float, default=defaults.TRACK["bay"],
                   help="sleeper bay, m (default %(default)s)")
    p.add_argument("--dampers", action="store_true", help="with rail dampers at mid-bay")
    p.add_argument("--damping", choices=DAMPINGS, default="hysteretic",
                   help="the paper's hysteretic law, or its causal constant-loss twin on every "
                        "spring and the rail (with --track: the file's track made causal); "
                        "default %(default)s")
    p.add_argument("--track", metavar="FILE.toml", help="track file (overrides --pad/--bay/--dampers)")


def track_from_args(args):
    damping = getattr(args, "damping", "hysteretic")
    if args.track:
        track = Track.from_toml(args.track)
        return track.causal_twin() if damping == "causal" else track
    return Track.paper(pad=args.pad, bay=args.bay, dampers=args.dampers, damping=damping)


def to_stdout(path):
    """True when -o is absent or '-': the CSV goes to standard output."""
    return path in (None, STDOUT)


def check_output(args):
    """Refuse an unusable -o before any computation (see atomicfile.check_target)."""
    path = getattr(args, "output", None)
    if not to_stdout(path):
        check_target(path, "-o/--output")


@contextlib.contextmanager
def output(path):
    """Write -o PATH atomically (complete or not at all), or stdout for None or '-'."""
    if to_stdout(path):
        yield sys.stdout
        sys.stdout.flush()
    else:
        with atomic_open(path, "w", encoding="utf-8", newline="") as f:
            yield f


def printable(text) -> str:
    """`text` with every control character but newline and tab escaped
    (\\x1b, \\u009b, ...): a name read from a file cannot send terminal
    escape codes to the user's terminal."""
    return "".join(c if c in "\n\t" or (c.isprintable() and not 0x80 <= ord(c) < 0xA0)
                   else (f"\\x{ord(c):02x}" if ord(c) < 0x100 else f"\\u{ord(c):04x}")
                   for c in str(text))


def _finite_json(value, path, reasons):
    if isinstance(value, dict):
        return {k: _finite_json(v, f"{path}.{k}" if path else str(k), reasons)
                for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_json(v, f"{path}[{i}]", reasons) for i, v in enumerate(value)]
    if isinstance(value, float) and not math.isfinite(value):
        reasons[path] = f"{value!r}: not computable for this case"
        return None
    return value


def json_summary(summary) -> str:
    """The run summary as strict JSON: a value that is NaN or infinite is
    written as null and listed, with the reason, under "not_finite" (JSON
    has no NaN; a reader such as jq or a browser would reject the file)."""
    reasons = {}
    clean = _finite_json(summary, "", reasons)
    if reasons:
        clean["not_finite"] = reasons
    return json.dumps(clean, indent=2, allow_nan=False)
