/* test_stretch.c — the time-domain finite stretch (wr_stretch.h) against
 * independent methods: the frequency-domain finite solver (wr_finite) at
 * omega = 0 (statics) and at a stationary harmonic load, the energy of an
 * undamped free vibration, and the refusals. */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* The causal twin of the publication's soft-pad track, bay 0.6 m. */
static int causal_track(wr_track_config *tc)
{
    if (wr_track_config_paper(tc, WR_PAD_SOFT, 0.6, 0))
        return -1;
    return wr_track_config_make_causal(tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
}

/* n cells of tc centred on 0 with periodic ends; buf holds the attachments. */
static void periodic_layout(wr_finite_config *lay, const wr_track_config *tc, int n,
                            wr_attachment *buf)
{
    wr_finite_config_init(lay);
    wr_finite_config_periodic(lay, tc, -n / 2, n, buf, (size_t)n * tc->n_attachments, NULL);
}

/* 1. Statics: a wheel at rest on a sleeper; the deflection line and the
 * pad and ballast forces against wr_finite at omega = 0.  Both are exact
 * for the static line at the nodes (interdependent Timoshenko elements are
 * exact statically), so the only difference is the buffers' free ends
 * 20 m away, where the static line has decayed by e^-30. */
static void statics(void)
{
    wr_track_config tc;
    wr_attachment buf[40];
    wr_stretch_config sc;
    wr_stretch *s;
    wr_finite *f;
    wr_error e;
    double x[9], w[9], g[18], rail[80], m1[80], pad[40], bal[40], err_w = 0, err_f = 0;
    double Q0, kp, kb, xn[4], wt[4], gsum[9], ws[3], wq, G0, x0s = 0.0;
    size_t i, na;
    int k;
    causal_track(&tc);
    wr_stretch_config_init(&sc);
    periodic_layout(&sc.layout, &tc, 20, buf);
    sc.dt = 2e-5;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = 0.0;
    Q0 = sc.wheel[0].load;
    s = wr_stretch_create(&sc, &e);
    wrt_check(s != NULL, "stretch created (%s)", e.message);
    f = wr_finite_create(&sc.layout, &e);
    if (!s || !f)
        return;
    wr_finite_set_omega(f, 0.0);
    for (i = 0; i < 9; i++)
        x[i] = -2.4 + 0.6 * (double)i;
    wr_stretch_rail(s, 9, x, w);
    /* the wheel's force is spread on four nodes (wr_stretch_wheel_load):
     * the finite solver gets the same four forces */
    wr_stretch_wheel_load(s, 0, xn, wt);
    memset(rail, 0, sizeof rail);
    memset(m1, 0, sizeof m1);
    memset(gsum, 0, sizeof gsum);
    for (k = 0; k < 4; k++) {
        double r1[80], r2[80];
        wr_finite_solve(f, 1, &xn[k], 9, x, g, NULL);
        wr_finite_attachment_response(f, xn[k], r1, r2, NULL);
        for (i = 0; i < 9; i++)
            gsum[i] += wt[k] * g[2 * i];
        for (i = 0; i < 40; i++) {
            rail[2 * i] += wt[k] * r1[2 * i];
            m1[2 * i] += wt[k] * r2[2 * i];
        }
    }
    /* and the kink over the sleeper under it (docs/stretch.md): the four
     * nodes straddle the sleeper at x = 0, so its pad carries the offset
     * c Q0, c = (|x0| - sum_k N_k |x_k|) / (2 kappa G S), a force pair
     * G = k_pad c Q0 on the rail node (down) and the sleeper (up); with the
     * sleeper's static balance that is the rail force G kb / (kp + kb) at
     * x = 0 and the sleeper lifted by G / (kp + kb) */
    kp = buf[0].param[0];
    kb = buf[0].param[3];
    {
        const wr_rail *rl = &sc.layout.rail;
        double c = 0, Fs, r1[80], r2[80], g0[18];
        for (k = 0; k < 4; k++)
            c -= wt[k] * fabs(xn[k]);
        c /= 2.0 * rl->kappa * rl->G * rl->area;
        G0 = kp * c * Q0;
        Fs = G0 * kb / (kp + kb);
        wr_finite_solve(f, 1, &x0s, 9, x, g0, NULL);
        wr_finite_attachment_response(f, x0s, r1, r2, NULL);
        for (i = 0; i < 9; i++)
            gsum[i] += Fs / Q0 * g0[2 * i];
        for (i = 0; i < 40; i++) {
            rail[2 * i] += Fs / Q0 * r1[2 * i];
            m1[2 * i] += Fs / Q0 * r2[2 * i];
        }
    }
    for (i = 0; i < 9; i++)
        err_w = fmax(err_w, fabs(w[i] - Q0 * gsum[i]) / (Q0 * gsum[4]));
    na = wr_stretch_support_count(s);
    wr_stretch_support_values(s, WR_STRETCH_SPRING0_FORCE, 40, pad);
    wr_stretch_support_values(s, WR_STRETCH_SPRING1_FORCE, 40, bal);
    for (i = 0; i < na; i++) {
        wr_attachment at;
        double want_p = Q0 * kp * (rail[2 * i] - m1[2 * i]), want_b = Q0 * kb * m1[2 * i];
        wr_finite_get_attachment(f, i, &at);
        if (fabs(at.x) < 1e-9) { /* the sleeper under the wheel, lifted */
            want_p -= G0 * kb / (kp + kb);
            want_b -= G0 * kb / (kp + kb);
        }
        err_f = fmax(err_f, fmax(fabs(pad[i] - want_p), fabs(bal[i] - want_b)) / Q0);
    }
    printf("# statics: deflection line %.3g of the peak, support forces %.3g of Q0\n", err_w,
           err_f);
    wrt_check(na == 20, "20 supports reported (%zu)", na);
    /* the rail under the wheel: the point force's exact static compliance */
    wr_stretch_wheel_state(s, 0, ws);
    {
        double x0 = 0.0;
        wr_finite_solve(f, 1, &x0, 1, &x0, g, NULL);
        wq = fabs(ws[1] / ws[0] / g[0] - 1);
    }
    printf("# statics: rail under the wheel %.3g from G(0, 0; omega = 0)\n", wq);
    wrt_check(wq < 1e-9, "rail under the wheel = Q0 G(x0, x0) of the point force (%.3g)", wq);
    wrt_check(err_w < 1e-8, "static deflection line equals wr_finite at omega = 0 (%.3g)", err_w);
    wrt_check(err_f < 1e-8, "pad and ballast forces equal wr_finite's (%.3g of Q0)", err_f);
    wr_finite_destroy(f);
    wr_stretch_destroy(s);
    wr_track_config_free(&tc);
}

/* 3. Energy: an undamped stretch (elastic rail, loss-free sleepers, pinned
 * ends) struck by a half-sine force for 1 ms, then free for 1 s: Newmark's
 * average-acceleration rule keeps kinetic + strain energy, and that
 * energy equals the work the force did. */
static void energy(void)
{
    wr_attachment buf[10];
    wr_stretch_config sc;
    wr_stretch *s;
    wr_stretch_energy en;
    wr_error e;
    double E0 = 0, drift = 0, xf = 1.3, F;
    int k, i, n_pulse = 50, n = 50000;
    wr_stretch_config_init(&sc);
    for (i = 0; i < 10; i++)
        buf[i] = wr_attachment_sleeper(0.3 + 0.6 * i, 1e8, 0.0, 131.0, 4e7, 0.0);
    sc.layout.rail.eta = 0.0;
    sc.layout.x_start = 0.0;
    sc.layout.x_end = 6.0;
    sc.layout.attachments = buf;
    sc.layout.n_attachments = 10;
    sc.layout.left.kind = sc.layout.right.kind = WR_END_PINNED;
    sc.dt = 2e-5;
    sc.f_max = 2000;
    s = wr_stretch_create(&sc, &e);
    wrt_check(s != NULL, "undamped stretch created (%s)", e.message);
    if (!s)
        return;
    for (k = 1; k <= n_pulse + n; k++) {
        F = k < n_pulse ? 1e4 * sin(WRT_PI * k / n_pulse) : 0.0;
        wr_stretch_step(s, NULL, 1, &xf, &F, NULL);
        wr_stretch_get_energy(s, &en);
        if (k == n_pulse) {
            E0 = en.kinetic + en.strain;
            wrt_check(fabs(E0 - en.work) <= 1e-10 * E0,
                      "energy after the pulse equals the work done (%.6g J, %.6g J)", E0,
                      en.work);
        } else if (k > n_pulse)
            drift = fmax(drift, fabs(en.kinetic + en.strain - E0) / E0);
    }
    printf("# energy: %.6g J, largest drift over 1 s %.3g\n", E0, drift);
    wrt_check(drift <= 1e-6, "free vibration keeps its energy over 1 s (drift %.3g)", drift);
    wr_stretch_destroy(s);
}

/* A track with viscous pads and ballast and a one-branch prony rail. */
static void viscous_track(wr_track_config *tc)
{
    wr_attachment a = wr_attachment_sleeper(0.0, 1.0e8, 0.3, 131.0, 4.0e7, 0.6);
    wr_track_config_init(tc);
    tc->bay = 0.6;
    a.law[0] = wr_law_make_viscous(4.5e4);
    a.law[1] = wr_law_make_viscous(1.2e4);
    wr_track_config_add(tc, &a);
    {
        double k = 0.02 * tc->rail.E, tau = 2e-4;
        wr_law_make_prony(&tc->rail.law, 1, &k, &tau);
    }
}

/* Steady amplitude of a sampled sine F0 sin(omega t_n): w = Re G F0 sin +
 * Im G F0 cos, projected over the last m steps (whole periods). */
static double complex project(const double *w, int n, int m, double omega, double dt)
{
    double a = 0, b = 0;
    int k;
    for (k = n - m; k < n; k++) {
        a += w[k] * sin(omega * (k + 1) * dt);
        b += w[k] * cos(omega * (k + 1) * dt);
    }
    return 2.0 / m * (a + I * b);
}

/* 2. A stationary harmonic load at a sleeper, run to steady state by the
 * time stepper, against the finite solver's receptance of the same layout
 * (periodic ends: the infinite track).  The discrete rule's steady state
 * at omega is the continuous one at the prewarped 2/dt tan(omega dt/2). */
static void harmonic(void)
{
    wr_track_config tc;
    wr_attachment buf[30];
    wr_stretch_config sc;
    wr_finite *f;
    const double fr[2] = {250.0, 1000.0}, xr[2] = {0.0, 1.2}, F0 = 1e3, tol[2] = {1e-3, 1e-2};
    int j;
    viscous_track(&tc);
    wr_stretch_config_init(&sc);
    periodic_layout(&sc.layout, &tc, 30, buf);
    sc.dt = 1e-5;
    sc.f_max = 2000;
    /* 1000 Hz is the pinned-pinned resonance of the 0.6 m bays, where the
     * response is 1/eta times as sensitive to a frequency shift: elements
     * of 2 cm (30 per bay) put the mesh's share below 0.2 % there (the
     * automatic 8.5 cm: 3.8 %; see docs/stretch.md, convergence) */
    sc.element = 0.02;
    f = wr_finite_create(&sc.layout, NULL);
    for (j = 0; j < 2; j++) {
        wr_stretch *s = wr_stretch_create(&sc, NULL);
        /* to steady state: the transient lasts longer at 250 Hz (0.25 s
         * leaves 8e-6 of it, 0.12 s 4e-3) than at 1000 Hz (0.1 s) */
        int n = j ? 10000 : 25000, m = 4000, k, r;
        double omega = 2 * WRT_PI * fr[j], xf = 0.0, *w0 = malloc(n * sizeof *w0);
        double *w1 = malloc(n * sizeof *w1), g[4], Om = 2 / sc.dt * tan(omega * sc.dt / 2);
        for (k = 0; k < n; k++) {
            double F = F0 * sin(omega * (k + 1) * sc.dt), wr2[2];
            wr_stretch_step(s, NULL, 1, &xf, &F, NULL);
            wr_stretch_rail(s, 2, xr, wr2);
            w0[k] = wr2[0];
            w1[k] = wr2[1];
        }
        wr_finite_set_omega(f, Om);
        wr_finite_solve(f, 1, &xf, 2, xr, g, NULL);
        for (r = 0; r < 2; r++) {
            double complex got = project(r ? w1 : w0, n, m, omega, sc.dt) / F0;
            double e = wrt_relerr(got, WRT_C(g, r));
            printf("# harmonic %g Hz at x = %g m: |G| %.4g m/N, error %.3g\n", fr[j], xr[r],
                   cabs(WRT_C(g, r)), e);
            /* 250 Hz: mesh and step leave below 1e-4; at the 1000 Hz
             * resonance its 1/eta sensitivity leaves a few 1e-3 */
            wrt_check(e < tol[j], "harmonic load %g Hz, receiver %g m: time stepper equals "
                      "the finite receptance within %g (%.3g)", fr[j], xr[r], tol[j], e);
        }
        free(w0);
        free(w1);
        wr_stretch_destroy(s);
    }
    wr_finite_destroy(f);
    wr_track_config_free(&tc);
}

/* The rail response at xr to a 0.2 ms half-sine force at 0 over n steps,
 * on `bays` cells of tc with buffers of `buffer` m. */
static void pulse(const wr_track_config *tc, int bays, double buffer, int n, double *w)
{
    wr_attachment *buf = malloc((size_t)bays * sizeof *buf);
    wr_stretch_config sc;
    wr_stretch *s;
    double xf = 0.0, xr = 1.5;
    int k;
    wr_stretch_config_init(&sc);
    periodic_layout(&sc.layout, tc, bays, buf);
    sc.dt = 1e-5;
    sc.f_max = 2000;
    sc.buffer = buffer;
    s = wr_stretch_create(&sc, NULL);
    for (k = 0; k < n; k++) {
        double F = k < 20 ? 1e4 * sin(WRT_PI * (k + 1) / 20.0) : 0.0;
        wr_stretch_step(s, NULL, 1, &xf, &F, NULL);
        wr_stretch_rail(s, 1, &xr, &w[k]);
    }
    wr_stretch_destroy(s);
    free(buf);
}

/* Reflection of the ends: a force pulse on a short stretch (8 bays,
 * receiver 2.1 m from the buffer) against the same on a long one (80 bays:
 * its ends' reflections arrive after the window); the energy of the
 * difference over the energy of the reference response, 30 ms. */
static void reflection(void)
{
    wr_track_config tc;
    const int n = 3000;
    const double lengths[3] = {5.0, 10.0, 20.0};
    double *ref = malloc(n * sizeof *ref), *w = malloc(n * sizeof *w), ratio[3];
    int j, k;
    viscous_track(&tc);
    pulse(&tc, 80, 20.0, n, ref);
    for (j = 0; j < 3; j++) {
        double num = 0, den = 0;
        pulse(&tc, 8, lengths[j], n, w);
        for (k = 0; k < n; k++) {
            num += (w[k] - ref[k]) * (w[k] - ref[k]);
            den += ref[k] * ref[k];
        }
        ratio[j] = num / den;
        printf("# reflection: buffer %g m, reflected energy ratio %.3g\n", lengths[j], ratio[j]);
    }
    wrt_check(ratio[2] < 1e-4, "20 m buffers reflect less than 1e-4 of the energy (%.3g)",
              ratio[2]);
    wrt_check(ratio[2] < ratio[0], "longer buffers reflect less (%.3g < %.3g)", ratio[2],
              ratio[0]);
    free(ref);
    free(w);
    wr_track_config_free(&tc);
}

/* Refusals: each names the parameter and its value. */
static void refusals(void)
{
    wr_track_config tc;
    wr_attachment buf[10], a;
    wr_stretch_config sc;
    wr_error e;
    wr_stretch *s;
    {
        double o[4], v = 0;
        wr_stretch_info info;
        wrt_check(wr_stretch_create(NULL, &e) == NULL && e.status == WR_EINVAL &&
                      wr_stretch_step(NULL, NULL, 0, NULL, NULL, o) == WR_EINVAL &&
                      wr_stretch_run(NULL, 1, NULL, o, o, o) == WR_EINVAL &&
                      wr_stretch_support_values(NULL, 0, 1, o) == WR_EINVAL &&
                      wr_stretch_envelope(NULL, 0, 1, o, o) == WR_EINVAL &&
                      wr_stretch_rail(NULL, 1, &v, o) == WR_EINVAL &&
                      wr_stretch_get_energy(NULL, NULL) == WR_EINVAL &&
                      wr_stretch_wheel_state(NULL, 0, o) == WR_EINVAL &&
                      wr_stretch_wheel_load(NULL, 0, o, o) == WR_EINVAL &&
                      wr_stretch_support_count(NULL) == 0 && wr_stretch_support_x(NULL, 1, o) == 0 &&
                      strcmp(wr_stretch_errmsg(NULL), "") == 0,
                  "NULL handles and configurations are refused, never dereferenced");
        wr_stretch_get_info(NULL, &info);
        wr_stretch_destroy(NULL);
        wr_stretch_config_init(NULL);
    }
    wr_track_config_paper(&tc, WR_PAD_SOFT, 0.6, 0);
    wr_stretch_config_init(&sc);
    periodic_layout(&sc.layout, &tc, 10, buf);
    sc.dt = 1e-5;
    s = wr_stretch_create(&sc, &e);
    wrt_check(!s && wrt_has(&e, "hysteretic") && wrt_has(&e, "wr_law_constant_loss"),
              "hysteretic law refused, naming the twin (%s)", e.message);
    wr_track_config_free(&tc);
    causal_track(&tc);
    periodic_layout(&sc.layout, &tc, 10, buf);
    sc.dt = 1e-4;
    s = wr_stretch_create(&sc, &e);
    wrt_check(!s && wrt_has(&e, "dt = 0.0001") && wrt_has(&e, "f_max"),
              "a step that cannot resolve f_max refused (%s)", e.message);
    sc.dt = 1e-5;
    sc.element = 0.2;
    s = wr_stretch_create(&sc, &e);
    wrt_check(!s && wrt_has(&e, "element = 0.2"), "a long element refused (%s)", e.message);
    sc.element = 0;
    a = buf[3];
    buf[3].law[0] = wr_law_make_zener(2 * a.param[0], 1e-3, 0.5);
    s = wr_stretch_create(&sc, &e);
    wrt_check(!s && wrt_has(&e, "zener") && wrt_has(&e, "attachments[3]"),
              "a zener law refused, naming the spring (%s)", e.message);
    buf[3] = a;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = 100.0;
    s = wr_stretch_create(&sc, &e);
    wrt_check(!s && wrt_has(&e, "wheel[0].x0 = 100"), "a wheel off the stretch refused (%s)",
              e.message);
    sc.wheel[0].x0 = 2.5;
    sc.speed = 50.0;
    s = wr_stretch_create(&sc, &e);
    wrt_check(s != NULL, "causal stretch with a wheel created (%s)", e.message);
    if (s) {
        double r = NAN, out[3];
        int st = wr_stretch_step(s, &r, 0, NULL, NULL, out);
        wrt_check(st == WR_EINVAL && strstr(wr_stretch_errmsg(s), "r[0]"),
                  "NaN roughness refused (%s)", wr_stretch_errmsg(s));
        st = WR_OK;
        while (st >= 0)
            st = wr_stretch_step(s, NULL, 0, NULL, NULL, out);
        wrt_check(st == WR_EINVAL && strstr(wr_stretch_errmsg(s), "beyond the stretch"),
                  "a wheel leaving the stretch stops the run (%s)", wr_stretch_errmsg(s));
        wr_stretch_destroy(s);
    }
    wr_track_config_free(&tc);
}

/* Two wheels 2.5 m apart: at rest they stay in static equilibrium through
 * the coupled contact equations (cross compliances included); moving, the
 * mean force of each is its static load (momentum balance of the wheel). */
static void two_wheels(void)
{
    wr_track_config tc;
    wr_attachment buf[20];
    wr_stretch_config sc;
    wr_stretch *s;
    double Q[2000], dev = 0, m0 = 0, m1 = 0;
    int k, n = 1000;
    causal_track(&tc);
    wr_stretch_config_init(&sc);
    periodic_layout(&sc.layout, &tc, 20, buf);
    sc.dt = 5e-5;
    sc.f_max = 2000;
    sc.n_wheels = 2;
    sc.wheel[0].x0 = -4.0;
    sc.wheel[1].x0 = -1.5;
    s = wr_stretch_create(&sc, NULL);
    wr_stretch_run(s, 50, NULL, Q, NULL, NULL);
    for (k = 0; k < 100; k++)
        dev = fmax(dev, fabs(Q[k] / sc.wheel[0].load - 1));
    wrt_check(dev < 1e-9, "two wheels at rest stay at their static loads (%.3g)", dev);
    wr_stretch_destroy(s);
    sc.speed = 40.0;
    s = wr_stretch_create(&sc, NULL);
    wrt_check(wr_stretch_run(s, (size_t)n, NULL, Q, NULL, NULL) >= 0, "two wheels run");
    for (k = 0; k < n; k++) {
        m0 += Q[2 * k] / n;
        m1 += Q[2 * k + 1] / n;
    }
    printf("# two wheels at 40 m/s: mean forces %.6g N, %.6g N\n", m0, m1);
    /* 1000 steps = 2 m: over whole bays the mean is Q0 to the start
     * transient's share */
    wrt_check(fabs(m0 / sc.wheel[0].load - 1) < 0.01 && fabs(m1 / sc.wheel[1].load - 1) < 0.01,
              "each wheel's mean force is its static load within 1 %%");
    wr_stretch_destroy(s);
    wr_track_config_free(&tc);
}

void wrt_suite_stretch(void)
{
    two_wheels();
    refusals();
    reflection();
    statics();
    harmonic();
    energy();
}
