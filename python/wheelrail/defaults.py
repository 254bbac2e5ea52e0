"""The library's defaults, read from the C ``<struct>_init`` functions, so
that every default value is written once, in C (binding layer).

    defaults.config("wr_kernel_config")["speed"]   # 60.0 m/s (wr_kernel_config_init)

Python signatures and dataclass fields take their default values from here;
the publication's presets (``wr_track_config_paper``,
``wr_finite_config_periodic``) are called where they are used.
"""
from ._native import ffi, lib


def _as_python(value, ctype):
    """A cffi struct as a dict (nested structs as dicts); pointers and
    arrays are left out (a default configuration owns nothing)."""
    if ctype.kind == "struct":
        return {name: _as_python(getattr(value, name), field.type)
                for name, field in ctype.fields
                if field.type.kind in ("struct", "primitive")}
    return value


def config(struct: str) -> dict:
    """The C configuration ``struct`` (e.g. ``"wr_kernel_config"``) as its
    ``<struct>_init`` function fills it, as a new dict."""
    cfg = ffi.new(f"{struct} *")
    getattr(lib, f"{struct}_init")(cfg)
    return _as_python(cfg[0], ffi.typeof(cfg[0]))


#: wr_track_config_init: the Table 1 rail, bay 0.544 m.
TRACK = config("wr_track_config")
#: wr_kernel_config_init: speed, step, memory, grid (period 0 = automatic, f_max).
KERNEL = config("wr_kernel_config")
#: wr_grid_config_init: the Green's function grid (period, f_max, alpha).
GRID = config("wr_grid_config")
#: wr_contact_config_init: the publication's wheel (wheel_mass, hertz, load).
CONTACT = config("wr_contact_config")
#: wr_roughness_config_init: the publication's roughness PSD, range and seed.
ROUGHNESS = config("wr_roughness_config")
#: wr_roughness_sampler_config_init: the roughness sampling step (m) and block.
PROFILE = config("wr_roughness_sampler_config")
