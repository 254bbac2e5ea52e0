"""Shared command-line options and output helpers."""
import contextlib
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
