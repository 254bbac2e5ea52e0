"""Rolling noise (wheelrail.noise, contact_filter, roughness_spectra,
cnossos, noise_sweep): each formula against a closed form or a second
method.

  - Hertz patch: the circle a^3 = 3 P R / (4 E*) when the curvatures are
    equal (1e-9: a root of a smooth function); the linearised stiffness
    3 P / (2 delta) against a central difference of the load in the
    approach (1e-5: the difference's O(h^2) error at h = 1e-3).
  - Contact filters: 1 as ka -> 0; the 2D filter equals the 1D one as
    b -> 0 and as the roughness slope grows (1e-6, and 5e-3 at slope 4000); it never
    exceeds it.
  - A-weighting against IEC 61672-1's table at 100 Hz, 1 kHz, 10 kHz (0.1 dB:
    the table is rounded to 0.1 dB).
  - Vibration along the track: the exact int |v|^2 dx (Bloch) against the
    decay-rate estimate 2 * 4.343 |v0|^2 / DR from the EN 15461 grid, within
    0.6 dB away from the pinned-pinned bands (observed 0.52 dB, stiff pads at
    2 kHz) and 2 dB in
    them (1.6 dB: the estimate misses the variation within the bay).
  - The chain is linear: +10 dB of roughness gives +10 dB everywhere, and the
    transfer functions L_H do not depend on the roughness or on the speed
    (1e-9 dB).
  - A wheel mode far above the bands leaves the rigid wheel's result.
"""
import json

import numpy as np
import pytest

import wheelrail as wr
from wheelrail import cnossos, contact_filter as C, errors, noise as N
from wheelrail.roughness_spectra import RoughnessSpectrum

FAST = N.NoiseSettings(lines=2, positions=2)


def test_hertz_circle_and_stiffness():
    p = C.hertz_patch(50e3, 0.3, 0.3)
    es = C.E_STEEL / (2 * (1 - C.NU_STEEL ** 2))
    assert p.a == pytest.approx((3 * 50e3 * 0.3 / (4 * es)) ** (1 / 3), rel=1e-9)
    assert p.a == p.b
    q = C.hertz_patch(70e3, 0.46, 0.3)
    assert q.a > q.b                                           # longer along the track
    h = 1e-3
    lo, hi = C.hertz_patch(70e3 * (1 - h), 0.46, 0.3), C.hertz_patch(70e3 * (1 + h), 0.46, 0.3)
    assert q.stiffness == pytest.approx(2 * h * 70e3 / (hi.delta - lo.delta), rel=1e-5)


def test_filter_limits():
    k = np.array([1e-3, 10.0, 300.0, 1000.0, 3000.0])
    a, b = 0.006, 0.004
    assert C.filter_1d(k[:1], a)[0] == pytest.approx(1.0, abs=1e-9)
    assert C.filter_2d(k[:1], a, b)[0] == pytest.approx(1.0, abs=1e-9)
    assert np.allclose(C.filter_2d(k, a, 1e-9), C.filter_1d(k, a), rtol=1e-6, atol=1e-12)
    # the lateral spread of the weight shrinks as 1/slope: 2e-3 near a null at slope 4000
    assert np.allclose(C.filter_2d(k, a, b, slope=4000.0), C.filter_1d(k, a), rtol=5e-3, atol=1e-9)
    assert np.all(C.filter_2d(k, a, b) <= C.filter_1d(k, a) + 1e-12)
    lam, a3 = C.cnossos_filter(50, 920)
    assert len(lam) == len(a3) == 35 and lam[0] == pytest.approx(2.0, rel=0.01)  # nominal 2000 mm
    with pytest.raises(errors.WrValueError, match="load, diameter"):
        C.cnossos_filter(70, 920)


def test_a_weighting():
    assert N.a_weighting([100.0, 1000.0, 10000.0]) == pytest.approx([-19.1, 0.0, -2.5], abs=0.1)


@pytest.mark.parametrize("pad,dampers", [("stiff", False), ("soft", True)])
def test_integral_against_decay_rate_estimate(pad, dampers):
    t = wr.Track.paper(pad, dampers=dampers)
    dr = t.decay_rate(lines_per_band=16)
    lines = N._lines(dr.band_hz, 16)
    g, rail, _ = N.track_energy(t, lines, [dr.accelerometer_m])
    w4 = (2 * np.pi * lines) ** 4                              # accelerance, as EN 15461
    e0 = (w4 * np.abs(g[:, 0]) ** 2).reshape(-1, 16).sum(1)
    ei = (w4 * rail[:, 0]).reshape(-1, 16).sum(1)
    diff = 10 * np.log10(2 * 4.3429448190325 * e0 / dr.decay_rate_db_per_m / ei)
    pp = (dr.band_hz >= 800) & (dr.band_hz <= 1600)
    assert np.all(np.abs(diff[~pp]) < 0.6), diff
    assert np.all(np.abs(diff) < 2.0), diff


def test_linearity_and_transfer_functions():
    t = wr.Track.paper("soft")
    iso = RoughnessSpectrum.iso3095()
    up = RoughnessSpectrum(iso.wavelengths, tuple(v + 10 for v in iso.levels))
    a = N.rolling_noise(t, roughness=iso, settings=FAST)
    b = N.rolling_noise(t, roughness=up, settings=FAST)
    c = N.rolling_noise(t, roughness=iso, speed=40.0, settings=FAST)
    for name in ("lw_rail", "lw_sleeper", "lw_wheel", "lp_eq"):
        assert np.allclose(getattr(b, name) - getattr(a, name), 10.0, atol=1e-9)
    assert np.allclose(a.lh_track, b.lh_track, atol=1e-9)
    assert np.allclose(a.lh_track, c.lh_track, atol=1e-9)
    assert np.allclose(a.lh_vehicle, c.lh_vehicle, atol=1e-9)


def test_wheel_modes_and_rigid_limit():
    t = wr.Track.paper("stiff")
    rigid = N.rolling_noise(t, N.WheelModel(), settings=FAST)
    far = N.rolling_noise(t, N.WheelModel(modes=((1e6, 1e3, 0.01),)), settings=FAST)
    assert np.allclose(rigid.lw_total, far.lw_total, atol=1e-3)
    mode = N.rolling_noise(t, N.WheelModel(modes=((1500.0, 100.0, 1e-3),)), settings=FAST)
    assert not np.allclose(rigid.lw_wheel, mode.lw_wheel, atol=1.0)
    with pytest.raises(errors.WrValueError, match="modes\\[0\\]"):
        N.WheelModel(modes=((100.0, -1.0, 0.1),))


def test_dampers_reduce_rail_noise_and_outputs(tmp_path):
    a = N.rolling_noise(wr.Track.paper("soft"), settings=FAST)
    b = N.rolling_noise(wr.Track.paper("soft", dampers=True), settings=FAST)
    red = N.reduction(a, b)
    assert red["rail_a"] > 1.0 and red["total_a"] > 1.0
    a.to_csv(tmp_path / "n.csv")
    rows = (tmp_path / "n.csv").read_text().splitlines()
    assert len(rows) == 25 and rows[0].startswith("freq (Hz)")
    a.to_json(tmp_path / "n.json")
    d = json.loads((tmp_path / "n.json").read_text())
    assert d["totals"]["lw_total_a"] == pytest.approx(a.lw_total_a)
    cnossos.write_json(tmp_path / "c.json", {"soft": a, "soft+dampers": b})
    c = json.loads((tmp_path / "c.json").read_text())
    spec = c["Track"]["TrackTransfer"]["100"]["Spectre"]
    assert len(spec) == 24 and spec[10] == pytest.approx(a.lh_track[10], abs=0.005)
    cnossos.write_csv(tmp_path / "c.csv", {"soft": a})
    assert all(len(v) == 24 for v in cnossos.DIRECTIVE_TRACKS.values())


def test_roughness_spectra(tmp_path):
    iso = RoughnessSpectrum.iso3095()
    assert iso.wavelengths[0] == pytest.approx(0.4, rel=0.01) and iso.levels[0] == 17.1
    assert iso.at([10.0])[0] == 17.1                           # held beyond the ends
    p = tmp_path / "r.csv"
    p.write_text("wavelength_mm,level_db\n100,5\n10,-5\n")
    r = RoughnessSpectrum.from_csv(p)
    assert r.at([10 ** -1.5])[0] == pytest.approx(0.0, abs=1e-12)  # linear in lg lambda
    p.write_text("lambda,level\n1,2\n")
    with pytest.raises(errors.WrValueError, match="wavelength_m"):
        RoughnessSpectrum.from_csv(p)
    with pytest.raises(errors.WrValueError, match="repeated"):
        RoughnessSpectrum((0.1, 0.1), (1.0, 2.0))


def test_bad_arguments():
    t = wr.Track.paper()
    with pytest.raises(errors.WrValueError, match="speed"):
        N.rolling_noise(t, speed=-1.0)
    with pytest.raises(errors.WrValueError, match="axles"):
        N.rolling_noise(t, axles=0)
    with pytest.raises(errors.WrValueError, match="contact_filter"):
        N.NoiseSettings(contact_filter="3d")
    with pytest.raises(errors.WrValueError, match="lines"):
        N.NoiseSettings(lines=0)
    with pytest.raises(errors.WrValueError, match="track"):
        N.rolling_noise("track")
    with pytest.raises(errors.WrValueError, match="ground_y = 0.1"):
        N.NoiseSettings(ground_y=0.1)
    with pytest.raises(errors.WrValueError, match="rail_panel"):
        N.NoiseSettings(rail_panel=0.0)


def test_sweep_matches_direct_runs():
    cases = [wr.NoiseCase(wr.TrackSpec.paper(pad), speed=v, settings=FAST)
             for pad in ("stiff", "soft") for v in (40.0, 60.0)]
    res = wr.sweep(cases, workers=1)
    import concurrent.futures as cf
    with cf.ThreadPoolExecutor(2) as ex:                         # another executor, other chunks
        pooled = wr.sweep(cases, executor=ex)
    procs = wr.sweep(cases, workers=2)                           # a process pool
    for c, r, q, p in zip(cases, res, pooled, procs):
        d = c.run()
        assert np.array_equal(r.lw_total, d.lw_total)
        assert np.array_equal(q.lh_track, d.lh_track)
        assert np.array_equal(p.lw_total, d.lw_total)


def test_cli_noise_writes_csv_png_and_json(cli, tmp_path):
    out = tmp_path / "n.csv"
    r = cli("noise", "--pad", "soft", "--speed", "40", "-o", out, "--cnossos-json", tmp_path / "c.json")
    assert r.returncode == 0, r.stderr
    rows = out.read_text().splitlines()
    assert rows[0].startswith("freq (Hz)") and len(rows) == 25
    assert (tmp_path / "n.png").stat().st_size > 1000
    d = json.loads((tmp_path / "c.json").read_text())
    assert len(d["Track"]["TrackTransfer"]["100"]["Spectre"]) == 24


@pytest.mark.parametrize("args", [["noise", "--speed", "-3"], ["noise", "--filter", "3d"],
                                  ["noise", "--axles", "0"]])
def test_cli_noise_refuses(cli_refuses, args):
    cli_refuses(*args)
