/* kernel_waves.c — the Bloch data of a kernel's frequency grid, computed
 * once for every speed (see wr_kernel.h, wr_kernel_waves).
 *
 * A kernel's frequencies depend on its grid (the memory's automatic period,
 * f_max, alpha) and its phase positions p * step on the step: neither on
 * the speed.  So R_j(p), S_j(q), lambda_j at each frequency and at 0+ are
 * the same for every speed, and these are the very calls of
 * wr_kernel_create (wr__periodic_bloch_at, on the same positions, with a
 * solver whose result does not depend on its history): a kernel built from
 * them is bit-identical to one built alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "timedomain/kernel_queue.h"
#include "timedomain/kernel_waves.h"
#include "receptance/periodic_internal.h"
#include "track/track_internal.h"

/* Shared state of the computation. */
typedef struct wbuild {
    wr_kernel_waves *w;
    wr__inversion inv;
    double *pos;           /* [P] p * step */
    wr_periodic **solvers; /* one per worker */
    int *status;           /* per worker: first error met */
    int threads;
    wr__queue queue;
} wbuild;

/* Worker: the frequencies it takes from the queue. */
static void task_all_waves(void *ctx, int wk, int nw)
{
    wbuild *b = ctx;
    wr_kernel_waves *w = b->w;
    int i;
    (void)nw;
    while ((i = wr__queue_next(&b->queue)) >= 0) {
        size_t f = (size_t)i;
        int st = wr__periodic_bloch_at(b->solvers[wk], wr__inversion_omega(&b->inv, f), (size_t)w->P,
                                       b->pos, w->R + f * w->P, w->S + f * w->P, w->lam[f]);
        if (st) { /* stop: a later success would clear the solver's message */
            b->status[wk] = st;
            break;
        }
    }
}

/* Sizes in double before allocating: refuse over 2 GiB (a size_t of a
 * 32-bit build holds it). */
static int allocate(wr_kernel_waves *w, wbuild *b, wr_error *err)
{
    double bytes = (double)w->N * w->P * 2.0 * sizeof(wr_cplx[2]) + (double)w->N * sizeof(wr_cplx[2]) +
                   (double)w->P * (2.0 * sizeof(wr_cplx[2]) + sizeof(double));
    if (!(bytes <= 2147483648.0))
        return wr__err(err, WR_ENOMEM,
                       "%zu frequencies x %d phases need %.3g GB of waves (over 2 GiB): use "
                       "wr_kernel_create", w->N, w->P, bytes * 1e-9);
    w->bytes = (size_t)bytes;
    w->R = malloc(w->N * w->P * sizeof *w->R);
    w->S = malloc(w->N * w->P * sizeof *w->S);
    w->lam = malloc(w->N * sizeof *w->lam);
    w->R0 = malloc((size_t)w->P * sizeof *w->R0);
    w->S0 = malloc((size_t)w->P * sizeof *w->S0);
    b->pos = malloc((size_t)w->P * sizeof *b->pos);
    b->solvers = calloc((size_t)b->threads, sizeof *b->solvers);
    b->status = calloc((size_t)b->threads, sizeof *b->status);
    if (!w->R || !w->S || !w->lam || !w->R0 || !w->S0 || !b->pos || !b->solvers || !b->status)
        return wr__err(err, WR_ENOMEM, "out of memory for the waves of %zu frequencies x %d phases",
                       w->N, w->P);
    return WR_OK;
}

/* Every frequency on the workers, then omega -> 0+ (as kernel.c does it:
 * on the first worker's solver, after the grid). */
static int compute(wbuild *b, wr_error *err)
{
    wr_kernel_waves *w = b->w;
    int k, st;
    for (k = 0; k < w->P; k++)
        b->pos[k] = k * w->step;
    for (k = 0; k < b->threads; k++)
        if (!(b->solvers[k] = wr_periodic_create(w->track, err)))
            return err ? err->status : WR_ENOMEM;
    wr__parallel(wr__queue_init(&b->queue, (int)w->N, b->threads), task_all_waves, b);
    wr__queue_destroy(&b->queue);
    for (k = 0; k < b->threads; k++)
        if (b->status[k])
            return wr__err(err, b->status[k], "%s", wr_periodic_errmsg(b->solvers[k]));
    if ((st = wr__periodic_bloch_at(b->solvers[0], WR__OMEGA_0PLUS, (size_t)w->P, b->pos, w->R0,
                                    w->S0, w->lam0)))
        return wr__err(err, st, "%s", wr_periodic_errmsg(b->solvers[0]));
    if (wr_track_critical_speed(w->track, &w->v_cr, NULL, NULL))
        w->v_cr = 0.0; /* unknown, as wr_kernel_create records it */
    return WR_OK;
}

wr_kernel_waves *wr_kernel_waves_create(const wr_track *track, const wr_kernel_config *cfg,
                                        wr_error *err)
{
    wr_kernel_waves *w;
    wbuild b;
    int P = 0, st, k;
    double step = 0;
    if (wr__kernel_check(track, cfg, err, &P, &step))
        return NULL;
    if (!(w = calloc(1, sizeof *w))) {
        wr__err(err, WR_ENOMEM, "out of memory");
        return NULL;
    }
    memset(&b, 0, sizeof b);
    w->track = track;
    w->P = P;
    w->step = step;
    w->grid = wr__grid_for_memory(&cfg->grid, cfg->memory);
    wr__inversion_init(&b.inv, &track->cfg.rail, &w->grid);
    w->N = b.inv.N;
    b.w = w;
    b.threads = cfg->threads;
    if (!(st = allocate(w, &b, err)) && !(st = compute(&b, err)))
        wr__err(err, WR_OK, "%s", "");
    if (b.solvers)
        for (k = 0; k < b.threads; k++)
            wr_periodic_destroy(b.solvers[k]);
    free(b.solvers);
    free(b.status);
    free(b.pos);
    if (st) {
        wr_kernel_waves_destroy(w);
        return NULL;
    }
    return w;
}

void wr_kernel_waves_destroy(wr_kernel_waves *w)
{
    if (!w)
        return;
    free(w->R);
    free(w->S);
    free(w->lam);
    free(w->R0);
    free(w->S0);
    free(w);
}

size_t wr_kernel_waves_bytes(const wr_kernel_waves *w) { return w ? w->bytes : 0; }

int wr__kernel_waves_match(const wr_kernel_waves *w, const wr_track *track,
                           const wr_kernel_config *cfg, int P, double step, wr_error *err)
{
    wr_grid_config g = wr__grid_for_memory(&cfg->grid, cfg->memory);
    if (track != w->track)
        return wr__err(err, WR_EINVAL, "track: not the track handle the waves were computed for");
    /* the step used is bay / P: one phase count, one step */
    if (P != w->P)
        return wr__err(err, WR_EINVAL, "step = %g m (%d phases per bay): the waves were computed "
                       "for step = %g m (%d phases)", step, P, w->step, w->P);
    if (g.period != w->grid.period)
        return wr__err(err, WR_EINVAL, "grid.period = %g s (memory = %g s, grid.period = %g given): "
                       "the waves were computed for grid.period = %g s", g.period, cfg->memory,
                       cfg->grid.period, w->grid.period);
    if (g.f_max != w->grid.f_max)
        return wr__err(err, WR_EINVAL, "grid.f_max = %g Hz: the waves were computed for grid.f_max "
                       "= %g Hz", g.f_max, w->grid.f_max);
    if (g.alpha != w->grid.alpha)
        return wr__err(err, WR_EINVAL, "grid.alpha = %g 1/s: the waves were computed for grid.alpha "
                       "= %g 1/s", g.alpha, w->grid.alpha);
    return WR_OK;
}
