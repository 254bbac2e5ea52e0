/*
 * wr_contact.h — the moving wheel on the rail: Hertz contact as a nonlinear
 * Volterra equation, stepped in time with a kernel table (wr_kernel.h).
 * Included by wr.h; conventions as there (downward positive).
 *
 * Equations at step n (t_n = n dt, wheel at x_n = (phase0 + n) step):
 *   rail    w_n = sum_{k=0..M} K[p_n][k] Q_{n-k},   p_n = (phase0 + n) mod P
 *   wheel   M_w z'' = Q0 - Q, with the force piecewise linear between steps
 *           (the kernel's quadrature), integrated exactly:
 *             v_n = v_{n-1} + dt/(2 M_w) (F_{n-1} + F_n),
 *             z_n = z_{n-1} + dt v_{n-1} + dt^2/(6 M_w) (2 F_{n-1} + F_n),
 *           F = Q0 - Q;
 *   contact delta_n = z_n - w_n - r_n;  Q_n = C_H delta_n^{3/2} if delta_n > 0,
 *           else Q_n = 0 (loss of contact).
 * r is the roughness at the wheel, positive DOWNWARD (a dip in the rail
 * surface reduces the compression).  Since K[p][0] > 0 the current force
 * enters w_n and z_n, so each step is an implicit scalar equation:
 * delta = A - B C_H delta^{3/2} with B = K[p][0] + dt^2/(6 M_w) > 0, which
 * has exactly one root in [0, A] when A > 0 (none with contact otherwise).
 * It is solved by Newton's method on delta started from the previous step
 * and safeguarded by bisection on the bracket [0, A]; converged when the
 * update is below 1e-14 A (the root is then exact to rounding).
 *
 * Initial state (the first step processed is step 0):
 *   WR_START_STATIC (default): the wheel has been rolling with Q = Q0 for
 *     the whole memory: Q_{n<=0} = Q0, w_0 = Q0 sum_k K[phase0][k] (the
 *     moving static deflection), z_0 = w_0 + (Q0/C_H)^{2/3} + r_0, v_0 = 0;
 *     the run starts near the moving static equilibrium.
 *   WR_START_REST: no history: Q_{n<=0} = 0, the wheel touches the rail
 *     (z_0 = r_0) at rest and the load Q0 is applied from t = 0.
 *
 * Step limit.  The scheme is stable only for dt below a limit set by the
 * local contact-wheel-rail system, linearised at the static load: the
 * Hertz spring k_H = 1.5 C_H^(2/3) Q0^(1/3), the wheel mass M_w and the
 * rail's compliance at the step frequency 1/(2 dt) as the scheme sees it,
 * K_N(p) = sum_k (-1)^k K[p][k].  The step-to-step alternating mode of
 * 1/k_H + W + K_N = 0 (W = -dt^2/(12 M_w), the wheel recurrence at that
 * frequency) grows when dt^2 > 12 M_w (1/k_H + K_N); with a rigid rail this
 * is the linear-acceleration limit w dt < 2 sqrt(3) of the wheel on the
 * Hertz spring (2.54 ms for the publication's wheel).  A negative K_N (the
 * rail acting as an added mass, ~80 kg on the soft pads) shortens it; a
 * positive one is not credited, since a complex mode then goes unstable at
 * 0.87-0.95 of the rigid-rail value.  So
 *     dt_max = 0.8 sqrt(12 M_w (1/k_H + min(0, min_p K_N(p))))
 * (wr_contact_dt_limit).  The publication's wheel on its tracks needs
 * dt <= 0.6-2 ms, depending on the pad: the old default of a 2 mm step is
 * too long below about 3-5 m/s.  wr_contact_create refuses a kernel whose dt
 * exceeds the limit.
 *
 * Cost: one dot product of length M per step over a cache-friendly copy of
 * the table (lags reversed) and a ring buffer of past forces; no allocation
 * after create.  A wr_contact is used by one thread at a time.
 */
#ifndef WR_CONTACT_H
#define WR_CONTACT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum wr_start { WR_START_STATIC = 0, WR_START_REST = 1 } wr_start;

/* Plausibility limits: a wheel heavier than 100 t (a whole loaded wagon)
 * or a static wheel load above 10 MN (1000 t) is a units slip. */
#define WR_MASS_MAX 1e5 /* kg */
#define WR_LOAD_MAX 1e7 /* N */

typedef struct wr_contact_config {
    double wheel_mass; /* M_w, kg, in (0, WR_MASS_MAX] */
    double hertz;      /* C_H, N/m^1.5 (> 0) */
    double load;       /* Q0, N, in [0, WR_LOAD_MAX] */
    int start;         /* a wr_start */
    int phase0;        /* bay phase of step 0, 0 <= phase0 < P */
} wr_contact_config;

/** The publication's wheel: M_w = 800 kg, C_H = 118.6 GN/m^1.5, Q0 = 70 kN;
 *  static start at phase 0. */
WR_API void wr_contact_config_init(wr_contact_config *cfg);

typedef struct wr_contact wr_contact;

/** The step-time limit dt_max (s) of the stepper for this wheel (cfg) and
 *  kernel (see "Step limit" above).  kernel = NULL gives the rigid-rail
 *  value 0.8 * 2 sqrt(3) sqrt(M_w / k_H), an upper bound for the kernels of
 *  wr_kernel_create, whose rail compliance is not credited when positive;
 *  use it to choose a first step.  *dt_max = 0 when the rail-contact loop
 *  is unstable at the kernel's dt for any wheel, +inf without load.  Note
 *  that K_N depends on dt: the limit is that of the kernel's own step.
 *  Cost O(P M).  @return WR_OK or WR_EINVAL (cfg invalid, NULL pointers). */
WR_API int wr_contact_dt_limit(const wr_kernel *kernel, const wr_contact_config *cfg,
                               double *dt_max, wr_error *err);

/** A time step to build the next kernel with when this kernel's dt exceeds
 *  the limit: the limit re-solved with the rail's negative Nyquist
 *  compliance scaled as dt^2 (the rail as an added mass m_r, K_N =
 *  -dt^2/(12 m_r)), dt_next = rigid / sqrt(1 + 0.64 * 12 M_w |K_N| / dt^2);
 *  the rigid-rail value when K_N >= 0.  An estimate (K_N is not exactly
 *  mass-like): check the new kernel with wr_contact_dt_limit.
 *  @return WR_OK or WR_EINVAL. */
WR_API int wr_contact_dt_guess(const wr_kernel *kernel, const wr_contact_config *cfg,
                               double *dt_next, wr_error *err);

/** Create a stepper.  The kernel's table is copied: the kernel may be
 *  destroyed afterwards.  Refuses (WR_EINVAL) a kernel whose dt exceeds
 *  wr_contact_dt_limit, with the limit and the step to use in the message.
 *  @return the stepper or NULL with *err filled. */
WR_API wr_contact *wr_contact_create(const wr_kernel *kernel, const wr_contact_config *cfg,
                                     wr_error *err);
WR_API void wr_contact_destroy(wr_contact *c);
WR_API const char *wr_contact_errmsg(const wr_contact *c);

/** One step with roughness r (m) at the wheel; out (may be NULL) receives
 *  the contact force Q (N), rail displacement at the contact w (m) and
 *  wheel displacement z (m).  @return WR_OK, or the flags
 *  WR_INFO_CONTACT_LOST (Q = 0 this step) and WR_INFO_NEAR_CRITICAL (the
 *  speed is >= WR_CRITICAL_RATIO of the kernel's track critical speed,
 *  wr_critical.h: results there are not predictions) OR-ed, or WR_EINVAL
 *  (r not finite or |r| above 1 m, or a step that would overflow; the
 *  stepper is left unchanged and usable) or WR_EINTERNAL. */
WR_API int wr_contact_step(wr_contact *c, double r, double out[3]);

/** Run n steps ("run until" n more steps are done) with roughness r[i]
 *  (m; NULL for a smooth rail).  Outputs (caller-owned, length n, each may
 *  be NULL): force (N), rail (m), wheel (m).  @return WR_OK, the OR of the
 *  steps' flags (WR_INFO_CONTACT_LOST if contact was lost at least once
 *  during the call, WR_INFO_NEAR_CRITICAL), or the first error (the outputs
 *  are then filled up to that step). */
WR_API int wr_contact_run(wr_contact *c, size_t n, const double *r, double *force,
                          double *rail, double *wheel);

/** The passivity of a stepper's tables (wr_train.h, "Passivity"): the
 *  largest margin (m/N) of the phase-averaged tables' receptance over
 *  20 Hz <= f <= band (margin 0 if band < 20 Hz), the frequency (Hz) where it is reached, the margin over
 *  the largest |A_ii| of the band (relative) and band = 1/(4 dt) (Hz).
 *  A relative margin above WR_PASSIVITY_TOLERANCE sets WR_INFO_NOT_PASSIVE. */
typedef struct wr_passivity {
    double margin;    /* m/N; <= 0: the tables only absorb energy */
    double frequency; /* Hz */
    double relative;  /* margin / max_f max_i |A_ii(f)| */
    double band;      /* Hz, the top of the band scanned */
} wr_passivity;

/* The relative margin above which tables are flagged: the cross tables'
 * lag cut (1e-6 of the largest self entry by default) moves the margin by
 * about that much, so a smaller positive margin is not a property of the
 * law. */
#define WR_PASSIVITY_TOLERANCE 1e-6

/** The flags of every step since create OR-ed (WR_INFO_*; 0 for NULL),
 *  WR_INFO_NOT_PASSIVE already before the first step. */
WR_API int wr_contact_flags(const wr_contact *c);

/** The passivity of the stepper's table, computed at create.
 *  @return WR_OK or WR_EINVAL (NULL). */
WR_API int wr_contact_passivity(const wr_contact *c, wr_passivity *out);

/** Steps done so far (the next step's index) and steps without contact. */
WR_API size_t wr_contact_steps(const wr_contact *c);
WR_API size_t wr_contact_lost_steps(const wr_contact *c);

#ifdef __cplusplus
}
#endif
#endif /* WR_CONTACT_H */
