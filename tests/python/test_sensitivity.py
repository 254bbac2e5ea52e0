"""wr.sensitivity: elasticities against exact scaling laws of the model,
the half-step check, parameter addressing and bad input."""
import math

import numpy as np
import pytest

import wheelrail as wr
from wheelrail import params as P

FREQS = ["resonance1.f_hz", "antiresonance1.f_hz", "resonance2.f_hz", "pinned_pinned.f_hz"]
LEVELS = ["resonance1.level", "antiresonance1.level", "pinned_pinned.level"]
MASSES = ["rail.rho", "sleeper.m_sleeper", "damper.m1", "damper.m2"]
STIFFNESSES = ["rail.E", "rail.G", "sleeper.k_pad", "sleeper.k_ballast", "damper.k1", "damper.k2"]


@pytest.fixture(scope="module")
def damped():
    return wr.Track.paper("stiff", 0.544, dampers=True)


@pytest.fixture(scope="module")
def scaling(damped):
    return wr.sensitivity(damped, FREQS + LEVELS, MASSES + STIFFNESSES, workers=1)


def _sum(s, q, names):
    i = s.quantities.index(q)
    return sum(s.elasticity[i, s.params.index(n)] for n in names)


def test_mass_scaling(scaling):
    # Multiplying every mass (rail density, sleeper, damper masses) by c with
    # the stiffnesses and loss factors fixed (hysteretic damping does not
    # depend on frequency) maps the model onto itself at f / sqrt(c) with the
    # same receptance: frequency elasticities sum to -1/2, levels to 0.
    # Tolerance 1e-5: the O(h^2) error of each term, ~1e-6 measured.
    for q in FREQS:
        assert _sum(scaling, q, MASSES) == pytest.approx(-0.5, abs=1e-5), q
    for q in LEVELS:
        assert _sum(scaling, q, MASSES) == pytest.approx(0.0, abs=1e-5), q


def test_stiffness_scaling(scaling):
    # Every stiffness times c: frequencies times sqrt(c), receptance / c.
    for q in FREQS:
        assert _sum(scaling, q, STIFFNESSES) == pytest.approx(0.5, abs=1e-5), q
    for q in LEVELS:
        assert _sum(scaling, q, STIFFNESSES) == pytest.approx(-1.0, abs=1e-5), q


def test_winkler_limit():
    # A rail on closely spaced grounded springs is a beam on a Winkler
    # foundation of modulus s = k/bay; its point receptance
    # G = 1/(8 EI beta^3), 4 EI beta^4 = s(1 + i eta) - m' w^2, peaks exactly at
    # w^2 = s/m' whatever EI: f = sqrt(s/m')/2pi, elasticities +1/2 in k,
    # -1/2 in rho, 0 in E.  Discrete springs (O(b^2)) and the Timoshenko
    # terms shift these by ~1e-4 (measured 4e-4 on f, 1.2e-4 on E's).
    t = wr.Track(wr.Rail(), 0.05, [wr.Attachment.spring(0.0, 1e8 * 0.05, 0.1)])
    f0 = math.sqrt(1e8 / (7850.0 * 62.92e-4)) / (2 * math.pi)
    s = wr.sensitivity(t, ["resonance1.f_hz"], ["spring.k", "rail.rho", "rail.E"], workers=1,
                       features={"fmin": 20.0, "fmax": 900.0})
    assert s.values[0] == pytest.approx(f0, rel=2e-3)
    assert s.elasticity[0] == pytest.approx([0.5, -0.5, 0.0], abs=1e-3)
    assert s.converged.all()


def test_half_step_check_and_parallel(damped):
    q = ["pinned_pinned.f_hz", "decay_rate@1000"]
    s1 = wr.sensitivity(damped, q, ["sleeper.k_pad", "bay"], workers=1)
    s2 = wr.sensitivity(damped, q, ["sleeper.k_pad", "bay"], workers=2)
    assert np.array_equal(s1.elasticity, s2.elasticity)  # the sweep is deterministic
    # the pinned-pinned frequency is smooth in both: the two steps agree
    assert s1.converged[0].all()
    # the decay rate's measuring grid is the bay: moving it is no smooth
    # change, and the half-step check says so
    assert not s1.converged[1, 1]
    assert s1.error[1, 1] > 0.01


def test_without_the_check(damped):
    # check=False runs the h step only: the same elasticities bit for bit,
    # nothing claimed about their convergence
    q = ["pinned_pinned.f_hz", "decay_rate@1000"]
    full = wr.sensitivity(damped, q, ["sleeper.k_pad", "bay"], workers=1)
    bare = wr.sensitivity(damped, q, ["sleeper.k_pad", "bay"], workers=1, check=False)
    assert np.array_equal(full.elasticity, bare.elasticity)
    assert np.isnan(bare.check).all() and np.isnan(bare.error).all()
    assert not bare.converged.any()
    with pytest.raises(wr.WrValueError, match="check = 1"):
        wr.sensitivity(damped, q, ["bay"], workers=1, check=1)


def test_run_quantities(damped):
    case = dict(speed=60, length=20 * 0.544, memory=0.04, f_max=3000, step=0.004)
    s = wr.sensitivity(damped, ["mean:contact_force", "harmonic1", "attenuation:contact_force@1000"],
                       ["wheel.load", "sleeper.k_pad"], case=case, workers=1)
    # the mean contact force is the load (short run: its first bays keep a
    # transient of ~0.2 % of the load, hence 5e-3)
    assert s.elasticity[0, 0] == pytest.approx(1.0, abs=5e-3)
    assert abs(s.elasticity[0, 1]) < 5e-3
    assert s.converged.all()
    assert s.values[0] == pytest.approx(70e3, rel=5e-3)


def test_csv_and_heatmap(damped, tmp_path):
    s = wr.sensitivity(damped, ["pinned_pinned.f_hz"], ["rail.rho", "bay"], workers=1)
    lines = s.to_csv().splitlines()
    assert lines[0].startswith("quantity,parameter,elasticity")
    q, p, e = lines[1].split(",")[:3]
    assert (q, p) == ("pinned_pinned.f_hz", "rail.rho")
    assert float(e) == pytest.approx(s.elasticity[0, 0], rel=1e-5)
    s.heatmap(tmp_path / "h.png")
    assert (tmp_path / "h.png").read_bytes()[:4] == b"\x89PNG"


def test_parameter_names(damped):
    assert P.parse("k_pad", damped).name == "sleeper.k_pad"
    assert P.parse("damper[0].m1", damped).name == "damper[0].m1"
    t2, _ = P.apply(damped, [(P.parse("bay", damped), 1.1)])
    assert t2.bay == pytest.approx(0.5984)
    assert [a.x for a in t2.attachments] == pytest.approx([0.0, 0.2992])  # damper stays mid-bay
    t3, wheel = P.apply(damped, [(P.parse("k_pad", damped), 2.0), (P.parse("wheel.mass", damped), 2.0)],
                        {"wheel_mass": 800.0})
    assert t3.attachments[0].get("k_pad") == 600e6 and wheel["wheel_mass"] == 1600.0
    names = P.names_of(damped)
    assert "damper.eta2" in names and "rail.kappa" in names and "wheel.hertz" in names


@pytest.mark.parametrize("quantity,param,match", [
    ("resonance0.f_hz", "bay", "quantity 'resonance0.f_hz'"),
    ("decay_rate@-5", "bay", "band '-5'"),
    ("rms:force", "bay", "signal 'force'"),
    ("pinned_pinned.f_hz", "k1", "no attachment of the track has it"),
    ("pinned_pinned.f_hz", "rail.young", "rail parameters are"),
    ("pinned_pinned.f_hz", "damper.k_pad", "damper parameters are"),
    ("pinned_pinned.f_hz", "sleeper[3].k_pad", "has 1 sleeper"),
    ("attenuation:contact_force@1000", "bay", "need a track with dampers"),
])
def test_bad_names(quantity, param, match):
    with pytest.raises(wr.WrValueError, match=match.replace("[", r"\[")):
        wr.sensitivity(wr.Track.paper("stiff", 0.544), [quantity], [param], workers=1)


def test_bad_step():
    t = wr.Track.paper("stiff", 0.544)
    with pytest.raises(wr.WrValueError, match="step = 0.5"):
        wr.sensitivity(t, ["pinned_pinned.f_hz"], ["bay"], step=0.5, workers=1)
    with pytest.raises(wr.WrValueError, match="step"):
        wr.sensitivity(t, ["pinned_pinned.f_hz"], ["bay"], step=-0.01, workers=1)


def test_base_runs_are_reused_with_the_same_numbers(damped):
    """A base-point run made elsewhere (here: the same wr.Case run by
    wr.sweep) gives the elasticities of the run made by sensitivity itself;
    a bad base_runs is refused by name."""
    plain = wr.Track.paper("stiff", 0.544)
    case = dict(speed=60, length=10 * 0.544, memory=0.03, f_max=2500, step=0.008)
    s0 = wr.sensitivity(plain, ["harmonic1"], ["sleeper.k_pad"], case=case, workers=1)
    base = wr.sweep([wr.Case(wr.TrackSpec.of(plain), kind="smooth", **case)], workers=1)[0]
    s1 = wr.sensitivity(plain, ["harmonic1"], ["sleeper.k_pad"], case=case, workers=1,
                        base_runs={"smooth": base})
    assert np.array_equal(s0.elasticity, s1.elasticity) and np.array_equal(s0.values, s1.values)
    with pytest.raises(wr.WrValueError, match="base_runs: key 'smoth'"):
        wr.sensitivity(plain, ["harmonic1"], ["sleeper.k_pad"], case=case, workers=1,
                       base_runs={"smoth": base})
    with pytest.raises(wr.WrValueError, match="base_runs"):
        wr.sensitivity(plain, ["harmonic1"], ["sleeper.k_pad"], case=case, workers=1,
                       base_runs=[base])
