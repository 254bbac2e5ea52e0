/*
 * wr_roughness.h — random rail roughness: PSD, discretisation, a seeded
 * realisation, its exact synthesis by FFT, roughness statistics and
 * one-third-octave wavelength-band levels.  Included by wr.h.
 *
 * Model (docs/model.md, section 9).  One-sided PSD in wavenumber Omega (rad/m):
 *
 *     S(Omega) = (K_r Omega + Omega_0) / Omega^n          (m^3/rad)
 *
 * discretised between omega_min and omega_max with step d_omega into
 * N = (omega_max - omega_min) / d_omega bins (N must be an integer to within
 * 1e-6; the last edge used is omega_min + N d_omega).  Bin i = 1..N spans
 * [Omega_{i-1}, Omega_i], Omega_i = omega_min + i d_omega, and has
 *
 *     midpoint   Omega_ci = omega_min + (i - 1/2) d_omega
 *     amplitude  r_i = sqrt(2 * integral of S over the bin)   (closed form)
 *     phase      phi_i uniform in [0, 2 pi) from the library's generator
 *
 * and the profile is r(x) = sum_i r_i sin(Omega_ci x + phi_i)  (m).  Its
 * theoretical mean is 0 and its mean square sum_i r_i^2 / 2 equals the
 * integral of S over [omega_min, omega_max].
 *
 * Period and range.  The complex envelope of the profile repeats with
 * L = 2 pi / d_omega (6283.19 m for the publication's d_omega = 0.001
 * rad/m): r(x + L) is r(x) with every component's phase shifted by the same
 * constant 2 pi omega_min / d_omega - pi (so r(x + L) = -r(x) when
 * omega_min / d_omega is an integer, as in the publication), and a
 * realisation carries no new information beyond one period.  Every function
 * that evaluates the profile therefore refuses x < 0 and x >= L with
 * WR_EINVAL and a message naming both.  A sampler of step dx can return at
 * most wr_roughness_sampler_max_samples() = number of k >= 0 with k dx < L samples
 * (3 141 593 for the publication at dx = 2 mm).
 *
 * Exactness.  All phases Omega_ci x + phi_i are formed in double-double
 * arithmetic and reduced modulo 2 pi before sin/cos, so they are accurate to
 * about 1e-16 rad for every x in [0, L) (a plain double product would lose
 * up to 1e-10 rad near x = L).  The FFT synthesis (wr_roughness_sampler_*) and the
 * direct sum (wr_roughness_eval) therefore agree to rounding of the sums,
 * about 1e-14 of the RMS, anywhere in the period.
 *
 * Reproducibility.  The phases are a pure function of the seed: integer
 * arithmetic plus one IEEE multiplication, bit-identical on every platform
 * and build.  The profile values are bit-identical between runs of the same
 * build; across platforms they agree to rounding (libm's sin/cos and FFTW's
 * machine-specific codelets may differ in the last bits).
 *
 * Threads.  A wr_roughness is immutable after creation and may be shared by
 * any number of threads; functions on it report errors into a caller's
 * wr_error (may be NULL).  A wr_roughness_sampler (FFT workspace) is used by one
 * thread at a time.  wr_roughness_sampler_create and wr_roughness_sampler_destroy call the FFTW
 * planner, which is not thread-safe; libwr holds an internal lock around
 * every such call, so they may run concurrently with each other and with
 * any other libwr call (FFTW planning outside libwr: see wr.h).
 */
#ifndef WR_ROUGHNESS_H
#define WR_ROUGHNESS_H

#include <stddef.h>
#include <stdint.h>

#include "wr.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ */
/* Pseudo-random generator                                             */
/* ------------------------------------------------------------------ */

/** The library's own generator: xoshiro256** 1.0 (Blackman & Vigna, 2018;
 *  period 2^256 - 1), its state seeded from a 64-bit seed by four
 *  successive outputs of SplitMix64 (Steele, Lea & Flood, 2014).  Integer
 *  arithmetic only: the same seed gives the same sequence everywhere.
 *  A plain value: copy it to fork a stream; no allocation.  (A NULL g is
 *  ignored by wr_rng_seed and gives 0 from wr_rng_next / wr_rng_uniform.) */
typedef struct wr_rng {
    uint64_t s[4];
} wr_rng;

/** Seed g: s[0..3] = SplitMix64 outputs 1..4 from the state `seed`. */
WR_API void wr_rng_seed(wr_rng *g, uint64_t seed);
/** @return the next 64-bit output of xoshiro256** and advance g. */
WR_API uint64_t wr_rng_next(wr_rng *g);
/** @return a double uniform in [0, 1): (wr_rng_next(g) >> 11) * 2^-53. */
WR_API double wr_rng_uniform(wr_rng *g);

/* ------------------------------------------------------------------ */
/* Roughness model and realisation                                     */
/* ------------------------------------------------------------------ */

typedef struct wr_roughness_config {
    double kr;        /* K_r, m^0.18 rad^1.82 for n = 3.82 (>= 0) */
    double omega0;    /* Omega_0, rad^2.82 / m^0.82 for n = 3.82 (>= 0) */
    double n;         /* exponent n, - (any finite value) */
    double omega_min; /* lowest wavenumber, rad/m (> 0) */
    double omega_max; /* highest wavenumber, rad/m (> omega_min) */
    double d_omega;   /* bin width, rad/m (> 0, divides the range) */
    uint64_t seed;    /* seed of the phases */
} wr_roughness_config;

/** Fill cfg with the publication's values (Table 1): K_r = 6.04e-8,
 *  Omega_0 = 3.1e-8, n = 3.82, omega 1.777..352.988 rad/m step 0.001
 *  (351 211 components), seed 1. */
WR_API void wr_roughness_config_init(wr_roughness_config *cfg);

/** Check cfg without allocating.  @return WR_OK, WR_EINVAL (NaN, inf, a
 *  non-positive wavenumber or step, negative coefficients, both zero, a
 *  range that the step does not divide, a PSD integral that overflows) or
 *  WR_ENOMEM (more than WR_ROUGHNESS_MAX_COMPONENTS bins), with err->message
 *  naming the field and its value. */
WR_API int wr_roughness_config_check(const wr_roughness_config *cfg, wr_error *err);

/** Upper limit on the number of components (keeps every index exact in
 *  double-double phase arithmetic; about 1 GB of amplitudes and phases). */
#define WR_ROUGHNESS_MAX_COMPONENTS 67108864

typedef struct wr_roughness wr_roughness;

/** Create a realisation: amplitudes in closed form, phases from the seed
 *  (drawn in order of increasing wavenumber, phi_i = 2 pi wr_rng_uniform).
 *  cfg is copied.  Allocates 16 bytes per component.
 *  @return the roughness, or NULL with *err filled. */
WR_API wr_roughness *wr_roughness_create(const wr_roughness_config *cfg, wr_error *err);
/** Destroy a roughness (NULL is accepted).  Profiles made from it must be
 *  destroyed first. */
WR_API void wr_roughness_destroy(wr_roughness *r);
/** Copy the configuration back out. */
WR_API void wr_roughness_get_config(const wr_roughness *r, wr_roughness_config *cfg);
/** @return the number of components N. */
WR_API size_t wr_roughness_count(const wr_roughness *r);
/** @return the period L = 2 pi / d_omega of the realisation, m. */
WR_API double wr_roughness_period(const wr_roughness *r);
/** @return the theoretical RMS sqrt(integral of S over [omega_min,
 *  omega_min + N d_omega]), m (closed form; the theoretical mean is 0). */
WR_API double wr_roughness_rms(const wr_roughness *r);

/** PSD S(omega[i]) (m^3/rad) into S[i], i < n.  The formula is evaluated
 *  for any omega > 0, inside the discretised range or not.
 *  @return WR_OK, or WR_EINVAL for n = 0, NULL arrays, or an omega that is
 *  not positive and finite (the message names its index). */
WR_API int wr_roughness_psd(const wr_roughness *r, size_t n, const double *omega, double *S,
                            wr_error *err);

/** Integral of S over [a, b] (m^2), in closed form without cancellation
 *  (a^{e} expm1(e log1p((b - a)/a)) / e per term).  b < a gives minus the
 *  integral over [b, a].  @return WR_OK or WR_EINVAL (a or b not positive
 *  and finite, out NULL). */
WR_API int wr_roughness_psd_integral(const wr_roughness *r, double a, double b, double *out,
                                     wr_error *err);

/** Components first .. first + count - 1 (0-based: index j is bin i = j+1):
 *  omega_c (rad/m, midpoint), amplitude (m, r_i) and phase (rad, in
 *  [0, 2 pi)).  Any output may be NULL.  @return WR_OK or WR_EINVAL (count
 *  = 0, or a range beyond wr_roughness_count). */
WR_API int wr_roughness_components(const wr_roughness *r, size_t first, size_t count,
                                   double *omega_c, double *amplitude, double *phase,
                                   wr_error *err);

/** Direct sum r(x[k]) = sum_i r_i sin(Omega_ci x[k] + phi_i) (m) at
 *  arbitrary positions; compensated summation.  This is the slow reference
 *  (N sines per point, about 20 ms per point for the publication's
 *  351 211 components): use wr_roughness_sampler for grids.  No allocation.
 *  @return WR_OK or WR_EINVAL (n = 0, NULL, x not in [0, L)). */
WR_API int wr_roughness_eval(const wr_roughness *r, size_t n, const double *x, double *out,
                             wr_error *err);

/** Wavelength bands (base-ten one-third octaves, EN 15610: centre
 *  10^{k/10} m, edges 10^{(k -+ 1/2)/10} m; see wr_band_edges) whose centre
 *  wavenumber 2 pi / 10^{k/10} lies within [omega_min, omega_max]:
 *  *k_first <= k <= *k_last (k ascending = wavelength ascending; k = -17
 *  is 0.02 m, k = 5 is 3.15 m).  @return WR_OK, or WR_EINVAL if no band
 *  centre lies in the range (then both are set to 0). */
WR_API int wr_roughness_band_range(const wr_roughness *r, int *k_first, int *k_last);

/** Roughness level per wavelength band of the discretised PSD,
 *  L_k = 10 log10(ms_k / (1e-6 m)^2) dB re 1 um, where ms_k is the integral
 *  of S over the band's wavenumbers [2 pi / lambda_upper, 2 pi / lambda_lower]
 *  intersected with [omega_min, omega_max] (so partly covered bands read
 *  low).  Output index i is band k = k_first + i, i <= k_last - k_first;
 *  centre_m (exact centre wavelength, m) may be NULL.
 *  @return WR_OK or WR_EINVAL (k_first > k_last, a band without any overlap
 *  with the range, NULL level_db). */
WR_API int wr_roughness_band_levels(const wr_roughness *r, int k_first, int k_last,
                                    double *centre_m, double *level_db, wr_error *err);

/** Sample statistics of a realisation (or any series): mean and RMS
 *  sqrt(sum x^2 / n) (about zero, not about the mean), compensated sums.
 *  Either output may be NULL.  @return WR_OK or WR_EINVAL (n = 0, NULL,
 *  NaN or inf values, naming the index). */
WR_API int wr_roughness_sample_stats(size_t n, const double *x, double *mean, double *rms,
                                     wr_error *err);

/** ISO 3095:2013 rail roughness limit spectrum (dB re 1 um) in 22
 *  one-third-octave wavelength bands, 0.4 m (17.1 dB) down to 0.00315 m
 *  (-11.0 dB), in the standard's order (decreasing wavelength).  Fills
 *  min(cap, 22) entries of each non-NULL output: k (band number, centre
 *  10^{k/10} m), lambda_m (nominal wavelength as printed, m), level_db.
 *  @return the number of entries in the table (22). */
WR_API size_t wr_iso3095_limit(size_t cap, int *k, double *lambda_m, double *level_db);

/* ------------------------------------------------------------------ */
/* Exact synthesis on a uniform grid (FFT)                              */
/* ------------------------------------------------------------------ */

/*
 * Method (roughness.c).  On the grid x_k = x_s + m dx, with
 * Omega_j = Omega_c1 + j d_omega (j = 0..N-1) and theta = d_omega dx,
 *
 *   r(x_k) = Im[ e^{i Omega_c1 m dx} sum_j a_j e^{i theta j m} ],
 *   a_j = r_j e^{i (phi_j + Omega_j x_s)},
 *
 * an exact chirp-z transform (Bluestein: jm = (j^2 + m^2 - (m - j)^2) / 2)
 * evaluated as one circular convolution by FFTW of size
 * Nf >= N + B - 1 per block of B samples.  theta is arbitrary, so the
 * grid step need not divide the period (2 pi / (d_omega dx) = pi 1e6 in the
 * publication is not an integer).  Cost per block: N sin/cos pairs, two
 * FFTs of size Nf and Nf complex products (the kernel's DFT and the B
 * output chirps are computed once, in create); memory 16 (2 Nf + B) bytes.
 */

typedef struct wr_roughness_sampler_config {
    double step;  /* grid step dx, m (> 0; default 0.002) */
    size_t block; /* samples per FFT block B; 0 = automatic (Nf = the
                     smallest 7-smooth size >= 2N, B = Nf - N + 1, at most
                     wr_roughness_sampler_max_samples).  Set it near the
                     length of your typical request to make short requests
                     cheaper. */
} wr_roughness_sampler_config;

/** Defaults: step 0.002 m, block 0 (automatic). */
WR_API void wr_roughness_sampler_config_init(wr_roughness_sampler_config *cfg);

typedef struct wr_roughness_sampler wr_roughness_sampler;

/** Create a sampler of `r` on grids of step cfg->step: plans FFTW
 *  (FFTW_ESTIMATE: deterministic, no measurement) and precomputes the
 *  convolution kernel.  r must outlive the sampler.  Planning is serialised
 *  by libwr's internal FFTW lock (see the top of this header).
 *  @return the sampler or NULL with *err filled: WR_EINVAL (step not
 *  positive and finite or longer than the period L, L / step >= 2^52,
 *  block > 2^26), WR_ENOMEM. */
WR_API wr_roughness_sampler *wr_roughness_sampler_create(const wr_roughness *r,
                                                         const wr_roughness_sampler_config *cfg,
                                                         wr_error *err);
/** Destroy a sampler (NULL is accepted).  Destroys its FFTW plans under
 *  the same internal lock as create. */
WR_API void wr_roughness_sampler_destroy(wr_roughness_sampler *p);
/** @return the message of the last error on p ("" if none). */
WR_API const char *wr_roughness_sampler_errmsg(const wr_roughness_sampler *p);
/** @return the largest sample count: the number of k >= 0 with
 *  k step < L. */
WR_API size_t wr_roughness_sampler_max_samples(const wr_roughness_sampler *p);
/** @return the block size B actually used. */
WR_API size_t wr_roughness_sampler_block(const wr_roughness_sampler *p);
/** @return the FFT size Nf. */
WR_API size_t wr_roughness_sampler_fft_size(const wr_roughness_sampler *p);

/** out[k] = r(x0 + k step), k < n (m), exactly (see "Exactness" above):
 *  the positions x0 + k step are formed in double-double, not rounded to
 *  double (a caller's array x0 + k * step differs from them by up to half
 *  an ulp of x).  Any n up to the largest sample count, in blocks of B.
 *  No allocation.  @return WR_OK, or WR_EINVAL (n = 0, out NULL, x0 not
 *  finite, x0 < 0, or x0 + (n - 1) step >= L: the message gives L and the
 *  largest sample count). */
WR_API int wr_roughness_sampler_sample(wr_roughness_sampler *p, double x0, size_t n, double *out);

/* The sampler's names before 0.2 (wr_profile, which now reads as the
 * excitation sources of wr_source.h), for source compatibility until 1.0;
 * the library exports only the new names.  Define WR_NO_OLD_NAMES to drop
 * them. */
#ifndef WR_NO_OLD_NAMES
#define wr_profile_config wr_roughness_sampler_config
#define wr_profile_config_init wr_roughness_sampler_config_init
#define wr_profile wr_roughness_sampler
#define wr_profile_create wr_roughness_sampler_create
#define wr_profile_destroy wr_roughness_sampler_destroy
#define wr_profile_errmsg wr_roughness_sampler_errmsg
#define wr_profile_max_samples wr_roughness_sampler_max_samples
#define wr_profile_block wr_roughness_sampler_block
#define wr_profile_fft_size wr_roughness_sampler_fft_size
#define wr_profile_sample wr_roughness_sampler_sample
#endif

#ifdef __cplusplus
}
#endif

#endif /* WR_ROUGHNESS_H */
