"""Rolling noise of wheel, rail and sleepers from the vertical model: the
linear wheel-rail interaction per one-third-octave band, the vibration of
the whole track from the exact periodic solution, radiation, sound power,
the pass-by level and the CNOSSOS-EU transfer functions.

    import wheelrail as wr
    res = wr.rolling_noise(wr.Track.paper("soft", dampers=True), speed=60.0)
    res.lw_total_a, res.to_csv("noise.csv")

Chain (docs/noise.md):
  1. roughness: rail (default the ISO 3095 limit) and wheel band levels,
     summed energetically, mapped to frequency at the speed, plus the contact
     filter (2D by default, contact_filter.py) -> effective level L_r (dB re
     1 um) and mean square r^2 per band;
  2. interaction: per frequency line and contact position xi in the bay,
     F / r = 1 / (alpha_w + alpha_c + alpha_r): alpha_r = G(xi, xi) from the
     periodic solver, alpha_c = 1 / k_H (the Hertz law linearised at the
     static load), alpha_w the wheel's radial receptance (rigid mass, or
     rigid mass plus modes);
  3. response: rail int v^2 dx = omega^2 int |G|^2 dx |F|^2 over the whole
     track and the half-sleepers' sum of v^2 (wr_track_energy, exact by
     Bloch waves); wheel v^2 = omega^2 |alpha_w|^2 |F|^2.  Band values are
     averages over lines spaced evenly in lg f within the band and over
     contact positions spread evenly over the bay;
  4. radiation: W = rho c sigma S v^2 with the rail's BEM efficiency and its
     vertical perimeter, the half-sleeper as a baffled piston, the wheel rim
     as an oscillating cylinder (radiation.py);
  5. per axle: two wheels on two rails (powers doubled); pass-by exposure of
     N axles at speed V at the microphone (7.5 m from the track centre,
     1.2 m above the rail head): incoherent point sources moving past, each
     radiating into a half space, E = rho c W / (2 d V) per source per rail
     (d the distance from that rail), L_eq over T_p = train length / V;
  6. CNOSSOS-EU: L_H,TR = L_W(rail + sleepers, per axle) - L_r and
     L_H,VEH = L_W(wheels, per axle) - L_r, the directive's definition
     (sound power per axle per unit effective roughness).
"""
from __future__ import annotations

import csv
import dataclasses
import json
import math

import numpy as np

from . import checks, contact_filter, radiation
from ._native import check_error, dptr, dptr_out, ffi, lib, new_error
from .contact import Wheel
from .roughness_spectra import RoughnessSpectrum, total
from .track import Track

__all__ = ["WheelModel", "NoiseSettings", "NoiseResult", "rolling_noise", "a_weighting",
           "band_centres", "track_energy", "reduction"]

P_REF = 2e-5       # Pa
W_REF = 1e-12      # W
V_REF = 1e-9       # m/s (EN ISO 1683 velocity reference)
F_REF = 1.0        # N


def band_centres(k_first=17, k_last=40):
    """Exact base-ten centres 10^(k/10) Hz (k = 17..40: 50 Hz .. 10 kHz)."""
    return 10.0 ** (np.arange(k_first, k_last + 1) / 10.0)


def a_weighting(f):
    """IEC 61672-1 A-weighting (dB) at frequencies f (Hz)."""
    f2 = np.asarray(f, float) ** 2
    ra = (12194.0 ** 2 * f2 ** 2) / ((f2 + 20.6 ** 2) * np.sqrt((f2 + 107.7 ** 2) *
                                                               (f2 + 737.9 ** 2)) * (f2 + 12194.0 ** 2))
    return 20 * np.log10(ra) + 2.0


@dataclasses.dataclass(frozen=True)
class WheelModel:
    """The wheel's radial receptance at the contact: a rigid mass (kg) plus
    modes (f_n Hz, modal mass kg, loss factor) each adding 1 / (m_n
    (omega_n^2 (1 + i eta_n) - omega^2)); radius and rim width (m) for its
    radiation."""

    mass: float = 800.0
    modes: tuple = ()
    radius: float = 0.46
    rim_width: float = 0.135

    def __post_init__(self):
        checks.number(self.mass, "wheel mass", positive=True, unit="kg")
        checks.number(self.radius, "wheel radius", positive=True, unit="m")
        checks.number(self.rim_width, "rim width", positive=True, unit="m")
        for i, m in enumerate(self.modes):
            if len(m) != 3:
                raise checks.invalid(f"modes[{i}] = {m!r}: expected (f_hz, modal_mass_kg, eta)")
            checks.number(m[0], f"modes[{i}] frequency", positive=True, unit="Hz")
            checks.number(m[1], f"modes[{i}] modal mass", positive=True, unit="kg")
            checks.number(m[2], f"modes[{i}] loss factor", nonnegative=True)

    @classmethod
    def from_wheel(cls, wheel: Wheel, modes=()) -> "WheelModel":
        return cls(mass=wheel.mass, modes=tuple(modes), radius=wheel.radius)

    def receptance(self, omega):
        """alpha_w (m/N) in the convention where a mass gives -1/(m omega^2)."""
        om = np.asarray(omega, float)
        a = -1.0 / (self.mass * om ** 2) + 0j
        for f, m, eta in self.modes:
            wn = 2 * np.pi * f
            a = a + 1.0 / (m * (wn * wn * (1 + 1j * eta) - om ** 2))
        return a


@dataclasses.dataclass(frozen=True)
class NoiseSettings:
    """Numerical and geometrical settings (defaults in brackets in docs/noise.md)."""

    k_first: int = 17               # 50 Hz
    k_last: int = 40                # 10 kHz
    lines: int = 4                  # frequency lines per band (even in lg f)
    positions: int = 4              # contact positions over the bay
    contact_filter: str = "2d"      # "2d", "1d" or "none"
    rail_radius: float = 0.3        # rail head transverse radius, m (Hertz patch)
    roughness_slope: float = 2.0    # 1D roughness spectrum ~ k^-slope (2D filter)
    sleeper_length: float = 1.25    # radiating half-sleeper, m
    sleeper_width: float = 0.25     # m
    ground_y: float | None = None   # rigid ground for the rail BEM (m), None: free field
    rail_panel: float | None = None  # BEM panel length (m); None: 4 mm or lambda/12
    distance: float = 7.5           # microphone from the track centre, m
    height: float = 1.2             # microphone above the rail head, m
    gauge: float = 1.5              # distance between the rails' centres, m
    axle_spacing: float = 6.6       # train length per axle (26.4 m coach / 4), m

    def __post_init__(self):
        if not (0 <= self.k_first <= self.k_last <= 43):
            raise checks.invalid(f"bands {self.k_first}..{self.k_last}: expected 0 <= first <= "
                                 "last <= 43")
        for name in ("lines", "positions"):
            v = getattr(self, name)
            if not isinstance(v, int) or isinstance(v, bool) or not 1 <= v <= 256:
                raise checks.invalid(f"{name} = {v!r}: expected an integer in 1..256")
        if self.contact_filter not in ("2d", "1d", "none"):
            raise checks.invalid(f"contact_filter = {self.contact_filter!r}: expected '2d', "
                                 "'1d' or 'none'")
        for name in ("rail_radius", "roughness_slope", "sleeper_length", "sleeper_width",
                     "distance", "height", "gauge", "axle_spacing"):
            checks.number(getattr(self, name), name, positive=True)
        if self.rail_panel is not None:
            checks.number(self.rail_panel, "rail_panel", positive=True, unit="m")
        if self.ground_y is not None and not checks.number(self.ground_y, "ground_y", unit="m") < 0:
            raise checks.invalid(f"ground_y = {self.ground_y} m: the ground must lie below the "
                                 "rail foot (y = 0)")


def track_energy(track: Track, freqs, positions, n_gauss=12):
    """wr_track_energy at frequencies (Hz) and contact positions (m):
    (point receptance (nf, nx) complex m/N, rail int |G|^2 dx (nf, nx) m^3/N^2,
    attachment sums (nf, nx, na, 3) m^2/N^2)."""
    om = np.ascontiguousarray(2 * np.pi * np.asarray(freqs, float))
    xi = np.ascontiguousarray(np.asarray(positions, float))
    na = len(track.attachments)
    point = np.zeros(2 * om.size * xi.size)
    rail = np.zeros(om.size * xi.size)
    att = np.zeros(3 * om.size * xi.size * max(na, 1))
    cfg = ffi.new("wr_energy_config *")
    lib.wr_energy_config_init(cfg)
    cfg.n_gauss = int(n_gauss)
    err = new_error()
    check_error(lib.wr_track_energy(track._handle, cfg, om.size, dptr(om), xi.size, dptr(xi),
                                    dptr_out(point), dptr_out(rail), dptr_out(att), err), err)
    g = (point[0::2] + 1j * point[1::2]).reshape(om.size, xi.size)
    return g, rail.reshape(om.size, xi.size), att[:3 * om.size * xi.size * na].reshape(
        om.size, xi.size, na, 3)


def _lines(fc, n):
    """n lines per band spaced evenly in lg f inside [fc 10^-0.05, fc 10^0.05)."""
    s = (np.arange(n) + 0.5) / n - 0.5
    return (fc[:, None] * 10.0 ** (0.1 * s[None, :])).ravel()


def _db(x, ref):
    return 10 * np.log10(np.maximum(np.asarray(x, float), 1e-300) / ref)


def _esum(levels, axis=-1):
    return 10 * np.log10(np.sum(10.0 ** (np.asarray(levels) / 10), axis=axis))


@dataclasses.dataclass
class NoiseResult:
    """Band spectra (arrays over ``freq``) and totals.  Levels in dB:
    roughness re 1 um, force re 1 N, velocity re 1e-9 m/s, power re 1 pW,
    pressure re 20 uPa; L_H in dB re 1 pW per 1 um (CNOSSOS-EU)."""

    freq: np.ndarray
    speed: float
    axles: int
    roughness_db: np.ndarray          # total (rail + wheel) before the contact filter
    filter_db: np.ndarray             # contact filter
    effective_db: np.ndarray          # L_r = roughness + filter
    force_db: np.ndarray
    rail_point_velocity_db: np.ndarray
    wheel_velocity_db: np.ndarray
    rail_integral: np.ndarray         # int <v^2> dx, m^3/s^2 (one rail, one wheel)
    sleeper_sum: np.ndarray           # sum over half-sleepers of <v^2>, m^2/s^2
    sigma_rail: np.ndarray
    sigma_sleeper: np.ndarray
    sigma_wheel: np.ndarray
    lw_rail: np.ndarray               # per axle (two rails), dB re 1 pW
    lw_sleeper: np.ndarray
    lw_wheel: np.ndarray
    lp_eq: np.ndarray                 # pass-by L_eq,Tp at the microphone, per band
    lh_track: np.ndarray              # CNOSSOS-EU L_H,TR,i
    lh_vehicle: np.ndarray            # L_H,VEH,i
    settings: NoiseSettings = dataclasses.field(default_factory=NoiseSettings)
    track_name: str = ""

    UNITS = {"freq": "Hz", "roughness_db": "dB re 1 um", "filter_db": "dB",
             "effective_db": "dB re 1 um", "force_db": "dB re 1 N",
             "rail_point_velocity_db": "dB re 1e-9 m/s", "wheel_velocity_db": "dB re 1e-9 m/s",
             "rail_integral": "m^3/s^2", "sleeper_sum": "m^2/s^2", "sigma_rail": "-",
             "sigma_sleeper": "-", "sigma_wheel": "-", "lw_rail": "dB re 1 pW",
             "lw_sleeper": "dB re 1 pW", "lw_wheel": "dB re 1 pW", "lp_eq": "dB re 20 uPa",
             "lh_track": "dB re 1 pW/um", "lh_vehicle": "dB re 1 pW/um"}
    COLUMNS = tuple(UNITS)

    @property
    def lw_total(self):
        return _esum(np.stack([self.lw_rail, self.lw_sleeper, self.lw_wheel]), axis=0)

    def a_total(self, levels):
        """A-weighted sum of a band spectrum (dB(A))."""
        return float(_esum(np.asarray(levels) + a_weighting(self.freq)))

    @property
    def lw_total_a(self) -> float:
        return self.a_total(self.lw_total)

    @property
    def lp_eq_a(self) -> float:
        return self.a_total(self.lp_eq)

    def totals(self) -> dict:
        """A-weighted totals, dB(A): power per axle by component and in all,
        and the pass-by L_Aeq,Tp."""
        return {"lw_rail_a": self.a_total(self.lw_rail), "lw_sleeper_a": self.a_total(self.lw_sleeper),
                "lw_wheel_a": self.a_total(self.lw_wheel), "lw_total_a": self.lw_total_a,
                "lp_eq_a": self.lp_eq_a}

    def write_csv(self, f):
        """One row per band into an open text file, units in the header."""
        w = csv.writer(f)
        w.writerow([f"{c} ({self.UNITS[c]})" for c in self.COLUMNS])
        for i in range(len(self.freq)):
            w.writerow([f"{float(getattr(self, c)[i]):.6g}" for c in self.COLUMNS])

    def to_csv(self, path):
        with open(path, "w", newline="", encoding="utf-8") as f:
            self.write_csv(f)

    def to_dict(self) -> dict:
        d = {c: [float(v) for v in getattr(self, c)] for c in self.COLUMNS}
        d.update(speed=self.speed, axles=self.axles, track=self.track_name, units=self.UNITS,
                 totals=self.totals())
        return d

    def to_json(self, path):
        with open(path, "w", encoding="utf-8") as f:
            json.dump(self.to_dict(), f, indent=1)


def _roughness(rough, wheel_rough, freq, speed, patch, s: NoiseSettings):
    rail = rough if rough is not None else RoughnessSpectrum.iso3095()
    lam = speed / freq
    lr = total(rail, wheel_rough, lam)
    if s.contact_filter == "none":
        filt = np.zeros_like(lr)
    else:
        b = patch.b if s.contact_filter == "2d" else None
        filt = contact_filter.band_filter(lam, patch.a, b, s.roughness_slope)
    return lr, filt


def _response(track, wm, k_h, freq, s: NoiseSettings):
    """Band averages per unit mean-square roughness: |F|^2, rail point and
    wheel v^2, rail int v^2 dx, half-sleepers' sum of v^2."""
    fl = _lines(freq, s.lines)
    xi = (np.arange(s.positions) + 0.5) / s.positions * track.bay
    g, rail, att = track_energy(track, fl, xi)
    om = 2 * np.pi * fl[:, None]
    aw = wm.receptance(om)
    t = 1.0 / np.abs(aw + 1.0 / k_h + g) ** 2
    sl = [i for i, a in enumerate(track.attachments) if a.kind == "sleeper"]
    sleeper = att[:, :, sl, 1].sum(axis=2) if sl else np.zeros_like(rail)
    out = {"force": t, "rail_point": om ** 2 * np.abs(g) ** 2 * t, "wheel": om ** 2 * np.abs(aw) ** 2 * t,
           "rail_integral": om ** 2 * rail * t, "sleeper": om ** 2 * sleeper * t}
    nb = len(freq)
    return {k: v.reshape(nb, s.lines * s.positions).mean(axis=1) for k, v in out.items()}


def rolling_noise(track: Track, wheel=None, roughness: RoughnessSpectrum | None = None,
                  speed: float = 60.0, *, wheel_roughness: RoughnessSpectrum | None = None,
                  axles: int = 4, settings: NoiseSettings | None = None) -> NoiseResult:
    """Rolling-noise band spectra of `track` under `wheel` (a wr.Wheel or a
    WheelModel; default the publication's wheel as a rigid mass) rolling at
    `speed` (m/s) on `roughness` (rail; default the ISO 3095 limit) plus
    `wheel_roughness` (default none), for a train of `axles` axles.  The
    contact stiffness and the Hertz patch take the load and Hertz constant
    of a wr.Wheel; a WheelModel uses the publication's (wr.Wheel())."""
    if not isinstance(track, Track):
        raise checks.invalid(f"track = {track!r}: expected a wheelrail.Track")
    s = settings or NoiseSettings()
    v = checks.number(speed, "speed", positive=True, unit="m/s")
    if not isinstance(axles, int) or isinstance(axles, bool) or axles < 1:
        raise checks.invalid(f"axles = {axles!r}: expected a positive integer")
    w0 = wheel if wheel is not None else Wheel()
    wm = w0 if isinstance(w0, WheelModel) else WheelModel.from_wheel(w0)
    hz = w0 if isinstance(w0, Wheel) else Wheel(mass=wm.mass, radius=wm.radius)
    k_h = 1.5 * hz.hertz ** (2 / 3) * hz.load ** (1 / 3)      # dP/d delta at the static load
    patch = contact_filter.hertz_patch(hz.load, wm.radius, s.rail_radius)
    freq = band_centres(s.k_first, s.k_last)
    lr, filt = _roughness(roughness, wheel_roughness, freq, v, patch, s)
    eff = lr + filt
    r2 = 1e-12 * 10.0 ** (eff / 10)
    resp = _response(track, wm, k_h, freq, s)
    rho_c = radiation.RHO_AIR * radiation.C_AIR
    sig_r = radiation.rail_efficiency(freq, ground_y=s.ground_y, panel_len=s.rail_panel)
    sig_s = radiation.piston_efficiency(freq, s.sleeper_length, s.sleeper_width)
    sig_w = radiation.wheel_efficiency(freq, wm.radius)
    pv = radiation.rail_49e1().vertical_perimeter
    w_rail = 2 * rho_c * sig_r * pv * resp["rail_integral"] * r2          # two rails per axle
    w_sleeper = 2 * rho_c * sig_s * s.sleeper_length * s.sleeper_width * resp["sleeper"] * r2
    w_wheel = 2 * rho_c * sig_w * math.pi * wm.radius * wm.rim_width * resp["wheel"] * r2
    d = [math.hypot(s.distance - s.gauge / 2, s.height), math.hypot(s.distance + s.gauge / 2, s.height)]
    w_axle = w_rail + w_sleeper + w_wheel
    exposure = axles * sum(rho_c * (w_axle / 2) / (2 * di * v) for di in d)   # Pa^2 s
    t_pass = axles * s.axle_spacing / v
    return NoiseResult(
        freq=freq, speed=v, axles=axles, roughness_db=lr, filter_db=filt, effective_db=eff,
        force_db=_db(resp["force"] * r2, F_REF ** 2),
        rail_point_velocity_db=_db(resp["rail_point"] * r2, V_REF ** 2),
        wheel_velocity_db=_db(resp["wheel"] * r2, V_REF ** 2),
        rail_integral=resp["rail_integral"] * r2, sleeper_sum=resp["sleeper"] * r2,
        sigma_rail=sig_r, sigma_sleeper=sig_s, sigma_wheel=sig_w,
        lw_rail=_db(w_rail, W_REF), lw_sleeper=_db(w_sleeper, W_REF), lw_wheel=_db(w_wheel, W_REF),
        lp_eq=_db(exposure / t_pass, P_REF ** 2),
        lh_track=_db(w_rail + w_sleeper, W_REF) - eff, lh_vehicle=_db(w_wheel, W_REF) - eff,
        settings=s, track_name=track.name or "")


def reduction(without: NoiseResult, with_: NoiseResult) -> dict:
    """What a change buys: per band (dB) and A-weighted (dB(A)) reductions
    of the rail's, the track's (rail + sleepers) and the total power."""
    def track_lw(r):
        return _esum(np.stack([r.lw_rail, r.lw_sleeper]), axis=0)
    out = {"rail": without.lw_rail - with_.lw_rail,
           "track": track_lw(without) - track_lw(with_),
           "total": without.lw_total - with_.lw_total}
    out["rail_a"] = without.a_total(without.lw_rail) - with_.a_total(with_.lw_rail)
    out["track_a"] = without.a_total(track_lw(without)) - with_.a_total(track_lw(with_))
    out["total_a"] = without.lw_total_a - with_.lw_total_a
    return out
