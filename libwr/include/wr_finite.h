/*
 * wr_finite.h — receptance of a finite, arbitrary (non-periodic) stretch of
 * track: a hanging sleeper, a missing damper, uneven spacing, a transition.
 * Included by wr.h; the conventions of wr.h (SI units, downward positive,
 * exp(+i omega t), interleaved complex, status codes) apply.
 *
 * Model.  The stretch x_start <= x <= x_end is a Timoshenko rail carrying
 * point attachments (any wr_attachment kind) at absolute positions.  It is
 * discretised with exact dynamic-stiffness elements derived from the exact
 * field matrix (libwr/src/rail/dsm.c): there is no discretisation error, so the
 * nodes are only the two ends, the attachments and, where two of those are
 * far apart, extra nodes that keep every element shorter than
 * `max_element` (for round-off, not for accuracy).  Sources and receivers
 * need no nodes: a force inside an element enters through the element's
 * exact fixed-end forces, and a receiver inside an element is evaluated
 * from the exact field matrix, so any x and xi on the stretch cost O(1).
 *
 * Ends.  Each end is one of
 *   WR_END_PERIODIC: the stretch continues as a semi-infinite periodic track
 *     (given by its cell, which may differ from the stretch: a transition).
 *     The end closes with the exact dynamic stiffness of that semi-infinite
 *     track, built from the Bloch waves of wr_periodic that decay away from
 *     the stretch: no truncation, no reflection.  A cell boundary of that
 *     track lies at the end point.  At the left end, cells occupy
 *     x < x_start (an attachment at cell position a sits at
 *     x_start - bay + a); at the right end they occupy x >= x_end (at
 *     x_end + a, so one at a = 0 sits exactly at x_end).
 *   WR_END_FREE (T = M = 0), WR_END_PINNED (w = 0, M = 0),
 *   WR_END_CLAMPED (w = theta = 0): a rail of finite length.
 * With periodic ends, a periodic layout gives the receptance of the infinite
 * periodic track everywhere on the stretch, and results do not depend on
 * where the ends are put (see tests/c/test_finite.c).
 *
 * Solution.  The global matrix is complex symmetric and block tridiagonal
 * (2 degrees of freedom per node), stored in compressed-column form and
 * handed to KLU (SuiteSparse): symbolic analysis, and a first numeric
 * factorisation at 100 Hz that allocates the factors, once in create; per
 * frequency a numeric refactorisation that reuses the pivot order (no
 * allocation), falling back to a fresh pivoting factorisation when the
 * reciprocal pivot growth has dropped below 0.1 of that of the last fresh
 * one (only then does KLU allocate, for new factors; wr_finite_info counts
 * both kinds); per source batch one multi-right-hand-side solve.  Cost per
 * frequency is linear in the number of nodes.
 *
 * Usage: wr_finite_config_init (or wr_finite_config_periodic), edit the
 * config, wr_finite_create; then per frequency wr_finite_set_omega and any
 * number of wr_finite_solve / wr_finite_attachment_response calls; or
 * wr_finite_receptance for lists of frequencies and (x, xi) pairs.
 *
 * Threads: a wr_finite handle must be used by one thread at a time (it
 * holds the current factorisation); distinct handles are independent.
 */
#ifndef WR_FINITE_H
#define WR_FINITE_H

#include <stddef.h>
#include <stdint.h>

#include "wr.h"

#ifdef __cplusplus
extern "C" {
#endif

/** How an end of the stretch is closed. */
typedef enum wr_end_kind {
    WR_END_PERIODIC = 0, /* semi-infinite periodic track (exact, reflection-free) */
    WR_END_FREE = 1,     /* free rail end: shear force and moment vanish */
    WR_END_PINNED = 2,   /* w = 0, moment vanishes */
    WR_END_CLAMPED = 3   /* w = 0 and theta = 0 */
} wr_end_kind;

/** One end of the stretch. */
typedef struct wr_finite_end {
    int kind;              /* a wr_end_kind */
    wr_track_config track; /* WR_END_PERIODIC only: the periodic track that
                              continues the stretch beyond this end (its own
                              rail and cell; attachment x within the cell).
                              Read (copied) by create, never freed by libwr */
} wr_finite_end;

/** A sleeper whose ballast is a unilateral contact with a gap (the real
 *  hanging sleeper).  The ballast carries no tension, and touches the
 *  sleeper only once the sleeper has moved down by `gap` from its unloaded
 *  position (the track's own weight is not modelled: gap = 0 is a ballast
 *  in contact at rest that lets go as soon as it would pull).  Only the
 *  time-domain stretch (wr_stretch.h) models it: a unilateral contact is
 *  not linear, so wr_finite_create refuses a layout that has any. */
typedef struct wr_ballast_gap {
    double x;   /* the sleeper's position, m: a layout attachment of kind
                   sleeper within 1e-6 m */
    double gap; /* m, >= 0, finite */
} wr_ballast_gap;

/** Configuration of a finite stretch (plain values; filled by
 *  wr_finite_config_init, then edited).  create copies everything,
 *  including the attachment array. */
typedef struct wr_finite_config {
    wr_rail rail;           /* rail of the stretch (eta = 0 allowed here, not
                               in a periodic track: wr_track_config_check) */
    double x_start, x_end;  /* the stretch, m, x_start < x_end, both within
                               +-WR_POSITION_MAX */
    size_t n_attachments;
    const wr_attachment *attachments; /* n_attachments entries, any order;
                                         x is ABSOLUTE, in [x_start, x_end] */
    wr_finite_end left, right;
    double max_element;     /* longest element, m; 0 = automatic (4 / the
                               largest decay rate |Re k| of the rail's waves up
                               to 20 kHz: 0.76 m for the Table 1 rail) */
    size_t max_sources;     /* sources per solve batch (workspace size);
                               0 = 32 */
    size_t n_gaps;          /* unilateral ballasts (wr_stretch only; this
                               solver refuses n_gaps > 0) */
    const wr_ballast_gap *gaps; /* n_gaps entries, read by create */
} wr_finite_config;

/** Fill cfg with the Table 1 rail, an empty stretch (x_start = x_end = 0,
 *  which create rejects until x_end is set), no attachments, free ends
 *  whose `track` is wr_track_config_init's (Table 1 rail, bay 0.544 m, no
 *  attachments), automatic max_element and max_sources. */
WR_API void wr_finite_config_init(wr_finite_config *cfg);

/** Fill cfg with n_cells cells of the periodic track `track`: the stretch
 *  [first_cell * bay, (first_cell + n_cells) * bay] in the periodic track's
 *  own coordinates, the stretch rail = track->rail, both ends WR_END_PERIODIC
 *  with *track, and the attachments of the cells written into buf (caller
 *  owned, capacity buf_len >= n_cells * track->n_attachments, sorted by x;
 *  cfg->attachments points into buf, which must outlive wr_finite_create).
 *  Edit buf afterwards to make defects.  Other fields (max_element,
 *  max_sources) are left as they are: call wr_finite_config_init first.
 *  @return WR_OK, or WR_EINVAL (bad track, n_cells < 1, buf too small) with
 *  err (may be NULL) naming the value. */
WR_API int wr_finite_config_periodic(wr_finite_config *cfg, const wr_track_config *track,
                                     int first_cell, int n_cells, wr_attachment *buf,
                                     size_t buf_len, wr_error *err);

/** Sleeper positions with random spacing from a seed (a layout's random
 *  region): x[0] = x_start, x[k+1] = x[k] + spacing + std z_k, z_k
 *  standard normal draws truncated at 3 (redrawn beyond; Box-Muller on
 *  wr_rng seeded with `seed`, wr_roughness.h), while x[k] <= x_end -
 *  (spacing - 3 std), so that a sleeper at x_end is no closer than the
 *  shortest gap.  All m.  Deterministic: the same arguments give the same
 *  positions.  *n = the count (also when cap is too small); x (cap values,
 *  may be NULL when cap = 0) receives the first min(cap, *n).
 *  @return WR_OK, or WR_EINVAL (x_start >= x_end or not finite, spacing
 *  <= 0, std < 0 or >= spacing / 3, cap < *n) naming the values. */
WR_API int wr_finite_random_spacing(double x_start, double x_end, double spacing, double std,
                                    uint64_t seed, size_t cap, double *x, size_t *n,
                                    wr_error *err);

typedef struct wr_finite wr_finite;

/** Build the mesh, the sparse pattern and KLU's symbolic analysis.
 *  Errors (NULL returned, *err filled; err may be NULL):
 *    WR_EINVAL: NULL cfg, bad rail or attachment parameter, non-positive
 *      length (x_end <= x_start), an attachment outside [x_start, x_end],
 *      overlapping attachments (closer than 1e-3 * max_element, also with
 *      the first attachment of a periodic end), bad end kind or end track,
 *      negative max_element;
 *    WR_ENOMEM: out of memory, more than 2e6 nodes, or a solve workspace
 *      (2 n_nodes x max_sources complex values) over 4 GiB;
 *    WR_EINTERNAL: KLU's analysis failed.
 *  Attachments closer than 1e-3 * max_element to an end are placed on the
 *  end node. */
WR_API wr_finite *wr_finite_create(const wr_finite_config *cfg, wr_error *err);

/** Free everything (NULL is accepted). */
WR_API void wr_finite_destroy(wr_finite *f);

/** @return the message of the last error on f ("" if none; static "" for
 *  NULL).  Valid until the next call on f. */
WR_API const char *wr_finite_errmsg(const wr_finite *f);

/** Per-frequency set-up: element and end stiffnesses, assembly, numeric
 *  factorisation.  omega in rad/s, any sign (G(-omega) = conj G(omega)),
 *  0 is the static case.
 *  @return WR_OK; WR_EINVAL for NaN/inf omega or an omega so high that the
 *  mesh would lose accuracy (|Re k| * element length > 18: lower
 *  max_element); WR_ESINGULAR when the system has no unique solution (an
 *  undamped layout exactly at a resonance, an undamped attachment at its own
 *  resonance, a free stretch at omega = 0, a periodic end without decaying
 *  waves, or, on an undamped rail, an element exactly at one of its
 *  clamped-clamped natural frequencies; the test is KLU's condition
 *  estimate > 1e13 when the pivot ratio is below 1e-10); WR_ENOMEM or
 *  WR_EINTERNAL if KLU fails.  The message names omega.  After an
 *  error, solves return WR_ENOTREADY until a successful set_omega. */
WR_API int wr_finite_set_omega(wr_finite *f, double omega);

/** Receptances for every (source, receiver) pair at the current omega:
 *  a unit downward force at xi[s] (m), response at x[r] (m):
 *  w[2 (s nr + r) + {0, 1}] = G(x_r, xi_s) (m/N), theta likewise (rad/N,
 *  positive when dw/dx > 0; may be NULL).  Caller-owned outputs of
 *  2 ns nr doubles.  Sources are solved max_sources at a time with one
 *  multi-right-hand-side KLU solve; no allocation.
 *  @return WR_OK, WR_EINVAL (NULL array, NaN, or a point outside
 *  [x_start, x_end], named in the message; nothing is written),
 *  WR_ENOTREADY (no successful set_omega), WR_EINTERNAL (non-finite result,
 *  a bug). */
WR_API int wr_finite_solve(wr_finite *f, size_t ns, const double *xi, size_t nr,
                           const double *x, double *w, double *theta);

/** Convenience like wr_periodic_receptance: for each omega[k] and each pair
 *  (x[j], xi[j]), out[2 (k np + j) + {0, 1}] = G(x_j, xi_j, omega_k);
 *  theta likewise (may be NULL).  Consecutive equal xi share a solve.
 *  @return the first error met (with its message), or WR_OK. */
WR_API int wr_finite_receptance(wr_finite *f, size_t nf, const double *omega, size_t np,
                                const double *x, const double *xi, double *out,
                                double *theta);

/** Responses of the attachments to a unit downward force at xi (m), at the
 *  current omega, per attachment in sorted order (wr_finite_get_attachment):
 *  rail[2i..] = rail displacement at the attachment, mass1 = its first mass
 *  (sleeper, oscillator mass, damper M1), mass2 = its second (damper M2)
 *  (m/N; zero beyond the kind's wr_attachment_mass_count).  Arrays of 2 * wr_finite_attachment_count
 *  doubles, caller-owned; mass1, mass2 may be NULL.
 *  @return WR_OK, WR_EINVAL, WR_ENOTREADY. */
WR_API int wr_finite_attachment_response(wr_finite *f, double xi, double *rail, double *mass1,
                                         double *mass2);

/** Number of attachments on the stretch. */
WR_API size_t wr_finite_attachment_count(const wr_finite *f);

/** Copy attachment i (sorted by x, absolute position; snapped to an end if
 *  it was within the snapping distance).  A measured table's `points` then
 *  point into f's own copy, valid until f is destroyed.
 *  @return WR_OK or WR_EINVAL. */
WR_API int wr_finite_get_attachment(const wr_finite *f, size_t i, wr_attachment *out);

/** Mesh and solver statistics. */
typedef struct wr_finite_info {
    size_t n_nodes;      /* nodes (ends, attachments, subdivision points) */
    size_t n_dof;        /* 2 n_nodes */
    size_t nnz;          /* stored entries of the sparse matrix */
    size_t n_lengths;    /* distinct element lengths (one stiffness each) */
    double max_element;  /* longest element used, m */
    double min_gap;      /* overlap / end-snapping distance, m */
    size_t n_factor;     /* fresh KLU factorisations so far */
    size_t n_refactor;   /* KLU refactorisations (pivot order reused) */
    double rcond;        /* KLU's min|U_kk| / max|U_kk| at the current omega */
} wr_finite_info;

/** Fill *info (all zero for a NULL f). */
WR_API void wr_finite_get_info(const wr_finite *f, wr_finite_info *info);

/** Copy the first min(n, n_nodes) node positions (m, increasing) into x.
 *  @return the number of nodes. */
WR_API size_t wr_finite_get_nodes(const wr_finite *f, size_t n, double *x);

#ifdef __cplusplus
}
#endif

#endif /* WR_FINITE_H */
