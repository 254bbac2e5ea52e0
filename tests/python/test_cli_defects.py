"""Defects end to end: a small flat at moderate speed from Python, from the
command line and from a TOML defect file gives the same forces; defect
files and options refuse bad input (exit status 2, one line)."""
import json

import numpy as np
import pytest

import wheelrail as wr
from wheelrail.defectfile import load_defects, parse_defects

RUN = ("run", "--bay", "0.6", "--speed", "20", "--length", "1.2", "--memory", "0.05")


def _forces(path):
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    return data[:, 2], data[:, 5]


def test_python_cli_and_toml_agree(cli, tmp_path):
    res = wr.simulate(wr.Track.paper(pad="stiff", bay=0.6), speed=20.0, length=1.2, memory=0.05,
                      roughness=wr.WheelFlat(0.03, position=0.5) + wr.DippedJoint(0.01, 0.3, 0.9),
                      wheel=wr.Wheel(radius=0.45))
    a = cli(*RUN, "--wheel-radius", "0.45", "--flat-length", "0.03", "--flat-position", "0.5",
            "--joint", "0.01,0.3,0.9", "-o", tmp_path / "a.csv")
    assert a.returncode == 0, a.stderr
    toml = tmp_path / "d.toml"
    toml.write_text('wheel_radius = 0.45\n[[source]]\ntype = "flat"\nlength = 0.03\nposition = 0.5\n'
                    '[[source]]\ntype = "joint"\nangle = 0.01\nlength = 0.3\nposition = 0.9\n')
    b = cli(*RUN, "--defects", toml, "-o", tmp_path / "b.csv")
    assert b.returncode == 0, b.stderr
    qa, ra = _forces(tmp_path / "a.csv")
    qb, rb = _forces(tmp_path / "b.csv")
    assert (tmp_path / "a.csv").read_text() == (tmp_path / "b.csv").read_text()
    # the CSV keeps 11 significant digits
    assert np.allclose(qa, res.contact_force, rtol=1e-10, atol=1e-6)
    assert np.allclose(ra, res.roughness, rtol=1e-10, atol=1e-18)
    summary = json.loads(a.stdout)
    assert summary["impact"]["peak_force"] == pytest.approx(res.contact_force.max(), rel=1e-12)
    assert summary["wheel_radius_m"] == 0.45
    assert summary["impact_times_s"] == pytest.approx([e.time for e in res.impacts()])


def test_defect_file_every_type(tmp_path):
    (tmp_path / "w.csv").write_text("x,z\n0,0\n1,0.01\n2,0\n")
    (tmp_path / "d.toml").write_text(
        '[[source]]\ntype = "flat"\nlength = 0.05\nshape = "rounded"\nrounded_length = 0.1\n'
        '[[source]]\ntype = "step"\nheight = 0.001\nposition = 5.0\nrolled = false\n'
        '[[source]]\ntype = "dip"\ndepth = 1e-4\nlength = 0.04\nposition = 7.0\nrolled = true\n'
        '[[source]]\ntype = "measured"\nfile = "w.csv"\nunit = "mm"\nmethod = "pchip"\n'
        'position = 10.0\n'
        '[[source]]\ntype = "roughness"\nseed = 3\n')
    total, radius = load_defects(tmp_path / "d.toml")
    assert radius is None
    kinds = [type(p).__name__ for p in total.parts]
    assert kinds == ["WheelFlat", "RailStep", "LocalDip", "MeasuredProfile", "Roughness"]
    assert total.parts[3].z[1] == pytest.approx(1e-5) and total.parts[4].seed == 3
    assert total.parts[2].rolled and not total.parts[1].rolled


@pytest.mark.parametrize("text, needle", [
    ('[[source]]\ntype = "flatt"\n', "source 1: type = 'flatt': expected one of"),
    ('[[source]]\ntype = "flat"\nlenght = 0.05\n', "source 1 (flat): unknown key 'lenght'"),
    ('[[source]]\ntype = "joint"\nangle = 0.01\n', "source 1 (joint): missing key 'length'"),
    ('[[source]]\ntype = "flat"\nlength = -0.05\n', "source 1 (flat): flat: length = -0.05 m"),
    ('[[source]]\ntype = "flat"\nlength = "big"\n', "flat: length = 'big': expected a number"),
    ('[[source]]\ntype = "flat"\nlength = nan\n', "flat: length = nan m: must be finite"),
    ('wheel_radius = 0\n[[source]]\ntype = "flat"\nlength = 0.05\n', "wheel_radius = 0.0 m"),
    ('wheels = 2\n', "unknown key 'wheels'"),
    ('', "no [[source]] tables"),
    ('[[source]\n', "not valid TOML"),
    ('[[source]]\ntype = "joint"\nangle = 0.01\nlength = 0.5\nposition = 1.0\n'
     '[[source]]\ntype = "joint"\nangle = 0.01\nlength = 0.5\nposition = 1.2\n', "sources overlap"),
    ('[[source]]\ntype = "measured"\nfile = "missing.csv"\n', "source 1 (measured): measured profile"),
])
def test_bad_defect_files(tmp_path, text, needle):
    with pytest.raises(wr.WrError) as exc:
        parse_defects(text, "d.toml", str(tmp_path))
    assert needle in str(exc.value) and "d.toml" in str(exc.value)


@pytest.mark.parametrize("extra, needle", [
    (("--flat-length", "-0.05"), "flat: length = -0.05 m: must be positive"),
    (("--flat-length", "1.0"), "flat: length = 1 m: too large (at most 0.3 m"),
    (("--wheel-radius", "0.12", "--flat-length", "0.25"),
     "must be shorter than the wheel diameter 2 radius = 0.24 m"),
    (("--flat-length", "0.05", "--flat-rounded-length", "0.1"), "needs --flat-shape rounded"),
    (("--joint", "0.01,0.5"), "--joint '0.01,0.5': expected 3 numbers ANGLE,LENGTH,POSITION"),
    (("--joint", "0.0,0.5,1.0"), "joint: angle = 0.0 rad: must be positive"),
    (("--rail-step", "0,1.0"), "step: height = 0 m: must be nonzero"),
    (("--dip", "a,b,c"), "--dip 'a,b,c': expected numbers DEPTH,LENGTH,POSITION"),
    (("--defects", "missing.toml"), "defect file missing.toml: No such file"),
    (("--measured", "missing.csv"), "measured profile missing.csv: No such file"),
    (("--wheel-radius", "-0.4", "--flat-length", "0.05"), "--wheel-radius -0.4: must be positive"),
])
def test_bad_options_exit_2(cli_refuses, tmp_path, extra, needle):
    assert needle in cli_refuses(*RUN, *extra, cwd=tmp_path)


def test_option_radius_reaches_the_sources(cli):
    # the option's radius reaches the flat (a chord too long for it is
    # refused above, naming its diameter)
    r = cli(*RUN, "--wheel-radius", "0.6", "--flat-length", "0.2", "--length", "0.01")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["wheel_radius_m"] == 0.6


def test_file_and_option_radius_must_agree(cli_refuses, tmp_path):
    (tmp_path / "d.toml").write_text('wheel_radius = 0.45\n[[source]]\ntype = "flat"\nlength = 0.03\n')
    line = cli_refuses(*RUN, "--defects", tmp_path / "d.toml", "--wheel-radius", "0.46")
    assert "--wheel-radius 0.46: the defect file" in line


def test_rolled_smooth_option(cli, tmp_path):
    # a squat sharper than the wheel: rolled over, its input is shallower
    args = (*RUN, "--length", "0.6", "--dip", "5e-4,0.04,0.3")
    a = cli(*args, "-o", tmp_path / "raw.csv")
    b = cli(*args, "--rolled-smooth", "-o", tmp_path / "rolled.csv")
    assert a.returncode == 0 and b.returncode == 0, (a.stderr, b.stderr)
    ra, rb = _forces(tmp_path / "raw.csv")[1], _forces(tmp_path / "rolled.csv")[1]
    assert ra.max() == pytest.approx(5e-4, rel=1e-6) and rb.max() < 0.9 * ra.max()
    want = wr.LocalDip(5e-4, 0.04, 0.3, rolled=True).sample(0.0, rb.size, 0.6 / rb.size)
    assert np.allclose(rb, want, rtol=1e-9, atol=1e-18)
