/*
 * wr_train.h — several wheels on one rail: the kernel set (self and cross
 * tables K_ij), a linear vehicle above the wheels and the N-wheel contact
 * stepper.  Included by wr.h; conventions as there (downward positive, SI).
 * The single-wheel API (wr_kernel.h, wr_contact.h) is the N = 1 case: a
 * wr_contact runs on the stepper below, with bit-identical results.
 *
 * Geometry.  Step n of a run is at the reference point x_n = (phase0 + n) s
 * (s = V dt, the kernel's travel per step); wheel i = 0..N-1 is at
 * x_n + a_i.  The offsets a_i (m, any sign, distinct) must be whole
 * multiples A_i = a_i / s of the step (refused otherwise: the message names
 * the nearest multiple), so every wheel sits on a grid point of the table
 * and the bay phase of wheel i at step n is (phase0 + n + A_i) mod P.
 *
 * Kernel set.  With the contact forces piecewise linear between steps (hat
 * functions phi, as wr_kernel.h) and each hat's source frozen at its
 * centre, the rail deflection under wheel i at step n is
 *     w_i(n) = sum_j sum_{k in lags_ij} K_ij[p][k] Q_j(n - k),  p = (phase0 + n) mod P,
 *     K_ij[p][k] = int g(x_p + a_i, x_p + a_j - k s, tau) phi(tau - k dt) dtau,
 * (k = 0: the causal half hat), receiver i, source j.  The receiver-to-
 * source distance is d = (k + D_ij) s with D_ij = A_i - A_j:
 *   - d >= 0 (source behind the receiver): the separable Bloch form of
 *     kernel.c, G = sum_w R_w(receiver) S_w(source) lambda_w^n;
 *   - d < 0 (source ahead, only for lags k < -D_ij, i.e. a wheel ahead of
 *     wheel i whose recent forces act ahead of it): by reciprocity
 *     G(x, xi) = G(xi, x), the same form with the receiver and source
 *     factors swapped.
 * The frequency sum, the hat weights and the shear-wave tail and
 * hysteretic head corrections are those of wr_kernel_create, with the
 * tail's delay |d| / c_s and the head's Im G(x, xi, 0+) taken at the
 * pair's distance.  The self tables are wr_kernel_create's own table read at
 * wheel i's phase, K_ii[p][k] = K[(p + A_i) mod P][k] (bit for bit).
 *
 * Periodicity and reciprocity: K_ij[p + P][k] = K_ij[p][k]; the tables
 * depend on the offsets only through D_ij and the phases, so shifting all
 * offsets by a multiple of s permutes rows.  The static (moving) compliance
 * sum_k K_ij[p][k] at V -> 0 is G(x_i, x_j, 0) = G(x_j, x_i, 0).
 *
 * Memory per pair.  The time memory (kernel_config.memory, M + 1 lags) is
 * common; each cross table keeps only the contiguous lag range
 * [lag_first, lag_first + lags) outside which every entry is below
 * tolerance * max|K_ii| (set_config.tolerance, relative).  A wheel far from
 * another (beyond the track's decay, or with the tail arriving after the
 * memory) gets lags = 0: no table, no cost (200 m apart on the stiff-pad
 * track).  Cross tables farther apart than the self table's reach (M steps)
 * carry no shear-wave tail correction: the tail model stands for G beyond
 * f_max only where the wave has not decayed.  A table uses 8 P lags bytes;
 * wr_kernel_set_bytes gives the total.  For the paper's stiff-pad track at
 * 60 m/s, 2 mm, 0.1 s and the default tolerance 1e-6, every pair of two
 * bogies (2.5 m, centres 17.5 m) keeps all M + 1 lags (the bands of slow
 * decay carry waves over 20 m within the memory): 4 wheels hold
 * 16 x 8 P (M + 1) bytes = 110 MB; the stepper keeps one double copy of the
 * self table and one copy per distinct offset difference in the set's
 * cross_precision (pairs with equal D_ij share it, rows shifted): 34 MB in
 * single precision (the default), 62 MB in double, 21 MB in 16-bit
 * integers (wr_train_table_bytes).  Convergence: a
 * cut moves the forces by about the tolerance times the load or less (a
 * 2.5 m bogie, soft pads with dampers, 0.05 s: tolerance 1e-3 keeps lags
 * 0..1130 of 1500 and moves the forces by 5e-4 of the load against 1e-6,
 * which keeps all; tests/c/test_train.c).
 *
 * Cost (bench/bench_train.c, 2 bogies, 300 x 3001, 8 distinct D_ij).
 * Build: one pass over the frequencies serves every D_ij (the Bloch waves
 * and the source-side columns are computed once; D_ij enters through a
 * phase and a whole-cell shift of the receiver-side rows), then one matrix
 * product per D_ij by the kernel's product (BLAS), without the rows
 * (frequency, wave) that a far source's decay makes negligible: their
 * bounds sum to at most 1e-3 tolerance max|K_ii| per entry, a thousandth
 * of the lag cut (none at tolerance 0; ~20 % of the rows 10-20 m apart on
 * the stiff-pad track).  The base kernel and the cross tables share one
 * set of Bloch waves (wr_kernel_waves).  About 4 single-wheel kernels:
 * the cross tables 2.7-3.0 s on the two cores when idle (3.5-4.1 s with
 * the waves computed twice), 5-6 s when other work shares them.
 * The pass holds every D_ij's grid sums at once, 8 P (P + M) bytes each
 * (63 MB for two bogies), besides the tables.  Stepping (CPU time, 60 000
 * steps, N^2 history sums over 16 tables): about 10x the single wheel
 * with single-precision cross tables (0.54-0.70 s against 0.05-0.07 s),
 * 13-14x in double, 8.4-9.6x in 16-bit integers (0.49-0.60 s).  Each step
 * reads one row of every table and a row comes back only P steps later, so the steps
 * run in cycles of a few visits per phase (train_history.c): a
 * row read at a phase's first visit of the cycle also sums, for the later
 * visits, the lags whose forces are already known; a later visit reads
 * only its row's newest lags (2.5x fewer table reads for 3000 lags and 300
 * phases).  The same products in another order: equal to the plain sum to
 * rounding (1e-14 of the load, tests/c/test_trainhist.c).  One wheel keeps
 * the plain sum (wr_contact bit-identical).
 *
 * Causal tables (set_config.causal = 1).  The hysteretic damping of the
 * track model is not causal: g(t) has a response at t < 0, which every
 * table drops (the Heaviside truncation of wr_kernel.h).  For one wheel that
 * is a small bias; between wheels it is not harmless: the truncation takes
 * ~10-20 % from the dissipation Im A_ii of the discrete receptance matrix
 * A_ij(w) = sum_k K_ij[k] e^{-i w k dt} near the pinned-pinned band and adds
 * to the cross terms, so the matrix (A - A^H) / 2i gets a positive
 * eigenvalue (the pair is not passive) and two wheels closer than a few
 * metres can oscillate with growing amplitude on a smooth rail — measured:
 * rigid 800 kg wheels 0.6-2.5 m apart on the soft-pad track at 60 m/s,
 * and at 6 m/s on a Winkler-like track, where nothing physical can grow
 * (tests/c/test_kernelset.c, test_train.c).  causal = 1 builds every table,
 * the self ones too, from g_c(t) = H(t) (g(t) - g(-t)) = 2 H(t) g_odd(t):
 * causal, with exactly the dissipation Im G of the frequency-domain model,
 * hence passive — the same product with the conjugate waves (G(-w) =
 * conj G(w) is g(-t)) subtracted, the tail's mirror image likewise, the
 * head correction doubled.  The price: its real part is the Hilbert
 * transform of Im G, so the moving static compliance is larger (stiff pads,
 * 0.544 m, 60 m/s: sum_k K = 1.56e-8 m/N against 1.28e-8 truncated and
 * G(0) = 0.99e-8), and the self tables are no longer wr_kernel_create's.
 * The even variant H(t) (g(t) + g(-t)), which keeps Re G and the statics,
 * is not passive either (tried).  causal = 1 is a legacy option, kept (and
 * the default stays 0) for tracks whose hysteretic law is to be kept as it
 * is: it repairs the symptom, not the law.  A track whose attachments all
 * have causal damping laws (prony, zener or viscous; the causal twins of
 * the publication's tracks) has g(t < 0) = 0, so its ordinary tables are
 * already causal and passive, with the statics of G(0): prefer that.
 *
 * Passivity (passivity.c).  The rail as the stepper sees it is the
 * discrete receptance matrix A_ij(w) = sum_k mean_p K_ij[p][k] e^{-i w k dt}
 * of the phase-averaged tables.  Harmonic forces Q put the power
 * -(w/2) Q^H H Q into it, H = (A - A^H)/2i, so the margin at w is the
 * largest eigenvalue of the Hermitian H (m/N; for N = 1, Im A_00): <= 0
 * passive, > 0 where the tables can give energy back to the wheels and a
 * run may grow on a smooth rail.  The scan covers 20 Hz <= f <= 1/(4 dt)
 * on a grid a quarter of 1 / (the longest lag's time) apart.  Below 20 Hz
 * the loads' motion dominates H: the moving static compliance is not
 * symmetric (a wheel meets the basin of the wheel ahead lagging behind
 * it), which gives any damped track with any law a positive eigenvalue as
 * w -> 0 whose power vanishes with w (measured on passive tables: positive
 * below 5-11 Hz at 40-60 m/s, none above).  Above 1/(4 dt) the hat
 * quadrature's aliasing, not the law, sets Im A (tables of a passive law
 * have a small positive margin near the Nyquist frequency too), and the
 * step limit keeps that band stable.  A stepper whose tables have a
 * relative margin (margin / max |A_ii|) above WR_PASSIVITY_TOLERANCE
 * returns WR_INFO_NOT_PASSIVE from every step.  Measured (4 mm steps,
 * 0.1 s memory): the hysteretic soft-pad track (0.544 m) with two wheels
 * 2.5 m apart at 40 m/s, +3.1e-3 at 935 Hz (0.6 m apart: +1.2e-2 at
 * 945 Hz); the same pairs on causal = 1 tables, -2.7e-3 and -1.3e-3
 * (tests/c/test_passivity.c).  The margin is a property of the
 * phase-averaged tables: an instability driven by the sleepers' passing
 * (parametric, phase by phase) does not show in it.  Independently of the
 * margin, a static start that loses contact while every roughness so far
 * was zero returns WR_INFO_SELF_EXCITED from that step.
 *
 * Vehicle.  n degrees of freedom x (m or rad), symmetric mass M (positive
 * definite), damping C and stiffness K (symmetric positive semi-definite:
 * no negative spring or dashpot; NULL for zero), constant
 * forces f (gravity and preloads, N, downward positive) and wheel_dof[i],
 * the dof that is wheel i's vertical displacement:
 *     M x'' + C x' + K x = f - sum_i e_{wheel_dof(i)} Q_i.
 * Over a step the contact forces are linear (the kernel's quadrature), so
 * the state y = (x, x') advances exactly with the first-order-hold
 * discretisation of the augmented system, computed once at create by
 * scaling and squaring with a [13/13] Pade approximant:
 *     y_n = Phi y_{n-1} + G0 u_{n-1} + G1 (u_n - u_{n-1}),   u = f - E Q.
 * Rigid independent wheels (C = K = 0, M diagonal) keep the closed form
 * of wr_contact.h (v_n = v_{n-1} + dt/(2 M_w)(F_{n-1} + F_n), z_n = ...):
 * bit-identical to the single-wheel stepper.
 *
 * Each step: the wheel displacements are z = zhat - H Q_n (H = E^T G1 E,
 * the vehicle's instantaneous response, symmetric) and the rail's
 * w = h + K0 Q_n (h the history sums, K0_ij = K_ij[p][0] when lag 0 is
 * kept), so the compressions solve the N coupled Hertz equations
 *     delta = A - B Q(delta),  B = K0 + H,  A = zhat - h - r,
 *     Q_i(delta_i) = C_H,i max(0, delta_i)^{3/2}  (loss of contact per wheel).
 * Q is C^1 (dQ/ddelta = 1.5 C_H sqrt(delta+), zero at and below 0), so the
 * complementarity problem is the smooth system F(delta) = delta + B Q(delta)
 * - A = 0, solved by Newton's method from the previous step's compressions,
 * safeguarded by halving the step until |F| decreases and falling back to
 * nonlinear Gauss-Seidel (each scalar equation bracketed as in wr_contact);
 * converged when every update is below 1e-14 max(|A_i|).  N = 1 is exactly
 * wr_contact's scalar root.
 *
 * Static start (WR_START_STATIC): every wheel has been rolling with its
 * static load Q0_i for the whole memory.  The loads come from the vehicle
 * on the rail: with the wheel dofs z and the other dofs o, K_oo x_o = f_o
 * - K_ow z and Q0 = f_w - K_ww z - K_wo x_o, where z_i = sum_j S_ij Q0_j +
 * (Q0_i / C_H,i)^{2/3} (S_ij = sum_k K_ij[phase0][k], the moving static
 * deflection) — solved by Newton on Q0 (for rigid wheels Q0 = f_w exactly).
 * The initial deflection is the superposition w_i = sum_j S_ij Q0_j,
 * velocities are zero.  Requires K_oo positive definite when n > N
 * (every non-wheel dof held by springs); WR_START_REST needs no statics:
 * no history, wheels touching the rail at rest, x = 0, loads applied at t = 0.
 *
 * Precision: the stepper streams the cross tables in single precision
 * (6e-8 relative per entry, far below the lag cut); the self tables stay in
 * double, so N = 1 is bit-identical to the old single-wheel stepper.
 *
 * Step limit (wr_train_dt_limit): wr_contact_dt_limit's derivation per
 * wheel, with the wheel mass replaced by the vehicle's Nyquist-frequency
 * response at that wheel, W_ii = z_i / (-Q_i) of the discrete vehicle at
 * zeta = -1 (-dt^2/(12 M_w) for a rigid wheel), and the off-diagonal
 * Nyquist couplings (rail cross compliances sum_k (-1)^k K_ij and vehicle
 * W_ij) charged against the margin by Gershgorin on the N x N Nyquist
 * matrix, which keeps the alternating mode of the coupled system stable:
 *     -W_ii + sum_{j!=i} (|W_ij| + max_p |K_N,ij(p)|)
 *         <= 0.64 (1/k_H,i + min(0, min_p K_N,ii(p)))   for every wheel i.
 * For N = 1 and a rigid wheel this is wr_contact_dt_limit exactly.
 *
 * Ownership and threads: every function copies what it keeps; arrays passed
 * in are only read during the call.  A kernel set is immutable after create
 * (readable from several threads); a wr_train is used by one thread at a
 * time.  No allocation after wr_train_create.
 */
#ifndef WR_TRAIN_H
#define WR_TRAIN_H

#include <stddef.h>

#include "wr_contact.h"
#include "wr_kernel.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ */
/* Kernel set: self and cross tables                                   */
/* ------------------------------------------------------------------ */

typedef struct wr_kernel_set_config {
    double tolerance; /* relative cut of cross-table lags (see above), in [0, 1e-2];
                         0 keeps every lag; 1e-3 tolerance also bounds the
                         frequency rows left out (see "Cost") */
    int causal;       /* 0: the tables of wr_kernel_create's model (the
                         hysteretic g(t) truncated at t = 0); 1: every table,
                         self ones included, from the causal time function
                         g_c(t) = H(t) (g(t) - g(-t)), see "Causal tables"
                         (a legacy option) */
    int cross_precision; /* a wr_cross_precision: how a stepper stores and
                         streams the cross tables (i != j); see "Cross-table
                         precision" */
} wr_kernel_set_config;

/* Cross-table precision.  A stepper on several wheels streams its tables
 * from memory at every step (see "Cost"): the fewer bytes per entry, the
 * faster it steps.  The self tables always stay in double (one wheel's
 * physics; N = 1 never reads a cross table), the sums are always in
 * double, and the set's own tables (wr_kernel_set_table, the statics, the
 * step limit, the passivity scan) stay in double: the precision is that of
 * the stepper's copy of the cross rows only.
 *   WR_CROSS_SINGLE (default): float, 6e-8 relative per entry.
 *   WR_CROSS_DOUBLE: the tables as built (the reference; 2x the bytes).
 *   WR_CROSS_INT16: each phase row scaled by its largest |entry| / 32766
 *     and rounded to 16-bit integers, half the bytes of float, with the
 *     rounding error of each entry carried into the next lag's: an entry
 *     is off by at most 3e-5 of its row's peak, but the errors of a sum
 *     over the row telescope (the static compliance is kept to 1.5e-5 of
 *     the peak); plain rounding moved the forces 70x more.
 * Measured on four wheels (two bogies of rigid wheels, 70 kN, 60 m/s,
 * 2 mm, 0.1 s; the paper's stiff-pad track and its soft-pad track with
 * dampers, smooth and rough; tools/train_precision.c), the largest change
 * of a contact force against WR_CROSS_DOUBLE: single 4-5e-8 of the static
 * load (4e-7 to 2e-6 of the dynamic part), rail displacements 2e-9 of
 * their largest; 16-bit 3.4-5.0e-6 of the load (4e-5 to 1.5e-4 of the
 * dynamic part), rail 2e-7.  Per entry both are far below the tables' own
 * accuracy (7e-4 of the peak entry against a 30 kHz table), but only
 * single stays below 1e-6 of the load in the forces: it is the default;
 * 16-bit is the faster option (about 10 % less stepping time). */
typedef enum wr_cross_precision {
    WR_CROSS_SINGLE = 0,
    WR_CROSS_DOUBLE = 1,
    WR_CROSS_INT16 = 2
} wr_cross_precision;

/** tolerance = 1e-6, causal = 0, cross_precision = WR_CROSS_SINGLE. */
WR_API void wr_kernel_set_config_init(wr_kernel_set_config *cfg);

typedef struct wr_kernel_set wr_kernel_set;

/** Build the tables for `wheels` wheels at `offsets` (m, multiples of the
 *  kernel's step after any adjust_step; distinct; |a_i - a_j| <= 1e4 m).
 *  set_cfg NULL: defaults.  Cost: one wr_kernel_create, one pass over the
 *  frequencies for all the cross tables and one matrix product per
 *  distinct nonzero offset difference (see "Cost" above).  `track` is only read during the call.
 *  @return the set or NULL with *err filled. */
WR_API wr_kernel_set *wr_kernel_set_create(const wr_track *track, const wr_kernel_config *kernel_cfg,
                                           int wheels, const double *offsets,
                                           const wr_kernel_set_config *set_cfg, wr_error *err);

/** A set from tables of your own: `wheels` wheels at offsets (multiples of
 *  step), P phases, time step dt (s), travel per step (m); for each pair
 *  (i, j) at index i * wheels + j: lag_first[.] >= 0, lags[.] >= 0 and
 *  tables[.] pointing to [P][lags] values (m/N; NULL when lags = 0).  The
 *  self pairs need lag_first = 0 and lags >= 1.  Copied.
 *  @return the set or NULL with *err filled. */
WR_API wr_kernel_set *wr_kernel_set_from_tables(int wheels, const double *offsets, int phases,
                                                double dt, double step, const int *lag_first,
                                                const int *lags, const double *const *tables,
                                                wr_error *err);

WR_API void wr_kernel_set_destroy(wr_kernel_set *set);

/** Number of wheels (0 for NULL). */
WR_API int wr_kernel_set_wheels(const wr_kernel_set *set);

/** Geometry shared by all tables: P phases, M + 1 lags of the self tables,
 *  time step dt (s), travel per step (m). */
WR_API void wr_kernel_set_size(const wr_kernel_set *set, int *phases, int *lags, double *dt,
                               double *step);

/** Offset of wheel i (m), as given. */
WR_API double wr_kernel_set_offset(const wr_kernel_set *set, int i);

/** Table of receiver i, source j: read-only [P][lags] (m/N), entry
 *  [p][k - lag_first] = K_ij[p][k]; NULL with *lags = 0 for a dropped pair
 *  or bad indices.  Valid until wr_kernel_set_destroy. */
WR_API const double *wr_kernel_set_table(const wr_kernel_set *set, int i, int j, int *lag_first,
                                         int *lags);

/** The cross_precision the set was made with (WR_CROSS_SINGLE for a set
 *  from wr_kernel_set_from_tables and for NULL). */
WR_API int wr_kernel_set_cross_precision(const wr_kernel_set *set);

/** Bytes held by all tables. */
WR_API size_t wr_kernel_set_bytes(const wr_kernel_set *set);

/** The single-wheel kernel of the set (the self table at phase 0 of the
 *  reference point: wheel i's self table is its rows shifted by A_i), owned
 *  by the set; NULL for NULL. */
WR_API const wr_kernel *wr_kernel_set_kernel(const wr_kernel_set *set);

/* ------------------------------------------------------------------ */
/* Vehicle                                                             */
/* ------------------------------------------------------------------ */

typedef struct wr_vehicle_config {
    int dofs;               /* n >= wheels */
    int wheels;             /* N >= 1, the kernel set's */
    const double *mass;     /* [n*n] row-major, symmetric positive definite (kg, kg m^2) */
    const double *damping;  /* [n*n] symmetric, or NULL (zero) (N s/m ...) */
    const double *stiffness; /* [n*n] symmetric, or NULL (zero) (N/m ...) */
    const double *force;    /* [n] constant forces (N, N m), downward positive */
    const int *wheel_dof;   /* [N] distinct dof indices in [0, n) */
} wr_vehicle_config;

/* ------------------------------------------------------------------ */
/* Vehicle interface                                                    */
/* ------------------------------------------------------------------ */

/* The stepper talks to the vehicle only through these operations on an
 * opaque content (in the manner of SUNDIALS' vectors: a table of function
 * pointers and a content pointer).  The linear vehicle above is one
 * implementation (wr_vehicle_linear_model), the bump-stop vehicle below a
 * second; a user may supply a third.  N wheels, n dofs; z are the wheel
 * displacements (m, downward), Q the contact forces on the wheels (N,
 * upward on the wheel, downward on the rail), both [N].
 *
 * A step is predict, then correct, then commit; a step the stepper refuses
 * stops after predict or correct, and the vehicle must then be as before
 * the step (predict and correct only stage: nothing is kept until commit).
 * Over the step the contact forces are linear in time; the vehicle's wheel
 * displacements at the step's end must be z = zhat - H Q_n exactly for the
 * zhat and H that predict returned (a non-linear vehicle linearises, or
 * chooses its regime, at the start of the step).  Return 0 for success;
 * start and correct return 1 + the first dof whose staged state is not
 * finite; statics and nyquist a negative status. */
/* Stage the initial state: the wheels at z, the other dofs in static
 * equilibrium with them (static_start = 1) or at 0 (0: a rest start),
 * velocities zero, the step's contact forces Q. */
typedef int (*wr_vehicle_start_fn)(void *content, int static_start, const double *z,
                                   const double *Q);
/* This step's wheel displacements zhat with zero contact forces at its
 * end, and the instantaneous compliance H [N][N] (m/N, symmetric).  Also
 * called once before start, to check H against the rail's compliance. */
typedef int (*wr_vehicle_predict_fn)(void *content, double *zhat, double *H);
/* Stage the step's end for its contact forces Q; the wheels into z. */
typedef int (*wr_vehicle_correct_fn)(void *content, const double *Q, double *z);
/* Keep the staged state. */
typedef void (*wr_vehicle_commit_fn)(void *content);
/* Statics: with the wheels held at z and loaded by Q (the other dofs in
 * equilibrium), the wheels' out-of-balance force res = Q - Q_v(z) (N)
 * and J = d res / d z [N][N] (N/m).  WR_EINVAL if the vehicle has no
 * static equilibrium (a dof not held by springs). */
typedef int (*wr_vehicle_statics_fn)(void *content, const double *z, const double *Q,
                                     double *res, double *J);
/* Step limit: the discrete vehicle's response at the Nyquist frequency,
 * z = -W Q [N][N] (m/N; -dt^2 / (12 m) for a rigid wheel of mass m), and
 * mass[i] = m when wheel i is such a lone rigid mass, else 0. */
typedef int (*wr_vehicle_nyquist_fn)(void *content, double *W, double *mass);
/* The constant forces at the wheel dofs (N): a rest start's loads for
 * the step limit when the vehicle has no statics. */
typedef void (*wr_vehicle_wheel_force_fn)(void *content, double *f);
/* The committed state: x [n], v [n] (either may be NULL). */
typedef void (*wr_vehicle_state_fn)(const void *content, double *x, double *v);
/* Free the content (NULL: the caller keeps it). */
typedef void (*wr_vehicle_destroy_fn)(void *content);

typedef struct wr_vehicle_ops {
    wr_vehicle_start_fn start;
    wr_vehicle_predict_fn predict;
    wr_vehicle_correct_fn correct;
    wr_vehicle_commit_fn commit;
    wr_vehicle_statics_fn statics;
    wr_vehicle_nyquist_fn nyquist;
    wr_vehicle_wheel_force_fn wheel_force;
    wr_vehicle_state_fn state;
    wr_vehicle_destroy_fn destroy;
} wr_vehicle_ops;

typedef struct wr_vehicle_model {
    const wr_vehicle_ops *ops;
    void *content; /* passed to every operation; one stepper at a time */
    int dofs, wheels;
    double dt;     /* the step it was discretised for (s): the set's */
} wr_vehicle_model;

/** The linear vehicle (wr_vehicle_config) as a model at step dt (s): the
 *  content owned by the model (destroy set).  Checks as wr_train_create.
 *  @return WR_OK or an error (model zeroed). */
WR_API int wr_vehicle_linear_model(const wr_vehicle_config *v, double dt, wr_vehicle_model *model,
                                   wr_error *err);

/* A bump stop: a one-sided spring between dofs a and b (b = -1: the
 * ground) that acts when the relative displacement d = x_a - x_b (m,
 * measured from the unloaded vehicle, x = 0) exceeds gap (>= 0):
 * a force stiffness (d - gap) pushing a back and b forward.  Between
 * steps the stop is open or closed by the state at the step's start. */
typedef struct wr_bump_stop {
    int dof_a, dof_b;
    double gap;       /* m, >= 0 */
    double stiffness; /* N/m, > 0 */
} wr_bump_stop;

#define WR_BUMP_STOPS_MAX 4

/** The linear vehicle v with `stops` (1..WR_BUMP_STOPS_MAX) bump stops, at
 *  step dt: one exact discretisation per regime (2^stops, each as the
 *  linear vehicle's with the closed stops' springs added), the regime of a
 *  step chosen by the state at its start (an error of first order in dt at
 *  the steps where a stop opens or closes).  Never closed: the linear
 *  vehicle bit for bit; always closed with gap 0: the linear vehicle with
 *  the stops' springs, bit for bit.  Statics: the regime consistent with
 *  the static state.  Step limit: for each wheel the worst regime's
 *  Nyquist response.  @return WR_OK or an error naming the stop. */
WR_API int wr_vehicle_bumpstop_model(const wr_vehicle_config *v, int stops,
                                     const wr_bump_stop *stop, double dt,
                                     wr_vehicle_model *model, wr_error *err);

/** Free a model's content (its destroy operation) and zero it; NULL and a
 *  zeroed model are no-ops.  A model given to wr_train_create_model belongs
 *  to the stepper. */
WR_API void wr_vehicle_model_free(wr_vehicle_model *model);

/* ------------------------------------------------------------------ */
/* N-wheel contact stepper                                             */
/* ------------------------------------------------------------------ */

typedef struct wr_train_config {
    const double *hertz; /* [N] C_H,i (N/m^1.5, > 0) */
    int start;           /* a wr_start */
    int phase0;          /* bay phase of the reference point at step 0, [0, P) */
} wr_train_config;

typedef struct wr_train wr_train;

/** Step limit dt_max (s) for this set, vehicle and contacts (see "Step
 *  limit"); +inf without load.  @return WR_OK or WR_EINVAL / WR_ESINGULAR. */
WR_API int wr_train_dt_limit(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                             const wr_train_config *cfg, double *dt_max, wr_error *err);

/** Create a stepper (copies the tables it uses and the vehicle's
 *  discretisation).  Refuses bad matrices (non-symmetric beyond 1e-12
 *  relative, mass not positive definite, damping or stiffness with a
 *  negative eigenvalue below -1e-10 of the largest |eigenvalue|: the
 *  message names the matrix and the eigenvalue, NaN), wheel dofs out of range or
 *  repeated, a dt above wr_train_dt_limit, and a static start whose
 *  non-wheel dofs are not held by springs.
 *  @return the stepper or NULL with *err filled. */
WR_API wr_train *wr_train_create(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                                 const wr_train_config *cfg, wr_error *err);
/** A stepper on a vehicle model (see "Vehicle interface"): model->dt must
 *  be the set's dt, model->wheels its wheels.  The stepper takes the model
 *  (its content is destroyed with the stepper, or at once on failure, by
 *  ops->destroy when set) and zeroes *model.  Refusals as wr_train_create.
 *  @return the stepper or NULL with *err filled. */
WR_API wr_train *wr_train_create_model(const wr_kernel_set *set, wr_vehicle_model *model,
                                       const wr_train_config *cfg, wr_error *err);
WR_API void wr_train_destroy(wr_train *t);
WR_API const char *wr_train_errmsg(const wr_train *t);
WR_API int wr_train_wheels(const wr_train *t);

/** Static wheel loads Q0_i (N) of the start (the vehicle's, on the rail;
 *  zero history for WR_START_REST, but still the static solution). */
WR_API int wr_train_static_loads(const wr_train *t, double *loads);

/** One step with roughness r[i] (m, at wheel i, positive downward; NULL:
 *  smooth).  out (may be NULL) receives out[3 i + 0..2] = Q_i (N), w_i (m,
 *  rail under wheel i), z_i (m, wheel i).  @return WR_OK or the flags
 *  WR_INFO_CONTACT_LOST (some wheel has Q = 0 this step),
 *  WR_INFO_NEAR_CRITICAL, WR_INFO_NOT_PASSIVE and WR_INFO_SELF_EXCITED
 *  (see "Passivity"), or WR_EINVAL (r not finite or |r| above 1 m,
 *  overflow; the stepper is left unchanged and usable: the next step is
 *  the one the refused step would have been) or WR_EINTERNAL. */
WR_API int wr_train_step(wr_train *t, const double *r, double *out);

/** n steps: r [n][N] (NULL: smooth), outputs [n][N] row-major (step x
 *  wheel), each may be NULL.  @return WR_OK, the OR of the steps' flags,
 *  or the first error (outputs filled up to that step). */
WR_API int wr_train_run(wr_train *t, size_t n, const double *r, double *force, double *rail,
                        double *wheel);

/** The margin of each of `count` complex N x N receptance matrices A
 *  ([count][N][N][2], re then im, m/N) as defined under "Passivity": the
 *  largest eigenvalue of (A - A^H)/2i (m/N).  margin [count].
 *  @return WR_OK or WR_EINVAL (wheels outside [1, 64], NULL, not finite). */
WR_API int wr_passivity_margin(int wheels, size_t count, const double *A, double *margin,
                               wr_error *err);

/** The passivity scan of a set's tables ("Passivity"; wr_passivity in
 *  wr_contact.h).  Cost: one FFT per pair of at least 4 x the longest lag.
 *  @return WR_OK, WR_EINVAL or WR_ENOMEM. */
WR_API int wr_kernel_set_passivity(const wr_kernel_set *set, wr_passivity *out, wr_error *err);

/** The flags of every step since create OR-ed (WR_INFO_*; 0 for NULL);
 *  WR_INFO_NOT_PASSIVE and WR_INFO_NEAR_CRITICAL already before the first. */
WR_API int wr_train_flags(const wr_train *t);

/** The passivity of the stepper's tables, scanned at create.
 *  @return WR_OK or WR_EINVAL (NULL). */
WR_API int wr_train_passivity(const wr_train *t, wr_passivity *out);

/** Steps done; steps in which wheel i had no contact (0 for bad i). */
WR_API size_t wr_train_steps(const wr_train *t);
WR_API size_t wr_train_lost_steps(const wr_train *t, int i);

/** Bytes of the history tables the stepper reads at its steps (its copies:
 *  self rows in double, cross rows in the set's cross_precision, one copy
 *  per group of pairs whose tables are row shifts of one another); 0 for
 *  NULL. */
WR_API size_t wr_train_table_bytes(const wr_train *t);

/** The vehicle's state after the last step: x[n] (m, rad) and v[n]
 *  (m/s, rad/s), each may be NULL.  @return WR_OK or WR_EINVAL. */
WR_API int wr_train_vehicle_state(const wr_train *t, double *x, double *v);

#ifdef __cplusplus
}
#endif
#endif /* WR_TRAIN_H */
