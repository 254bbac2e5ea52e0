/* stretch_rows.c — the rows of matrices side by side and their product
 * (stretch_rows.h): single rows, pairs of rows with the same columns, and
 * rail nodes kept as blocks. */
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_rows.h"

enum { ROWS_SINGLE, ROWS_PAIR, ROWS_NODE };

#define NODE_LEN 12  /* a node row: six columns in each of two runs */
#define NODE_REC 16  /* its record: DK, FK, DM, FM, each 2 x 2 */

/* A record holds, for rows r, r + 1 (a = 0, 1) and the runs' first
 * columns A (of K) and B (of M), column-major 2 x 2 blocks:
 * DK[2b + a] = A(r + a, A + 2 + b), FK[2b + a] = A(r + a, A + 4 + b),
 * the same for M at B.  The backward block A(r + a, A + b) is, by
 * symmetry, FK[2a + b] of the record of the rows before. */

/* The rows of the side-by-side matrix in compressed rows (p, i, x). */
static int side_rows(int n, int nm, const wr__csc *const *m, int **pp, int **pi, double **px)
{
    size_t nnz = 0, q = 0;
    int r, k, j, *p, *ix;
    double *x;
    for (k = 0; k < nm; k++)
        if (m[k])
            nnz += (size_t)m[k]->p[n];
    *pp = p = malloc((size_t)(n + 1) * sizeof *p);
    *pi = ix = malloc((nnz ? nnz : 1) * sizeof *ix);
    *px = x = malloc((nnz ? nnz : 1) * sizeof *x);
    if (!p || !ix || !x)
        return WR_ENOMEM;
    for (r = 0; r < n; r++) {
        p[r] = (int)q;
        for (k = 0; k < nm; k++) /* symmetric: row r is column r */
            for (j = m[k] ? m[k]->p[r] : 0; m[k] && j < m[k]->p[r + 1]; j++) {
                ix[q] = k * n + m[k]->i[j];
                x[q++] = m[k]->x[j];
            }
    }
    p[n] = (int)q;
    return WR_OK;
}

static int same_columns(const int *p, const int *ix, int r)
{
    int len = p[r + 1] - p[r], k;
    if (len == 0 || p[r + 2] - p[r + 1] != len)
        return 0;
    for (k = 0; k < len; k++)
        if (ix[p[r] + k] != ix[p[r + 1] + k])
            return 0;
    return 1;
}

/* Rows r, r + 1 with the same columns: two runs of six consecutive ones. */
static int node_columns(const int *p, const int *ix, int r)
{
    const int *c = ix + p[r];
    int k;
    if (p[r + 1] - p[r] != NODE_LEN)
        return 0;
    for (k = 1; k < NODE_LEN; k++)
        if (k != NODE_LEN / 2 && c[k] != c[k - 1] + 1)
            return 0;
    return 1;
}

/* Node rows r, r + 1 (values v0, v1 in column order) into record R; 1 if
 * the record P of the rows before holds their backward blocks bit for bit
 * (else they start a run of their own). */
static int node_record(const double *v0, const double *v1, double *R, const double *P)
{
    const double *v[2];
    int a, b, m, same = P != NULL;
    v[0] = v0;
    v[1] = v1;
    for (m = 0; m < 2; m++) /* K, then M */
        for (a = 0; a < 2; a++)
            for (b = 0; b < 2; b++) {
                const double *row = v[a] + 6 * m;
                R[8 * m + 2 * b + a] = row[2 + b];
                R[8 * m + 4 + 2 * b + a] = row[4 + b];
                if (same && memcmp(&P[8 * m + 4 + 2 * a + b], &row[b], sizeof *row))
                    same = 0;
            }
    return same;
}

/* The backward blocks of node rows r, r + 1 as the record before would
 * hold them (FK, FM slots of a record): a run's first record. */
static void own_backward(const double *v0, const double *v1, double *P)
{
    int a, b, m;
    memset(P, 0, NODE_REC * sizeof *P);
    for (m = 0; m < 2; m++)
        for (a = 0; a < 2; a++)
            for (b = 0; b < 2; b++)
                P[8 * m + 4 + 2 * a + b] = (a ? v1 : v0)[6 * m + b];
}

/* Rows r, r + 1 continue node run u (the next rows of its node, columns
 * two further on, backward blocks those of its last record)? */
static int continues(const wr__rows *o, int u, int r, const int *p, const int *ix)
{
    return u >= 0 && o->kind[u] == ROWS_NODE &&
           o->row[u] + 2 * (o->c[u + 1] - o->c[u] - NODE_REC) / NODE_REC == r &&
           o->i[o->p[u]] + (r - o->row[u]) == ix[p[r]] &&
           o->i[o->p[u] + 1] + (r - o->row[u]) == ix[p[r] + NODE_LEN / 2];
}

/* Unit u from rows r (and r + 1), or rows r, r + 1 added to node run u - 1
 * (*pu stays); *q, *cx: the next free i and x.  Returns the rows taken. */
static int add_unit(wr__rows *o, int *pu, int r, const int *p, const int *ix, const double *x,
                    int *q, int *cx)
{
    int u = *pu, two = r + 1 < o->n && same_columns(p, ix, r), len = p[r + 1] - p[r], k;
    if (two && node_columns(p, ix, r)) {
        if (continues(o, u - 1, r, p, ix) &&
            node_record(x + p[r], x + p[r + 1], o->x + *cx, o->x + *cx - NODE_REC)) {
            *cx += NODE_REC;
            o->c[u] = *cx; /* the run's end */
            return 2;
        }
        o->kind[u] = ROWS_NODE;
        o->row[u] = r;
        o->p[u] = *q;
        o->c[u] = *cx;
        own_backward(x + p[r], x + p[r + 1], o->x + *cx);
        node_record(x + p[r], x + p[r + 1], o->x + *cx + NODE_REC, NULL);
        o->i[*q] = ix[p[r]];
        o->i[*q + 1] = ix[p[r] + NODE_LEN / 2];
        *q += 2;
        *cx += 2 * NODE_REC;
        *pu = u + 1;
        o->c[u + 1] = *cx;
        return 2;
    }
    o->kind[u] = two ? ROWS_PAIR : ROWS_SINGLE;
    o->row[u] = r;
    o->p[u] = *q;
    o->c[u] = *cx;
    for (k = 0; k < len; k++) {
        o->i[*q + k] = ix[p[r] + k];
        if (two) { /* interleaved: row r, row r + 1 */
            o->x[*cx + 2 * k] = x[p[r] + k];
            o->x[*cx + 2 * k + 1] = x[p[r + 1] + k];
        } else
            o->x[*cx + k] = x[p[r] + k];
    }
    *q += len;
    *cx += two ? 2 * len : len;
    *pu = u + 1;
    o->c[u + 1] = *cx;
    return two ? 2 : 1;
}

int wr__rows_side_by_side(int n, int nm, const wr__csc *const *m, wr__rows *out)
{
    int *p = NULL, *ix = NULL, r, u = 0, q = 0, cx = 0, st;
    double *x = NULL;
    memset(out, 0, sizeof *out);
    if ((st = side_rows(n, nm, m, &p, &ix, &x)) == WR_OK) {
        size_t nx = (size_t)p[n] + (size_t)NODE_REC * ((size_t)n / 2 + 1);
        out->n = n;
        out->row = malloc((size_t)(n + 1) * sizeof *out->row);
        out->p = malloc((size_t)(n + 1) * sizeof *out->p);
        out->c = malloc((size_t)(n + 1) * sizeof *out->c);
        out->kind = malloc((size_t)(n + 1) * sizeof *out->kind);
        out->i = malloc((size_t)(p[n] + 3) * sizeof *out->i);
        out->x = malloc(nx * sizeof *out->x);
        st = out->row && out->p && out->c && out->kind && out->i && out->x ? WR_OK : WR_ENOMEM;
    }
    for (r = 0; st == WR_OK && r < n;) {
        r += add_unit(out, &u, r, p, ix, x, &q, &cx);
        out->p[u] = q;
    }
    if (st == WR_OK)
        out->n_units = u;
    free(p);
    free(ix);
    free(x);
    return st;
}

void wr__rows_free(wr__rows *a)
{
    free(a->row);
    free(a->p);
    free(a->c);
    free(a->kind);
    free(a->i);
    free(a->x);
    memset(a, 0, sizeof *a);
}

/* Rows r and r + 1 over their shared columns ci[0 .. len-1], coefficients
 * cx interleaved; each row's sums as a single row's. */
static void pair_mul(const int *ci, const double *cx, int len, const double *x, double *y0,
                     double *y1)
{
    double s0a = 0, s0b = 0, s1a = 0, s1b = 0;
    int k;
    for (k = 0; k + 1 < len; k += 2) {
        double x0 = x[ci[k]], x1 = x[ci[k + 1]];
        s0a += cx[2 * k] * x0;
        s0b += cx[2 * k + 1] * x0;
        s1a += cx[2 * k + 2] * x1;
        s1b += cx[2 * k + 3] * x1;
    }
    if (k < len) {
        s0a += cx[2 * k] * x[ci[k]];
        s0b += cx[2 * k + 1] * x[ci[k]];
    }
    *y0 = s0a + s1a;
    *y1 = s0b + s1b;
}

/* A run of m nodes from rows r: node t's rows from its record and the
 * backward blocks of the record before (the run's first: its own), the
 * twelve products of each row in column order alternately into two sums;
 * y = sums - z.  The two rows as lanes (the compiler pairs them). */
static void node_run(const double *restrict cx, int m, const double *restrict xa,
                     const double *restrict xb, double *restrict y, const double *restrict z)
{
    const double *P = cx, *R = cx + NODE_REC;
    int t, a, k;
    for (t = 0; t < m; t++, P = R, R += NODE_REC, xa += 2, xb += 2, y += 2) {
        double s0[2] = {0, 0}, s1[2] = {0, 0};
        for (k = 0; k < 2; k++) { /* K on xa, then M on xb */
            const double *v = k ? xb : xa, *Pk = P + 4 + 8 * k, *Rk = R + 8 * k;
            for (a = 0; a < 2; a++) {
                s0[a] += Pk[2 * a] * v[0];
                s1[a] += Pk[2 * a + 1] * v[1];
            }
            for (a = 0; a < 2; a++) {
                s0[a] += Rk[a] * v[2];
                s1[a] += Rk[2 + a] * v[3];
            }
            for (a = 0; a < 2; a++) {
                s0[a] += Rk[4 + a] * v[4];
                s1[a] += Rk[6 + a] * v[5];
            }
        }
        for (a = 0; a < 2; a++)
            y[a] = z ? (s0[a] + s1[a]) - z[2 * t + a] : s0[a] + s1[a];
    }
}

/* A single row: two sums, half the chain of additions. */
static double row_mul(const int *ci, const double *cx, int len, const double *x)
{
    double s0 = 0, s1 = 0;
    int k;
    for (k = 0; k + 1 < len; k += 2) {
        s0 += cx[k] * x[ci[k]];
        s1 += cx[k + 1] * x[ci[k + 1]];
    }
    if (k < len)
        s0 += cx[k] * x[ci[k]];
    return s0 + s1;
}

void wr__rows_mul(const wr__rows *a, const double *x, const double *z, double *y)
{
    int u;
    for (u = 0; u < a->n_units; u++) {
        const int *ci = a->i + a->p[u], len = a->p[u + 1] - a->p[u], r = a->row[u];
        const double *cx = a->x + a->c[u];
        switch (a->kind[u]) {
        case ROWS_NODE:
            node_run(cx, (a->c[u + 1] - a->c[u]) / NODE_REC - 1, x + ci[0], x + ci[1], y + r,
                     z ? z + r : NULL);
            break;
        case ROWS_PAIR:
            pair_mul(ci, cx, len, x, &y[r], &y[r + 1]);
            if (z) {
                y[r] -= z[r];
                y[r + 1] -= z[r + 1];
            }
            break;
        default:
            y[r] = row_mul(ci, cx, len, x);
            if (z)
                y[r] -= z[r];
        }
    }
}
