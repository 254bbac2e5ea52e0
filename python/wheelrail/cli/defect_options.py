"""Command-line options of the discrete defects (wheelrail run): a wheel
flat, joints, steps, dips, a measured profile, a defect file (TOML), the
wheel radius.  sources_from_args builds one source (or None) from them."""
from ..defectfile import load_defects
from ..defects import WHEEL_RADIUS, DippedJoint, LocalDip, MeasuredProfile, RailStep, WheelFlat


def _numbers(text, names, option):
    parts = text.split(",")
    if len(parts) != len(names):
        raise ValueError(f"{option} {text!r}: expected {len(names)} numbers "
                         f"{','.join(names)}")
    try:
        return [float(p) for p in parts]
    except ValueError:
        raise ValueError(f"{option} {text!r}: expected numbers {','.join(names)}") from None


def add_defect_options(p):
    g = p.add_argument_group("discrete defects (sources add; see docs/defects.md)")
    g.add_argument("--wheel-radius", type=float, default=None,
                   help=f"wheel radius, m (default {WHEEL_RADIUS}, or the defect file's)")
    g.add_argument("--flat-length", type=float, default=None, help="wheel flat length, m")
    g.add_argument("--flat-shape", choices=["sharp", "rounded"], default="sharp",
                   help="fresh flat (sharp edges) or worn (raised cosine)")
    g.add_argument("--flat-rounded-length", type=float, default=None,
                   help="length of the rounded flat, m (default the flat length)")
    g.add_argument("--flat-position", type=float, default=0.0,
                   help="travel at which the flat's centre first reaches the contact, m")
    g.add_argument("--joint", action="append", default=[], metavar="ANGLE,LENGTH,POSITION",
                   help="dipped joint: total dip angle (rad), dipped length (m), position (m); "
                        "repeatable")
    g.add_argument("--rail-step", action="append", default=[], metavar="HEIGHT,POSITION",
                   help="rail step: height (m, > 0 up), position (m); repeatable")
    g.add_argument("--dip", action="append", default=[], metavar="DEPTH,LENGTH,POSITION",
                   help="cosine dip (squat): depth (m), length (m), position (m); repeatable")
    g.add_argument("--raw-rail", action="store_true",
                   help="joints and steps as the raw rail profile (default: the path of the "
                        "wheel centre rolling over them)")
    g.add_argument("--rolled-smooth", action="store_true",
                   help="dips and the measured rail profile as the path of the wheel centre "
                        "rolling over them (default: the shapes themselves)")
    g.add_argument("--measured", default=None, metavar="CSV",
                   help="measured profile: CSV of position, height (positive down)")
    g.add_argument("--measured-on", choices=["rail", "wheel"], default="rail")
    g.add_argument("--measured-method", choices=["linear", "pchip"], default="linear")
    g.add_argument("--measured-unit", choices=["m", "mm", "um"], default="m")
    g.add_argument("--measured-position", type=float, default=0.0,
                   help="travel of the profile's x = 0, m")
    g.add_argument("--defects", default=None, metavar="TOML",
                   help="defect file: a list of [[source]] tables (docs/defects.md)")


#: options that describe a source given by another option: (option, its
#: default, the attribute, the option they need)
DEPENDENT = (("--measured-on", "rail", "measured_on", "measured"),
             ("--measured-method", "linear", "measured_method", "measured"),
             ("--measured-unit", "m", "measured_unit", "measured"),
             ("--measured-position", 0.0, "measured_position", "measured"),
             ("--flat-shape", "sharp", "flat_shape", "flat_length"),
             ("--flat-rounded-length", None, "flat_rounded_length", "flat_length"),
             ("--flat-position", 0.0, "flat_position", "flat_length"))


def _check_dependent(args):
    """An option of a source without the source would be ignored: refused."""
    for option, default, attr, needs in DEPENDENT:
        if getattr(args, attr) != default and getattr(args, needs) is None:
            raise ValueError(f"{option} {getattr(args, attr)}: needs --{needs.replace('_', '-')} "
                             "(without it there is no such source and the option would be "
                             "ignored)")


def sources_from_args(args):
    """(the sum of the sources given, or None; the wheel radius, m)."""
    _check_dependent(args)
    parts, radius = [], args.wheel_radius
    if radius is not None and not radius > 0:  # before the sources use it
        raise ValueError(f"--wheel-radius {radius}: must be positive (m)")
    if args.defects:
        from_file, file_radius = load_defects(args.defects)
        if file_radius is not None:
            if radius is not None and radius != file_radius:
                raise ValueError(f"--wheel-radius {radius}: the defect file {args.defects} sets "
                                 f"wheel_radius = {file_radius}")
            radius = file_radius
        parts.append(from_file)
    if args.flat_length is not None:
        if args.flat_rounded_length is not None and args.flat_shape != "rounded":
            raise ValueError("--flat-rounded-length: needs --flat-shape rounded")
        parts.append(WheelFlat(args.flat_length, args.flat_shape, args.flat_rounded_length,
                               args.flat_position, radius=radius))
    rolled = not args.raw_rail
    for text in args.joint:
        a, length, pos = _numbers(text, ("ANGLE", "LENGTH", "POSITION"), "--joint")
        parts.append(DippedJoint(a, length, pos, rolled=rolled, radius=radius if rolled else None))
    for text in args.rail_step:
        h, pos = _numbers(text, ("HEIGHT", "POSITION"), "--rail-step")
        parts.append(RailStep(h, pos, rolled=rolled, radius=radius if rolled else None))
    for text in args.dip:
        d, length, pos = _numbers(text, ("DEPTH", "LENGTH", "POSITION"), "--dip")
        parts.append(LocalDip(d, length, pos, rolled=args.rolled_smooth,
                              radius=radius if args.rolled_smooth else None))
    if args.measured:
        parts.append(MeasuredProfile.from_csv(args.measured, on=args.measured_on,
                                              method=args.measured_method,
                                              unit=args.measured_unit,
                                              position=args.measured_position,
                                              rolled=args.rolled_smooth and args.measured_on == "rail",
                                              radius=radius))
    if not parts:
        return None, WHEEL_RADIUS if radius is None else radius
    return (parts[0] if len(parts) == 1 else sum(parts[1:], parts[0])), \
        WHEEL_RADIUS if radius is None else radius
