"""Figure of a rolling-noise result: sound power per band of rail,
sleepers and wheel with the A-weighted totals (matplotlib, Agg)."""
from __future__ import annotations

import numpy as np

__all__ = ["power_figure"]


def power_figure(results: dict, title="Rolling noise: sound power per axle"):
    """A matplotlib Figure: one panel per named NoiseResult."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(results)
    cols = min(n, 4)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols + 0.6, 2.8 * rows + 0.6), squeeze=False,
                             sharex=True, sharey=True)
    for ax, (name, r) in zip(axes.ravel(), results.items()):
        for lev, lab in ((r.lw_rail, "rail"), (r.lw_sleeper, "sleepers"), (r.lw_wheel, "wheel"),
                         (r.lw_total, "total")):
            ax.semilogx(r.freq, lev, label=lab, lw=1.8 if lab == "total" else 1.0)
        ax.set_title(f"{name}\n{r.lw_total_a:.1f} dB(A)", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.set_ylim(np.max(r.lw_total) - 60, np.max(r.lw_total) + 5)
    for ax in axes[-1]:
        ax.set_xlabel("frequency, Hz")
    for ax in axes[:, 0]:
        ax.set_ylabel("L_W, dB re 1 pW")
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
