"""The runs of the section "Track that is not periodic": one wheel in the
time domain (wheelrail.stretch, docs/stretch.md) over a transition zone
(ballast stiffness x4 over 10 m) at a few speeds and over a hanging sleeper
(its ballast removed, or over a 1 mm gap), with the supports' envelopes.
Each run is a pool task: plain numbers in, plain arrays out.

The tracks are causal twins (a hysteretic law has no time-domain model):
every spring of the publication's track replaced by its constant-loss
prony twin.  f_max = 1 kHz (the forces that matter here are the wheel on
the track's bounce and the sleeper passing, below 500 Hz; the step is
0.12 / f_max), 10 m absorbing buffers (their reflection is below 2e-5 of
the energy, docs/stretch.md), a smooth rail."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

import wheelrail as wr
from wheelrail.stretch import Stretch

F_MAX = 1000.0             # Hz: the frequency the elements and the step resolve
DT = 0.12 / F_MAX          # s: Newmark's period error (w dt)^2 / 12 within 5 % at F_MAX
BUFFER = 10.0              # m of absorbing track at each periodic end

# ------------------------------------------------------------ transition
#: the soft-pad track of 0.6 m bays; the ballast stiffens linearly from
#: x = 0 to x = TRANSITION m to TRANSITION_FACTOR times its own
TRANSITION_TRACK = ("soft", 0.6)
TRANSITION = 10.0          # m
TRANSITION_FACTOR = 4.0
TRANSITION_BAYS = (-8, 30)  # first bay, bays: x from -4.8 to 13.2 m, the stiff track beyond
TRANSITION_RUN = (-3.0, 12.6)   # m: the wheel's start and end (2.6 m into the stiff track)


def _scaled_ballast(att, factor):
    if att.kind != "sleeper":
        return att
    params = dict(att.params)
    params["k_ballast"] *= factor
    return wr.Attachment.make(att.kind, att.x, **params)


def transition_layout(length=TRANSITION) -> wr.FiniteTrack:
    """The transition over `length` m (0: an abrupt step at x = 0) as a
    finite stretch of the causal twin (the hysteretic track's springs
    scaled along it, then all made causal: each sleeper's ballast is the
    twin of its own stiffness)."""
    pad, bay = TRANSITION_TRACK
    soft = wr.Track.paper(pad, bay)
    stiff = wr.Track(soft.rail, bay, [_scaled_ballast(a, TRANSITION_FACTOR)
                                      for a in soft.attachments], name="the stiff side")
    first, bays = TRANSITION_BAYS
    atts = []
    for a in wr.FiniteTrack.from_periodic(soft, bays, first_bay=first).attachments:
        ramp = min(max(a.x / length, 0.0), 1.0) if length > 0 else float(a.x >= 0.0)
        atts.append(_scaled_ballast(a, 1.0 + (TRANSITION_FACTOR - 1.0) * ramp))
    layout = wr.FiniteTrack(soft.rail, atts, first * bay, (first + bays) * bay, left=soft,
                            right=stiff, name=f"ballast x{TRANSITION_FACTOR:g} over {length:g} m")
    return layout.causal_twin()


def _run(layout, speed, x0, x1):
    """The contact force and the supports' envelope (max over the run) of
    one smooth run, and its CPU time (s)."""
    cpu0 = time.process_time()
    model = Stretch(layout, dt=DT, speed=speed, f_max=F_MAX, buffer=BUFFER,
                    wheels=[{"x0": x0}])
    n = int(round((x1 - x0) / (speed * DT)))
    out = model.run(n)
    env = model.envelope()
    return {"x": model.support_x.copy(), "q_max": float(out["force"][:, 0].max()),
            "q_min": float(out["force"][:, 0].min()),
            "q": out["force"][:, 0].copy(), "q_x": x0 + speed * DT * np.arange(1, n + 1),
            **{k: env[k][0].copy() for k in ("pad_force", "ballast_force", "sleeper")},
            "cpu": time.process_time() - cpu0}


def transition_run(speed, length=TRANSITION):
    """A pool task: the wheel over the transition at `speed` m/s."""
    return _run(transition_layout(length), float(speed), *TRANSITION_RUN)


def static_envelope(layout, load):
    """The largest static pad and ballast force of each sleeper of
    `layout`, the load standing on it (the frequency-domain finite solver
    at 0 Hz, an independent method): {x, pad_force, ballast_force}."""
    cpu0 = time.process_time()
    sleepers = [i for i, a in enumerate(layout.attachments) if a.kind == "sleeper"]
    x = np.array([layout.attachments[i].x for i in sleepers])
    pad, ballast = np.zeros(x.size), np.zeros(x.size)
    for j, i in enumerate(sleepers):
        r = layout.attachment_response(x[j], [0.0])
        a = dict(layout.attachments[i].params)
        w_rail, w_sleeper = r["rail"][0, i].real, r["mass1"][0, i].real
        pad[j] = load * a["k_pad"] * (w_rail - w_sleeper)
        ballast[j] = load * a["k_ballast"] * w_sleeper
    return {"x": x, "pad_force": pad, "ballast_force": ballast, "cpu": time.process_time() - cpu0}


def transition_static(length=TRANSITION):
    """A pool task: the static envelope of the transition."""
    return static_envelope(transition_layout(length), wr.Wheel.paper().load)


# ------------------------------------------------------------ hanging sleeper
#: the layout file the section runs (stiff pads, 0.544 m, with dampers)
HANGING_FILE = Path(__file__).resolve().parents[2] / "examples" / "layouts" / \
    "hanging_sleeper.toml"
HANGING_AT = 0.0           # m: the voided sleeper
HANGING_RUN = (-3.4, 3.4)  # m: the wheel's travel, within the file's 20 bays


HANGING_GAP = 1e-3         # m: the gap under the hanging sleeper (the literature's case)


def remove_ballast(layout, at):
    """`layout` with the sleeper at `at` hanging on its pad: its ballast
    removed (an oscillator of the same pad, law and mass)."""
    atts = []
    for a in layout.attachments:
        if a.kind == "sleeper" and abs(a.x - at) < 1e-6:
            p = dict(a.params)
            a = wr.Attachment.oscillator(a.x, p["k_pad"], p["eta_pad"], p["m_sleeper"]) \
                .with_law("", a.law("pad"))
        atts.append(a)
    return wr.FiniteTrack(layout.rail, atts, layout.x_start, layout.x_end, left=layout.left,
                          right=layout.right, name=f"{layout.name}, ballast removed at {at:g} m")


def gap_ballast(layout, at, gap=HANGING_GAP):
    """`layout` with the sleeper at `at` hanging over a gap: its ballast
    carries no tension and touches once the sleeper has gone down by `gap`
    (the unilateral ballast of docs/stretch.md)."""
    return wr.FiniteTrack(layout.rail, layout.attachments, layout.x_start, layout.x_end,
                          left=layout.left, right=layout.right, ballast_gaps=((at, gap),),
                          name=f"{layout.name}, a {1e3 * gap:g} mm gap under {at:g} m")


#: the section's hanging-sleeper cases: name -> (layout, x) -> layout
HANGING_CASES = {"intact": lambda layout, at: layout, "removed": remove_ballast,
                 "gap": gap_ballast}


def hanging_layout(case):
    """The causal twin of the example file's track, intact or with the
    sleeper at HANGING_AT hanging (`case` a key of HANGING_CASES)."""
    filed = wr.FiniteTrack.from_toml(HANGING_FILE).causal_twin()
    track = filed.left                      # the file's [track], made causal
    first = int(round(filed.x_start / track.bay))
    bays = int(round(filed.length / track.bay))
    intact = wr.FiniteTrack.from_periodic(track, bays, first_bay=first, name="intact")
    return HANGING_CASES[case](intact, HANGING_AT)


def hanging_run(case, speed):
    """A pool task: the wheel over the stretch of one hanging-sleeper case."""
    return _run(hanging_layout(case), float(speed), *HANGING_RUN)
