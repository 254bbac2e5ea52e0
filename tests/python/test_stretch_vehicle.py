"""A wr.Vehicle over a finite stretch in the time domain (wr.simulate with
a FiniteTrack and vehicle=): statics and the result's shape."""
import numpy as np
import pytest

import wheelrail as wr


@pytest.fixture(scope="module")
def track():
    return wr.Track.paper("soft", 0.6, damping="causal")


def test_vehicle_on_the_stretch(track):
    """Two bogies over a periodic stretch: the mean contact forces carry the
    static loads; the result is a TrainResult with the supports."""
    layout = wr.FiniteTrack.from_periodic(track, 40, first_bay=-20)
    veh = wr.Vehicle.two_bogies(spacing=2.5, bogie_distance=5.0)
    res = wr.simulate(layout, vehicle=veh, speed=40.0, x0=-9.0, length=2.4, element=0.03,
                      f_max=2000)
    assert res.contact_force.shape == (1200, 4)
    mean = res.contact_force.mean(axis=0)
    # 2.4 m = 4 bays: the sleeper ripple averages out to ~1e-4
    np.testing.assert_allclose(mean, res.static_loads, rtol=2e-3)
    assert "ballast_force" in res.supports
    with pytest.raises(wr.WrValueError, match="stay on the stretch"):
        wr.simulate(layout, vehicle=veh, speed=40.0, x0=-9.0, length=30.0)


def test_lost_contact_is_counted_wheel_by_wheel(track):
    """A 1 mm step in the first wheel's rail input lifts that wheel alone off
    the rail: the result counts its lost steps, not the stretch's total
    repeated for every wheel; the counts are the steps with zero force."""
    layout = wr.FiniteTrack.from_periodic(track, 40, first_bay=-20)
    veh = wr.Vehicle.two_bogies(spacing=2.5, bogie_distance=5.0)
    r = np.zeros((1200, 4))
    r[600:, 0] = 1e-3
    res = wr.simulate(layout, vehicle=veh, speed=40.0, x0=-9.0, length=2.4, element=0.03,
                      f_max=2000, roughness=r)
    lost = res.lost_contact_steps
    assert lost[0] > 0 and not lost[1:].any()
    np.testing.assert_array_equal(lost, np.count_nonzero(res.contact_force == 0, axis=0))
    # the stretch's own count: steps in which any wheel is off the rail
    assert res.info["lost_steps"] == lost[0]
