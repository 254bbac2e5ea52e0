"""Command-line options of the discrete defects (wheelrail run): a wheel
flat, a measured profile, a defect file (TOML), the wheel radius, and one
repeatable option per kind of the source table whose values are all
numbers (--joint ANGLE,LENGTH,POSITION, --rail-step, --dip, --corrugation,
--wheel-polygon, ...: built from wheelrail.sourcekinds).
sources_from_args builds one source (or None) from them."""
from ..defectfile import load_defects
from ..defects import CLASSES, WHEEL_RADIUS, MeasuredProfile, WheelFlat
from ..sourcekinds import KINDS

# option names that differ from the kind's (--step is the travel per step)
_OPTION = {"step": "rail-step"}


def _listed_kinds():
    """The kinds given as one option of numbers: no choices, no points."""
    return [k for k in KINDS if not k.needs_points and k.name != "flat"
            and all(p.role != "choice" for p in k.params)]


def _option(k):
    return _OPTION.get(k.name, k.name.replace("_", "-"))


def _dest(k):
    return "kind_" + k.name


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
    for k in _listed_kinds():
        units = ", ".join(f"{p.name} ({p.unit})" if p.unit != "-" else p.name for p in k.values)
        g.add_argument(f"--{_option(k)}", action="append", default=[], dest=_dest(k),
                       metavar=",".join(p.name.upper() for p in k.values),
                       help=f"{k.summary}: {units}; repeatable")
    rolled = ", ".join(_option(k) for k in _listed_kinds() if k.rolled == "rolled")
    smooth = ", ".join(_option(k) for k in _listed_kinds() if k.rolled == "raw")
    g.add_argument("--raw-rail", action="store_true",
                   help=f"{rolled} as the raw rail profile (default: the path of the "
                        "wheel centre rolling over them)")
    g.add_argument("--rolled-smooth", action="store_true",
                   help=f"{smooth} and the measured rail profile as the path of the wheel "
                        "centre rolling over them (default: the shapes themselves)")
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
    for k in _listed_kinds():
        names = tuple(p.name.upper() for p in k.values)
        for text in getattr(args, _dest(k)):
            values = _numbers(text, names, f"--{_option(k)}")
            if k.rolled in ("raw", "rolled"):
                # sharp profiles (rolled by default) by --raw-rail, smooth ones by --rolled-smooth
                rolled = not args.raw_rail if k.rolled == "rolled" else args.rolled_smooth
                parts.append(CLASSES[k.name](*values, rolled=rolled,
                                             radius=radius if rolled else None))
            else:
                parts.append(CLASSES[k.name](*values, radius=radius if k.has_radius else None))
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
