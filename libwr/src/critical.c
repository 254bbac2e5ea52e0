/* critical.c — the track's critical speed, the minimum phase velocity of
 * the loss-free track's propagating Bloch waves (see wr_critical.h). */
#include <math.h>

#include "wr_internal.h"

#define F_LO 1.0      /* Hz: scan range */
#define F_HI 10000.0
#define N_SCAN 1200
/* |lambda| of a propagating wave of the loss-free track is 1 to rounding
 * (the residual loss 1e-9 decays it by ~1e-9 per radian); evanescent waves
 * decay by far more than this per cell. */
#define PROPAGATING 1e-6

/* Lowest phase velocity w / kappa of the propagating waves at w (HUGE_VAL
 * if none propagates); kappa = |arg lambda| / bay in [0, pi/bay]. */
static int phase_velocity(wr_periodic *p, double bay, double omega, double *c)
{
    double lam[8];
    int st, j;
    *c = HUGE_VAL;
    if ((st = wr_periodic_set_omega(p, omega)) || (st = wr_periodic_bloch(p, lam)))
        return st;
    for (j = 0; j < 2; j++) {
        double complex l = lam[2 * j] + I * lam[2 * j + 1];
        double kappa = fabs(carg(l)) / bay;
        if (fabs(log(cabs(l))) < PROPAGATING && kappa > 0)
            *c = fmin(*c, omega / kappa);
    }
    return WR_OK;
}

int wr_track_critical_speed(const wr_track *track, double *v_cr, double *f_hz, wr_error *err)
{
    wr_track_config cfg;
    wr_track *lossless;
    wr_periodic *p = NULL;
    double best = HUGE_VAL, fbest = 0, c, lo, hi, bay;
    int st = WR_OK, i, ibest = -1, none = 0;
    if (!track || !v_cr)
        return wr__err(err, WR_EINVAL, "%s is NULL", track ? "v_cr" : "track");
    /* the undamped dispersion: rail loss ~0 (it must stay > 0), attachments 0 */
    if ((st = wr_track_get_config(track, &cfg)))
        return wr__err(err, st, "out of memory copying the track's configuration");
    wr__rail_make_lossless(&cfg.rail, 1e-9);
    for (i = 0; i < cfg.n_attachments; i++)
        wr__attachment_make_lossless(&cfg.attachments[i], 0.0);
    lossless = wr_track_create(&cfg, err);
    bay = cfg.bay;
    wr_track_config_free(&cfg);
    if (!lossless)
        return err ? err->status : WR_EINVAL;
    if (!(p = wr_periodic_create(lossless, err))) {
        wr_track_destroy(lossless);
        return err ? err->status : WR_ENOMEM;
    }
    for (i = 0; i < N_SCAN && !st; i++) {
        double f = F_LO * pow(F_HI / F_LO, (double)i / (N_SCAN - 1));
        if (!(st = phase_velocity(p, bay, 2 * WR_PI * f, &c)) && c < best) {
            best = c;
            ibest = i;
        }
    }
    if (!st && ibest < 0) {
        none = 1;
        st = wr__err(err, WR_ESINGULAR, "no wave propagates on this track between %g and %g Hz",
                     F_LO, F_HI);
    }
    if (!st) {
        /* golden section on the neighbouring grid points (the minimum of a
         * smooth pass-band curve; a minimum at a band edge stays on it) */
        const double g = 0.6180339887498949;
        double a, b, x1, x2, c1, c2;
        lo = F_LO * pow(F_HI / F_LO, (double)(ibest > 0 ? ibest - 1 : 0) / (N_SCAN - 1));
        hi = F_LO * pow(F_HI / F_LO, (double)(ibest < N_SCAN - 1 ? ibest + 1 : ibest) / (N_SCAN - 1));
        a = lo;
        b = hi;
        fbest = F_LO * pow(F_HI / F_LO, (double)ibest / (N_SCAN - 1));
        x1 = b - g * (b - a);
        x2 = a + g * (b - a);
        st = phase_velocity(p, bay, 2 * WR_PI * x1, &c1);
        if (!st)
            st = phase_velocity(p, bay, 2 * WR_PI * x2, &c2);
        while (!st && b - a > 1e-9 * b) {
            if (c1 < c2) {
                b = x2;
                x2 = x1;
                c2 = c1;
                x1 = b - g * (b - a);
                st = phase_velocity(p, bay, 2 * WR_PI * x1, &c1);
            } else {
                a = x1;
                x1 = x2;
                c1 = c2;
                x2 = a + g * (b - a);
                st = phase_velocity(p, bay, 2 * WR_PI * x2, &c2);
            }
            if (!st && fmin(c1, c2) < best) {
                best = fmin(c1, c2);
                fbest = c1 < c2 ? x1 : x2;
            }
        }
    }
    /* any failure but "no wave" is the periodic solver's: pass its message on */
    if (st && !none)
        wr__err(err, st, "critical speed: %s", wr_periodic_errmsg(p));
    wr_periodic_destroy(p);
    wr_track_destroy(lossless);
    if (st)
        return st;
    *v_cr = best;
    if (f_hz)
        *f_hz = fbest;
    return wr__err(err, WR_OK, "%s", "");
}
