"""Random sleeper spacing from a seed in a layout ([[random_spacing]]):
deterministic, libwr's generator, the region's sleepers replaced, and the
refusals naming the key."""
import numpy as np
import pytest

import wheelrail as wr
from wheelrail.finite import random_spacing
from wheelrail.finitefile import parse_layout

LAYOUT = """
[stretch]
bays = 30
first_bay = -15

[[random_spacing]]
x_start = -3.0
x_end = 3.0
spacing = 0.6
spacing_std = {std}
seed = {seed}
"""


@pytest.fixture(scope="module")
def track():
    return wr.Track.paper("soft", 0.6, damping="causal")


def test_region_is_random_and_deterministic(track):
    a = parse_layout(LAYOUT.format(std=0.05, seed=3), track=track)
    b = parse_layout(LAYOUT.format(std=0.05, seed=3), track=track)
    c = parse_layout(LAYOUT.format(std=0.05, seed=4), track=track)
    xa = [s.x for s in a.attachments]
    assert xa == [s.x for s in b.attachments]
    assert xa != [s.x for s in c.attachments]
    inside = np.array([x for x in xa if -3.0 <= x < 3.0])
    np.testing.assert_array_equal(inside, random_spacing(-3.0, 3.0, 0.6, 0.05, 3))
    gaps = np.diff(xa)
    assert gaps.min() >= 0.6 - 3 * 0.05 - 1e-12
    assert len(a.attachments) == len(c.attachments) or abs(len(a.attachments) -
                                                           len(c.attachments)) <= 2
    # std 0: the regular sleepers again
    reg = parse_layout(LAYOUT.format(std=0.0, seed=3), track=track)
    plain = wr.FiniteTrack.from_periodic(track, 30, first_bay=-15)
    np.testing.assert_allclose([s.x for s in reg.attachments],
                               [s.x for s in plain.attachments], atol=1e-12)
    # the frequency-domain solver takes the layout
    assert np.isfinite(a.receptance(0.1, 0.1, 100.0)).all()


def test_refusals(track):
    with pytest.raises(wr.WrValueError, match="std = 0.3"):
        parse_layout(LAYOUT.format(std=0.3, seed=1), track=track)
    with pytest.raises(wr.WrValueError, match="seed"):
        parse_layout(LAYOUT.format(std=0.0, seed=-1), track=track)
    with pytest.raises(wr.WrValueError, match="missing"):
        parse_layout(LAYOUT.format(std=0.0, seed=1).replace("spacing = 0.6\n", ""),
                     track=track)
    text = LAYOUT.format(std=0.0, seed=1) + "\n[[modify]]\nat = 0.0\nk_pad = 1e8\n"
    with pytest.raises(wr.WrValueError, match="modify"):
        parse_layout(text, track=track)
