"""Alternative readings of the model: could the publication have
meant something else by its support model, such that its steady-state
harmonics follow from Table 1 while its means stay?

Each reading is a labelled variant of the stiff-pad track (bay 0.544 m, no
dampers) run beside Table 1, which stays the paper case:

* full sleeper: the whole sleeper's mass under each rail seat instead of
  half of it;
* viscous: the pad and ballast loss factors read as viscous dashpots,
  c = eta k / omega_ref, tuned at the Table 1 track resonance, so K(f) of
  each support equals Table 1's at f_ref and differs elsewhere (expressed
  as a measured-impedance attachment, the library's hysteretic sleeper
  cannot hold a dashpot);
* swapped: the pad under the sleeper and the ballast under the rail (the
  stiffnesses and loss factors exchanged);
* parallel: pad and ballast side by side between rail and ground, the
  sleeper mass riding on the rail (a measured-impedance attachment);
* finite: a truncated row of supports (free or pinned rail ends) instead of
  the infinite periodic track.  There is no moving-wheel kernel of a finite
  track, so it is compared by the receptance at V/l and 2V/l, the
  frequencies of the first two harmonics, which in the linear limit set
  their amplitudes."""
from __future__ import annotations

import numpy as np

import wheelrail as wr

from .. import analysis, comparison, tasks, untried, yardstick
from ..context import build_cases
from ..registry import figure
from .common import C_WITH, C_WITHOUT, Figure, Table, fmt, fmt_hz, new_figure, panel_label, png_uri
from .explain import BAY, _case, _largest, _mean_w, _with_sleeper, case_of

#: the whole sleeper's mass (kg): Table 1's half-sleeper (131 kg) carries one rail seat
FULL_SLEEPER = 262.0
#: log-spaced rows of a measured-impedance table: linear interpolation between
#: rows 0.3 % apart in frequency is exact to ~1e-6 of K for the smooth K(f) here
TABLE_ROWS = 3000
FEATURE_NAMES = ("resonance1", "antiresonance1", "resonance2", "pinned_pinned")
#: a reading "explains" the publication when both harmonics are within 10 %
#: (well outside the ~1 % of reading them off its figure, well inside the
#: 38 % gap) and the mean rail displacement within the 1 % the means agree to
HARMONIC_TOL = 0.10
MEAN_TOL = 0.01


def _series(kp, kb, m, w):
    """Dynamic stiffness (N/m) of pad kp in series with the sleeper mass m
    on ballast kb (complex stiffnesses at angular frequency w)."""
    kb_m = kb - m * w * w
    return kp * kb_m / (kp + kb_m)


def _table_f(ctx, f_ref):
    """The frequencies (Hz) of a measured table: 0, log-spaced to twice the
    highest frequency any figure or kernel asks for (held beyond), and f_ref
    exactly, so that K(f_ref) is a table row and not an interpolation."""
    s = ctx.settings
    f_top = 2.0 * max(s.f_max, s.f_hi)
    return np.unique(np.concatenate(([0.0, f_ref], np.geomspace(0.1, f_top, TABLE_ROWS))))


def _measured(track, name, stiffness, f):
    """``track`` with each sleeper replaced by a measured attachment K(f) = stiffness(att, w)."""
    atts = [wr.Attachment.measured(a.x, f, stiffness(dict(a.params), 2 * np.pi * f))
            if a.kind == "sleeper" else a for a in track.attachments]
    return wr.Track(track.rail, track.bay, atts, name=f"{track.name} ({name})")


def viscous(ctx, track, f_ref):
    """Pad and ballast as viscous dashpots c = eta k / (2 pi f_ref)."""
    w_ref = 2 * np.pi * f_ref

    def K(p, w):
        kp = p["k_pad"] + 1j * w * p["eta_pad"] * p["k_pad"] / w_ref
        kb = p["k_ballast"] + 1j * w * p["eta_ballast"] * p["k_ballast"] / w_ref
        return _series(kp, kb, p["m_sleeper"], w)
    return _measured(track, f"viscous at {f_ref:.4g} Hz", K, _table_f(ctx, f_ref))


def parallel(ctx, track):
    """Pad and ballast side by side to ground, the sleeper mass on the rail."""
    def K(p, w):  # hysteretic: i eta sgn(w), so that the static stiffness is real
        sgn = 1j * np.sign(w)
        return (p["k_pad"] * (1 + sgn * p["eta_pad"]) + p["k_ballast"] * (1 + sgn * p["eta_ballast"])
                - p["m_sleeper"] * w * w)
    return _measured(track, "pad and ballast in parallel", K, _table_f(ctx, 1.0))


def swapped(track):
    p = dict(next(a for a in track.attachments if a.kind == "sleeper").params)
    return _with_sleeper(track, {"k_pad": p["k_ballast"], "eta_pad": p["eta_ballast"],
                                 "k_ballast": p["k_pad"], "eta_ballast": p["eta_pad"]},
                         "pad and ballast swapped")


def variants(ctx, dampers=False):
    """{variant key: (label, track)} of the stiff-pad readings, with or
    without the rail dampers (the reading changes the sleepers only; the
    viscous reading is tuned at the undamped Table 1 resonance either way)."""
    base = ctx.track("stiff", BAY, dampers)
    f_ref = wr.receptance_features(ctx.track("stiff", BAY, False))["resonance1"].f_hz
    return {"full_sleeper": (f"full sleeper, {FULL_SLEEPER:g} kg",
                             _with_sleeper(base, {"m_sleeper": FULL_SLEEPER}, "full sleeper")),
            "viscous": (f"viscous damping, c = ηk/ω at {f_ref:.4g} Hz", viscous(ctx, base, f_ref)),
            "swapped": ("pad and ballast swapped", swapped(base)),
            "parallel": ("pad and ballast in parallel, sleeper on the rail", parallel(ctx, base))}


def _jobs(ctx):
    """[(key, case)]: the smooth runs (no dampers) and the rough runs with
    and without dampers (seed ``settings.seed``) of every reading and of
    Table 1, under variant keys "reading.<key>" so that reports.analysis
    treats them like paper cases; the damper readings with dampers only."""
    jobs = []
    for d in (False, True):
        tracks = {"": ctx.track("stiff", BAY, d)}
        tracks.update({"reading." + k: t for k, (_, t) in variants(ctx, d).items()})
        for v, t in tracks.items():
            if not d:
                jobs.append((analysis.smooth_key(ctx, "stiff", BAY, False, v), _case(ctx, t)))
            jobs.append((analysis.rough_key(ctx, "stiff", BAY, d, variant=v),
                         _case(ctx, t, "rough")))
    for k, (_, t) in untried.damper_readings(ctx.track("stiff", BAY, True)).items():
        v = "reading.damper." + k
        jobs.append((analysis.rough_key(ctx, "stiff", BAY, True, variant=v), _case(ctx, t, "rough")))
    return jobs


def _run(ctx):
    """The readings' runs in ctx.results (those of Table 1 are the sweep's;
    the damper readings are compared with Table 1's run without dampers),
    and Eq. 16's run."""
    eq16, (todo, runs) = start(ctx)
    for v in ("reading.damper." + k for k in untried.damper_readings(ctx.track("stiff", BAY, True))):
        ctx.results[analysis.rough_key(ctx, "stiff", BAY, False, variant=v)] = \
            ctx.results[analysis.rough_key(ctx, "stiff", BAY, False)]
    for (k, _), r in zip(todo, runs.result()):
        ctx.results[k] = r
    # Eq. 16 as printed: the fixed-point kernel, smooth rail
    key = analysis.smooth_key(ctx, "stiff", BAY, False, EQ16)
    if key not in ctx.results:
        ctx.results[key], ctx.cache["eq16_checks"] = eq16.result()


def _eq16_run(s):
    """A pool task (settings in, numbers out): the smooth run of Table 1's
    stiff-pad track on Eq. 16's fixed-point kernel, and the kernel's checks."""
    base = wr.Track.paper(pad="stiff", bay=BAY, dampers=False)
    case = case_of(s, base)
    _, fp, checks = untried.fixed_point_kernel(case, base)
    return case.run(kernel=fp, track=base), checks


def start(ctx):
    """Start the readings' runs that the sweep does not make, and Eq. 16's
    run (on the report's pool, if any): (Eq. 16's future, (jobs, their
    tasks.Gathered))."""
    if "readings-start" not in ctx.cache:
        sweep = {k for k, _ in build_cases(ctx.settings)}
        todo = [(k, c) for k, c in _jobs(ctx) if k not in sweep]
        ctx.cache["readings-start"] = (todo, tasks.start_cases(ctx, "readings",
                                                               [c for _, c in todo]))
    return ctx.background(("eq16",), _eq16_run, ctx.settings), ctx.cache["readings-start"]


#: the variant key of Eq. 16's run
EQ16 = "reading.eq16"


def _damper_table(ctx, items, base_att):
    """The damper readings' largest attenuations (stiff, 0.544 m, seed
    ``settings.seed``) against Table 1's and the publication's."""
    ids = ("att.stiff.544.w", "att.stiff.544.q")
    pub = [items[i]["value"] for i in ids]
    sd = [comparison.ours(ctx, items[i]).sd for i in ids]
    rows = [["publication"] + [fmt(v, 3) for v in pub] + ["–", "–"],
            ["Table 1 (the paper case)"] + [fmt(v, 3) for v in base_att] + ["×1", "–"]]
    found = {}
    for k, (label, t) in untried.damper_readings(ctx.track("stiff", BAY, True)).items():
        v = "reading.damper." + k
        att = [_largest(ctx, attr, *items[i]["bands"], v)
               for i, attr in zip(ids, ("rail_displacement", "contact_force"))]
        ok = all(yardstick.agrees(a, p, "dB", sd_) for a, p, sd_ in zip(att, pub, sd))
        found[k] = (label, att, ok)
        rows.append([label] + [fmt(a, 3) for a in att]
                    + [f"×{att[1] / base_att[1]:.2f}",
                       "explains the miss" if ok else "does not explain the miss"])
    tab = Table("The rail-damper readings: largest attenuation in the pinned–pinned bands "
                f"(stiff pad, bay {BAY} m, seed {ctx.settings.seed}; the harmonics of the smooth "
                "rail have no dampers, so these readings cannot change them)",
                ["reading", "rail displacement (dB)", "contact force (dB)",
                 "contact force / Table 1", "verdict (yardstick, the seed spread of Fig. 16)"],
                rows, note="Per damper: Table 1's values for one of a pair of dampers per bay on "
                           "each rail (masses and stiffnesses doubled, frequencies kept); per "
                           "track: one damper's values shared by the two rails (halved); quarter: "
                           "Table 1's damper at l/4 instead of mid-span.")
    return tab, found


#: bays of the truncated support rows (a receptance of one costs milliseconds)
FINITE_BAYS = (10, 20, 40, 80)


def finite_receptance(track, n_bays, end, f):
    """Receptance (m/N) at mid-span and over the sleeper of the central bay
    of ``n_bays`` bays of ``track`` whose rail ends are ``end``."""
    ft = wr.FiniteTrack.from_periodic(track, n_bays, left=end, right=end)
    x0 = (n_bays // 2) * track.bay
    return (ft.receptance(x0 + track.bay / 2, x0 + track.bay / 2, f),
            ft.receptance(x0, x0, f))


def _pct(x):
    return f"{100 * x:+.1f} %".replace("-", "−")


@figure("21", "explain", "Alternative readings of the model beside Table 1 (stiff pad, bay "
        "0.544 m, {speed:g} m/s)")
def fig_readings(ctx, spec):
    s = ctx.settings
    items = {it["id"]: it for it in comparison.load()["result"]}
    pub_q = [items["steady.stiff.q1"]["value"], items["steady.stiff.q2"]["value"]]
    pub_w = items["rand.stiff.w_mean"]["value"]
    base = ctx.track("stiff", BAY, False)
    readings = variants(ctx)
    _run(ctx)
    att_ids = ("att.stiff.544.w", "att.stiff.544.q")

    rows, found = [], {}
    w_base = _mean_w(ctx, analysis.smooth_key(ctx, "stiff", BAY, False)) * 1e6
    all_rows = [("", "Table 1 (the paper case)", base)] + \
        [(k, label, t) for k, (label, t) in readings.items()] + \
        [("eq16", "Eq. 16 as printed: fixed-point kernel g(Vt, Vt, t − τ)", base)]
    for k, label, t in all_rows:
        key = analysis.smooth_key(ctx, "stiff", BAY, False, "reading." + k if k else "")
        q = analysis.harmonics(ctx, key, "contact_force")[1][1:3] * 1e-3
        w = _mean_w(ctx, key) * 1e6
        feats = wr.receptance_features(t)
        att = [float("nan"), float("nan")] if k == "eq16" else \
            [_largest(ctx, attr, *items[i]["bands"], "reading." + k if k else "")
             for i, attr in zip(att_ids, ("rail_displacement", "contact_force"))]
        found[k] = (q[0] / pub_q[0], q[1] / pub_q[1], w / w_base - 1, *att)
        rows.append([label, fmt(q[0], 4), fmt(q[1], 4), f"×{found[k][0]:.3f}",
                     f"×{found[k][1]:.3f}", fmt(w, 4), _pct(found[k][2]),
                     fmt(att[0], 3) if k != "eq16" else "not run", fmt(att[1], 3) if k != "eq16" else "not run"]
                    + [fmt_hz(feats[n].f_hz) if n in feats else "–" for n in FEATURE_NAMES])
    rows.insert(0, ["publication", fmt(pub_q[0], 4), fmt(pub_q[1], 4), "×1", "×1",
                    fmt(pub_w, 4) + " (rough rail)", "–"] + [fmt(items[i]["value"], 3)
                                                              for i in att_ids] + [fmt_hz(items[i]["value"]) for i in
                              ("rec.track", "rec.anti", "rec.pads", "rec.pp")])
    tab = Table(f"The readings' first two contact-force harmonics (smooth rail, {s.speed:g} m/s), "
                "mean rail displacement (smooth rail; Table 1's reproduces the publication's "
                "rough-rail mean, so a reading must keep it), the rail dampers' largest "
                "attenuation in the pinned–pinned bands and receptance features at mid-span",
                ["reading", "Q₁ (kN)", "Q₂ (kN)", "Q₁ / publication", "Q₂ / publication",
                 "mean w (μm)", "mean w change from Table 1",
                 f"rail-displacement attenuation (dB, seed {s.seed})",
                 f"contact-force attenuation (dB, seed {s.seed})", "resonance", "anti-resonance",
                 "2nd resonance", "pinned–pinned"], rows,
                note="Features as wr.receptance_features finds them: where a reading's pad "
                     "resonance is damped away, its 2nd resonance is the pinned–pinned one.")

    # the truncated support row, by the receptance at the harmonics' frequencies
    fh = np.array([1.0, 2.0]) * s.speed / BAY
    g_mid, g_sl = base.receptance(BAY / 2, BAY / 2, fh), base.receptance(0.0, 0.0, fh)
    f_rows, var = [], {}
    for end in ("free", "pinned"):
        for n in FINITE_BAYS:
            m, sl = finite_receptance(base, n, end, fh)
            r_mid, r_var = np.abs(m / g_mid), np.abs((m - sl) / (g_mid - g_sl))
            var[(n, end)] = r_var
            f_rows.append([f"{n} bays, {end} ends"] + [f"×{v:.4f}" for v in (*r_mid, *r_var)])
    f_tab = Table("A finite row of supports against the infinite track: |G| at mid-span, and the "
                  "variation along the bay |G(mid-span) − G(sleeper)| that drives the parametric "
                  f"excitation, at V/l = {fh[0]:.4g} Hz and 2V/l = {fh[1]:.4g} Hz (central bay)",
                  ["support row", "|G| at V/l", "|G| at 2V/l", "variation at V/l",
                   "variation at 2V/l"], f_rows)

    f = np.geomspace(s.f_lo, s.f_hi, s.receptance_points)
    fig, ax = new_figure(1, 1, height=3.6)
    a = ax[0][0]
    a.loglog(f, np.abs(base.receptance(BAY / 2, BAY / 2, f)), color=C_WITHOUT, lw=2,
             label="Table 1")
    for (label, t), c in zip(readings.values(), (C_WITH, "C2", "C3", "C4")):
        a.loglog(f, np.abs(t.receptance(BAY / 2, BAY / 2, f)), color=c, lw=1, label=label)
    for i in ("rec.track", "rec.anti", "rec.pads", "rec.pp"):
        a.axvline(items[i]["value"], color="0.5", lw=0.8, ls=":")
    a.set_xlabel("frequency (Hz)")
    a.set_ylabel("|G| (m/N)")
    a.legend(loc="lower left", fontsize=7)
    panel_label(a, f"stiff pad, bay {BAY} m, mid-span (publication's stated features dotted)")
    fig.tight_layout()
    uri = png_uri(fig)

    ok = {k: abs(q1 - 1) < HARMONIC_TOL and abs(q2 - 1) < HARMONIC_TOL and abs(dw) < MEAN_TOL
          for k, (q1, q2, dw, *_) in found.items()}
    # the closest reading: the smallest worst-harmonic misfit, in log (×2 and ×0.5 alike)
    best = min(readings, key=lambda k: max(abs(np.log(found[k][0])), abs(np.log(found[k][1]))))
    # the finite rows: the variation along the bay at hV/l against the factor
    # the publication's harmonic h needs (its linear-limit indicator)
    need = np.array([1 / found[""][0], 1 / found[""][1]])
    fits = [k for k, r in var.items() if np.all(np.abs(r / need - 1) < HARMONIC_TOL)]
    longest = max(FINITE_BAYS)
    conv = max(float(np.max(np.abs(var[(longest, e)] - 1))) for e in ("free", "pinned"))
    spread = (min(float(r[0]) for r in var.values()), max(float(r[0]) for r in var.values()))
    finite_text = (
        f"A finite row of supports changes the variation of the receptance along the bay, the "
        f"linear-limit indicator of the harmonics, by ×{spread[0]:.2f} to ×{spread[1]:.2f} at "
        f"V/l ({min(FINITE_BAYS)} to {longest} bays, free or pinned ends; {longest} bays are "
        f"within {100 * conv:.2g} % of the infinite track); the publication needs ×{need[0]:.2f} "
        f"at V/l and ×{need[1]:.2f} at 2V/l together, which "
        + (f"{', '.join(f'{n} bays with {e} ends' for n, e in fits)} give{'s' if len(fits) == 1 else ''} "
           "within the tolerance, so a truncated row cannot be ruled out without a finite-track "
           "kernel" if fits else "no row gives within the tolerance, so a truncated row does "
           "not explain the harmonics in the linear limit") + ".")
    pub_att = [items[i]["value"] for i in att_ids]
    parts = "; ".join(f"{readings[k][0]}: Q₁ ×{found[k][0]:.2f}, Q₂ ×{found[k][1]:.2f} of the "
                      f"publication's, mean {_pct(found[k][2])}, attenuation {fmt(found[k][3], 3)} "
                      f"/ {fmt(found[k][4], 3)} dB" for k in readings)
    explained = [readings[k][0] for k in readings if ok[k]]
    verdict = (f"{', '.join(explained)} reproduce{'s' if len(explained) == 1 else ''} the "
               "publication's harmonics with its means" if explained else
               "no reading reproduces the publication's harmonics while keeping its means")
    # Eq. 16 as printed, and the damper readings
    q1, q2, dw = found["eq16"][:3]
    eq16_ok = ok["eq16"]
    i_err, q_err = ctx.cache.get("eq16_checks", (float("nan"), float("nan")))
    eq16_text = (f"Eq. 16 as printed (the fixed-point kernel g(Vt, Vt, t − τ), run by the project "
                 f"through wr.Kernel.from_table) gives Q₁ ×{q1:.2f} and Q₂ ×{q2:.2f} of the "
                 f"publication's harmonics (×{q1 / found[''][0]:.2f} and ×{q2 / found[''][1]:.2f} of "
                 f"the moving source's) and moves the mean rail displacement by {_pct(dw)}: it "
                 + ("explains" if eq16_ok else "does not explain") + " the harmonics' miss and "
                 "breaks the means that the moving source reproduces (its table: lag 0 the moving "
                 f"table's; the same quadrature gives libwr's moving table within {100 * q_err:.2g} %, "
                 f"the phase spline is within {i_err:.1g} of the exact row)")
    d_tab, d_found = _damper_table(ctx, items, found[""][3:5])
    d_ok = [lab for lab, _, good in d_found.values() if good]
    damper_text = ("The damper readings: " + "; ".join(
        f"{lab}: {fmt(att[0], 3)} / {fmt(att[1], 3)} dB" for lab, att, _ in d_found.values())
        + (f" — {', '.join(d_ok)} reach{'es' if len(d_ok) == 1 else ''} the publication's "
           "attenuation" if d_ok else " — none reaches the publication's attenuation by the "
           "yardstick, so the damper reading does not explain the stiff-pad attenuation miss"))
    ctx.cache["readings_outcome"] = f"{eq16_text}. {damper_text}."
    ctx.cache["eq16_sentence"] = (f"as printed it gives Q₁ ×{q1:.2f} and Q₂ ×{q2:.2f} of the "
                                  f"publication's harmonics and moves the mean rail displacement by "
                                  f"{_pct(dw)}, so it "
                                  + ("explains" if eq16_ok else "does not explain")
                                  + " the harmonics' miss")
    caption = (f"Receptance of the alternative readings of the support model beside Table 1. "
               f"Table 1 gives Q₁ ×{found[''][0]:.2f} and Q₂ ×{found[''][1]:.2f} of the "
               f"publication's harmonics and a largest damper attenuation of "
               f"{fmt(found[''][3], 3)} dB (rail displacement) / {fmt(found[''][4], 3)} dB "
               f"(contact force) against the publication's {fmt(pub_att[0], 3)} / "
               f"{fmt(pub_att[1], 3)} dB; {parts}. The closest reading "
               f"is {readings[best][0]} (Q₁ ×{found[best][0]:.2f}, Q₂ ×{found[best][1]:.2f}). {finite_text} Verdict (harmonics within "
               f"{100 * HARMONIC_TOL:g} %, mean within {100 * MEAN_TOL:g} %): {verdict}. The "
               "attenuations are of one roughness realisation, the paper cases' spread over "
               f"realisations (Figure 16) bounds their scatter. {eq16_text}. {damper_text}.")
    return Figure(caption, uri, [tab, d_tab, f_tab],
                  summary=f"{verdict[0].upper()}{verdict[1:]} (closest: {readings[best][0]}, Q₁ "
                          f"×{found[best][0]:.2f}, Q₂ ×{found[best][1]:.2f} of the publication's)")
