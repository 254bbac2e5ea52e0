/* kernel.c — the moving-wheel kernel table K[p][k] (see wr_kernel.h).
 *
 * K[p][k] = (dw/pi) sum_f Re[G(x_p, x_p - k s, w_f) Phi_k(w_f)] + corrections,
 * s = V dt the travel per step, Phi_k the hat transform.  With the receiver
 * at phase p and the source at grid index m = p - k = q - n P (phase q,
 * n >= 0 cells behind), the Bloch form G = sum_j R_j(p) S_j(q) lambda_j^n and
 * Phi_k = hat(w) e^{i w (p - q + n P) dt} make the frequency sum a real
 * matrix product over (frequency, wave):
 *     out[p][(q, n)] = sum_r Re[A[p][r] C[r][(q, n)]],
 *     A[p][r] = (dw/pi) hat(w) R_j(p) e^{i w p dt},
 *     C[r][(q, n)] = S_j(q) e^{-i w q dt} (lambda_j e^{i w P dt})^n,
 * done in chunks of frequencies by kernel_product.c (built-in or BLAS; each
 * sum runs in the same order whatever the thread count: bit-identical).
 * k = 0 uses the causal half hat instead.  Then, per (p, k):
 *   + tail: exact minus grid sum of the closed-form shear-wave tail (beyond
 *     f_max G is its tail), a function of k only;
 *   + head: Im G(x_p, x_p - k s, 0+) times (exact minus grid sum) of the unit
 *     head, which removes the aliasing of the hysteretic 1/t tail;
 *   + creep (tracks whose laws are all causal): the static deflection the
 *     memory leaves out, spread over the lags (kernel_creep.h).
 * The grid, the period rule and both corrections are the inversion module's
 * (inversion.h), shared with green.c.  Fine steps (kernel_phase.h): the
 * product only for the exact rows (gathered rows of A) and for the exact
 * sources (gathered columns of C), the rest interpolated in phase.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "timedomain/inversion.h"
#include "timedomain/kernel_creep.h"
#include "timedomain/kernel_phase.h"
#include "timedomain/kernel_product.h"
#include "timedomain/kernel_queue.h"
#include "timedomain/kernel_waves.h"
#include "receptance/periodic_internal.h"
#include "track/track_internal.h"

struct wr_kernel {
    wr_kernel_config cfg;
    int P, M;
    double dt;
    double v_cr;   /* the track's critical speed, m/s; 0: unknown (custom table) */
    double *table; /* [P][M+1] */
};

void wr_kernel_config_init(wr_kernel_config *cfg)
{
    if (!cfg)
        return;
    memset(cfg, 0, sizeof *cfg);
    cfg->speed = 60.0;
    cfg->step = 0.002;
    cfg->memory = 0.1;
    cfg->adjust_step = 0;
    cfg->threads = 2;
    wr_grid_config_init(&cfg->grid);
    cfg->grid.period = 0.0; /* auto: wr_kernel_auto_period(memory) */
    cfg->grid.f_max = 15000.0;
    cfg->phase_spacing = 0.0; /* automatic: exact up to WR_KERNEL_EXACT_PHASES rows, else 2 mm */
    cfg->builtin_product = 0;
}

/* What a frequency's factor rows share (computed once per frequency, by
 * the worker that takes it, not once per block of rows). */
typedef struct freq_weights {
    double hat;           /* dw/pi times the hat's transform */
    wr_cplx half;         /* dw/pi times the half hat's transform */
    wr_cplx L[2];         /* lambda_j e^{i w P dt}: one cell further */
} freq_weights;

/* Shared state of one build. */
typedef struct build {
    const wr_track *track;
    int P, M, nmax, ncol, threads;
    int chunk;            /* frequencies per chunk (wr__product_chunk) */
    int impl;             /* product implementation (kernel_product.h) */
    int interp;           /* fine steps: ph holds the plan */
    wr__phases ph;
    int necol;            /* exact-source columns ne (nmax + 1) */
    double *Acr, *Aci;    /* [nc][2*chunk] exact rows of A (interp) */
    double *Cer, *Cei;    /* [2*chunk][necol] exact-source columns of C (interp) */
    double *oute;         /* [P][necol] accumulated (interp) */
    wr__inversion inv;    /* grid and tail constants */
    double dt, step;
    double *pos;          /* phase positions p * step */
    const wr_kernel_waves *waves; /* precomputed Bloch data (NULL: computed per chunk) */
    /* per chunk */
    size_t f0, nf;        /* first frequency and count in the chunk */
    const wr_cplx (*R)[2]; /* [chunk*P][2] receiver factors (Rown or the waves') */
    const wr_cplx (*S)[2]; /* [chunk*P][2] source factors */
    const wr_cplx (*lam)[2]; /* [chunk][2] */
    wr_cplx (*Rown)[2], (*Sown)[2], (*lamown)[2]; /* the build's own, without waves */
    freq_weights *fw;     /* [chunk] the frequency's hat weights and lambda e^{i w P dt} */
    double *Ar, *Ai;      /* [P][2*chunk] */
    double *Cr, *Ci;      /* [2*chunk][ncol] */
    double *out;          /* [P][ncol] accumulated ([nc][ncol] when interp) */
    double *k0;           /* [P] half-hat column */
    int creep;            /* causal track: creep correction (kernel_creep.h) */
    double *cgrid;        /* [P] grid sums of the frozen-source window */
    wr_cplx *cg0;         /* [P] G(x_p, x_p - M s, 0+) */
    double *cfix;         /* [P] the correction C_p */
    wr_periodic **solvers; /* one per worker */
    int *status;          /* per worker: first error met */
    wr__queue queue;      /* the parallel step's items (kernel_queue.h) */
} build;

static double omega_of(const build *b, size_t f) { return wr__inversion_omega(&b->inv, f); }

/* Frequency i's weights (the same expressions as each block of rows once
 * evaluated for itself: the same bits). */
static void frequency_weights(build *b, int i, double om)
{
    double wgt = b->inv.dw / WR_PI;
    freq_weights *fw = &b->fw[i];
    int j;
    fw->hat = wgt * wr__hat_ft(om, b->dt);
    fw->half = wgt * wr__halfhat_ft(om, b->dt);
    for (j = 0; j < 2; j++)
        fw->L[j] = b->lam[i][j] * cexp(I * (om * b->P * b->dt));
}

/* Worker: Bloch separable data for the chunk's frequencies, each taken
 * from the queue (the solver's result does not depend on which worker's
 * solver computes it: tables identical on any thread count). */
static void task_waves(void *ctx, int w, int nw)
{
    build *b = ctx;
    int i;
    (void)nw;
    while ((i = wr__queue_next(&b->queue)) >= 0) {
        double om = omega_of(b, b->f0 + (size_t)i);
        int st = wr__periodic_bloch_at(b->solvers[w], om, (size_t)b->P, b->pos,
                                       b->Rown + (size_t)i * b->P, b->Sown + (size_t)i * b->P,
                                       b->lamown[i]);
        if (st) {
            /* stop here: a later success on this solver would clear its
             * message, which create reports */
            b->status[w] = st;
            break;
        }
        frequency_weights(b, i, om);
    }
}

/* The frozen-source window sum of rows lo..hi-1 at frequency i of the
 * chunk: G(x_p, x_p - M s) W(w) (kernel_creep.h).  Each row's sum runs over
 * the frequencies in order, whatever the worker: bit-identical. */
static void creep_rows(build *b, size_t i, double om, int lo, int hi)
{
    int P = b->P, p, j, n;
    wr_cplx W = b->inv.dw / WR_PI * wr__creep_window(om, b->dt, b->M);
    for (p = lo; p < hi; p++) {
        int m = p - b->M, q = ((m % P) + P) % P, nc = (q - m) / P;
        wr_cplx G = 0;
        for (j = 0; j < 2; j++) {
            wr_cplx v = b->R[i * P + p][j] * b->S[i * P + q][j];
            for (n = 0; n < nc; n++)
                v *= b->lam[i][j];
            G += v;
        }
        b->cgrid[p] += creal(G * W);
    }
}

/* Rows of A (and the half-hat column k = 0) for rows p in [lo, hi), and
 * the columns of C for source phases q in the same range (all n of each
 * q).  e^{-i w q dt} is the conjugate of e^{i w q dt}, bit for bit (cos
 * even, sin odd): one cexp serves both. */
static void factor_rows(build *b, int lo, int hi)
{
    int P = b->P, ncol = b->ncol, R2 = 2 * (int)b->nf, q, n;
    size_t i;
    for (i = 0; i < b->nf; i++) {
        double om = omega_of(b, b->f0 + i), hat = b->fw[i].hat;
        wr_cplx half = b->fw[i].half;
        const wr_cplx *L = b->fw[i].L;
        int j;
        for (q = lo; q < hi; q++) {
            wr_cplx ep = cexp(I * (om * q * b->dt)), eq = conj(ep), e = ep * hat, gpp = 0;
            for (j = 0; j < 2; j++) {
                double *cr = b->Cr + (size_t)(2 * i + j) * ncol, *ci = b->Ci + (size_t)(2 * i + j) * ncol;
                wr_cplx v = b->S[i * P + q][j] * eq, a = b->R[i * P + q][j] * e;
                for (n = 0; n <= b->nmax; n++) {
                    cr[q + n * P] = creal(v);
                    ci[q + n * P] = cimag(v);
                    v *= L[j];
                }
                b->Ar[(size_t)q * R2 + 2 * i + j] = creal(a);
                b->Ai[(size_t)q * R2 + 2 * i + j] = cimag(a);
                gpp += b->R[i * P + q][j] * b->S[i * P + q][j];
            }
            b->k0[q] += creal(gpp * half);
        }
        if (b->creep)
            creep_rows(b, i, om, lo, hi);
    }
}

/* Worker: blocks of FACTOR_ROWS rows from the queue (each row's sums over
 * the frequencies run in order in one block: bit-identical). */
#define FACTOR_ROWS 8
static void task_factors(void *ctx, int w, int nw)
{
    build *b = ctx;
    int blk;
    (void)w;
    (void)nw;
    while ((blk = wr__queue_next(&b->queue)) >= 0) {
        int lo = blk * FACTOR_ROWS, hi = lo + FACTOR_ROWS < b->P ? lo + FACTOR_ROWS : b->P;
        factor_rows(b, lo, hi);
    }
}

/* Worker: tail and head corrections per lag k (functions of k only), for
 * the lag range of this worker. */
typedef struct lagwork {
    build *b;
    double *tail; /* exact - grid, [M+1] */
    double *head; /* exact - grid, [M+1] */
    double *table; /* the kernel's, [P][M+1] */
} lagwork;

static void task_lags(void *ctx, int w, int nw)
{
    lagwork *lw = ctx;
    build *b = lw->b;
    int k_lo = (int)((long)(b->M + 1) * w / nw), k_hi = (int)((long)(b->M + 1) * (w + 1) / nw);
    wr__inversion_lag_corrections(&b->inv, b->dt, b->step, k_lo, k_hi, lw->tail, lw->head);
}

/* out [rows][ncol] += the chunk's product of A rows [rows][2 nf] and C
 * columns [2 nf][ncol]. */
static void product(const build *b, int rows, const double *Ar, const double *Ai, int ncol,
                    const double *Cr, const double *Ci, double *out)
{
    wr__product pr;
    pr.rows = rows;
    pr.ncol = ncol;
    pr.inner = 2 * (int)b->nf;
    pr.Ar = Ar;
    pr.Ai = Ai;
    pr.Cr = Cr;
    pr.Ci = Ci;
    pr.out = out;
    pr.lda = (size_t)pr.inner;
    pr.ldc = (size_t)ncol;
    pr.ldo = (size_t)ncol;
    wr__product_run(b->impl, b->threads, &pr);
}

/* The chunk's product: every row against every source column, or, for
 * fine steps, the exact rows against every source column and every row
 * against the exact sources' columns (gathered copies of A and C). */
static void product_chunk(build *b)
{
    int R2 = 2 * (int)b->nf, i, r, e, n;
    if (!b->interp) {
        product(b, b->P, b->Ar, b->Ai, b->ncol, b->Cr, b->Ci, b->out);
        return;
    }
    for (i = 0; i < b->ph.nc; i++)
        for (r = 0; r < R2; r++) {
            b->Acr[(size_t)i * R2 + r] = b->Ar[(size_t)b->ph.crow[i] * R2 + r];
            b->Aci[(size_t)i * R2 + r] = b->Ai[(size_t)b->ph.crow[i] * R2 + r];
        }
    for (r = 0; r < R2; r++)
        for (e = 0; e < b->ph.ne; e++)
            for (n = 0; n <= b->nmax; n++) {
                size_t to = (size_t)r * b->necol + (size_t)e * (b->nmax + 1) + n;
                size_t from = (size_t)r * b->ncol + b->ph.esrc[e] + (size_t)b->P * n;
                b->Cer[to] = b->Cr[from];
                b->Cei[to] = b->Ci[from];
            }
    product(b, b->ph.nc, b->Acr, b->Aci, b->ncol, b->Cr, b->Ci, b->out);
    if (b->necol > 0)
        product(b, b->P, b->Ar, b->Ai, b->necol, b->Cer, b->Cei, b->oute);
}

/* Worker (fine steps): the interpolated grid sums for its lags k >= 1. */
typedef struct fillwork {
    build *b;
    double *table;
    int *status;
} fillwork;

static void task_fill(void *ctx, int w, int nw)
{
    fillwork *fw = ctx;
    build *b = fw->b;
    int k_lo = 1 + (int)((long)b->M * w / nw), k_hi = 1 + (int)((long)b->M * (w + 1) / nw);
    fw->status[w] = wr__phases_fill(&b->ph, b->nmax, b->out, (size_t)b->ncol, b->oute,
                                    (size_t)b->necol, fw->table, (size_t)b->M + 1, k_lo, k_hi);
}

/* Worker: the table's rows p of this worker, grid sum + tail + head.  The
 * grid sum is K[p][0]'s half hat at k = 0, else the product's entry (every
 * row exact) or the interpolated value already in the table (fine steps). */
static void task_assemble(void *ctx, int w, int nw)
{
    lagwork *lw = ctx;
    build *b = lw->b;
    int P = b->P, i, k;
    int lo = (int)((long)P * w / nw), hi = (int)((long)P * (w + 1) / nw);
    const wr_cplx (*lpow)[2] = (const wr_cplx (*)[2])b->Cr;
    for (i = lo; i < hi; i++) {
        double *row = lw->table + (size_t)i * (b->M + 1);
        for (k = 0; k <= b->M; k++) {
            int m = i - k, q = ((m % P) + P) % P, n = (q - m) / P;
            wr_cplx g0 = 0;
            int j;
            double grid;
            for (j = 0; j < 2; j++)
                g0 += b->R[i][j] * b->S[q][j] * lpow[n][j];
            if (k == 0)
                grid = b->k0[i];
            else if (b->interp)
                grid = row[k];
            else
                grid = b->out[(size_t)i * b->ncol + q + (size_t)P * n];
            row[k] = grid + lw->tail[k] + cimag(g0) * lw->head[k];
        }
    }
}

/* Rows computed exactly: all P, or about bay / spacing (+ the attachments'). */
static double spacing_of(const wr_kernel_config *cfg, double P, double step)
{
    if (cfg->phase_spacing > 0)
        return cfg->phase_spacing;
    return P <= WR_KERNEL_EXACT_PHASES ? 0.0 : fmax(0.002, step);
}

/* (P in double: check_config asks before P is known to fit an int) */
static int interpolates(const wr_kernel_config *cfg, double P, double step)
{
    double sp = spacing_of(cfg, P, step);
    return sp > 0 && ceil(P * step / sp - 1e-9) < P;
}

int wr__kernel_check(const wr_track *t, const wr_kernel_config *cfg, wr_error *err, int *P_out,
                     double *step_out)
{
    char msg[WR_ERRMSG_SIZE];
    double P, bay;
    int st;
    if (!t)
        return wr__err(err, WR_EINVAL, "track is NULL");
    if (!cfg)
        return wr__err(err, WR_EINVAL, "kernel config is NULL");
    bay = t->cfg.bay;
    if (t->cfg.n_attachments == 0)
        return wr__err(err, WR_EINVAL,
                       "the track has no support (no attachments): a free rail's static "
                       "receptance is infinite, so a moving wheel has no equilibrium on it");
    if (!wr__finite(cfg->speed) || cfg->speed <= 0 || cfg->speed > WR_SPEED_MAX)
        return wr__err(err, WR_EINVAL, "speed = %g m/s: must be in (0, %g] m/s (WR_SPEED_MAX)",
                       cfg->speed, WR_SPEED_MAX);
    if (!wr__finite(cfg->step) || cfg->step <= 0 || cfg->step > bay)
        return wr__err(err, WR_EINVAL, "step = %g m: must be in (0, bay = %g]", cfg->step, bay);
    if (!wr__finite(cfg->memory) || cfg->memory <= 0 || cfg->memory > WR_MEMORY_MAX)
        return wr__err(err, WR_EINVAL, "memory = %g s: must be in (0, %g] s (WR_MEMORY_MAX)",
                       cfg->memory, WR_MEMORY_MAX);
    if (cfg->threads < 1 || cfg->threads > 64)
        return wr__err(err, WR_EINVAL, "threads = %d: must be in [1, 64]", cfg->threads);
    if (!wr__finite(cfg->phase_spacing) || cfg->phase_spacing < 0 || cfg->phase_spacing > bay / 8)
        return wr__err(err, WR_EINVAL,
                       "phase_spacing = %g m: must be 0 (automatic) or in (0, bay / 8 = %g m]",
                       cfg->phase_spacing, bay / 8);
    {
        wr_grid_config grid = wr__grid_for_memory(&cfg->grid, cfg->memory);
        if ((st = wr__grid_check(&grid, msg)))
            return wr__err(err, st, "%s", msg);
        /* aliasing: g~(t) = g(t) - g(t + T) - g(t - T): T must exceed the memory */
        if (grid.period < cfg->memory)
            return wr__err(err, WR_EINVAL,
                           "grid.period = %g s is shorter than memory = %g s: the table would alias "
                           "(use 0 for the automatic %g s)", grid.period, cfg->memory,
                           wr_kernel_auto_period(cfg->memory));
    }
    P = bay / cfg->step;
    if (fabs(P - floor(P + 0.5)) > 1e-9 * P) {
        if (!cfg->adjust_step)
            return wr__err(err, WR_EINVAL,
                           "step = %g m does not divide bay = %g m (%.6f steps per bay); use a "
                           "divisor such as %.10g m or set adjust_step",
                           cfg->step, bay, P, bay / floor(P + 0.5));
    }
    P = fmax(1.0, floor(P + 0.5));
    {
        /* Sizes in double before any integer conversion: the table holds
         * P (M + 1) values and the build's work arrays P (M + 2 P) or so
         * (ncol = P (nmax + 1) source columns per phase). */
        double dt = bay / P / cfg->speed, M = ceil(cfg->memory / dt);
        double ncol = P * (floor((P - 1 + M) / P) + 1), rows = P;
        if (interpolates(cfg, P, bay / P)) /* the exact rows, the attachments' included */
            rows = ceil(bay / spacing_of(cfg, P, bay / P) - 1e-9) + 2.0 * t->cfg.n_attachments;
        if (!(dt > 0 && dt <= 1.0)) /* e.g. a subnormal speed: dt = inf */
            return wr__err(err, WR_EINVAL,
                           "speed = %g m/s, step = %g m: the time step dt = step / speed = %g s "
                           "must be in (0, 1] s", cfg->speed, bay / P, dt);
        if (!(M * P * 8.0 <= 2147483648.0) || !(M <= 1e8))
            return wr__err(err, WR_ENOMEM,
                           "memory = %g s at dt = %g s needs a %g x %g table (over 2 GiB)", cfg->memory,
                           dt, P, M + 1);
        if (!(fmin(rows, P) * ncol * 8.0 <= 2147483648.0))
            return wr__err(err, WR_ENOMEM,
                           "step = %g m: %g exact phases per bay need %g x %g work arrays (over 2 "
                           "GiB); use a longer step or phase_spacing", bay / P, fmin(rows, P),
                           fmin(rows, P), ncol);
    }
    *P_out = (int)P;
    *step_out = bay / P;
    return WR_OK;
}

/* ------------------------------------------------------------ create steps */

static void set_scalars(build *b, const wr_track *track, const wr_kernel_config *cfg, int P,
                        double step)
{
    wr_grid_config grid = wr__grid_for_memory(&cfg->grid, cfg->memory);
    b->track = track;
    b->P = P;
    b->step = step;
    b->dt = step / cfg->speed;
    b->M = (int)ceil(cfg->memory / b->dt);
    b->nmax = (P - 1 + b->M) / P;
    b->ncol = P * (b->nmax + 1);
    wr__inversion_init(&b->inv, &track->cfg.rail, &grid);
    b->threads = cfg->threads;
    b->impl = cfg->builtin_product ? WR__PRODUCT_BUILTIN : WR__PRODUCT_AUTO;
    b->chunk = wr__product_chunk(b->impl);
    b->interp = interpolates(cfg, P, step);
    b->creep = wr__track_is_causal(track);
}

/* Fine steps: the plan of exact rows and sources and its arrays (the
 * exact-source arrays get one element more: a track without attachments
 * has no exact sources). */
static int allocate_interp(build *b, const wr_kernel_config *cfg)
{
    int P = b->P;
    if (!b->interp)
        return WR_OK;
    if (wr__phases_plan(&b->ph, P, b->step, spacing_of(cfg, P, b->step), &b->track->cfg))
        return WR_ENOMEM;
    b->necol = b->ph.ne * (b->nmax + 1);
    b->Acr = malloc((size_t)b->ph.nc * 2 * b->chunk * sizeof(double));
    b->Aci = malloc((size_t)b->ph.nc * 2 * b->chunk * sizeof(double));
    b->Cer = malloc(((size_t)2 * b->chunk * b->necol + 1) * sizeof(double));
    b->Cei = malloc(((size_t)2 * b->chunk * b->necol + 1) * sizeof(double));
    b->oute = calloc((size_t)P * b->necol + 1, sizeof(double));
    return (b->Acr && b->Aci && b->Cer && b->Cei && b->oute) ? WR_OK : WR_ENOMEM;
}

/* The build's work arrays, the lag work and the table. */
static int allocate(build *b, lagwork *lw, wr_kernel *K)
{
    int P = b->P, nrow = b->interp ? b->ph.nc : P;
    size_t nown = b->waves ? 1 : (size_t)b->chunk; /* with waves: only views */
    b->pos = malloc((size_t)P * sizeof *b->pos);
    b->Rown = malloc(nown * P * sizeof *b->Rown);
    b->Sown = malloc(nown * P * sizeof *b->Sown);
    b->lamown = malloc(nown * sizeof *b->lamown);
    b->R = (const wr_cplx (*)[2])b->Rown;
    b->S = (const wr_cplx (*)[2])b->Sown;
    b->lam = (const wr_cplx (*)[2])b->lamown;
    b->fw = malloc((size_t)b->chunk * sizeof *b->fw);
    b->Ar = malloc((size_t)P * 2 * b->chunk * sizeof(double));
    b->Ai = malloc((size_t)P * 2 * b->chunk * sizeof(double));
    b->Cr = malloc((size_t)2 * b->chunk * b->ncol * sizeof(double));
    b->Ci = malloc((size_t)2 * b->chunk * b->ncol * sizeof(double));
    b->out = calloc((size_t)nrow * b->ncol, sizeof(double));
    b->k0 = calloc((size_t)P, sizeof(double));
    b->solvers = calloc((size_t)b->threads, sizeof *b->solvers);
    b->status = calloc((size_t)b->threads, sizeof *b->status);
    lw->tail = calloc((size_t)b->M + 1, sizeof(double));
    lw->head = calloc((size_t)b->M + 1, sizeof(double));
    K->table = malloc((size_t)P * (b->M + 1) * sizeof(double));
    if (b->creep) {
        b->cgrid = calloc((size_t)P, sizeof *b->cgrid);
        b->cg0 = calloc((size_t)P, sizeof *b->cg0);
        b->cfix = calloc((size_t)P, sizeof *b->cfix);
        if (!b->cgrid || !b->cg0 || !b->cfix)
            return WR_ENOMEM;
    }
    return (K->table && b->pos && b->Rown && b->Sown && b->lamown && b->fw && b->Ar && b->Ai && b->Cr && b->Ci &&
            b->out && b->k0 && b->solvers && b->status && lw->tail && lw->head)
               ? WR_OK
               : WR_ENOMEM;
}

static int create_solvers(build *b, wr_error *err)
{
    int w, i;
    for (w = 0; !b->waves && w < b->threads; w++)
        if (!(b->solvers[w] = wr_periodic_create(b->track, err)))
            return err ? err->status : WR_ENOMEM;
    for (i = 0; i < b->P; i++)
        b->pos[i] = i * b->step;
    return WR_OK;
}

/* The first error status of the workers, with the solver's message. */
static int workers_status(const build *b, wr_error *err)
{
    int w;
    for (w = 0; w < b->threads; w++)
        if (b->status[w])
            return wr__err(err, b->status[w], "%s", wr_periodic_errmsg(b->solvers[w]));
    return WR_OK;
}

/* The chunk's Bloch data: computed by the workers, or (with waves) the
 * waves' own arrays and the weights from them (the same expressions). */
static int chunk_waves(build *b, wr_error *err)
{
    size_t i;
    if (!b->waves) {
        wr__parallel(wr__queue_init(&b->queue, (int)b->nf, b->threads), task_waves, b);
        wr__queue_destroy(&b->queue);
        return workers_status(b, err);
    }
    b->R = (const wr_cplx (*)[2])b->waves->R + b->f0 * b->P;
    b->S = (const wr_cplx (*)[2])b->waves->S + b->f0 * b->P;
    b->lam = (const wr_cplx (*)[2])b->waves->lam + b->f0;
    for (i = 0; i < b->nf; i++)
        frequency_weights(b, (int)i, omega_of(b, b->f0 + i));
    return WR_OK;
}

/* The frequency sum, chunk by chunk. */
static int frequency_sum(build *b, wr_error *err)
{
    int st;
    for (b->f0 = 0; b->f0 < b->inv.N; b->f0 += (size_t)b->chunk) {
        b->nf = (b->inv.N - b->f0 < (size_t)b->chunk) ? b->inv.N - b->f0 : (size_t)b->chunk;
        if ((st = chunk_waves(b, err)))
            return st;
        wr__parallel(wr__queue_init(&b->queue, (b->P + FACTOR_ROWS - 1) / FACTOR_ROWS, b->threads),
                     task_factors, b);
        wr__queue_destroy(&b->queue);
        product_chunk(b);
    }
    return WR_OK;
}

/* omega -> 0+: Im G for the head correction, via the same separable form;
 * the lag corrections; lambda^n at 0+ for the head (Cr reused). */
static int zero_plus(build *b, lagwork *lw, wr_error *err)
{
    wr_cplx(*lpow)[2];
    int st, i;
    b->f0 = 0;
    b->nf = 1;
    if (b->waves) {
        b->R = (const wr_cplx (*)[2])b->waves->R0;
        b->S = (const wr_cplx (*)[2])b->waves->S0;
        b->lam = &b->waves->lam0;
    } else {
        wr_periodic *p = b->solvers[0];
        b->R = (const wr_cplx (*)[2])b->Rown;
        b->S = (const wr_cplx (*)[2])b->Sown;
        b->lam = (const wr_cplx (*)[2])b->lamown;
        if ((st = wr__periodic_bloch_at(p, WR__OMEGA_0PLUS, (size_t)b->P, b->pos, b->Rown, b->Sown,
                                        b->lamown[0])))
            return wr__err(err, st, "%s", wr_periodic_errmsg(p));
    }
    lw->b = b;
    wr__parallel(b->threads, task_lags, lw);
    lpow = (wr_cplx(*)[2])b->Cr;
    lpow[0][0] = lpow[0][1] = 1.0;
    for (i = 1; i <= b->nmax; i++) {
        lpow[i][0] = lpow[i - 1][0] * b->lam[0][0];
        lpow[i][1] = lpow[i - 1][1] * b->lam[0][1];
    }
    for (i = 0; b->creep && i < b->P; i++) {
        int m = i - b->M, q = ((m % b->P) + b->P) % b->P, n = (q - m) / b->P;
        b->cg0[i] = b->R[i][0] * b->S[q][0] * lpow[n][0] + b->R[i][1] * b->S[q][1] * lpow[n][1];
    }
    return WR_OK;
}

/* Causal tracks: C_p spread evenly over the lags of row p. */
static void add_creep(const build *b, double *table)
{
    int p, k;
    if (!b->creep)
        return;
    wr__creep_finish(&b->inv, b->dt, b->step, b->P, b->M, b->cgrid, b->cg0, b->cfix);
    for (p = 0; p < b->P; p++)
        for (k = 0; k <= b->M; k++)
            table[(size_t)p * (b->M + 1) + k] += b->cfix[p] / (b->M + 1);
}

/* Fine steps: the grid sums of every row (k >= 1) into the table first. */
static int fill_rows(build *b, double *table, wr_error *err)
{
    fillwork fw;
    int w;
    if (!b->interp)
        return WR_OK;
    fw.b = b;
    fw.table = table;
    fw.status = b->status;
    memset(b->status, 0, (size_t)b->threads * sizeof *b->status);
    wr__parallel(b->threads, task_fill, &fw);
    for (w = 0; w < b->threads; w++)
        if (b->status[w])
            return wr__err(err, b->status[w], "out of memory for a %d x %d kernel", b->P, b->M + 1);
    return WR_OK;
}

/* The kernel's own fields.  The critical speed only informs the run's
 * status: a track where it cannot be found (no wave propagates below
 * 10 kHz) keeps v_cr = 0, "unknown", as a custom table does; the kernel
 * itself is sound. */
static void finish(wr_kernel *K, const build *b, const wr_kernel_config *cfg)
{
    if (b->waves)
        K->v_cr = b->waves->v_cr;
    else if (wr_track_critical_speed(b->track, &K->v_cr, NULL, NULL))
        K->v_cr = 0.0;
    K->cfg = *cfg;
    K->cfg.step = b->step;
    K->cfg.grid = wr__grid_for_memory(&cfg->grid, cfg->memory);
    K->cfg.phase_spacing = b->interp ? spacing_of(cfg, b->P, b->step) : b->step; /* every row exact */
    K->P = b->P;
    K->M = b->M;
    K->dt = b->dt;
}

static void free_build(build *b, lagwork *lw)
{
    int w;
    if (b->solvers)
        for (w = 0; w < b->threads; w++)
            wr_periodic_destroy(b->solvers[w]);
    free(b->solvers);
    free(b->status);
    free(b->pos);
    free(b->Rown);
    free(b->Sown);
    free(b->lamown);
    free(b->fw);
    free(b->Ar);
    free(b->Ai);
    free(b->Cr);
    free(b->Ci);
    free(b->out);
    free(b->k0);
    free(b->Acr);
    free(b->Aci);
    free(b->Cer);
    free(b->Cei);
    free(b->oute);
    free(b->cgrid);
    free(b->cg0);
    free(b->cfix);
    wr__phases_free(&b->ph);
    free(lw->tail);
    free(lw->head);
}

/* wr_kernel_create, with the Bloch data of `waves` when not NULL. */
static wr_kernel *create(const wr_track *track, const wr_kernel_waves *waves,
                         const wr_kernel_config *cfg, wr_error *err)
{
    build b;
    lagwork lw;
    wr_kernel *K = NULL;
    int P = 0, st;
    double step = 0;
    memset(&b, 0, sizeof b);
    memset(&lw, 0, sizeof lw);
    if ((st = wr__kernel_check(track, cfg, err, &P, &step)))
        return NULL;
    if (waves && wr__kernel_waves_match(waves, track, cfg, P, step, err))
        return NULL;
    b.waves = waves;
    set_scalars(&b, track, cfg, P, step);
    if ((st = allocate_interp(&b, cfg)) || !(K = calloc(1, sizeof *K)) ||
        (st = allocate(&b, &lw, K))) {
        wr__err(err, WR_ENOMEM, "out of memory for a %d x %d kernel", P, b.M + 1);
        st = WR_ENOMEM;
    }
    if (!st && !(st = create_solvers(&b, err)) && !(st = frequency_sum(&b, err)) &&
        !(st = zero_plus(&b, &lw, err)) && !(st = fill_rows(&b, K->table, err))) {
        lw.table = K->table;
        wr__parallel(b.threads, task_assemble, &lw);
        add_creep(&b, K->table);
        finish(K, &b, cfg);
        wr__err(err, WR_OK, "%s", "");
    }
    if (st) {
        wr_kernel_destroy(K);
        K = NULL;
    }
    free_build(&b, &lw);
    return K;
}

wr_kernel *wr_kernel_create(const wr_track *track, const wr_kernel_config *cfg, wr_error *err)
{
    return create(track, NULL, cfg, err);
}

wr_kernel *wr_kernel_create_with(const wr_track *track, const wr_kernel_waves *waves,
                                 const wr_kernel_config *cfg, wr_error *err)
{
    if (!waves) {
        wr__err(err, WR_EINVAL, "waves is NULL (use wr_kernel_create)");
        return NULL;
    }
    return create(track, waves, cfg, err);
}

void wr_kernel_destroy(wr_kernel *k)
{
    if (!k)
        return;
    free(k->table);
    free(k);
}

void wr_kernel_size(const wr_kernel *k, int *phases, int *lags, double *dt, double *step)
{
    if (phases)
        *phases = k ? k->P : 0;
    if (lags)
        *lags = k ? k->M + 1 : 0;
    if (dt)
        *dt = k ? k->dt : 0.0;
    if (step)
        *step = k ? k->cfg.step : 0.0;
}

const double *wr_kernel_table(const wr_kernel *k) { return k ? k->table : NULL; }

double wr_kernel_critical_speed(const wr_kernel *k) { return k ? k->v_cr : 0.0; }

void wr_kernel_get_config(const wr_kernel *k, wr_kernel_config *cfg)
{
    if (k && cfg)
        *cfg = k->cfg;
}

wr_kernel *wr_kernel_from_table(int phases, int lags, double dt, double step, const double *table,
                                wr_error *err)
{
    wr_kernel *K;
    size_t i, n;
    if (phases < 1 || lags < 1 || (double)phases * lags > 268435456.0) {
        wr__err(err, WR_EINVAL, "phases = %d, lags = %d: need >= 1 each and at most 2^28 entries",
                phases, lags);
        return NULL;
    }
    if (!wr__finite(dt) || dt <= 0 || dt > 1.0 || !wr__finite(step) || step <= 0 ||
        step > WR_BAY_MAX) {
        wr__err(err, WR_EINVAL, "dt = %g s, step = %g m: must be in (0, 1] s and (0, %g] m "
                "(WR_BAY_MAX)", dt, step, WR_BAY_MAX);
        return NULL;
    }
    if (!table) {
        wr__err(err, WR_EINVAL, "table is NULL");
        return NULL;
    }
    n = (size_t)phases * (size_t)lags;
    for (i = 0; i < n; i++)
        if (!wr__finite(table[i])) {
            wr__err(err, WR_EINVAL, "table[%zu] = %g: must be finite", i, table[i]);
            return NULL;
        }
    K = calloc(1, sizeof *K);
    if (K)
        K->table = malloc(n * sizeof(double));
    if (!K || !K->table) {
        wr_kernel_destroy(K);
        wr__err(err, WR_ENOMEM, "out of memory for a %d x %d kernel", phases, lags);
        return NULL;
    }
    memcpy(K->table, table, n * sizeof(double));
    wr_kernel_config_init(&K->cfg);
    K->cfg.step = step;
    K->cfg.phase_spacing = step; /* every row given */
    K->cfg.speed = step / dt;
    K->cfg.memory = (lags - 1) * dt;
    K->P = phases;
    K->M = lags - 1;
    K->dt = dt;
    wr__err(err, WR_OK, "%s", "");
    return K;
}
