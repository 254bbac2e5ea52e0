"""wr.simulate over a finite stretch (wheelrail.stretch_run): the same
call and result type as the periodic track, checked against the direct
Stretch run and against the exact periodic kernel method."""
import numpy as np
import pytest

import wheelrail as wr
from wheelrail.errors import WrValueError
from wheelrail.stretch import Stretch

STEP = 0.002


@pytest.fixture(scope="module")
def twin():
    track = wr.Track.paper("stiff", 0.6, damping="causal")
    return track, wr.FiniteTrack.from_periodic(track, 20, first_bay=-10)


def test_simulate_runs_a_finite_stretch_as_the_direct_model(twin):
    track, layout = twin
    res = wr.simulate(layout, speed=40.0, length=4.8)
    assert isinstance(res, wr.StretchResult) and isinstance(res, wr.Result)
    w = res.wheel
    direct = Stretch(layout, dt=STEP / 40.0, speed=40.0, f_max=min(5000.0, 0.12 * 40.0 / STEP),
                     wheels=[{"x0": layout.x_start + 2.0, "mass": w.mass, "load": w.load,
                              "hertz": w.hertz}]).run(len(res.t))
    assert np.array_equal(direct["force"][:, 0], res.contact_force)
    assert np.allclose(res.x, layout.x_start + 2.0 + STEP * np.arange(1, len(res.t) + 1))
    # eight whole bays from a static start on a smooth rail: the mean force
    # is the load (measured -3e-5; the sleeper-passing ripple averages out)
    assert abs(res.contact_force.mean() / w.load - 1) < 1e-3
    assert set(res.supports) == {"x", "pad_force", "ballast_force", "rail", "sleeper", "mass2"}
    hi, lo = res.supports["pad_force"]
    assert np.all(hi >= lo) and hi.max() > w.load / 3  # the wheel's own sleepers carry it


def test_it_agrees_with_the_periodic_kernel_method_on_a_rough_rail(twin):
    """The periodic track is exact.  Same roughness, same sleeper phase (x0
    on a cell boundary, one step of shift): at 1 cm elements the correlation
    is 0.997 and the RMS difference 7 % of the dynamic force (9 % at the
    default 6.5 cm, 15 % there before the support's kink correction,
    docs/stretch.md)."""
    track, layout = twin
    n = 2400
    r = wr.Roughness.paper(seed=1).sample(0.0, n + 1, STEP)
    a = wr.simulate(layout, speed=40.0, length=n * STEP, roughness=r[1:], x0=-3.6, element=0.01)
    b = wr.simulate(track, speed=40.0, length=(n + 1) * STEP, roughness=r)
    da, db = a.contact_force[600:] - a.wheel.load, b.contact_force[601:] - b.wheel.load
    assert np.corrcoef(da, db)[0, 1] > 0.99
    assert np.sqrt(np.mean((da - db) ** 2)) < 0.1 * db.std()


def test_a_rail_source_is_met_where_it_lies(twin):
    track, layout = twin
    for at in (-1.0, 1.5):
        dip = wr.LocalDip(2e-4, 0.1, position=at)
        res = wr.simulate(layout, speed=40.0, length=7.0, roughness=dip)
        # the force falls as the wheel enters the dip and rises past its middle
        assert abs(res.x[np.argmax(res.contact_force)] - at) < 0.1


def test_what_a_finite_stretch_cannot_take_is_refused_by_name(twin):
    track, layout = twin
    with pytest.raises(WrValueError, match="memory"):
        wr.simulate(layout, speed=40.0, length=1.0, memory=0.1)
    with pytest.raises(WrValueError, match="vehicle"):  # a vehicle runs, but not off the end
        wr.simulate(layout, speed=40.0, length=50.0, vehicle=wr.Vehicle.bogie())
    with pytest.raises(WrValueError, match="length"):
        wr.simulate(layout, speed=40.0, length=50.0)
    with pytest.raises(WrValueError, match="roughness"):
        wr.simulate(layout, speed=40.0, length=1.0, roughness=np.zeros(3))
    hysteretic = wr.FiniteTrack.from_periodic(wr.Track.paper("stiff", 0.6), 4)
    with pytest.raises(WrValueError):
        wr.simulate(hysteretic, speed=40.0, length=0.5)
