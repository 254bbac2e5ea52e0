/* test_stretch_gap.c — the unilateral ballast with a gap (the hanging
 * sleeper) on the time-domain stretch, against its two linear limits: gap
 * 0 in compression is the bilateral sleeper, a gap that never closes is the
 * removed ballast, and in between the static ballast force follows from
 * superposing those two linear solutions by hand. */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

#define BAYS 20
#define MID (BAYS / 2) /* the sleeper at x = 0 */


static int causal_track(wr_track_config *tc)
{
    if (wr_track_config_paper(tc, WR_PAD_SOFT, 0.6, 0))
        return -1;
    return wr_track_config_make_causal(tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
}

/* kind 0 intact, 1 the ballast of the sleeper at 0 removed, 2 a gap there. */
static wr_stretch *make(const wr_track_config *tc, int kind, double gap, double x0,
                        double speed, wr_attachment *buf)
{
    wr_stretch_config sc;
    wr_ballast_gap g;
    wr_error e;
    wr_stretch *s;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    if (kind == 1) { /* the sleeper keeps its pad and mass */
        wr_attachment a = wr_attachment_oscillator(buf[MID].x, buf[MID].param[0],
                                                   buf[MID].param[1], buf[MID].param[2]);
        a.law[0] = buf[MID].law[0];
        buf[MID] = a;
    }
    g.x = buf[MID].x;
    g.gap = gap;
    if (kind == 2) {
        sc.layout.gaps = &g;
        sc.layout.n_gaps = 1;
    }
    sc.dt = 0.002 / 40.0;
    sc.speed = speed;
    sc.f_max = 2000;
    sc.element = 0.03;
    sc.buffer = 10.0;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = x0;
    s = wr_stretch_create(&sc, &e);
    wrt_check(s != NULL, "stretch (kind %d, gap %g m) created (%s)", kind, gap, e.message);
    return s;
}

static double value(const wr_stretch *s, int q, int i)
{
    double v[BAYS];
    wr_stretch_support_values(s, q, BAYS, v);
    return v[i];
}

/* 1. Gap 0 with the wheel over the sleeper, which stays in compression:
 * the bilateral sleeper's run, to rounding (a different factorisation). */
static void gap_zero(const wr_track_config *tc)
{
    wr_attachment b0[BAYS], b1[BAYS];
    wr_stretch *lin = make(tc, 0, 0, -0.3, 40.0, b0), *uni = make(tc, 2, 0.0, -0.3, 40.0, b1);
    double out0[3], out1[3], dq = 0, db = 0, q0 = 0, fl = 1e300;
    int k;
    if (!lin || !uni)
        return;
    for (k = 0; k < 300; k++) { /* 0.6 m: the wheel passes over the sleeper */
        wr_stretch_step(lin, NULL, 0, NULL, NULL, out0);
        wr_stretch_step(uni, NULL, 0, NULL, NULL, out1);
        dq = fmax(dq, fabs(out1[0] - out0[0]));
        q0 = fmax(q0, out0[0]);
        db = fmax(db, fabs(value(uni, WR_STRETCH_SPRING1_FORCE, MID) -
                           value(lin, WR_STRETCH_SPRING1_FORCE, MID)));
        fl = fmin(fl, value(lin, WR_STRETCH_SPRING1_FORCE, MID));
    }
    printf("# gap 0: contact force %.3g N, ballast force %.3g N from the bilateral sleeper "
           "(peak force %.0f N, least ballast force %.0f N)\n", dq, db, q0, fl);
    wrt_check(fl > 0, "the ballast stays in compression (%g N)", fl);
    /* rounding of two factorisations over 300 steps: 1e-9 of the force */
    wrt_check(dq < 1e-9 * q0 && db < 1e-9 * q0,
              "gap 0 in compression equals the bilateral sleeper (%.3g, %.3g N)", dq, db);
    wr_stretch_destroy(lin);
    wr_stretch_destroy(uni);
}

/* 2. A gap that never closes is the removed ballast. */
static void gap_huge(const wr_track_config *tc)
{
    wr_attachment b0[BAYS], b1[BAYS];
    wr_stretch *rem = make(tc, 1, 0, -0.9, 40.0, b0), *uni = make(tc, 2, 1.0, -0.9, 40.0, b1);
    double out0[3], out1[3], dq = 0, db = 0, q0 = 0;
    int k, i;
    if (!rem || !uni)
        return;
    for (k = 0; k < 900; k++) {
        wr_stretch_step(rem, NULL, 0, NULL, NULL, out0);
        wr_stretch_step(uni, NULL, 0, NULL, NULL, out1);
        dq = fmax(dq, fabs(out1[0] - out0[0]));
        q0 = fmax(q0, out0[0]);
        for (i = MID - 2; i <= MID + 2; i++)
            db = fmax(db, fabs(value(uni, WR_STRETCH_SPRING1_FORCE, i) -
                               (i == MID ? 0.0 : value(rem, WR_STRETCH_SPRING1_FORCE, i))));
    }
    printf("# gap 1 m: contact force %.3g N, ballast forces %.3g N from the removed ballast\n",
           dq, db);
    /* the same equations (the wheel's local static correction follows the
     * open ballast), solved through other factorisations: rounding */
    wrt_check(dq < 1e-9 * q0 && db < 1e-9 * q0,
              "a gap that never closes equals the removed ballast (%.3g, %.3g N)", dq, db);
    wr_stretch_destroy(rem);
    wr_stretch_destroy(uni);
}

/* 3. Statics of a wheel parked over the hanging sleeper: with u0 the
 * sleeper's displacement without ballast and F1 the bilateral ballast
 * force, superposition of the two linear solutions gives
 * F(gap) = F1 (1 - gap / u0) while gap < u0, else 0, and the rail under
 * the wheel moves linearly in F between the two. */
static void statics(const wr_track_config *tc)
{
    wr_attachment b[BAYS];
    wr_stretch *lin = make(tc, 0, 0, 0.0, 0.0, b), *rem = make(tc, 1, 0, 0.0, 0.0, b);
    double st0[3], st1[3], u0, F1, err = 0, errw = 0, fr[4] = {0.25, 0.5, 0.9, 1.5};
    int j;
    if (!lin || !rem)
        return;
    u0 = value(rem, WR_STRETCH_MASS1, MID);
    F1 = value(lin, WR_STRETCH_SPRING1_FORCE, MID);
    wr_stretch_wheel_state(lin, 0, st1);
    wr_stretch_wheel_state(rem, 0, st0);
    for (j = 0; j < 4; j++) {
        wr_stretch *s = make(tc, 2, fr[j] * u0, 0.0, 0.0, b);
        double F, want = fr[j] < 1 ? F1 * (1 - fr[j]) : 0.0, ws[3], ww;
        if (!s)
            return;
        F = value(s, WR_STRETCH_SPRING1_FORCE, MID);
        wr_stretch_wheel_state(s, 0, ws);
        ww = st0[1] + (st1[1] - st0[1]) * F / F1;
        err = fmax(err, fabs(F - want) / F1);
        errw = fmax(errw, fabs(ws[1] - ww) / st0[1]);
        printf("# statics: gap %.3g mm (%.2f u0): ballast force %.1f N (superposition %.1f N)"
               "\n", 1e3 * fr[j] * u0, fr[j], F, want);
        wr_stretch_destroy(s);
    }
    printf("# statics: u0 = %.4g mm, bilateral ballast force %.1f N; largest difference %.3g "
           "of it, rail under the wheel %.3g\n", 1e3 * u0, F1, err, errw);
    wrt_check(err < 1e-9, "static ballast force equals the superposition (%.3g)", err);
    /* the rail under the wheel is the spread force's nodal line plus the
     * point force's own local correction: the ballast force's line is seen
     * through the spread weights, not the point's, so superposition holds
     * to that interpolation (3e-4 at 3 cm elements) */
    wrt_check(errw < 1e-3, "rail under the wheel follows the superposition (%.3g)", errw);
    wr_stretch_destroy(lin);
    wr_stretch_destroy(rem);
}

/* 4. Energy: an undamped stretch (loss-free sleepers, pinned ends) whose
 * middle sleeper hangs 0.1 mm above an elastic ballast, struck for 1 ms
 * and then free for 0.5 s: the ballast opens and closes every cycle; the
 * energy (the ballast's own included) stays what the force put in, up to
 * the trapezoidal rule's error at the steps where the contact switches. */
static void energy(void)
{
    wr_attachment buf[10];
    wr_stretch_config sc;
    wr_ballast_gap g = {2.7, 1e-4};
    wr_stretch *s;
    wr_stretch_energy en;
    wr_error e;
    double E0 = 0, drift = 0, xf = 2.7, F, fmax_b = 0;
    int k, i, n_pulse = 50, n = 25000;
    wr_stretch_config_init(&sc);
    for (i = 0; i < 10; i++)
        buf[i] = wr_attachment_sleeper(0.3 + 0.6 * i, 1e8, 0.0, 131.0, 4e7, 0.0);
    sc.layout.rail.eta = 0.0;
    sc.layout.x_start = 0.0;
    sc.layout.x_end = 6.0;
    sc.layout.attachments = buf;
    sc.layout.n_attachments = 10;
    sc.layout.gaps = &g;
    sc.layout.n_gaps = 1;
    sc.layout.left.kind = sc.layout.right.kind = WR_END_PINNED;
    sc.dt = 2e-5;
    sc.f_max = 2000;
    s = wr_stretch_create(&sc, &e);
    wrt_check(s != NULL, "undamped stretch with a gap created (%s)", e.message);
    if (!s)
        return;
    for (k = 1; k <= n_pulse + n; k++) {
        F = k < n_pulse ? 5e4 * sin(WRT_PI * k / n_pulse) : 0.0;
        wr_stretch_step(s, NULL, 1, &xf, &F, NULL);
        wr_stretch_get_energy(s, &en);
        fmax_b = fmax(fmax_b, value(s, WR_STRETCH_SPRING1_FORCE, 4));
        if (k == n_pulse)
            E0 = en.kinetic + en.strain;
        else if (k > n_pulse)
            drift = fmax(drift, fabs(en.kinetic + en.strain - E0) / E0);
    }
    printf("# energy with a gap: %.4g J after the pulse (work %.4g J), drift %.3g over 0.5 s, "
           "peak ballast force %.0f N\n", E0, en.work, drift, fmax_b);
    wrt_check(fmax_b > 0, "the gap closes (%.0f N)", fmax_b);
    /* the work equals the energy after the pulse to rounding (measured
     * 6e-14); afterwards the energy drifts only
     * in the few steps in which the contact switches (second order in dt;
     * measured 1.0e-5): ten times that */
    wrt_check(fabs(en.work / E0 - 1) < 1e-10, "the energy is the work of the force (%.4g J, "
              "%.2g)", en.work, fabs(en.work / E0 - 1));
    wrt_check(drift < 1e-4, "energy kept to the switching error over 0.5 s (%.3g)", drift);
    wr_stretch_destroy(s);
}

static void refusals(const wr_track_config *tc)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_ballast_gap g[2] = {{0.3, 1e-3}, {-1.0, -1e-3}};
    wr_error e;
    wr_finite *f;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    sc.dt = 5e-5;
    sc.f_max = 2000;
    sc.layout.gaps = g;
    sc.layout.n_gaps = 1;
    f = wr_finite_create(&sc.layout, &e);
    wrt_check(!f && strstr(e.message, "ballast_gap") != NULL,
              "the frequency-domain solver refuses a gap (%s)", e.message);
    wrt_check(!wr_stretch_create(&sc, &e) && strstr(e.message, "no sleeper") != NULL,
              "a gap where no sleeper is refused (%s)", e.message);
    g[0].x = 0.0;
    g[1].x = 0.0;
    sc.layout.n_gaps = 2;
    wrt_check(!wr_stretch_create(&sc, &e) && strstr(e.message, "gap = -0.001") != NULL,
              "a negative gap is refused (%s)", e.message);
    g[1].gap = 2e-3;
    wrt_check(!wr_stretch_create(&sc, &e) && strstr(e.message, "already") != NULL,
              "two gaps on one sleeper are refused (%s)", e.message);
    sc.layout.n_gaps = 1;
    buf[MID].law[1].type = WR_LAW_VISCOUS;
    buf[MID].law[1].param[0] = 5e4;
    wrt_check(!wr_stretch_create(&sc, &e) && strstr(e.message, "viscous") != NULL,
              "a viscous unilateral ballast is refused (%s)", e.message);
}

void wrt_suite_stretch_gap(void)
{
    wr_track_config tc;
    causal_track(&tc);
    refusals(&tc);
    energy();
    statics(&tc);
    gap_zero(&tc);
    gap_huge(&tc);
    wr_track_config_free(&tc);
}
