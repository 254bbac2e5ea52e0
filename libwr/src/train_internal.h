/* train_internal.h — the N-wheel stepper's state and the entries shared by
 * its files: train.c (API, create, the step), train_history.c (history
 * sums), train_contact.c (the coupled Hertz solve), train_statics.c (the
 * static loads) and train_limit.c (the step limit).  Private. */
#ifndef WR_TRAIN_INTERNAL_H
#define WR_TRAIN_INTERNAL_H

#include "train.h"


struct wr_train {
    char errmsg[WR_ERRMSG_SIZE];
    int N, n, P, start, phase0, rigid;
    size_t Lr;          /* ring length: the longest lag + 1 */
    double dt;
    int *wd;            /* [N] wheel dofs */
    int *wheel_of;      /* [n] wheel at a dof, -1 */
    double *hertz;      /* [N] */
    double *f;          /* [n] constant forces */
    double *h6, *hv;    /* [n] rigid: dt^2/(6 M), dt/(2 M) */
    double *Phi, *Gd, *G1; /* general: [2n][2n], G0 - G1 and G1 [2n][n] */
    double *H;          /* [N][N] instantaneous vehicle compliance */
    int *k2, *cnt;      /* [N*N] history lags k2 - cnt + 1 .. k2 */
    double **krev;      /* [N*N] [P][cnt] K_ij[p - shift][k2 - t], shared by the pairs
                           whose tables are row shifts of one another */
    float **krevf;      /* [N*N] the same for the cross pairs (i != j), in single
                           precision: half the bytes streamed per step, and
                           6e-8 relative per entry, far below the lag cut */
    int *shift, *owner; /* [N*N] row shift, 1 if the pair owns its krev */
    double *k0;         /* [P][N][N] lag-0 coefficients */
    double *ring;       /* [N][2 Lr] past forces, each stored twice */
    int blk;            /* visits of a phase per history cycle (1: the plain sum, N = 1) */
    double *pend;       /* [N][blk P] the cycle's later visits: their sums over older forces */
    double *Q0;         /* [N] static loads */
    double *To, *to;    /* statics of the other dofs: x_o = to - To z ([n-N][N], [n-N]) */
    int *odof;          /* [n - N] the other dofs */
    size_t steps, *lost;
    int info;
    double *y;          /* [2n] x then v */
    double *F;          /* [n] last force u = f - E Q */
    double *delta;      /* [N] last compressions */
    /* scratch (no allocation in the step) */
    double *yh, *h, *A, *B, *J, *dl, *dn, *q, *s, *Qn, *wn, *o, *tr;
    int *piv;
};

/* Root of delta + BC delta^{3/2} = A in (0, A], A > 0 (train_contact.c). */
int wr__hertz_root(double A, double BC, double guess, double *delta);

/* The coupled Hertz equations of the step: t->A, t->B set, t->dl the guess
 * and the root (train_contact.c).  0 or -1 (no convergence). */
int wr__train_coupled_root(wr_train *t);

/* Visits per phase of a history cycle for rows of cnt lags (train_history.c). */
int wr__train_cycle_blocks(int N, int P, int cnt);

/* The history sums h_i of the current step (phase p) into t->h (train_history.c). */
void wr__train_history_sums(wr_train *t, int p);

/* Static loads t->Q0 and the condensation To, to (train_statics.c). */
int wr__train_statics(wr_train *t, const wr_vehicle_config *v, const wr_kernel_set *set,
                      wr_error *err);

/* The step limit of a built stepper (train_limit.c). */
int wr__train_dt_limit(const wr_train *t, const wr_vehicle_config *v, const wr_kernel_set *set,
                       double *dt_max, wr_error *err);

#endif
