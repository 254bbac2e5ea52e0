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

typedef struct wr__klu wr__klu;
/* Analyse and factorise A (kept by reference: A must outlive the
 * factorisation).  NULL with *err: WR_ESINGULAR, WR_ENOMEM, WR_EINTERNAL;
 * `what` names the matrix in the message. */
wr__klu *wr__klu_create(const wr__csc *a, const char *what, wr_error *err);
void wr__klu_destroy(wr__klu *k);
/* Solve in place for nb right-hand sides; 0 or -1. */
int wr__klu_solve(wr__klu *k, int nb, double *b);
/* Solve for one right-hand side b into x (x may be b); 0 or -1. */
int wr__klu_solve_to(wr__klu *k, const double *b, double *x);
/* Nonzeros of L + U. */
size_t wr__klu_nnz(const wr__klu *k);

#endif
