"""The figure registry: one decorator declares a figure's number, section,
title and function.  The expected-figure list, the table of contents, the
per-figure timings and the command that regenerates a figure derive from
it.

    @figure("16", "random", "Attenuation by the rail dampers at {speed:g} m/s")
    def fig16(ctx, spec):
        ...
        return Figure(caption, png_uri(fig), tables, summary=...)

Titles are format strings over the settings' fields and the decorator's
keyword parameters (given to the function as ``spec.params``).
"""
from __future__ import annotations

import dataclasses
import time
import tomllib
from pathlib import Path
from typing import Callable

#: The publication's panel layout, figure by figure (letters and contents).
PANELS = Path(__file__).resolve().with_name("panels.toml")

#: (id, title, needs the sweep, introduction), in page order.
SECTIONS = (
    ("roughness", "Roughness", False,
     "The random roughness of the rolling surfaces: the PSD of Table 1, its one-third-octave "
     "levels, and the pseudo-random profile that excites the wheel."),
    ("track", "Receptance and Green's functions", False,
     "The rail point receptance of the infinite periodic track at mid-span (exact Bloch-wave "
     "solver, no truncation of the support row), its inverse Fourier transform and the check of "
     "the Heaviside truncation."),
    ("decay", "Track decay rate", False,
     "How fast vibration dies away along the rail, with and without the rail dampers."),
    ("steady", "Steady state on a smooth rail", True,
     "The wheel rolling on a smooth rail: the periodic response to the sleepers' parametric "
     "excitation at the sleeper-passing frequency V/l and its harmonics."),
    ("random", "Random roughness", True,
     "The wheel on the random roughness: time series, spectra and the dampers' attenuation per "
     "one-third-octave band. Every rough case runs over the same set of roughness realisations "
     "(seeds) with and without dampers; error bars are ± one standard deviation over the seeds."),
    ("speed", "Speed study (stiff pads)", True,
     "The dampers' effect at each speed on stiff pads, both sleeper bays, over the same seeds."),
    ("explain", "Why our numbers differ from the publication's", True,
     "A track fitted to the publication's stated receptance features (wr.fit_track), and what "
     "it predicts for the rest; then alternative readings of the support model (sleeper mass, "
     "damping law, pad and ballast arrangement, a finite row of supports) run beside Table 1. "
     "The paper cases above stay Table 1."),
    ("defects", "Discrete defects: wheel flats and dipped joints (ours)", False,
     "Beyond the publication (its named next step): impact forces from a wheel flat and a dipped "
     "rail joint on the stiff-pad track (bay 0.544 m), checked against the linear "
     "frequency-domain solution, the classical P2 formula of Jenkins et al. (1974) and "
     "lumped-track and rigid-rail references integrated independently (scipy)."),
    ("multiwheel", "Several wheels on one rail", False,
     "One wheel, a two-axle bogie and two bogies under a car body on the same rail: each wheel's "
     "force deflects the rail under the others (wheelrail.train, the kernel set's cross tables), "
     "which changes the band spectra under the leading and trailing wheels and the dampers' "
     "benefit where the track's waves travel from one wheel to the next with little decay."),
)
SECTIONS += (
    ("noise", "Rolling noise (ours)", False,
     "Beyond the publication, which stops at vibration: the sound power of rail, sleepers and wheel "
     "from the exact track response, the rail dampers' and the pads' effect in dB(A), and the "
     "CNOSSOS-EU track transfer function (docs/noise.md)."),
    ("causal", "The publication under a causal law", True,
     "Each of Table 1's tracks beside its causal twin, every hysteretic spring replaced by a "
     "causal, passive law of the same loss factor (wr.Track.paper(..., damping=\"causal\")): the "
     "checks and runs of the sections above repeated on both laws, and which of the "
     "publication's conclusions hold on the twin. The sections above stay on the publication's "
     "law."),
)
SECTIONS += (
    ("stretch", "Track that is not periodic (ours)", False,
     "One wheel in the time domain over a finite stretch whose supports change along the track "
     "(wheelrail.stretch, docs/stretch.md): a transition zone and a hanging sleeper, with the "
     "force each pad and each sleeper's ballast carries. The tracks are the causal twins of the "
     "publication's (a hysteretic law has no time-domain model)."),
)
SECTION_IDS = tuple(s[0] for s in SECTIONS)


@dataclasses.dataclass(frozen=True)
class FigureSpec:
    number: str
    section: str
    title: str
    func: Callable
    params: tuple = ()

    @property
    def id(self) -> str:
        return f"fig{self.number}"

    @property
    def needs_sweep(self) -> bool:
        return dict((s[0], s[2]) for s in SECTIONS)[self.section]

    def title_for(self, settings) -> str:
        fields = dataclasses.asdict(settings)
        fields.update(speed_lo=min(settings.speeds), speed_hi=max(settings.speeds))
        fields.update(dict(self.params))
        return self.title.format(**fields)

    def command(self, quick: bool) -> str:
        """The Python call that regenerates it (any install of wheelrail)."""
        q = ", quick=True" if quick else ""
        return (f"python -c \"from wheelrail.report import build_figure; "
                f"build_figure('{self.number}', 'build/figures'{q})\"")

    def run(self, ctx):
        """Compute the figure: a common.Figure with number, title, id, time."""
        t0 = time.perf_counter()
        fig = self.func(ctx, self)
        fig.number, fig.id, fig.title = self.number, self.id, self.title_for(ctx.settings)
        fig.command = self.command(ctx.settings.name == "quick")
        fig.seconds = time.perf_counter() - t0
        return fig


_REGISTRY: list = []


def figure(number: str, section: str, title: str, **params):
    """Register a figure function (stackable: one function, several figures)."""
    if section not in SECTION_IDS:
        raise ValueError(f"section = {section!r}: expected one of {', '.join(SECTION_IDS)}")

    def deco(func):
        if any(s.number == number for s in _REGISTRY):
            raise ValueError(f"figure {number} registered twice")
        _REGISTRY.append(FigureSpec(number, section, title, func, tuple(sorted(params.items()))))
        return func
    return deco


def _number_key(s):
    """Numbered figures in numeric order, then the others (D1, ...) as registered."""
    return (0, int(s.number), 0) if s.number.isdigit() else (1, 0, _REGISTRY.index(s))


def specs() -> list:
    """Every registered figure in page order: section, then figure number
    (so that a module's registration order never shows as 25, 22, 23)."""
    from . import figures  # noqa: F401  (importing the modules registers them)
    order = {sid: i for i, sid in enumerate(SECTION_IDS)}
    return sorted(_REGISTRY, key=lambda s: (order[s.section], *_number_key(s)))


def spec(number: str) -> FigureSpec:
    for s in specs():
        if s.number == str(number):
            return s
    raise KeyError(f"figure {number!r}: not in the report (figures: "
                   f"{', '.join(s.number for s in specs())})")


def panel_layout() -> dict:
    """{figure number: [panel contents]} of the publication (panels.toml);
    the panel letters are a, b, c, ... in that order."""
    with open(PANELS, "rb") as fh:
        return {k: v["panels"] for k, v in tomllib.load(fh)["fig"].items()}


def paper_figures() -> list:
    """The registered figures that reproduce one of the publication's
    (those its panel layout lists), in page order."""
    layout = panel_layout()
    return [s.number for s in specs() if s.number in layout]


def paper_range() -> str:
    """The span of the publication's figures this report reproduces, 'first–last'."""
    nums = sorted(int(n) for n in paper_figures())
    return f"{nums[0]}–{nums[-1]}" if nums else "none"
