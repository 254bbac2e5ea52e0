"""One-third-octave roughness level spectra for rolling noise (EN 15610
style: dB re 1 um per wavelength band): the ISO 3095:2013 limit built in,
user CSV files, the publication's PSD in bands, the energetic sum of rail
and wheel roughness, and the mapping from wavelength to frequency bands at
a speed (f = V / lambda; levels interpolated linearly in lg lambda and held
at the end values outside the spectrum, as the CNOSSOS-EU method does).
"""
from __future__ import annotations

import csv
import dataclasses
import io

import numpy as np

from . import checks, inputfile
from ._native import ffi, lib

__all__ = ["RoughnessSpectrum", "total"]


@dataclasses.dataclass(frozen=True)
class RoughnessSpectrum:
    """Band levels (dB re 1 um) at band-centre wavelengths (m)."""

    wavelengths: tuple
    levels: tuple
    name: str = "roughness"

    def __post_init__(self):
        lam = np.asarray(self.wavelengths, float)
        lev = np.asarray(self.levels, float)
        if lam.ndim != 1 or lam.shape != lev.shape or len(lam) < 2:
            raise checks.invalid(f"{self.name}: need >= 2 wavelengths and as many levels, got "
                                 f"{lam.shape} and {lev.shape}")
        if not (np.all(np.isfinite(lam)) and np.all(lam > 0) and np.all(np.isfinite(lev))):
            raise checks.invalid(f"{self.name}: wavelengths must be positive, levels finite")
        order = np.argsort(-lam)
        if np.any(np.diff(lam[order]) == 0):
            raise checks.invalid(f"{self.name}: repeated wavelength")
        object.__setattr__(self, "wavelengths", tuple(lam[order]))
        object.__setattr__(self, "levels", tuple(lev[order]))

    @classmethod
    def iso3095(cls) -> "RoughnessSpectrum":
        """The ISO 3095:2013 limit spectrum (0.4 m .. 3.15 mm), from libwr."""
        n = lib.wr_iso3095_limit(0, ffi.NULL, ffi.NULL, ffi.NULL)
        lam, lev = ffi.new("double[]", n), ffi.new("double[]", n)
        lib.wr_iso3095_limit(n, ffi.NULL, lam, lev)
        return cls(tuple(lam), tuple(lev), "ISO 3095:2013 limit")

    @classmethod
    def from_roughness(cls, rough, name="publication PSD") -> "RoughnessSpectrum":
        """The band levels of a wr.Roughness PSD (Roughness.level_bands)."""
        lam, lev = rough.level_bands()
        return cls(tuple(lam), tuple(lev), name)

    @classmethod
    def from_csv(cls, path) -> "RoughnessSpectrum":
        """Columns wavelength_m (or wavelength_mm) and level_db, with a header."""
        text = inputfile.read_text(path, "roughness spectrum", inputfile.DATA_MAX,
                                   inputfile.DATA_EXPANSION)
        rows = list(csv.DictReader(io.StringIO(text, newline="")))
        if not rows:
            raise checks.invalid(f"{path}: no rows")
        keys = rows[0].keys()
        scale = 1.0 if "wavelength_m" in keys else 1e-3 if "wavelength_mm" in keys else None
        if scale is None or "level_db" not in keys:
            raise checks.invalid(f"{path}: need columns wavelength_m (or wavelength_mm) and "
                                 f"level_db, got {list(keys)}")
        col = "wavelength_m" if scale == 1.0 else "wavelength_mm"
        try:
            lam = [float(r[col]) * scale for r in rows]
            lev = [float(r["level_db"]) for r in rows]
        except (TypeError, ValueError) as e:
            raise checks.invalid(f"{path}: {e}") from None
        return cls(tuple(lam), tuple(lev), str(path))

    def at(self, wavelengths):
        """Levels at any wavelengths (m): linear in lg lambda, ends held."""
        lam = np.asarray(self.wavelengths)[::-1]
        lev = np.asarray(self.levels)[::-1]
        return np.interp(np.log10(np.asarray(wavelengths, float)), np.log10(lam), lev)

    def in_frequency(self, freqs, speed):
        """Levels in the frequency bands centred on freqs (Hz) at speed (m/s)."""
        v = checks.number(speed, "speed", positive=True, unit="m/s")
        return self.at(v / np.asarray(freqs, float))


def total(rail: RoughnessSpectrum, wheel: RoughnessSpectrum | None, wavelengths):
    """Energetic sum of rail and wheel roughness levels at wavelengths (m)."""
    e = 10.0 ** (rail.at(wavelengths) / 10)
    if wheel is not None:
        e = e + 10.0 ** (wheel.at(wavelengths) / 10)
    return 10 * np.log10(e)
