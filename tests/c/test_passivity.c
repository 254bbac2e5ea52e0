/* test_passivity.c — the passivity margin of receptance matrices and of a
 * kernel set's tables, and the stepper's flags (wr_train.h, "Passivity").
 *
 * Independent references:
 *   - matrices whose Hermitian part (A - A^H)/2i is known in closed form
 *     (a 2 x 2 with the eigenvalues -1 +- |c|, a 4 x 4 rotated diagonal);
 *   - the scan against a direct z-transform of the phase-averaged tables
 *     at the frequency it reports and the 2 x 2 eigenvalue formula;
 *   - the physics it is for: the hysteretic soft-pad track's truncated
 *     tables (two wheels 0.6 m apart at 40 m/s) lose contact on a smooth
 *     rail within 200 steps, the legacy causal tables of the same pair do
 *     not, and a dip that makes a wheel jump is excitation, not a flag.
 *   - the verdict of the same tables with their cross rows rounded as a
 *     stepper stores them (single precision, 16-bit): unchanged.
 */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

#define TOL_EIG 1e-13 /* Jacobi converges to ~1e-15 of the norm */

static void matrices(void)
{
    double A1[2] = {1e-9, -2e-10}, m[2];
    /* [[x - i, i c], [i c, x - i]]: H = [[-1, c], [c, -1]] */
    double A2[2][8] = {{3, -1, 0, 0.5, 0, 0.5, 3, -1}, {3, -1, 0, 2, 0, 2, 3, -1}};
    /* a real antisymmetric part d (the loads' motion): H = [[-1, -i d], [i d, -1]] */
    double A3[8] = {0, -1, 0.3, 0, -0.3, 0, 0, -1};
    double S[16] = {0}, R[16], A4[32], lam[4] = {-3, -1, 0.5, -2};
    int i, j, k, st;
    wr_error err;
    st = wr_passivity_margin(1, 1, A1, m, &err);
    wrt_check(st == WR_OK && m[0] == -2e-10, "one wheel: the margin is Im A (%g)", m[0]);
    st = wr_passivity_margin(2, 2, &A2[0][0], m, &err);
    wrt_check(st == WR_OK && fabs(m[0] + 0.5) < TOL_EIG && fabs(m[1] - 1.0) < TOL_EIG,
              "2 x 2: -1 + |c| (%.15g, %.15g)", m[0], m[1]);
    st = wr_passivity_margin(2, 1, A3, m, &err);
    wrt_check(st == WR_OK && fabs(m[0] + 0.7) < TOL_EIG, "2 x 2 non-reciprocal: -1 + |d| (%.15g)",
              m[0]);
    /* S = R diag(lam) R^T, R two Givens rotations; A = i S has H = S */
    for (i = 0; i < 16; i++)
        R[i] = (i % 5 == 0);
    {
        double c = cos(0.7), s = sin(0.7), c2 = cos(-1.1), s2 = sin(-1.1), T[16];
        memcpy(T, R, sizeof T);
        T[0] = c, T[2] = -s, T[8] = s, T[10] = c;      /* rotation in (0, 2) */
        for (i = 0; i < 16; i++)
            R[i] = T[i];
        memcpy(T, R, sizeof T);
        for (k = 0; k < 4; k++) { /* R <- R G(1, 3) */
            T[k * 4 + 1] = c2 * R[k * 4 + 1] + s2 * R[k * 4 + 3];
            T[k * 4 + 3] = -s2 * R[k * 4 + 1] + c2 * R[k * 4 + 3];
        }
        memcpy(R, T, sizeof T);
    }
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            for (k = 0; k < 4; k++)
                S[i * 4 + j] += R[i * 4 + k] * lam[k] * R[j * 4 + k];
    for (i = 0; i < 16; i++) {
        A4[2 * i] = 0;
        A4[2 * i + 1] = S[i];
    }
    st = wr_passivity_margin(4, 1, A4, m, &err);
    wrt_check(st == WR_OK && fabs(m[0] - 0.5) < 3 * TOL_EIG, "4 x 4 rotated: the largest of "
              "(-3, -1, 0.5, -2) (%.15g)", m[0]);
    /* errors */
    wrt_check(wrt_refused(wr_passivity_margin(0, 1, A1, m, &err), WR_EINVAL, &err, "wheels = 0"),
              "wheels = 0 refused: %s", err.message);
    wrt_check(wrt_refused(wr_passivity_margin(1, 1, NULL, m, &err), WR_EINVAL, &err, "A is NULL"),
              "A = NULL refused: %s", err.message);
    A1[1] = NAN;
    wrt_check(wrt_refused(wr_passivity_margin(1, 1, A1, m, &err), WR_EINVAL, &err, "A[0][0][0]"),
              "NaN refused: %s", err.message);
    wrt_check(wrt_refused(wr_kernel_set_passivity(NULL, NULL, &err), WR_EINVAL, &err, "NULL"),
              "NULL set refused: %s", err.message);
}

/* Two wheels `a` m apart on the soft-pad track, 40 m/s, 4 mm, 0.05 s. */
static wr_kernel_set *pair(const wr_track *t, double a, int causal)
{
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    double off[2] = {0.0, a};
    wr_kernel_config_init(&kc);
    kc.speed = 40.0;
    kc.step = 0.004;
    kc.memory = 0.05;
    kc.grid.f_max = 10000;
    wr_kernel_set_config_init(&sc);
    sc.causal = causal;
    return wr_kernel_set_create(t, &kc, 2, off, &sc, NULL);
}

/* The margin at f_hz by a direct sum over the lags and the 2 x 2 formula. */
static double direct_margin(const wr_kernel_set *s, double f_hz)
{
    double complex A[4] = {0}, h01;
    double dt, h00, h11;
    int P, ij, p, k;
    wr_kernel_set_size(s, &P, NULL, &dt, NULL);
    for (ij = 0; ij < 4; ij++) {
        int first, lags;
        const double *T = wr_kernel_set_table(s, ij / 2, ij % 2, &first, &lags);
        for (k = 0; k < lags; k++) {
            double kb = 0;
            for (p = 0; p < P; p++)
                kb += T[(size_t)p * lags + k];
            A[ij] += kb / P * cexp(-I * WRT_TWO_PI * f_hz * (first + k) * dt);
        }
    }
    h00 = cimag(A[0]);
    h11 = cimag(A[3]);
    h01 = (A[1] - conj(A[2])) / (2 * I);
    return 0.5 * (h00 + h11) + sqrt(0.25 * (h00 - h11) * (h00 - h11) + creal(h01 * conj(h01)));
}

static void runs(wr_kernel_set *s, int *flags_first, int *flags_all, size_t *lost, int dip)
{
    double M[4] = {800, 0, 0, 800}, f[2] = {800 * 9.81 + 1e5, 800 * 9.81 + 1e5}, hz[2] = {
        118.6e9, 118.6e9}, r[400] = {0};
    int dof[2] = {0, 1}, n;
    wr_vehicle_config v = {2, 2, M, NULL, NULL, f, dof};
    wr_train_config tc = {hz, WR_START_STATIC, 0};
    wr_train *tr = wr_train_create(s, &v, &tc, NULL);
    for (n = 0; dip && n < 25; n++) /* a 2 mm dip under the first wheel, 0.1 m long */
        r[2 * (100 + n)] = 2e-3 * 0.5 * (1 - cos(WRT_TWO_PI * n / 25.0));
    *flags_first = tr ? wr_train_flags(tr) : -1;
    *flags_all = tr ? wr_train_run(tr, 200, r, NULL, NULL, NULL) : -1;
    *lost = tr ? wr_train_lost_steps(tr, 0) + wr_train_lost_steps(tr, 1) : 0;
    if (tr && wr_train_flags(tr) != (*flags_all | *flags_first))
        *flags_all = -2;
    wr_train_destroy(tr);
}

static void kernel_sets(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.544, 0);
    wr_kernel_set *hyst = pair(t, 0.6, 0), *caus = pair(t, 0.6, 1);
    wr_passivity ph, pc;
    int st1 = wr_kernel_set_passivity(hyst, &ph, NULL), st2 = wr_kernel_set_passivity(caus, &pc, NULL);
    int f0, fa;
    size_t lost;
    double direct = hyst ? direct_margin(hyst, ph.frequency) : NAN;
    /* measured +1.2e-2 at 945-957 Hz, the soft track's pinned-pinned band,
     * where the truncation takes from Im A_ii (docs/model.md, 8a) */
    wrt_check(st1 == WR_OK && ph.relative > 5e-3 && ph.frequency > 850 && ph.frequency < 1050 &&
              ph.band == 0.25 / (0.004 / 40.0),
              "hysteretic soft pads, 0.6 m: not passive, relative margin %+.2e at %.1f Hz (band "
              "to %.0f Hz)", ph.relative, ph.frequency, ph.band);
    wrt_check(fabs(direct - ph.margin) <= 1e-9 * fabs(ph.margin),
              "the scan's margin equals a direct z-transform at its frequency (%.12g vs %.12g m/N)",
              ph.margin, direct);
    wrt_check(st2 == WR_OK && pc.relative < -1e-4, "legacy causal tables: passive (%+.2e at "
              "%.1f Hz)", pc.relative, pc.frequency);
    runs(hyst, &f0, &fa, &lost, 0);
    /* measured: first loss of contact at step 110 */
    wrt_check(fa > 0 && (f0 & WR_INFO_NOT_PASSIVE) && (fa & WR_INFO_NOT_PASSIVE) &&
                  (fa & WR_INFO_SELF_EXCITED) && (fa & WR_INFO_CONTACT_LOST) && lost > 0,
              "hysteretic pair on a smooth rail: flagged before the first step (%d), contact lost "
              "(%zu steps) and flagged self-excited (%d)", f0, lost, fa);
    runs(caus, &f0, &fa, &lost, 0);
    wrt_check(f0 == 0 && fa == 0 && lost == 0, "causal pair: no flags (%d, %d), contact kept", f0,
              fa);
    runs(caus, &f0, &fa, &lost, 1);
    wrt_check(fa == WR_INFO_CONTACT_LOST && lost > 0, "causal pair over a dip: contact lost "
              "(%zu steps) and not flagged self-excited (%d)", lost, fa);
    wr_kernel_set_destroy(hyst);
    wr_kernel_set_destroy(caus);
    wr_track_destroy(t);
}

/* Table T [P][L] rounded as the stepper stores it (prec): single, or 16-bit
 * with each row scaled and the rounding error carried along the lags (an
 * independent copy of train.c's rule); lag 0 stays as it is (the stepper
 * keeps it in double). */
static void round_as_stored(double *T, int P, int L, int first, int prec)
{
    int p, k, k1 = first > 0 ? 0 : 1;
    for (p = 0; p < P; p++) {
        double *row = T + (size_t)p * L, peak = 0, carry = 0;
        for (k = k1; k < L; k++)
            peak = fmax(peak, fabs(row[k]));
        for (k = L - 1; k >= k1; k--) {
            if (prec == WR_CROSS_SINGLE) {
                row[k] = (float)row[k];
            } else if (peak > 0) {
                double x = row[k] / (peak / 32766.0) + carry;
                carry = x - (double)lround(x);
                row[k] = (double)lround(x) * (peak / 32766.0);
            }
        }
    }
}

/* The verdict (and margin) of the passivity scan on two wheels 0.6 m apart
 * on the soft-pad track (hysteretic: not passive; causal: passive) does
 * not change when the cross tables are rounded as a stepper stores them. */
static void rounded_tables(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.544, 0);
    int causal, prec;
    for (causal = 0; causal <= 1; causal++) {
        wr_kernel_set *s = pair(t, 0.6, causal);
        wr_passivity ref;
        double offs[2] = {0.0, 0.6};
        wr_kernel_set_passivity(s, &ref, NULL);
        for (prec = WR_CROSS_SINGLE; prec <= WR_CROSS_INT16; prec += 2) {
            double *tab[4], dt, step;
            const double *ctab[4];
            int first[4], lags[4], P, ij;
            wr_kernel_set *r;
            wr_passivity pr = {NAN, NAN, NAN, NAN};
            wr_kernel_set_size(s, &P, NULL, &dt, &step);
            for (ij = 0; ij < 4; ij++) {
                const double *T = wr_kernel_set_table(s, ij / 2, ij % 2, &first[ij], &lags[ij]);
                tab[ij] = malloc(sizeof(double) * (size_t)P * lags[ij] + 1);
                memcpy(tab[ij], T, sizeof(double) * (size_t)P * lags[ij]);
                if (ij == 1 || ij == 2)
                    round_as_stored(tab[ij], P, lags[ij], first[ij], prec);
                ctab[ij] = tab[ij];
            }
            r = wr_kernel_set_from_tables(2, offs, P, dt, step, first, lags, ctab, NULL);
            wr_kernel_set_passivity(r, &pr, NULL);
            /* the rounding is 6e-8 (single) or 3e-5 of the row's peak
             * (16-bit) per entry, far below the margins here (above 1e-4
             * relative) */
            wrt_check((pr.relative > WR_PASSIVITY_TOLERANCE) == (ref.relative > WR_PASSIVITY_TOLERANCE) &&
                          fabs(pr.relative - ref.relative) < 1e-3 * fabs(ref.relative),
                      "%s tables, cross rows %s: passivity margin %+.4e vs %+.4e (double), the "
                      "same verdict", causal ? "causal" : "hysteretic",
                      prec == WR_CROSS_SINGLE ? "single" : "16-bit", pr.relative, ref.relative);
            wr_kernel_set_destroy(r);
            for (ij = 0; ij < 4; ij++)
                free(tab[ij]);
        }
        wr_kernel_set_destroy(s);
    }
    wr_track_destroy(t);
}

void wrt_suite_passivity(void)
{
    matrices();
    kernel_sets();
    rounded_tables();
}
