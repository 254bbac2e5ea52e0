/* kernel_product_blas.c — the product of kernel_product.h by BLAS DGEMM
 * (built when libwr has a BLAS, WR_HAVE_BLAS; see libwr/deps.mk).
 *
 * Seen column-major, the row-major out [rows][ldo] is O (ncol x rows) and
 * O += X_r Y_r - X_i Y_i with X = C (ncol x inner, ld ldc) and Y = A
 * (inner x rows, ld lda): two DGEMM calls per block.  The columns are cut
 * into blocks of a FIXED width that libwr's own workers take in turn as
 * they become free; each block is the same pair of calls whatever the
 * thread count and whichever worker runs it, so the results depend on
 * neither.  The BLAS must be safe to call from several
 * threads at once: libwr links Debian's serial BLIS (its memory broker
 * takes a mutex), never the serial OpenBLAS 0.3 without USE_LOCKING (whose
 * buffer pool races: wrong tables, intermittently).  libwr never touches a
 * BLAS's global settings (thread count, affinity).
 */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>

#include "timedomain/kernel_product.h"
#include "timedomain/kernel_queue.h"
#include "common/wr_common.h"

/* The Fortran BLAS interface (BLIS's BLAS layer, OpenBLAS, the reference BLAS). */
void dgemm_(const char *transa, const char *transb, const int *m, const int *n, const int *k,
            const double *alpha, const double *a, const int *lda, const double *b, const int *ldb,
            const double *beta, double *c, const int *ldc);

/* Column block width, from the product's shape alone (never the thread
 * count): a multiple of 32 near an eighth of the columns, so that two or
 * four workers get near-equal shares, and at least 128.  Wider blocks
 * pack the A panel fewer times: at 3 536 columns (the paper kernel) 448
 * runs the product 1.05 times one large DGEMM's time, 128 (the former
 * fixed width) 1.2 times.  Each element's sum runs over the inner index
 * in BLIS's order, which the width does not change here (train_checksums:
 * the same tables as at 128); another BLAS may round differently, as it
 * may for any width. */
static int block_width(int ncol)
{
    int w = (ncol + 7) / 8;
    w = (w + 31) / 32 * 32;
    return w < 128 ? 128 : w;
}

/* Block blk: its columns of out, the same pair of calls whoever runs it. */
static void do_block(const wr__product *pr, int blk)
{
    const double one = 1.0, minus = -1.0;
    int n = pr->rows, k = pr->inner, lda = (int)pr->lda, ldc = (int)pr->ldc, ldo = (int)pr->ldo;
    int bw = block_width(pr->ncol), c0 = blk * bw, m = (pr->ncol - c0 < bw) ? pr->ncol - c0 : bw;
    dgemm_("N", "N", &m, &n, &k, &one, pr->Cr + c0, &ldc, pr->Ar, &lda, &one, pr->out + c0, &ldo);
    dgemm_("N", "N", &m, &n, &k, &minus, pr->Ci + c0, &ldc, pr->Ai, &lda, &one, pr->out + c0, &ldo);
}

/* The blocks go to whichever worker is free (kernel_queue.h); which
 * worker does a block does not change its arithmetic. */
typedef struct blas_job {
    const wr__product *pr;
    wr__queue queue;
} blas_job;

static void task_blas(void *ctx, int w, int nw)
{
    blas_job *job = ctx;
    int blk;
    (void)w;
    (void)nw;
    while ((blk = wr__queue_next(&job->queue)) >= 0)
        do_block(job->pr, blk);
}

void wr__product_blas(int threads, const wr__product *pr)
{
    blas_job job;
    int bw;
    if (pr->rows < 1 || pr->ncol < 1 || pr->inner < 1)
        return;
    job.pr = pr;
    bw = block_width(pr->ncol);
    threads = wr__queue_init(&job.queue, (pr->ncol + bw - 1) / bw, threads);
    wr__parallel(threads, task_blas, &job);
    wr__queue_destroy(&job.queue);
}
