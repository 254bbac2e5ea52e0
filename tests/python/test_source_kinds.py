"""The source table read from libwr: every kind has a class, a defect-file
type and (when its values are numbers) a command-line option, with no
Python written for it; the classes built from the table sample what the C
kind gives and refuse values outside its limits naming them."""
import math

import numpy as np
import pytest

import wheelrail as wr
from wheelrail import sourcekinds, train
from wheelrail.cli.defect_options import _listed_kinds, _option
from wheelrail.defectfile import SOURCE_TYPES, parse_defects

RUN = ("run", "--bay", "0.6", "--speed", "20", "--length", "0.6", "--memory", "0.05")


def test_every_kind_has_a_class_a_file_type_and_limits():
    names = [k.name for k in sourcekinds.KINDS]
    assert names[:5] == ["flat", "joint", "step", "dip", "measured"]  # the wr_source_kind enum
    assert {"corrugation", "wheel_polygon"} <= set(names)
    for k in sourcekinds.KINDS:
        cls = wr.defects.CLASSES[k.name]
        assert cls.kind is k and SOURCE_TYPES[k.name][0] is cls
        assert getattr(wr, cls.__name__) is cls and cls.__name__ in wr.__all__
        for p in k.params:
            assert p.unit and p.reason and p.lo < p.hi, (k.name, p)
    # every kind whose values are numbers has its option (more kinds may follow)
    options = [_option(k) for k in _listed_kinds()]
    assert {"joint", "rail-step", "dip", "corrugation", "wheel-polygon"} <= set(options)
    assert "flat" not in options and "measured" not in options


def test_corrugation_samples_the_c_kind_and_rolls():
    a, lam = 3e-5, 0.05
    c = wr.Corrugation(a, lam, 10, position=1.0)
    u = np.linspace(0, 0.5, 501)
    assert np.allclose(c.sample(1.0, 501, 0.001), a * np.sin(2 * np.pi * u / lam), rtol=0,
                       atol=1e-17)
    assert c.extent == (1.0, pytest.approx(1.5, abs=1e-15)) and not c.on_wheel
    # a short wavelength is bridged by the wheel (the contact filter): the
    # rolled peak-to-peak is smaller than the raw 2a, the crests kept
    short = wr.Corrugation(1e-4, 0.02, 20, position=0.0, rolled=True)
    z = short.sample(0.0, 4001, 1e-4)
    assert z.min() == pytest.approx(-1e-4, abs=1e-12) and z.max() < 0.5 * 1e-4
    assert short.for_wheel(wr.Wheel(radius=0.3)).effective_radius == 0.3


def test_polygon_rides_on_the_wheel():
    p = wr.WheelPolygon(8, 1e-4)
    assert p.on_wheel and p.needs_radius and p.period == pytest.approx(2 * math.pi * 0.46)
    q = p.for_wheel(wr.Wheel(radius=0.4))
    assert q.period == pytest.approx(2 * math.pi * 0.4) and q.order == 8
    assert train._on_wheel(wr.DippedJoint(0.01, 0.5) + q) and not train._on_wheel(wr.Corrugation(
        1e-5, 0.05, 2))


@pytest.mark.parametrize("make, needle", [
    (lambda: wr.Corrugation(2e-3, 0.05, 3),
     "corrugation: amplitude = 0.002 m: too large (at most 0.001 m"),
    (lambda: wr.Corrugation(1e-5, 0.05, 2.5), "corrugation: count = 2.5: must be a whole number"),
    (lambda: wr.Corrugation(1e-5, 0.05), "corrugation: missing count"),
    (lambda: wr.Corrugation(1e-5, 0.05, 3, 0.0, 1.0), "corrugation: 5 values given"),
    (lambda: wr.Corrugation(1e-5, 0.05, 3, pitch=1), "corrugation: unknown parameter 'pitch'"),
    (lambda: wr.Corrugation("x", 0.05, 3), "corrugation: amplitude"),
    (lambda: wr.WheelPolygon(8, 1e-4, rolled=True),
     "wheel_polygon: rolled = True: this kind is on the wheel"),
    (lambda: wr.WheelPolygon(20, 3e-4), "exceeds 0.1 radius"),
    (lambda: wr.WheelPolygon(8, 1e-4, position=2e8), "position = 2e+08 m: too large"),
])
def test_table_classes_refuse_naming_the_limit(make, needle):
    with pytest.raises(wr.WrValueError) as exc:
        make()
    assert needle in str(exc.value)


def test_defect_file_and_command_line_take_the_new_kinds(cli, tmp_path):
    text = ('[[source]]\ntype = "corrugation"\namplitude = 3e-5\nwavelength = 0.05\ncount = 4\n'
            'position = 0.1\n[[source]]\ntype = "wheel_polygon"\norder = 6\namplitude = 5e-5\n')
    total, _ = parse_defects(text)
    want = wr.Corrugation(3e-5, 0.05, 4, 0.1) + wr.WheelPolygon(6, 5e-5)
    assert np.array_equal(total.sample(0, 300, 0.002), want.sample(0, 300, 0.002))
    with pytest.raises(wr.WrValueError, match="source 1 \\(corrugation\\): unknown key 'pitch'"):
        parse_defects('[[source]]\ntype = "corrugation"\npitch = 1\n')
    (tmp_path / "d.toml").write_text(text)
    a = cli(*RUN, "--corrugation", "3e-5,0.05,4,0.1", "--wheel-polygon", "6,5e-5,0",
            "-o", tmp_path / "a.csv")
    b = cli(*RUN, "--defects", tmp_path / "d.toml", "-o", tmp_path / "b.csv")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    assert (tmp_path / "a.csv").read_text() == (tmp_path / "b.csv").read_text()


def test_command_line_refuses_a_bad_corrugation(cli_refuses, tmp_path):
    line = cli_refuses(*RUN, "--corrugation", "3e-5,0.05", cwd=tmp_path)
    assert "expected 4 numbers AMPLITUDE,WAVELENGTH,COUNT,POSITION" in line
    line = cli_refuses(*RUN, "--corrugation", "3e-2,0.05,4,0", cwd=tmp_path)
    assert "corrugation: amplitude = 0.03 m: too large" in line
