/* stretch_rows.h — private: the predictor's one matrix product of the
 * time-domain stretch, M y + sum_g Kg[g] rsum_g, as the rows of the
 * matrices side by side (stretch_rows.c).  A rail's rows come in pairs
 * (w and theta of a node) with the same six columns in each matrix, the
 * coupling to the node before the transpose of that node's own: such a
 * pair is kept as 16 numbers (its diagonal and forward blocks of K and
 * M, the backward ones read from the node before), no column indices;
 * other rows as compressed rows.  The products are summed as a row of
 * compressed rows would sum them (column order, two alternating sums):
 * bit for bit the same y. */
#ifndef WR_STRETCH_ROWS_H
#define WR_STRETCH_ROWS_H

#include "stretch/stretch_sparse.h"

/* Unit u: rows row[u] (and row[u] + 1 unless kind[u] is ROWS_SINGLE);
 * ROWS_SINGLE / ROWS_PAIR: the columns i[p[u] .. p[u+1]-1] and the
 * coefficients from x[c[u]] (a pair's interleaved, row r then r + 1 per
 * column); ROWS_NODE: i[p[u]] and i[p[u]+1] the first columns of the two
 * runs of six, i[p[u]+2] where the backward blocks are (a record), the
 * record from x[c[u]]. */
typedef struct wr__rows {
    int n, n_units;
    int *row, *p, *c, *i;
    unsigned char *kind;
    double *x;
} wr__rows;

/* Row r of the symmetric matrices m[0 .. nm-1] side by side (NULL: none):
 * the columns index a vector of nm n values, m[k]'s part at k n; y =
 * sum_k m[k] x_k in one pass over the rows (wr__rows_mul).  WR_OK or
 * WR_ENOMEM. */
int wr__rows_side_by_side(int n, int nm, const wr__csc *const *m, wr__rows *out);
void wr__rows_free(wr__rows *a);
/* y = A x - z (z NULL: y = A x), overwriting y. */
void wr__rows_mul(const wr__rows *a, const double *x, const double *z, double *y);

#endif
