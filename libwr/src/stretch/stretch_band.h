/* stretch_band.h — private: a symmetric positive definite sparse matrix
 * of the stretch, reordered to a narrow band (Cuthill-McKee: a rail is a
 * line of nodes, so its dofs in the order of a breadth-first walk from the
 * first one couple only to a few neighbours) and factorised by banded
 * Cholesky.  The per-step solve is then two contiguous passes of about
 * n (w + 1) multiply-adds, w the half bandwidth: several times cheaper than
 * a general sparse LU's solve on the same matrix. */
#ifndef WR_STRETCH_BAND_H
#define WR_STRETCH_BAND_H

#include <stddef.h>

typedef struct wr__band wr__band;

/* Reorder and factorise the symmetric matrix of order n in compressed
 * columns (p, i, x; both triangles stored).  NULL when its half bandwidth
 * after reordering exceeds max_width, it is not positive definite, or
 * memory runs out: the caller then keeps its general solver. */
wr__band *wr__band_create(int n, const int *p, const int *i, const double *x, int max_width);
void wr__band_destroy(wr__band *b);
/* Solve in place for nb right-hand sides of length n. */
void wr__band_solve(wr__band *b, int nb, double *rhs);
/* Solve for one right-hand side rhs into x (x may be rhs). */
void wr__band_solve_to(wr__band *b, const double *rhs, double *x);
/* Half bandwidth and stored entries of the factor. */
int wr__band_width(const wr__band *b);
size_t wr__band_nnz(const wr__band *b);

#endif
