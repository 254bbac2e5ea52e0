/* test_train.c — the N-wheel stepper and the linear vehicle (wr_train.h).
 *
 * Independent references: the single-wheel stepper (far wheels; the
 * suspension limits), the closed-form discrete multi-wheel solution of the
 * linearised problem (z-transforms of the kernel tables: the N x N
 * receptance matrix), the statics of the moving loads, the complementarity
 * conditions of the coupled contacts, and the closed-form rigid-wheel
 * update against the matrix-exponential one.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static const double G = 9.81;

static void kcfg(wr_kernel_config *kc, double V, double memory)
{
    wr_kernel_config_init(kc);
    kc->speed = V;
    kc->step = 0.002;
    kc->memory = memory;
    kc->grid.f_max = 8000;
}

/* rigid independent wheels: n = N, M = diag(m), f = loads */
typedef struct rigid {
    double M[16], f[4], hertz[4];
    int dof[4];
    wr_vehicle_config v;
    wr_train_config tc;
} rigid;

static void rigid_init(rigid *r, int N, const double *mass, const double *load)
{
    int i;
    memset(r, 0, sizeof *r);
    for (i = 0; i < N; i++) {
        r->M[i * N + i] = mass[i];
        r->f[i] = load[i];
        r->hertz[i] = 118.6e9;
        r->dof[i] = i;
    }
    r->v.dofs = N;
    r->v.wheels = N;
    r->v.mass = r->M;
    r->v.force = r->f;
    r->v.wheel_dof = r->dof;
    r->tc.hertz = r->hertz;
    r->tc.start = WR_START_STATIC;
    r->tc.phase0 = 0;
}

static double rough(int n, double a)
{
    /* the rail's profile at x_n + a (2 mm steps): two waves, 5 um */
    double x = n * 0.002 + a;
    return 3e-6 * sin(2 * WRT_PI * x / 0.05) + 2e-6 * sin(2 * WRT_PI * x / 0.13 + 1.0);
}

/* Wheels 200 m apart: each is the single-wheel run at its own phase. */
static void far_apart(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_kernel *K;
    rigid rv;
    wr_train *tr;
    double off[2] = {0.0, 200.0}, mass[2] = {800, 600}, load[2] = {70e3, 50e3}, worst = 0;
    int nsteps = 3000, n, i, P;
    double *r = malloc(sizeof(double) * 2 * nsteps), *Q = malloc(sizeof(double) * 2 * nsteps);
    double *r1 = malloc(sizeof(double) * nsteps), *Q1 = malloc(sizeof(double) * nsteps);
    kcfg(&kc, 60, 0.02);
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, NULL);
    K = wr_kernel_create(t, &kc, NULL);
    wr_kernel_size(K, &P, NULL, NULL, NULL);
    rigid_init(&rv, 2, mass, load);
    rv.tc.phase0 = 5;
    tr = wr_train_create(s, &rv.v, &rv.tc, NULL);
    for (n = 0; n < nsteps; n++)
        for (i = 0; i < 2; i++)
            r[n * 2 + i] = rough(n, off[i]) + (i == 1 && n > 1000 && n < 1025 ? 4e-4 : 0.0);
    wrt_check(tr && wr_train_run(tr, (size_t)nsteps, r, Q, NULL, NULL) >= 0, "2 wheels 200 m apart run");
    for (i = 0; tr && i < 2; i++) {
        wr_contact_config cc;
        wr_contact *c;
        wr_contact_config_init(&cc);
        cc.wheel_mass = mass[i];
        cc.load = load[i];
        cc.phase0 = (int)((5 + lround(off[i] / 0.002)) % P);
        c = wr_contact_create(K, &cc, NULL);
        for (n = 0; n < nsteps; n++)
            r1[n] = r[n * 2 + i];
        wr_contact_run(c, (size_t)nsteps, r1, Q1, NULL, NULL);
        for (n = 0; n < nsteps; n++)
            worst = fmax(worst, fabs(Q[n * 2 + i] - Q1[n]) / load[i]);
        wr_contact_destroy(c);
    }
    /* both solve their contact equations to 1e-14 and share the tables */
    wrt_check(tr && worst < 1e-8, "wheels 200 m apart = the single-wheel runs: max |dQ| %.1e of "
              "the load (a dip under one of them)", worst);
    wrt_check(tr && wr_train_lost_steps(tr, 1) > 0 && wr_train_lost_steps(tr, 0) == 0,
              "the dip unloads only its own wheel (%zu / %zu steps without contact)",
              wr_train_lost_steps(tr, 0), wr_train_lost_steps(tr, 1));
    wr_train_destroy(tr);
    wr_kernel_destroy(K);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
    free(r);
    free(Q);
    free(r1);
    free(Q1);
}

/* Two coupled wheels 2.5 m apart (a bogie) on stiff pads, a deep dip under
 * the first: it loses contact while the second keeps it; every step
 * satisfies the complementarity conditions of both contacts. */
static void loss_on_one(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    rigid rv;
    wr_train *tr;
    double off[2] = {0.0, -2.5}, mass[2] = {800, 800}, load[2] = {70e3, 70e3}, worst = 0, slack = 0;
    int nsteps = 3000, n, i, st = -1;
    double *r = calloc(2 * nsteps, sizeof(double)), *Q = malloc(sizeof(double) * 2 * nsteps),
           *W = malloc(sizeof(double) * 2 * nsteps), *Z = malloc(sizeof(double) * 2 * nsteps);
    kcfg(&kc, 60, 0.02);
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, NULL);
    rigid_init(&rv, 2, mass, load);
    tr = wr_train_create(s, &rv.v, &rv.tc, NULL);
    /* 50 mm long, 0.5 mm deep, under wheel 0 only (a 1 mm dip's impact,
     * ~300 kN, also unloads the neighbour for a moment through the rail) */
    for (n = 1000; n < 1025; n++)
        r[n * 2] = 5e-4 * 0.5 * (1 - cos(2 * WRT_PI * (n - 1000) / 25.0));
    if (tr)
        st = wr_train_run(tr, (size_t)nsteps, r, Q, W, Z);
    for (n = 1; tr && n < nsteps; n++)
        for (i = 0; i < 2; i++) {
            double d = Z[n * 2 + i] - W[n * 2 + i] - r[n * 2 + i];
            if (Q[n * 2 + i] > 0)
                worst = fmax(worst, fabs(Q[n * 2 + i] - 118.6e9 * pow(d, 1.5)) / load[i]);
            else
                slack = fmax(slack, d); /* a gap: d <= 0 */
        }
    wrt_check(st >= 0 && (st & WR_INFO_CONTACT_LOST), "coupled wheels with a dip: run ok, contact lost");
    wrt_check(tr && wr_train_lost_steps(tr, 0) > 5 && wr_train_lost_steps(tr, 1) == 0,
              "contact lost on the dipped wheel only (%zu steps) while the other keeps it (%zu)",
              wr_train_lost_steps(tr, 0), wr_train_lost_steps(tr, 1));
    /* the step's root is converged to 1e-14 of A; Q then carries C_H d^1.5 to ~1e-12 */
    wrt_check(tr && worst < 1e-10 && slack <= 1e-15,
              "complementarity at every step: Q = C_H delta^1.5 to %.1e of the load where in "
              "contact, delta <= %.1e m where not", worst, slack);
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
    free(r);
    free(Q);
    free(W);
    free(Z);
}

/* Statics: 2 wheels 1.2 m apart with different loads on a smooth rail. */
static void statics(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    rigid rv;
    wr_train *tr;
    double off[2] = {0.0, 1.2}, mass[2] = {800, 800}, load[2] = {70e3, 40e3};
    int P, L, nsteps, n, i, j, p, k, nb = 20, ok = 1;
    double *Q, *W, wmean[2] = {0, 0}, qmean[2] = {0, 0}, want[2] = {0, 0}, werr = 0, qerr = 0;
    kcfg(&kc, 60, 0.05);
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, NULL);
    wr_kernel_set_size(s, &P, &L, NULL, NULL);
    nsteps = 60 * P;
    Q = malloc(sizeof(double) * 2 * nsteps);
    W = malloc(sizeof(double) * 2 * nsteps);
    rigid_init(&rv, 2, mass, load);
    tr = wr_train_create(s, &rv.v, &rv.tc, NULL);
    /* the hysteretic tables are flagged not passive (test_passivity.c); no other flag */
    ok = tr && (wr_train_run(tr, (size_t)nsteps, NULL, Q, W, NULL) & ~WR_INFO_NOT_PASSIVE) == WR_OK;
    for (n = nsteps - nb * P; ok && n < nsteps; n++)
        for (i = 0; i < 2; i++) {
            qmean[i] += Q[n * 2 + i] / (nb * P);
            wmean[i] += W[n * 2 + i] / (nb * P);
        }
    /* superposition of the moving static deflections, averaged over the bay */
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++) {
            int f, Lij;
            const double *T = wr_kernel_set_table(s, i, j, &f, &Lij);
            for (p = 0; p < P; p++)
                for (k = 0; k < Lij; k++)
                    want[i] += T[p * Lij + k] * load[j] / P;
        }
    for (i = 0; i < 2; i++) {
        qerr = fmax(qerr, fabs(qmean[i] - load[i]) / load[i]);
        werr = fmax(werr, fabs(wmean[i] - want[i]) / fabs(want[i]));
    }
    /* the trapezoidal mean of Q over a steady period is the load exactly
     * (wheel equation); the deflection's mean differs from the superposition
     * by the correlation of the force fluctuation (~0.3 % of the load) with
     * the sleeper-passing variation of the tables */
    wrt_check(ok && qerr < 1e-4, "statics: each mean force = its static load (%.1e)", qerr);
    wrt_check(ok && werr < 2e-3, "statics: mean deflection = superposition of the moving static "
              "deflections (%.1e; %.3f, %.3f mm)", werr, want[0] * 1e3, want[1] * 1e3);
    {
        double cross = 0;
        int f, Lij;
        const double *T = wr_kernel_set_table(s, 0, 1, &f, &Lij);
        for (k = 0; k < Lij; k++)
            cross += T[k] * load[1];
        wrt_check(fabs(cross) > 1e-3 * fabs(want[0]), "the neighbour's share of the deflection is "
                  "not negligible here (%.2g of it)", cross / want[0]);
    }
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
    free(Q);
    free(W);
}

/* A wheelset (m_w) under a bogie mass m_b through a primary spring k_p
 * (1 wheel, 2 dofs): very stiff -> a rigid wheel of m_w + m_b; very soft ->
 * a free wheelset carrying the bogie's weight as a constant force. */
static double suspension_case(const wr_kernel_set *s, const wr_kernel *K, double kp, double cp,
                              int stiff, double *rms)
{
    const double mw = 800, mb = 1500;
    double M[4] = {mw, 0, 0, mb}, Kp[4] = {kp, -kp, -kp, kp}, Cp[4] = {cp, -cp, -cp, cp};
    double f[2] = {mw * G, mb * G}, hz = 118.6e9, worst = 0, sq = 0;
    int dof = 0, nsteps = 4000, n;
    wr_vehicle_config v = {2, 1, M, Cp, Kp, f, &dof};
    wr_train_config tc = {&hz, WR_START_STATIC, 0};
    wr_contact_config cc;
    wr_contact *c;
    wr_train *tr = wr_train_create(s, &v, &tc, NULL);
    double *r = malloc(sizeof(double) * nsteps), *Q = malloc(sizeof(double) * nsteps),
           *Q1 = malloc(sizeof(double) * nsteps);
    wr_contact_config_init(&cc);
    cc.wheel_mass = stiff ? mw + mb : mw;
    cc.load = (mw + mb) * G;
    c = wr_contact_create(K, &cc, NULL);
    for (n = 0; n < nsteps; n++)
        r[n] = rough(n, 0.0);
    if (!tr || !c || wr_train_run(tr, (size_t)nsteps, r, Q, NULL, NULL) < 0) {
        worst = HUGE_VAL;
    } else {
        wr_contact_run(c, (size_t)nsteps, r, Q1, NULL, NULL);
        for (n = 0; n < nsteps; n++) {
            worst = fmax(worst, fabs(Q[n] - Q1[n]));
            sq += (Q1[n] - cc.load) * (Q1[n] - cc.load) / nsteps;
        }
    }
    *rms = sqrt(sq);
    wr_train_destroy(tr);
    wr_contact_destroy(c);
    free(r);
    free(Q);
    free(Q1);
    return worst;
}

static void suspension_limits(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_kernel *K;
    double off = 0, e_stiff, e_soft, e_mid, rms;
    kcfg(&kc, 60, 0.02);
    s = wr_kernel_set_create(t, &kc, 1, &off, NULL, NULL);
    K = wr_kernel_create(t, &kc, NULL);
    /* k_p = 1e14 N/m: the relative mode at 60 kHz, 60 x the contact
     * resonance; its quasi-static share of the force goes as (f_c / f_p)^2 */
    e_stiff = suspension_case(s, K, 1e14, 0, 1, &rms);
    wrt_check(e_stiff < 1e-3 * rms, "very stiff primary suspension = rigid wheel of the combined "
              "mass: max |dQ| %.2g N (dynamic force RMS %.0f N)", e_stiff, rms);
    /* k_p = 10 N/m: the bogie's 0.01 Hz mode; the spring force changes by
     * k_p times the wheel's motion (~10 um): 1e-4 N */
    e_soft = suspension_case(s, K, 10, 0, 0, &rms);
    wrt_check(e_soft < 1e-6 * rms, "very soft primary suspension = free wheelset: max |dQ| %.2g N "
              "(RMS %.0f N)", e_soft, rms);
    /* a real one (1 MN/m, 10 kN s/m) differs from both, so the tests can fail */
    e_mid = suspension_case(s, K, 1e6, 1e4, 0, &rms);
    wrt_check(e_mid > 1e-3 * rms, "a real primary suspension differs from a free wheelset "
              "(%.2g N)", e_mid);
    wr_kernel_destroy(K);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

/* The matrix-exponential update against the closed form: one wheel with a
 * negligible damping to ground (C = 1e-9 N s/m) takes the general path. */
static void exact_update(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    double off = 0, M = 800, C = 1e-9, f = 70e3, hz = 118.6e9, worst = 0;
    int dof = 0, nsteps = 3000, n;
    wr_vehicle_config v1 = {1, 1, &M, NULL, NULL, &f, &dof}, v2 = {1, 1, &M, &C, NULL, &f, &dof};
    wr_train_config tc = {&hz, WR_START_REST, 0};
    wr_train *a, *b;
    double *r = malloc(sizeof(double) * nsteps), *Qa = malloc(sizeof(double) * nsteps),
           *Qb = malloc(sizeof(double) * nsteps);
    kcfg(&kc, 60, 0.02);
    s = wr_kernel_set_create(t, &kc, 1, &off, NULL, NULL);
    a = wr_train_create(s, &v1, &tc, NULL);
    b = wr_train_create(s, &v2, &tc, NULL);
    for (n = 0; n < nsteps; n++)
        r[n] = rough(n, 0);
    wr_train_run(a, (size_t)nsteps, r, Qa, NULL, NULL);
    wr_train_run(b, (size_t)nsteps, r, Qb, NULL, NULL);
    for (n = 0; n < nsteps; n++)
        worst = fmax(worst, fabs(Qa[n] - Qb[n]) / f);
    /* C/M dt = 4e-17: the two updates agree to rounding (a start from
     * rest, the load applied at t = 0, so the run is fully dynamic) */
    wrt_check(a && b && worst < 1e-9, "exact (matrix exponential, first-order hold) update = the "
              "closed-form rigid-wheel update: max |dQ| %.1e of the load", worst);
    wr_train_destroy(a);
    wr_train_destroy(b);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
    free(r);
    free(Qa);
    free(Qb);
}

/* Linear limit: 2 wheels 1 m apart on a Winkler-like track (springs every
 * 2 cm: one kernel row describes it), a 10 nm sinusoidal profile: the
 * steady state is Qh = -(a_H I + a_W I + A_R(zeta))^{-1} rh with
 * A_R,ij = sum_k Kbar_ij[k] zeta^-k, the discrete system's own receptance
 * matrix. */
static void linear_limit(void)
{
    wr_track *t;
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    wr_kernel_set *s;
    rigid rv;
    wr_train *tr;
    const double V = 20.0, lambda = 0.2, r0 = 1e-8;
    double off[2] = {0.0, 1.0}, mass[2] = {800, 800}, load[2] = {70e3, 70e3}, dt, w, err = 0;
    double *r, *Q;
    int P, L, n, N, n0, i, j, k;
    double complex zi, aw, aH, AR[4] = {0, 0, 0, 0}, rh[2], want[2], got[2], det;
    t = wrt_winkler_track(0.3);
    kcfg(&kc, V, 0.1);
    wr_kernel_set_config_init(&sc);
    sc.tolerance = 0;
    s = wr_kernel_set_create(t, &kc, 2, off, &sc, NULL);
    wr_kernel_set_size(s, &P, &L, &dt, NULL);
    rigid_init(&rv, 2, mass, load);
    tr = wr_train_create(s, &rv.v, &rv.tc, NULL);
    w = 2 * WRT_PI * V / lambda;
    N = (int)(1.2 / dt);
    r = malloc(sizeof(double) * 2 * N);
    Q = malloc(sizeof(double) * 2 * N);
    for (n = 0; n < N; n++)
        for (i = 0; i < 2; i++)
            r[n * 2 + i] = r0 * sin(w * n * dt + 2 * WRT_PI * off[i] / lambda);
    wr_train_run(tr, (size_t)N, r, Q, NULL, NULL);
    n0 = N - 4000;
    for (i = 0; i < 2; i++) {
        double sr = 0, si = 0;
        for (n = n0; n < N; n++) {
            sr += (Q[n * 2 + i] - load[i]) * cos(w * n * dt);
            si += (Q[n * 2 + i] - load[i]) * sin(w * n * dt);
        }
        got[i] = 2.0 / (N - n0) * (sr - I * si);
        rh[i] = -I * r0 * cexp(I * 2 * WRT_PI * off[i] / lambda);
    }
    zi = 1.0 / cexp(I * w * dt);
    {
        double complex vF = dt / (2 * mass[0]) * (1.0 + zi) / (1.0 - zi);
        aw = (dt * zi * vF + dt * dt / (6 * mass[0]) * (2.0 * zi + 1.0)) / (1.0 - zi);
    }
    aH = (2.0 / 3.0) * pow(load[0] / 118.6e9, 2.0 / 3.0) / load[0];
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++) {
            int f, Lij, p;
            const double *T = wr_kernel_set_table(s, i, j, &f, &Lij);
            for (k = 0; k < Lij; k++) {
                double kr = 0;
                for (p = 0; p < P; p++)
                    kr += T[p * Lij + k] / P;
                AR[i * 2 + j] += kr * cpow(zi, f + k);
            }
        }
    {
        double complex a = aH + aw + AR[0], b = AR[1], c = AR[2], d = aH + aw + AR[3];
        det = a * d - b * c;
        want[0] = -(d * rh[0] - b * rh[1]) / det;
        want[1] = -(-c * rh[0] + a * rh[1]) / det;
    }
    for (i = 0; i < 2; i++)
        err = fmax(err, cabs(got[i] - want[i]) / cabs(want[i]));
    /* as the single-wheel test: Hertz nonlinearity ~ (r0/delta0)^2 */
    wrt_check(tr && err < 1e-6, "linear limit, 2 wheels 1 m apart: Q = -(a_H + a_W + A_R)^-1 r "
              "(N x N receptance matrix) to %.1e", err);
    wrt_check(cabs(AR[1]) > 1e-2 * cabs(AR[0]), "the cross receptance matters here: |A_01| = %.2g "
              "|A_00|", cabs(AR[1]) / cabs(AR[0]));
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
    free(r);
    free(Q);
}

/* The lag cut: at tolerance 1e-3 the 2.5 m pair's table loses its tail
 * lags; the forces move by less than the tolerance times the load against
 * tolerance 1e-6 (which keeps every lag here). */
static void lag_convergence(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.6, 1);
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    wr_kernel_set *s[2];
    rigid rv;
    double off[2] = {0.0, 2.5}, mass[2] = {800, 800}, load[2] = {70e3, 70e3}, worst = 0;
    int nsteps = 3000, n, i, f[2], L[2];
    double *r = malloc(sizeof(double) * 2 * nsteps), *Q[2];
    kcfg(&kc, 60, 0.05);
    rigid_init(&rv, 2, mass, load);
    for (n = 0; n < nsteps; n++)
        for (i = 0; i < 2; i++)
            r[n * 2 + i] = rough(n, off[i]);
    for (i = 0; i < 2; i++) {
        wr_train *tr;
        wr_kernel_set_config_init(&sc);
        sc.tolerance = i ? 1e-6 : 1e-3;
        s[i] = wr_kernel_set_create(t, &kc, 2, off, &sc, NULL);
        wr_kernel_set_table(s[i], 1, 0, &f[i], &L[i]);
        Q[i] = malloc(sizeof(double) * 2 * nsteps);
        tr = wr_train_create(s[i], &rv.v, &rv.tc, NULL);
        wr_train_run(tr, (size_t)nsteps, r, Q[i], NULL, NULL);
        wr_train_destroy(tr);
    }
    for (n = 0; n < 2 * nsteps; n++)
        worst = fmax(worst, fabs(Q[0][n] - Q[1][n]) / load[n % 2]);
    wrt_check(L[0] < L[1] && worst < 1e-3, "cross-table lag cut: tolerance 1e-3 (lags %d..%d) vs "
              "1e-6 (%d..%d) changes the forces by %.1e of the load", f[0], f[0] + L[0] - 1, f[1],
              f[1] + L[1] - 1, worst);
    for (i = 0; i < 2; i++) {
        wr_kernel_set_destroy(s[i]);
        free(Q[i]);
    }
    free(r);
    wr_track_destroy(t);
}

static void errors(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_error e;
    double off[2] = {0.0, 2.5}, M[4] = {800, 0, 0, 800}, f[2] = {7e4, 7e4}, hz[2] = {1e11, 1e11};
    double K[4] = {1e6, -1e6, -1e6, 1e6}, rr[2] = {0, NAN}, out[6];
    int dof[2] = {0, 1};
    wr_vehicle_config v = {2, 2, M, NULL, NULL, f, dof};
    wr_train_config tc = {hz, WR_START_STATIC, 0};
    wr_train *tr;
    kcfg(&kc, 60, 0.002);
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, NULL);
    M[1] = 10;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "symmetric"), "non-symmetric mass: "
              "\"%s\"", e.message);
    M[1] = M[2] = 900;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "positive definite"),
              "mass not positive definite: \"%s\"", e.message);
    M[1] = M[2] = 0;
    M[3] = NAN;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "mass[1][1]"), "NaN mass: \"%s\"",
              e.message);
    M[3] = 800;
    dof[1] = 2;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "wheel_dof[1]"), "wheel dof out of "
              "range: \"%s\"", e.message);
    dof[1] = 0;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "wheel_dof"), "repeated wheel dof: "
              "\"%s\"", e.message);
    dof[1] = 1;
    v.stiffness = K;
    K[1] = NAN;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "stiffness"), "NaN stiffness: \"%s\"",
              e.message);
    K[1] = -1e6;
    {
        /* a negative-definite stiffness and a spring of negative stiffness
         * between the wheels (symmetric, eigenvalues -2e6 and 0) */
        double Kn[4] = {-1e6, 0, 0, -1e6}, Km[4] = {-1e6, 1e6, 1e6, -1e6};
        v.stiffness = Kn;
        wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "stiffness") &&
                      wrt_has(&e, "eigenvalue -1e+06"),
                  "negative-definite stiffness refused, naming the eigenvalue: \"%s\"", e.message);
        v.stiffness = Km;
        wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "eigenvalue -2e+06"),
                  "negative spring between the wheels refused: \"%s\"", e.message);
        v.stiffness = NULL;
        v.damping = Km;
        wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "damping") &&
                      wrt_has(&e, "eigenvalue -2e+06"),
                  "negative dashpot refused: \"%s\"", e.message);
        v.damping = NULL;
        v.stiffness = K;
    }
    v.wheels = 1;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "wheels"), "vehicle for another "
              "number of wheels: \"%s\"", e.message);
    v.wheels = 2;
    hz[1] = -1;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "hertz[1]"), "bad Hertz constant: "
              "\"%s\"", e.message);
    hz[1] = 1e11;
    tc.phase0 = 1000;
    wrt_check(!wr_train_create(s, &v, &tc, &e) && wrt_has(&e, "phase0"), "bad phase0: \"%s\"",
              e.message);
    tc.phase0 = 0;
    {
        /* a 3-dof vehicle whose third dof floats: no statics */
        double M3[9] = {800, 0, 0, 0, 800, 0, 0, 0, 100}, f3[3] = {7e4, 7e4, 0};
        wr_vehicle_config v3 = {3, 2, M3, NULL, NULL, f3, dof};
        wrt_check(!wr_train_create(s, &v3, &tc, &e) && wrt_has(&e, "held by springs"),
                  "static start with a floating dof: \"%s\"", e.message);
    }
    tr = wr_train_create(s, &v, &tc, &e);
    wrt_check(tr != NULL, "a coupled 2-wheel vehicle is accepted (%s)", e.message);
    wrt_check(tr && wr_train_step(tr, rr, out) == WR_EINVAL && strstr(wr_train_errmsg(tr), "r[1]") &&
                  wr_train_steps(tr) == 0, "NaN roughness refused, state kept: %s",
              wr_train_errmsg(tr));
    {
        double q[2];
        wr_train_static_loads(tr, q);
        /* the spring between the wheels moves load from one to the other
         * (1e6 N/m times the difference of their static deflections, which
         * sit at different sleeper phases) but not the total */
        wrt_check(tr && fabs(q[0] + q[1] - 1.4e5) < 1e-9 * 1.4e5 && fabs(q[0] - 7e4) < 100,
                  "static loads %.3f + %.3f N = the vehicle's weight", q[0], q[1]);
    }
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

/* A refused step leaves the stepper as it was: an absurd roughness at the
 * first step (which would become the wheel's start position) and a force
 * overflow later are refused, and the run that follows is bit for bit the
 * run without the refused step, for two coupled wheels and for one. */
static void refused_steps(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    rigid a, b;
    double off[2] = {0.0, -2.5}, m[2] = {800, 800}, q[2] = {7e4, 7e4}, r[2], bad[2] = {0, 1e300};
    double oa[6], ob[6], huge_up[2] = {-1e300, 0};
    int N, n, same = 1, ok = 1;
    kcfg(&kc, 60, 0.004);
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, NULL);
    for (N = 1; N <= 2; N++) {
        wr_train *ta, *tb;
        rigid_init(&a, N, m, q);
        rigid_init(&b, N, m, q);
        {
            wr_kernel_set *sN = N == 1 ? wr_kernel_set_create(t, &kc, 1, off, NULL, NULL) : s;
            ta = wr_train_create(sN, &a.v, &a.tc, NULL);
            tb = wr_train_create(sN, &b.v, &b.tc, NULL);
            if (N == 1)
                wr_kernel_set_destroy(sN); /* the steppers keep copies */
        }
        ok = ta && tb;
        /* r = 1e300 at step 0: refused, nothing taken */
        ok = ok && wr_train_step(ta, bad + 2 - N, oa) == WR_EINVAL && wr_train_steps(ta) == 0 &&
             strstr(wr_train_errmsg(ta), "roughness");
        for (n = 0; ok && n < 200; n++) {
            r[0] = rough(n, 0);
            r[1] = rough(n, -2.5);
            if (n == 100) /* an overflow in the middle: refused, state kept */
                ok = wr_train_step(ta, huge_up, oa) == WR_EINVAL && wr_train_steps(ta) == 100;
            ok = ok && wr_train_step(ta, r, oa) >= 0 && wr_train_step(tb, r, ob) >= 0;
            same = same && !memcmp(oa, ob, sizeof(double) * 3 * N);
        }
        wrt_check(ok && same, "%d wheel(s): refused steps (r = 1e300 at step 0, -1e300 at step 100) "
                  "leave the stepper usable, the run bit for bit the run without them (%s)", N,
                  ta ? wr_train_errmsg(ta) : "");
        wr_train_destroy(ta);
        wr_train_destroy(tb);
    }
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

/* A bogie (2.5 m) on the soft-pad track, smooth rail: with the truncated
 * model's tables the pair is not passive (test_kernelset.c) and the
 * coupled wheels start to oscillate until they lose contact; with the
 * causal tables the run settles to the periodic sleeper-passing response. */
static void bogie_stability(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    rigid rv;
    double off[2] = {0.0, -2.5}, mass[2] = {800, 800}, load[2] = {70e3, 70e3};
    int nsteps = 9000, n, c, P;
    double *Q = malloc(sizeof(double) * 2 * nsteps), fl[2] = {0, 0}, late[2] = {0, 0};
    size_t lost[2] = {0, 0};
    kcfg(&kc, 60, 0.02);
    rigid_init(&rv, 2, mass, load);
    for (c = 0; c < 2; c++) {
        wr_kernel_set *s;
        wr_train *tr;
        wr_kernel_set_config_init(&sc);
        sc.causal = c;
        s = wr_kernel_set_create(t, &kc, 2, off, &sc, NULL);
        wr_kernel_set_size(s, &P, NULL, NULL, NULL);
        tr = wr_train_create(s, &rv.v, &rv.tc, NULL);
        wr_train_run(tr, (size_t)nsteps, NULL, Q, NULL, NULL);
        lost[c] = wr_train_lost_steps(tr, 0) + wr_train_lost_steps(tr, 1);
        for (n = nsteps - 2 * P; n < nsteps; n++) { /* the last two bays */
            fl[c] = fmax(fl[c], fabs(Q[2 * n] - Q[2 * (n - P)])); /* periodicity */
            late[c] = fmax(late[c], fabs(Q[2 * n] - load[0]));
        }
        wr_train_destroy(tr);
        wr_kernel_set_destroy(s);
    }
    wrt_check(lost[0] > 0, "truncated-model tables: a bogie on soft pads becomes unstable on a smooth "
              "rail (%zu steps without contact)", lost[0]);
    wrt_check(lost[1] == 0 && fl[1] < 1e-3 * late[1] && late[1] < 0.05 * load[0],
              "causal tables: it settles to the periodic response (change over a bay %.2g N, "
              "fluctuation %.0f N)", fl[1], late[1]);
    free(Q);
    wr_track_destroy(t);
}

/* The step limit: one rigid wheel's is wr_contact_dt_limit's exactly; the
 * general (matrix-exponential) path's Nyquist response gives the same to
 * rounding; a step above it is refused. */
static void step_limit(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_contact_config cc;
    wr_error e;
    double off = 0, M = 800, C = 1e-9, f = 70e3, hz = 118.6e9, l1 = 0, l2 = 0, lc = -1;
    int dof = 0, st1, st2;
    wr_vehicle_config v1 = {1, 1, &M, NULL, NULL, &f, &dof}, v2 = {1, 1, &M, &C, NULL, &f, &dof};
    wr_train_config tc = {&hz, WR_START_STATIC, 0};
    kcfg(&kc, 60, 0.02);
    s = wr_kernel_set_create(t, &kc, 1, &off, NULL, NULL);
    wr_contact_config_init(&cc);
    wr_contact_dt_limit(wr_kernel_set_kernel(s), &cc, &lc, NULL);
    st1 = wr_train_dt_limit(s, &v1, &tc, &l1, NULL);
    st2 = wr_train_dt_limit(s, &v2, &tc, &l2, NULL);
    wrt_check(st1 == WR_OK && l1 == lc,
              "one rigid wheel: the train's step limit is wr_contact_dt_limit's (%.6g s)", l1);
    /* W_ii = -dt^2/(12 M) from (I + Phi)^-1 (2 G1 - G0): rounding of the
     * exponential only */
    wrt_check(st2 == WR_OK && fabs(l2 / lc - 1) < 1e-9,
              "the exact update's Nyquist response gives the same limit (%.9g s)", l2);
    wr_kernel_set_destroy(s);
    kcfg(&kc, 0.5, 0.02); /* 2 mm at 0.5 m/s: dt = 4 ms, beyond the limit */
    s = wr_kernel_set_create(t, &kc, 1, &off, NULL, NULL);
    wrt_check(s && !wr_train_create(s, &v1, &tc, &e) && wrt_has(&e, "stability limit"),
              "a step above the limit is refused: \"%s\"", e.message);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

/* A bogie: two wheelsets (800 kg) under a frame (2600 kg, 1500 kg m^2 in
 * pitch) on primary springs (1.2 MN/m, 10 kN s/m) at +-1.2 m, on the
 * stiff-pad track.  The wheels sit 2.4 m = 4 bays apart, at one sleeper
 * phase, so the static loads are equal and carry the whole weight; a run
 * on a smooth rail stays at them on average. */
static void bogie_vehicle(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    const double mw = 800, mb = 2600, Jb = 1500, kp = 1.2e6, cp = 1e4, a = 1.2;
    /* dofs: z1, z2, z_frame, pitch (positive: front end down) */
    double M[16] = {mw, 0, 0, 0, 0, mw, 0, 0, 0, 0, mb, 0, 0, 0, 0, Jb}, K[16], C[16], q[2];
    double f[4] = {mw * G, mw * G, mb * G, 0}, hz[2] = {118.6e9, 118.6e9}, off[2] = {0.0, -2.4};
    double *Q, mean[2] = {0, 0};
    int dof[2] = {0, 1}, i, j, n, P, nsteps, ok;
    wr_vehicle_config v = {4, 2, M, C, K, f, dof};
    wr_train_config tc = {hz, WR_START_STATIC, 0};
    wr_train *tr;
    /* spring i joins wheel i to the frame point z_frame + (i ? -a : a) pitch */
    double e[2][4] = {{-1, 0, 1, a}, {0, -1, 1, -a}};
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            K[i * 4 + j] = kp * (e[0][i] * e[0][j] + e[1][i] * e[1][j]);
            C[i * 4 + j] = cp * (e[0][i] * e[0][j] + e[1][i] * e[1][j]);
        }
    kcfg(&kc, 60, 0.02);
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, NULL);
    wr_kernel_set_size(s, &P, NULL, NULL, NULL);
    tr = wr_train_create(s, &v, &tc, NULL);
    ok = tr && wr_train_static_loads(tr, q) == WR_OK;
    wrt_check(ok && fabs(q[0] + q[1] - (2 * mw + mb) * G) < 1e-9 * (2 * mw + mb) * G &&
                  fabs(q[0] - q[1]) < 1e-9 * q[0],
              "bogie statics: equal wheel loads %.3f, %.3f N carry the weight %.3f N", ok ? q[0] : 0,
              ok ? q[1] : 0, (2 * mw + mb) * G);
    nsteps = 20 * P;
    Q = malloc(sizeof(double) * 2 * nsteps);
    ok = ok && (wr_train_run(tr, (size_t)nsteps, NULL, Q, NULL, NULL) & ~WR_INFO_NOT_PASSIVE) == WR_OK;
    for (n = nsteps - 10 * P; ok && n < nsteps; n++)
        for (i = 0; i < 2; i++)
            mean[i] += Q[2 * n + i] / (10 * P);
    /* the frame's 2-4 Hz modes barely move in 0.2 s (started at rest in
     * equilibrium): the wheel forces average to the static loads */
    wrt_check(ok && fabs(mean[0] / q[0] - 1) < 1e-3 && fabs(mean[1] / q[1] - 1) < 1e-3,
              "bogie on a smooth rail: mean wheel forces %.1f, %.1f N = the static loads", mean[0],
              mean[1]);
    free(Q);
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

void wrt_suite_train(void)
{
    far_apart();
    loss_on_one();
    statics();
    suspension_limits();
    exact_update();
    linear_limit();
    lag_convergence();
    bogie_stability();
    step_limit();
    bogie_vehicle();
    errors();
    refused_steps();
}
