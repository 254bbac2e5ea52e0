/* test_traindots.c — the several-wheel history sums' inner product
 * (stepper/train_dots.c: up to two table rows against up to four force
 * windows in one pass) against sums in long double, for every count of
 * rows and windows, double and single-precision rows, and lengths that
 * leave every tail of its unrolled loops.
 *
 * Any summation order of m products is within gamma_m sum |a b| of the
 * exact sum (gamma_m = m u / (1 - m u), u = 2^-53; Higham, Accuracy and
 * Stability, 3.1); the check uses (m + 2) u sum |a b|, which also holds
 * with fused multiply-adds and is ~1e5 times smaller than one product
 * left out or counted twice. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* train_internal.h's row of a table and the entry under test (the tests
 * see only the public headers; the layout is two pointers) */
typedef struct test_row {
    const double *d;
    const float *f;
} test_row;
void wr__train_dots(const test_row *rows, int R, const double *const *win, int W, int m, double *out);
void wr__train_dots_once(const test_row *rows, int R, const double *const *win, int W, int m,
                         double *out);

enum { MAXM = 301 };

/* Deterministic values in (-1, 1) of varied magnitude. */
static double value(int k, int seed) { return sin(0.37 * k + 1.3 * seed) * exp(-0.002 * k * seed); }

/* One case: R rows (single precision where bit r of singles is set), W
 * windows, length m; the worst error in units of the bound. */
static double one_case(int R, int singles, int W, int m)
{
    static double rd[2][MAXM], wn[4][MAXM];
    static float rf[2][MAXM];
    test_row rows[2];
    const double *win[4];
    double out[8], again[8], worst = 0;
    int r, v, e;
    for (r = 0; r < 2; r++)
        for (e = 0; e < MAXM; e++) {
            rd[r][e] = 3e-11 * value(e, r + 1);
            rf[r][e] = (float)(2e-11 * value(e, r + 5));
        }
    for (v = 0; v < 4; v++) {
        for (e = 0; e < MAXM; e++)
            wn[v][e] = 7e4 * (1 + 0.1 * value(e, v + 9));
        win[v] = wn[v];
    }
    for (r = 0; r < 2; r++) {
        rows[r].d = singles >> r & 1 ? NULL : rd[r];
        rows[r].f = singles >> r & 1 ? rf[r] : NULL;
    }
    for (e = 0; e < 8; e++)
        out[e] = again[e] = 1e-6 * (e + 1); /* the products are added to what is there */
    wr__train_dots(rows, R, win, W, m, out);
    wr__train_dots_once(rows, R, win, W, m, again); /* prefetches differently, sums the same */
    for (r = 0; r < R; r++)
        for (v = 0; v < W; v++) {
            long double exact = 1e-6L * (r * 4 + v + 1), mag = 0;
            for (e = 0; e < m; e++) {
                long double a = rows[r].f ? (long double)rows[r].f[e] : (long double)rows[r].d[e];
                exact += a * wn[v][e];
                mag += fabsl(a * wn[v][e]);
            }
            mag = (m + 2) * (DBL_EPSILON / 2) * (mag + 1e-6L * (r * 4 + v + 1));
            worst = fmax(worst, (double)(fabsl(out[r * 4 + v] - exact) / mag));
            if (memcmp(&out[r * 4 + v], &again[r * 4 + v], sizeof(double)))
                worst = INFINITY; /* not deterministic, or the read-once pass sums otherwise */
        }
    for (r = R; r < 2; r++) /* untouched */
        for (v = 0; v < 4; v++)
            if (out[r * 4 + v] != 1e-6 * (r * 4 + v + 1))
                worst = INFINITY;
    return worst;
}

void wrt_suite_traindots(void)
{
    static const int ms[] = {0, 1, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 64, 299, MAXM};
    double worst = 0;
    int R, s, W, k, cases = 0;
    for (R = 1; R <= 2; R++)
        for (s = 0; s < (1 << R); s++)
            for (W = 1; W <= 4; W++)
                for (k = 0; k < (int)(sizeof ms / sizeof *ms); k++) {
                    worst = fmax(worst, one_case(R, s, W, ms[k]));
                    cases++;
                }
    wrt_check(worst <= 1, "%d cases (1-2 rows, double or single, 1-4 windows, 0-%d entries): "
              "every sum within %.2f of the rounding bound (m + 2) u sum |a b|, deterministic",
              cases, MAXM, worst);
}
