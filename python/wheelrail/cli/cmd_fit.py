"""wheelrail fit: fit track parameters to a measured receptance and/or
decay rate (CSV) from a start track (TOML); writes the fitted track (TOML,
with the fit summary as comments) and a fit report (PNG: measured, start
and fitted curves, parameters with uncertainties, warnings)."""
import math
import os
import sys
import warnings

from ..atomicfile import atomic_files, check_target
from ..calibrate import TIME_LIMIT, FitWarning, fit_track
from ..fitfiles import read_decay_rate_csv, read_receptance_csv
from ..track import Track
from .common import printable


def register(sub):
    p = sub.add_parser("fit", help="fit track parameters to a measured receptance / decay rate")
    p.add_argument("--track", required=True, metavar="START.toml", help="start track file")
    p.add_argument("--receptance", default=None, metavar="MEAS.csv",
                   help="f_hz,re_m_per_n,im_m_per_n[,weight] or f_hz,abs_m_per_n[,weight]")
    p.add_argument("--x", type=float, default=None,
                   help="receptance: receiver position in the cell, m (default mid-bay)")
    p.add_argument("--xi", type=float, default=None, help="force position, m (default = x)")
    p.add_argument("--decay-rate", default=None, metavar="DR.csv",
                   help="band_hz,decay_rate_db_per_m[,weight]")
    p.add_argument("--params", required=True, metavar="P1,P2,...",
                   help="parameters to fit, e.g. k_pad,eta_pad,k_ballast,eta_ballast")
    p.add_argument("--bounds", action="append", default=[], metavar="NAME=LOW:HIGH",
                   help="bounds of a parameter, SI (repeatable; default start/10 .. start*10)")
    p.add_argument("--report", default=None, metavar="FILE.png",
                   help="fit report (default: beside -o with .png)")
    p.add_argument("--time-limit", type=float, default=TIME_LIMIT, metavar="SECONDS",
                   help="refuse a fit estimated to take longer (default %(default)g s)")
    p.add_argument("-o", "--output", required=True, metavar="FITTED.toml",
                   help="fitted track file")
    p.set_defaults(func=run)


def _bounds(items):
    out = {}
    for text in items:
        name, sep, rng = text.partition("=")
        lo, sep2, hi = rng.partition(":")
        try:
            if not (sep and sep2):
                raise ValueError
            out[name.strip()] = (float(lo), float(hi))
        except ValueError:
            raise ValueError(f"--bounds {text!r}: expected NAME=LOW:HIGH, e.g. "
                             "k_pad=50e6:2e9") from None
    return out


def run(args):
    if not args.time_limit > 0:  # NaN too; inf: no limit
        raise ValueError(f"--time-limit {args.time_limit}: must be positive (s)")
    report = args.report or os.path.splitext(args.output)[0] + ".png"
    check_target(report, "--report")
    if args.receptance is None and args.decay_rate is None:
        raise ValueError("give --receptance and/or --decay-rate: nothing to fit to")
    bounds = _bounds(args.bounds)
    track = Track.from_toml(args.track)
    data = []
    if args.receptance is not None:
        data.append(read_receptance_csv(args.receptance, x=args.x, xi=args.xi))
    if args.decay_rate is not None:
        data.append(read_decay_rate_csv(args.decay_rate))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)  # printed below, one per line
        fit = fit_track(track, data, args.params, bounds=bounds,
                        time_limit=None if args.time_limit == math.inf else args.time_limit)
    from ..calibrate_plot import fit_report_png
    head = ["# fitted by `wheelrail fit` from " + os.path.basename(args.track)]
    head += ["# " + line for line in fit.table().splitlines()]
    head += [f"# scatter of the log residuals {fit.scatter:.3g}; {fit.message}"]
    head += ["# WARNING: " + w for w in fit.warnings]
    png = fit_report_png(fit)
    with atomic_files() as open_output:  # neither file replaced unless both are written
        open_output(args.output, what="-o/--output").write(
            "\n".join(head) + "\n" + fit.track.to_toml())
        open_output(report, "wb", what="--report").write(png)
    print(fit.table())
    for w in fit.warnings:
        print(f"wheelrail fit: warning: {printable(w)}", file=sys.stderr)
    return 0
