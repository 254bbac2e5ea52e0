"""wheelrail stretch: one wheel over a finite stretch in the time domain
(wheelrail.stretch, docs/stretch.md): contact force, rail and wheel per step
as CSV, and optionally the peak envelope of every support's pad force,
ballast force and sleeper displacement.  `wheelrail run --layout` runs the
same model with run's options (roughness, defects) and CSV."""
import numpy as np

from ..memory import require
from ..stretch import Stretch
from .common import add_track_options, output, track_from_args
from .finite_options import add_finite_options, finite_track_or_none
from .stretch_options import write_supports


def register(sub):
    p = sub.add_parser("stretch", help="one wheel over a finite stretch, time domain (CSV); "
                                       "needs causal laws (--damping causal)")
    add_track_options(p)
    add_finite_options(p)
    p.add_argument("--speed", type=float, default=40.0, help="wheel speed, m/s")
    p.add_argument("--step", type=float, default=0.002, help="travel per time step, m")
    p.add_argument("--x0", type=float, default=None,
                   help="start position, m (default 2 m into the stretch)")
    p.add_argument("--distance", type=float, default=None,
                   help="travel, m (default to 2 m before the stretch's end)")
    p.add_argument("--f-max", type=float, default=None,
                   help="highest frequency to resolve, Hz (default: what the step resolves)")
    p.add_argument("--element", type=float, default=None, help="rail element length, m")
    p.add_argument("--supports", default=None, metavar="FILE.csv",
                   help="write each support's envelope (pad, ballast, sleeper) here")
    p.add_argument("-o", "--output", default=None, help="output CSV (default stdout)")
    p.set_defaults(func=run)


def run(args):
    track = track_from_args(args)
    layout = finite_track_or_none(args, track)
    if layout is None:
        raise ValueError("wheelrail stretch needs --layout FILE.toml or --finite-bays N")
    if not (args.speed > 0 and args.step > 0):
        raise ValueError(f"--speed = {args.speed}, --step = {args.step}: must be positive")
    dt = args.step / args.speed
    f_max = args.f_max if args.f_max is not None else 0.12 / dt
    x0 = layout.x_start + 2.0 if args.x0 is None else args.x0
    dist = (layout.x_end - 2.0 - x0) if args.distance is None else args.distance
    n = int(dist / args.step)
    if n < 1:
        raise ValueError(f"--distance = {dist:g} m: the stretch leaves no travel from x0 = {x0:g} m")
    require(8 * 4 * n, f"{n} steps")
    run_ = Stretch(layout, dt=dt, speed=args.speed, f_max=f_max, element=args.element,
                   wheels=[{"x0": x0}])
    res = run_.run(n)
    with output(args.output) as out:
        out.write("t_s,x_m,force_n,rail_m,wheel_m\n")
        for k in range(n):
            out.write(f"{(k + 1) * dt:.10g},{x0 + (k + 1) * args.step:.10g},"
                      f"{res['force'][k, 0]:.10e},{res['rail'][k, 0]:.10e},"
                      f"{res['wheel'][k, 0]:.10e}\n")
    if args.supports:
        write_supports(args.supports, run_.support_x, run_.envelope())
    return 0 if np.all(np.isfinite(res["force"])) else 1
