"""`wheelrail run --layout FILE` / `--finite-bays N`: the wheel over a
finite stretch in the time domain from the command line (cli/
stretch_options.py): the same numbers as wr.simulate on the layout and as
`wheelrail stretch`, the supports' envelopes, and every refusal as one
error line."""
from pathlib import Path

import numpy as np
import pytest

import wheelrail as wr

ROOT = Path(__file__).resolve().parents[2]
HANGING = ROOT / "examples" / "layouts" / "hanging_sleeper.toml"
# 40 m/s, 2 kHz, 1 m: a run of about a second (the automatic 8.5 cm elements)
FAST = ("--speed", "40", "--fmax", "2000", "--length", "1.0")
SOFT = ("--pad", "soft", "--bay", "0.6", "--damping", "causal")


def test_run_over_a_layout_is_wr_simulate_on_its_causal_twin(cli, tmp_path):
    out, sup = tmp_path / "q.csv", tmp_path / "s.csv"
    r = cli("run", "--damping", "causal", "--layout", HANGING, *FAST, "-o", out, "--supports", sup)
    assert r.returncode == 0, r.stderr
    header = out.read_text().splitlines()[0]
    assert header == ("t_s,x_m,contact_force_n,rail_displacement_m,wheel_displacement_m,"
                      "roughness_m")  # run's own columns
    q = np.loadtxt(out, delimiter=",", skiprows=1)
    layout = wr.FiniteTrack.from_toml(HANGING).causal_twin()
    res = wr.simulate(layout, speed=40.0, length=1.0, f_max=2000.0)
    assert q.shape == (500, 6)
    # the CSV's 11 significant digits
    assert np.allclose(q[:, 2], res.contact_force, rtol=1e-10, atol=0)
    assert np.allclose(q[:, 1], res.x, rtol=1e-10, atol=0)
    s = np.loadtxt(sup, delimiter=",", skiprows=1)
    assert s.shape == (len(layout.attachments), 7)
    assert np.allclose(s[:, 0], res.supports["x"])
    assert np.allclose(s[:, 3], res.supports["ballast_force"][0], rtol=1e-10, atol=1e-12)
    assert np.all(s[:, 1] >= s[:, 2]) and np.all(s[:, 5] >= s[:, 6])


def test_run_and_stretch_commands_are_one_model(cli, tmp_path):
    a, b = tmp_path / "run.csv", tmp_path / "stretch.csv"
    sa, sb = tmp_path / "run_s.csv", tmp_path / "stretch_s.csv"
    r1 = cli("run", *SOFT, "--finite-bays", "10", *FAST, "-o", a, "--supports", sa)
    r2 = cli("stretch", *SOFT, "--finite-bays", "10", "--speed", "40", "--f-max", "2000",
             "--distance", "1.0", "-o", b, "--supports", sb)
    assert r1.returncode == 0 and r2.returncode == 0, r1.stderr + r2.stderr
    qa = np.loadtxt(a, delimiter=",", skiprows=1)
    qb = np.loadtxt(b, delimiter=",", skiprows=1)
    assert np.array_equal(qa[:, 2], qb[:, 2])     # force, the same digits
    assert sa.read_text() == sb.read_text()        # the same envelope file


def test_a_vehicle_over_a_layout_is_wr_simulate_with_that_vehicle(cli, tmp_path):
    """--wheels N --spacing A over a stretch: the per-wheel CSV of a
    vehicle's run, the same numbers as wr.simulate with wr.Vehicle.wheels."""
    out = tmp_path / "q.csv"
    r = cli("run", *SOFT, "--finite-bays", "12", *FAST, "--wheels", "2", "--spacing", "1.8",
            "-o", out)
    assert r.returncode == 0, r.stderr
    header = out.read_text().splitlines()[0].split(",")
    assert header[:4] == ["t_s", "x_m", "contact_force_n_0", "contact_force_n_1"]
    q = np.loadtxt(out, delimiter=",", skiprows=1)
    track = wr.Track.paper("soft", 0.6).causal_twin()
    layout = wr.FiniteTrack.from_periodic(track, 12, first_bay=-6)
    res = wr.simulate(layout, vehicle=wr.Vehicle.wheels([0.0, 1.8]), speed=40.0, length=1.0,
                      f_max=2000.0)
    # the CSV's 10 significant digits
    assert np.allclose(q[:, 2:4], res.contact_force, rtol=1e-9, atol=0)


def test_summary_reports_the_supports_peaks(cli):
    import json
    r = cli("run", *SOFT, "--finite-bays", "10", *FAST, "--roughness", "paper")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["supports"] == 10 and s["dofs"] > 0
    # one wheel of 70 kN spread over a few sleepers: each carries a part
    assert 0.2 * 70e3 < s["ballast_force_max_n"] < 70e3
    assert s["roughness_rms_m"] > 0 and s["seed"] is not None


@pytest.mark.parametrize("args, words", [
    (("--layout", HANGING), ("--damping causal", "wr_law_constant_loss")),   # hysteretic
    (("--damping", "causal", "--layout", "/nonexistent/layout.toml"), ("layout.toml",)),
    (("--damping", "causal", "--layout", HANGING, "--finite-bays", "4"), ("exclusive",)),
    (("--damping", "causal", "--layout", HANGING, "--memory", "0.1"), ("--memory",)),
    (("--damping", "causal", "--layout", HANGING, "--wheels", "2", "--spacing", "30"),
     ("vehicle", "stay on the stretch")),                 # a vehicle longer than the stretch
    (("--damping", "causal", "--layout", HANGING, "--x0", "40"), ("x0",)),
    (("--damping", "causal", "--layout", HANGING, "--length", "30"), ("length",)),
    (("--x0", "1.0"), ("--layout",)),                      # a stretch option alone
    (("--supports", "s.csv"), ("--layout",)),
])
def test_refusals_are_one_line_naming_the_cause(cli_refuses, args, words):
    line = cli_refuses("run", *args)
    for w in words:
        assert w in line, line


def test_a_bad_layout_key_is_named(cli_refuses, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(HANGING.read_text().replace("first_bay = -10", "first_bays = -10"))
    line = cli_refuses("run", "--damping", "causal", "--layout", bad)
    assert "first_bays" in line


def test_causal_twin_of_a_layout_is_the_layout_of_the_causal_twin():
    """FiniteTrack.causal_twin (what --damping causal does to a layout file's
    own track) gives, spring by spring, the layout built from
    Track.causal_twin(), and keeps every position and end."""
    track = wr.Track.paper("stiff", 0.544, True)
    a = wr.FiniteTrack.from_periodic(track, 4, first_bay=-2).causal_twin()
    b = wr.FiniteTrack.from_periodic(track.causal_twin(), 4, first_bay=-2)
    assert a.attachments == b.attachments and a.rail == b.rail
    assert a.left.attachments == b.left.attachments and (a.x_start, a.x_end) == (b.x_start, b.x_end)
    assert a.causal_twin().attachments == a.attachments   # a causal layout stays as it is
