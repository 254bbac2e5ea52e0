"""Finite, arbitrary (non-periodic) stretches of track: hanging sleepers,
missing dampers, uneven spacing, transitions between two tracks.

    import wheelrail as wr
    track = wr.Track.paper(pad="stiff", bay=0.544, dampers=True)
    hanging = track.finite(n_bays=20, modify={20: {"k_pad": 1e3}})  # sleeper of bay 10
    G = hanging.receptance(x=10 * 0.544, xi=10 * 0.544, f_hz=[100, 1000])

The rail between attachments is modelled with exact dynamic-stiffness
Timoshenko elements (no discretisation error) and each end is closed either
by the exact dynamic stiffness of a semi-infinite periodic track (a
``Track``: no truncation, no reflection; a periodic layout then reproduces
``Track.receptance`` everywhere on the stretch) or by a free, pinned or
clamped rail end.  The sparse system is solved with KLU (SuiteSparse), one
factorisation per frequency; see libwr/include/wr_finite.h.

Layout files (TOML) are read by ``FiniteTrack.from_toml``; the format is
documented in wheelrail/finitefile.py and docs/finite_layout.md.
"""
from __future__ import annotations

import math

import numpy as np

from . import checks
from ._native import (NativeObject, ffi, lib, as_double_array, check_error, dptr, dptr_out,
                      errmsg_of, new_error, receptance_pairs)
from .memory import require
from .provided import provided
from .laws import CAUSAL_BAND
from .track import KIND_FIELDS, Attachment, Rail, Track, attachment_from_config

TWO_PI = 2.0 * math.pi

END_KINDS = {"free": lib.WR_END_FREE, "pinned": lib.WR_END_PINNED, "clamped": lib.WR_END_CLAMPED}

#: Memory per attachment of a finite track (its Python Attachment, the C
#: copy, one mesh node with its sparse rows and KLU factors): measured
#: 1950-2010 bytes per bay of two attachments.
BYTES_PER_ATTACHMENT = 1000


def _end_name(end):
    return "periodic" if isinstance(end, Track) else end


def _check_end(which, end):
    if isinstance(end, Track):
        return end
    if isinstance(end, str) and end in END_KINDS:
        return end
    raise checks.invalid(f"{which} = {checks.shown(end)}: expected a Track (semi-infinite "
                         f"periodic continuation) or one of {', '.join(END_KINDS)}")


def _modified(att: Attachment, index, change) -> Attachment | None:
    """Apply one entry of a `modify` mapping to an attachment."""
    if change is None:
        return None
    if isinstance(change, Attachment):
        return change
    if not isinstance(change, dict):
        raise checks.invalid(f"modify[{index}] = {checks.shown(change)}: expected a dict of "
                             "parameters, an Attachment or None")
    allowed = set(KIND_FIELDS[att.kind]) | {"x"}
    unknown = set(change) - allowed
    if unknown:
        raise checks.invalid(f"modify[{index}]: unknown parameter(s) "
                             f"{', '.join(sorted(map(str, unknown)))} for a {att.kind} "
                             f"(expected some of {', '.join(sorted(allowed))})")
    params = dict(att.params)
    for k, v in change.items():
        v = checks.number(v, f"modify[{index}].{k}")
        if k != "x":
            params[k] = v
    x = checks.number(change.get("x", att.x), f"modify[{index}].x")
    # the springs keep their laws (a causal track's sleeper stays causal)
    return Attachment.make(att.kind, x, table=att.table, laws=dict(att.laws), **params)


def fill_periodic(track: Track, n_bays, first_bay=0, modify=None):
    """The attachments of cells first_bay .. first_bay + n_bays - 1 of a
    periodic track (absolute x, x order), with ``modify`` applied (see
    ``FiniteTrack.from_periodic``)."""
    checks.instance(track, Track, "track")
    n_bays = checks.integer(n_bays, "n_bays", minimum=1, maximum=2**31 - 1)
    # wr_finite_config_periodic counts cells in a C int
    first_bay = checks.integer(first_bay, "first_bay", minimum=-2**31, maximum=2**31 - 1)
    if first_bay + n_bays > 2**31 - 1:
        raise checks.invalid(f"first_bay + n_bays = {first_bay + n_bays}: must be < 2**31")
    n = n_bays * len(track.attachments)
    require(BYTES_PER_ATTACHMENT * n_bays * max(1, len(track.attachments)),
            f"a finite track of n_bays = {checks.shown(n_bays)} bays")
    cfg = ffi.new("wr_finite_config *")
    lib.wr_finite_config_init(cfg)
    tcfg, _keep = track._config()
    buf = ffi.new("wr_attachment[]", max(n, 1))
    err = new_error()
    check_error(lib.wr_finite_config_periodic(cfg, tcfg, first_bay, n_bays, buf, n, err), err)
    atts = [attachment_from_config(buf[i]) for i in range(n)]
    if modify is not None and not isinstance(modify, dict):
        raise checks.invalid(f"modify = {checks.shown(modify)}: expected a dict "
                             "{index: changes} or None")
    if modify:
        for index in modify:
            if isinstance(index, bool) or not isinstance(index, (int, np.integer)) \
                    or not 0 <= index < len(atts):
                raise checks.invalid(f"modify index {checks.shown(index)}: expected an integer in "
                                     f"[0, {len(atts)}) (the stretch has {len(atts)} "
                                     "attachments)")
        atts = [a if i not in modify else _modified(a, i, modify[i])
                for i, a in enumerate(atts)]
        atts = [a for a in atts if a is not None]
    return atts


def random_spacing(x_start: float, x_end: float, spacing: float, std: float,
                   seed: int) -> np.ndarray:
    """Sleeper positions (m) from x_start with gaps spacing + std z, z
    standard normal truncated at 3 (libwr's generator from `seed`:
    wr_finite_random_spacing, deterministic), none beyond x_end -
    (spacing - 3 std)."""
    x0 = checks.number(x_start, "x_start", unit="m")
    x1 = checks.number(x_end, "x_end", unit="m")
    sp = checks.number(spacing, "spacing", positive=True, unit="m")
    sd = checks.number(std, "spacing_std", nonnegative=True, unit="m")
    seed = checks.integer(seed, "seed", minimum=0, maximum=2**64 - 1)
    n = ffi.new("size_t *")
    err = new_error()
    st = lib.wr_finite_random_spacing(x0, x1, sp, sd, seed, 0, ffi.NULL, n, err)
    if n[0] == 0:  # refused (the message names the values), or an empty region
        check_error(st, err)
    out = np.empty(n[0])
    check_error(lib.wr_finite_random_spacing(x0, x1, sp, sd, seed, out.size, dptr_out(out), n,
                                             err), err)
    return out


def _check_gaps(gaps) -> tuple:
    """ballast_gaps as a tuple of (x, gap) floats, gap >= 0 (m)."""
    if isinstance(gaps, (str, bytes)) or not hasattr(gaps, "__iter__"):
        raise checks.invalid(f"ballast_gaps = {checks.shown(gaps)}: expected (x, gap) pairs")
    out = []
    for i, pair in enumerate(gaps):
        if isinstance(pair, (str, bytes)) or not hasattr(pair, "__len__") or len(pair) != 2:
            raise checks.invalid(f"ballast_gaps[{i}] = {checks.shown(pair)}: expected (x, gap)")
        x = checks.number(pair[0], f"ballast_gaps[{i}] x", unit="m")
        g = checks.number(pair[1], f"ballast_gaps[{i}] gap", unit="m")
        if g < 0:
            raise checks.invalid(f"ballast_gaps[{i}] gap = {g:g} m: must be >= 0")
        out.append((x, g))
    return tuple(out)


class FiniteTrack(NativeObject):
    """A finite stretch ``x_start <= x <= x_end`` (m) of rail carrying
    attachments at absolute positions.

    ``left`` and ``right`` close the ends: a ``Track`` continues the stretch
    as that semi-infinite periodic track (a cell boundary at the end point;
    on the left its cells occupy x < x_start, on the right x >= x_end, so
    an attachment at cell position 0 of the right track sits at x_end), or
    ``"free"``, ``"pinned"``, ``"clamped"`` for a rail of finite length.
    ``max_element`` (m) bounds element lengths for round-off only (the
    elements are exact); None picks it from the rail.  ``ballast_gaps``:
    (x, gap) pairs (m), the sleepers at x whose ballast is a unilateral
    contact touching once the sleeper has gone down by gap (the real
    hanging sleeper): only the time-domain run (wr.simulate, Stretch)
    models them; the frequency-domain methods refuse such a layout.

    The object holds one solver; methods may be called from several
    threads (calls are serialised); ``close()`` frees it early, after which
    a call raises WrRuntimeError.
    """

    def __init__(self, rail: Rail, attachments, x_start: float, x_end: float,
                 left="free", right="free", max_element: float | None = None,
                 name: str | None = None, ballast_gaps=()):
        self.rail = checks.instance(rail, Rail, "rail")
        self.x_start = checks.number(x_start, "x_start", unit="m")
        self.x_end = checks.number(x_end, "x_end", unit="m")
        self.left = _check_end("left", left)
        self.right = _check_end("right", right)
        self.name = name or "finite track"
        if isinstance(attachments, (str, bytes)) or not hasattr(attachments, "__iter__"):
            raise checks.invalid(f"attachments = {checks.shown(attachments)}: expected a "
                                 "sequence of wr.Attachment")
        atts = list(attachments)
        for i, a in enumerate(atts):
            if not isinstance(a, Attachment):
                raise checks.invalid(f"attachments[{i}] = {checks.shown(a)}: expected an "
                                     "Attachment")
        atts.sort(key=lambda a: a.x)
        nodes = len(atts)
        if max_element is not None:  # and the mesh nodes between the attachments
            max_element = checks.number(max_element, "max_element (or None)", positive=True,
                                        unit="m")
            nodes += abs(self.x_end - self.x_start) / max_element
        require(BYTES_PER_ATTACHMENT * nodes, f"a finite track of {len(atts)} attachments, "
                                              f"{abs(self.x_end - self.x_start):g} m long")
        self.max_element = max_element
        self.attachments = tuple(atts)
        self.ballast_gaps = _check_gaps(ballast_gaps)
        cfg, keep = self._layout_config()
        err = new_error()
        handle = lib.wr_finite_create(cfg, err)
        if handle == ffi.NULL:
            check_error(err.status or lib.WR_EINVAL, err)
        self._own(handle, lib.wr_finite_destroy, "FiniteTrack", exclusive=True,
                  errmsg=errmsg_of(lib.wr_finite_errmsg))
        # positions as the solver holds them (attachments within the snapping
        # distance of an end are moved onto it)
        out = ffi.new("wr_attachment *")
        fixed = []
        with self._native.use() as h:
            for i, a in enumerate(atts):
                lib.wr_finite_get_attachment(h, i, out)
                fixed.append(a if out.x == a.x else a.with_x(out.x))
        self.attachments = tuple(fixed)

    def _layout_config(self, gaps: bool = False):
        """The C layout (wr_finite_config) and the objects it points into
        (keep them alive while the config is used); with ``gaps`` the
        ballast gaps, which only the time-domain stretch takes."""
        atts = self.attachments
        cfg = ffi.new("wr_finite_config *")
        lib.wr_finite_config_init(cfg)
        self.rail.fill(cfg.rail)
        cfg.x_start = self.x_start
        cfg.x_end = self.x_end
        carr = ffi.new("wr_attachment[]", max(len(atts), 1))
        keep = [carr] + [a._fill(carr[i]) for i, a in enumerate(atts)]  # tables
        cfg.n_attachments = len(atts)
        cfg.attachments = carr
        for end, c in ((self.left, cfg.left), (self.right, cfg.right)):
            if isinstance(end, Track):
                c.kind = lib.WR_END_PERIODIC
                tcfg, tkeep = end._config()
                c.track = tcfg[0]
                keep += [tcfg, tkeep]
            else:
                c.kind = END_KINDS[end]
        cfg.max_element = 0.0 if self.max_element is None else self.max_element
        if gaps and self.ballast_gaps:
            garr = ffi.new("wr_ballast_gap[]", len(self.ballast_gaps))
            for i, (x, g) in enumerate(self.ballast_gaps):
                garr[i].x, garr[i].gap = x, g
            cfg.n_gaps, cfg.gaps = len(self.ballast_gaps), garr
            keep.append(garr)
        return cfg, keep

    def _linear_only(self, what):
        if self.ballast_gaps:
            x, g = self.ballast_gaps[0]
            raise checks.invalid(f"{what}: the sleeper at x = {x:g} m has ballast_gap = {g:g} m, "
                                 "a unilateral ballast contact, which is not linear: the "
                                 "frequency-domain solver has no model of it; run the layout in "
                                 "the time domain (wr.simulate) or remove that sleeper's ballast")

    # ----------------------------------------------------------- builders
    @classmethod
    def from_toml(cls, path, track: Track | None = None) -> "FiniteTrack":
        """Read a layout file (wheelrail.finitefile.load_layout, offered
        through wheelrail.provided); ``track`` is the periodic track used
        when the file has no [track] table (e.g. the command line's)."""
        return provided("load_layout")(path, track=track)

    @classmethod
    def from_periodic(cls, track: Track, n_bays: int, modify=None, first_bay: int = 0,
                      extra=(), left=None, right=None, max_element=None,
                      name: str | None = None, ballast_gaps=()) -> "FiniteTrack":
        """``n_bays`` cells of the periodic ``track`` (cells first_bay ..
        first_bay + n_bays - 1, in the track's own coordinates, so x and xi
        mean what they mean for ``track.receptance``), closed at both ends by
        the track itself (or by ``left``/``right``), with ``modify`` applied:
        ``{index: {param: value, ...}}`` changes parameters (or "x") of the
        attachment ``index`` of the stretch (x order: bay by bay, within a
        bay as in ``track.attachments``), ``{index: None}`` removes it,
        ``{index: Attachment}`` replaces it.  ``extra`` attachments (absolute
        x) are added afterwards; ``ballast_gaps`` as in the constructor."""
        atts = fill_periodic(track, n_bays, first_bay, modify)
        n_bays, first_bay = int(n_bays), int(first_bay)  # checked by fill_periodic
        atts += list(extra)
        return cls(track.rail, atts, first_bay * track.bay, (first_bay + n_bays) * track.bay,
                   left=track if left is None else left, right=track if right is None else right,
                   max_element=max_element, ballast_gaps=ballast_gaps,
                   name=name or f"{n_bays} bays of {track.name}"
                   + (f", {len(modify)} modified" if modify else ""))

    def causal_twin(self, band=CAUSAL_BAND, f_ref=None) -> "FiniteTrack":
        """This stretch with every hysteretic spring, the rail's loss and
        the periodic ends' tracks replaced by their constant-loss causal
        twins (Track.causal_twin: the same law per spring wherever it
        sits), for the time-domain stretch; positions and ends kept."""
        pad = 1.0  # m: the attachments as one cell strictly inside (0, bay)
        cell = Track(self.rail, self.length + 2 * pad,
                     [a.with_x(a.x - self.x_start + pad) for a in self.attachments])
        twin = cell.causal_twin(band, f_ref)
        atts = [t.with_x(a.x) for a, t in zip(self.attachments, twin.attachments)]
        ends = [e.causal_twin(band, f_ref) if isinstance(e, Track) else e
                for e in (self.left, self.right)]
        return FiniteTrack(twin.rail, atts, self.x_start, self.x_end, left=ends[0],
                           right=ends[1], max_element=self.max_element,
                           name=f"{self.name}, causal")

    # ----------------------------------------------------------- info
    @property
    def length(self) -> float:
        return self.x_end - self.x_start

    @property
    def info(self) -> dict:
        """Mesh and solver statistics (see wr_finite_info in wr_finite.h)."""
        i = ffi.new("wr_finite_info *")
        with self._native.use() as h:
            lib.wr_finite_get_info(h, i)
        return {k: getattr(i, k) for k in ("n_nodes", "n_dof", "nnz", "n_lengths", "max_element",
                                           "min_gap", "n_factor", "n_refactor", "rcond")}

    @property
    def nodes(self) -> np.ndarray:
        """Node positions of the mesh (m)."""
        with self._native.use() as h:
            n = lib.wr_finite_get_nodes(h, 0, ffi.NULL)
            out = np.empty(n)
            lib.wr_finite_get_nodes(h, n, dptr_out(out))
        return out

    def __repr__(self):
        return (f"FiniteTrack({self.name!r}, [{self.x_start:g}, {self.x_end:g}] m, "
                f"{len(self.attachments)} attachments, ends {_end_name(self.left)}/"
                f"{_end_name(self.right)})")

    # ----------------------------------------------------------- solver
    def receptance(self, x, xi, f_hz, rotation: bool = False):
        """Receptance G(x, xi, f) on the stretch, complex128 in m/N.

        x, xi (m, within [x_start, x_end]) and f_hz (Hz, any sign; 0 is the
        static case) broadcast against each other.  With rotation=True also
        returns the rotation response (rad/N) as a second array.  One sparse
        factorisation per distinct frequency."""
        self._linear_only("receptance")
        omega = ffi.new("double[1]")

        def call(w, xs, xis, o, r):
            omega[0] = w
            self._native.call(lib.wr_finite_receptance, 1, omega, xs.size, dptr(xs), dptr(xis),
                              dptr_out(o), dptr_out(r) if r is not None else ffi.NULL)

        with self._native.use():  # one thread's frequencies at a time
            return receptance_pairs(x, xi, f_hz, rotation, call)

    def attachment_response(self, xi: float, f_hz):
        """Responses of the attachments (in ``self.attachments`` order) to a
        unit downward force at xi (m): a dict of complex128 arrays of shape
        (n_frequencies, n_attachments), m/N: "rail" (rail displacement at
        the attachment), "mass1" (sleeper / oscillator mass / damper M1),
        "mass2" (damper M2); zero where a kind has no such mass."""
        self._linear_only("attachment_response")
        xi = checks.number(xi, "xi", unit="m")
        f = np.atleast_1d(as_double_array(f_hz, "f_hz")).ravel()
        n = len(self.attachments)
        res = {k: np.zeros((f.size, n), dtype=np.complex128) for k in ("rail", "mass1", "mass2")}
        bufs = {k: np.empty(n, dtype=np.complex128) for k in res}
        with self._native.use():  # set_omega and the response as one step
            for i, fi in enumerate(f if n else ()):
                self._native.call(lib.wr_finite_set_omega, TWO_PI * fi)
                self._native.call(lib.wr_finite_attachment_response, xi, dptr_out(bufs["rail"]),
                                  dptr_out(bufs["mass1"]), dptr_out(bufs["mass2"]))
                for k in res:
                    res[k][i] = bufs[k]
        return res
