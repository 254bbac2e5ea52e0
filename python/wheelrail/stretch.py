"""Moving wheels over a finite, non-periodic stretch in the time domain.

    import wheelrail as wr
    from wheelrail.stretch import Stretch
    track = wr.Track.paper(pad="soft", bay=0.6, damping="causal")
    layout = wr.FiniteTrack.from_periodic(track, 40, first_bay=-20)
    run = Stretch(layout, dt=0.002 / 40, speed=40, f_max=2000,
                  wheels=[{"x0": -10.0}])
    out = run.run(5000)                       # contact force, rail, wheel
    pads = run.supports()["pad_force"]        # N, per support, now

The layout is a ``FiniteTrack`` (the frequency-domain solver's description,
so a layout file drives both); periodic ends become absorbing buffers.
Timoshenko rail elements, the attachments with their causal laws (viscous,
prony; hysteretic springs with loss are refused: use the causal twin),
Newmark's average-acceleration rule with one KLU factorisation, rigid Hertz
wheels with loss of contact.  See docs/stretch.md and
libwr/include/wr_stretch.h.
"""
from __future__ import annotations

import numpy as np

from . import checks
from ._native import (NativeObject, as_double_array, check, check_error, dptr, dptr_out,
                      errmsg_of, ffi, lib, new_error)
from .finite import FiniteTrack
from .train import _vehicle_config
from .vehicle import Vehicle

QUANTITIES = {"pad_force": lib.WR_STRETCH_SPRING0_FORCE,
              "ballast_force": lib.WR_STRETCH_SPRING1_FORCE,
              "rail": lib.WR_STRETCH_RAIL,
              "sleeper": lib.WR_STRETCH_MASS1,
              "mass2": lib.WR_STRETCH_MASS2}
WHEEL_KEYS = ("x0", "mass", "load", "hertz")


class Stretch(NativeObject):
    """A time-domain run over ``layout`` (a FiniteTrack) at step ``dt`` (s).

    ``wheels``: up to 8 dicts with ``x0`` (m, required) and optional
    ``mass`` (kg), ``load`` (N), ``hertz`` (N/m^1.5), default the
    publication's wheel, all at ``speed`` (m/s).  ``f_max`` (Hz) is the
    frequency the run must resolve (elements and step are refused when they
    cannot); ``element``, ``buffer`` (m) and ``buffer_damping`` (1/s): None
    for automatic.  ``start``: "static" or "rest".  ``vehicle``: a
    wr.Vehicle above the wheels (one wheel dict per vehicle wheel, its x0;
    the vehicle's masses, Hertz constants and static loads replace the
    dicts'); None: independent rigid wheels.
    """

    def __init__(self, layout: FiniteTrack, dt: float, speed: float = 0.0,
                 f_max: float = 5000.0, wheels=(), element=None, buffer=None,
                 buffer_damping=None, start: str = "static", lumped: bool = False,
                 vehicle: Vehicle | None = None):
        layout = checks.instance(layout, FiniteTrack, "layout")
        cfg = ffi.new("wr_stretch_config *")
        lib.wr_stretch_config_init(cfg)
        lay, keep = layout._layout_config(gaps=True)
        cfg.layout = lay[0]
        cfg.dt = checks.number(dt, "dt", positive=True, unit="s")
        cfg.speed = checks.number(speed, "speed", unit="m/s")
        cfg.f_max = checks.number(f_max, "f_max", positive=True, unit="Hz")
        for name, value in (("element", element), ("buffer", buffer),
                            ("buffer_damping", buffer_damping)):
            if value is not None:
                setattr(cfg, name, checks.number(value, name, positive=True))
        if start not in ("static", "rest"):
            raise checks.invalid(f"start = {checks.shown(start)}: expected 'static' or 'rest'")
        cfg.start = lib.WR_START_STATIC if start == "static" else lib.WR_START_REST
        cfg.lumped = 1 if lumped else 0
        wheels = list(wheels)
        if len(wheels) > lib.WR_STRETCH_MAX_WHEELS:
            raise checks.invalid(f"wheels: {len(wheels)} given, at most "
                                 f"{lib.WR_STRETCH_MAX_WHEELS}")
        for i, w in enumerate(wheels):
            if not isinstance(w, dict) or "x0" not in w or set(w) - set(WHEEL_KEYS):
                raise checks.invalid(f"wheels[{i}] = {checks.shown(w)}: expected a dict with "
                                     f"x0 and optionally {', '.join(WHEEL_KEYS[1:])}")
            for key, value in w.items():
                setattr(cfg.wheel[i], key, checks.number(value, f"wheels[{i}].{key}"))
        cfg.n_wheels = len(wheels)
        self.n_wheels = len(wheels)
        model = _vehicle_model(vehicle, cfg, len(wheels)) if vehicle is not None else None
        err = new_error()
        handle = lib.wr_stretch_create(cfg, err)
        del keep
        if handle == ffi.NULL:
            if model is not None:
                lib.wr_vehicle_model_free(model)
            check_error(err.status or lib.WR_EINVAL, err)

        def destroy(h):  # the vehicle's content outlives the stretch
            lib.wr_stretch_destroy(h)
            if model is not None:
                lib.wr_vehicle_model_free(model)

        self._own(handle, destroy, "Stretch", exclusive=True,
                  errmsg=errmsg_of(lib.wr_stretch_errmsg))
        with self._native.use() as h:
            n = lib.wr_stretch_support_count(h)
            self.support_x = np.zeros(n)
            lib.wr_stretch_support_x(h, n, dptr_out(self.support_x))

    def _msg(self, h):
        return lambda: ffi.string(lib.wr_stretch_errmsg(h)).decode()

    def run(self, n: int, r=None) -> dict:
        """``n`` steps; ``r`` the roughness (m) at the wheels, shape (n,) or
        (n, n_wheels), None for a smooth rail.  Returns arrays of shape
        (n, n_wheels): ``force`` (N), ``rail`` and ``wheel`` (m), and the
        run's ``flags`` (WR_INFO_CONTACT_LOST if contact was lost)."""
        n = checks.integer(n, "n", minimum=1)
        nw = max(self.n_wheels, 1)
        rr = ffi.NULL
        if r is not None:
            ra = as_double_array(r, "r").reshape(n, self.n_wheels)
            rr = dptr(ra)
        out = {k: np.zeros((n, nw)) for k in ("force", "rail", "wheel")}
        with self._native.use() as h:
            flags = check(lib.wr_stretch_run(h, n, rr, dptr_out(out["force"]),
                                             dptr_out(out["rail"]), dptr_out(out["wheel"])),
                          self._msg(h))
        out["flags"] = flags
        return out

    def step(self, r=None, forces=()) -> np.ndarray:
        """One step; ``forces``: (x m, F N) pairs at fixed points.  Returns
        (n_wheels, 3): Q (N), rail under the wheel, wheel (m)."""
        xf = np.array([f[0] for f in forces], dtype=float)
        F = np.array([f[1] for f in forces], dtype=float)
        out = np.zeros(3 * max(self.n_wheels, 1))
        rr = ffi.NULL if r is None else dptr(as_double_array(np.atleast_1d(r), "r"))
        with self._native.use() as h:
            check(lib.wr_stretch_step(h, rr, len(xf), dptr(xf) if len(xf) else ffi.NULL,
                                      dptr(F) if len(F) else ffi.NULL, dptr_out(out)),
                  self._msg(h))
        return out.reshape(-1, 3)[:self.n_wheels]

    def supports(self) -> dict:
        """Per reported support now: pad_force, ballast_force (N, positive
        in compression), rail, sleeper, mass2 (m); and x (m)."""
        res = {"x": self.support_x.copy()}
        with self._native.use() as h:
            for name, q in QUANTITIES.items():
                a = np.zeros(len(self.support_x))
                check(lib.wr_stretch_support_values(h, q, len(a), dptr_out(a)), self._msg(h))
                res[name] = a
        return res

    def envelope(self) -> dict:
        """Per support, the largest and smallest of each quantity so far:
        {name: (max, min)}."""
        res = {}
        with self._native.use() as h:
            for name, q in QUANTITIES.items():
                hi, lo = np.zeros(len(self.support_x)), np.zeros(len(self.support_x))
                check(lib.wr_stretch_envelope(h, q, len(hi), dptr_out(hi), dptr_out(lo)),
                      self._msg(h))
                res[name] = (hi, lo)
        return res

    def rail(self, x) -> np.ndarray:
        """Rail displacement (m) now at the points x (m)."""
        xa = np.atleast_1d(as_double_array(x, "x"))
        w = np.zeros(len(xa))
        with self._native.use() as h:
            check(lib.wr_stretch_rail(h, len(xa), dptr(xa), dptr_out(w)), self._msg(h))
        return w

    def energy(self) -> dict:
        e = ffi.new("wr_stretch_energy *")
        with self._native.use() as h:
            lib.wr_stretch_get_energy(h, e)
        return {k: getattr(e, k) for k in ("kinetic", "strain", "wheel_kinetic", "hertz", "work")}

    def info(self) -> dict:
        i = ffi.new("wr_stretch_info *")
        with self._native.use() as h:
            lib.wr_stretch_get_info(h, i)
        return {k: getattr(i, k) for k in ("n_dof", "n_nodes", "n_elements", "steps",
                                           "lost_steps", "element", "x_min", "x_max",
                                           "wavelength", "period_error", "n_branches")}


def _vehicle_model(vehicle, cfg, n_wheels):
    """The linear (or bump-stop) vehicle model at the stretch's dt, set into
    cfg (the caller frees it with wr_vehicle_model_free)."""
    checks.instance(vehicle, Vehicle, "vehicle")
    if vehicle.n_wheels != n_wheels:
        raise checks.invalid(f"vehicle: {vehicle.n_wheels} wheels, {n_wheels} wheel positions "
                             "given")
    vcfg, keep = _vehicle_config(vehicle)
    model = ffi.new("wr_vehicle_model *")
    err = new_error()
    if vehicle.bump_stops:
        stops = ffi.new("wr_bump_stop[]", len(vehicle.bump_stops))
        for i, b in enumerate(vehicle.bump_stops):
            stops[i].dof_a, stops[i].dof_b, stops[i].gap, stops[i].stiffness = b
        st = lib.wr_vehicle_bumpstop_model(vcfg, len(stops), stops, cfg.dt, model, err)
    else:
        st = lib.wr_vehicle_linear_model(vcfg, cfg.dt, model, err)
    if st:
        check_error(st, err)
    for i, d in enumerate(vehicle.wheel_dofs):
        cfg.wheel[i].mass = float(vehicle.mass[d, d])
        cfg.wheel[i].hertz = float(vehicle.hertz[i])
        cfg.wheel[i].load = 0.0  # the vehicle's statics give it
    cfg.vehicle = model
    del keep
    return model
