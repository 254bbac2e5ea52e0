/* kernel_waves.h — the speed-independent half of a kernel build (see
 * wr_kernel.h, wr_kernel_waves): the Bloch data R_j(p), S_j(q), lambda_j of
 * every frequency of the grid and of omega -> 0+, shared by kernel.c. */
#ifndef WR_KERNEL_WAVES_H
#define WR_KERNEL_WAVES_H

#include "timedomain/inversion.h"

struct wr_kernel_waves {
    const wr_track *track; /* the track they were computed for (identity only, never read) */
    int P;                 /* phases per bay */
    double step;           /* m, after any adjustment */
    wr_grid_config grid;   /* resolved (automatic period replaced) */
    size_t N;              /* frequencies of the grid */
    wr_cplx (*R)[2];       /* [N*P] receiver factors, frequency-major */
    wr_cplx (*S)[2];       /* [N*P] source factors */
    wr_cplx (*lam)[2];     /* [N] */
    wr_cplx (*R0)[2];      /* [P] at omega -> 0+ */
    wr_cplx (*S0)[2];      /* [P] */
    wr_cplx lam0[2];
    double v_cr;           /* wr_track_critical_speed, or 0 when it failed */
    size_t bytes;
};

/* The checks of wr_kernel_create (kernel.c): the phase count and the step
 * used, or an error naming the parameter. */
int wr__kernel_check(const wr_track *t, const wr_kernel_config *cfg, wr_error *err, int *P_out,
                     double *step_out);

/* WR_OK when `waves` fit a kernel of `cfg` on `track` with P phases of
 * `step` (the resolved grid, the step, the track), else an error naming
 * the first parameter that differs and both values. */
int wr__kernel_waves_match(const wr_kernel_waves *waves, const wr_track *track,
                           const wr_kernel_config *cfg, int P, double step, wr_error *err);

#endif
