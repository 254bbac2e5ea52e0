"""wr.KernelWaves: kernels of one track at several speeds from one set of
Bloch waves are the tables wr.Kernel builds alone, bit for bit; waves that
do not fit the kernel are refused with the parameter named."""
import numpy as np
import pytest

import wheelrail as wr

KW = dict(step=0.008, memory=0.02, f_max=3000.0, adjust_step=True)


@pytest.fixture(scope="module")
def track():
    return wr.Track.paper(pad="stiff", bay=0.544, dampers=True)


def test_kernels_from_shared_waves_are_bit_identical(track):
    waves = wr.KernelWaves(track, threads=1, **KW)
    assert waves.nbytes > 0
    for speed, threads in ((40.0, 1), (60.0, 2), (90.0, 1)):
        alone = wr.Kernel(track, speed=speed, threads=threads, **KW)
        shared = wr.Kernel(track, speed=speed, threads=threads, waves=waves, **KW)
        assert shared.table.tobytes() == alone.table.tobytes()
        assert (shared.dt, shared.step, shared.period) == (alone.dt, alone.step, alone.period)
    # the module-level builder passes them through
    k = wr.kernel(track, speed=70.0, waves=waves, **KW)
    assert k.table.tobytes() == wr.kernel(track, speed=70.0, **KW).table.tobytes()


def test_waves_that_do_not_fit_are_refused(track):
    waves = wr.KernelWaves(track, **KW)
    other = wr.Track.paper(pad="stiff", bay=0.544, dampers=True)
    with pytest.raises(wr.errors.WrValueError, match="track: not the track"):
        wr.Kernel(other, speed=60.0, waves=waves, **KW)
    with pytest.raises(wr.errors.WrValueError, match="step = 0.004"):
        wr.Kernel(track, speed=60.0, waves=waves, **{**KW, "step": 0.004})
    with pytest.raises(wr.errors.WrValueError, match=r"grid.period = 0.09 s \(memory = 0.04 s"):
        wr.Kernel(track, speed=60.0, waves=waves, **{**KW, "memory": 0.04})
    with pytest.raises(wr.errors.WrValueError, match="grid.f_max = 2000 Hz"):
        wr.Kernel(track, speed=60.0, waves=waves, **{**KW, "f_max": 2000.0})
    with pytest.raises(wr.errors.WrValueError, match="waves"):
        wr.Kernel(track, speed=60.0, waves="waves", **KW)
    with pytest.raises(wr.errors.WrValueError, match="memory"):
        wr.KernelWaves(track, **{**KW, "memory": -1.0})
    waves.close()
    with pytest.raises(wr.errors.WrRuntimeError, match="KernelWaves is closed"):
        wr.Kernel(track, speed=60.0, waves=waves, **KW)


def test_a_case_builds_its_kernel_from_waves_and_a_vehicle_case_refuses_them(track):
    waves = wr.KernelWaves(track, **KW)
    case = wr.Case(wr.TrackSpec.of(track), speed=50.0, kind="smooth", length=2.0, **KW)
    k = case.build_kernel(track, threads=1, waves=waves)
    assert k.table.tobytes() == case.build_kernel(track, threads=1).table.tobytes()
    bogie = case.replace(vehicle=wr.Vehicle.bogie())
    with pytest.raises(wr.errors.WrValueError, match="waves"):
        bogie.build_kernel(track, waves=waves)
