/* train_internal.h — the N-wheel stepper's state and the entries shared by
 * its files: train.c (API, create, the step), train_history.c (history
 * sums), train_contact.c (the coupled Hertz solve), train_statics.c (the
 * static loads) and train_limit.c (the step limit); the vehicle behind
 * its interface (wr_train.h, "Vehicle interface").  Private. */
#ifndef WR_TRAIN_INTERNAL_H
#define WR_TRAIN_INTERNAL_H

#include <stdint.h>

#include "stepper/train.h"


/* The coefficients of the history sums, copied from the kernel set. */
typedef struct train_tables {
    int *k2, *cnt;      /* [N*N] history lags k2 - cnt + 1 .. k2 */
    double **krev;      /* [N*N] [P][cnt] K_ij[p - shift][k2 - t], shared by the pairs
                           whose tables are row shifts of one another */
    float **krevf;      /* [N*N] the same for the cross pairs (i != j), in single
                           precision: half the bytes streamed per step, and
                           6e-8 relative per entry, far below the lag cut;
                           NULL unless the set's cross_precision is WR_CROSS_SINGLE */
    int16_t **krevh;    /* [N*N] the same as 16-bit integers (WR_CROSS_INT16): entry
                           krevh[row][e] * hscale[p] of phase row p */
    double **hscale;    /* [N*N] [P] each phase row's scale: its largest |entry| / 32766 */
    int *shift, *owner; /* [N*N] row shift, 1 if the pair owns its krev */
    double *k0;         /* [P][N][N] lag-0 coefficients */
} train_tables;

/* The past forces and the history cycle (train_history.c). */
typedef struct train_history {
    size_t Lr;          /* ring length: the longest lag + 1 */
    double *ring;       /* [N][2 Lr] past forces, each stored twice */
    int blk;            /* visits of a phase per history cycle (1: the plain sum, N = 1) */
    double *pend;       /* [N][blk P] the cycle's later visits: their sums over older forces */
    /* N = 1 on AVX2 (train_history.c, "Paired sums"): the next step's
     * partial sums over its older lags, computed together with this step's */
    int paired;         /* 2: AVX2 pairs, 1: plain C pairs (tests), 0: none */
    size_t pre_step;    /* the step pre_acc belongs to (SIZE_MAX: none) */
    int pre_end;        /* the row entries they cover, [0, pre_end) */
    double pre_acc[8];
} train_history;

/* Scratch of one step (no allocation in the step). */
typedef struct train_work {
    double *h;          /* [N] history sums */
    double *A, *B;      /* [N], [N][N] the coupled Hertz equations */
    double *J, *dl, *dn, *q, *s, *tr, *wn; /* the solve's Jacobian and vectors */
    double *Qn, *zh, *zn, *H; /* forces; the vehicle's zhat, z and H */
    double *o;          /* [3N] a step's outputs in wr_train_run */
    int *piv;
} train_work;

struct wr_train {
    char errmsg[WR_ERRMSG_SIZE];
    int N, n, P, start, phase0;
    double dt;
    double *hertz;      /* [N] */
    double *Q0;         /* [N] static loads */
    double *delta;      /* [N] last compressions */
    size_t steps, *lost;
    int info;           /* flags of every step: near critical, not passive */
    int seen, excited;  /* flags returned so far; 1 once any roughness was nonzero */
    wr_passivity pas;   /* the tables' passivity (passivity.c) */
    wr_vehicle_model veh; /* owned */
    train_tables tab;
    train_history hist;
    train_work ws;
};

/* One row of a history table from its first entry used: double, single
 * precision or scaled 16-bit integers (exactly one of d, f, h not NULL). */
typedef struct train_row {
    const double *d;
    const float *f;
    const int16_t *h;
    double scale;       /* entry e is h[e] * scale (h only) */
} train_row;

/* out[r * 4 + v] += sum_{e < m} row_r[e] win_v[e] for R <= 2 rows and
 * W <= 4 windows of forces, in one pass (train_dots.c). */
void wr__train_dots(const train_row *rows, int R, const double *const *win, int W, int m, double *out);
/* The same for entries read once per history cycle: they are fetched
 * ahead without displacing what the cycle reads again (train_dots.c). */
void wr__train_dots_once(const train_row *rows, int R, const double *const *win, int W, int m,
                         double *out);

/* The plain C path of wr__train_dots whatever the processor (tests). */
void wr__train_dots_plain(const train_row *rows, int R, const double *const *win, int W, int m,
                          double *out);

/* Root of delta + BC delta^{3/2} = A in (0, A], A > 0 (train_contact.c). */
int wr__hertz_root(double A, double BC, double guess, double *delta);

/* The coupled Hertz equations of the step: t->A, t->B set, t->dl the guess
 * and the root (train_contact.c).  0 or -1 (no convergence). */
int wr__train_coupled_root(wr_train *t);

/* The paired sums' state once the tables are in (train_history.c); 1 if
 * this CPU runs them (AVX2). */
void wr__train_history_init(wr_train *t);
int wr__train_history_can_pair(void);

/* Visits per phase of a history cycle for rows of cnt lags (train_history.c). */
int wr__train_cycle_blocks(int N, int P, int cnt);

/* The history sums h_i of the current step (phase p) into t->h (train_history.c). */
void wr__train_history_sums(wr_train *t, int p);

/* Static loads t->Q0 and the condensation To, to (train_statics.c). */
int wr__train_statics(wr_train *t, const wr_kernel_set *set, wr_error *err);

/* The step limit of a built stepper (train_limit.c). */
int wr__train_dt_limit(const wr_train *t, const wr_kernel_set *set, double *dt_max, wr_error *err);

#endif
