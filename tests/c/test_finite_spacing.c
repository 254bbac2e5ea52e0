/* test_finite_spacing.c — random sleeper spacing from a seed
 * (wr_finite_random_spacing): deterministic, the gaps' statistics, the
 * truncation, the regular limit and the refusals. */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static void statistics(void)
{
    size_t n = 0, n2 = 0, k, cap = 20000;
    double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y), m = 0, v = 0, dmin = 1;
    wr_error e;
    int st = wr_finite_random_spacing(0.0, 6000.0, 0.6, 0.05, 42, cap, x, &n, &e);
    wr_finite_random_spacing(0.0, 6000.0, 0.6, 0.05, 42, cap, y, &n2, NULL);
    wrt_check(st == WR_OK && n > 9000, "10^4 sleepers placed (%zu: %s)", n, e.message);
    wrt_check(n == n2 && memcmp(x, y, n * sizeof *x) == 0, "the same seed, the same positions");
    for (k = 1; k < n; k++) {
        double d = x[k] - x[k - 1];
        m += d / (double)(n - 1);
        dmin = fmin(dmin, d);
    }
    for (k = 1; k < n; k++)
        v += (x[k] - x[k - 1] - m) * (x[k] - x[k - 1] - m) / (double)(n - 2);
    printf("# random spacing: %zu gaps, mean %.5f m, std %.5f m, shortest %.4f m\n", n - 1, m,
           sqrt(v), dmin);
    /* mean: 4 standard errors (0.05/100); std of a normal truncated at 3
     * sigma is 0.9865 sigma, its sampling error ~0.7 % */
    wrt_check(fabs(m - 0.6) < 4 * 0.05 / sqrt((double)n), "mean gap 0.6 m (%.5f)", m);
    wrt_check(fabs(sqrt(v) / (0.9865 * 0.05) - 1) < 0.03, "std 0.9865 x 0.05 m (%.5f)",
              sqrt(v));
    wrt_check(dmin >= 0.6 - 3 * 0.05 && x[n - 1] <= 6000.0 - 0.45,
              "no gap below mean - 3 std, the last one clear of x_end");
    wr_finite_random_spacing(0.0, 6000.0, 0.6, 0.05, 43, cap, y, &n2, NULL);
    wrt_check(n2 != n || memcmp(x, y, n * sizeof *x) != 0, "another seed, other positions");
    free(x);
    free(y);
}

static void regular_and_refusals(void)
{
    double x[16];
    size_t n, k;
    double err = 0;
    wr_error e;
    int st;
    wr_finite_random_spacing(1.0, 5.8, 0.6, 0.0, 7, 16, x, &n, &e);
    for (k = 0; k < n; k++)
        err = fmax(err, fabs(x[k] - (1.0 + 0.6 * (double)k)));
    wrt_check(n == 8 && err < 1e-12, "std 0: regular sleepers 1.0 .. 5.2 m (%zu, %.3g)", n, err);
    wrt_check(wr_finite_random_spacing(0.0, 6.0, 0.6, 0.2, 7, 16, x, &n, &e) == WR_EINVAL &&
                  strstr(e.message, "std = 0.2") != NULL,
              "std >= spacing / 3 is refused (%s)", e.message);
    wrt_check(wr_finite_random_spacing(2.0, 1.0, 0.6, 0.0, 7, 16, x, &n, &e) == WR_EINVAL,
              "x_end <= x_start is refused (%s)", e.message);
    st = wr_finite_random_spacing(0.0, 60.3, 0.6, 0.0, 7, 16, x, &n, &e);
    wrt_check(st == WR_EINVAL && n == 100,
              "a cap too small is refused with the count (%zu: %s)", n, e.message);
}

void wrt_suite_finite_spacing(void)
{
    statistics();
    regular_and_refusals();
}
