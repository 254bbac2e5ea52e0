/* passivity.c — whether a kernel set's tables can feed energy into the
 * wheels' loop (wr_train.h, "Passivity").
 *
 * The rail as the stepper sees it is the discrete receptance matrix
 *     A_ij(w) = sum_k mean_p K_ij[p][k] e^{-i w k dt}
 * (the phase-averaged tables' z-transform at zeta = e^{i w dt}).  Forces Q
 * (complex amplitudes) put the power -(w/2) Q^H H Q into it, H = (A - A^H)/2i,
 * so the margin is the largest eigenvalue of the Hermitian H: <= 0 for a
 * rail that only absorbs, > 0 where it can give energy back.
 *
 * The band is 20 Hz <= f <= 1/(4 dt).  Below 20 Hz the loads' motion
 * dominates H: the moving static compliance is not symmetric (a wheel
 * meets the basin of the wheel ahead lagging behind it), so H -> the
 * antisymmetric (A_ij(0) - A_ji(0))/2 with a positive eigenvalue for any
 * damped track and any law, whose power vanishes with w and which no
 * wheel-rail mode (the lowest, wheel on rail, is 50-100 Hz) can draw on;
 * measured on passive tables, positive below 5-11 Hz only.  Above 1/(4 dt)
 * the hat quadrature's aliasing, not the damping law, decides Im A (tables
 * of a passive law have a small positive margin near the Nyquist frequency
 * too), and the step limit (wr_train_dt_limit) is what keeps the
 * alternating mode stable there.  The spectrum is one FFT per pair,
 * zero-padded to at least four times the longest lag (the grid spacing a
 * quarter of 1 / memory, finer than any feature a table of that memory
 * can hold).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "common/wr_common.h"

#define MAX_WHEELS 64      /* a Jacobi sweep is N^3: beyond this, a vehicle is not a wheel set */
#define OVERSAMPLE 4       /* FFT length >= OVERSAMPLE x the longest lag */
#define WR_PASSIVITY_F_LOW 20.0 /* Hz, the bottom of the band scanned (see above) */

/* In-place radix-2 FFT of length n (a power of 2), forward sign
 * e^{-2 pi i m k / n}; cw, sw the twiddles cos / sin(2 pi k / n), k < n/2. */
static void fft(double *re, double *im, size_t n, const double *cw, const double *sw)
{
    size_t i, j, len;
    for (i = 1, j = 0; i < n; i++) {
        size_t bit = n >> 1;
        for (; j & bit; bit >>= 1)
            j ^= bit;
        j |= bit;
        if (i < j) {
            double t = re[i];
            re[i] = re[j];
            re[j] = t;
            t = im[i];
            im[i] = im[j];
            im[j] = t;
        }
    }
    for (len = 2; len <= n; len <<= 1) {
        size_t half = len >> 1, stride = n / len, s, k;
        for (s = 0; s < n; s += len)
            for (k = 0; k < half; k++) {
                double c = cw[k * stride], sn = -sw[k * stride];
                size_t a = s + k, b = a + half;
                double xr = re[b] * c - im[b] * sn, xi = re[b] * sn + im[b] * c;
                re[b] = re[a] - xr;
                im[b] = im[a] - xi;
                re[a] += xr;
                im[a] += xi;
            }
    }
}

/* Largest eigenvalue of the real symmetric n x n matrix S (destroyed). */
static double max_eigenvalue(double *S, int n)
{
    double best;
    int k;
    wr__sym_eigenvalues(S, n);
    for (best = S[0], k = 1; k < n; k++)
        best = fmax(best, S[k * n + k]);
    return best;
}

/* Margin of one N x N complex matrix A ([N][N][2]): the largest eigenvalue
 * of the Hermitian H = (A - A^H) / 2i, from the real symmetric 2N x 2N
 * [Re H, -Im H; Im H, Re H] (the same eigenvalues, each twice); S scratch
 * [4 N N]. */
static double margin_of(const double *A, int N, double *S)
{
    int i, j, n2 = 2 * N;
    if (N == 1)
        return A[1];
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            const double *a = A + 2 * (i * N + j), *b = A + 2 * (j * N + i);
            double re = 0.5 * (a[1] + b[1]), im = 0.5 * (b[0] - a[0]);
            S[i * n2 + j] = S[(i + N) * n2 + j + N] = re;
            S[i * n2 + j + N] = -im;
            S[(i + N) * n2 + j] = im;
        }
    return max_eigenvalue(S, n2);
}

int wr_passivity_margin(int wheels, size_t count, const double *A, double *margin, wr_error *err)
{
    size_t f, k, nn;
    double *S;
    if (wheels < 1 || wheels > MAX_WHEELS)
        return wr__err(err, WR_EINVAL, "wheels = %d: must be in [1, %d]", wheels, MAX_WHEELS);
    if (count > 0 && (!A || !margin))
        return wr__err(err, WR_EINVAL, "%s is NULL", A ? "margin" : "A");
    nn = (size_t)wheels * wheels;
    for (k = 0; k < 2 * nn * count; k++)
        if (!wr__finite(A[k]))
            return wr__err(err, WR_EINVAL, "A[%zu][%zu][%zu] = %g: receptances must be finite",
                           k / (2 * nn), k % (2 * nn) / 2 / wheels, k % (2 * nn) / 2 % wheels, A[k]);
    if (!(S = malloc(4 * nn * sizeof *S)))
        return wr__err(err, WR_ENOMEM, "out of memory");
    for (f = 0; f < count; f++)
        margin[f] = margin_of(A + 2 * nn * f, wheels, S);
    free(S);
    return wr__err(err, WR_OK, "%s", "");
}

/* The pairs' spectra: re/im [N*N][n] (zero for a pair without a table). */
static void pair_spectra(const wr_kernel_set *set, int N, int P, size_t n, double *re, double *im,
                         const double *cw, const double *sw)
{
    int ij, p, k;
    for (ij = 0; ij < N * N; ij++) {
        int first, lags;
        const double *T = wr_kernel_set_table(set, ij / N, ij % N, &first, &lags);
        double *r = re + (size_t)ij * n, *m = im + (size_t)ij * n;
        if (!T || lags == 0)
            continue;
        /* the phase average, row by row (the table's order in memory):
         * each lag's sum still runs over p = 0, 1, ... from 0 (r is zeroed) */
        for (p = 0; p < P; p++)
            for (k = 0; k < lags; k++)
                r[first + k] += T[(size_t)p * lags + k];
        for (k = 0; k < lags; k++)
            r[first + k] /= P;
        fft(r, m, n, cw, sw);
    }
}

int wr_kernel_set_passivity(const wr_kernel_set *set, wr_passivity *out, wr_error *err)
{
    int N, P, ij, i;
    long longest = 1;
    size_t n = 64, m, mmax, nn;
    double dt, *re, *im, *cw, *sw, *A, *S, scale = 0;
    if (!set || !out)
        return wr__err(err, WR_EINVAL, "%s is NULL", set ? "out" : "set");
    N = wr_kernel_set_wheels(set);
    if (N > MAX_WHEELS)
        return wr__err(err, WR_EINVAL, "wheels = %d: the passivity scan takes at most %d", N,
                       MAX_WHEELS);
    wr_kernel_set_size(set, &P, NULL, &dt, NULL);
    for (ij = 0; ij < N * N; ij++) {
        int first, lags;
        wr_kernel_set_table(set, ij / N, ij % N, &first, &lags);
        if (lags > 0 && first + lags > longest)
            longest = first + lags;
    }
    while (n < (size_t)OVERSAMPLE * (size_t)longest)
        n *= 2;
    nn = (size_t)N * N;
    re = calloc(nn * n, sizeof *re);
    im = calloc(nn * n, sizeof *im);
    cw = malloc(n / 2 * sizeof *cw);
    sw = malloc(n / 2 * sizeof *sw);
    A = malloc(2 * nn * sizeof *A);
    S = malloc(4 * nn * sizeof *S);
    if (!re || !im || !cw || !sw || !A || !S) {
        free(re), free(im), free(cw), free(sw), free(A), free(S);
        return wr__err(err, WR_ENOMEM, "out of memory for the passivity scan (%zu points)", n);
    }
    for (m = 0; m < n / 2; m++) {
        cw[m] = cos(2 * WR_PI * (double)m / (double)n);
        sw[m] = sin(2 * WR_PI * (double)m / (double)n);
    }
    pair_spectra(set, N, P, n, re, im, cw, sw);
    out->margin = -INFINITY;
    out->frequency = 0;
    out->band = 0.25 / dt;
    mmax = n / 4; /* f = m / (n dt) <= 1 / (4 dt) */
    for (m = 1; m <= mmax; m++) {
        if ((double)m / ((double)n * dt) < WR_PASSIVITY_F_LOW)
            continue;
        double mg;
        for (ij = 0; ij < (int)nn; ij++) {
            A[2 * ij] = re[(size_t)ij * n + m];
            A[2 * ij + 1] = im[(size_t)ij * n + m];
        }
        for (i = 0; i < N; i++)
            scale = fmax(scale, hypot(A[2 * (i * N + i)], A[2 * (i * N + i) + 1]));
        mg = margin_of(A, N, S);
        if (mg > out->margin) {
            out->margin = mg;
            out->frequency = (double)m / ((double)n * dt);
        }
    }
    if (out->margin == -INFINITY) /* a band below 20 Hz: nothing to scan */
        out->margin = 0;
    out->relative = scale > 0 ? out->margin / scale : 0.0;
    free(re), free(im), free(cw), free(sw), free(A), free(S);
    return wr__err(err, WR_OK, "%s", "");
}
