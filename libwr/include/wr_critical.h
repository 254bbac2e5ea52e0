/*
 * wr_critical.h — the track's critical speed: the lowest phase velocity of
 * free waves on the supported rail, at which a moving load resonates with
 * them.  Included by wr.h; conventions as there.
 *
 * Definition used: v_cr = min over w of w / kappa(w), kappa the Bloch
 * wavenumber of a propagating wave of the loss-free track (every loss
 * factor set to ~0: the critical speed is a property of the undamped
 * dispersion), folded into the first Brillouin zone [0, pi/bay].  Why this
 * folding: a Bloch wave is the sum of space harmonics kappa + 2 pi n/bay;
 * those with n != 0 have phase velocities w/(kappa + 2 pi n/bay) as small as
 * you like, so they have no minimum — their resonances with a moving load
 * are the parametric (sleeper-passing) ones, whose forcing is the weak
 * support-stiffness variation, seen as the harmonics h V/bay of a smooth
 * run.  The first-zone branch is the one that becomes the continuous
 * track's dispersion as bay -> 0 (the zone edge pi/bay -> inf), so v_cr
 * tends to the continuous result, e.g. (4 k EI / m^2)^(1/4) for an
 * Euler-Bernoulli beam on a Winkler foundation k (N/m^2).  Higher pass
 * bands cannot go below it: their folded kappa is <= pi/bay at a higher w.
 * The minimum may sit on the zone edge: on the soft-pad publication tracks
 * the branch below the sleeper resonance reaches kappa = pi/bay at 135 Hz,
 * a standing wave, giving 161 m/s.  An extended-zone unfolding (kappa beyond
 * pi/bay in higher bands) is not used: with the sleeper and damper masses
 * the pass bands also start and end inside the zone (complex band gaps),
 * so which space harmonic continues which branch is not defined.
 *
 * What the model means near v_cr: the rail's moving-load response grows
 * without bound in the loss-free limit as V -> v_cr (a resonance), and is
 * limited only by damping; above it the response is wave-like behind the
 * load.  The moving-wheel kernel (wr_kernel.h) still applies, but its
 * memory must hold the slowly receding waves, which at V ~ v_cr travel with
 * the wheel, so results there depend on the memory and the loss factors and
 * are not a prediction of real tracks (no soil, no nonlinearity).  Runs at
 * V >= WR_CRITICAL_RATIO v_cr are flagged (WR_INFO_NEAR_CRITICAL).
 */
#ifndef WR_CRITICAL_H
#define WR_CRITICAL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Runs at or above this fraction of v_cr are flagged: for the undamped
 * Winkler beam the deflection under the load grows as 1/sqrt(1 - (V/v_cr)^2),
 * already 1.4 times the static value at 0.7 v_cr, and without bound at v_cr. */
#define WR_CRITICAL_RATIO 0.7

/** The critical speed v_cr (m/s) of `track` and the frequency (Hz) at
 *  which the minimum phase velocity is reached (may be NULL).  Scans
 *  1 Hz - 10 kHz (log grid, 1200 points; a minimum at 1 Hz is followed
 *  down to 1 mHz) and refines the minimum by golden section to 1e-9
 *  relative in frequency (at a zone-edge minimum, where kappa has a
 *  square-root edge, v_cr is then within ~3e-5 of the edge value).  The
 *  loss-free twin has a residual rail loss 1e-9; at a frequency where that
 *  is too small to split the waves (cells of a few metres) 1e-7, then 1e-5,
 *  is used.  A free rail (no attachments) gives v_cr = 0 at f = 0: its
 *  bending phase velocity sqrt(w) (EI/m)^(1/4) falls to 0 with frequency,
 *  so every speed exceeds it (and wr_kernel_create refuses such a track).
 *  Cost: ~1300 Bloch set-ups (milliseconds).  Thread-safe (the track is
 *  read only).
 *  @return WR_OK, WR_EINVAL (NULL track or v_cr), WR_ENOMEM, or
 *  WR_ESINGULAR if no wave propagates below 10 kHz, if the phase velocity
 *  still falls at 1 mHz (supports too soft), or if the periodic solver
 *  fails (its message is passed on). */
WR_API int wr_track_critical_speed(const wr_track *track, double *v_cr, double *f_hz,
                                   wr_error *err);

#ifdef __cplusplus
}
#endif
#endif /* WR_CRITICAL_H */
