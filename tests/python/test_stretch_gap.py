"""The hanging sleeper with a gap (a unilateral ballast) from a layout file
and from Python: both readers take ballast_gap, the frequency-domain
methods refuse it, and the time-domain run reproduces its two linear
limits (gap 0 in compression: the intact sleeper; a gap that never closes:
no ballast force)."""
import numpy as np
import pytest

import wheelrail as wr
from wheelrail.finitefile import parse_layout
from wheelrail.stretch import Stretch

LAYOUT = """
[stretch]
bays = 20
first_bay = -10

[[modify]]
at = 0.0
ballast_gap = {gap}
"""


@pytest.fixture(scope="module")
def track():
    return wr.Track.paper("soft", 0.6, damping="causal")


def _static_ballast(layout):
    run = Stretch(layout, dt=5e-5, f_max=2000, element=0.03, buffer=10.0, wheels=[{"x0": 0.0}])
    return run.supports()


def test_layout_reader_takes_the_gap(track):
    lay = parse_layout(LAYOUT.format(gap=1e-3), track=track)
    assert lay.ballast_gaps == ((0.0, 1e-3),)
    with pytest.raises(wr.WrValueError, match="ballast_gap"):
        lay.receptance(0.0, 0.0, 100.0)
    extra = parse_layout("""
[stretch]
x_start = 0.0
x_end = 3.0
[[attachment]]
kind = "sleeper"
x = 1.5
k_pad = 1e8
eta_pad = 0.0
m_sleeper = 131.0
k_ballast = 4e7
eta_ballast = 0.0
ballast_gap = 2e-3
""")
    assert extra.ballast_gaps == ((1.5, 2e-3),)


def test_layout_reader_refusals(track):
    with pytest.raises(wr.WrValueError, match="must be >= 0"):
        parse_layout(LAYOUT.format(gap=-1e-3), track=track)
    with pytest.raises(wr.WrValueError, match="expected a number"):
        parse_layout(LAYOUT.format(gap='"x"'), track=track)
    damped = wr.Track.paper("soft", 0.6, dampers=True, damping="causal")
    text = LAYOUT.format(gap=1e-3).replace("at = 0.0", "at = 0.3")
    with pytest.raises(wr.WrValueError, match="has no ballast"):
        parse_layout(text, track=damped)


def test_time_domain_limits(track):
    intact = wr.FiniteTrack.from_periodic(track, 20, first_bay=-10)
    zero = parse_layout(LAYOUT.format(gap=0.0), track=track)
    huge = parse_layout(LAYOUT.format(gap=1.0), track=track)
    a, b, c = (_static_ballast(x) for x in (intact, zero, huge))
    mid = int(np.argmin(abs(a["x"])))
    # the wheel over the sleeper keeps it in compression: the bilateral case
    assert b["ballast_force"][mid] == pytest.approx(a["ballast_force"][mid], rel=1e-9)
    assert c["ballast_force"][mid] == 0.0
    assert c["ballast_force"][mid + 1] > a["ballast_force"][mid + 1]



def test_gap_with_other_changes_and_with_remove(track):
    text = LAYOUT.format(gap=1e-3) + "k_pad = 2e8\n"
    lay = parse_layout(text, track=track)
    assert lay.ballast_gaps == ((0.0, 1e-3),)
    mid = [a for a in lay.attachments if a.x == 0.0][0]
    assert dict(mid.params)["k_pad"] == 2e8
    with pytest.raises(wr.WrValueError, match="remove = true cannot be combined"):
        parse_layout(LAYOUT.format(gap=1e-3) + "remove = true\n", track=track)
