"""wheelrail run: one moving-wheel run as CSV plus a JSON summary on stdout;
with --layout FILE.toml (or --finite-bays N) over a finite stretch in the
time domain (stretch_options)."""
import sys

from .. import defaults
from ..contact import Wheel, check_run_arguments
from ..simulation import simulate
from ..roughness import Roughness
from .common import add_track_options, json_summary, output, printable, track_from_args
from .defect_options import add_defect_options, sources_from_args
from .finite_options import add_finite_options, finite_track_or_none
from .stretch_options import add_stretch_run_options, run_layout
from .vehicle_options import add_vehicle_options, run_vehicle, vehicle_from_args


def register(sub):
    p = sub.add_parser("run", help="moving wheel on the track: contact force, displacements (CSV)")
    add_track_options(p)
    p.add_argument("--speed", type=float, default=defaults.KERNEL["speed"],
                   help="wheel speed, m/s (default %(default)s)")
    p.add_argument("--roughness", choices=["none", "paper"], default="none",
                   help="smooth rail, or the publication's random roughness")
    p.add_argument("--seed", type=int, default=None,
                   help=f"roughness seed, with --roughness paper (default {defaults.ROUGHNESS['seed']})")
    p.add_argument("--length", type=float, default=None,
                   help="distance run, m (default 100; over a finite stretch: to 2 m before "
                        "its end)")
    p.add_argument("--step", type=float, default=None,
                   help="travel per time step, m (default 2 mm, shorter at low speeds where the "
                        "contact stepper needs it)")
    p.add_argument("--memory", type=float, default=None,
                   help=f"kernel memory, s (default {defaults.KERNEL['memory']})")
    p.add_argument("--fmax", "--f-max", dest="fmax", type=float, default=None,
                   help=f"kernel frequency limit, Hz (default {defaults.KERNEL['grid']['f_max']}"
                        "; over a finite stretch: the highest frequency the elements and the "
                        "step must resolve, default min(5000, 0.12 speed / step))")
    p.add_argument("--start", choices=["static", "rest"], default="static", help="initial state")
    add_defect_options(p)
    p.add_argument("-o", "--output", default=None,
                   help="output CSV (default: none, summary only; '-': the CSV on stdout and "
                        "the summary on stderr)")
    add_vehicle_options(p)
    add_finite_options(p)
    add_stretch_run_options(p)
    p.set_defaults(func=run)


def _periodic_defaults(args):
    """The periodic run's defaults for the options a finite stretch sets
    otherwise (None on the command line)."""
    if args.length is None:
        args.length = 100.0
    if args.memory is None:
        args.memory = defaults.KERNEL["memory"]
    if args.fmax is None:
        args.fmax = defaults.KERNEL["grid"]["f_max"]


def _refuse_stretch_options(args):
    given = [f for name, f in (("x0", "--x0"), ("element", "--element"),
                               ("supports", "--supports")) if getattr(args, name) is not None]
    if given:
        raise ValueError(f"{', '.join(given)}: options of a run over a finite stretch; add "
                         "--layout FILE.toml or --finite-bays N")


def run(args):
    check_run_arguments(args.speed, 100.0 if args.length is None else args.length,
                        0.002 if args.step is None else args.step, args.start)
    if args.seed is not None and args.roughness == "none":
        raise ValueError(f"--seed {args.seed}: a smooth run (--roughness none) has no roughness to "
                         "seed; add --roughness paper")
    if args.roughness == "paper" and args.seed is None:
        args.seed = defaults.ROUGHNESS["seed"]
    sources, radius = sources_from_args(args)
    wheel = Wheel(radius=radius)
    track = track_from_args(args)
    rough = Roughness.paper(seed=args.seed) if args.roughness == "paper" else None
    if sources is not None:
        rough = sources if rough is None else rough + sources
    layout = finite_track_or_none(args, track)
    if layout is not None:
        return run_layout(args, layout, rough, wheel)
    _refuse_stretch_options(args)
    _periodic_defaults(args)
    vehicle = vehicle_from_args(args)
    if vehicle is not None:
        return run_vehicle(args, track, vehicle, rough, radius)
    print(f"wheelrail run: {printable(track.name)}, {args.speed:g} m/s, {args.length:g} m", file=sys.stderr)
    res = simulate(track, speed=args.speed, roughness=rough, length=args.length, step=args.step,
                   memory=args.memory, wheel=wheel, start=args.start, f_max=args.fmax,
                   progress=sys.stderr.isatty() or args.length >= 200)
    if args.output:
        with output(args.output) as out:
            out.write("t_s,x_m,contact_force_n,rail_displacement_m,wheel_displacement_m,roughness_m\n")
            for row in zip(res.t, res.x, res.contact_force, res.rail_displacement,
                           res.wheel_displacement, res.roughness):
                out.write("%.10g,%.10g,%.10e,%.10e,%.10e,%.10e\n" % row)
    summary = res.summary()
    summary.update({"track": track.name, "roughness": args.roughness, "seed": args.seed})
    if sources is not None:
        summary["defects"] = repr(sources)
        summary["wheel_radius_m"] = wheel.radius
        summary["impact"] = res.impact_summary()
        summary["impact_times_s"] = [e.time for e in res.impacts()]
    print(json_summary(summary), file=sys.stderr if args.output == "-" else sys.stdout)
    return 0
