"""Track model and the exact receptance of the infinite periodic track."""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import defaults, errors
from .checks import invalid as _invalid
from .provided import provided
from .laws import CAUSAL_BAND, Law, law_from_c, read_table
from ._native import (ffi, lib, as_double_array, check, check_error, dptr, dptr_out, new_error,
                      receptance_pairs)

TWO_PI = 2.0 * math.pi


@dataclasses.dataclass(frozen=True)
class Rail:
    """Timoshenko rail (SI units).  ``Rail.paper()`` gives Table 1 (the
    defaults, from wr_track_config_init)."""

    E: float = defaults.TRACK["rail"]["E"]
    G: float = defaults.TRACK["rail"]["G"]
    rho: float = defaults.TRACK["rail"]["rho"]
    area: float = defaults.TRACK["rail"]["area"]
    second_moment: float = defaults.TRACK["rail"]["second_moment"]
    kappa: float = defaults.TRACK["rail"]["kappa"]
    eta: float = defaults.TRACK["rail"]["eta"]
    #: law of E and G (E is then the static modulus; G follows E), see wr.h
    law: Law = Law()

    @classmethod
    def paper(cls) -> "Rail":
        return cls()

    def fill(self, c):
        """Fill the C wr_rail c."""
        for name in RAIL_SCALARS:
            setattr(c, name, float(getattr(self, name)))
        self.law.fill(c.law)

    @classmethod
    def from_c(cls, c) -> "Rail":
        return cls(**{n: getattr(c, n) for n in RAIL_SCALARS}, law=law_from_c(c.law))

    @property
    def mass_per_length(self) -> float:
        return self.rho * self.area


#: the rail's numbers (every field but its law)
RAIL_SCALARS = tuple(f.name for f in dataclasses.fields(Rail) if f.name != "law")


def _text(ptr) -> str:
    return ffi.string(ptr).decode()


# The C attachment table (libwr/src/track/attachment.c), read once.  KINDS: name
# -> C kind; KIND_FIELDS: name -> scalar parameter names (C order);
# KIND_UNITS: name -> {parameter or column: unit}; KIND_COLUMNS: name ->
# table columns (empty for kinds without a table); KIND_SPRINGS: name ->
# the C names of its springs ("_pad", "1", "": the suffix of the spring's
# keys; Python names, spring_names, drop the leading "_").
KINDS, KIND_FIELDS, KIND_UNITS, KIND_COLUMNS = read_table("wr_attachment")
KIND_SPRINGS = {name: tuple(_text(lib.wr_attachment_spring_name(k, s))
                            for s in range(lib.wr_attachment_spring_count(k)))
                for name, k in KINDS.items()}
KIND_NAMES = {v: k for k, v in KINDS.items()}


def spring_names(kind) -> tuple:
    """The springs of a kind as Python names: ("pad", "ballast"), ("1", "2"), ("",)."""
    return tuple(s.lstrip("_") for s in KIND_SPRINGS[kind])


def _spring_index(kind, spring) -> int:
    names = spring_names(kind)
    key = str(spring).lstrip("_")
    if key not in names:
        raise _invalid(f"{kind} attachment: spring {spring!r}: expected one of "
                       f"{', '.join(repr(n) for n in names) or '(none: it has no spring)'}")
    return names.index(key)


def _real(what, value) -> float:
    """A real number (Python or numpy; not a bool, not a string) as float;
    range and finiteness are checked by the C library, which names the
    parameter again."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                     np.floating)):
        raise _invalid(f"{what} = {value!r}: expected a number")
    try:
        return float(value)
    except OverflowError:
        raise _invalid(f"{what} = {value!r}: too large") from None


def _table_rows(kind, table):
    """A table given as rows (freq, k_real, k_imag) -> tuple of float rows."""
    try:
        rows = tuple(tuple(_real(f"{kind} table", v) for v in row) for row in table)
    except TypeError:
        raise _invalid(f"{kind} attachment: table = {table!r}: expected rows of "
                       f"({', '.join(KIND_COLUMNS[kind])})") from None
    if any(len(r) != len(KIND_COLUMNS[kind]) for r in rows):
        raise _invalid(f"{kind} attachment: every table row must have "
                       f"{len(KIND_COLUMNS[kind])} values ({', '.join(KIND_COLUMNS[kind])})")
    return rows


@dataclasses.dataclass(frozen=True)
class Attachment:
    """A point attachment on the rail (see wr.h for the meaning per kind).
    ``table`` holds the rows (freq Hz, k_real N/m, k_imag N/m) of a kind
    with a table (``measured``), else None."""

    kind: str
    x: float
    params: tuple  # ((name, value), ...) in the kind's vocabulary
    table: tuple | None = None
    # ((spring, Law), ...) for the springs not under the hysteretic law, in
    # the kind's spring order (spring names: spring_names(kind))
    laws: tuple = ()

    def __post_init__(self):
        if not isinstance(self.kind, str) or self.kind not in KIND_FIELDS:
            raise _invalid(f"attachment kind {self.kind!r}: expected one of "
                           f"{', '.join(KIND_FIELDS)}")
        names = {n for n, _ in self.params}
        want = set(KIND_FIELDS[self.kind])
        if names != want:
            raise _invalid(f"{self.kind} attachment: parameters {sorted(names)} should be "
                           f"{sorted(want)}")
        for spring, law in self.laws:
            _spring_index(self.kind, spring)
            if not isinstance(law, Law):
                raise _invalid(f"{self.kind} attachment: law of spring {spring!r} = {law!r}: "
                               "expected a wheelrail.Law")
        if bool(KIND_COLUMNS[self.kind]) != (self.table is not None):
            raise _invalid(f"{self.kind} attachment: " + (
                "needs a table of rows (" + ", ".join(KIND_COLUMNS[self.kind]) + ")"
                if KIND_COLUMNS[self.kind] else "takes no table"))

    @classmethod
    def make(cls, kind: str, x: float, table=None, laws=None, **params) -> "Attachment":
        """``laws``: {spring: Law} (spring names: spring_names(kind)); springs
        not named keep the hysteretic law."""
        rows = None if table is None else \
            (_table_rows(kind, table) if KIND_COLUMNS.get(kind) else tuple(table))
        values = tuple(sorted((k, _real(f"{kind} attachment: {k}", v)) for k, v in params.items()))
        att = cls(kind, _real(f"{kind} attachment: x", x), values, rows)
        for spring, law in (laws or {}).items():
            att = att.with_law(spring, law)
        return att

    def law(self, spring="") -> Law:
        """The law of one spring (Law() when hysteretic)."""
        key = spring_names(self.kind)[_spring_index(self.kind, spring)]
        return dict(self.laws).get(key, Law())

    def with_law(self, spring, law: Law, **params) -> "Attachment":
        """A copy with spring's law replaced (and any parameters given, e.g.
        the static stiffness k_pad that a constant-loss law comes with)."""
        if not isinstance(law, Law):
            raise _invalid(f"{self.kind} attachment: law = {law!r}: expected a wheelrail.Law")
        names = spring_names(self.kind)
        key = names[_spring_index(self.kind, spring)]
        laws = dict(self.laws)
        laws.pop(key, None)
        if not law.is_hysteretic:
            laws[key] = law
        values = dict(self.params)
        for k, v in params.items():
            if k not in values:
                raise _invalid(f"{self.kind} attachment: no parameter {k!r}")
            values[k] = _real(f"{self.kind} attachment: {k}", v)
        return dataclasses.replace(self, params=tuple(sorted(values.items())),
                                   laws=tuple((n, laws[n]) for n in names if n in laws))

    @classmethod
    def sleeper(cls, x, k_pad, eta_pad, m_sleeper, k_ballast, eta_ballast):
        return cls.make("sleeper", x, k_pad=k_pad, eta_pad=eta_pad, m_sleeper=m_sleeper,
                        k_ballast=k_ballast, eta_ballast=eta_ballast)

    @classmethod
    def damper(cls, x, k1, eta1, m1, k2, eta2, m2):
        return cls.make("damper", x, k1=k1, eta1=eta1, m1=m1, k2=k2, eta2=eta2, m2=m2)

    @classmethod
    def spring(cls, x, k, eta):
        return cls.make("spring", x, k=k, eta=eta)

    @classmethod
    def oscillator(cls, x, k, eta, m):
        return cls.make("oscillator", x, k=k, eta=eta, m=m)

    @classmethod
    def measured(cls, x, freq_hz, stiffness):
        """K(f) from a measured table: ``freq_hz`` (Hz, >= 0, increasing) and
        the complex dynamic ``stiffness`` (N/m) there; interpolated linearly,
        held beyond the ends, K(-f) = conj K(f) (see wr.h)."""
        f = np.atleast_1d(as_double_array(freq_hz, "freq_hz")).ravel()
        k = np.atleast_1d(np.asarray(stiffness, dtype=np.complex128)).ravel()
        if f.size != k.size:
            raise _invalid(f"measured attachment: {f.size} frequencies but {k.size} "
                           "stiffness values")
        return cls.make("measured", x, table=[(fi, ki.real, ki.imag) for fi, ki in zip(f, k)])

    def get(self, name):
        return dict(self.params)[name]

    def with_x(self, x) -> "Attachment":
        return dataclasses.replace(self, x=_real(f"{self.kind} attachment: x", x))

    def _fill(self, c):
        """Fill the C attachment c; returns what must stay alive while c is
        used (the table's buffer) or None."""
        c.kind = KINDS[self.kind]
        c.x = self.x
        values = dict(self.params)
        for i, name in enumerate(KIND_FIELDS[self.kind]):
            c.param[i] = values[name]
        for spring, law in self.laws:
            law.fill(c.law[_spring_index(self.kind, spring)])
        if self.table is None:
            return None
        buf = ffi.new("double[]", [v for row in self.table for v in row] or [0.0])
        c.points = buf
        c.n_points = len(self.table)
        return buf


def _track_config(rail, bay, attachments):
    """(wr_track_config *, keep-alive) over caller-owned arrays (capacity 0:
    nothing for wr_track_config_free to release; wr_track_create copies)."""
    cfg = ffi.new("wr_track_config *")
    lib.wr_track_config_init(cfg)
    rail.fill(cfg.rail)
    cfg.bay = bay
    arr = ffi.new("wr_attachment[]", max(len(attachments), 1))
    keep = [arr]
    for i, a in enumerate(attachments):
        keep.append(a._fill(arr[i]))
    cfg.n_attachments = len(attachments)
    cfg.attachments = arr
    return cfg, keep


PAPER_PADS = {"stiff": lib.WR_PAD_STIFF, "soft": lib.WR_PAD_SOFT}
#: Track.paper's damping: the publication's law, or the causal twin of it
DAMPINGS = ("hysteretic", "causal")


class Track:
    """An infinite periodic track: a rail and one cell of length ``bay`` (m)
    holding point attachments, repeated forever.

    ``Track.paper(pad="stiff", bay=0.544, dampers=False)`` gives the
    publication's cases; ``Track.from_toml(path)`` reads a track file.
    The file, finite-stretch and decay-rate methods (``from_toml``,
    ``to_toml``, ``finite``, ``decay_rate``, ``propagation``,
    ``critical_speed``) are computed in higher layers (wheelrail.provided).
    The track is immutable; its methods may be called from several threads.
    """

    def __init__(self, rail: Rail, bay: float, attachments=(), name: str | None = None):
        if not isinstance(rail, Rail):
            raise _invalid(f"rail = {rail!r}: expected a wheelrail.Rail")
        self.rail = rail
        self.bay = _real("bay", bay)
        atts = tuple(attachments)
        for i, a in enumerate(atts):
            if not isinstance(a, Attachment):
                raise _invalid(f"attachments[{i}] = {a!r}: expected a wheelrail.Attachment")
        self.attachments = tuple(sorted(atts, key=lambda a: a.x))
        self.name = name or "custom track"
        cfg, _keep = self._config()
        err = new_error()
        handle = lib.wr_track_create(cfg, err)
        if handle == ffi.NULL:
            check_error(err.status or lib.WR_EINVAL, err)
        self._handle = ffi.gc(handle, lib.wr_track_destroy)

    def _config(self):
        """(wr_track_config *, keep-alive): see _track_config."""
        return _track_config(self.rail, self.bay, self.attachments)

    # ----------------------------------------------------------- presets
    @classmethod
    def paper(cls, pad: str = "stiff", bay: float = defaults.TRACK["bay"],
              dampers: bool = False, damping: str = "hysteretic") -> "Track":
        """One of the publication's 8 tracks (Table 1): wr_track_config_paper.
        ``damping="causal"`` gives its causal twin (``causal_twin()``)."""
        if pad not in PAPER_PADS:
            raise errors.WrValueError(f"pad = {pad!r}: expected 'stiff' or 'soft'", lib.WR_EINVAL)
        if damping not in DAMPINGS:
            raise _invalid(f"damping = {damping!r}: expected one of {', '.join(DAMPINGS)}")
        bay = _real("bay", bay)
        cfg = ffi.new("wr_track_config *")
        lib.wr_track_config_init(cfg)
        if lib.wr_track_config_paper(cfg, PAPER_PADS[pad], bay, 1 if dampers else 0) < 0:
            raise _invalid(f"bay = {bay}: must be positive and finite")
        name = f"{pad} pad, bay {bay:g} m, {'with' if dampers else 'without'} dampers"
        try:
            track = track_from_config(cfg, name=name)
        finally:
            lib.wr_track_config_free(cfg)
        return track.causal_twin() if damping == "causal" else track

    def causal_twin(self, band=CAUSAL_BAND, f_ref=None) -> "Track":
        """This track with every hysteretic spring and the rail's hysteretic
        loss replaced by its constant-loss causal twin (Law.constant_loss
        over ``band`` Hz, matched at ``f_ref``, default the band's geometric
        centre): wr_track_config_make_causal."""
        cfg, _keep = self._config()
        err = new_error()
        lo, hi = (_real("band", b) for b in band)
        ref = 0.0 if f_ref is None else _real("f_ref", f_ref)
        check_error(lib.wr_track_config_make_causal(cfg, lo, hi, ref, err), err)
        try:
            return track_from_config(cfg, name=f"{self.name}, causal")
        finally:
            lib.wr_track_config_free(cfg)

    @property
    def is_causal(self) -> bool:
        """True when no spring and not the rail follows the hysteretic law
        (measured tables are taken as they are)."""
        if self.rail.law.is_hysteretic:
            return False
        return all(len(a.laws) == len(spring_names(a.kind)) for a in self.attachments)

    @property
    def has_dampers(self) -> bool:
        return any(a.kind == "damper" for a in self.attachments)

    def __repr__(self):
        return f"Track({self.name!r}, bay={self.bay}, {len(self.attachments)} attachments)"

    # ----------------------------------------------------------- solver
    def _solver(self):
        err = new_error()
        p = lib.wr_periodic_create(self._handle, err)
        if p == ffi.NULL:
            check_error(err.status or lib.WR_ENOMEM, err)
        return ffi.gc(p, lib.wr_periodic_destroy)

    def receptance(self, x, xi, f_hz, rotation: bool = False):
        """Receptance G(x, xi, f) of the infinite track, complex128 in m/N.

        x, xi (m) and f_hz (Hz, any sign; 0 is the static case) broadcast
        against each other.  With rotation=True also returns the rotation
        response (rad/N) as a second array.
        """
        p = self._solver()
        msg = lambda: ffi.string(lib.wr_periodic_errmsg(p)).decode()
        omega = ffi.new("double[1]")

        def solve(n_omega, omegas, xs, xis, o, r):
            check(lib.wr_periodic_receptance(p, n_omega, omegas, xs.size, dptr(xs), dptr(xis),
                                             dptr_out(o), dptr_out(r) if r is not None else ffi.NULL),
                  msg)

        def call(w, xs, xis, o, r):  # one frequency: the many single calls of a peak search
            omega[0] = w
            solve(1, omega, xs, xis, o, r)

        def call_grid(ws, xs, xis, o, r):
            ws = np.ascontiguousarray(ws, dtype=np.float64)
            solve(ws.size, dptr(ws), xs, xis, o, r)

        return receptance_pairs(x, xi, f_hz, rotation, call, call_grid)

    def row_receptance(self, x, xi, f_hz, n_cells: int = 200):
        """Reference receptance by superposition of the free-rail Green's
        function over a finite row of 2*n_cells+1 cells (dense solve; slow,
        truncated, independent of the exact solver).  x: array (m); xi and
        f_hz scalars.  Not accurate below ~1 Hz."""
        xs = np.ascontiguousarray(np.atleast_1d(as_double_array(x, "x")).ravel())
        out = np.empty(xs.size, dtype=np.complex128)
        err = new_error()
        check_error(lib.wr_row_receptance(self._handle, int(n_cells), TWO_PI * float(f_hz), float(xi),
                                          xs.size, dptr(xs), dptr_out(out), err), err)
        return out

    def bloch(self, f_hz):
        """Bloch eigenvalues per frequency: array (n, 4); columns 0-1 are the
        right-decaying waves (|lambda| < 1), 2-3 their reciprocals.  For very
        long cells an evanescent lambda underflows to 0 (its reciprocal to
        inf): use bloch_log there."""
        return self._bloch(f_hz, lib.wr_periodic_bloch)

    def bloch_log(self, f_hz):
        """log(lambda) of the same waves, array (n, 4): real part the decay in
        nepers per cell (< 0 for columns 0-1), imaginary part the phase per
        cell; exact where lambda itself under- or overflows (long cells)."""
        return self._bloch(f_hz, lib.wr_periodic_bloch_log)

    def _bloch(self, f_hz, get):
        f = np.atleast_1d(as_double_array(f_hz, "f_hz"))
        out = np.empty((f.size, 4), dtype=np.complex128)
        p = self._solver()
        msg = lambda: ffi.string(lib.wr_periodic_errmsg(p)).decode()
        buf = ffi.new("double[8]")
        for i, fi in enumerate(f.ravel()):
            check(lib.wr_periodic_set_omega(p, TWO_PI * fi), msg)
            check(get(p, buf), msg)
            out[i] = [complex(buf[2 * j], buf[2 * j + 1]) for j in range(4)]
        return out

    def attachment_stiffness(self, index: int, f_hz):
        """Dynamic stiffness K(f) (N/m) of attachment `index` (sorted by x)."""
        f = np.atleast_1d(as_double_array(f_hz, "f_hz"))
        if not 0 <= index < len(self.attachments):
            raise errors.WrValueError(f"index = {index}: track has {len(self.attachments)} "
                                      "attachments", lib.WR_EINVAL)
        out = np.empty(f.size, dtype=np.complex128)
        buf = ffi.new("double[2]")
        for i, fi in enumerate(f):
            check(lib.wr_track_attachment_stiffness(self._handle, index, TWO_PI * fi, buf))
            out[i] = complex(buf[0], buf[1])
        return out

    # ----------------------------------------------------------- files and analyses
    # computed in higher layers (files, solvers): the bodies are looked up
    # in wheelrail.provided, where those modules offer them
    @classmethod
    def from_toml(cls, path) -> "Track":
        """Read a track file (wheelrail.trackfile.load_track: the C reader)."""
        return provided("load_track")(path)

    def to_toml(self) -> str:
        """The track as TOML text that ``Track.from_toml`` reads back to an
        equal track (wheelrail.trackfile.dump_track)."""
        return provided("dump_track")(self)

    def finite(self, n_bays, modify=None):
        """A finite stretch of ``n_bays`` cells of this track (x from 0 to
        n_bays * bay) closed at both ends by this track's exact semi-infinite
        continuation; ``modify={index: {param: value} | None}`` changes or
        removes attachments (index in x order over the stretch).  Returns a
        ``wheelrail.FiniteTrack`` (see ``FiniteTrack.from_periodic``)."""
        return provided("finite_from_periodic")(self, n_bays, modify=modify)

    def decay_rate(self, bands=None, position=None, lines_per_band: int = 64,
                   quantity: str = "accelerance"):
        """EN 15461 track decay rate per one-third-octave band (default
        100..5000 Hz): a ``wheelrail.decay.DecayRate`` with ``.band_hz``
        (nominal centres), ``.decay_rate_db_per_m`` and the validity flags.
        See ``wheelrail.decay.decay_rate``."""
        return provided("decay_rate")(self, bands=bands, position=position,
                                      lines_per_band=lines_per_band, quantity=quantity)

    def propagation(self, f_hz):
        """Decay per metre (dB/m) of the two Bloch wave types and the
        pass/stop bands at ``f_hz``: a ``wheelrail.decay.Propagation``."""
        return provided("propagation")(self, f_hz)

    def critical_speed(self) -> float:
        """The critical speed (m/s): the lowest phase velocity of the
        loss-free track's propagating Bloch waves (wheelrail.critical)."""
        return provided("critical_speed")(self)[0]


def track_from_config(cfg, name=None) -> Track:
    """The Track of a C ``wr_track_config *`` (from a preset or the file
    reader); the configuration is copied, not kept."""
    rail = Rail.from_c(cfg.rail)
    atts = [attachment_from_config(cfg.attachments[i]) for i in range(cfg.n_attachments)]
    return Track(rail, cfg.bay, atts, name=name)


def attachment_from_config(c) -> Attachment:
    """The Attachment of a C ``wr_attachment`` (copied, table included)."""
    kind = KIND_NAMES[c.kind]
    params = {n: c.param[j] for j, n in enumerate(KIND_FIELDS[kind])}
    width = len(KIND_COLUMNS[kind])
    table = [tuple(c.points[r * width + j] for j in range(width))
             for r in range(c.n_points)] if width else None
    laws = {n: law_from_c(c.law[s]) for s, n in enumerate(spring_names(kind))}
    return Attachment.make(kind, c.x, table=table, laws=laws, **params)


def free_receptance(rail: Rail, dx, f_hz, kf: float = 0.0, etaf: float = 0.0):
    """Closed-form receptance of the infinite free rail (optionally on a
    Winkler foundation kf, N/m^2) at distances dx (m) from the force."""
    d = np.ascontiguousarray(np.atleast_1d(as_double_array(dx, "dx")).ravel())
    out = np.empty(d.size, dtype=np.complex128)
    r = ffi.new("wr_rail *")
    rail.fill(r)
    err = new_error()
    check_error(lib.wr_rail_free_receptance(r, kf, etaf, TWO_PI * float(f_hz), d.size, dptr(d),
                                            dptr_out(out), ffi.NULL, err), err)
    return out
