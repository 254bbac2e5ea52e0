/* test_traindots.c — the several-wheel history sums' inner product
 * (stepper/train_dots.c: up to two table rows against up to four force
 * windows in one pass) against sums in long double, for every count of
 * rows and windows, double, single-precision and scaled 16-bit rows, and
 * lengths that leave every tail of its unrolled loops; the path the
 * processor takes (AVX2/FMA here) and the plain C one, each against the
 * exact sum of the entries as stored.
 *
 * Any summation order of m products is within gamma_m sum |a b| of the
 * exact sum (gamma_m = m u / (1 - m u), u = 2^-53; Higham, Accuracy and
 * Stability, 3.1); the check uses (m + 2) u sum |a b|, which also holds
 * with fused multiply-adds and is ~1e5 times smaller than one product
 * left out or counted twice. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* train_internal.h's row of a table and the entry under test (the tests
 * see only the public headers; the layout is three pointers and a scale) */
typedef struct test_row {
    const double *d;
    const float *f;
    const int16_t *h;
    double scale;
} test_row;
void wr__train_dots(const test_row *rows, int R, const double *const *win, int W, int m, double *out);
void wr__train_dots_once(const test_row *rows, int R, const double *const *win, int W, int m,
                         double *out);
void wr__train_dots_plain(const test_row *rows, int R, const double *const *win, int W, int m,
                          double *out);

enum { MAXM = 301 };

/* Deterministic values in (-1, 1) of varied magnitude. */
static double value(int k, int seed) { return sin(0.37 * k + 1.3 * seed) * exp(-0.002 * k * seed); }

/* Row r's entry e as stored, exactly. */
static long double stored(const test_row *row, int e)
{
    return row->h ? (long double)row->h[e] * row->scale
                  : row->f ? (long double)row->f[e] : (long double)row->d[e];
}

/* One case: R rows of the kinds kind % 3 and kind / 3 (0 double, 1 single,
 * 2 scaled 16-bit), W windows, length m; plain = 1: the plain C path; the
 * worst error in units of the bound.  A 16-bit row's sum is scaled once at
 * the end: one rounding more, within the bound's + 2. */
static double one_case(int R, int kind, int W, int m, int plain)
{
    static double rd[2][MAXM], wn[4][MAXM];
    static float rf[2][MAXM];
    static int16_t rh[2][MAXM];
    test_row rows[2];
    const double *win[4];
    double out[8], again[8], worst = 0;
    int r, v, e;
    for (r = 0; r < 2; r++)
        for (e = 0; e < MAXM; e++) {
            rd[r][e] = 3e-11 * value(e, r + 1);
            rf[r][e] = (float)(2e-11 * value(e, r + 5));
            rh[r][e] = (int16_t)lround(32767 * value(e, r + 3));
        }
    for (v = 0; v < 4; v++) {
        for (e = 0; e < MAXM; e++)
            wn[v][e] = 7e4 * (1 + 0.1 * value(e, v + 9));
        win[v] = wn[v];
    }
    for (r = 0; r < 2; r++) {
        int k = r ? kind / 3 : kind % 3;
        rows[r].d = k == 0 ? rd[r] : NULL;
        rows[r].f = k == 1 ? rf[r] : NULL;
        rows[r].h = k == 2 ? rh[r] : NULL;
        rows[r].scale = k == 2 ? 3e-11 / 32767 : 1.0;
    }
    for (e = 0; e < 8; e++)
        out[e] = again[e] = 1e-6 * (e + 1); /* the products are added to what is there */
    if (plain) {
        wr__train_dots_plain(rows, R, win, W, m, out);
        wr__train_dots_plain(rows, R, win, W, m, again);
    } else {
        wr__train_dots(rows, R, win, W, m, out);
        wr__train_dots_once(rows, R, win, W, m, again); /* prefetches differently, sums the same */
    }
    for (r = 0; r < R; r++)
        for (v = 0; v < W; v++) {
            long double exact = 1e-6L * (r * 4 + v + 1), mag = 0;
            for (e = 0; e < m; e++) {
                long double a = stored(&rows[r], e);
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
    int R, s, W, k, plain;
    for (plain = 0; plain <= 1; plain++) {
        double worst = 0;
        int cases = 0;
        for (R = 1; R <= 2; R++)
            for (s = 0; s < (R == 1 ? 3 : 9); s++)
                for (W = 1; W <= 4; W++)
                    for (k = 0; k < (int)(sizeof ms / sizeof *ms); k++) {
                        worst = fmax(worst, one_case(R, s, W, ms[k], plain));
                        cases++;
                    }
        wrt_check(worst <= 1, "%s path, %d cases (1-2 rows, double, single or 16-bit, 1-4 "
                  "windows, 0-%d entries): every sum within %.2f of the rounding bound "
                  "(m + 2) u sum |a b|, deterministic", plain ? "plain C" : "dispatched", cases,
                  MAXM, worst);
    }
}
