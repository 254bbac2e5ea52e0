/* test_roughness.c — roughness PSD, bin integrals, seeded realisation, FFT
 * synthesis against the direct sum, statistics, band levels, ISO 3095 and
 * every error path of wr_roughness.h.
 *
 * Tolerances and what they mean:
 *   - 1e-13 relative on a bin or range integral: a 16-point Gauss-Legendre
 *     rule on a smooth power law is good to about 1e-16 per bin and the
 *     closed form to a few ulps; 1e-13 leaves room for pow/expm1 rounding.
 *   - 1e-12 of the theoretical RMS on profile values: the bar for
 *     "FFT synthesis equals the direct sum"; observed ~1e-14.  The
 *     reference here is a plain double sum written in this file (accurate
 *     to ~1e-13 of the RMS for x < 3 m, where Omega x < 1000 rad); far out in
 *     the period the reference is wr_roughness_eval (double-double phases)
 *     on a dyadic grid, so that the positions are exact doubles.
 *   - 1e-10 relative on the RMS over a full period: exact by discrete
 *     orthogonality; the only error is that d_omega = 2 pi / (N dx) is a
 *     rounded double, which shifts the sampling by ~1e-12 rad per period.
 *   - 0 (bit equality) for anything that must be reproducible.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* ---------------------------------------------------------------- helpers */

/* 16-point Gauss-Legendre nodes/weights on [-1, 1], by Newton on P_16. */
static void gauss_legendre(int n, double *x, double *w)
{
    int i, j;
    for (i = 0; i < n; i++) {
        double z = cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5)), z1, pp = 0;
        do {
            double p1 = 1.0, p2 = 0.0, p3;
            for (j = 0; j < n; j++) {
                p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
            }
            pp = n * (z * p1 - p2) / (z * z - 1.0);
            z1 = z;
            z = z1 - p1 / pp;
        } while (fabs(z - z1) > 1e-15);
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
    }
}

static double psd_formula(const wr_roughness_config *c, double w)
{
    return (c->kr * w + c->omega0) * exp(-c->n * log(w));
}

/* Composite Gauss-Legendre (16 points) on `parts` geometric sub-intervals. */
static double quad(const wr_roughness_config *c, double a, double b, int parts)
{
    double gx[16], gw[16], s = 0.0;
    int p, i;
    gauss_legendre(16, gx, gw);
    for (p = 0; p < parts; p++) {
        double lo = a * pow(b / a, (double)p / parts), hi = a * pow(b / a, (double)(p + 1) / parts);
        double h = 0.5 * (hi - lo), m = 0.5 * (hi + lo);
        for (i = 0; i < 16; i++)
            s += gw[i] * h * psd_formula(c, m + h * gx[i]);
    }
    return s;
}

/* 16-point Gauss-Legendre on one bin [a, a + h], h given exactly (a + h
 * rounded to double would move the edge by ulp(a), 6e-11 of a bin at 353). */
static double quad_bin(const wr_roughness_config *c, double a, double h)
{
    double gx[16], gw[16], s = 0.0;
    int i;
    gauss_legendre(16, gx, gw);
    for (i = 0; i < 16; i++)
        s += gw[i] * 0.5 * h * psd_formula(c, a + 0.5 * h * (1.0 + gx[i]));
    return s;
}

/* A reduced configuration: the paper's PSD with d_omega 100 times coarser
 * (3512 components), so that direct sums are affordable. */
static void reduced_config(wr_roughness_config *c)
{
    wr_roughness_config_init(c);
    c->d_omega = 0.1;
    c->omega_max = 1.777 + 3512 * 0.1;
    c->seed = 20250918;
}

/* Plain double direct sum (the obviously-right reference). */
static double direct(const wr_roughness *r, double x)
{
    size_t n = wr_roughness_count(r), j;
    double *w = malloc(n * sizeof *w), *a = malloc(n * sizeof *a), *p = malloc(n * sizeof *p);
    double s = 0.0;
    wr_roughness_components(r, 0, n, w, a, p, NULL);
    for (j = 0; j < n; j++)
        s += a[j] * sin(w[j] * x + p[j]);
    free(w);
    free(a);
    free(p);
    return s;
}

/* ---------------------------------------------------------------- generator */

static void test_rng(void)
{
    wr_rng g;
    uint64_t first;
    double u, sum = 0, umin = 1, umax = 0;
    int i, ok;
    /* SplitMix64 from 0: published first outputs. */
    wr_rng_seed(&g, 0);
    wrt_check(g.s[0] == 0xe220a8397b1dcdafULL && g.s[1] == 0x6e789e6aa1b965f4ULL &&
                  g.s[2] == 0x06c45d188009454fULL,
              "rng: seeding uses SplitMix64 (seed 0 -> 0xe220a8397b1dcdaf, ...)");
    /* xoshiro256** from state {1, 2, 3, 4} (reference code). */
    g.s[0] = 1;
    g.s[1] = 2;
    g.s[2] = 3;
    g.s[3] = 4;
    ok = wr_rng_next(&g) == 0x2d00ULL && wr_rng_next(&g) == 0ULL &&
         wr_rng_next(&g) == 0x5a007080ULL && wr_rng_next(&g) == 0x10e0000000009d80ULL;
    wrt_check(ok, "rng: xoshiro256** from {1,2,3,4} gives 0x2d00, 0, 0x5a007080, 0x10e0000000009d80");
    wr_rng_seed(&g, 1);
    first = wr_rng_next(&g);
    wrt_check(first == 0xb3f2af6d0fc710c5ULL && wr_rng_next(&g) == 0x853b559647364ceaULL,
              "rng: seed 1 gives 0xb3f2af6d0fc710c5, 0x853b559647364cea");
    wr_rng_seed(&g, 1);
    u = wr_rng_uniform(&g);
    wrt_check(u == (double)(first >> 11) / 9007199254740992.0,
              "rng: uniform = (next >> 11) * 2^-53 exactly");
    for (i = 0; i < 100000; i++) {
        u = wr_rng_uniform(&g);
        sum += u;
        umin = fmin(umin, u);
        umax = fmax(umax, u);
    }
    /* Mean of 1e5 uniforms: sigma = 0.2887 / sqrt(1e5) = 9.1e-4; 5 sigma. */
    wrt_check(umin >= 0 && umax < 1 && fabs(sum / 100000 - 0.5) < 4.6e-3,
              "rng: 1e5 uniforms in [0, 1) with mean %.5f (0.5 +- 5 sigma)", sum / 100000);
}

/* ---------------------------------------------------------------- PSD and bins */

static void test_paper_values(void)
{
    wr_roughness_config c;
    wr_error e;
    wr_roughness *r;
    double S, w = 12.3456;
    wr_roughness_config_init(&c);
    wrt_check(c.kr == 6.04e-8 && c.omega0 == 3.1e-8 && c.n == 3.82 && c.omega_min == 1.777 &&
                  c.omega_max == 352.988 && c.d_omega == 0.001 && c.seed == 1,
              "roughness: config_init holds Table 1");
    r = wr_roughness_create(&c, &e);
    wrt_check(r != NULL, "roughness: paper realisation created (%s)", r ? "ok" : e.message);
    if (!r)
        return;
    wrt_check(wr_roughness_count(r) == 351211, "roughness: paper has %zu components (351 211)",
              wr_roughness_count(r));
    wrt_rel(wr_roughness_period(r), 2 * 3.14159265358979323846 / 0.001, 1e-15,
            "roughness: period L = 2 pi / d_omega");
    wr_roughness_psd(r, 1, &w, &S, &e);
    wrt_rel(S, psd_formula(&c, w), 1e-14, "roughness: S(12.3456) = (K_r W + W0) / W^n");
    wrt_rel(wr_roughness_rms(r), sqrt(quad(&c, c.omega_min, c.omega_max, 64)), 1e-13,
            "roughness: theoretical RMS = sqrt(integral of S) by quadrature");
    wr_roughness_destroy(r);
}

static void check_bins(const wr_roughness_config *c, const char *label)
{
    wr_error e;
    wr_roughness *r = wr_roughness_create(c, &e);
    size_t n, picks[6], i, j;
    double worst = 0, sum = 0, *amp;
    if (!r) {
        wrt_check(0, "bins %s: create failed: %s", label, e.message);
        return;
    }
    n = wr_roughness_count(r);
    picks[0] = 0;
    picks[1] = 1;
    picks[2] = n / 3;
    picks[3] = (n * 7) / 11;
    picks[4] = n - 2;
    picks[5] = n - 1;
    for (i = 0; i < 6; i++) {
        double a = c->omega_min + (double)picks[i] * c->d_omega, amp1, q;
        wr_roughness_components(r, picks[i], 1, NULL, &amp1, NULL, &e);
        q = sqrt(2.0 * quad_bin(c, a, c->d_omega));
        worst = fmax(worst, fabs(amp1 - q) / q);
    }
    wrt_check(worst <= 1e-13, "bins %s: r_i = sqrt(2 int S) vs Gauss-Legendre, worst rel %.2g <= 1e-13",
              label, worst);
    /* sum r_i^2 / 2 = integral over the range = rms^2. */
    amp = malloc(n * sizeof *amp);
    wr_roughness_components(r, 0, n, NULL, amp, NULL, &e);
    for (j = 0; j < n; j++)
        sum += 0.5 * amp[j] * amp[j];
    free(amp);
    wrt_rel(sum, wr_roughness_rms(r) * wr_roughness_rms(r), 1e-12,
            "bins: sum r_i^2 / 2 = theoretical mean square");
    {
        double a = 2.345, b = 67.89, got;
        wr_roughness_psd_integral(r, a, b, &got, &e);
        wrt_rel(got, quad(c, a, b, 64), 1e-13, "bins: psd_integral(2.345, 67.89) vs quadrature");
        wr_roughness_psd_integral(r, b, a, &got, &e);
        wrt_rel(got, -quad(c, a, b, 64), 1e-13, "bins: psd_integral(b, a) = -integral(a, b)");
    }
    wr_roughness_destroy(r);
}

static void test_bins(void)
{
    wr_roughness_config c;
    wr_roughness_config_init(&c);
    check_bins(&c, "paper (n = 3.82)");
    /* The logarithmic branches: n = 2 (K_r term) and n = 1 (Omega_0 term). */
    reduced_config(&c);
    c.n = 2.0;
    check_bins(&c, "n = 2");
    c.n = 1.0;
    check_bins(&c, "n = 1");
    c.n = 2.718;
    c.kr = 0;
    check_bins(&c, "n = 2.718, K_r = 0");
}

/* ---------------------------------------------------------------- synthesis */

static void test_fft_vs_direct(void)
{
    wr_roughness_config c;
    wr_roughness_sampler_config pc;
    wr_error e;
    wr_roughness *r;
    wr_roughness_sampler *p, *pb;
    size_t n = 1500, k;
    double *o1, *o2, *x, *d, x0 = 0.0371, rms, worst1 = 0, worst2 = 0, worst3 = 0;
    reduced_config(&c);
    r = wr_roughness_create(&c, &e);
    wr_roughness_sampler_config_init(&pc);
    p = wr_roughness_sampler_create(r, &pc, &e);
    pc.block = 97; /* forces 16 blocks */
    pb = wr_roughness_sampler_create(r, &pc, &e);
    wrt_check(r && p && pb, "synthesis: created (auto block %zu, FFT %zu; block 97, FFT %zu)",
              p ? wr_roughness_sampler_block(p) : 0, p ? wr_roughness_sampler_fft_size(p) : 0,
              pb ? wr_roughness_sampler_fft_size(pb) : 0);
    if (!r || !p || !pb)
        return;
    rms = wr_roughness_rms(r);
    o1 = malloc(n * sizeof *o1);
    o2 = malloc(n * sizeof *o2);
    x = malloc(n * sizeof *x);
    d = malloc(n * sizeof *d);
    wrt_check(wr_roughness_sampler_sample(p, x0, n, o1) == WR_OK && wr_roughness_sampler_sample(pb, x0, n, o2) == WR_OK,
              "synthesis: 1500 samples at 2 mm from x0 = 0.0371 m");
    for (k = 0; k < n; k++)
        x[k] = x0 + (double)k * pc.step;
    wr_roughness_eval(r, n, x, d, &e);
    for (k = 0; k < n; k++) {
        double ref = direct(r, x[k]);
        worst1 = fmax(worst1, fabs(o1[k] - ref) / rms);
        worst2 = fmax(worst2, fabs(o2[k] - ref) / rms);
        worst3 = fmax(worst3, fabs(d[k] - ref) / rms);
    }
    wrt_check(worst1 <= 1e-12, "synthesis: FFT (one block) = direct sum, max err %.2g RMS <= 1e-12",
              worst1);
    wrt_check(worst2 <= 1e-12, "synthesis: FFT (16 blocks) = direct sum, max err %.2g RMS <= 1e-12",
              worst2);
    wrt_check(worst3 <= 1e-12, "synthesis: wr_roughness_eval = plain direct sum, max err %.2g RMS",
              worst3);
    wr_roughness_sampler_destroy(pb);
    wr_roughness_sampler_destroy(p);

    /* Far end of the period (L = 62.8 m), dyadic step so positions are exact. */
    pc.step = 1.0 / 512;
    pc.block = 0;
    p = wr_roughness_sampler_create(r, &pc, &e);
    x0 = floor((wr_roughness_period(r) - (double)n * pc.step) / pc.step) * pc.step;
    wr_roughness_sampler_sample(p, x0, n, o1);
    for (k = 0; k < n; k++)
        x[k] = x0 + (double)k * pc.step; /* exact */
    wr_roughness_eval(r, n, x, d, &e);
    worst1 = 0;
    for (k = 0; k < n; k++)
        worst1 = fmax(worst1, fabs(o1[k] - d[k]) / rms);
    wrt_check(worst1 <= 1e-12,
              "synthesis: last 1500 samples before L: FFT = direct (double-double), %.2g RMS", worst1);
    wrt_check(wr_roughness_sampler_max_samples(p) == (size_t)ceil(wr_roughness_period(r) * 512),
              "synthesis: max samples = ceil(L / step) = %zu", wr_roughness_sampler_max_samples(p));
    wr_roughness_sampler_destroy(p);
    free(o1);
    free(o2);
    free(x);
    free(d);
    wr_roughness_destroy(r);
}

static void test_paper_synthesis(void)
{
    /* Paper size, 351 211 components: FFT vs wr_roughness_eval at 12 points
     * near the start (0.1 s) and vs the plain sum at 3 of them. */
    wr_roughness_config c;
    wr_roughness_sampler_config pc;
    wr_error e;
    wr_roughness *r;
    wr_roughness_sampler *p;
    size_t n = 1000, k, idx[12];
    double out[1000], x[12], d[12], worst = 0, worst_plain = 0, rms;
    wr_roughness_config_init(&c);
    r = wr_roughness_create(&c, &e);
    wr_roughness_sampler_config_init(&pc);
    pc.block = n;
    p = wr_roughness_sampler_create(r, &pc, &e);
    if (!r || !p) {
        wrt_check(0, "paper synthesis: create failed: %s", e.message);
        return;
    }
    rms = wr_roughness_rms(r);
    wrt_check(wr_roughness_sampler_sample(p, 0.0, n, out) == WR_OK, "paper synthesis: 1000 samples at 2 mm");
    for (k = 0; k < 12; k++) {
        idx[k] = (k * 83) % n;
        x[k] = (double)idx[k] * pc.step;
    }
    wr_roughness_eval(r, 12, x, d, &e);
    for (k = 0; k < 12; k++)
        worst = fmax(worst, fabs(out[idx[k]] - d[k]) / rms);
    for (k = 0; k < 3; k++)
        worst_plain = fmax(worst_plain, fabs(out[idx[k]] - direct(r, x[k])) / rms);
    wrt_check(worst <= 1e-12, "paper synthesis: FFT = direct (double-double) to %.2g RMS", worst);
    wrt_check(worst_plain <= 1e-12, "paper synthesis: FFT = plain direct sum to %.2g RMS",
              worst_plain);
    wrt_check(wr_roughness_sampler_max_samples(p) == 3141593,
              "paper synthesis: at most %zu samples of 2 mm (ceil(6283.185 / 0.002) = 3141593)",
              wr_roughness_sampler_max_samples(p));
    wr_roughness_sampler_destroy(p);
    wr_roughness_destroy(r);
}

static void test_full_period_stats(void)
{
    /* d_omega = 2 pi / (N dx), omega_min / d_omega = 16, all wavenumbers
     * below pi / dx: the N samples of one period are orthogonal, so the
     * sample mean square equals sum r_i^2 / 2 exactly. */
    wr_roughness_config c;
    wr_roughness_sampler_config pc;
    wr_error e;
    wr_roughness *r;
    wr_roughness_sampler *p;
    size_t N = 4096, k;
    double *o, mean, rms, m2 = 0, m1 = 0;
    wr_roughness_config_init(&c);
    c.d_omega = 2 * 3.14159265358979323846 / (N * 0.01);
    c.omega_min = 16 * c.d_omega;
    c.omega_max = c.omega_min + 2000 * c.d_omega;
    c.seed = 77;
    r = wr_roughness_create(&c, &e);
    wr_roughness_sampler_config_init(&pc);
    pc.step = 0.01;
    p = wr_roughness_sampler_create(r, &pc, &e);
    if (!r || !p) {
        wrt_check(0, "full period: create failed: %s", e.message);
        return;
    }
    o = malloc(N * sizeof *o);
    wr_roughness_sampler_sample(p, 0.0, N, o);
    wr_roughness_sample_stats(N, o, &mean, &rms, &e);
    wrt_rel(rms, wr_roughness_rms(r), 1e-10, "full period: sample RMS = theoretical RMS");
    for (k = 0; k < N; k++) {
        m1 += o[k];
        m2 += o[k] * o[k];
    }
    wrt_rel(mean, m1 / N, 1e-10, "sample_stats: mean = sum / n");
    wrt_rel(rms, sqrt(m2 / N), 1e-14, "sample_stats: rms = sqrt(sum x^2 / n)");
    free(o);
    wr_roughness_sampler_destroy(p);
    wr_roughness_destroy(r);
}

static void test_reproducible(void)
{
    wr_roughness_config c;
    wr_roughness_sampler_config pc;
    wr_error e;
    wr_roughness *r1, *r2, *r3;
    wr_roughness_sampler *p1, *p2, *p3;
    size_t n, m = 3000;
    double *ph1, *ph2, *o1, *o2, *o3, phi0;
    wr_rng g;
    reduced_config(&c);
    r1 = wr_roughness_create(&c, &e);
    r2 = wr_roughness_create(&c, &e);
    c.seed += 1;
    r3 = wr_roughness_create(&c, &e);
    n = wr_roughness_count(r1);
    ph1 = malloc(n * sizeof *ph1);
    ph2 = malloc(n * sizeof *ph2);
    wr_roughness_components(r1, 0, n, NULL, NULL, ph1, &e);
    wr_roughness_components(r2, 0, n, NULL, NULL, ph2, &e);
    wrt_check(memcmp(ph1, ph2, n * sizeof *ph1) == 0, "seed: same seed, bit-identical phases");
    wr_rng_seed(&g, 20250918);
    phi0 = wr_rng_uniform(&g) * 6.283185307179586;
    wrt_check(ph1[0] == phi0 && ph1[0] >= 0 && ph1[0] < 6.283185307179586,
              "seed: phi_1 = 2 pi * first uniform of the seed");
    wr_roughness_components(r3, 0, n, NULL, NULL, ph2, &e);
    wrt_check(memcmp(ph1, ph2, n * sizeof *ph1) != 0, "seed: another seed, other phases");
    wr_roughness_sampler_config_init(&pc);
    p1 = wr_roughness_sampler_create(r1, &pc, &e);
    p2 = wr_roughness_sampler_create(r2, &pc, &e);
    p3 = wr_roughness_sampler_create(r3, &pc, &e);
    o1 = malloc(m * sizeof *o1);
    o2 = malloc(m * sizeof *o2);
    o3 = malloc(m * sizeof *o3);
    wr_roughness_sampler_sample(p1, 1.5, m, o1);
    wr_roughness_sampler_sample(p2, 1.5, m, o2);
    wr_roughness_sampler_sample(p3, 1.5, m, o3);
    wrt_check(memcmp(o1, o2, m * sizeof *o1) == 0, "seed: same seed, bit-identical profiles");
    wr_roughness_sampler_sample(p1, 1.5, m, o2);
    wrt_check(memcmp(o1, o2, m * sizeof *o1) == 0, "seed: repeated call, bit-identical profile");
    wrt_check(memcmp(o1, o3, m * sizeof *o1) != 0, "seed: another seed, another profile");
    wr_roughness_sampler_destroy(p1);
    wr_roughness_sampler_destroy(p2);
    wr_roughness_sampler_destroy(p3);
    wr_roughness_destroy(r1);
    wr_roughness_destroy(r2);
    wr_roughness_destroy(r3);
    free(ph1);
    free(ph2);
    free(o1);
    free(o2);
    free(o3);
}

/* ---------------------------------------------------------------- bands */

static void test_levels(void)
{
    wr_roughness_config c;
    wr_error e;
    wr_roughness *r;
    int k0, k1, k[22], i, ok;
    double lev[23], cen[23], lam[22], iso[22];
    static const double want_lam[22] = {0.4,   0.315,  0.25,  0.2,    0.16,  0.125,  0.1,   0.08,
                                        0.063, 0.05,   0.04,  0.0315, 0.025, 0.02,   0.016, 0.0125,
                                        0.01,  0.008,  0.0063, 0.005, 0.004, 0.00315};
    static const double want_db[22] = {17.1, 15.0, 13.0, 11.0, 9.0,  7.0,  4.9,  2.9,
                                       0.9,  -1.1, -3.2, -5.0, -5.6, -6.2, -6.8, -7.4,
                                       -8.0, -8.6, -9.2, -9.8, -10.4, -11.0};
    wr_roughness_config_init(&c);
    r = wr_roughness_create(&c, &e);
    i = wr_roughness_band_range(r, &k0, &k1);
    wrt_check(i == WR_OK && k0 == -17 && k1 == 5,
              "levels: paper bands with centres in range are k = %d..%d (0.02 m .. 3.15 m)", k0, k1);
    wrt_check(wr_roughness_band_levels(r, k0, k1, cen, lev, &e) == WR_OK, "levels: computed");
    {
        /* Band k = -10 (0.1 m): full band, integral by quadrature. */
        double lo = pow(10, -10.5 / 10), hi = pow(10, -9.5 / 10);
        double ms = quad(&c, 2 * 3.14159265358979323846 / hi, 2 * 3.14159265358979323846 / lo, 8);
        wrt_check(fabs(lev[-10 - k0] - 10 * log10(ms / 1e-12)) < 1e-12,
                  "levels: 0.1 m band %.4f dB re 1 um = 10 log10(int S / 1 um^2)", lev[-10 - k0]);
        wrt_rel(cen[-10 - k0], 0.1, 1e-15, "levels: centre of band -10 is 0.1 m");
        /* Band k = 5 (3.16 m) reaches beyond omega_min: integral clipped. */
        ms = quad(&c, c.omega_min, 2 * 3.14159265358979323846 / pow(10, 4.5 / 10), 8);
        wrt_check(fabs(lev[5 - k0] - 10 * log10(ms / 1e-12)) < 1e-12,
                  "levels: 3.15 m band clipped at omega_min (%.4f dB)", lev[5 - k0]);
    }
    wrt_check(wr_iso3095_limit(22, k, lam, iso) == 22, "iso3095: 22 bands");
    ok = 1;
    for (i = 0; i < 22; i++)
        ok = ok && k[i] == -4 - i && lam[i] == want_lam[i] && iso[i] == want_db[i];
    wrt_check(ok, "iso3095: 0.4 m 17.1 dB ... 0.00315 m -11.0 dB, band numbers -4..-25");
    wrt_check(wr_iso3095_limit(0, NULL, NULL, NULL) == 22, "iso3095: cap 0 and NULL outputs");
    wr_roughness_destroy(r);
}

/* ---------------------------------------------------------------- errors */

/* One field of the default configuration changed: create refuses it with
 * status want and a message naming it. */
#define BAD_CFG(field, value, want, needle)                                                       \
    do {                                                                                          \
        wr_roughness_config c_;                                                                   \
        wr_roughness *r_;                                                                         \
        wr_error e_;                                                                              \
        wr_roughness_config_init(&c_);                                                            \
        c_.field = (value);                                                                       \
        r_ = wr_roughness_create(&c_, &e_);                                                       \
        wrt_check(r_ == NULL && wrt_refused(e_.status, (want), &e_, needle),                      \
                  "error: " #field " = " #value " refused: %s", e_.message);                     \
        wr_roughness_destroy(r_);                                                                 \
    } while (0)

static void refuses_bad_spectrum_parameters(void)
{
    BAD_CFG(kr, NAN, WR_EINVAL, "kr");
    BAD_CFG(kr, -1e-8, WR_EINVAL, "kr");
    BAD_CFG(omega0, INFINITY, WR_EINVAL, "omega0");
    BAD_CFG(omega0, -3e-8, WR_EINVAL, "omega0");
    BAD_CFG(n, NAN, WR_EINVAL, "n =");
}

static void refuses_bad_wavenumber_grid(void)
{
    BAD_CFG(omega_min, 0.0, WR_EINVAL, "omega_min");
    BAD_CFG(omega_min, -1.777, WR_EINVAL, "omega_min");
    BAD_CFG(omega_min, NAN, WR_EINVAL, "omega_min");
    BAD_CFG(omega_max, 1.0, WR_EINVAL, "omega_max");
    BAD_CFG(omega_max, INFINITY, WR_EINVAL, "omega_max");
    BAD_CFG(d_omega, 0.0, WR_EINVAL, "d_omega");
    BAD_CFG(d_omega, -0.001, WR_EINVAL, "d_omega");
    BAD_CFG(d_omega, NAN, WR_EINVAL, "d_omega");
    BAD_CFG(d_omega, 0.00077, WR_EINVAL, "whole number of bins");
    BAD_CFG(d_omega, 351.211 / 1e9, WR_ENOMEM, "components");
}
#undef BAD_CFG

/* Spectra that are zero, or whose values leave the double range on the grid. */
static void refuses_degenerate_spectra(void)
{
    wr_roughness_config c;
    wr_error e;

    wr_roughness_config_init(&c);
    c.kr = 0;
    c.omega0 = 0;
    wrt_check(wrt_refused(wr_roughness_config_check(&c, &e), WR_EINVAL, &e, "zero"),
              "error: kr = omega0 = 0 refused: %s", e.message);
    wr_roughness_config_init(&c);
    c.omega_min = 0.01;
    c.omega_max = 1.01;
    c.d_omega = 0.01;
    c.n = 400;
    wrt_check(wrt_refused(wr_roughness_config_check(&c, &e), WR_EINVAL, &e, "overflow"),
              "error: PSD overflow refused: %s", e.message);
    c.n = -400;
    c.omega_min = 1e-3;
    c.omega_max = 0.101;
    c.d_omega = 1e-3;
    wrt_check(wrt_refused(wr_roughness_config_check(&c, &e), WR_EINVAL, &e, "underflow"),
              "error: PSD underflow refused: %s", e.message);
    wrt_check(wr_roughness_config_check(NULL, &e) == WR_EINVAL, "error: NULL config refused");
    wr_roughness_destroy(NULL);
    wr_roughness_sampler_destroy(NULL);
}

static wr_roughness *reduced_roughness(void)
{
    wr_roughness_config c;
    wr_error e;
    wr_roughness *r;
    reduced_config(&c);
    r = wr_roughness_create(&c, &e);
    if (!r)
        wrt_check(0, "reduced roughness: %s", e.message);
    return r;
}

static void refuses_bad_spectrum_queries(void)
{
    wr_roughness *r = reduced_roughness();
    wr_error e;
    double bad[4] = {NAN, INFINITY, 0.0, -2.0}, v = 1.0, out[4];
    int i, ok = 1;

    for (i = 0; i < 4; i++)
        ok = ok && wrt_refused(wr_roughness_psd(r, 1, &bad[i], out, &e), WR_EINVAL, &e, "omega[0]");
    wrt_check(ok, "error: psd of NaN, inf, 0, -2 refused");
    wrt_check(wrt_refused(wr_roughness_psd(r, 0, &v, out, &e), WR_EINVAL, &e, "n = 0"),
              "error: psd of an empty array refused");
    ok = wrt_refused(wr_roughness_psd_integral(r, 0.0, 1.0, out, &e), WR_EINVAL, &e, "limits") &&
         wrt_refused(wr_roughness_psd_integral(r, 1.0, NAN, out, &e), WR_EINVAL, &e, "limits") &&
         wrt_refused(wr_roughness_psd_integral(r, 1.0, INFINITY, out, &e), WR_EINVAL, &e, "limits");
    wrt_check(ok, "error: psd_integral with 0, NaN, inf limits refused");
    wrt_check(wrt_refused(wr_roughness_components(r, 3511, 2, out, NULL, NULL, &e), WR_EINVAL, &e,
                          "3512"),
              "error: components beyond the count refused: %s", e.message);
    wrt_check(wrt_refused(wr_roughness_components(r, 0, 0, out, NULL, NULL, &e), WR_EINVAL, &e,
                          "count = 0"),
              "error: zero components refused");
    wr_roughness_destroy(r);
}

static void refuses_positions_outside_the_period(void)
{
    wr_roughness *r = reduced_roughness();
    wr_error e;
    double xs[2], out[4];

    xs[0] = -1e-9;
    wrt_check(wrt_refused(wr_roughness_eval(r, 1, xs, out, &e), WR_EINVAL, &e, "period"),
              "error: eval at x < 0 refused: %s", e.message);
    xs[0] = wr_roughness_period(r);
    wrt_check(wrt_refused(wr_roughness_eval(r, 1, xs, out, &e), WR_EINVAL, &e, "period"),
              "error: eval at x = L refused");
    xs[0] = 1.0;
    xs[1] = NAN;
    wrt_check(wrt_refused(wr_roughness_eval(r, 2, xs, out, &e), WR_EINVAL, &e, "nan"),
              "error: eval at NaN refused: %s", e.message);
    wrt_check(wrt_refused(wr_roughness_eval(r, 0, xs, out, &e), WR_EINVAL, &e, "n = 0"),
              "error: eval of an empty array refused");
    wr_roughness_destroy(r);
}

static void refuses_bad_bands_and_series(void)
{
    wr_roughness *r = reduced_roughness();
    wr_error e;
    double s[3] = {1.0, INFINITY, 2.0}, v, out[4];
    int k0;

    wrt_check(wrt_refused(wr_roughness_band_levels(r, 3, 2, NULL, out, &e), WR_EINVAL, &e,
                          "k_first"),
              "error: band levels with k_first > k_last refused");
    wrt_check(wrt_refused(wr_roughness_band_levels(r, -30, -30, NULL, out, &e), WR_EINVAL, &e,
                          "outside"),
              "error: band levels of a band outside the spectrum refused: %s", e.message);
    wrt_check(wr_roughness_band_range(r, &k0, NULL) == WR_EINVAL, "error: band_range NULL refused");
    wrt_check(wrt_refused(wr_roughness_sample_stats(3, s, &v, &v, &e), WR_EINVAL, &e, "x[1]"),
              "error: sample stats of inf refused: %s", e.message);
    s[1] = NAN;
    wrt_check(wrt_refused(wr_roughness_sample_stats(3, s, &v, &v, &e), WR_EINVAL, &e, "x[1]"),
              "error: sample stats of NaN refused");
    wrt_check(wrt_refused(wr_roughness_sample_stats(0, s, &v, &v, &e), WR_EINVAL, &e, "n = 0"),
              "error: sample stats of an empty series refused");
    wr_roughness_destroy(r);
}

static void refuses_bad_profile_config(void)
{
    wr_roughness *r = reduced_roughness();
    wr_roughness_sampler_config pc;
    wr_roughness_sampler *p;
    wr_error e;

    wr_roughness_sampler_config_init(&pc);
#define BAD_PROFILE(field, value, needle)                                                         \
    do {                                                                                          \
        wr_roughness_sampler_config q = pc;                                                                 \
        q.field = (value);                                                                        \
        p = wr_roughness_sampler_create(r, &q, &e);                                                         \
        wrt_check(p == NULL && wrt_refused(e.status, WR_EINVAL, &e, needle),                      \
                  "error: profile " #field " = " #value " refused: %s", e.message);              \
        wr_roughness_sampler_destroy(p);                                                                    \
    } while (0)
    BAD_PROFILE(step, 0.0, "step");
    BAD_PROFILE(step, -0.002, "step");
    BAD_PROFILE(step, NAN, "step");
    BAD_PROFILE(step, INFINITY, "step");
    BAD_PROFILE(step, 1e-15, "too many");
    BAD_PROFILE(block, ((size_t)1 << 26) + 1, "block");
#undef BAD_PROFILE
    wr_roughness_destroy(r);
}

/* Sampling requests: refused with a message, nothing beyond max_samples,
 * exactly max_samples accepted. */
static void refuses_bad_profile_samples(void)
{
    wr_roughness *r = reduced_roughness();
    wr_roughness_sampler_config pc;
    wr_roughness_sampler *p;
    wr_error e;
    double L = wr_roughness_period(r), out[4];
    size_t nmax;
    double *big;

    wr_roughness_sampler_config_init(&pc);
    p = wr_roughness_sampler_create(r, &pc, &e);
    nmax = wr_roughness_sampler_max_samples(p);
    big = malloc((nmax + 1) * sizeof *big);
    wrt_check(wr_roughness_sampler_sample(p, 0.0, 0, out) == WR_EINVAL &&
                  strstr(wr_roughness_sampler_errmsg(p), "n = 0"),
              "error: sample of zero samples refused: %s", wr_roughness_sampler_errmsg(p));
    wrt_check(wr_roughness_sampler_sample(p, -0.001, 2, out) == WR_EINVAL &&
                  strstr(wr_roughness_sampler_errmsg(p), "x0"),
              "error: sample from x0 < 0 refused: %s", wr_roughness_sampler_errmsg(p));
    wrt_check(wr_roughness_sampler_sample(p, NAN, 2, out) == WR_EINVAL, "error: sample from NaN refused");
    wrt_check(wr_roughness_sampler_sample(p, INFINITY, 2, out) == WR_EINVAL,
              "error: sample from inf refused");
    wrt_check(wr_roughness_sampler_sample(p, L - 0.001, 2, out) == WR_EINVAL &&
                  strstr(wr_roughness_sampler_errmsg(p), "period"),
              "error: sample beyond the period refused: %s", wr_roughness_sampler_errmsg(p));
    wrt_check(wr_roughness_sampler_sample(p, 0.0, nmax + 1, big) == WR_EINVAL,
              "error: max_samples + 1 = %zu samples refused", nmax + 1);
    wrt_check(wr_roughness_sampler_sample(p, 0.0, nmax, big) == WR_OK && wr_roughness_sampler_errmsg(p)[0] == 0,
              "profile: exactly max_samples = %zu samples accepted", nmax);
    wrt_check(wr_roughness_sampler_sample(p, 0.0, 2, NULL) == WR_EINVAL, "error: NULL output refused");
    free(big);
    wr_roughness_sampler_destroy(p);
    wr_roughness_destroy(r);
}

void wrt_suite_roughness(void)
{
    test_rng();
    test_paper_values();
    test_bins();
    test_fft_vs_direct();
    test_paper_synthesis();
    test_full_period_stats();
    test_reproducible();
    test_levels();
    refuses_bad_spectrum_parameters();
    refuses_bad_wavenumber_grid();
    refuses_degenerate_spectra();
    refuses_bad_spectrum_queries();
    refuses_positions_outside_the_period();
    refuses_bad_bands_and_series();
    refuses_bad_profile_config();
    refuses_bad_profile_samples();
}
