/* stretch_sparse.h — private: real sparse matrices of the time-domain
 * stretch (stretch_sparse.c, the only stretch file that knows KLU):
 * assembled from triplets into compressed columns (duplicates summed),
 * multiplied, and the one constant effective matrix factorised by KLU. */
#ifndef WR_STRETCH_SPARSE_H
#define WR_STRETCH_SPARSE_H

#include "common/wr_common.h"

/* Triplets (row, column, value), grown as needed at create. */
typedef struct wr__trip {
    size_t n, cap;
    int *r, *c;
    double *v;
} wr__trip;

/* Compressed-column matrix of order n. */
typedef struct wr__csc {
    int n;
    int *p, *i;
    double *x;
} wr__csc;

/* Add v at (r, c); WR_OK or WR_ENOMEM.  v = 0 is skipped. */
int wr__trip_add(wr__trip *t, int r, int c, double v);
void wr__trip_free(wr__trip *t);

/* The n x n matrix of the triplets of every t[k] times scale[k] (k < nt),
 * on the union pattern.  WR_OK or WR_ENOMEM. */
int wr__csc_from_trips(int n, int nt, const wr__trip *const *t, const double *scale,
                       wr__csc *out);
void wr__csc_free(wr__csc *a);
/* y = A x (overwrite) or y += A x (add != 0). */
void wr__csc_mul(const wr__csc *a, const double *x, double *y, int add);

/* Rows of a matrix for y = A x, consecutive rows with the same columns
 * taken as a pair: one pass over their shared columns (each x read once
 * for both rows, their coefficients interleaved).  Unit u holds row
 * row[u] (and row[u] + 1 when c[u+1] - c[u] = 2 (p[u+1] - p[u])), the
 * columns i[p[u] .. p[u+1]-1] and the coefficients from x[c[u]]. */
typedef struct wr__rows {
    int n, n_units;
    int *row, *p, *c, *i;
    double *x;
} wr__rows;

/* Row r of the symmetric matrices m[0 .. nm-1] side by side (NULL: none):
 * out (columns into a vector of nm n values, m[k]'s part at k n) gives
 * sum_k m[k] x_k in one pass over the rows (wr__rows_mul).  WR_OK or
 * WR_ENOMEM. */
int wr__rows_side_by_side(int n, int nm, const wr__csc *const *m, wr__rows *out);
void wr__rows_free(wr__rows *a);
/* y = A x - z (z NULL: y = A x), overwriting y; each row's products
 * summed in column order in two alternating sums, then the two added. */
void wr__rows_mul(const wr__rows *a, const double *x, const double *z, double *y);

typedef struct wr__klu wr__klu;
/* Analyse and factorise A (kept by reference: A must outlive the
 * factorisation).  NULL with *err: WR_ESINGULAR, WR_ENOMEM, WR_EINTERNAL;
 * `what` names the matrix in the message. */
wr__klu *wr__klu_create(const wr__csc *a, const char *what, wr_error *err);
void wr__klu_destroy(wr__klu *k);
/* Solve in place for nb right-hand sides; 0 or -1. */
int wr__klu_solve(wr__klu *k, int nb, double *b);
/* Nonzeros of L + U. */
size_t wr__klu_nnz(const wr__klu *k);

#endif
