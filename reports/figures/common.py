"""Shared pieces of the figure modules: the matplotlib set-up, the Figure and
Table records the templates lay out, PNG data URIs and number formatting.

Every figure function computes in Python and returns Figure records whose
numbers are already formatted strings: the templates only lay them out.
"""
from __future__ import annotations

import base64
import contextlib
import csv
import dataclasses
import functools
import gzip
import io
import math
import re

import matplotlib

matplotlib.use("Agg")  # before pyplot: no display, deterministic raster output
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import artist as martist  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.container import BarContainer, ErrorbarContainer  # noqa: E402
from matplotlib.layout_engine import TightLayoutEngine  # noqa: E402
from matplotlib.ticker import FixedLocator, NullLocator  # noqa: E402
from wheelrail import features  # noqa: E402

DPI = 110
WIDTH = 7.6  # inches: 836 px, shown scaled to the column width

plt.rcParams.update({
    "font.size": 9.0,
    "axes.titlesize": 9.5,
    "axes.labelsize": 9.0,
    "legend.fontsize": 8.0,
    "xtick.labelsize": 8.0,
    "ytick.labelsize": 8.0,
    "axes.grid": True,
    "grid.alpha": 0.35,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.2,
    "figure.dpi": DPI,
    "savefig.dpi": DPI,
    "axes.prop_cycle": matplotlib.cycler(color=[
        "#1f5fa8", "#d4541b", "#2b9348", "#8e44ad", "#b8860b", "#c0392b", "#17a2b8", "#555555"]),
})

#: Colours used consistently: without / with dampers.
C_WITHOUT = "#1f5fa8"
C_WITH = "#d4541b"
#: Line styles: stiff / soft pads; bays.
PAD_STYLE = {"stiff": "-", "soft": "--"}
BAY_COLOR = {0.544: "#1f5fa8", 0.594: "#d4541b"}


#: The run quantities of Figures 12-19: attribute, label, plot scale, plot
#: unit, level reference, level name.
QUANTITIES = (
    ("rail_displacement", "rail displacement w", 1e3, "mm", 1e-6, "dB re 1 μm"),
    ("wheel_displacement", "wheel displacement z", 1e3, "mm", 1e-6, "dB re 1 μm"),
    ("contact_force", "contact force Q", 1e-3, "kN", 1.0, "dB re 1 N"),
)
QMAP = {q[0]: q for q in QUANTITIES}


_NUMERIC = re.compile(r"^[+−-]?[\d.]+(×10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?(e[+-]?\d+)?( / [+−-]?[\d.]+)?↓?\*?$")


@dataclasses.dataclass
class Table:
    """A table of formatted strings.  `collapsed` tables are put in a
    <details> element (long band-by-band listings); `row_ids` (optional, one
    per row) are the rows' anchors, for links from the summary."""

    caption: str
    columns: list
    rows: list
    note: str = ""
    collapsed: bool = False
    row_ids: list = None

    def row_id(self, i) -> str:
        return self.row_ids[i] if self.row_ids else ""

    @property
    def align(self) -> list:
        """'num' for the columns whose every cell is a number (right-aligned),
        else 'text'."""
        out = []
        for j in range(len(self.columns)):
            cells = [str(r[j]) for r in self.rows if j < len(r) and str(r[j]) not in ("", "–")]
            out.append("num" if cells and all(_NUMERIC.match(c) for c in cells) else "text")
        return out


@dataclasses.dataclass
class Image:
    """A rendered figure: the PNG as a data URI (str() gives it, so templates
    use it as a src) and the plotted data as CSV text.  While a worker
    process renders it (see rendering_on), `pending` holds the future of
    the URI and `uri` is empty until resolve()."""

    uri: str
    csv: str
    #: the panel letters in reading order ("a", "b", ...), each once: a panel
    #: may span two axes (a magnitude over its phase)
    panels: tuple = ()
    pending: object = None

    def resolve(self) -> "Image":
        """Wait for a pending render (no-op once rendered)."""
        if self.pending is not None:
            self.uri, self.pending = self.pending.result(), None
        return self

    def __str__(self) -> str:
        return self.uri

    #: CSV text above this many bytes is offered gzip-compressed (.csv.gz):
    #: the long spectra and Green's functions would otherwise make the page
    #: several times heavier than its images (gzip keeps about a third).
    GZIP_ABOVE = 20_000

    @property
    def csv_gzip(self) -> bool:
        return len(self.csv) > self.GZIP_ABOVE

    @property
    def csv_uri(self) -> str:
        data = self.csv.encode("utf-8")
        if self.csv_gzip:  # mtime 0: reproducible bytes
            return "data:application/gzip;base64," + base64.b64encode(
                gzip.compress(data, compresslevel=9, mtime=0)).decode("ascii")
        return "data:text/csv;charset=utf-8;base64," + base64.b64encode(data).decode("ascii")

    @property
    def csv_name(self) -> str:
        return ".csv.gz" if self.csv_gzip else ".csv"


@dataclasses.dataclass
class Figure:
    """What a figure function returns: the caption, the rendered image, the
    tables of the numbers it shows and a one-sentence summary with its key
    number (the image's alt text adds it to the title).  The registry
    (reports.registry) fills in the number, id, title, command and time."""

    caption: str
    uri: Image
    tables: list
    summary: str = ""
    id: str = ""
    number: str = ""
    title: str = ""
    seconds: float = 0.0
    command: str = ""

    @property
    def alt(self) -> str:
        return f"Figure {self.number}: {self.title}. {self.summary}".strip()

    @property
    def csv_uri(self) -> str:
        return self.uri.csv_uri

    @property
    def csv_file(self) -> str:
        return f"fig{self.number}{self.uri.csv_name}"


def _deferred_tight_layout(fig, **kw):
    """fig.tight_layout(**kw) at drawing time: the layout engine runs when
    the PNG is drawn (where png_uri draws it), so that laying out, the most
    expensive part of a figure after drawing, goes with it to a worker."""
    fig.set_layout_engine(TightLayoutEngine(**kw))


def new_figure(rows=1, cols=1, height=None, **kw):
    h = height if height is not None else 2.6 * rows + 0.5
    fig, axes = plt.subplots(rows, cols, figsize=(WIDTH, h), squeeze=False, **kw)
    fig.tight_layout = functools.partial(_deferred_tight_layout, fig)
    return fig, axes


#: where png_uri draws: None, in this process; else an Executor (rendering_on)
_RENDERER = []


@contextlib.contextmanager
def rendering_on(executor):
    """Within the block, png_uri draws the PNGs on `executor`'s processes
    (None: in this process) and returns Images pending until resolve().
    The bytes do not depend on where a figure is drawn."""
    _RENDERER.append(executor)
    try:
        yield
    finally:
        _RENDERER.pop()


@contextlib.contextmanager
def _tight_boxes_once():
    """Within the block, each artist's layout box is measured once per
    renderer: the tight layout measures every axes twice, the second time
    (to fit its rect) at the same positions, which is half its time.  The
    boxes are matplotlib's own (artist._get_tightbbox_for_layout_only),
    so the layout, and the PNG, are the same."""
    orig = getattr(martist, "_get_tightbbox_for_layout_only", None)
    if orig is None:  # another matplotlib: measure as it does
        yield
        return
    memo = {}

    def once(obj, *args, **kwargs):
        try:
            key = (id(obj), args, tuple(sorted(kwargs.items())))
            hash(key)
        except TypeError:  # an unhashable argument: not memoised
            return orig(obj, *args, **kwargs)
        if key not in memo:
            memo[key] = (obj, orig(obj, *args, **kwargs))  # obj kept: its id stays its own
        return memo[key][1]
    martist._get_tightbbox_for_layout_only = once
    try:
        yield
    finally:
        martist._get_tightbbox_for_layout_only = orig


@contextlib.contextmanager
def _ticks_once():
    """Within the block, each axis computes its ticks (locator, formatter,
    tick positions and labels) once per view interval and axes box: laying
    out and drawing ask for them again and again (for each sibling's label
    position, the title's, every bounding box), about a third of a
    figure's time.  The ticks are matplotlib's own (Axis._update_ticks),
    recomputed whenever the limits or the axes' place change, so the PNG is
    the same."""
    from matplotlib import axis as maxis
    orig = getattr(maxis.Axis, "_update_ticks", None)
    if orig is None:  # another matplotlib: compute as it does
        yield
        return
    memo = {}

    def once(axis):
        ax = axis.axes
        key = (id(axis), tuple(axis.get_view_interval()), tuple(ax.bbox.bounds), ax.figure.dpi,
               id(axis.get_major_locator()), id(axis.get_minor_locator()),
               id(axis.get_major_formatter()), id(axis.get_minor_formatter()))
        if key not in memo:
            memo[key] = (axis, orig(axis))  # the axis kept: its id stays its own
        return memo[key][1]
    maxis.Axis._update_ticks = once
    try:
        yield
    finally:
        maxis.Axis._update_ticks = orig


def render_png(fig) -> str:
    """The PNG data URI of a figure (reproducible bytes: no Software tag,
    the page's palette); runs in a worker process or in this one."""
    # savefig would lay out during a whole draw with rendering disabled, then
    # draw again: the layout engine run alone sets the same subplot
    # parameters (it measures on the same Agg renderer at the same dpi) and
    # saves that extra draw, about a fifth of a figure's time
    engine = fig.get_layout_engine()
    with _ticks_once():
        if engine is not None:
            with _tight_boxes_once():
                engine.execute(fig)
            fig.set_layout_engine("none")
        rgb = _drawn_rgb(fig)
    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(_palette_png(rgb)).decode("ascii")


def _drawn_rgb(fig):
    """The figure drawn by Agg at DPI as a PIL RGB image: the pixels
    savefig(format="png") would encode (the same draw at the figure's dpi
    and face colour), taken from the canvas instead of through a PNG that
    _palette_png would decode again (a quarter of a figure's time)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image as PILImage
    if fig.dpi != DPI:  # drawn at another dpi: savefig's own path
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
        return PILImage.open(io.BytesIO(buf.getvalue())).convert("RGB")
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    w, h = canvas.get_width_height(physical=True)
    return PILImage.frombuffer("RGBA", (w, h), canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB")


def png_uri(fig) -> Image:
    """The figure as a PNG data URI with the data of every curve, bar set
    and error bar it draws as CSV (drawn on the rendering_on executor, if
    any: then the Image is pending)."""
    csv = plotted_data(fig)
    panels = panel_letters(fig)
    fig.__dict__.pop("tight_layout", None)  # the engine is set: the method may go (pickling)
    executor = _RENDERER[-1] if _RENDERER else None
    if executor is None:
        return Image(render_png(fig), csv, panels)
    plt.close(fig)  # this process is done with it: the worker gets a pickled copy
    return Image("", csv, panels, pending=executor.submit(render_png, fig))


#: colours of the page's PNGs: line plots on white need far fewer than the
#: 16.7 M of RGB; a palette of 128 keeps the antialiased edges and makes the
#: images about a third of the size (deterministic: median cut, no dither)
PALETTE = 128


def _palette_png(im) -> bytes:
    """The RGB image `im` as a PNG of PALETTE colours."""
    from PIL import Image as PILImage
    q = im.quantize(colors=PALETTE, method=PILImage.Quantize.MEDIANCUT, dither=PILImage.Dither.NONE)
    out = io.BytesIO()
    q.save(out, format="PNG", optimize=True)
    return out.getvalue()


_LETTER = re.compile(r"^\(([a-z])\)")


def panel_letters(fig) -> tuple:
    """The letters of the panel titles "(a) ...", in the axes' order (row by
    row), each once."""
    out = []
    for ax in fig.axes:
        m = _LETTER.match(ax.get_title(loc="left") or ax.get_title())
        if m and m.group(1) not in out:
            out.append(m.group(1))
    return tuple(out)


def _panel_name(ax) -> str:
    """The panel's title, else what it plots (its axis labels)."""
    title = ax.get_title(loc="left") or ax.get_title()
    if title:
        return title
    xl, yl = ax.get_xlabel(), ax.get_ylabel()
    return f"{yl} against {xl}" if xl and yl else (yl or xl or "inset")


def _series_name(label, ax, count) -> str:
    """A curve's legend label, else its panel's y quantity (numbered when a
    panel has several unlabelled curves): never matplotlib's _child0 or
    _nolegend_ placeholders."""
    if label and not label.startswith("_"):
        return label
    base = ax.get_ylabel() or "curve"
    count[base] = count.get(base, 0) + 1
    return base if count[base] == 1 else f"{base} ({count[base]})"


def plotted_data(fig) -> str:
    """Long-format CSV (panel, series, x label, y label, x, y[, y_err]) of
    what the axes of `fig` show: lines, bars, vertical lines, error bars."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["panel", "series", "x_label", "y_label", "x", "y", "y_err"])
    for ax in fig.axes:
        panel = _panel_name(ax)
        xl, yl = ax.get_xlabel(), ax.get_ylabel()
        errs, names, count = {}, {}, {}
        for cont in ax.containers:
            if isinstance(cont, ErrorbarContainer) and cont.lines[0] is not None:
                seg = cont.lines[2][0].get_segments() if cont.lines[2] else []
                errs[id(cont.lines[0])] = [0.5 * abs(s_[1][1] - s_[0][1]) for s_ in seg]
                names[id(cont.lines[0])] = cont.get_label()  # errorbar labels the container
            elif isinstance(cont, BarContainer):
                for r in cont.patches:
                    w.writerow([panel, _series_name(cont.get_label(), ax, {}), xl, yl, _num(r.get_x() + r.get_width() / 2),
                                _num(r.get_height()), ""])
        for line in ax.get_lines():
            x, y = np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)
            if x.size == 0 or line.get_transform() != ax.transData:
                continue  # reference lines (axhline, axvline) are in axes coordinates
            label = _series_name(names.get(id(line), line.get_label()), ax, count)
            _write_points(out, [panel, label, xl, yl], x, y, errs.get(id(line), []))
        for coll in ax.collections:
            if isinstance(coll, LineCollection) and coll.get_label() and not any(
                    isinstance(c, ErrorbarContainer) and coll in c.lines[2] for c in ax.containers):
                for s_ in coll.get_segments():
                    if len(s_) == 2 and s_[0][0] == s_[1][0]:
                        w.writerow([panel, _series_name(coll.get_label(), ax, count), xl, yl,
                                    _num(s_[0][0]),
                                    _num(s_[1][1]), ""])
    return out.getvalue()


def _num(v) -> str:
    return f"{float(v):.7g}"  # 7 digits: more than any plotted curve resolves


def _write_points(out, fields, x, y, e):
    """The CSV rows fields + (x[i], y[i], e[i] or "") of a curve, the bytes
    csv.writer would write row by row: its text fields quoted once by the
    writer (a field's quoting depends on itself only), the numbers (_num:
    never a comma, quote or line break) joined after them."""
    head = io.StringIO()
    csv.writer(head, lineterminator="\n").writerow(fields)
    prefix = head.getvalue()[:-1]
    xs = [_num(v) for v in x.tolist()]
    ys = [_num(v) for v in y.tolist()]
    es = [_num(v) for v in e[:len(xs)]] + [""] * max(0, len(xs) - len(e))
    out.write("".join(f"{prefix},{a},{b},{c}\n" for a, b, c in zip(xs, ys, es)))


def panel_label(ax, text):
    ax.set_title(text, loc="left", fontweight="bold")


def band_axis(ax, centres, labels, every=1):
    """A log frequency axis ticked at one-third-octave band centres."""
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(FixedLocator(list(centres[::every])))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xticklabels(labels[::every], rotation=90)
    lo, hi = centres[0] / 10 ** 0.06, centres[-1] * 10 ** 0.06
    ax.set_xlim(lo, hi)


#: m/s: 160 km/h, about the highest speed of lines laid with 49E1 rail (faster
#: lines use 60E1); the model runs beyond it, the page marks where
SERVICE_SPEED_49E1 = 160.0 / 3.6


def mark_service_speed(ax):
    """Shade the speeds above SERVICE_SPEED_49E1 on a speed axis."""
    lo, hi = ax.get_xlim()
    if hi > SERVICE_SPEED_49E1:
        ax.axvspan(SERVICE_SPEED_49E1, hi, color="0.9", zorder=0, lw=0)
        ax.text(SERVICE_SPEED_49E1, 0.02, " beyond 160 km/h on 49E1", transform=ax.get_xaxis_transform(),
                fontsize=6.5, color="0.35", va="bottom")
        ax.set_xlim(lo, hi)


SERVICE_NOTE = ("Shaded: speeds above 160 km/h ({:.1f} m/s), beyond those of lines laid with 49E1 "
                "rail (faster lines use 60E1): model results, not service cases.").format(SERVICE_SPEED_49E1)


def mark_sleepers(ax, bay, x_max, label=True):
    """Dashed vertical lines at the sleepers (multiples of the bay)."""
    for i, xs in enumerate(np.arange(0.0, x_max + 1e-9, bay)):
        ax.axvline(xs, color="0.35", ls=(0, (4, 3)), lw=0.9,
                   label="sleeper" if (label and i == 0) else None)


# ---------------------------------------------------------------- formatting
def fmt(v, digits=4):
    """A number with `digits` significant digits (plain notation when readable)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "–"
    v = float(v)
    if v == 0:
        return "0"
    a = abs(v)
    if 1e-3 <= a < 1e6:
        dec = max(0, digits - 1 - int(math.floor(math.log10(a))))
        return f"{v:.{dec}f}"
    return f"{v:.{digits - 1}e}"


def fmt_fixed(v, dec=1, signed=False):
    if v is None or not math.isfinite(float(v)):
        return "–"
    s = f"{float(v):+.{dec}f}" if signed else f"{float(v):.{dec}f}"
    return s.replace("-", "−")


def fmt_db(v, dec=1):
    return fmt_fixed(v, dec, signed=True)


def pm(mean, sd, dec=1, signed=True):
    """'m ± s' with a real minus sign (a seed mean and its standard deviation)."""
    return f"{fmt_fixed(mean, dec, signed)} ± {fmt_fixed(sd, dec)}"


def fmt_hz(v):
    return fmt_fixed(v, 0) if float(v) >= 100 else fmt_fixed(v, 1)


def fmt_sci(v, digits=3):
    """Mantissa x 10^e with a real minus sign, for the tables."""
    if v is None or not math.isfinite(float(v)):
        return "–"
    if float(v) == 0:
        return "0"
    m, e = f"{float(v):.{digits - 1}e}".split("e")
    return f"{m.replace('-', '−')}×10{_sup(int(e))}"


_SUP = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _sup(n: int) -> str:
    return str(n).translate(_SUP)


def fmt_seconds(s):
    return f"{s:.2f} s" if s < 10 else f"{s:.1f} s"


# ---------------------------------------------------------------- analysis helpers
def local_extrema(f, y):
    """Indices of interior local maxima and minima of y (1-D)."""
    y = np.asarray(y)
    mid = slice(1, -1)
    peaks = np.flatnonzero((y[mid] > y[:-2]) & (y[mid] >= y[2:])) + 1
    dips = np.flatnonzero((y[mid] < y[:-2]) & (y[mid] <= y[2:])) + 1
    return peaks, dips


# Golden-section search of a scalar of f on a bracket, in log f: the library's.
refine_extremum = features.refine_extremum
