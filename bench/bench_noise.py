"""Rolling-noise band spectra per core-hour (printed; never fails on time).

One spectrum = the 24 bands 50 Hz .. 10 kHz of one track section at one
speed: roughness and contact filter, the linear interaction on the exact
track energy (wr_track_energy: 4 lines x 4 contact positions per band),
radiation (the rail's BEM efficiency computed once per rail section and
cached), sound power, pass-by level and L_H.  Measured in CPU seconds of
this process (one core), after one warm-up run that fills the radiation
cache.  Run: .venv/bin/python bench/bench_noise.py (also by make bench).
"""
import os
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import wheelrail as wr  # noqa: E402
from wheelrail.noise import NoiseSettings, rolling_noise  # noqa: E402


def per_hour(label, settings, n):
    tracks = [wr.Track.paper(p, bay=b, dampers=d) for p in ("stiff", "soft")
              for b in (0.544, 0.594) for d in (False, True)]
    t_warm = time.process_time()
    rolling_noise(tracks[0], speed=60.0, settings=settings)       # fills the radiation cache
    warm = time.process_time() - t_warm
    t0 = time.process_time()
    for i in range(n):
        rolling_noise(tracks[i % len(tracks)], speed=40.0 + (i % 7) * 5.0, settings=settings)
    dt = (time.process_time() - t0) / n
    print(f"{label}: {dt * 1e3:.2f} ms CPU per spectrum -> {3600.0 / dt:.3g} spectra per core-hour "
          f"(first run with the radiation: {warm:.2f} s)")


if __name__ == "__main__":
    per_hour("default (4 lines x 4 positions per band)", NoiseSettings(), 40)
    per_hour("reduced (2 lines x 2 positions per band)", NoiseSettings(lines=2, positions=2), 80)
