/*
 * wr_stretch.h — moving wheels over a finite, non-periodic stretch of track
 * in the time domain: Timoshenko rail finite elements, the layout's
 * attachments with their causal damping laws, Newmark time stepping, Hertz
 * contact with loss of contact, absorbing buffer zones at the ends.
 * Included by wr.h; conventions as there (SI units, downward positive).
 * docs/stretch.md describes the model, the ends and their measured
 * reflection, and the cross-checks.
 *
 * Layout.  The stretch is described by the same wr_finite_config as the
 * frequency-domain finite solver (wr_finite.h), so one layout file drives
 * both.  Its attachments are put where wr_finite puts them (same sorting,
 * snapping and overlap checks).  An end of kind WR_END_PERIODIC becomes an
 * absorbing buffer: `buffer` metres of the end's periodic track (its rail
 * and its cells, placed as wr_finite places the end track's cells) with a
 * graded rail damping to ground c(s) = buffer_damping (s / buffer)^2 per
 * kg of rail (s the depth into the buffer), closed by a free rail end.  A
 * free, pinned or clamped end stays that end, without buffer.
 *
 * Rail.  Two-node Timoshenko elements (w and theta per node, theta
 * positive when dw/dx > 0) with the interdependent cubic interpolation
 * (exact static stiffness, no shear locking) and its consistent mass
 * (translation and rotary inertia); or lumped mass.  Nodes at the ends and
 * at every attachment; gaps split into equal elements no longer than
 * `element` (0: automatic, a sixth... see WR_STRETCH_PER_WAVELENGTH).
 *
 * Laws.  Every spring of every attachment and the rail's E (with G in
 * proportion) must be causal: viscous (a spring and a dashpot), prony
 * (the static spring and one Maxwell branch per term, an internal force
 * updated exactly for a displacement linear over the step), or hysteretic
 * with eta = 0 (a plain spring).  A hysteretic spring with eta > 0 is
 * refused (not causal: it has no time-domain model) naming the spring; its
 * causal twin is wr_law_constant_loss, that of a whole track
 * wr_track_config_make_causal.  The zener law is refused too (its
 * fractional derivative has no finite state): fit a prony law to it
 * (wr_law_constant_loss or the fit-damping tools).  Measured tables are
 * refused (a table over frequency has no causal time-domain model here).
 *
 * Time stepping.  Newmark's average-acceleration rule (gamma = 1/2,
 * beta = 1/4): unconditionally stable, second order, without numerical
 * dissipation (a free vibration of an undamped stretch keeps its energy
 * to rounding).  The effective matrix K + G_branches + (2/dt) C +
 * (4/dt^2) M is real, sparse, symmetric positive definite and constant:
 * factorised once in create (KLU checks it; a narrow band after
 * reordering, as a rail's is, is solved by banded Cholesky).  Per step one
 * solve (the load-free predictor); a wheel's
 * compliance vector is combined from cached columns of the inverse at the
 * four nodes its force is spread on (one new solve, and six static ones,
 * whenever it enters an element).  Nothing is allocated after create.
 *
 * Resolution.  f_max (Hz) is the highest frequency the run must resolve.
 * Refused with a message naming the value: an element longer than the
 * rail's shortest bending wavelength at f_max over
 * WR_STRETCH_PER_WAVELENGTH_MIN, or a step dt with Newmark's period error
 * (omega dt)^2 / 12 above 5 % at f_max (dt > 0.124 / f_max).
 *
 * Wheels.  Up to WR_STRETCH_MAX_WHEELS rigid wheels at one speed, wheel i
 * at x_i(t) = x0_i + speed t (t = n dt after n steps), each with its mass,
 * static load and Hertz constant: M_w z'' = Q0 - Q, Q = C_H max(0,
 * z - w - r)^{3/2}, w the rail under the wheel, r the roughness at the
 * wheel (positive downward, wr_source_sample / wr_roughness give it).  The
 * wheel is integrated with the same Newmark rule; the contact equations
 * of a step are solved by Newton's method on the compressions (one wheel:
 * the scalar root of the contact stepper).  Start: static equilibrium of
 * the wheels at rest on the stretch at x0 (WR_START_STATIC) or unloaded
 * touching (WR_START_REST).  A vehicle (cfg.vehicle, any wr_vehicle_ops
 * model) may replace the rigid wheels' dynamics: its predicted wheels and
 * instantaneous compliance enter the contact equations.  A layout's
 * ballast gaps (wr_finite_config.gaps) make those sleepers' ballasts
 * unilateral contacts, solved with the wheels each step (docs/stretch.md,
 * "A hanging sleeper with a gap").  Fixed-point forces (a shaker, a harmonic
 * load) may be applied at any step, with or without wheels.
 *
 * Outputs.  Per step and wheel: contact force, rail under the wheel, wheel
 * displacement (wr_stretch_step / wr_stretch_run into caller-owned
 * arrays).  Per attachment at the current step (wr_stretch_support_values)
 * and as a running envelope of maxima and minima since create
 * (wr_stretch_envelope): the force in each spring (spring 0 of a sleeper
 * is the pad, spring 1 the ballast; positive in compression, the static
 * wheel load included, the track's own weight not), the rail displacement
 * at the attachment and the displacement of each internal mass.
 *
 * Threads: a wr_stretch is used by one thread at a time.
 */
#ifndef WR_STRETCH_H
#define WR_STRETCH_H

#include <stddef.h>

#include "wr.h"
#include "wr_contact.h"
#include "wr_finite.h"

#ifdef __cplusplus
extern "C" {
#endif

#define WR_STRETCH_MAX_WHEELS 8
/* Automatic element: the shortest bending wavelength at f_max over this. */
#define WR_STRETCH_PER_WAVELENGTH 10.0
/* Refused: an element longer than that wavelength over this. */
#define WR_STRETCH_PER_WAVELENGTH_MIN 6.0
/* Refused: a step with (omega dt)^2 / 12 above this at f_max. */
#define WR_STRETCH_PERIOD_ERROR_MAX 0.05

/** One rigid wheel. */
typedef struct wr_stretch_wheel {
    double mass;  /* kg, (0, WR_MASS_MAX] */
    double hertz; /* C_H, N/m^1.5, > 0 */
    double load;  /* static load Q0, N, [0, WR_LOAD_MAX] */
    double x0;    /* position at t = 0, m, on the stretch */
} wr_stretch_wheel;

typedef struct wr_stretch_config {
    wr_finite_config layout; /* the stretch (read, copied by create) */
    double dt;               /* time step, s (> 0) */
    double speed;            /* wheel speed, m/s (>= 0) */
    double f_max;            /* highest frequency to resolve, Hz (default 5000) */
    double element;          /* longest rail element, m (0: automatic) */
    double buffer;           /* buffer length at each periodic end, m
                                (0: automatic, 20 m) */
    double buffer_damping;   /* c / m at the buffer's outer end, 1/s
                                (0: automatic, 4000) */
    int lumped;              /* nonzero: lumped rail mass (default consistent) */
    int start;               /* a wr_start: WR_START_STATIC (default) or WR_START_REST */
    int n_wheels;            /* 0 .. WR_STRETCH_MAX_WHEELS */
    wr_stretch_wheel wheel[WR_STRETCH_MAX_WHEELS];
    /* NULL: independent rigid wheels.  Else a vehicle (wr_train.h, e.g.
     * wr_vehicle_linear_model at this dt) whose `wheels` are the n_wheels
     * wheels: it replaces their masses and static loads (the static start
     * holds its wheels at z = 0 for their loads), and the stretch drives it
     * through its operations.  The caller keeps the model, which must
     * outlive the stretch and serve no other stepper meanwhile. */
    const struct wr_vehicle_model *vehicle;
} wr_stretch_config;

/** Defaults: wr_finite_config_init's layout (set x_end and the
 *  attachments), dt = 0 (must be set), speed 0, f_max 5000 Hz, automatic
 *  element and buffer, consistent mass, static start, no wheels; the
 *  publication's wheel (wr_contact_config_init) in wheel[0..] at x0 = 0. */
WR_API void wr_stretch_config_init(wr_stretch_config *cfg);

typedef struct wr_stretch wr_stretch;

/** Mesh, assemble, factorise; the static start.  Errors (NULL, *err
 *  filled naming the parameter and its value): WR_EINVAL (a bad layout as
 *  wr_finite_create reports it, a non-causal law, a measured table, an
 *  element or step that cannot resolve f_max, a wheel whose x0 is off the
 *  stretch or within an element of the modelled rail's ends; a travel that
 *  later leaves the stretch stops wr_stretch_step instead),
 *  WR_ENOMEM, WR_ESINGULAR (a static start on a stretch with no static
 *  support), WR_EUNAVAILABLE (a core-only build). */
WR_API wr_stretch *wr_stretch_create(const wr_stretch_config *cfg, wr_error *err);
WR_API void wr_stretch_destroy(wr_stretch *s);
WR_API const char *wr_stretch_errmsg(const wr_stretch *s);

/** One step to t_{n+1}.  r: roughness at each wheel (n_wheels values, m;
 *  NULL: smooth).  Fixed forces: nf downward forces F[i] (N) at xf[i] (m,
 *  on the modelled rail) acting at t_{n+1} (xf, F may be NULL when nf =
 *  0).  out (may be NULL): 3 n_wheels values per wheel i: Q (N), rail
 *  under the wheel w (m), wheel z (m).
 *  @return WR_OK, WR_INFO_CONTACT_LOST (a wheel without contact this
 *  step), or an error with nothing changed: WR_EINVAL (r or F not finite,
 *  |r| > 1 m, a force off the rail, a wheel that would leave the
 *  stretch), WR_EINTERNAL (no convergence, a non-finite state). */
WR_API int wr_stretch_step(wr_stretch *s, const double *r, size_t nf, const double *xf,
                           const double *F, double *out);

/** The state of wheel i now: out[0] = Q (N), out[1] = rail under the
 *  wheel w (m, the element's own deflection under the load included),
 *  out[2] = wheel z (m).  @return WR_OK or WR_EINVAL. */
WR_API int wr_stretch_wheel_state(const wr_stretch *s, int i, double out[3]);

/** How wheel i's force is put on the rail now: downward forces
 *  weight[k] Q at the nodes x[k], k < 4 (see "Wheels"); while the four
 *  nodes straddle a support its spring also carries the kink's offset
 *  (docs/stretch.md, "How the wheel's force reaches the rail").
 *  @return WR_OK or WR_EINVAL. */
WR_API int wr_stretch_wheel_load(const wr_stretch *s, int i, double x[4], double weight[4]);

/** n steps with roughness r[k n_wheels + i] (NULL: smooth); outputs
 *  [k n_wheels + i] (each may be NULL): force, rail, wheel.
 *  @return the OR of the steps' flags or the first error (outputs filled
 *  up to it). */
WR_API int wr_stretch_run(wr_stretch *s, size_t n, const double *r, double *force, double *rail,
                          double *wheel);

/** What wr_stretch_support_values reports per attachment. */
typedef enum wr_stretch_quantity {
    WR_STRETCH_SPRING0_FORCE = 0, /* N: pad of a sleeper, k1 of a damper, the spring */
    WR_STRETCH_SPRING1_FORCE = 1, /* N: ballast of a sleeper, k2 of a damper (else 0) */
    WR_STRETCH_RAIL = 2,          /* m: rail displacement at the attachment */
    WR_STRETCH_MASS1 = 3,         /* m: sleeper, oscillator mass, damper m1 (else 0) */
    WR_STRETCH_MASS2 = 4          /* m: damper m2 (else 0) */
} wr_stretch_quantity;
#define WR_STRETCH_N_QUANTITIES 5

/** Number of attachments modelled (the layout's, sorted by x, then none of
 *  the buffers': only the layout's are reported). */
WR_API size_t wr_stretch_support_count(const wr_stretch *s);
/** Copy the first min(n, count) attachment positions (m). */
WR_API size_t wr_stretch_support_x(const wr_stretch *s, size_t n, double *x);
/** The quantity q of each attachment now, into out[0 .. count-1].
 *  @return WR_OK or WR_EINVAL (NULL, unknown q, n < count). */
WR_API int wr_stretch_support_values(const wr_stretch *s, int q, size_t n, double *out);
/** The largest and smallest value of q of each attachment over the steps
 *  since create (the start state included); max or min may be NULL. */
WR_API int wr_stretch_envelope(const wr_stretch *s, int q, size_t n, double *max, double *min);

/** Rail displacement (m) now at n points x[i] (on the modelled rail),
 *  through the element shape functions.  @return WR_OK or WR_EINVAL. */
WR_API int wr_stretch_rail(const wr_stretch *s, size_t n, const double *x, double *w);

/** Energies now (J): kinetic of the track, strain of its springs, rail and
 *  branches, the wheels' kinetic energy, the Hertz springs' energy, and
 *  the work done on the track by the fixed forces since create
 *  (trapezoidal, as Newmark's rule balances it). */
typedef struct wr_stretch_energy {
    double kinetic, strain, wheel_kinetic, hertz, work;
} wr_stretch_energy;
WR_API int wr_stretch_get_energy(const wr_stretch *s, wr_stretch_energy *e);

/** steps: steps taken; lost_steps: those in which at least one loaded
 *  wheel was off the rail (zero contact force; per wheel, count the zeros of
 *  its force); solves: solutions with the factor (one matrix factorised once). */
typedef struct wr_stretch_info {
    size_t n_dof, n_nodes, n_elements, nnz_factor, steps, lost_steps, solves;
    double element;       /* longest element, m */
    double x_min, x_max;  /* the modelled rail, buffers included, m */
    double wavelength;    /* shortest bending wavelength at f_max, m */
    double period_error;  /* (omega_max dt)^2 / 12 */
    int n_branches;       /* Maxwell branches (internal forces) */
} wr_stretch_info;
WR_API void wr_stretch_get_info(const wr_stretch *s, wr_stretch_info *info);

#ifdef __cplusplus
}
#endif

#endif /* WR_STRETCH_H */
