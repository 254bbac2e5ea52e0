/* stretch_sparse.c — triplets, compressed columns and the real KLU
 * factorisation of the time-domain stretch (stretch_sparse.h). */
#include <stdlib.h>
#include <string.h>

#include <klu.h>

#include "stretch/stretch_band.h"
#include "stretch/stretch_sparse.h"

#define RCOND_MIN 1e-14 /* below: singular to working precision */
#define BAND_MAX 64     /* widest band solved as a band (a rail with sleepers: 4) */

int wr__trip_add(wr__trip *t, int r, int c, double v)
{
    if (v == 0.0)
        return WR_OK;
    if (t->n == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 1024;
        int *nr = realloc(t->r, cap * sizeof *nr), *nc;
        double *nv;
        if (!nr)
            return WR_ENOMEM;
        t->r = nr;
        nc = realloc(t->c, cap * sizeof *nc);
        if (!nc)
            return WR_ENOMEM;
        t->c = nc;
        nv = realloc(t->v, cap * sizeof *nv);
        if (!nv)
            return WR_ENOMEM;
        t->v = nv;
        t->cap = cap;
    }
    t->r[t->n] = r;
    t->c[t->n] = c;
    t->v[t->n] = v;
    t->n++;
    return WR_OK;
}

void wr__trip_free(wr__trip *t)
{
    free(t->r);
    free(t->c);
    free(t->v);
    memset(t, 0, sizeof *t);
}

/* Sort each column's entries by row and sum duplicates (in place). */
static void compress_columns(wr__csc *a)
{
    int c, q = 0;
    int start = 0;
    for (c = 0; c < a->n; c++) {
        int k, end = a->p[c + 1], col0 = q;
        /* insertion sort: columns hold a handful of entries */
        for (k = start + 1; k < end; k++) {
            int ri = a->i[k], j = k - 1;
            double xv = a->x[k];
            while (j >= start && a->i[j] > ri) {
                a->i[j + 1] = a->i[j];
                a->x[j + 1] = a->x[j];
                j--;
            }
            a->i[j + 1] = ri;
            a->x[j + 1] = xv;
        }
        for (k = start; k < end; k++) {
            if (q > col0 && a->i[q - 1] == a->i[k])
                a->x[q - 1] += a->x[k];
            else {
                a->i[q] = a->i[k];
                a->x[q] = a->x[k];
                q++;
            }
        }
        start = end;
        a->p[c + 1] = q;
    }
}

int wr__csc_from_trips(int n, int nt, const wr__trip *const *t, const double *scale,
                       wr__csc *out)
{
    size_t nnz = 0, k;
    int *fill = NULL, c, j;
    memset(out, 0, sizeof *out);
    for (j = 0; j < nt; j++)
        nnz += t[j]->n;
    out->n = n;
    out->p = calloc((size_t)n + 1, sizeof *out->p);
    out->i = malloc((nnz ? nnz : 1) * sizeof *out->i);
    out->x = malloc((nnz ? nnz : 1) * sizeof *out->x);
    fill = malloc(((size_t)n + 1) * sizeof *fill);
    if (!out->p || !out->i || !out->x || !fill) {
        free(fill);
        wr__csc_free(out);
        return WR_ENOMEM;
    }
    for (j = 0; j < nt; j++)
        for (k = 0; k < t[j]->n; k++)
            out->p[t[j]->c[k] + 1]++;
    for (c = 0; c < n; c++)
        out->p[c + 1] += out->p[c];
    memcpy(fill, out->p, ((size_t)n + 1) * sizeof *fill);
    for (j = 0; j < nt; j++)
        for (k = 0; k < t[j]->n; k++) {
            int q = fill[t[j]->c[k]]++;
            out->i[q] = t[j]->r[k];
            out->x[q] = scale[j] * t[j]->v[k];
        }
    free(fill);
    compress_columns(out);
    return WR_OK;
}

void wr__csc_free(wr__csc *a)
{
    free(a->p);
    free(a->i);
    free(a->x);
    memset(a, 0, sizeof *a);
}

void wr__csc_mul(const wr__csc *a, const double *x, double *y, int add)
{
    int c, k;
    if (!add)
        memset(y, 0, (size_t)a->n * sizeof *y);
    for (c = 0; c < a->n; c++) {
        double xc = x[c];
        if (xc == 0.0)
            continue;
        for (k = a->p[c]; k < a->p[c + 1]; k++)
            y[a->i[k]] += a->x[k] * xc;
    }
}

struct wr__klu {
    const wr__csc *a;
    wr__band *band; /* the solves when the reordered matrix is a narrow band */
    klu_common common;
    klu_symbolic *sym;
    klu_numeric *num;
};

wr__klu *wr__klu_create(const wr__csc *a, const char *what, wr_error *err)
{
    wr__klu *k = calloc(1, sizeof *k);
    if (!k) {
        wr__err(err, WR_ENOMEM, "out of memory factorising the %s", what);
        return NULL;
    }
    k->a = a;
    klu_defaults(&k->common);
    k->sym = klu_analyze(a->n, a->p, a->i, &k->common);
    if (k->sym)
        k->num = klu_factor(a->p, a->i, a->x, k->sym, &k->common);
    if (!k->num) {
        int st = k->common.status == KLU_OUT_OF_MEMORY ? WR_ENOMEM
                 : k->common.status == KLU_SINGULAR    ? WR_ESINGULAR
                                                       : WR_EINTERNAL;
        wr__err(err, st, "KLU could not factorise the %s (status %d%s)", what,
                k->common.status,
                st == WR_ESINGULAR ? ": singular, a stretch without static support?" : "");
        wr__klu_destroy(k);
        return NULL;
    }
    if (!klu_rcond(k->sym, k->num, &k->common) || !(k->common.rcond >= RCOND_MIN)) {
        wr__err(err, WR_ESINGULAR,
                "the %s is singular to working precision (KLU pivot ratio %.3g): a stretch "
                "without static support?", what, k->common.rcond);
        wr__klu_destroy(k);
        return NULL;
    }
    /* KLU has checked the matrix; a narrow band solves it faster (a
     * matrix that is not positive definite, or too wide, keeps KLU) */
    k->band = wr__band_create(a->n, a->p, a->i, a->x, BAND_MAX);
    return k;
}

void wr__klu_destroy(wr__klu *k)
{
    if (!k)
        return;
    wr__band_destroy(k->band);
    if (k->num)
        klu_free_numeric(&k->num, &k->common);
    if (k->sym)
        klu_free_symbolic(&k->sym, &k->common);
    free(k);
}

int wr__klu_solve(wr__klu *k, int nb, double *b)
{
    if (k->band) {
        wr__band_solve(k->band, nb, b);
        return 0;
    }
    return klu_solve(k->sym, k->num, k->a->n, nb, b, &k->common) ? 0 : -1;
}

int wr__klu_solve_to(wr__klu *k, const double *b, double *x)
{
    if (k->band) {
        wr__band_solve_to(k->band, b, x);
        return 0;
    }
    if (x != b)
        memcpy(x, b, (size_t)k->a->n * sizeof *x);
    return wr__klu_solve(k, 1, x);
}

size_t wr__klu_nnz(const wr__klu *k)
{
    return k->band ? wr__band_nnz(k->band) : (size_t)(k->num->lnz + k->num->unz);
}
