/*
 * wr_decay.h — track decay rate (EN 15461:2008+A1:2010) from the exact
 * transfer receptances of the infinite periodic track, the Bloch waves of
 * the cell (decay per metre of each wave type, pass and stop bands) and
 * the ISO 3095:2013 lower limits of the vertical decay rate.  Included by
 * wr.h.
 *
 * The measurement the standard describes, done on the model:
 *   - an accelerometer fixed on the rail at x_a; a hammer force at
 *     x_a + d_n, d_n the 29 grid positions below (hammer moving in +x);
 *   - at every frequency line f of a one-third-octave band, the transfer
 *     frequency response A(x_n, f) = response at x_a per force at x_a + d_n,
 *     from the exact solver (wr_periodic, no truncation);
 *   - band energies E_n = sum over the lines of the band of |A(x_n, f)|^2;
 *   - DR = 4.343 / sum_n (E_n / E_0) dx_n  dB/m  (Formula 1, A.3).
 *
 * Grid (EN 15461 6.7 and Figure 2), in units of the sleeper bay, distances
 * from the accelerometer:
 *     0, 1/4, 1/2, ..., 5/2 (quarter bays), 3, 7/2, 4 (half bays),
 *     5, 6, 7, 8, then 10, 12, 16, 20, 24, 30, 36, 42, 48, 54, 66.
 * Weights (A.2): dx_n is the length of rail position n stands for, from
 * halfway to the previous position to halfway to the next; the direct
 * position covers 0 to halfway to the next (dx_0 = d_1 / 2) and the last one
 * is symmetrical about itself (dx_N = d_N - d_{N-1}).  For the standard grid
 * (bays): 1/8, 1/4 (x9), 3/8, 1/2, 1/2, 3/4, 1, 1, 1, 3/2, 2, 3, 4, 4, 5,
 * 6, 6, 6, 6, 9, 12; their sum is 72 bays = d_N + (d_N - d_{N-1}) / 2.
 *
 * Constant.  4.343 is the standard's rounding of 10 log10(e) =
 * 4.3429448...; libwr uses the exact value, so that a response
 * |A|^2 = exp(-2 beta x) integrated exactly gives 20 log10(e) beta =
 * 8.686 beta dB/m (relative difference from the printed constant 1.3e-5).
 *
 * Validity (clause 7 and 6.7).  The grid cannot measure a rate below
 * DR_min = 4.343 / d_N (Formula 2; d_N = 66 bays, 0.121 dB/m for a
 * 0.544 m bay): a band whose DR < 2 DR_min is flagged WR_DECAY_FLOOR (its
 * value is only an upper bound).  The response at the last position must be
 * at least 10 dB below the direct one, 10 log10(E_0 / E_N) >= 10 dB,
 * otherwise the band is flagged WR_DECAY_SHORT.  The formula can also not
 * exceed 4.343 / dx_0 (every position beyond the first silent: 63.9 dB/m
 * for a 0.544 m bay); no flag, but results near that ceiling are
 * saturated.
 *
 * Quantity summed.  Per line the ratio |A(x_n)|^2 / |A(x_0)|^2 is the same
 * for receptance G, mobility i omega G and accelerance -omega^2 G, but the
 * band sums weight the lines by |omega|^0, ^2 or ^4, so the three give
 * slightly different band ratios (exactly equal with one line per band, or
 * when the spatial decay does not vary across the band).  The default is
 * the accelerance, what a hammer and an accelerometer measure.
 *
 * Frequency lines.  lines_per_band lines per band, equally spaced in Hz
 * at the centres of equal sub-intervals of [lower, upper) (the band edges
 * of wr_band_edges): f_m = lower + (m + 1/2) (upper - lower) / lines.  Equal
 * spacing in Hz, like the constant resolution of a measured FFT, makes the
 * band sum a midpoint rule for the integral of |A|^2 over the band.
 *
 * Accelerometer.  Default (x_accel = NaN): at the first rail damper
 * (a kind the attachment table marks as an absorber: WR_ATTACH_DAMPER) of
 * the cell when there is one, else at mid-bay, half a bay from the first
 * sleeper (a support: WR_ATTACH_SLEEPER), or from the first
 * attachment of any kind when there is no sleeper, or at bay/2 when there is
 * none.  EN 15461 puts the accelerometer at mid-span; for the publication's
 * tracks the damper is at mid-bay, so both readings coincide.  The paper
 * tracks are symmetric about mid-bay, so hammering in -x would give the same.
 *
 * Threads: every function here is reentrant.  wr_decay_rate and
 * wr_decay_bloch create and destroy their own solver workspaces (they
 * allocate per call) and may share an immutable wr_track between threads.
 */
#ifndef WR_DECAY_H
#define WR_DECAY_H

#include <stddef.h>

#include "wr.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Number of positions of the EN 15461 grid. */
#define WR_DECAY_NPOINTS 29

/** The EN 15461 grid scaled by `spacing` (m; 1 gives sleeper bays):
 *  x[n] = d_n * spacing and its weights dx[n] (A.2), n = 0..28 (dx may be
 *  NULL).  @return WR_OK or WR_EINVAL (spacing not in (0, WR_BAY_MAX], x
 *  NULL). */
WR_API int wr_decay_grid(double spacing, double *x, double *dx);

/** Weights dx[n] (A.2) of any grid of n >= 2 positions x[0] = 0 < x[1] <
 *  ... < x[n-1] (any length unit).  @return WR_OK or WR_EINVAL (the message
 *  names the offending position). */
WR_API int wr_decay_weights(size_t n, const double *x, double *dx, wr_error *err);

/** Formula 1 on a grid x[0..n-1] (m, as wr_decay_weights) with band
 *  energies e[n] (|A|^2 in any unit, e[0] > 0, e[n] >= 0):
 *  *dr = 10 log10(e) / sum_n (e[n] / e[0]) dx_n in dB/m.  This is the
 *  standard's arithmetic alone, for synthetic or measured data.
 *  @return WR_OK or WR_EINVAL (bad grid, e not finite, e[0] <= 0, e[n] < 0,
 *  dr NULL). */
WR_API int wr_decay_formula(size_t n, const double *x, const double *e, double *dr,
                            wr_error *err);

/** Which frequency response is summed over the lines of a band. */
typedef enum wr_decay_quantity {
    WR_DECAY_ACCELERANCE = 0, /* -omega^2 G, (m/s^2)/N (default) */
    WR_DECAY_MOBILITY = 1,    /* i omega G, (m/s)/N */
    WR_DECAY_RECEPTANCE = 2   /* G, m/N */
} wr_decay_quantity;

/** Validity flags per band (bits). */
typedef enum wr_decay_flag {
    WR_DECAY_FLOOR = 1, /* DR < 2 DR_min = 2 x 4.343 / x_max: an upper bound only */
    WR_DECAY_SHORT = 2  /* last position less than 10 dB below the first */
} wr_decay_flag;

/** Settings of wr_decay_rate; fill with wr_decay_config_init, then edit. */
typedef struct wr_decay_config {
    int k_first, k_last; /* band numbers (wr_spectra.h), default 20..37 = 100..5000 Hz */
    int lines_per_band;  /* frequency lines per band, 1..4096, default 64 */
    int quantity;        /* a wr_decay_quantity, default WR_DECAY_ACCELERANCE */
    double x_accel;      /* accelerometer position, m, within +-WR_POSITION_MAX / 2; NaN:
                            the default above */
    double spacing;      /* grid unit, m, at most WR_BAY_MAX; 0 (default): the track's bay */
} wr_decay_config;

/** Defaults: bands 100 Hz (k = 20) to 5000 Hz (k = 37, EN 15461 6.6 asks
 *  at least that range), 64 lines per band (for the paper tracks within
 *  0.05 % of the 1024-line limit; 8 lines are 10 % off in the stiff-pad
 *  pinned-pinned band), accelerance, default accelerometer, grid in units
 *  of the track's bay. */
WR_API void wr_decay_config_init(wr_decay_config *cfg);

/** @return the default accelerometer position of `track` (m, in [0, bay)),
 *  as described above, or NaN for a NULL track. */
WR_API double wr_decay_accelerometer(const wr_track *track);

/** Decay rate per band k = k_first + i, i = 0..nb-1 (nb = k_last - k_first
 *  + 1): dr[i] in dB/m; drop_db[i] = 10 log10(E_0 / E_N), the level of the
 *  last position below the direct one (may be NULL); flags[i] a
 *  combination of wr_decay_flag (may be NULL); energy[29 i + n] = E_n, the
 *  band energy at grid position n in the unit of the quantity squared
 *  (may be NULL).  cfg NULL means the defaults.  Cost: nb * lines * (one
 *  set_omega + 29 set_source + 29 eval); allocates one solver workspace.
 *  @return WR_OK, WR_EINVAL (bad config: the message names the field),
 *  WR_ENOMEM, or an error of the exact solver (WR_ESINGULAR, WR_EINTERNAL)
 *  with its message and the frequency. */
WR_API int wr_decay_rate(const wr_track *track, const wr_decay_config *cfg, double *dr,
                         double *drop_db, int *flags, double *energy, wr_error *err);

/** Loss factor every element gets in the loss-free twin used to tell pass
 *  bands from stop bands (a tiny positive value keeps the decaying-wave
 *  selection and the resonances of the supports well defined). */
#define WR_DECAY_TWIN_ETA 1e-6
/** Decay per cell (nepers) below which a wave of the loss-free twin counts
 *  as propagating: its loss alone gives about 1e-5 per cell, a stop band
 *  O(0.01..1) except within a vanishing distance of the band edges. */
#define WR_DECAY_TWIN_TOL 1e-3

/** Bloch waves of the track at nf frequencies omega[f] (rad/s, any sign):
 *  decay[2f + j] = 20 log10(e) |ln |lambda_j|| / bay, the decay per metre
 *  (dB/m) of wave type j, sorted so that j = 0 is the less attenuated (the
 *  propagating bending wave) and j = 1 the more attenuated (the near-field
 *  type below the second cut-on); phase[2f + j] = |arg lambda_j| in
 *  [0, pi], the phase change per cell (rad; may be NULL); pass[f] (may be
 *  NULL) = 1 in a pass band, 0 in a stop band, where a pass band is where
 *  at least one wave type propagates (|ln |lambda|| < WR_DECAY_TWIN_TOL)
 *  in the loss-free twin of the track (every loss factor replaced by
 *  WR_DECAY_TWIN_ETA; a measured attachment's k_imag by WR_DECAY_TWIN_ETA
 *  times |k_real|).  Stop bands are where the undamped cell blocks every
 *  wave: below the track's cut-on, around the resonances of the supports
 *  (the half-sleeper between pad and ballast, the damper's masses) and in
 *  the Bragg bands where the phase per cell is near pi or 0 (a wavelength
 *  of two bays or one).  The damped decay peaks in stop bands (Bragg
 *  reflection counts as decay along the rail).  At the pinned-pinned
 *  frequency, the edge of the first Bragg band where the standing wave has
 *  its nodes at the sleepers, the supports do nothing and the decay dips
 *  to nearly the free rail's; a damper at mid-bay sits at the antinode and
 *  fills the dip, and near its own tuning it opens a stop band.  Allocates a solver workspace (and, when pass is wanted, the
 *  twin track and its workspace).
 *  @return WR_OK, WR_EINVAL (NULL arrays, NaN/inf omega: the message names
 *  the index), WR_ENOMEM, or a solver error with its message. */
WR_API int wr_decay_bloch(const wr_track *track, size_t nf, const double *omega, double *decay,
                          double *phase, int *pass, wr_error *err);

/** Bands of the ISO 3095:2013 vertical limit: 250 Hz (k = 24) .. 5000 Hz
 *  (k = 37). */
#define WR_ISO3095_K_FIRST 24
#define WR_ISO3095_K_LAST 37

/** ISO 3095:2013 (6.2.3, Figure 3, curve A and the table beside it) lower
 *  limit of the vertical track decay rate in band k, dB/m: 2.00, 2.00,
 *  6.00, 6.00, 6.00, 2.19 for 250..800 Hz, then 0.80 from 1000 Hz to
 *  5000 Hz.  @return the limit, or 0 for a band outside 24..37. */
WR_API double wr_decay_iso3095(int k);

#ifdef __cplusplus
}
#endif

#endif /* WR_DECAY_H */
