/* row_reference.c — reference receptance by superposition of the free-rail
 * Green's function over a finite row of supports (dense complex solve).
 *
 * With supports at x_s and dynamic stiffnesses K_s, the support deflections
 * solve (I + G K) w = g with G_st = G_free(x_s - x_t) and g_s = G_free(x_s - xi);
 * then G(x, xi) = G_free(x - xi) - sum_s G_free(x - x_s) K_s w_s.  The
 * missing supports beyond the row make this an approximation whose error
 * decays with the row length; it is slow (cubic) and obviously right, which
 * is what a reference should be.
 */
#include <math.h>
#include <stdlib.h>

#include "track/track_internal.h"
#include "rail/rail_internal.h"

/* The dense solve below is Gaussian elimination with partial pivoting,
 * done by blocks of columns so that its cubic work reads the matrix from
 * cache rather than memory (a row of 1 600 supports is 40 MB; unblocked,
 * each pivot streamed the whole rest of it).  Every entry receives the same
 * updates in the same order as in the unblocked loop, each written in the
 * same real arithmetic as the complex product, so the result is the same to
 * the bit: only the order in which entries are visited changes. */
#define LU_BLOCK 16

/* row[0..m) -= f * pivot_row[0..m).  Real arithmetic (a complex number is
 * two doubles, C99 6.2.5): the products and sums of the complex expression
 * without C99 Annex G's NaN check after each product, which would keep the
 * compiler from vectorising the loop. */
static void row_update(size_t m, wr_cplx f, const wr_cplx *pivot_row, wr_cplx *row)
{
    const double *p = (const double *)pivot_row;
    double *r = (double *)row, fr = creal(f), fi = cimag(f);
    size_t j;
    for (j = 0; j < m; j++) {
        double pr = p[2 * j], pi = p[2 * j + 1];
        r[2 * j] -= fr * pr - fi * pi;
        r[2 * j + 1] -= fr * pi + fi * pr;
    }
}

static void swap_rows(size_t n, wr_cplx *A, wr_cplx *b, size_t r, size_t s)
{
    size_t j;
    wr_cplx t;
    for (j = 0; j < n; j++) {
        t = A[r * n + j];
        A[r * n + j] = A[s * n + j];
        A[s * n + j] = t;
    }
    t = b[r];
    b[r] = b[s];
    b[s] = t;
}

/* Eliminate columns k0..k1-1 below the diagonal: pivot search, row swaps,
 * the multipliers kept in place of the zeros they make, updates applied to
 * the panel's own columns and to b only. */
static int factor_panel(size_t n, wr_cplx *A, wr_cplx *b, size_t k0, size_t k1)
{
    size_t i, k;
    for (k = k0; k < k1; k++) {
        size_t piv = k;
        for (i = k + 1; i < n; i++)
            if (cabs(A[i * n + k]) > cabs(A[piv * n + k]))
                piv = i;
        if (!(cabs(A[piv * n + k]) > 0))
            return -1;
        if (piv != k)
            swap_rows(n, A, b, k, piv);
        for (i = k + 1; i < n; i++) {
            wr_cplx f = A[i * n + k] / A[k * n + k];
            A[i * n + k] = f;
            if (f == 0)
                continue;
            row_update(k1 - k - 1, f, &A[k * n + k + 1], &A[i * n + k + 1]);
            b[i] -= f * b[k];
        }
    }
    return 0;
}

/* Apply the panel's multipliers to the columns right of it: first to the
 * panel's own rows (each by the rows above it in the panel), then to every
 * row below. */
static void update_right(size_t n, wr_cplx *A, size_t k0, size_t k1)
{
    size_t i, k;
    for (i = k0 + 1; i < n; i++)
        for (k = k0; k < k1 && k < i; k++)
            if (A[i * n + k] != 0)
                row_update(n - k1, A[i * n + k], &A[k * n + k1], &A[i * n + k1]);
}

/* Solve the n x n complex system A x = b in place (A is overwritten). */
static int dense_solve(size_t n, wr_cplx *A, wr_cplx *b)
{
    size_t i, j, k0;
    for (k0 = 0; k0 < n; k0 += LU_BLOCK) {
        size_t k1 = k0 + LU_BLOCK < n ? k0 + LU_BLOCK : n;
        if (factor_panel(n, A, b, k0, k1))
            return -1;
        update_right(n, A, k0, k1);
    }
    for (i = n; i-- > 0;) {
        wr_cplx s = b[i];
        for (j = i + 1; j < n; j++)
            s -= A[i * n + j] * b[j];
        b[i] = s / A[i * n + i];
    }
    return 0;
}

int wr_row_receptance(const wr_track *track, int n_cells, double omega, double xi, size_t n,
                      const double *x, double *w, wr_error *err)
{
    const wr_track_config *c;
    wr_free f;
    size_t ns, s, t, i;
    double *xs;
    wr_cplx *K, *A, *rhs;
    int na, cell, a, st = WR_OK;
    if (!track)
        return wr__err(err, WR_EINVAL, "track is NULL");
    c = &track->cfg;
    na = wr__track_attachment_count(track);
    if (n_cells < 0 || n_cells > 20000)
        return wr__err(err, WR_EINVAL, "n_cells = %d: must be in [0, 20000]", n_cells);
    if (!wr__finite(omega) || omega == 0)
        return wr__err(err, WR_EINVAL, "omega = %g rad/s: must be finite and nonzero", omega);
    if (!wr__finite(xi))
        return wr__err(err, WR_EINVAL, "xi = %g m: must be finite", xi);
    if (n > 0 && (!x || !w))
        return wr__err(err, WR_EINVAL, "x or w is NULL");
    ns = (size_t)(2 * n_cells + 1) * (size_t)na;
    if (ns > 8000)
        return wr__err(err, WR_ENOMEM, "%zu supports: the dense reference is limited to 8000", ns);
    if (wr__free_init(&f, &c->rail, 0.0, 0.0, omega))
        return wr__err(err, WR_ESINGULAR, "free rail Green's function undefined at omega = %g", omega);
    xs = malloc((ns + 1) * sizeof *xs);
    K = malloc((ns + 1) * sizeof *K);
    A = malloc((ns * ns + 1) * sizeof *A);
    rhs = malloc((ns + 1) * sizeof *rhs);
    if (!xs || !K || !A || !rhs) {
        st = wr__err(err, WR_ENOMEM, "out of memory for %zu supports", ns);
        goto done;
    }
    s = 0;
    for (cell = -n_cells; cell <= n_cells; cell++)
        for (a = 0; a < na; a++) {
            xs[s] = cell * c->bay + wr__track_attachment_x(track, a);
            K[s] = wr__track_attachment_K(track, a, omega);
            s++;
        }
    for (s = 0; s < ns; s++) {
        wr_cplx g;
        for (t = 0; t < ns; t++) {
            wr__free_eval(&f, xs[s] - xs[t], &g, NULL);
            A[s * ns + t] = (s == t ? 1.0 : 0.0) + g * K[t];
        }
        wr__free_eval(&f, xs[s] - xi, &rhs[s], NULL);
    }
    if (ns > 0 && dense_solve(ns, A, rhs)) {
        st = wr__err(err, WR_ESINGULAR, "support system singular at omega = %g rad/s", omega);
        goto done;
    }
    for (i = 0; i < n; i++) {
        wr_cplx g, sum;
        if (!wr__finite(x[i])) {
            st = wr__err(err, WR_EINVAL, "x[%zu] = %g m: must be finite", i, x[i]);
            goto done;
        }
        wr__free_eval(&f, x[i] - xi, &sum, NULL);
        for (s = 0; s < ns; s++) {
            wr__free_eval(&f, x[i] - xs[s], &g, NULL);
            sum -= g * K[s] * rhs[s];
        }
        w[2 * i] = creal(sum);
        w[2 * i + 1] = cimag(sum);
    }
    wr__err(err, WR_OK, "%s", "");
done:
    free(xs);
    free(K);
    free(A);
    free(rhs);
    return st;
}
