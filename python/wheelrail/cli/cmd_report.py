"""wheelrail report: the paper report (the publication's figures, as the
report's panel table lists them, and the report's own figures) as one self-contained HTML file, OUT/index.html.

The report is the installed subpackage wheelrail.report (the source tree's
top-level reports/ directory, packaged with its templates), so this works
from any install that has the `report` extra (jinja2, matplotlib)."""
import os
import time

from ..atomicfile import check_directory


def paper_range() -> str:
    """The publication's figures the report reproduces, from the report's
    panel table (light: no figure module imported; the report's tests check
    that the registry holds every figure of the table)."""
    import tomllib
    from pathlib import Path
    table = Path(__file__).resolve().parents[1] / "report" / "panels.toml"
    try:
        with open(table, "rb") as fh:
            nums = sorted(int(n) for n in tomllib.load(fh)["fig"])
    except OSError:  # an install without the report
        return None
    return f"{nums[0]}–{nums[-1]}"


def register(sub):
    span = paper_range()
    figures = f"Figures {span}" if span else "figures"
    p = sub.add_parser("report", help=f"the paper report (the publication's {figures} "
                                      "and the report's own) as one HTML file")
    p.add_argument("--out", default=os.path.join("build", "report"), metavar="DIR",
                   help="output directory (default build/report); writes DIR/index.html")
    p.add_argument("--quick", action="store_true",
                   help="reduced resolution (for tests: seconds instead of about a minute)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes for the cases (default: the number of cores)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.set_defaults(func=run)


def run(args):
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers = {args.workers}: must be >= 1")
    check_directory(args.out, "--out")  # before the minute of computing
    try:
        import jinja2  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError as e:
        raise OSError(f"the report needs jinja2 and matplotlib (pip install 'wheelrail[report]'): {e}")
    from .. import report as reports
    from ..sweep import keep_freed_memory
    keep_freed_memory()  # this process's kernels and runs too, as the pool's workers
    t0 = time.perf_counter()
    log = reports.assemble.Progress(enabled=not args.quiet)
    path = reports.build_report(args.out, quick=args.quick, workers=args.workers, log=log)
    print(f"{path}  ({time.perf_counter() - t0:.1f} s)")
    return 0
