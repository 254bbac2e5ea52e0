/* test_green.c — time-domain Green's functions and the moving-wheel kernel.
 *
 * References used: the receptance itself (the two-sided g must transform
 * back to G), an explicit two-sided sum over +-omega (Hermitian symmetry:
 * the imaginary part must vanish), reciprocity, convergence with the grid,
 * and a direct quadrature of g against the hat functions through the
 * fixed-pair FFT path, which shares no code with the kernel's separable
 * frequency sum.
 */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"


static wr_green *green(const wr_track *t, double period, double fmax)
{
    wr_grid_config g;
    wr_grid_config_init(&g);
    g.period = period;
    g.f_max = fmax;
    return wr_green_create(t, &g, NULL);
}

static double complex receptance(const wr_track *t, double f, double x, double xi)
{
    wr_periodic *p = wr_periodic_create(t, NULL);
    double g[2] = {NAN, NAN};
    wr_periodic_set_omega(p, WRT_TWO_PI * f);
    wr_periodic_set_source(p, xi);
    wr_periodic_eval(p, 1, &x, g, NULL);
    wr_periodic_destroy(p);
    return g[0] + I * g[1];
}

/* The untruncated g is the inverse transform of G: transforming it back
 * over the window [-T/2, T/2) must give G up to (a) the error of linear
 * interpolation, (w dt)^2/12 (dt = 25 us), and (b) the part of the
 * hysteretic 1/t tail outside the window, (2/pi) |Im G(0+)| / (w T/2)
 * (from Si(wT/2) -> pi/2).  The jump of g at t = 0 adds an error of the
 * same order as (a).  Tolerance: 2 x (a + b) + 1e-4. */
static void two_sided_retransform(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    double T = 2.0, dt, f[] = {20, 75, 300, 1000}, w[4], out[8], worst = 0, wf = 0;
    wr_green *g = green(t, T, 20000);
    double complex g0 = receptance(t, 1e-9, 0.272, 0.272);
    int i;
    wr_green_size(g, NULL, NULL, &dt);
    wr_green_set_pair(g, 0.272, 0.272);
    for (i = 0; i < 4; i++)
        w[i] = WRT_TWO_PI * f[i];
    wr_green_retransform(g, 4, w, 0, out);
    for (i = 0; i < 4; i++) {
        double complex G = receptance(t, f[i], 0.272, 0.272);
        double tol = 1e-4 + 2.0 * ((w[i] * dt) * (w[i] * dt) / 12 +
                                   (2 / 3.14159265) * fabs(cimag(g0)) / (w[i] * T / 2) / cabs(G));
        double e = wrt_relerr(WRT_C(out, i), G);
        if (e / tol > worst) {
            worst = e / tol;
            wf = f[i];
        }
    }
    wrt_check(worst <= 1.0,
              "two-sided g transforms back to G (20 Hz - 1 kHz) within its quadrature error: "
              "worst err/tol %.2f (at %.0f Hz)", worst, wf);
    wr_green_destroy(g);
    wr_track_destroy(t);
}

/* Truncation: report the re-transform of the causal g against G, and check
 * it is what the publication describes: close at mid frequencies, further
 * off at the lowest. */
static void causal_retransform(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_green *g = green(t, 0.5, 20000);
    double f[] = {5, 20, 100, 563, 1138}, w[5], out[10], r[5];
    int i;
    wr_green_set_pair(g, 0.272, 0.272);
    for (i = 0; i < 5; i++)
        w[i] = WRT_TWO_PI * f[i];
    wr_green_retransform(g, 5, w, 1, out);
    for (i = 0; i < 5; i++)
        r[i] = cabs(WRT_C(out, i)) / cabs(receptance(t, f[i], 0.272, 0.272));
    wrt_check(fabs(r[2] - 1) < 0.1 && fabs(r[3] - 1) < 0.1 && fabs(r[4] - 1) < 0.1 &&
                  fabs(r[0] - 1) > fabs(r[3] - 1),
              "truncated g re-transformed: |Ghat/G| = %.3f (5 Hz), %.3f (20 Hz), %.3f (100 Hz), "
              "%.3f (563 Hz), %.3f (1138 Hz)", r[0], r[1], r[2], r[3], r[4]);
    wr_green_destroy(g);
    wr_track_destroy(t);
}

/* Hermitian symmetry: the explicit two-sided sum over +-omega_j of
 * G(omega) e^{i omega t} (G(-omega) from the solver) is real and equals g. */
static void hermitian_real(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.594, 1);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double T = 0.2, f_hi = 3000, dw = WRT_TWO_PI / T, ts[3] = {0.0013, 0.0071, 0.023}, x = 0.1, xi = 0.4;
    double complex sum[3] = {0, 0, 0};
    double maxre = 0, maxim = 0;
    size_t j, n = (size_t)(f_hi * T);
    int i;
    for (j = 0; j < n; j++) {
        double w = (j + 0.5) * dw, a[2], b[2];
        wr_periodic_set_omega(p, w);
        wr_periodic_set_source(p, xi);
        wr_periodic_eval(p, 1, &x, a, NULL);
        wr_periodic_set_omega(p, -w);
        wr_periodic_set_source(p, xi);
        wr_periodic_eval(p, 1, &x, b, NULL);
        for (i = 0; i < 3; i++)
            sum[i] += (a[0] + I * a[1]) * cexp(I * w * ts[i]) + (b[0] + I * b[1]) * cexp(-I * w * ts[i]);
    }
    for (i = 0; i < 3; i++) {
        maxre = fmax(maxre, fabs(creal(sum[i])));
        maxim = fmax(maxim, fabs(cimag(sum[i])));
    }
    wrt_check(maxim <= 1e-12 * maxre, "sum over +-omega of G e^{iwt} is real: |Im|/|Re| = %.1e",
              maxim / maxre);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

static void reciprocity_and_causality(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.594, 1);
    wr_green *g = green(t, 0.3, 15000);
    double ts[6] = {-0.01, 0.0, 1e-4, 0.002, 0.011, 0.05}, a[6], b[6], big = 0, diff = 0;
    double neg[3] = {-0.02, -0.003, -1e-5}, z[3];
    int i;
    wr_green_set_pair(g, 0.05, 0.9);
    wr_green_eval(g, 6, ts, 0, a);
    wr_green_set_pair(g, 0.9, 0.05);
    wr_green_eval(g, 6, ts, 0, b);
    for (i = 0; i < 6; i++) {
        big = fmax(big, fabs(a[i]));
        diff = fmax(diff, fabs(a[i] - b[i]));
    }
    wrt_check(diff <= 1e-9 * big, "reciprocity g(x, xi, t) = g(xi, x, t): max diff %.1e of max |g|",
              diff / big);
    wr_green_eval(g, 3, neg, 1, z);
    wrt_check(z[0] == 0 && z[1] == 0 && z[2] == 0, "truncated g is exactly zero for t < 0");
    wr_green_destroy(g);
    wr_track_destroy(t);
}

/* Convergence: doubling T and f_max together changes g little, and less
 * each time.  The rate is O(1/f_max): the closed-form tail uses the
 * loss-free shear stiffness, so an O(eta/w) remainder is left beyond f_max
 * (hence 0.7, not 0.5, for the ratio of successive changes). */
static void convergence(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    double ts[5] = {2e-4, 1e-3, 5e-3, 0.03, 0.1}, v[3][5], d1 = 0, d2 = 0, big = 0;
    double grids[3][2] = {{0.25, 10000}, {0.5, 20000}, {1.0, 40000}};
    int i, j;
    for (i = 0; i < 3; i++) {
        wr_green *g = green(t, grids[i][0], grids[i][1]);
        wr_green_set_pair(g, 0.272, 0.272);
        wr_green_eval(g, 5, ts, 1, v[i]);
        wr_green_destroy(g);
    }
    for (j = 0; j < 5; j++) {
        big = fmax(big, fabs(v[2][j]));
        d1 = fmax(d1, fabs(v[0][j] - v[2][j]));
        d2 = fmax(d2, fabs(v[1][j] - v[2][j]));
    }
    wrt_check(d2 < 0.7 * d1 && d2 < 1e-3 * big,
              "g converges with the grid: max change %.1e (T 0.25 s, 10 kHz) > %.1e (0.5 s, 20 kHz) "
              "relative to max |g|", d1 / big, d2 / big);
    wrt_check(fabs(v[2][0] - 1.0 / (2 * sqrt(0.4 * 81e9 * 62.92e-4 * 7850 * 62.92e-4))) <
                  0.3 * fabs(v[2][0]),
              "g just after the impact is of the order of the shear-beam step 1/(2 sqrt(kGS m)): "
              "%.3e", v[2][0]);
    wr_track_destroy(t);
}

/* Direct hat integral of g through the fixed-pair path (fine midpoint rule
 * on each half of the hat). */
static double direct_entry(wr_green *g, double x, double xi, int k, double dt)
{
    enum { NQ = 200 };
    double tt[2 * NQ], v[2 * NQ], sum = 0;
    int i;
    wr_green_set_pair(g, x, xi);
    for (i = 0; i < NQ; i++) {
        double u = (i + 0.5) / NQ;
        tt[2 * i] = (k + u) * dt;
        tt[2 * i + 1] = (k - u) * dt;
    }
    wr_green_eval(g, 2 * NQ, tt, 1, v);
    for (i = 0; i < NQ; i++)
        sum += (1 - (i + 0.5) / NQ) * (v[2 * i] + (k > 0 ? v[2 * i + 1] : 0)) * dt / NQ;
    return sum;
}

static void kernel_against_direct(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_kernel_config kc;
    wr_kernel *K;
    wr_green *g = green(t, 0.5, 30000);
    const double *tab;
    int P, L, ps[3] = {0, 51, 136}, ks[5] = {0, 1, 3, 40, 400}, i, j;
    double dt, step, worst = 0, peak = 0;
    wr_kernel_config_init(&kc);
    kc.memory = 0.015;
    kc.grid.f_max = 30000;
    K = wr_kernel_create(t, &kc, NULL);
    wr_kernel_size(K, &P, &L, &dt, &step);
    tab = wr_kernel_table(K);
    for (i = 0; i < L; i++)
        peak = fmax(peak, fabs(tab[136 * L + i]));
    for (i = 0; i < 3; i++)
        for (j = 0; j < 5; j++) {
            int p = ps[i], k = ks[j];
            double x = p * step, d = direct_entry(g, x, x - k * step, k, dt);
            worst = fmax(worst, fabs(tab[p * L + k] - d) / peak);
        }
    wrt_check(P == 272 && L == (int)ceil(0.015 / dt) + 1, "kernel geometry: P = %d phases, %d lags", P,
              L);
    wrt_check(worst <= 2e-4,
              "kernel table (separable Bloch sum) = direct hat integrals of g (fixed-pair FFT "
              "path), f_max 30 kHz: max diff %.1e of the peak entry", worst);
    wr_kernel_destroy(K);
    wr_green_destroy(g);
    wr_track_destroy(t);
}

static void kernel_fmax_and_memory(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_kernel_config kc;
    double f[3] = {7500, 15000, 30000}, k0[3], sums[3], mem[3] = {0.03, 0.06, 0.12};
    int i, P, L;
    wr_kernel_config_init(&kc);
    kc.memory = 0.01;
    for (i = 0; i < 3; i++) {
        wr_kernel *K;
        kc.grid.f_max = f[i];
        K = wr_kernel_create(t, &kc, NULL);
        wr_kernel_size(K, &P, &L, NULL, NULL);
        k0[i] = wr_kernel_table(K)[136 * L];
        wr_kernel_destroy(K);
    }
    wrt_check(fabs(k0[1] - k0[2]) < 0.5 * fabs(k0[0] - k0[2]) && fabs(k0[1] - k0[2]) < 2e-3 * k0[2],
              "instantaneous compliance K[p][0] converges with f_max: %.6e (7.5 kHz), %.6e (15), "
              "%.6e (30) m/N", k0[0], k0[1], k0[2]);
    kc.grid.f_max = 6000;
    for (i = 0; i < 3; i++) {
        wr_kernel *K;
        const double *tab;
        int k;
        double s = 0;
        kc.memory = mem[i];
        K = wr_kernel_create(t, &kc, NULL);
        wr_kernel_size(K, &P, &L, NULL, NULL);
        tab = wr_kernel_table(K);
        for (k = 0; k < L; k++)
            s += tab[k];
        sums[i] = s;
        wr_kernel_destroy(K);
    }
    wrt_check(fabs(sums[2] - sums[1]) < 0.3 * fabs(sums[1] - sums[0]) &&
                  fabs(sums[2] - sums[1]) < 1e-3 * sums[2],
              "moving static sum converges with memory: Q0 sum K = %.4f, %.4f, %.4f mm (30, 60, "
              "120 ms)", 70e3 * sums[0] * 1e3, 70e3 * sums[1] * 1e3, 70e3 * sums[2] * 1e3);
    wr_track_destroy(t);
}

static void kernel_deterministic(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.594, 1);
    wr_kernel_config kc;
    wr_kernel *a, *b;
    int P, L;
    wr_kernel_config_init(&kc);
    kc.memory = 0.01;
    kc.grid.f_max = 5000;
    kc.threads = 1;
    a = wr_kernel_create(t, &kc, NULL);
    kc.threads = 3;
    b = wr_kernel_create(t, &kc, NULL);
    wr_kernel_size(a, &P, &L, NULL, NULL);
    wrt_check(memcmp(wr_kernel_table(a), wr_kernel_table(b), (size_t)P * L * sizeof(double)) == 0,
              "kernel table is bit-identical with 1 and 3 threads");
    wr_kernel_destroy(a);
    wr_kernel_destroy(b);
    wr_track_destroy(t);
}

/* The grid sum is anti-periodic in T: times outside -T/2 <= t < T/2 would
 * return an aliased copy (g(0.001 + 20 T) = g(0.001) before), so they are
 * refused; the window's edge and any negative truncated time are fine. */
static void eval_window(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_green *g = green(t, 0.5, 5000);
    double far = 10.001, edge[3] = {-0.25, 0.2499, -7.0}, out[3] = {-1, -1, -1}, v;
    wr_green_set_pair(g, 0.272, 0.272);
    wrt_check(wr_green_eval(g, 1, &far, 1, &v) == WR_EINVAL &&
                  strstr(wr_green_errmsg(g), "t[0] = 10.001 s") &&
                  strstr(wr_green_errmsg(g), "t < 0.25 s") && strstr(wr_green_errmsg(g), "20.002"),
              "t = 10.001 s with T = 0.5 s refused: \"%s\"", wr_green_errmsg(g));
    wrt_check(wr_green_eval(g, 3, edge, 0, out) == WR_EINVAL && out[0] == -1 &&
                  strstr(wr_green_errmsg(g), "t[2] = -7 s") &&
                  strstr(wr_green_errmsg(g), "-0.25 <= t < 0.25 s"),
              "two-sided t = -7 s refused before anything is written: \"%s\"", wr_green_errmsg(g));
    wrt_check(wr_green_eval(g, 2, edge, 0, out) == WR_OK && wr_green_eval(g, 3, edge, 1, out) == WR_OK &&
                  out[0] == 0 && out[2] == 0 && out[1] != 0,
              "window edges -T/2 and T/2 - 0.1 ms accepted; truncated g(-7 s) = 0 exactly");
    wr_green_destroy(g);
    wr_track_destroy(t);
}

/* The automatic period is one rule (wr_kernel_auto_period): a kernel asked
 * for period 0 is the kernel of the explicit automatic period, bit for bit,
 * and reports that period. */
static void kernel_auto_period(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_kernel_config kc, used;
    wr_kernel *a, *b;
    int P, L;
    wr_kernel_config_init(&kc);
    kc.memory = 0.013;
    kc.grid.f_max = 3000;
    a = wr_kernel_create(t, &kc, NULL);
    kc.grid.period = wr_kernel_auto_period(kc.memory);
    b = wr_kernel_create(t, &kc, NULL);
    wr_kernel_size(a, &P, &L, NULL, NULL);
    wr_kernel_get_config(a, &used);
    wrt_check(wr_kernel_auto_period(0.013) == 0.013 + 0.05 && used.grid.period == kc.grid.period,
              "automatic period = memory + 0.05 s = %g s, reported by get_config", used.grid.period);
    wrt_check(memcmp(wr_kernel_table(a), wr_kernel_table(b), (size_t)P * L * sizeof(double)) == 0,
              "period 0 gives the table of the explicit automatic period, bit for bit");
    wr_kernel_destroy(a);
    wr_kernel_destroy(b);
    wr_track_destroy(t);
}

static void errors(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_kernel_config kc;
    wr_grid_config gc;
    wr_error e;
    wr_kernel *K;
    wr_green *g;
    double step, x = 0, out[2];
    wr_kernel_config_init(&kc);
    kc.step = 0.0021;
    K = wr_kernel_create(t, &kc, &e);
    wrt_check(!K && e.status == WR_EINVAL && strstr(e.message, "does not divide"),
              "step that does not divide the bay refused: \"%s\"", e.message);
    kc.adjust_step = 1;
    kc.memory = 0.002;
    kc.grid.f_max = 2000;
    K = wr_kernel_create(t, &kc, &e);
    wr_kernel_size(K, NULL, NULL, NULL, &step);
    wrt_check(K && fabs(step - 0.544 / 259) < 1e-15, "adjust_step uses bay/P: step %.9f m (P = 259)",
              step);
    wr_kernel_destroy(K);
    wr_kernel_config_init(&kc);
    kc.speed = -60;
    wrt_check(!wr_kernel_create(t, &kc, &e) && strstr(e.message, "speed"), "speed <= 0: \"%s\"",
              e.message);
    wr_kernel_config_init(&kc);
    kc.speed = NAN;
    wrt_check(!wr_kernel_create(t, &kc, &e) && strstr(e.message, "speed"), "speed NaN: \"%s\"",
              e.message);
    wr_kernel_config_init(&kc);
    kc.memory = 1e6;
    wrt_check(!wr_kernel_create(t, &kc, &e) && e.status == WR_EINVAL && strstr(e.message, "memory"),
              "absurd memory refused before allocating: \"%s\"", e.message);
    wr_kernel_config_init(&kc);
    kc.threads = 0;
    wrt_check(!wr_kernel_create(t, &kc, &e) && strstr(e.message, "threads"), "threads = 0: \"%s\"",
              e.message);
    wr_kernel_config_init(&kc);
    kc.grid.period = 0.05;
    wrt_check(!wr_kernel_create(t, &kc, &e) && strstr(e.message, "alias"),
              "period shorter than memory: \"%s\"", e.message);
    wr_kernel_config_init(&kc);
    kc.grid.f_max = -1;
    wrt_check(!wr_kernel_create(t, &kc, &e) && strstr(e.message, "f_max"), "f_max < 0: \"%s\"",
              e.message);
    wr_grid_config_init(&gc);
    gc.period = INFINITY;
    wrt_check(!wr_green_create(t, &gc, &e) && strstr(e.message, "period"), "period inf: \"%s\"",
              e.message);
    g = wr_green_create(t, NULL, &e);
    wrt_check(wr_green_eval(g, 1, &x, 1, out) == WR_ENOTREADY, "eval before set_pair: %s",
              wr_green_errmsg(g));
    wrt_check(wr_green_set_pair(g, NAN, 0) == WR_EINVAL, "x = NaN: %s", wr_green_errmsg(g));
    wr_green_destroy(g);
    wr_green_destroy(NULL);
    wr_kernel_destroy(NULL);
    wr_track_destroy(t);
}

void wrt_suite_green(void)
{
    two_sided_retransform();
    causal_retransform();
    hermitian_real();
    reciprocity_and_causality();
    convergence();
    kernel_against_direct();
    kernel_fmax_and_memory();
    kernel_deterministic();
    kernel_auto_period();
    eval_window();
    errors();
}
