"""wr.fit_damping and `wheelrail fit-damping`: a known law recovered from
synthetic noisy data within 3 sigma of its own uncertainty, passive by
construction, the TOML usable in a track file, and the error paths."""
import numpy as np
import pytest

import wheelrail as wr
from wheelrail.damping_fit import prony_times
from wheelrail.laws import Law

F = np.geomspace(5.0, 2000.0, 40)   # an EN 13146-9-like sweep, 5 Hz - 2 kHz
NOISE = 0.01                        # 1 % complex Gaussian scatter


def noisy(K, seed):
    rng = np.random.default_rng(seed)
    return K * (1 + NOISE * (rng.normal(size=K.size) + 1j * rng.normal(size=K.size)))


def test_a_known_prony_law_is_recovered_within_three_sigma():
    tau = prony_times(F, 3)
    k0, kj = 1e8, np.array([3e7, 5e7, 2e7])
    K = Law.prony(kj, tau).stiffness(k0, F)
    # 20 seeds: the largest |error| / sigma was 2.2 (measured); 3 sigma for each
    # parameter in every realisation is the claim
    for seed in range(20):
        fit = wr.fit_damping(F, noisy(K, seed), law="prony", branches=3)
        for name, want in zip(("k", "k_branch_0", "k_branch_1", "k_branch_2"), (k0, *kj)):
            assert abs(fit.values[name] - want) <= 3 * fit.sigma[name], (seed, name, fit.values)
        # the residuals are the noise: RMS ~ NOISE (the fit takes 4 of 80 dof)
        assert 0.7 * NOISE < fit.rms < 1.3 * NOISE
    assert fit.law.name == "prony" and np.allclose([t for _, t in fit.law.branches], tau)
    # passive: non-negative strengths, so Im K >= 0 at every frequency
    assert all(k >= 0 for k, _ in fit.law.branches)
    assert np.all(fit.stiffness(np.geomspace(0.1, 1e5, 200)).imag >= 0)


@pytest.mark.parametrize("law,true,names", [
    ("zener", Law.zener(3e8, 1e-3, 0.4), {"k": 1e8, "k_inf": 3e8, "tau": 1e-3, "alpha": 0.4}),
    ("viscous", Law.viscous(2e4), {"k": 1e8, "c": 2e4})])
def test_zener_and_viscous_are_recovered_by_bounded_least_squares(law, true, names):
    fit = wr.fit_damping(F, noisy(true.stiffness(1e8, F), 7), law=law)
    for n, want in names.items():
        assert abs(fit.values[n] - want) <= 3 * fit.sigma[n], (n, fit.values, fit.sigma)
    assert fit.law.name == law


def test_a_hysteretic_pad_gets_a_passive_prony_law_with_a_lower_static_stiffness():
    """The publication's soft pad, k(1 + 0.25 i) with no frequency
    dependence, is not a causal law: the fit stays passive, and its static
    stiffness falls below k, and it cannot match a constant K (Kramers-Kronig:
    a loss over the band needs stiffening with frequency): measured 11 % RMS
    over 5 Hz - 2 kHz with 6 branches, where a causal law's data fit to the
    noise (1 %, above)."""
    K = np.full(F.size, 60e6 * (1 + 0.25j))
    fit = wr.fit_damping(F, K, law="prony", branches=6)
    assert fit.k < 60e6 and all(k >= 0 for k, _ in fit.law.branches)
    assert 0.05 < fit.rms < 0.2


@pytest.mark.parametrize("f,K,msg", [
    ([1.0, 2.0, np.nan], [1e8, 1e8, 1e8], r"f_hz\[2\] = nan"),
    ([1.0, 2.0, 3.0], [1e8, np.inf, 1e8], r"K\[1\] = \(?inf"),
    ([-1.0, 2.0, 3.0, 4.0], [1e8] * 4, r"f_hz\[0\] = -1.0 Hz: frequencies must be positive"),
    ([1.0, 2.0], [1e8, 1e8], "too few"),
    ([1.0, 1.0, 3.0], [1e8] * 3, "distinct"),
    ([1.0, 2.0, 3.0], [1e8] * 2, "3 frequencies but 2")])
def test_bad_data_is_refused_naming_it(f, K, msg):
    with pytest.raises(wr.WrValueError, match=msg):
        wr.fit_damping(f, K, law="prony", branches=2)


def test_bad_arguments_are_refused():
    with pytest.raises(wr.WrValueError, match="law"):
        wr.fit_damping(F, np.ones(F.size), law="maxwell")
    with pytest.raises(wr.WrValueError, match="branches"):
        wr.fit_damping(F, np.ones(F.size), branches=0)


def test_the_command_line_writes_keys_a_track_file_reads(tmp_path, cli, cli_refuses):
    tau = prony_times(F, 3)
    K = noisy(Law.prony([3e7, 5e7, 2e7], tau).stiffness(1e8, F), 1)
    csv = tmp_path / "meas.csv"
    rows = "".join(f"{float(f)!r},{float(k.real)!r},{float(k.imag)!r}\n" for f, k in zip(F, K))
    csv.write_text("f_hz,k_real,k_imag\n" + rows)
    out = tmp_path / "law.toml"
    run = cli("fit-damping", csv, "--branches", 3, "-o", out)
    assert run.returncode == 0, run.stderr
    keys = out.read_text()
    assert 'law_pad = "prony"' in keys and "k_pad = " in keys
    track = ('[cell]\nbay = 0.6\n[[attachment]]\nkind = "sleeper"\nx = 0\n' + keys +
             'm_sleeper = 131\nk_ballast = 4e7\neta_ballast = 0.6\n')
    t = wr.trackfile.parse_track(track)
    fit = wr.fit_damping(F, K, branches=3)
    assert t.attachments[0].law("pad") == fit.law
    assert t.attachments[0].get("k_pad") == pytest.approx(fit.k, rel=1e-15)
    bad = tmp_path / "bad.csv"
    bad.write_text("f,k\n1,2\n")
    assert "expected f_hz,k_real,k_imag" in cli_refuses("fit-damping", bad)
    bad.write_text("f_hz,k_real,k_imag\n-1,1e8,0\n2,1e8,0\n3,1e8,0\n4,1e8,0\n5,1e8,0\n")
    assert "frequencies must be positive" in cli_refuses("fit-damping", bad)
