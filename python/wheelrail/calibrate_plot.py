"""The fit report of ``wheelrail fit``: measured data against the start and
the fitted model (one panel per receptance magnitude, its phase when the
data are complex, the decay rate), and the parameter table with the
identifiability warnings, as one PNG (matplotlib, Agg; written atomically)."""
from __future__ import annotations

import io
import textwrap

import numpy as np

from .atomicfile import atomic_open
from .fitdata import DecayRateData, FeatureData, ReceptanceData


def _panels(fit):
    n = 0
    for d in fit.data:
        if isinstance(d, ReceptanceData):
            n += 1 if d.magnitude else 2
        elif isinstance(d, DecayRateData):
            n += 1
    return n


def fit_report(fit, path, title=None):
    """Write the fit report (PNG) to `path` atomically."""
    png = fit_report_png(fit, title)
    with atomic_open(path, "wb") as f:
        f.write(png)


def fit_report_png(fit, title=None) -> bytes:
    """The fit report as the bytes of a PNG image."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    n = _panels(fit)
    fig, axes = plt.subplots(n + 1, 1, figsize=(7.5, 2.6 * n + 2.4), layout="constrained",
                             squeeze=False)
    axes = list(axes[:, 0])
    for d in fit.data:
        if isinstance(d, ReceptanceData):
            f = np.geomspace(d.f_hz[0], d.f_hz[-1], 600)
            x, xi = d.positions(fit.start_track)
            g0 = fit.start_track.receptance(x, xi, f)
            g1 = fit.track.receptance(x, xi, f)
            ax = axes.pop(0)
            ax.loglog(d.f_hz, np.abs(d.G), ".", ms=3, color="0.3", label="measured")
            ax.loglog(f, np.abs(g0), "--", color="tab:orange", lw=1, label="start")
            ax.loglog(f, np.abs(g1), "-", color="tab:blue", lw=1.2, label="fitted")
            ax.set_ylabel("|G| (m/N)")
            ax.set_title(f"{d.label}: x = {x:g} m, xi = {xi:g} m", fontsize=9)
            ax.legend(fontsize=7)
            if not d.magnitude:
                ax = axes.pop(0)
                ax.semilogx(d.f_hz, np.degrees(np.angle(d.G)), ".", ms=3, color="0.3")
                ax.semilogx(f, np.degrees(np.angle(g0)), "--", color="tab:orange", lw=1)
                ax.semilogx(f, np.degrees(np.angle(g1)), "-", color="tab:blue", lw=1.2)
                ax.set_ylabel("phase (deg)")
            ax.set_xlabel("frequency (Hz)")
        elif isinstance(d, DecayRateData):
            ax = axes.pop(0)
            ax.semilogx(d.band_hz, d.dr, "o", color="0.3", ms=4, label="measured")
            ax.semilogx(d.band_hz, d.model(fit.start_track), "--", color="tab:orange",
                        label="start")
            ax.semilogx(d.band_hz, d.model(fit.track), "-", color="tab:blue", label="fitted")
            ax.set_yscale("log")
            ax.set_xticks(d.band_hz, [f"{b:.4g}" for b in d.band_hz], fontsize=7)
            ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_ylabel("decay rate (dB/m)")
            ax.set_xlabel("one-third-octave band (Hz)")
            ax.set_title(d.label, fontsize=9)
            ax.legend(fontsize=7)
    ax = axes.pop(0)
    ax.axis("off")
    lines = [fit.table(), f"scatter of the log residuals: {fit.scatter:.3g}; {fit.message}"]
    for d in fit.data:
        if isinstance(d, FeatureData):
            m1 = d.model(fit.track)
            lines.append("features (Hz, given / fitted): " + ", ".join(
                f"{k} {v:g} / {m1[k]:.4g}" for k, v in d.frequencies.items()))
    lines += ["WARNING: " + w for w in fit.warnings]
    text = "\n".join(textwrap.fill(t, 110, replace_whitespace=False) if "\n" not in t else t
                     for t in lines)
    ax.text(0.0, 1.0, text, va="top", ha="left", family="monospace", fontsize=7,
            transform=ax.transAxes)
    fig.suptitle(title or fit.track.name, fontsize=10)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()
