/*
 * wr_kernel.h — the moving-wheel kernel table K[p][k], the rail's response
 * at the wheel that the contact stepper (wr_contact.h) convolves with the
 * force history.  Included by wr.h; conventions as there.
 *
 * The wheel moves at speed V; step n is at x_n = V n dt, and the bay is a
 * whole number P of steps: bay = P V dt.  With the contact force piecewise
 * linear between steps, Q(tau) = sum_m Q_m phi_m(tau) (hat functions of
 * half-width dt centred at t_m), and each hat's source frozen at x_m (its
 * centre; the hat is symmetric, so the error is second order in V dt),
 *     w(x_n, t_n) = sum_{k=0..M} K[p][k] Q_{n-k},   p = n mod P,
 *     K[p][k] = int g(x_p, x_p - k V dt, s) phi(s - k dt) ds   (m/N),
 * with phi the unit hat and, for k = 0, only its causal half s in [0, dt]
 * (the Heaviside truncation).  K[p][0] is the instantaneous compliance of
 * the current step.
 *
 * How the table is computed: directly from the receptance, NOT by sampling
 * g(t) (wr_green.h's g is a diagnostic).  In the frequency domain the hat
 * integrals are exact: phi transforms to dt sinc^2(w dt / 2) e^{i w k dt},
 * the half hat to dt (e^z - 1 - z)/z^2 with z = i w dt, so
 *     K[p][k] = (dw/pi) sum_j Re[G(x_p, x_p - k V dt, w_j) Phi_k(w_j)]
 *               + tail and head corrections
 * on the midpoint grid of wr_green.h.  The separable Bloch form of G
 * (receiver factor x source factor x lambda^n across cells) turns the sum
 * over frequencies and sources into one real matrix product.  The
 * shear-wave tail (beyond f_max) and the hysteretic head (the jump of G at
 * w = 0) are the same closed forms as g's (wr_green.h): their exact hat
 * integrals replace their grid sums per lag.  The product runs on
 * `threads` threads through BLAS DGEMM when libwr is built with one (the
 * serial BLIS; libwr changes no BLAS setting) or its built-in blocked
 * loop (make CORE=1, or builtin_product); the work is split so that every
 * sum runs in the same order whatever the thread count: results do not
 * depend on it.
 */
#ifndef WR_KERNEL_H
#define WR_KERNEL_H

#include "wr_green.h" /* wr_grid_config */

#ifdef __cplusplus
extern "C" {
#endif

/* Plausibility limits (refused beyond, naming the field): a moving load
 * faster than twice the longitudinal wave speed of steel (5.2 km/s) is no
 * vehicle, and a track response lasting longer than 10 s is no damped
 * track (the publication's decays in milliseconds). */
#define WR_SPEED_MAX 1e4  /* m/s */
#define WR_MEMORY_MAX 10.0 /* s */

typedef struct wr_kernel_config {
    double speed;  /* V, m/s, in (0, WR_SPEED_MAX] */
    double step;   /* travel per step V dt, m (the paper: 0.002) */
    double memory; /* s, in (0, WR_MEMORY_MAX]: lags k = 0..M with M = ceil(memory / dt) */
    int adjust_step; /* if nonzero, round P = bay/step to the nearest
                        integer and use step = bay/P; else refuse a step
                        that does not divide the bay (1e-9 relative) */
    int threads;   /* worker threads, >= 1 */
    wr_grid_config grid; /* grid.period = 0: automatic,
                            wr_kernel_auto_period(memory); an explicit
                            period must be >= memory */
    double phase_spacing; /* m, fine steps (below): exact rows about every
                            phase_spacing of bay phase, the others
                            interpolated.  0: automatic, every row exact
                            when the bay has at most
                            WR_KERNEL_EXACT_PHASES steps, else 2 mm; a
                            value <= step: every row exact.  Must be 0 or
                            in (0, bay / 8] */
    int builtin_product; /* nonzero: the built-in matrix product even when
                            libwr has a BLAS (the table of a core-only
                            build; the two differ by ~1e-15 of max |K|) */
} wr_kernel_config;

/** Fine steps.  The exact table costs ~P^2 (P = bay / step rows, each
 *  with sources at every step of the memory): 272 rows at 2 mm, but 907
 *  at 20 us and 30 m/s, 5440 at 20 us and 5 m/s.  At a fixed lag k, K[p][k]
 *  varies smoothly with the phase p (receiver and source move together)
 *  except for slope kinks where the receiver or the source passes an
 *  attachment.  Above WR_KERNEL_EXACT_PHASES rows (or with a
 *  phase_spacing above the step) the table is computed exactly at rows
 *  about every phase_spacing, at the attachments' phases, and for sources
 *  at the attachments' phases; the other entries are cubic Lagrange
 *  interpolants in p at their lag through the exact entries nearest them
 *  on their side of every kink (lower order next to a kink).  K[p][0]
 *  and the tail and head corrections stay exact.  Cost ~ (bay /
 *  phase_spacing) P.  Error at 2 mm spacing: below 1e-5 of max |K| for
 *  the publication's tracks (the tests bound it at 1e-4; docs/model.md). */
#define WR_KERNEL_EXACT_PHASES 400

/** V = 60 m/s, step = 2 mm, memory = 0.1 s, adjust_step = 0, threads = 2,
 *  grid: T automatic (0), f_max = 15 kHz (see wr_grid_config_init for alpha),
 *  phase_spacing = 0 (automatic), builtin_product = 0.
 *  At 15 kHz the table entries are accurate to about 1e-3 (K[p][0]) and
 *  better for k > 0; f_max = 30 kHz gives about 1e-4 (see the tests).
 *  The 2 mm step is too long for the contact stepper below about 1 m/s
 *  (see wr_contact_dt_limit). */
WR_API void wr_kernel_config_init(wr_kernel_config *cfg);

/** The automatic grid period for a kernel of this memory (s): memory +
 *  0.05 s.  The grid's aliased copies g(t +- T) then start 50 ms beyond the
 *  last lag, where g without its closed-form tail and head is negligible.
 *  Pure function, thread-safe. */
WR_API double wr_kernel_auto_period(double memory);

typedef struct wr_kernel wr_kernel;

/** Build the table (the expensive call).  Refuses bad values, a step that
 *  does not divide the bay, a time step step / speed outside (0, 1] s, and
 *  tables or work arrays (about 8 P (M + 2 P) bytes) over 2 GiB, before
 *  allocating.  `track` is only read during the call.
 *  @return the kernel or NULL with *err filled. */
WR_API wr_kernel *wr_kernel_create(const wr_track *track, const wr_kernel_config *cfg,
                                   wr_error *err);
WR_API void wr_kernel_destroy(wr_kernel *k);

/** The speed-independent half of a build, for one track at several
 *  speeds.  The frequency grid depends on the memory (through the
 *  automatic period), f_max and alpha, and the phase positions p * step on
 *  the step: neither on the speed.  So the Bloch data of every frequency
 *  (receiver and source factors R_j(p), S_j(q) and lambda_j, and their
 *  omega -> 0+ values) and the track's critical speed can be computed once
 *  and shared by the kernels of every speed: about a quarter of a paper
 *  kernel's build (272 phases, 15 kHz, memory 0.1 s).
 *
 *  Memory: N_freq x P x 64 bytes (N_freq = ceil(f_max T)); 2250 x 272 at
 *  the paper's settings is 39 MB (T = 0.15 s).  Refused over 2 GiB. */
typedef struct wr_kernel_waves wr_kernel_waves;

/** Compute the waves of `track` for kernels of `cfg` (checked as by
 *  wr_kernel_create, its speed included, but the speed is not used; the
 *  work runs on cfg->threads threads).  `track` is only read during the
 *  call; the waves remember its address to refuse another track later, so
 *  keep that handle alive (and unchanged) while they serve it.
 *  @return the waves (free with wr_kernel_waves_destroy) or NULL with *err. */
WR_API wr_kernel_waves *wr_kernel_waves_create(const wr_track *track, const wr_kernel_config *cfg,
                                               wr_error *err);
WR_API void wr_kernel_waves_destroy(wr_kernel_waves *waves);

/** The bytes the waves hold (0 for NULL). */
WR_API size_t wr_kernel_waves_bytes(const wr_kernel_waves *waves);

/** wr_kernel_create with the Bloch data of `waves`: the same table, bit
 *  for bit (the same calls in the same order), for any speed, memory and
 *  thread count whose resolved grid (period, f_max, alpha) and step (after
 *  adjust_step) are the waves' on the same track handle; anything else is
 *  refused with a message naming the parameter and both values.  `waves`
 *  is only read: several threads may build kernels from one waves object
 *  at once.  @return the kernel or NULL with *err filled. */
WR_API wr_kernel *wr_kernel_create_with(const wr_track *track, const wr_kernel_waves *waves,
                                        const wr_kernel_config *cfg, wr_error *err);

/** A kernel from a table of your own (e.g. another rail model): P phases,
 *  `lags` = M + 1 lags, step time dt (s, in (0, 1]) and travel per step (m,
 *  in (0, WR_BAY_MAX]); the table
 *  [P][lags] (m/N) is copied.  @return the kernel or NULL with *err. */
WR_API wr_kernel *wr_kernel_from_table(int phases, int lags, double dt, double step,
                                       const double *table, wr_error *err);

/** Table geometry: P phases, M + 1 lags, time step dt (s), travel per step
 *  (m, possibly adjusted). */
WR_API void wr_kernel_size(const wr_kernel *k, int *phases, int *lags, double *dt,
                           double *step);

/** Read-only pointer to the table, row-major [P][M+1] (m/N), valid until
 *  wr_kernel_destroy. */
WR_API const double *wr_kernel_table(const wr_kernel *k);

/** The critical speed (m/s, wr_track_critical_speed) of the track the
 *  kernel was built for, or 0 for a kernel from a table (unknown). */
WR_API double wr_kernel_critical_speed(const wr_kernel *k);

/** The configuration actually used (after any step adjustment; the
 *  automatic grid period resolved; phase_spacing the spacing of the exact
 *  rows, = step when every row is exact). */
WR_API void wr_kernel_get_config(const wr_kernel *k, wr_kernel_config *cfg);

#ifdef __cplusplus
}
#endif
#endif /* WR_KERNEL_H */
