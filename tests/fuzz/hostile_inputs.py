"""Hostile inputs: a table of bad (and a few good) inputs per surface,
tried as a careless or hostile user would, each outcome classified.

    .venv/bin/python tests/fuzz/hostile_inputs.py [api|cli|files ...]   # all by default
    .venv/bin/python tests/fuzz/hostile_inputs.py --subprocess cli      # the old CLI tour

Surfaces: the Python API ("api"), the command line run in this process
("cli"), and track, vehicle, layout, defect and CSV files ("files"; the
output files of -o too).  Outcomes (OUTCOMES):
  clean                a typed wheelrail error naming the argument; on the
                       command line, exit status 2 and one error line
  accepted correct     a valid input, accepted, and its check holds
  accepted impossible  a bad input accepted
  silent wrong         a valid input whose result fails its check
  unnamed              a wheelrail error that does not name the argument
  traceback            any other exception (a traceback for the user)
  hang                 longer than TIMEOUT s
  crash                the process died (seen only with --subprocess, or
                       as a failure of the whole test run)
Entries with ``known`` set are findings owned elsewhere and still open;
they are counted but do not fail (tests/python/test_hostile_inputs.py
asserts every other entry is clean or accepted correct).  The exit status
is 1 if any entry that is not known is neither.
"""
import concurrent.futures as cf
import contextlib
import dataclasses
import io
import json
import os
import resource
import signal
import stat
import subprocess
import sys
import tempfile
import warnings

import numpy as np

import wheelrail as wr

import wheelrail.atomicfile as af
from wheelrail import memory as wr_memory
from wheelrail.cli import main as cli_main

CAP = 6 << 30
TIMEOUT = 20  # s per entry: more is a hang
OUTCOMES = ("clean", "accepted correct", "accepted impossible", "silent wrong", "unnamed",
            "traceback", "hang", "crash")
GOOD = ("clean", "accepted correct")


@dataclasses.dataclass
class Entry:
    """One hostile input: `fn` is called; `name` must appear in the error
    (expect "refuse") or `check(result)` must hold (expect "accept")."""
    surface: str
    label: str
    fn: object
    name: str = ""
    expect: str = "refuse"
    check: object = None
    known: str = ""  # a finding owned elsewhere, still open: reported, not failed


def _cap():
    resource.setrlimit(resource.RLIMIT_AS, (CAP, CAP))


_fired = []


def _alarm(*a):
    _fired.append(True)  # a hang, even if a reader wraps the TimeoutError (an OSError)
    raise TimeoutError(f"took more than {TIMEOUT} s")


BAD = {"None": None, "True": True, "str": "abc", "list": [1.0, 2.0], "dict": {}, "nan": float("nan"),
       "inf": float("inf"), "-1": -1, "0": 0, "huge": 10**400, "1j": 1j, "np.bool": np.bool_(True)}


def classify(e: Entry):
    """(outcome, detail) of one entry (see OUTCOMES)."""
    old = signal.signal(signal.SIGALRM, _alarm)
    _fired.clear()
    signal.alarm(TIMEOUT)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out = e.fn()
    except Exception as x:
        if _fired:
            return "hang", f"took more than {TIMEOUT} s"
        return _refused(e, x)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    if e.expect == "refuse":
        return "accepted impossible", repr(out)[:120]
    try:
        ok = e.check(out) if e.check is not None else True
    except Exception as x:
        return "silent wrong", f"check raised {type(x).__name__}: {x}"
    return ("accepted correct", "") if ok else ("silent wrong", repr(out)[:200])


def _refused(e, x):
    """The outcome of an entry whose call raised x."""
    if isinstance(x, wr.WrError):
        if e.expect == "accept":
            return "traceback", f"refused a valid input: {type(x).__name__}: {x}"
        return ("clean", "") if e.name.lower() in str(x).lower() else ("unnamed", str(x)[:200])
    return "traceback", f"{type(x).__name__}: {str(x)[:200]}"


# ---------------------------------------------------------------- Python API
def api_entries():
    entries = []

    def probe(label, name, fn, bad_keys=None, ok_keys=(), valid=()):
        for key in (bad_keys or BAD):
            if key in ok_keys:
                continue
            v = BAD[key]
            entries.append(Entry("api", f"{label} = {key}", (lambda v=v: fn(v)), name,
                                 "accept" if key in valid else "refuse"))

    """(tried, not clean) on the Python API."""
    warnings.simplefilter("ignore")
    signal.signal(signal.SIGALRM, _alarm)
    track = wr.Track.paper(pad="stiff", bay=0.6, dampers=True)
    rough = wr.Roughness(omega_min=2.0, omega_max=52.0, d_omega=0.05, seed=7)
    fin = track.finite(3)
    k_small = dict(memory=0.01, f_max=2000.0)
    pos = ["None", "True", "str", "list", "dict", "nan", "inf", "-1", "0", "huge", "1j", "np.bool"]
    anynum = ["None", "True", "str", "list", "dict", "nan", "inf", "huge", "1j", "np.bool"]
    intpos = ["None", "True", "str", "list", "dict", "nan", "inf", "-1", "0", "huge", "1j", "np.bool"]
    probe("simulate speed", "speed", lambda v: wr.simulate(track, speed=v, length=0.6, **k_small), pos)
    probe("simulate length", "length", lambda v: wr.simulate(track, length=v, **k_small), pos)
    probe("simulate step", "step", lambda v: wr.simulate(track, step=v, length=0.6, **k_small), pos, valid=["None"])
    probe("simulate memory", "memory", lambda v: wr.simulate(track, memory=v, length=0.6, f_max=2000.0), pos)
    probe("simulate f_max", "f_max", lambda v: wr.simulate(track, f_max=v, length=0.6, memory=0.01), pos)
    probe("simulate track", "track", lambda v: wr.simulate(v, length=0.6, **k_small), ["None", "str", "list", "dict", "True", "0"])
    probe("simulate start", "start", lambda v: wr.simulate(track, start=v, length=0.6, **k_small), ["None", "True", "list", "dict", "0", "str"])
    probe("simulate wheel", "wheel", lambda v: wr.simulate(track, wheel=v, length=0.6, **k_small), ["True", "str", "list", "dict", "0"])
    probe("simulate threads", "threads", lambda v: wr.simulate(track, threads=v, length=0.6, **k_small), ["True", "str", "list", "nan", "-1", "0", "huge", "1j"])
    probe("simulate roughness", "roughness", lambda v: wr.simulate(track, roughness=v, length=0.6, **k_small), ["True", "str", "dict", "nan", "1j", "0"])
    probe("Wheel mass", "mass", lambda v: wr.simulate(track, wheel=wr.Wheel(mass=v), length=0.6, **k_small), pos)
    probe("Wheel load", "load", lambda v: wr.simulate(track, wheel=wr.Wheel(load=v), length=0.6, **k_small), ["None", "True", "str", "list", "nan", "inf", "-1", "huge", "1j"])
    probe("Kernel speed", "speed", lambda v: wr.Kernel(track, speed=v, **k_small), pos)
    probe("Kernel step", "step", lambda v: wr.Kernel(track, step=v, **k_small), pos)
    probe("Kernel memory", "memory", lambda v: wr.Kernel(track, memory=v, f_max=2000.0), pos)
    probe("Kernel threads", "threads", lambda v: wr.Kernel(track, threads=v, **k_small), ["True", "str", "list", "nan", "-1", "0", "huge", "1j"])
    probe("Kernel period", "period", lambda v: wr.Kernel(track, period=v, **k_small), ["True", "str", "list", "nan", "inf", "-1", "0", "huge", "1j"])
    probe("kernel tol", "tol", lambda v: wr.kernel(track, memory="auto", tol=v, f_max=2000.0), ["None", "True", "str", "nan", "-1", "0", "huge", "1j"])
    probe("kernel track", "track", lambda v: wr.kernel(v, **k_small), ["None", "str", "list", "0"])
    probe("Green x", "x", lambda v: wr.Green(track, v, 0.1, period=0.05, f_max=2000.0), anynum)
    probe("Green period", "period", lambda v: wr.Green(track, 0.1, 0.1, period=v, f_max=2000.0), pos[1:])
    probe("Green f_max", "f_max", lambda v: wr.Green(track, 0.1, 0.1, period=0.05, f_max=v), pos[1:])
    probe("Green track", "track", lambda v: wr.Green(v, 0.1, 0.1), ["None", "str", "list", "0"])
    probe("Roughness kr", "kr", lambda v: wr.Roughness(kr=v), ["None", "True", "str", "list", "nan", "inf", "huge", "1j", "-1"])
    probe("Roughness d_omega", "d_omega", lambda v: wr.Roughness(d_omega=v), pos)
    probe("Roughness seed", "seed", lambda v: wr.Roughness(seed=v), ["None", "True", "str", "list", "nan", "inf", "-1", "huge", "1j", "np.bool"])
    probe("sample x0", "x0", lambda v: rough.sample(v, 10), anynum)
    probe("sample n", "n", lambda v: rough.sample(0.0, v), intpos)
    probe("sample step", "step", lambda v: rough.sample(0.0, 10, v), pos)
    probe("sampler block", "block", lambda v: rough.sampler(0.002, block=v), ["None", "True", "str", "list", "nan", "-1", "huge", "1j"])
    probe("psd_integral a", "a", lambda v: rough.psd_integral(v, 3.0), anynum)
    probe("level_bands lambda_max", "lambda_max", lambda v: rough.level_bands(lambda_max=v), pos[1:])
    probe("max_samples step", "step", lambda v: rough.max_samples(v), pos)
    probe("finite n_bays", "n_bays", lambda v: track.finite(v), intpos)
    probe("finite modify", "modify", lambda v: track.finite(2, modify=v), ["True", "str", "list", "1j", "0"])
    probe("finite modify value", "modify", lambda v: track.finite(2, modify={0: {"k_pad": v}}), ["None", "True", "str", "list", "nan", "inf", "huge", "1j", "np.bool"])
    probe("from_periodic first_bay", "first_bay", lambda v: wr.FiniteTrack.from_periodic(track, 2, first_bay=v), ["None", "True", "str", "list", "nan", "huge", "1j"])
    probe("FiniteTrack x_start", "x_start", lambda v: wr.FiniteTrack(track.rail, [], v, 5.0), anynum)
    probe("FiniteTrack max_element", "max_element", lambda v: wr.FiniteTrack(track.rail, [], 0.0, 5.0, max_element=v), ["True", "str", "list", "nan", "inf", "-1", "0", "huge", "1j"])
    probe("FiniteTrack rail", "rail", lambda v: wr.FiniteTrack(v, [], 0.0, 5.0), ["None", "str", "0", "list"])
    probe("FiniteTrack attachments", "attachments", lambda v: wr.FiniteTrack(track.rail, v, 0.0, 5.0), ["None", "True", "str", "0", "huge", "1j"])
    probe("finite receptance xi", "xi", lambda v: fin.receptance(0.3, v, 100.0), ["None", "True", "str", "dict", "nan", "inf", "huge", "1j"])
    probe("attachment_response xi", "xi", lambda v: fin.attachment_response(v, 100.0), ["None", "True", "str", "list", "dict", "nan", "inf", "huge", "1j"])
    probe("decay lines", "lines_per_band", lambda v: track.decay_rate(bands=[1000], lines_per_band=v), intpos)
    probe("decay position", "position", lambda v: track.decay_rate(bands=[1000], lines_per_band=4, position=v), ["True", "str", "list", "dict", "nan", "inf", "huge", "1j"])
    probe("decay bands", "bands", lambda v: track.decay_rate(bands=v, lines_per_band=4), ["True", "str", "dict", "nan", "inf", "-1", "0", "huge", "1j"])
    probe("decay quantity", "quantity", lambda v: track.decay_rate(bands=[1000], quantity=v), ["None", "True", "str", "list", "0"])
    probe("decay spacing", "spacing", lambda v: wr.decay.decay_rate(track, bands=[1000], lines_per_band=4, spacing=v), ["True", "str", "list", "nan", "inf", "-1", "0", "huge", "1j"])
    probe("decay track", "track", lambda v: wr.decay.decay_rate(v), ["None", "str", "0"])
    probe("decay.grid spacing", "spacing", lambda v: wr.decay.grid(v), pos)
    probe("propagation track", "track", lambda v: wr.decay.propagation(v, [100.0]), ["None", "str", "0"])
    probe("Case speed", "speed", lambda v: wr.Case(track, speed=v), pos)
    probe("Case seed", "seed", lambda v: wr.Case(track, seed=v), ["None", "True", "str", "list", "nan", "inf", "huge", "1j", "-1", "np.bool"], valid=["None"])
    probe("Case kind", "kind", lambda v: wr.Case(track, kind=v), ["None", "True", "str", "list", "dict", "0"], valid=["None"])
    probe("Case start", "start", lambda v: wr.Case(track, start=v), ["None", "True", "str", "list", "dict", "0"])
    probe("Case track", "track", lambda v: wr.Case(v), ["None", "True", "list", "0", "1j"])
    probe("Case load", "load", lambda v: wr.Case(track, load=v), ["None", "True", "str", "list", "nan", "inf", "-1", "huge", "1j"], valid=["None"])
    probe("Case adjust_step", "adjust_step", lambda v: wr.Case(track, adjust_step=v), ["None", "str", "list", "nan", "huge", "1j", "-1"])
    probe("Case roughness_options", "roughness_options", lambda v: wr.Case(track, roughness_options=v), ["True", "str", "0", "huge", "1j", "list"])
    probe("sweep workers", "workers", lambda v: wr.sweep([wr.Case(track, length=0.6, memory=0.01, f_max=2000.0)] * 2, workers=v), ["True", "str", "list", "nan", "-1", "huge", "1j"], valid=["huge"])
    probe("sweep threads", "threads", lambda v: wr.sweep([wr.Case(track, length=0.6, memory=0.01, f_max=2000.0)], workers=1, threads=v), ["True", "str", "list", "nan", "-1", "huge", "1j"])
    probe("sweep cases", "cases", lambda v: wr.sweep(v), ["None", "True", "0", "huge", "1j"])
    probe("kernel_from_table dt", "dt", lambda v: wr.kernel_from_table(np.ones((2, 3)) * 1e-9, v, 0.006), pos)
    probe("kernel_from_table step", "step", lambda v: wr.kernel_from_table(np.ones((2, 3)) * 1e-9, 1e-4, v), pos)
    res = wr.simulate(track, length=1.2, **k_small)
    probe("harmonics count", "count", lambda v: res.harmonics(count=v), intpos)
    probe("harmonics bays", "bays", lambda v: res.harmonics(bays=v), ["True", "str", "list", "nan", "-1", "0", "huge", "1j"])
    probe("harmonics quantity", "quantity", lambda v: res.harmonics(quantity=v), ["None", "True", "str", "list", "0"])
    probe("summary skip", "skip", lambda v: res.summary(skip=v), ["None", "True", "str", "list", "nan", "inf", "-1", "huge", "1j"])
    probe("third_octave skip", "skip", lambda v: res.third_octave(skip=v), ["None", "True", "str", "list", "nan", "inf", "-1", "huge", "1j"])
    probe("steady skip", "skip", lambda v: res.steady(v), ["None", "True", "str", "list", "nan", "inf", "-1", "huge", "1j"])
    probe("damper_attenuation", "without", lambda v: wr.damper_attenuation(v, res), ["None", "str", "0"])

    # numpy scalars must be accepted
    accept = [
        ("simulate np scalars", lambda: wr.simulate(track, speed=np.float32(60.0), length=np.int64(1), step=np.float64(0.002), **k_small)),
        ("Kernel np scalars", lambda: wr.Kernel(track, speed=np.int64(60), step=np.float64(0.002), memory=np.float32(0.01), f_max=np.int64(2000), threads=np.int64(1))),
        ("Case np scalars", lambda: wr.Case(track, speed=np.float32(60.0), seed=np.int64(3), length=np.int64(10))),
        ("sample np", lambda: rough.sample(np.float32(0.5), np.int64(10), np.float64(0.002))),
        ("finite np", lambda: track.finite(np.int64(2), modify={np.int64(0): {"k_pad": np.float32(1e8)}})),
        ("decay np", lambda: track.decay_rate(bands=[np.float32(1000.0)], lines_per_band=np.int64(4), position=np.float64(0.3))),
        ("Green np", lambda: wr.Green(track, np.float32(0.25), np.int64(0), period=np.float32(0.05), f_max=np.int64(2000))),
        ("harmonics np", lambda: res.harmonics(count=np.int64(3), bays=np.int64(1))),
        ("Roughness np", lambda: wr.Roughness(d_omega=np.float64(0.05), seed=np.uint64(3), omega_min=np.int64(2), omega_max=np.float64(52.0))),
        ("summary np", lambda: res.summary(skip=np.float32(0.001))),
    ]
    entries += [Entry("api", label, fn, expect="accept") for label, fn in accept]
    entries += more_api_entries(track, res)
    entries += newer_api_entries()
    return entries


def _finite_summary(s):
    return all(np.isfinite(v) for v in s.values() if isinstance(v, float))


def more_api_entries(track, res):
    """Findings of the reliability tours: each a plausible mistake that was
    a silent wrong answer, an impossible result or a traceback."""
    V = wr.Vehicle
    K = np.full((4, 10), 1e-10)
    two = {(0, 0): (0, K), (1, 1): (0, K)}
    lift = dict(mass=np.diag([1000.0, 100.0]), damping=np.zeros((2, 2)),
                stiffness=[[1e6, -1e6], [-1e6, 1e6]], force=[-1e5, 3e4], dofs=["b", "w"],
                wheel_dofs=[1], offsets=[0.0])
    short = lambda: warnings_as_errors(lambda: wr.kernel(track, memory=1e-4, f_max=2000.0))
    E = lambda label, fn, name="", **kw: Entry("api", label, fn, name, **kw)
    return [
        E("kernel memory = 1e-4 s (ms typed as s)", short, "memory = 0.0001 s"),
        E("multiwheel_linear.solve: 2-wheel tables, 4-wheel vehicle",
          lambda: wr.multiwheel_linear.solve(two, V.wheels([0, 2.5, 10, 12.5]), 60.0, [100.0],
                                             dt=1e-4), "tables"),
        E("Vehicle.receptance([nan])", lambda: V.bogie().receptance([np.nan]), "f_hz"),
        E("Vehicle.receptance('x')", lambda: V.bogie().receptance("x"), "f_hz"),
        E("summary(skip=1e6)", lambda: res.summary(skip=1e6), "skip"),
        E("summary(skip=0.001)", lambda: res.summary(skip=0.001), expect="accept",
          check=_finite_summary),
        E("static_loads of a vehicle lifting its wheel", lambda: V(**lift).static_loads(),
          "static_loads"),
        E("Track.from_toml(3) (a file descriptor)", lambda: wr.Track.from_toml(3), "3"),
        E("Vehicle.from_toml(3)", lambda: wr.Vehicle.from_toml(3), "3"),
        E("wheels 2 mm apart", lambda: V.wheels([0.0, 0.002]), "offsets"),
        E("complex mass matrix", lambda: V(**{**lift, "mass": np.diag([1000.0 + 1j, 100.0])}),
          "mass"),
        E("speed = 1e308", lambda: wr.simulate(track, speed=1e308, length=0.6), "speed"),
        E("set_memory_limit(10**400)", lambda: wr.set_memory_limit(10 ** 400), "memory limit"),
        E("kernel(track=None)", lambda: wr.kernel(None), "track"),
        E("sweep with one failing case", lambda: wr.sweep(
            [wr.Case(track, length=0.3, memory=0.02, f_max=2000.0),
             wr.Case(track, length=0.3, memory=0.02, f_max=2000.0, step=0.0021)], workers=1),
          "cases[1]"),
        E("vehicle default step at 1 m/s", lambda: wr.train.default_step(track, V.bogie(), 1.0),
          expect="accept", check=lambda s: abs(2.5 / s - round(2.5 / s)) < 1e-6 and
          abs(track.bay / s - round(track.bay / s)) < 1e-6),
    ]


def newer_api_entries():
    """The surfaces added with the damping laws, the source table, the
    vehicle interface and rolling noise."""
    E = lambda label, fn, name="", **kw: Entry("api", label, fn, name, **kw)
    f = np.geomspace(5.0, 2000.0, 20)
    K = 1e8 * (1 + 0.3j) * np.ones_like(f)
    rail = wr.Track.paper().rail

    def spring(law):  # a track of one spring under `law`: laws are checked with the track
        return wr.Track(rail, 0.6, [wr.Attachment.make("spring", 0.0, k=1e8, eta=0.0,
                                                       laws={"": law})])
    return [
        E("Law.viscous(c = -1)", lambda: spring(wr.Law.viscous(-1.0)), "c"),
        E("Law.prony(k = [-1])", lambda: spring(wr.Law.prony([-1.0], [1e-3])), "k"),
        E("Law.prony(tau = [0])", lambda: spring(wr.Law.prony([1e7], [0.0])), "tau"),
        E("Law.zener(alpha = 1.5)", lambda: spring(wr.Law.zener(2e8, 1e-3, 1.5)), "alpha"),
        E("Law.zener(k_inf < k0)", lambda: spring(wr.Law.zener(5e7, 1e-3, 0.5)), "k_inf"),
        E("Law.constant_loss(eta = nan)", lambda: wr.Law.constant_loss(1e8, np.nan), "eta"),
        E("Law.constant_loss(band reversed)", lambda: wr.Law.constant_loss(
            1e8, 0.3, band=(5000.0, 20.0)), "f_hi"),
        E("Track.paper(damping = 'causual')", lambda: wr.Track.paper(damping="causual"),
          "damping"),
        E("fit_damping with a nan", lambda: wr.fit_damping(f, np.where(f > 100, K, np.nan)), "K"),
        E("fit_damping with 2 points, 4 branches", lambda: wr.fit_damping(f[:2], K[:2]),
          "f_hz"),
        E("fit_damping law = 'maxwell'", lambda: wr.fit_damping(f, K, law="maxwell"), "law"),
        E("Corrugation amplitude 1 m", lambda: wr.Corrugation(1.0, 0.05, 10), "amplitude"),
        E("Corrugation wavelength 0", lambda: wr.Corrugation(1e-5, 0.0, 10), "wavelength"),
        E("WheelPolygon order 0", lambda: wr.WheelPolygon(0, 1e-4), "order"),
        E("rolling_noise speed = -60", lambda: wr.rolling_noise(wr.Track.paper(), speed=-60.0),
          "speed"),
        E("rolling_noise axles = 0", lambda: wr.rolling_noise(wr.Track.paper(), axles=0), "axles"),
        E("NoiseSettings rail_panel = nan", lambda: wr.NoiseSettings(rail_panel=np.nan),
          "rail_panel"),
    ]


def warnings_as_errors(fn):
    with warnings.catch_warnings():
        warnings.simplefilter("error", wr.errors.WrWarning)
        try:
            return fn()
        except wr.errors.WrWarning as w:  # a named warning counts as a clean refusal
            raise wr.WrValueError(str(w)) from None


# ---------------------------------------------------------------- command line
def cli_runs(D):
    """The argument lists of the command-line tour (all must exit 2)."""
    with open(f"{D}/file.txt", "w") as f:
        f.write("x")
    real_bad = ["nan", "inf", "-inf", "abc", "", "1e400", "0x10", "True", "1,5", "--"]
    pos_bad = real_bad + ["-1", "0"]
    nonneg_bad = real_bad + ["-1"]
    int1_bad = ["abc", "", "1.5", "nan", "inf", "-1", "0", "0x10", "True", "1,5", "1e400",
                "99999999999999999999999999"]
    seed_bad = ["abc", "", "1.5", "nan", "-1", "True", "1,5", "0x10", "18446744073709551616",
                "99999999999999999999999999"]
    runs = []
    spec = {
        "receptance": {"--bay": pos_bad, "--x": real_bad, "--xi": real_bad, "--fmin": real_bad,
                       "--fmax": real_bad, "--n": int1_bad, "--finite-bays": int1_bad},
        "green": {"--bay": pos_bad, "--x": real_bad, "--xi": real_bad, "--tmin": real_bad,
                  "--tmax": real_bad, "--n": int1_bad, "--period": pos_bad, "--fmax": pos_bad},
        "run": {"--speed": pos_bad, "--length": pos_bad, "--step": pos_bad, "--memory": pos_bad,
                "--fmax": pos_bad, "--bay": pos_bad},
        "roughness": {"--seed": seed_bad, "--length": nonneg_bad, "--step": pos_bad, "--x0": nonneg_bad},
        "decay-rate": {"--fmin": pos_bad, "--fmax": pos_bad, "--lines": int1_bad, "--position": real_bad,
                       "--bay": pos_bad},
        "report": {"--workers": int1_bad[:-1]},
    }
    for cmd, opts in spec.items():
        for o, vals in opts.items():
            for v in vals:
                runs.append([cmd, o, v] if not v.startswith("-") or v[1:2].isdigit() or v == "-inf"
                            else [cmd, f"{o}={v}"])
    for v in seed_bad:
        runs.append(["run", "--roughness", "paper", "--length", "1", "--seed", v])
    # abbreviations, unknowns, choices, files
    runs += [["receptance", "--damper"], ["receptance", "--dam"], ["run", "--spee", "60"], ["run", "--len", "1"],
             ["roughness", "--see", "3"], ["green", "--tm", "0"], ["decay-rate", "--quant", "mobility"],
             ["receptance", "--pad", "medium"], ["receptance", "--pad", ""], ["run", "--roughness", "iso"],
             ["run", "--start", "flying"], ["decay-rate", "--quantity", "velocity"], ["nonsense"], [],
             ["receptance", "--track", f"{D}/missing.toml"], ["receptance", "--track", D],
             ["receptance", "--track", f"{D}/file.txt"], ["receptance", "--layout", f"{D}/missing.toml"],
             ["receptance", "--finite-bays", "3", "--layout", f"{D}/file.txt"],
             ["receptance", "-o", D], ["receptance", "-o", f"{D}/no/such/g.csv"], ["receptance", "-o", "/sys/g.csv"],
             ["receptance", "-o", ""], ["run", "-o", D], ["roughness", "-o", f"{D}/nope/r.csv"],
             ["green", "-o", D], ["decay-rate", "-o", D], ["report", "--out", f"{D}/file.txt"],
             ["report", "--out", "/sys/rep"],
             ["--memory-limit", "abc", "receptance"], ["--memory-limit", "-5", "receptance"],
             ["--memory-limit", "200%", "receptance"], ["--memory-limit", "1k", "receptance", "--n", "1000"],
             ["--memory-limit", "1M", "run", "--length", "100"], ["--memory-limit", "1M", "roughness", "--length", "100"],
             ["--memory-limit", "1M", "receptance", "--finite-bays", "2000"],
             ["receptance", "--finite-bays", "1000000000", "--n", "3"], ["run", "--length", "1e6"],
             ["roughness", "--step", "1e-7", "--length", "6000"], ["roughness", "--length", "1e5"],
             ["receptance", "--n", "100000000000000"], ["green", "--n", "100000000000000"],
             ["decay-rate", "--lines", "100000000000"], ["run", "--step", "0.0021"],
             ["run", "--speed", "1e-300"], ["receptance", "--fmin", "10", "--fmax", "5", "--n", "3"],
             ["decay-rate", "--fmin", "5000", "--fmax", "100"], ["receptance", "--x", "1e300", "--n", "3"],
             ["receptance", "--log", "--fmin", "-5", "--n", "3"], ["green", "--tmin", "1", "--tmax", "0"],
             ["run", "--dampers", "extra"], ["receptance", "--n", "3", "--n"], ["--version-typo"]]


    return runs


def run_cli(args):
    """(status, stdout, stderr) of `wheelrail args` run in this process (the
    memory limit an argument sets is undone afterwards)."""
    saved = wr_memory._limit, os.environ.get(wr_memory.ENV)
    out, err = io.StringIO(), io.StringIO()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = cli_main([str(a) for a in args])
            except SystemExit as x:
                rc = x.code
    finally:
        wr_memory._limit = saved[0]
        if saved[1] is None:
            os.environ.pop(wr_memory.ENV, None)
        else:
            os.environ[wr_memory.ENV] = saved[1]
    return rc, out.getvalue(), err.getvalue()


def _cli_refused(args, name=""):
    rc, _, err = run_cli(args)
    lines = err.strip().splitlines()
    if rc == 2 and lines and lines[-1].startswith(("wheelrail: error:", "error:")) \
            and "Traceback" not in err:
        raise wr.WrValueError(lines[-1])  # clean: classify checks the name
    if rc == 2 or "Traceback" in err:
        raise RuntimeError(f"status {rc}, stderr {err.strip()[-300:]!r}")
    return f"status {rc}"


def _cli_ok(args, check=None):
    rc, out, err = run_cli(args)
    if rc != 0:
        raise RuntimeError(f"status {rc}: {err.strip()[-300:]}")
    return out, err


def _strict_json(text):
    return json.loads(text, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))


def cli_entries(D):
    entries = []
    for args in cli_runs(D):
        name = next((a.split("=")[0] for a in args if a.startswith("--")), "")
        entries.append(Entry("cli", " ".join(map(str, args)) or "(no arguments)",
                             (lambda a=args: _cli_refused(a)), ""))
    veh = os.path.join(D, "bogie.toml")
    with open(veh, "w") as f:
        f.write(wr.Vehicle.bogie().to_toml())
    esc = os.path.join(D, "escape.toml")
    with open(esc, "w") as f:
        f.write('name = "evil \\u001b[2J"\n[cell]\nbay = 0.6\n[[attachment]]\nkind = "spring"\n'
                'x = 0.0\nk = 1e8\neta = 0.1\n')
    meas = os.path.join(D, "pad.csv")
    with open(meas, "w") as f:
        f.write("f_hz,k_real,k_imag\n" + "".join(f"{x:g},1e8,3e7\n" for x in (10, 100, 1000)))
    fast = ["--memory", "0.02", "--fmax", "2000"]
    E = lambda label, fn, name="", **kw: Entry("cli", label, fn, name, **kw)
    entries += [
        E("run --speed 1 --vehicle bogie.toml", lambda: _cli_ok(
            ["run", "--speed", "1", "--vehicle", veh, "--length", "0.01"] + fast),
          expect="accept", check=lambda r: _strict_json(r[0])["wheels_count"] == 2),
        E("run --bay 2.0 (a long cell) prints strict JSON with its critical speed", lambda: _cli_ok(
            ["run", "--bay", "2.0", "--length", "0.2"] + fast), expect="accept",
          check=lambda r: _strict_json(r[0])["critical_speed_m_per_s"] > 0),
        E("run --track escape.toml: escape codes in the name", lambda: _cli_ok(
            ["run", "--track", esc, "--length", "0.6"] + fast), expect="accept",
          check=lambda r: "\x1b" not in r[1] and "\\x1b[2J" in r[1]),
        E("run --memory 0.0001 warns", lambda: _cli_ok(
            ["run", "--memory", "0.0001", "--length", "0.06", "--fmax", "2000"]), expect="accept",
          check=lambda r: "wheelrail: warning: memory = 0.0001 s" in r[1]),
        E("--measured /dev/zero", lambda: _cli_refused(["run", "--measured", "/dev/zero"]),
          "/dev/zero"),
        E("--defects /dev/zero", lambda: _cli_refused(["run", "--defects", "/dev/zero"]),
          "/dev/zero"),
        E("fit --receptance /dev/zero", lambda: _cli_refused(
            ["fit", "--track", esc, "--receptance", "/dev/zero", "--params", "k", "-o",
             os.path.join(D, "fit.toml")]), "/dev/zero"),
        E("fit-damping /dev/zero", lambda: _cli_refused(
            ["fit-damping", "/dev/zero", "-o", os.path.join(D, "law.toml")]), "/dev/zero"),
        E("fit-damping --branches 0", lambda: _cli_refused(
            ["fit-damping", meas, "--branches", "0", "-o", os.path.join(D, "law.toml")]),
          "branches"),
        E("noise --speed -60", lambda: _cli_refused(["noise", "--speed", "-60", "-o", "-"]),
          "speed"),
        E("noise --roughness /dev/zero", lambda: _cli_refused(
            ["noise", "--roughness", "/dev/zero", "-o", "-"]), "/dev/zero"),
        E("run --damping causual", lambda: _cli_refused(["run", "--damping", "causual"]),
          "damping"),
        E("run --corrugation 1,0.05,10 (1 m deep)", lambda: _cli_refused(
            ["run", "--corrugation", "1,0.05,10", "--length", "0.3"] + fast), ""),
    ]
    entries += defect_option_entries(D, esc)
    return entries


def defect_option_entries(D, track):
    """The defect, vehicle and fit options of the command line."""
    fifo = os.path.join(D, "cli-pipe")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    fit = ["fit", "--track", track, "--receptance", track, "--params", "k", "-o",
           os.path.join(D, "f.toml")]
    runs = []
    for v in ("nan", "-0.05", "0", "abc", "inf", "1e300"):
        runs += [(["run", "--flat-length", v], "length"),
                 (["run", "--joint", f"{v},0.6,1.0"], "--joint"),
                 (["run", "--joint", f"0.01,{v},1.0"], "--joint"),
                 (["run", "--rail-step", f"{v},0.5"], "--rail-step"),
                 (["run", "--dip", f"{v},0.1,0.5"], "--dip"),
                 (["run", "--wheel-radius", v, "--flat-length", "0.05"], "--wheel-radius"),
                 (["run", "--wheels", "2", "--spacing", v], "--spacing"),
                 (fit + ["--bounds", f"k={v}:1"], ""),
                 (fit + ["--time-limit", v], "time" if v in ("nan", "-0.05", "0", "abc") else ""),
                 (["run", "--flat-length", "0.05", "--flat-shape", "rounded",
                   "--flat-rounded-length", v], "")]
    runs += [(["run", "--joint", "1,2"], "--joint"), (["run", "--dip", "a,b,c"], "--dip"),
             (["run", "--vehicle", fifo], "FIFO"), (["receptance", "--layout", fifo], "FIFO"),
             (["run", "--defects", fifo], "FIFO"), (["run", "--measured", fifo], "FIFO"),
             (["fit", "--track", fifo, "--receptance", track, "--params", "k", "-o",
               os.path.join(D, "f.toml")], "FIFO"),
             (fit[:-2] + ["--report", fifo, "-o", os.path.join(D, "f.toml")], "FIFO"),
             (["run", "--measured-on", "wheel"], "--measured"),
             (["run", "--flat-position", "0.3"], "--flat-length"),
             (["run", "--wheels", "3", "--spacing", "0.1"], "offsets"),
             (["run", "--speed", "1e308"], "speed"), (["run", "--memory", "1e308"], "memory")]
    # the messages name the parameter as the API does ("flat: length = ..."),
    # so only the FIFO and option entries check a name
    quick = ["--length", "0.3", "--memory", "0.02", "--fmax", "2000"]  # if it is accepted
    out = [Entry("cli", " ".join(a), (lambda a=a: _cli_refused(["run"] + quick + a[1:] if a[0] == "run" else a)),
                 name if name in ("FIFO", "--measured", "--flat-length", "time", "length") else "")
           for a, name in runs if " ".join(a) not in ("run --dip -0.05,0.1,0.5",
                                                      "run --rail-step -0.05,0.5",
                                                      "run --rail-step 0,0.5")]
    fast = ["--length", "0.3", "--memory", "0.02", "--fmax", "2000"]
    for a in (["run", "--dip", "0.0005,0.1,0.1"], ["run", "--rail-step=-0.0005,0.1"],
              ["run", "--flat-length", "0.03", "--flat-position", "-0.05"]):
        out.append(Entry("cli", " ".join(a) + " (valid)", (lambda a=a: _cli_ok(a + fast)),
                         expect="accept", check=lambda r: _strict_json(r[0])["steps"] > 0))
    return out


# ---------------------------------------------------------------- files
CELL = "[cell]\nbay = 0.6\n[[attachment]]\nkind = \"spring\"\nx = 0.0\nk = 1e8\neta = 0.1\n"

FILES = {
    # kind: [(label, bytes, name that the error must contain, known)]
    "track": [
        ("empty", b"", "bay", ""),
        ("binary", bytes(range(256)), "track", ""),
        ("latin-1 name", b'name = "caf\xe9"\n' + CELL.encode(), "UTF-8", ""),
        ("negative bay", CELL.replace("0.6", "-0.6").encode(), "bay", ""),
        ("nan stiffness", CELL.replace("1e8", "nan").encode(), "k", ""),
        ("1e400 stiffness", CELL.replace("1e8", "1e400").encode(), "k", ""),
        ("rail E = 1.4e5 Pa", b"[rail]\nE = 1.4e5\n" + CELL.encode(), "E", ""),
        ("kappa = 40", b"[rail]\nkappa = 40.0\n" + CELL.encode(), "kappa", ""),
        ("attachment outside the cell", CELL.replace("x = 0.0", "x = 0.7").encode(), "x", ""),
    ],
    "vehicle": [
        ("empty", b"", "bogie", ""),
        ("wheels 2 mm apart", b"[wheels]\noffsets = [0.0, 0.002]\n", "offsets", ""),
        ("negative spacing", b"[bogie]\nspacing = -1.0\n", "spacing", ""),
        ("nan mass", b"[bogie]\nwheel_mass = nan\n", "wheel_mass", ""),
        ("unknown table", b"[bogey]\nspacing = 2.5\n", "bogey", ""),
        ("binary", b"\x00\xff" * 50, "vehicle", ""),
    ],
    "layout": [
        ("empty", b"", "stretch", ""),
        ("binary", b"\xfe\xff" * 40, "layout", ""),
    ],
    "defects": [
        ("empty", b"", "source", ""),
        ("unknown type", b'[[source]]\ntype = "crack"\n', "crack", ""),
        ("negative flat", b'[[source]]\ntype = "flat"\nlength = -0.05\n', "length", ""),
        ("measured from /dev/zero",
         b'[[source]]\ntype = "measured"\nfile = "/dev/zero"\n', "/dev/zero", ""),
        ("measured from a FIFO", b'[[source]]\ntype = "measured"\nfile = "pipe"\n', "FIFO", ""),
        ("latin-1", b'# caf\xe9\n[[source]]\ntype = "flat"\nlength = 0.05\n', "UTF-8", ""),
    ],
    "measured profile": [
        ("empty", b"", "2 points", ""),
        ("one point", b"0,0\n", "2 points", ""),
        ("positions not increasing", b"0,0\n0.2,0\n0.1,0\n", "line 3", ""),
        ("nan height", b"0,0\n0.1,nan\n", "line 2", ""),
        ("three columns", b"0,0,0\n0.1,0,0\n", "line 1", ""),
        ("heights of 1 m", b"0,0\n0.1,1\n0.2,0\n", "line 2", ""),
        ("latin-1", b"x,z\n0,0\n0.1,0.001\xe9\n", "UTF-8", ""),
        ("text in a number", b"x,z\n0,0\n0.1,abc\n", "line 3", ""),
    ],
    "receptance csv": [
        ("empty", b"", "empty", ""),
        ("header only", b"f_hz,abs_m_per_n\n", "at least 2", ""),
        ("duplicate column", b"f_hz,f_hz\n1,2\n", "twice", ""),
        ("zero receptance", b"f_hz,re_m_per_n,im_m_per_n\n100,0,0\n200,1e-9,0\n", "G[0]", ""),
        ("negative frequency", b"f_hz,abs_m_per_n\n-100,1e-9\n50,1e-9\n", "positive", ""),
        ("nan", b"f_hz,abs_m_per_n\n100,nan\n200,1e-9\n", "NaN", ""),
    ],
}

GOOD_FILES = {
    "measured profile": [("UTF-8 BOM, no header", b"\xef\xbb\xbf0.0,0.0001\n0.1,0\n0.2,0.0001\n",
                          lambda p: p.x.size == 3 and p.z[0] == 0.0001)],
    "track": [("BOM-free track with an escaped name", b'name = "a\\u001bb"\n' + CELL.encode(),
               lambda t: t.name == "a\x1bb")],
}


def _loaders():
    from wheelrail.defectfile import load_defects
    from wheelrail.fitfiles import read_receptance_csv
    return {"track": wr.Track.from_toml, "vehicle": wr.Vehicle.from_toml,
            "layout": wr.FiniteTrack.from_toml, "defects": load_defects,
            "measured profile": wr.MeasuredProfile.from_csv,
            "receptance csv": read_receptance_csv}


def _write(D, kind, label, data):
    path = os.path.join(D, f"{kind}-{label}".replace(" ", "_").replace("/", "_") + ".in")
    with open(path, "wb") as f:
        f.write(data)
    return path


def file_entries(D):
    load = _loaders()
    fifo = os.path.join(D, "pipe")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    entries = []
    for kind, items in FILES.items():
        for label, data, name, known in items:
            path = _write(D, kind, label, data)
            entries.append(Entry("files", f"{kind}: {label}", (lambda f=load[kind], p=path: f(p)),
                                 name, known=known))
        for label, p, name in (("a FIFO without writer", fifo, "FIFO"),
                               ("/dev/zero", "/dev/zero", "character device"),
                               ("a directory", D, "directory"),
                               ("missing", os.path.join(D, "missing.in"), "missing"),
                               ("file descriptor 3", 3, "3")):
            entries.append(Entry("files", f"{kind}: {label}", (lambda f=load[kind], p=p: f(p)), name))
    for kind, items in GOOD_FILES.items():
        for label, data, check in items:
            path = _write(D, kind, label, data)
            entries.append(Entry("files", f"{kind}: {label}", (lambda f=load[kind], p=path: f(p)),
                                 expect="accept", check=check))
    entries += output_entries(D, fifo)
    return entries


def output_entries(D, fifo):
    """-o and atomic outputs: devices, FIFOs and links are never replaced."""
    target = os.path.join(D, "target.csv")
    link = os.path.join(D, "link.csv")
    dangling = os.path.join(D, "dangling.csv")
    for p in (link, dangling):
        if os.path.lexists(p):
            os.unlink(p)
    os.symlink(target, link)
    os.symlink(os.path.join(D, "nowhere", "x.csv"), dangling)
    dev = os.path.join(D, "full")
    if os.geteuid() == 0 and not os.path.exists(dev):
        os.mknod(dev, stat.S_IFCHR | 0o666, os.makedev(1, 7))  # /dev/full's numbers, in tmp

    def through_link():
        with open(target, "w") as f:
            f.write("old\n")
        af.write_text(link, "new\n")
        return os.path.islink(link) and open(target).read() == "new\n"

    def kept(path, test):
        def fn():
            try:
                return _cli_refused(["roughness", "--length", "0.01", "-o", path])
            finally:
                if not test(os.lstat(path).st_mode):
                    raise RuntimeError(f"{path} was replaced")
        return fn

    out = [Entry("files", "-o a FIFO", kept(fifo, stat.S_ISFIFO), "FIFO"),
           Entry("files", "-o a dangling symlink", kept(dangling, stat.S_ISLNK), "does not exist"),
           Entry("files", "write through a symlink", through_link, expect="accept",
                 check=bool)]
    if os.path.exists(dev):
        out.append(Entry("files", "-o a character device", kept(dev, stat.S_ISCHR), "device"))
    return out


SURFACES = {"api": lambda D: api_entries(), "cli": cli_entries, "files": file_entries}


def run(surfaces=("api", "cli", "files"), directory=None):
    """[(entry, outcome, detail)] of every entry of the surfaces."""
    D = directory or tempfile.mkdtemp(prefix="wheelrail-hostile-")
    out = []
    for s in surfaces:
        for e in SURFACES[s](D):
            out.append((e,) + classify(e))
    return out


def counts(results):
    c = {k: 0 for k in OUTCOMES}
    for _, outcome, _ in results:
        c[outcome] += 1
    return c


def report(results, file=sys.stdout):
    for e, outcome, detail in results:
        if outcome not in GOOD:
            tag = f" [known: {e.known}]" if e.known else ""
            print(f"{e.surface}: {e.label} | {outcome}{tag} | {detail}", file=file)
    c = counts(results)
    print(f"tried {len(results)}: " + ", ".join(f"{v} {k}" for k, v in c.items()), file=file)
    return sum(1 for e, o, _ in results if o not in GOOD and not e.known)


def cli_subprocess():
    """The command-line tour in subprocesses (a crash or a hang shows as such)."""
    D = tempfile.mkdtemp(prefix="wheelrail-hostile-")
    runs = cli_runs(D)

    def one(args):
        try:
            r = subprocess.run([sys.executable, "-m", "wheelrail.cli"] + args, capture_output=True, text=True, timeout=120,
                               preexec_fn=_cap)
        except subprocess.TimeoutExpired:
            return args, "TIMEOUT"
        lines = r.stderr.strip().splitlines()
        ok = (r.returncode == 2 and "Traceback" not in r.stderr and lines
              and lines[-1].startswith(("wheelrail: error:", "error:")))
        return args, "clean" if ok else f"rc={r.returncode} {r.stderr.strip()[-300:]!r}"

    with cf.ThreadPoolExecutor(2) as ex:
        res = list(ex.map(one, runs))
    return len(res), [(a, s) for a, s in res if s != "clean"]



def main(argv):
    args = argv[1:]
    _cap()
    if args[:1] == ["--subprocess"]:
        n, bad = cli_subprocess()
        for a, s in bad:
            print("cli:", " ".join(a), "|", s)
        print(f"CLI (subprocesses): {n} inputs, {n - len(bad)} clean, {len(bad)} not")
        return 1 if bad else 0
    return 1 if report(run(args or ("api", "cli", "files"))) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
