"""`wheelrail run --layout FILE.toml` (or --finite-bays N): the wheel, or a
vehicle (--vehicle FILE.toml, --wheels N --spacing A), over a finite
stretch in the time domain (wr.simulate on a wr.FiniteTrack,
docs/stretch.md) instead of the periodic track.  The run's CSV as on the
periodic track (per wheel for a vehicle), the summary with the supports'
peaks, and --supports FILE.csv: every support's envelope (pad and ballast
force, sleeper displacement), also written by `wheelrail stretch`."""
import sys

from ..atomicfile import check_target
from ..simulation import simulate
from .common import json_summary, output, printable, to_stdout
from .vehicle_options import vehicle_from_args, write_wheels

#: the envelope columns of --supports: (quantity, unit)
SUPPORT_COLUMNS = (("pad_force", "n"), ("ballast_force", "n"), ("sleeper", "m"))

#: options of the periodic kernel method that a finite stretch does not take
PERIODIC_ONLY = (("memory", "--memory"),)


def add_stretch_run_options(p):
    g = p.add_argument_group("finite stretch (with --layout or --finite-bays: time domain, "
                             "causal laws only, --damping causal)")
    g.add_argument("--x0", type=float, default=None,
                   help="start position, m, in the layout's coordinates (default 2 m into the "
                        "stretch; --length then defaults to 2 m before its end)")
    g.add_argument("--element", type=float, default=None,
                   help="rail element length, m (default: a tenth of the shortest bending "
                        "wavelength at --fmax)")
    g.add_argument("--supports", default=None, metavar="FILE.csv",
                   help="write each support's envelope here: x, the largest and smallest pad "
                        "force, ballast force and sleeper displacement over the run")


def refuse_periodic_only(args):
    """A finite stretch has no kernel, so no kernel memory: refuse it by
    name rather than ignore it."""
    given = [flag for name, flag in PERIODIC_ONLY if getattr(args, name, None) is not None]
    if given:
        raise ValueError(f"{', '.join(given)}: not available over a finite stretch "
                         "(--layout/--finite-bays runs in the time domain, no kernel)")


def write_supports(path, x, envelope):
    """x_m and, per SUPPORT_COLUMNS quantity, its max and min over the run."""
    with output(path) as out:
        out.write("x_m," + ",".join(f"{c}_max_{u},{c}_min_{u}" for c, u in SUPPORT_COLUMNS)
                  + "\n")
        for i, xi in enumerate(x):
            vals = [v for c, _ in SUPPORT_COLUMNS for v in (envelope[c][0][i], envelope[c][1][i])]
            out.write(f"{xi:.10g}," + ",".join(f"{v:.10e}" for v in vals) + "\n")


def supports_summary(res) -> dict:
    """The run's largest support loads and where they are (JSON fields)."""
    out = {"supports": int(len(res.supports["x"])), "dofs": int(res.info["n_dof"]),
           "element_m": float(res.info["element"])}
    for name, unit in SUPPORT_COLUMNS:
        hi = res.supports[name][0]
        if len(hi):
            i = int(hi.argmax())
            out[f"{name}_max_{unit}"] = float(hi[i])
            out[f"{name}_max_at_m"] = float(res.supports["x"][i])
    return out


def run_layout(args, layout, roughness, wheel):
    """One wheel, or the vehicle of --vehicle / --wheels, over the finite
    stretch `layout` with run's options."""
    refuse_periodic_only(args)
    if args.supports and not to_stdout(args.supports):
        check_target(args.supports, "--supports")
    vehicle = vehicle_from_args(args)
    res = simulate(layout, speed=args.speed, roughness=roughness, length=args.length,
                   step=args.step, start=args.start, f_max=args.fmax, x0=args.x0,
                   element=args.element, **({"vehicle": vehicle} if vehicle is not None
                                            else {"wheel": wheel}))
    # after the run: a refusal (a hysteretic law, a bad x0) stays one line
    who = "" if vehicle is None else f"{printable(vehicle.name)}, "
    print(f"wheelrail run: {printable(layout.name)} (finite stretch, time domain), {who}"
          f"{args.speed:g} m/s, {res.x[-1] - res.x[0] + res.step:g} m", file=sys.stderr)
    if args.output and vehicle is not None:
        write_wheels(args.output, res)
    elif args.output:
        with output(args.output) as out:
            out.write("t_s,x_m,contact_force_n,rail_displacement_m,wheel_displacement_m,"
                      "roughness_m\n")
            for row in zip(res.t, res.x, res.contact_force, res.rail_displacement,
                           res.wheel_displacement, res.roughness):
                out.write("%.10g,%.10g,%.10e,%.10e,%.10e,%.10e\n" % row)
    if args.supports:
        write_supports(args.supports, res.supports["x"],
                       {c: res.supports[c] for c, _ in SUPPORT_COLUMNS})
    summary = res.summary()
    summary.update({"track": layout.name, "roughness": args.roughness, "seed": args.seed,
                    "x0_m": float(res.x[0] - res.step), **supports_summary(res)})
    print(json_summary(summary), file=sys.stderr if args.output == "-" else sys.stdout)
    return 0
