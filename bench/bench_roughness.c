/* bench_roughness.c — exact FFT synthesis of the publication's roughness
 * (351 211 components) against the direct sum.  Prints times, samples/s and
 * speed-ups; never fails on time (exit status 1 only if the FFT result
 * disagrees with the direct sum by more than 1e-12 of the RMS).
 *
 * The direct sum is timed on a few points and scaled per sample; both the
 * plain double sum (what one would write first) and the library's
 * double-double reference wr_roughness_eval are shown. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "wr.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Best of `reps` runs of sample(x0 = 0, n). */
static double time_sample(wr_roughness_sampler *p, size_t n, double *out, int reps)
{
    double best = 1e300;
    int i;
    for (i = 0; i < reps; i++) {
        double t0 = now();
        if (wr_roughness_sampler_sample(p, 0.0, n, out) != WR_OK) {
            printf("sample failed: %s\n", wr_roughness_sampler_errmsg(p));
            exit(1);
        }
        best = fmin(best, now() - t0);
    }
    return best;
}

int main(void)
{
    wr_roughness_config c;
    wr_roughness_sampler_config pc;
    wr_error e;
    wr_roughness *r;
    wr_roughness_sampler *p_auto, *p_100;
    size_t nb, n100 = 50001, nfull, j, k, M = 16;
    double t0, t_create, t_plan_auto, t_plan_100, t_100_auto, t_100_fit, t_full, t_dd, t_plain;
    double *out, *w, *a, *ph, x[16], d[16], plain[16], worst = 0, rms;

    wr_roughness_config_init(&c);
    t0 = now();
    r = wr_roughness_create(&c, &e);
    t_create = now() - t0;
    if (!r) {
        printf("create failed: %s\n", e.message);
        return 1;
    }
    nb = wr_roughness_count(r);
    rms = wr_roughness_rms(r);
    wr_roughness_sampler_config_init(&pc);
    t0 = now();
    p_auto = wr_roughness_sampler_create(r, &pc, &e);
    t_plan_auto = now() - t0;
    pc.block = n100;
    t0 = now();
    p_100 = wr_roughness_sampler_create(r, &pc, &e);
    t_plan_100 = now() - t0;
    if (!p_auto || !p_100) {
        printf("profile create failed: %s\n", e.message);
        return 1;
    }
    nfull = wr_roughness_sampler_max_samples(p_auto);
    out = malloc(nfull * sizeof *out);
    t_100_auto = time_sample(p_auto, n100, out, 3);
    t_100_fit = time_sample(p_100, n100, out, 3);
    t_full = time_sample(p_auto, nfull, out, 1);

    /* Direct sums at M points spread over the period (x = k step exactly
     * representable is not needed: both references take the same doubles). */
    for (k = 0; k < M; k++)
        x[k] = (double)((k * 196613) % nfull) * pc.step;
    t0 = now();
    wr_roughness_eval(r, M, x, d, &e);
    t_dd = (now() - t0) / (double)M;
    w = malloc(nb * sizeof *w);
    a = malloc(nb * sizeof *a);
    ph = malloc(nb * sizeof *ph);
    wr_roughness_components(r, 0, nb, w, a, ph, &e);
    t0 = now();
    for (k = 0; k < M; k++) {
        double s = 0;
        for (j = 0; j < nb; j++)
            s += a[j] * sin(w[j] * x[k] + ph[j]);
        plain[k] = s;
    }
    t_plain = (now() - t0) / (double)M;
    /* Accuracy near x = 0, where x = k step as a double is the exact
     * position to < 1e-18 m: FFT sample k vs the double-double sum. */
    {
        double xs[8], ds[8];
        for (k = 0; k < 8; k++)
            xs[k] = (double)(k * 37) * pc.step;
        wr_roughness_eval(r, 8, xs, ds, &e);
        for (k = 0; k < 8; k++)
            worst = fmax(worst, fabs(out[k * 37] - ds[k]) / rms);
    }

    printf("roughness: publication's PSD, %zu components, period %.3f m, RMS %.4g um\n", nb,
           wr_roughness_period(r), 1e6 * rms);
    printf("  %-40s %8.3f s\n", "create (amplitudes + phases)", t_create);
    printf("  %-40s %8.3f s  (block %zu, FFT size %zu)\n", "sampler create, auto block",
           t_plan_auto, wr_roughness_sampler_block(p_auto), wr_roughness_sampler_fft_size(p_auto));
    printf("  %-40s %8.3f s  (block %zu, FFT size %zu)\n", "sampler create, block fitted to 100 m",
           t_plan_100, wr_roughness_sampler_block(p_100), wr_roughness_sampler_fft_size(p_100));
    printf("FFT synthesis (best of 3):\n");
    printf("  %-40s %8.4f s  %10.3g samples/s\n", "100 m at 2 mm (50001), auto block", t_100_auto,
           (double)n100 / t_100_auto);
    printf("  %-40s %8.4f s  %10.3g samples/s\n", "100 m at 2 mm (50001), fitted block", t_100_fit,
           (double)n100 / t_100_fit);
    printf("  %-40s %8.4f s  %10.3g samples/s  (%zu samples)\n", "full period", t_full,
           (double)nfull / t_full, nfull);
    printf("direct sum (timed on %zu points):\n", M);
    printf("  %-40s %8.4f s  %10.3g samples/s  (per sample)\n", "plain double sum a sin(w x + p)",
           t_plain, 1.0 / t_plain);
    printf("  %-40s %8.4f s  %10.3g samples/s  (per sample)\n", "wr_roughness_eval (double-double)",
           t_dd, 1.0 / t_dd);
    printf("speed-up of FFT synthesis:\n");
    printf("  %-40s %10.3g x  (direct: %.0f s estimated)\n", "vs plain sum, 100 m (fitted block)",
           t_plain * (double)n100 / t_100_fit, t_plain * (double)n100);
    printf("  %-40s %10.3g x  (direct: %.2g h estimated)\n", "vs plain sum, full period",
           t_plain * (double)nfull / t_full, t_plain * (double)nfull / 3600);
    printf("  %-40s %10.3g x\n", "vs wr_roughness_eval, full period",
           t_dd * (double)nfull / t_full);
    {
        double wp = 0;
        for (k = 0; k < M; k++)
            wp = fmax(wp, fabs(plain[k] - d[k]) / rms);
        printf("accuracy: FFT vs double-double sum near x = 0: %.2g RMS; plain vs double-double "
               "sum over the period: %.2g RMS (the plain sum's phase rounding)\n", worst, wp);
    }
    free(out);
    free(w);
    free(a);
    free(ph);
    wr_roughness_sampler_destroy(p_auto);
    wr_roughness_sampler_destroy(p_100);
    wr_roughness_destroy(r);
    return worst <= 1e-12 ? 0 : 1;
}
