/* test_critical.c — the track's critical speed (wr_critical.h).
 *
 * Independent reference: the continuous Timoshenko beam on a Winkler
 * foundation, whose dispersion relation is solved here in closed form per
 * wavenumber (not through the transfer matrices); its Euler-Bernoulli limit
 * (4 k EI / m^2)^(1/4).  A spring every `bay` metres of stiffness k bay is
 * that foundation as bay -> 0.
 */
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* Lower-branch w(k) of the Timoshenko beam on a Winkler foundation kf:
 * (kGA k^2 + kf - m w^2)(EI k^2 + kGA - rhoI w^2) = (kGA k)^2, a quadratic
 * in w^2; phase velocity w / k. */
static double timoshenko_phase(const wr_rail *r, double kf, double k)
{
    double EI = r->E * r->second_moment, kGA = r->kappa * r->G * r->area, m = r->rho * r->area;
    double rI = r->rho * r->second_moment;
    double a = m * rI, b = -(m * (EI * k * k + kGA) + rI * (kGA * k * k + kf));
    double c = (kGA * k * k + kf) * (EI * k * k + kGA) - kGA * kGA * k * k;
    double w2 = (-b - sqrt(b * b - 4 * a * c)) / (2 * a);
    return sqrt(w2) / k;
}

static double timoshenko_critical(const wr_rail *r, double kf)
{
    const double g = 0.6180339887498949;
    double a = 0.01, b = 100, x1, x2;
    x1 = b - g * (b - a);
    x2 = a + g * (b - a);
    while (b - a > 1e-12 * b) { /* unimodal in k for this beam */
        if (timoshenko_phase(r, kf, x1) < timoshenko_phase(r, kf, x2)) {
            b = x2;
            x2 = x1;
            x1 = b - g * (b - a);
        } else {
            a = x1;
            x1 = x2;
            x2 = a + g * (b - a);
        }
    }
    return timoshenko_phase(r, kf, 0.5 * (a + b));
}

static wr_track *winkler(const wr_rail *rail, double kf, double bay)
{
    wr_track_config c;
    wr_track *t;
    wr_attachment a = wr_attachment_spring(0.0, kf * bay, 0.0);
    wr_track_config_init(&c);
    c.rail = *rail;
    c.bay = bay;
    wr_track_config_add(&c, &a);
    t = wr_track_create(&c, NULL);
    wr_track_config_free(&c); /* the track holds its own copy */
    return t;
}

static void winkler_limits(void)
{
    wr_track_config c;
    wr_rail r, eb;
    double kf = 1.3e8, v[2], f, ref, EI, m, vEB;
    int i;
    const double bays[2] = {0.6, 0.01};
    wr_track_config_init(&c);
    r = c.rail;
    for (i = 0; i < 2; i++) {
        wr_track *t = winkler(&r, kf, bays[i]);
        wr_track_critical_speed(t, &v[i], &f, NULL);
        wr_track_destroy(t);
    }
    ref = timoshenko_critical(&r, kf);
    /* bay 1 cm: the discrete springs are the foundation to O((k bay)^2) ~ 1e-4 */
    wrt_check(fabs(v[1] - ref) <= 2e-4 * ref && fabs(v[0] - ref) > fabs(v[1] - ref),
              "Timoshenko rail on springs every 1 cm: v_cr %.6g m/s vs continuous Timoshenko-"
              "Winkler %.6g m/s (bay 0.6 m: %.6g)", v[1], ref, v[0]);
    /* Euler-Bernoulli: shear made rigid (G x 1e6) and I/A small (E up, I down,
     * EI kept), so rotary inertia shifts v_cr by (I/A) k^2 / 2 ~ 3e-4 */
    eb = r;
    eb.G *= 1e6;
    eb.E *= eb.second_moment / 1e-6;
    eb.second_moment = 1e-6;
    EI = eb.E * eb.second_moment;
    m = eb.rho * eb.area;
    vEB = pow(4 * kf * EI / (m * m), 0.25);
    {
        wr_track *t = winkler(&eb, kf, 0.01);
        wr_track_critical_speed(t, &v[0], &f, NULL);
        wr_track_destroy(t);
    }
    wrt_check(fabs(v[0] - vEB) <= 1e-3 * vEB && fabs(v[0] - timoshenko_critical(&eb, kf)) <= 1e-5 * vEB,
              "Euler-Bernoulli limit: v_cr %.6g m/s vs (4 k EI / m^2)^(1/4) = %.6g m/s (%.1e), "
              "continuous Timoshenko %.6g", v[0], vEB, v[0] / vEB - 1, timoshenko_critical(&eb, kf));
}

/* The paper track: v_cr between the publication's speeds and the 1500 m/s of
 * the run that lost contact on 52 % of its steps without a word; a run at
 * 1500 m/s is now flagged, one at 60 m/s is not. */
static void run_flags(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_kernel_config kc;
    wr_contact_config cc;
    wr_kernel *K;
    wr_contact *ct;
    wr_error e;
    double v, f;
    int st, i;
    const double speeds[2] = {60.0, 1500.0};
    st = wr_track_critical_speed(t, &v, &f, &e);
    wrt_check(st == WR_OK && v > 100 && v < 1000, "paper track (stiff pad, dampers): v_cr = %.1f m/s "
              "at %.1f Hz", v, f);
    wr_contact_config_init(&cc);
    for (i = 0; i < 2; i++) {
        wr_kernel_config_init(&kc);
        kc.speed = speeds[i];
        kc.memory = 0.004;
        kc.grid.f_max = 3000;
        K = wr_kernel_create(t, &kc, &e);
        ct = wr_contact_create(K, &cc, &e);
        st = wr_contact_run(ct, 500, NULL, NULL, NULL, NULL);
        wrt_check(K && fabs(wr_kernel_critical_speed(K) - v) == 0 &&
                      (st & WR_INFO_NEAR_CRITICAL) == (i ? WR_INFO_NEAR_CRITICAL : 0),
                  "run at %g m/s = %.2f v_cr: status %d (%s)", speeds[i], speeds[i] / v, st,
                  wr_strerror(st));
        wr_contact_destroy(ct);
        wr_kernel_destroy(K);
    }
    wrt_check(wrt_refused(wr_track_critical_speed(NULL, &v, &f, &e), WR_EINVAL, &e, "track"),
              "NULL track refused: \"%s\"", e.message);
    wr_track_destroy(t);
}

/* A long cell (30 sub-bays of 0.6 m): the loss-free twin's propagating waves
 * are too close to |lambda| = 1 for the solver over 18 m, so the critical
 * speed is refused, with the solver's reason in the message, and a kernel of
 * that track is still built with v_cr = 0 ("unknown") instead of failing. */
static void long_cell_unknown(void)
{
    wr_track_config one, c;
    wr_track *t;
    wr_kernel_config kc;
    wr_kernel *K;
    wr_error e;
    double v = -1, f;
    int b, i, st;
    wr_track_config_paper(&one, WR_PAD_STIFF, 0.6, 1);
    wr_track_config_init(&c);
    c.rail = one.rail;
    c.bay = 18.0;
    for (b = 0; b < 30; b++)
        for (i = 0; i < one.n_attachments; i++) {
            wr_attachment a = one.attachments[i];
            a.x += 0.6 * b;
            wr_track_config_add(&c, &a);
        }
    t = wr_track_create(&c, NULL);
    wr_track_config_free(&c);
    wr_track_config_free(&one);
    st = wr_track_critical_speed(t, &v, &f, &e);
    wrt_check(st == WR_OK || (st < 0 && strstr(e.message, "critical speed: ") &&
                              strlen(e.message) > strlen("critical speed: ")),
              "18 m cell: critical speed found or refused with the solver's reason (status %d: %s)",
              st, st ? e.message : "ok");
    wr_kernel_config_init(&kc);
    kc.step = 0.05;
    kc.memory = 0.02;
    kc.grid.f_max = 2000;
    K = wr_kernel_create(t, &kc, &e);
    wrt_check(K && (st == WR_OK ? wr_kernel_critical_speed(K) == v : wr_kernel_critical_speed(K) == 0),
              "kernel of the 18 m cell built; its critical speed %g m/s (0: unknown)",
              K ? wr_kernel_critical_speed(K) : -1.0);
    wr_kernel_destroy(K);
    wr_track_destroy(t);
}

/* The publication's track on a 2 m cell: the twin's propagating waves are
 * within rounding of |lambda| = 1 there at the 1e-9 residual loss (the
 * critical speed used to fail); the minimum sits on the zone edge, the
 * standing wave kappa = pi / bay, so v_cr = 2 f bay, and that band edge lies
 * below the pinned-pinned bending mode of one span (the other edge of the
 * gap, EB (pi/bay)^2 sqrt(EI/m) / 2 pi = 109 Hz; Timoshenko a little lower),
 * whose supports do not move.  Neighbouring bays give neighbouring values.
 * Tolerance: kappa has a square-root edge, so the frequency refined to 1e-9
 * puts kappa (and v) within ~sqrt(1e-9) = 3e-5 of the edge: 1e-4. */
static void long_cell_paper(void)
{
    double v[3], f[3], bays[3] = {1.95, 2.0, 2.05}, EI, m, f_pp;
    wr_error e;
    int i, st[3];
    for (i = 0; i < 3; i++) {
        wr_track *t = wrt_paper_track(WR_PAD_STIFF, bays[i], 0);
        st[i] = wr_track_critical_speed(t, &v[i], &f[i], &e);
        wrt_check(st[i] == WR_OK, "bay %g m: critical speed %.2f m/s at %.2f Hz (%s)", bays[i],
                  v[i], f[i], st[i] ? e.message : "ok");
        wr_track_destroy(t);
    }
    if (st[0] || st[1] || st[2])
        return;
    {
        wr_track_config c;
        wr_track_config_init(&c);
        EI = c.rail.E * c.rail.second_moment;
        m = c.rail.rho * c.rail.area;
    }
    f_pp = (WRT_PI / 2.0) * (WRT_PI / 2.0) * sqrt(EI / m) / WRT_TWO_PI;
    wrt_check(fabs(v[1] / (2 * f[1] * 2.0) - 1) < 1e-4 && f[1] < f_pp,
              "bay 2 m: v_cr = 2 f bay (zone edge, %.1e) at %.2f Hz < pinned-pinned %.1f Hz",
              v[1] / (4 * f[1]) - 1, f[1], f_pp);
    wrt_check(v[0] < v[1] && v[1] < v[2] && v[2] / v[0] < 1.05,
              "v_cr grows smoothly with the bay: %.2f, %.2f, %.2f m/s", v[0], v[1], v[2]);
}

/* A free rail: the bending branch's phase velocity sqrt(w) (EI/m)^(1/4)
 * falls to 0 with frequency, so v_cr = 0 (it used to return the 41.8 m/s of
 * the scan's 1 Hz edge); its kernel is refused, saying why. */
static void free_rail(void)
{
    wr_track_config c;
    wr_track *t;
    wr_kernel_config kc;
    wr_error e;
    double v = -1, f = -1, c1;
    int st;
    wr_track_config_init(&c);
    t = wr_track_create(&c, &e);
    st = wr_track_critical_speed(t, &v, &f, &e);
    c1 = sqrt(WRT_TWO_PI) * pow(c.rail.E * c.rail.second_moment / (c.rail.rho * c.rail.area), 0.25);
    wrt_check(st == WR_OK && v == 0 && f == 0,
              "free rail: v_cr = %g m/s at %g Hz (the EB phase speed at 1 Hz is %.1f m/s)", v, f,
              c1);
    wr_kernel_config_init(&kc);
    wrt_check(!wr_kernel_create(t, &kc, &e) && wrt_has(&e, "no support"),
              "free rail: kernel refused: \"%s\"", e.message);
    wr_track_destroy(t);
}

void wrt_suite_critical(void)
{
    long_cell_paper();
    free_rail();
    winkler_limits();
    run_flags();
    long_cell_unknown();
}
