"""Rolling-noise cases for wr.sweep: a line of track sections, each with its
own pads, dampers, roughness and speed, computed on any executor (process
pool, Dask).  A NoiseCase is a picklable description; ``run()`` builds the
track in the worker and returns its NoiseResult, the same numbers whatever
the chunking (the chain is deterministic and has no state across cases;
the radiation efficiencies are cached per process and rail section).

    cases = [wr.NoiseCase(wr.TrackSpec.paper(pad, dampers=d), speed=v)
             for pad in ("stiff", "soft") for d in (False, True) for v in (40, 60)]
    results = wr.sweep(cases)
"""
from __future__ import annotations

import dataclasses

from .noise import NoiseSettings, rolling_noise
from .roughness_spectra import RoughnessSpectrum
from .sweep import TrackSpec

__all__ = ["NoiseCase"]


@dataclasses.dataclass(frozen=True)
class NoiseCase:
    """One section at one speed: track (a TrackSpec), wheel (wr.Wheel or
    WheelModel; None: the publication's), rail and wheel roughness spectra
    (None: the ISO 3095 limit and none), speed (m/s), axles, settings."""

    track: TrackSpec
    speed: float = 60.0
    wheel: object = None
    roughness: RoughnessSpectrum | None = None
    wheel_roughness: RoughnessSpectrum | None = None
    axles: int = 4
    settings: NoiseSettings = dataclasses.field(default_factory=NoiseSettings)
    label: str = ""

    def run(self):
        return rolling_noise(self.track.build(), self.wheel, self.roughness, self.speed,
                             wheel_roughness=self.wheel_roughness, axles=self.axles,
                             settings=self.settings)

    def describe(self) -> str:
        return self.label or f"noise at {self.speed:g} m/s"


