"""Defaults and presets come from the C library once (wheelrail.defaults,
wr_track_config_paper, wr_finite_config_periodic).  These tests restate the
publication's Table 1 as an independent check that nothing changed on the
way, and that the Python signatures show the C values."""
import inspect

import pytest

import wheelrail as wr
from wheelrail import defaults
from wheelrail.finite import fill_periodic
from wheelrail.roughness import RoughnessConfig


def test_python_defaults_are_the_c_defaults():
    assert wr.Rail() == wr.Rail(E=210e9, G=81e9, rho=7850.0, area=62.92e-4,
                                second_moment=18.16e-6, kappa=0.40, eta=0.01)
    assert wr.Wheel() == wr.Wheel(mass=800.0, hertz=118.6e9, load=70e3)
    assert RoughnessConfig() == RoughnessConfig(6.04e-8, 3.1e-8, 3.82, 1.777, 352.988, 0.001, 1)
    k = inspect.signature(wr.Kernel).parameters
    assert (k["speed"].default, k["step"].default, k["memory"].default, k["f_max"].default) == \
        (60.0, 0.002, 0.1, 15000.0)
    g = inspect.signature(wr.Green).parameters
    assert (g["period"].default, g["f_max"].default) == (0.5, 20000.0)
    assert inspect.signature(wr.Roughness.sampler).parameters["step"].default == 0.002
    c = wr.Case({"pad": "stiff"})
    assert (c.speed, c.step, c.memory, c.f_max, c.wheel_mass, c.hertz, c.load) == \
        (60.0, 0.002, 0.1, 15000.0, 800.0, 118.6e9, 70e3)


def test_config_reads_any_c_init_function():
    assert defaults.config("wr_roughness_sampler_config")["step"] == 0.002
    assert defaults.config("wr_grid_config") == defaults.GRID
    assert defaults.config("wr_kernel_config") is not defaults.KERNEL  # a new dict each time


@pytest.mark.parametrize("pad,k_pad", [("stiff", 300e6), ("soft", 60e6)])
@pytest.mark.parametrize("bay", [0.544, 0.594, 0.6137])
def test_paper_tracks_are_table_1(pad, k_pad, bay):
    t = wr.Track.paper(pad=pad, bay=bay, dampers=True)
    assert t.rail == wr.Rail() and t.bay == bay
    assert t.attachments == (wr.Attachment.sleeper(0.0, k_pad, 0.30, 131.0, 40e6, 0.60),
                             wr.Attachment.damper(0.5 * bay, 50.62e6, 0.35, 3.650, 5.617e6,
                                                  0.25, 3.514))
    assert wr.Track.paper(pad=pad, bay=bay).attachments == t.attachments[:1]


@pytest.mark.parametrize("bay", [0, -0.5, float("nan")])
def test_paper_refuses_a_bad_bay(bay):
    with pytest.raises(wr.WrValueError, match="bay"):
        wr.Track.paper(bay=bay)


def test_fill_periodic_places_the_cells_in_the_tracks_coordinates():
    t = wr.Track.paper(dampers=True, bay=0.594)
    atts = fill_periodic(t, 5, -2)
    want = [a.with_x((-2 + i) * t.bay + a.x) for i in range(5) for a in t.attachments]
    assert atts == want


@pytest.mark.parametrize("first,n", [(2**31, 1), (-2**31 - 1, 1), (2**31 - 2, 2), (0, 2**31)])
def test_fill_periodic_refuses_cells_beyond_c_int(first, n):
    with pytest.raises(wr.WrValueError):
        fill_periodic(wr.Track.paper(), n, first)
