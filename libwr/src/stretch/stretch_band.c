/* stretch_band.c — banded Cholesky of a reordered sparse SPD matrix
 * (stretch_band.h): Cuthill-McKee order, factor L (row-major band, L[i][k]
 * for i - w <= k <= i), forward and backward substitution. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_band.h"

struct wr__band {
    int n, w;
    int *perm;   /* position -> original index */
    double *L;   /* [n + w][w + 1]: L[i][k] at L[i (w + 1) + k - i + w] (w
                    zero rows after the last); after the factorisation the
                    off-diagonal ones over L[i][i] (w = 4: as they are, the
                    diagonal's place holding 1 / L[i][i]) */
    double *U;   /* [n][w]: L[m][i] / L[i][i], i < m <= i + w, at U[i w + m - i - 1]
                    (not for w = 4) */
    double *dinv; /* [n]: 1 / L[i][i] */
    double *t;   /* [n] scratch of a solve */
};

/* Cuthill-McKee: breadth-first from the lowest unvisited index, the
 * neighbours in index order; perm[pos] = index, iperm its inverse. */
static void order(int n, const int *p, const int *ix, int *perm, int *iperm)
{
    int head = 0, tail = 0, s, k;
    for (k = 0; k < n; k++)
        iperm[k] = -1;
    for (s = 0; s < n; s++) {
        if (iperm[s] >= 0)
            continue;
        iperm[s] = tail;
        perm[tail++] = s;
        while (head < tail) {
            int c = perm[head++];
            for (k = p[c]; k < p[c + 1]; k++)
                if (iperm[ix[k]] < 0) {
                    iperm[ix[k]] = tail;
                    perm[tail++] = ix[k];
                }
        }
    }
}

static int factor(wr__band *b)
{
    int n = b->n, w = b->w, i, k, m;
    double *L = b->L;
    for (i = 0; i < n; i++) {
        double *Li = L + (size_t)i * (size_t)(w + 1) + w - i; /* Li[k] = L[i][k] */
        int k0 = i - w > 0 ? i - w : 0;
        for (k = k0; k <= i; k++) {
            const double *Lk = L + (size_t)k * (size_t)(w + 1) + w - k;
            double sum = Li[k];
            for (m = k0 > k - w ? k0 : k - w; m < k; m++)
                sum -= Li[m] * Lk[m];
            if (k < i)
                Li[k] = sum / Lk[k];
            else if (sum > 0)
                Li[i] = sqrt(sum);
            else
                return -1;
        }
    }
    return 0;
}

/* The solve's coefficients, each row scaled by 1 / L[i][i]: F (the rows
 * of L) for the forward pass and U (its columns) for the backward pass.
 * A row's critical path is then one multiply and one subtraction after
 * the row before it, no division. */
static int scaled(wr__band *b)
{
    int n = b->n, w = b->w, i, m;
    if (w == 4) { /* solve_4 scales as it goes: half the coefficients to read */
        for (i = 0; i < n; i++)
            b->L[(size_t)i * 5 + 4] = 1.0 / b->L[(size_t)i * 5 + 4];
        return 0;
    }
    b->U = calloc((size_t)n * (size_t)(w > 0 ? w : 1), sizeof *b->U);
    b->dinv = malloc((size_t)n * sizeof *b->dinv);
    if (!b->U || !b->dinv)
        return -1;
    for (i = 0; i < n; i++)
        b->dinv[i] = 1.0 / b->L[(size_t)i * (size_t)(w + 1) + (size_t)w];
    for (i = 0; i < n; i++)
        for (m = i + 1; m <= i + w && m < n; m++)
            b->U[(size_t)i * (size_t)w + (size_t)(m - i - 1)] =
                b->L[(size_t)m * (size_t)(w + 1) + (size_t)(i - m + w)] * b->dinv[i];
    for (i = 0; i < n; i++)
        for (m = 0; m < w; m++)
            b->L[(size_t)i * (size_t)(w + 1) + (size_t)m] *= b->dinv[i];
    return 0;
}

wr__band *wr__band_create(int n, const int *p, const int *ix, const double *x, int max_width)
{
    wr__band *b = calloc(1, sizeof *b);
    int *iperm = malloc((size_t)(n > 0 ? n : 1) * sizeof *iperm), c, k, w = 0;
    if (!b || !iperm || n <= 0)
        goto fail;
    b->n = n;
    b->perm = malloc((size_t)n * sizeof *b->perm);
    b->t = malloc((size_t)n * sizeof *b->t);
    if (!b->perm || !b->t)
        goto fail;
    order(n, p, ix, b->perm, iperm);
    for (c = 0; c < n; c++)
        for (k = p[c]; k < p[c + 1]; k++) {
            int d = abs(iperm[c] - iperm[ix[k]]);
            w = d > w ? d : w;
        }
    if (w > max_width)
        goto fail;
    b->w = w;
    b->L = calloc((size_t)(n + w) * (size_t)(w + 1), sizeof *b->L);
    if (!b->L)
        goto fail;
    for (c = 0; c < n; c++)
        for (k = p[c]; k < p[c + 1]; k++) {
            int r = iperm[ix[k]], q = iperm[c];
            if (q <= r)
                b->L[(size_t)r * (size_t)(w + 1) + (size_t)(q - r + w)] = x[k];
        }
    if (factor(b) || scaled(b))
        goto fail;
    free(iperm);
    return b;
fail:
    free(iperm);
    wr__band_destroy(b);
    return NULL;
}

void wr__band_destroy(wr__band *b)
{
    if (!b)
        return;
    free(b->perm);
    free(b->L);
    free(b->U);
    free(b->dinv);
    free(b->t);
    free(b);
}

/* One solve, any width: each row reads back what the rows just before it
 * stored.  From in to out (the same vector or not). */
static void solve_any(const wr__band *b, const double *in, double *out)
{
    const int n = b->n, w = b->w;
    const double *L = b->L, *U = b->U, *dinv = b->dinv;
    double *t = b->t;
    int i, m;
    for (i = 0; i < n; i++) { /* L y = P b */
        const double *Li = L + (size_t)i * (size_t)(w + 1) + w - i;
        double sum = in[b->perm[i]] * dinv[i];
        for (m = i - w > 0 ? i - w : 0; m < i; m++)
            sum -= Li[m] * t[m];
        t[i] = sum;
    }
    for (i = n - 1; i >= 0; i--) { /* L^T z = y */
        const double *Ui = U + (size_t)i * (size_t)w;
        double sum = t[i] * dinv[i];
        for (m = i + w < n - 1 ? i + w : n - 1; m > i; m--)
            sum -= Ui[m - i - 1] * t[m];
        t[i] = sum;
    }
    for (i = 0; i < n; i++)
        out[b->perm[i]] = t[i];
}

/* The same for the half bandwidth 4 of a rail with sleepers, the last four
 * values of each pass kept in locals (registers: reading back values just
 * stored waits for the stores, which made the general loop about three
 * times slower).  One array of coefficients for both passes: row i of L
 * and 1 / L[i][i], each scaled coefficient made as the general solve
 * stores it (L[i][k] / L[i][i] forward, L[m][i] / L[i][i] backward: the
 * same products, off the critical path).  Entries of L outside the matrix
 * are zero, so the first and last rows need no bound. */
static void solve_4(const wr__band *b, const double *in, double *out)
{
    const int n = b->n;
    const double *L = b->L;
    const int *perm = b->perm;
    double *t = b->t, y1 = 0, y2 = 0, y3 = 0, y4 = 0;
    int i;
    for (i = 0; i < n; i++) { /* y_k = y[i - k] */
        const double *Li = L + (size_t)i * 5, d = Li[4];
        double sum = in[perm[i]] * d - (Li[0] * d) * y4 - (Li[1] * d) * y3 - (Li[2] * d) * y2 -
                     (Li[3] * d) * y1;
        y4 = y3;
        y3 = y2;
        y2 = y1;
        y1 = sum;
        t[i] = sum;
    }
    y1 = y2 = y3 = y4 = 0;
    for (i = n - 1; i >= 0; i--) { /* y_k = z[i + k]; L[i + k][i] in row i + k */
        const double *Li = L + (size_t)i * 5, d = Li[4];
        double sum = t[i] * d - (Li[20] * d) * y4 - (Li[16] * d) * y3 - (Li[12] * d) * y2 -
                     (Li[8] * d) * y1;
        y4 = y3;
        y3 = y2;
        y2 = y1;
        y1 = sum;
        out[perm[i]] = sum;
    }
}

void wr__band_solve_to(wr__band *b, const double *rhs, double *x)
{
    if (b->w == 4)
        solve_4(b, rhs, x);
    else
        solve_any(b, rhs, x);
}

void wr__band_solve(wr__band *b, int nb, double *rhs)
{
    int j;
    for (j = 0; j < nb; j++)
        wr__band_solve_to(b, rhs + (size_t)j * (size_t)b->n, rhs + (size_t)j * (size_t)b->n);
}

int wr__band_width(const wr__band *b) { return b->w; }

size_t wr__band_nnz(const wr__band *b) { return (size_t)b->n * (size_t)(b->w + 1); }
