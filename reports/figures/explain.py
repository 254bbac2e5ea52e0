"""Why our numbers differ from the publication's: is there a
physically plausible sleeper/ballast/pad parameter set that reproduces the
publication's stated receptance features, and does it then also reproduce
its steady-state harmonics while keeping the means?

Method: fit the stiff-pad track (bay 0.544 m) to the four receptance
features the publication states (Fig. 5) with wr.fit_track, then *predict*
without further fitting: the soft-pad anti-resonance (the same sleepers and
ballast under a soft pad) and the smooth-rail harmonics and mean rail
displacement of both pads at the main speed.  The sensitivity table says
which parameters could move the harmonics at all.  The paper cases stay
Table 1; the fitted variant is shown beside them, labelled as such."""
from __future__ import annotations

import warnings

import numpy as np

import wheelrail as wr

from .. import analysis, comparison, tasks
from ..registry import figure
from .common import C_WITH, C_WITHOUT, Figure, Table, fmt, fmt_hz, new_figure, panel_label, png_uri

BAY = 0.544
#: the publication's stated features (published.toml id -> feature name)
FEATURES = {"rec.track": "resonance1", "rec.anti": "antiresonance1", "rec.pads": "resonance2",
            "rec.pp": "pinned_pinned"}
#: what is fitted: the parameters the stiff-pad features are most sensitive to
FIT = ["sleeper.k_pad", "sleeper.m_sleeper", "sleeper.k_ballast"]
#: the sensitivity table's parameters
SENS = ["sleeper.m_sleeper", "sleeper.k_ballast", "sleeper.eta_ballast", "sleeper.k_pad",
        "rail.kappa"]
VARIANT = "fitted"


def _case(ctx, track, kind="smooth"):
    return case_of(ctx.settings, track, kind)


def case_of(s, track, kind="smooth"):
    """The wr.Case of a variant track at the main speed (settings `s`)."""
    length = s.smooth_bays * BAY if kind == "smooth" else s.rough_length
    return wr.Case(track, speed=s.speed, kind=kind, seed=s.seed, length=length, step=s.step,
                   memory=s.memory, f_max=s.f_max, adjust_step=s.adjust_step)


def _with_sleeper(track, values, name):
    """``track`` with its sleepers' parameters replaced by ``values`` (those given)."""
    atts = [wr.Attachment.make("sleeper", a.x, **{n: values.get(n, v) for n, v in a.params})
            if a.kind == "sleeper" else a for a in track.attachments]
    return wr.Track(track.rail, track.bay, atts, name=f"{track.name} ({name})")


def _fitted(ctx, items):
    """(FitResult, {(pad, dampers): fitted variant}): the stiff-pad track
    fitted to the stated features; the soft-pad variant keeps its pad and
    takes the fitted sleeper and ballast (the same sleepers and ballast)."""
    stated = {FEATURES[i]: items[i]["value"] for i in FEATURES}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", wr.FitWarning)  # kept in fit.warnings
        fit = wr.fit_track(ctx.track("stiff", BAY, False), wr.FeatureData(stated), FIT)
    values = {p.split(".")[1]: v for p, v in zip(FIT, fit.values)}
    shared = {k: v for k, v in values.items() if k != "k_pad"}
    variants = {("stiff", False): fit.track,
                ("stiff", True): _with_sleeper(ctx.track("stiff", BAY, True), values,
                                               "fitted variant"),
                ("soft", False): _with_sleeper(ctx.track("soft", BAY, False), shared,
                                               "fitted sleeper and ballast")}
    return fit, variants


def _variant_jobs(ctx, variants):
    """[(key, case)] of the fitted variants' runs (smooth without dampers;
    rough with and without dampers for the stiff pad, seed
    ``settings.seed``) under the variant keys, so that reports.analysis
    treats them like the paper cases."""
    jobs = [(analysis.smooth_key(ctx, pad, BAY, False, VARIANT), _case(ctx, variants[(pad, False)]))
            for pad in ("stiff", "soft")]
    jobs += [(analysis.rough_key(ctx, "stiff", BAY, d, variant=VARIANT),
              _case(ctx, variants[("stiff", d)], "rough")) for d in (False, True)]
    return jobs


def _fit_and_start(ctx):
    """The fit (in this process), then its variants' runs started on the
    pool: (fit, variants, jobs, tasks.Gathered of their results)."""
    items = {it["id"]: it for it in comparison.load()["result"]}
    fit, variants = _fitted(ctx, items)
    jobs = _variant_jobs(ctx, variants)
    return fit, variants, jobs, tasks.start_cases(ctx, "explain-fitted", [c for _, c in jobs])


def _sensitivity(ctx):
    """The sensitivity table's elasticities (wr.sensitivity on the pool); the
    base point's smooth run is the sweep's (the same case: Table 1's track,
    the main speed, the report's settings).  Without the half-step check:
    the table shows the elasticities only, and the check would double its
    runs (ten kernels, a tenth of the report's); the test suite checks the
    method's convergence."""
    key = analysis.smooth_key(ctx, "stiff", BAY, False)
    sweep = ctx.cache.get("sweep")
    base = sweep.case(key) if sweep is not None else ctx.results.get(key)
    return wr.sensitivity(ctx.track("stiff", BAY, False), ["harmonic1", "resonance1.f_hz",
                          "antiresonance1.f_hz", "resonance2.f_hz"], SENS, case=_case(
                          ctx, ctx.track("stiff", BAY, False)), executor=ctx.pool,
                          workers=ctx.workers, base_runs=None if base is None else {"smooth": base},
                          check=False)


def start(ctx):
    """Start the section's work (it needs no sweep result): the fit and its
    runs, and the sensitivity table, each on a thread of this process that
    queues its cases on the pool."""
    return (tasks.in_thread(ctx, ("explain-fit",), _fit_and_start, ctx),
            tasks.in_thread(ctx, ("explain-sensitivity",), _sensitivity, ctx))


def _largest(ctx, attr, lo, hi, variant):
    """Largest single-seed attenuation (dB) of the stiff 0.544 m track over the nominal bands lo..hi."""
    c, A = analysis.attenuation(ctx, "stiff", BAY, attr, variant=variant)
    nominal = wr.spectra.nominal(c)
    return float(np.max(A[(nominal >= lo) & (nominal <= hi)]))


def _mean_w(ctx, key):
    r = ctx.results[key]
    return float(r.rail_displacement[ctx.steady(r)].mean())


@figure("20", "explain", "A track fitted to the publication's receptance features, and what it "
        "predicts")
def fig_explain(ctx, spec):
    s = ctx.settings
    items = {it["id"]: it for it in comparison.load()["result"]}
    fit_job, sens_job = start(ctx)
    fit, variants, jobs, runs = fit_job.result()
    stiff_fit, soft_fit = variants[("stiff", False)], variants[("soft", False)]
    for (k, _), r in zip(jobs, runs.result()):
        ctx.results[k] = r
    keys = {pad: analysis.smooth_key(ctx, pad, BAY, False, VARIANT) for pad in ("stiff", "soft")}
    paper = {pad: analysis.smooth_key(ctx, pad, BAY, False) for pad in ("stiff", "soft")}

    # the receptances, Table 1 against the fitted variant
    f = np.geomspace(s.f_lo, s.f_hi, s.receptance_points)
    fig, ax = new_figure(2, 1, height=5.6)
    for row, (pad, variant) in enumerate((("stiff", stiff_fit), ("soft", soft_fit))):
        a = ax[row][0]
        a.loglog(f, np.abs(ctx.track(pad, BAY, False).receptance(BAY / 2, BAY / 2, f)),
                 color=C_WITHOUT, label="Table 1")
        a.loglog(f, np.abs(variant.receptance(BAY / 2, BAY / 2, f)), color=C_WITH,
                 label="fitted variant")
        stated = [items[i]["value"] for i in FEATURES] if pad == "stiff" else \
            [items["rec.anti_soft"]["value"]]
        for v in stated:
            a.axvline(v, color="0.5", lw=0.8, ls=":")
        a.set_ylabel("|G| (m/N)")
        panel_label(a, f"({'ab'[row]}) {pad} pad, bay {BAY} m, mid-span "
                       f"({'fitted to' if pad == 'stiff' else 'predicted against'} the stated "
                       "features, dotted)")
    ax[1][0].set_xlabel("frequency (Hz)")
    ax[0][0].legend(loc="lower left")
    fig.tight_layout()
    uri = png_uri(fig)

    feats = {pad: wr.receptance_features(t) for pad, t in (("stiff", stiff_fit), ("soft", soft_fit))}
    base = {pad: wr.receptance_features(ctx.track(pad, BAY, False)) for pad in ("stiff", "soft")}
    rows = [[items[i]["quantity"], fmt_hz(items[i]["value"]), fmt_hz(base["stiff"][n].f_hz),
             fmt_hz(feats["stiff"][n].f_hz), "fitted"] for i, n in FEATURES.items()]
    rows.append([items["rec.anti_soft"]["quantity"], fmt_hz(items["rec.anti_soft"]["value"]),
                 fmt_hz(base["soft"]["antiresonance1"].f_hz),
                 fmt_hz(feats["soft"]["antiresonance1"].f_hz), "predicted"])
    ratio, mean_change = {}, {}
    for pad in ("stiff", "soft"):
        for attr, scale, unit, pid in (("contact_force", 1e-3, "kN", "q1"),
                                       ("rail_displacement", 1e6, "μm", "w1"),
                                       ("wheel_displacement", 1e6, "μm", "z1")):
            item = items[f"steady.{pad}.{pid}"]
            ours = analysis.harmonics(ctx, paper[pad], attr)[1][1] * scale
            pred = analysis.harmonics(ctx, keys[pad], attr)[1][1] * scale
            ratio[(pad, pid)] = (ours / item["value"], pred / item["value"])
            rows.append([item["quantity"] + f" ({unit})", fmt(item["value"], 4), fmt(ours, 4),
                         fmt(pred, 4), "predicted"])
        w0, w1 = _mean_w(ctx, paper[pad]) * 1e6, _mean_w(ctx, keys[pad]) * 1e6
        mean_change[pad] = 100 * (w1 / w0 - 1)
        rows.append([f"{pad}: mean rail displacement, smooth rail (μm)", "–", fmt(w0, 4),
                     fmt(w1, 4), f"{100 * (w1 / w0 - 1):+.1f} %".replace("-", "−")])
    att = {}
    for i, attr in (("att.stiff.544.w", "rail_displacement"), ("att.stiff.544.q", "contact_force")):
        lo, hi = items[i]["bands"]
        att[i] = (items[i]["value"], _largest(ctx, attr, lo, hi, ""),
                  _largest(ctx, attr, lo, hi, VARIANT))
        rows.append([items[i]["quantity"] + f" (dB, seed {s.seed})"] +
                    [fmt(v, 3) for v in att[i]] + ["predicted"])
    fit_tab = Table("Stated features fitted, the rest predicted (bay 0.544 m, no dampers, "
                    f"{s.speed:g} m/s)", ["quantity", "publication", "ours, Table 1",
                                          "ours, fitted variant", "role"], rows)
    par_rows = [[n, fmt(v0, 4), fmt(v, 4), fmt(sd, 2)]
                for n, v0, v, sd in zip(fit.params, fit.start, fit.values, fit.sigma)]
    par_tab = Table("The fitted variant's parameters (uncertainty from the features' scatter about "
                    "the fit)", ["parameter", "Table 1", "fitted", "± (1 s.d.)"], par_rows,
                    note=" ".join(fit.warnings))

    sens = sens_job.result()
    sens_tab = Table("Elasticities d ln q / d ln p of the stiff-pad track (Table 1; harmonic1: "
                     "contact force, smooth rail)", ["quantity"] + SENS,
                     [[q] + [f"{e:+.2f}".replace("-", "−") for e in sens.elasticity[i]]
                      for i, q in enumerate(sens.quantities)],
                     note=f"Central differences over ±{100 * sens.step:g} % of each parameter, "
                          "one run per point (wr.sensitivity without its half-step check).")
    q_need = 1.0 / ratio[("stiff", "q1")][0]
    q_got = ratio[("stiff", "q1")][1] / ratio[("stiff", "q1")][0]
    dmean = mean_change["stiff"]
    # "explains": the publication's Q1 and rail attenuation within 10 %, the means within 1 %
    a_pub, _, a_fit = att["att.stiff.544.w"]
    explains = (abs(ratio[("stiff", "q1")][1] - 1.0) < 0.1 and abs(dmean) < 1.0
                and abs(a_fit / a_pub - 1.0) < 0.1)
    verdict = "explains" if explains else "does not explain"
    dtext = f"{dmean:+.1f} %".replace("-", "−")
    changes = ", ".join(f"{p} ×{v / v0:.3g}" for p, v0, v in zip(fit.params, fit.start, fit.values))
    caption = (f"Receptance at mid-span, Table 1 and the variant fitted to the publication's stated "
               f"stiff-pad features ({changes}). Matching the publication's first contact-force "
               f"harmonic needs ×{q_need:.2f} Table 1's; the fitted variant gives ×{q_got:.2f}, "
               f"and moves the stiff-pad mean rail displacement by {dtext} (the means must "
               f"stay within 1 %); the largest rail-displacement attenuation of the stiff-pad "
               f"dampers becomes {fmt(att['att.stiff.544.w'][2], 3)} dB (Table 1 "
               f"{fmt(att['att.stiff.544.w'][1], 3)}, publication "
               f"{fmt(att['att.stiff.544.w'][0], 3)} dB): fitting the stated features {verdict} the "
               "harmonics and the attenuations. The stated "
               "features are read from a figure (≈), so the fitted values' uncertainties, from the "
               "misfit alone, understate the real ones.")
    return Figure(caption, uri, [fit_tab, par_tab, sens_tab],
                  summary=f"The fitted variant {verdict} the harmonics and attenuations: stiff-pad "
                          f"Q₁ ×{q_got:.2f} of Table 1's (×{q_need:.2f} needed), rail attenuation "
                          f"{fmt(a_fit, 3)} dB (publication {fmt(a_pub, 3)} dB)")
