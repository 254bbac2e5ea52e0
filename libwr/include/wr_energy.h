/*
 * wr_energy.h — the vibration energy of the whole infinite periodic track
 * under a harmonic point force: the spatial integral of the rail's squared
 * deflection and the sums over every cell of the squared deflections of the
 * rail at each attachment and of the attachment's internal masses (the
 * half-sleepers, the damper masses).  These are what a rolling-noise model
 * multiplies by radiation efficiencies.  Included by wr.h.
 *
 * Method.  The receptance of the periodic track is separable by Bloch
 * waves: for a receiver y in the reference cell, n >= 0 cells to the right
 * of a source xi (y + n bay >= xi),
 *     G(y + n bay, xi) = sum_{j=0,1} R_j(y) S_j(xi) lambda_j^n,
 * and, by reciprocity, for a receiver n cells to the left,
 *     G(y - n bay, xi) = sum_j R_j(xi) S_j(y) lambda_j^n.
 * So the integral of |G|^2 over all cells is a double sum over the wave
 * pairs (j, k) of within-cell integrals of R_j conj(R_k) (or S_j conj(S_k))
 * times the geometric series sum_n (lambda_j conj(lambda_k))^n =
 * q / (1 - q), |q| < 1: exact, no truncation of the track, and including
 * the variation of the field within each bay.  The within-cell integrals are
 * Gauss-Legendre sums on the pieces between the breakpoints (cell ends,
 * attachments, sources), where the field is smooth (a sum of exponentials);
 * n_gauss points on pieces no longer than max_piece.
 *
 * Units: per unit force amplitude (N).  rail_w2 = int |G(x, xi)|^2 dx over
 * the whole rail, m^3/N^2; multiply by omega^2 |F|^2 for the integral of the
 * squared velocity amplitude (m^3/s^2).  att_w2 per attachment i of the cell
 * (in the track's sorted order) holds three sums over every cell:
 * [0] |rail deflection at the attachment|^2, [1] |first internal mass|^2,
 * [2] |second internal mass|^2 (m^2/N^2; 0 for masses the kind does not
 * have: wr_attachment_mass_count).
 *
 * Threads: reentrant; allocates one solver workspace per call; an immutable
 * wr_track may be shared between threads.
 */
#ifndef WR_ENERGY_H
#define WR_ENERGY_H

#include <stddef.h>

#include "wr.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Quadrature of the within-cell integrals. */
typedef struct wr_energy_config {
    int n_gauss;      /* Gauss-Legendre points per piece, 2..64 (default 12) */
    double max_piece; /* longest piece, m; 0 (default): bay / 8 */
} wr_energy_config;

/** Defaults: 12 points on pieces of at most bay / 8 (the paper tracks:
 *  within 1e-10 of 24 points up to 10 kHz, see tests/c/test_energy.c). */
WR_API void wr_energy_config_init(wr_energy_config *cfg);

/** For every frequency omega[f] (rad/s, nonzero, finite) and source
 *  position xi[s] (m, in [0, bay)):
 *    point[2 (f nx + s) + {0, 1}] = G(xi, xi), the point receptance (m/N);
 *    rail_w2[f nx + s] = int |G(x, xi)|^2 dx over the infinite rail (m^3/N^2);
 *    att_w2[3 ((f nx + s) na + i) + m] as described above (m^2/N^2),
 *      na = the track's number of attachments.
 *  Any output may be NULL.  cfg NULL means the defaults.
 *  @return WR_OK, WR_EINVAL (message names the argument and value),
 *  WR_ENOMEM, or an error of the periodic solver (WR_ESINGULAR) with its
 *  message and frequency. */
WR_API int wr_track_energy(const wr_track *track, const wr_energy_config *cfg, size_t nf,
                           const double *omega, size_t nx, const double *xi, double *point,
                           double *rail_w2, double *att_w2, wr_error *err);

#ifdef __cplusplus
}
#endif

#endif /* WR_ENERGY_H */
