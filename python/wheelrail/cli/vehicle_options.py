"""`wheelrail run` with several wheels: --vehicle FILE.toml (a vehicle
file, docs/vehicle.md) or --wheels N --spacing A (N rigid wheels A m
apart, the publication's wheel each).  The CSV has one column per wheel
and quantity; the JSON summary lists each wheel's (wr.TrainResult.summary)."""
import sys

from ..simulation import simulate
from ..vehicle import Vehicle
from .common import json_summary, output, printable


def add_vehicle_options(p):
    g = p.add_argument_group("several wheels (instead of one)")
    g.add_argument("--vehicle", metavar="FILE.toml", default=None,
                   help="vehicle file: wheels, bogies, suspension (docs/vehicle.md)")
    g.add_argument("--wheels", type=int, default=None, metavar="N",
                   help="N rigid wheels (the publication's), --spacing apart")
    g.add_argument("--spacing", type=float, default=None, metavar="A",
                   help="distance between consecutive --wheels, m")


def vehicle_from_args(args):
    """The Vehicle the options ask for, or None (one wheel)."""
    if args.vehicle is not None:
        if args.wheels is not None or args.spacing is not None:
            raise ValueError("--vehicle: give either a vehicle file or --wheels/--spacing")
        return Vehicle.from_toml(args.vehicle)
    if args.wheels is None and args.spacing is None:
        return None
    if args.wheels is None or args.spacing is None:
        raise ValueError("--wheels and --spacing go together (N rigid wheels A m apart)")
    if args.wheels < 1:
        raise ValueError(f"--wheels {args.wheels}: need at least one wheel")
    if not args.spacing > 0:
        raise ValueError(f"--spacing {args.spacing}: must be positive (m)")
    return Vehicle.wheels([i * args.spacing for i in range(args.wheels)])


QUANTITIES = (("contact_force", "n", "%.10e"), ("rail_displacement", "m", "%.10e"),
              ("wheel_displacement", "m", "%.10e"), ("roughness", "m", "%.10e"))


def write_wheels(path, res):
    """A several-wheel run's CSV: t, x, then each QUANTITIES column per wheel."""
    N = res.n_wheels
    with output(path) as out:
        out.write(",".join(["t_s", "x_m"] + [f"{q}_{u}_{i}" for q, u, _ in QUANTITIES
                                             for i in range(N)]) + "\n")
        cols = [res.t, res.x] + [getattr(res, q)[:, i] for q, _, _ in QUANTITIES
                                 for i in range(N)]
        fmt = ",".join(["%.10g", "%.10g"] + [f for _, _, f in QUANTITIES for _ in range(N)])
        for row in zip(*cols):
            out.write(fmt % row + "\n")


def run_vehicle(args, track, vehicle, roughness, wheel_radius=None):
    res = simulate(track, vehicle=vehicle, speed=args.speed, roughness=roughness,
                   length=args.length, step=args.step, memory=args.memory,
                   start=args.start, f_max=args.fmax, wheel_radius=wheel_radius)
    print(f"wheelrail run: {printable(track.name)}, {printable(vehicle.name)}, {args.speed:g} m/s, {args.length:g} m",
          file=sys.stderr)
    if args.output:
        write_wheels(args.output, res)
    summary = res.summary()
    summary.update({"track": track.name, "roughness": args.roughness, "seed": args.seed})
    print(json_summary(summary), file=sys.stderr if args.output == "-" else sys.stdout)
    return 0
