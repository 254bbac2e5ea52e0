/* test_energy.c — the vibration energy of the whole periodic track
 * (wr_energy.h) against brute-force sums over a long but finite stretch of
 * cells evaluated point by point with the periodic solver (wr_periodic_eval:
 * no separable form, no geometric series), the half-sleeper's motion
 * against its closed form, and the error paths.
 *
 * Tolerances and what they mean:
 *   - 1e-9 between the Bloch sums and the brute-force ones: both integrate
 *     the same smooth pieces with Gauss-Legendre (16 points on sixths of
 *     each piece in the brute force, an independent layout); the finite
 *     stretch of +-400 cells leaves less than exp(-2 * 400 * attenuation)
 *     ~ 1e-30 behind at the frequencies used, so the agreement measures
 *     the geometric series and the reciprocity step alone.
 *   - 1e-10 between 12 and 24 points per piece: the within-cell integrals
 *     are converged at the default.
 *   - 1e-12 on the half-sleeper: the same rational function of omega.
 *   - 1e-12 on the point receptance against wr_periodic_eval.
 */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

#define NCELL 400

/* Gauss-Legendre by the Golub-Welsch-free Newton iteration (test copy). */
static void gl(int n, double *t, double *w)
{
    int i, it, m;
    for (i = 0; i < n; i++) {
        double x = cos(WRT_PI * (i + 0.75) / (n + 0.5)), dp = 1, p0 = 1, p1 = x;
        for (it = 0; it < 100; it++) {
            double dx;
            p0 = 1, p1 = x;
            for (m = 2; m <= n; m++) {
                double p2 = ((2.0 * m - 1) * x * p1 - (m - 1.0) * p0) / m;
                p0 = p1, p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            dx = p1 / dp;
            x -= dx;
            if (fabs(dx) < 1e-16)
                break;
        }
        t[i] = x, w[i] = 2 / ((1 - x * x) * dp * dp);
    }
}

/* Brute force: int |G|^2 over cells -NCELL..NCELL, pieces between 0,
 * the attachment x (0 and bay/2 for the paper tracks), the source, bay. */
static double brute_rail(wr_periodic *p, double bay, double xi)
{
    double t[16], w[16], bps[4] = {0, xi < bay / 2 ? xi : bay / 2, xi < bay / 2 ? bay / 2 : xi, bay};
    double sum = 0;
    int n, b, m, g;
    gl(16, t, w);
    wr_periodic_set_source(p, xi);
    for (n = -NCELL; n <= NCELL; n++)
        for (b = 0; b < 3; b++) {
            double a = bps[b], len = bps[b + 1] - bps[b], h = len / 6;
            if (len <= 0)
                continue;
            for (m = 0; m < 6; m++)
                for (g = 0; g < 16; g++) {
                    double x = n * bay + a + h * (m + 0.5 * (t[g] + 1)), G[2];
                    wr_periodic_eval(p, 1, &x, G, NULL);
                    sum += 0.5 * h * w[g] * (G[0] * G[0] + G[1] * G[1]);
                }
        }
    return sum;
}

static double brute_at(wr_periodic *p, double bay, double xa, double xi)
{
    double sum = 0;
    int n;
    wr_periodic_set_source(p, xi);
    for (n = -NCELL; n <= NCELL; n++) {
        double x = xa + n * bay, G[2];
        wr_periodic_eval(p, 1, &x, G, NULL);
        sum += G[0] * G[0] + G[1] * G[1];
    }
    return sum;
}

static void check_track(int pad, double bay, int dampers)
{
    wr_track *t = wrt_paper_track(pad, bay, dampers);
    wr_periodic *p = wr_periodic_create(t, NULL);
    wr_energy_config c12, c24;
    const double f[3] = {150.0, 900.0, 3000.0}, xi[3] = {0.0, 0.13, bay / 2};
    double om[3], pt[18], e12[9], e24[9], att[3 * 9 * 2];
    int i, s, na = dampers ? 2 : 1;
    wr_error err;
    wr_energy_config_init(&c12);
    c24 = c12;
    c24.n_gauss = 24;
    for (i = 0; i < 3; i++)
        om[i] = WRT_TWO_PI * f[i];
    wrt_check(wr_track_energy(t, &c12, 3, om, 3, xi, pt, e12, att, &err) == WR_OK, "energy: %s",
              err.message);
    wr_track_energy(t, &c24, 3, om, 3, xi, NULL, e24, NULL, &err);
    for (i = 0; i < 3; i++)
        for (s = 0; s < 3; s++) {
            int o = 3 * i + s;
            char what[160];
            wr_periodic_set_omega(p, om[i]);
            snprintf(what, sizeof what, "pad %d bay %g dampers %d f %g xi %g: int |G|^2 vs brute",
                     pad, bay, dampers, f[i], xi[s]);
            wrt_rel(e12[o], brute_rail(p, bay, xi[s]), 1e-9, what);
            wrt_rel(e12[o], e24[o], 1e-10, "12 vs 24 Gauss points");
            wrt_rel(WRT_C(pt, o), wrt_periodic_at(p, f[i], xi[s], xi[s]), 1e-12, "point receptance");
            wr_periodic_set_omega(p, om[i]);
            wrt_rel(att[3 * (o * na + 0)], brute_at(p, bay, 0.0, xi[s]), 1e-9, "sum at sleepers");
            if (dampers)
                wrt_rel(att[3 * (o * na + 1)], brute_at(p, bay, bay / 2, xi[s]), 1e-9,
                        "sum at dampers");
        }
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* The half-sleeper: z / w = k_pad / (k_pad + k_ballast - m omega^2). */
static void check_sleeper_mass(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.6, 0);
    wr_track_config cfg;
    double kp, ep, m, kb, eb, om = WRT_TWO_PI * 500.0, xi = 0.2, att[3];
    double complex Kp, Kb, ratio;
    wr_track_get_config(t, &cfg);
    wr_attachment_get(&cfg.attachments[0], "k_pad", &kp);
    wr_attachment_get(&cfg.attachments[0], "eta_pad", &ep);
    wr_attachment_get(&cfg.attachments[0], "m_sleeper", &m);
    wr_attachment_get(&cfg.attachments[0], "k_ballast", &kb);
    wr_attachment_get(&cfg.attachments[0], "eta_ballast", &eb);
    Kp = kp * (1 + I * ep), Kb = kb * (1 + I * eb);
    ratio = Kp / (Kp + Kb - m * om * om);
    wr_track_energy(t, NULL, 1, &om, 1, &xi, NULL, NULL, att, NULL);
    wrt_rel(att[1], att[0] * creal(ratio * conj(ratio)), 1e-12, "half-sleeper vs closed form");
    wrt_check(att[2] == 0.0, "sleeper has no second mass: %g", att[2]);
    wr_track_config_free(&cfg);
    wr_track_destroy(t);
}

static void check_errors(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_energy_config c;
    wr_error err;
    double om = 1000.0, bad = 0.0, xi = 0.1, xbad = 0.6, out;
    wrt_check(wrt_refused(wr_track_energy(NULL, NULL, 1, &om, 1, &xi, NULL, &out, NULL, &err),
                          WR_EINVAL, &err, "track"), "NULL track: %s", err.message);
    wrt_check(wrt_refused(wr_track_energy(t, NULL, 1, &bad, 1, &xi, NULL, &out, NULL, &err),
                          WR_EINVAL, &err, "omega[0] = 0"), "omega 0: %s", err.message);
    wrt_check(wrt_refused(wr_track_energy(t, NULL, 1, &om, 1, &xbad, NULL, &out, NULL, &err),
                          WR_EINVAL, &err, "xi[0] = 0.6"), "xi = bay: %s", err.message);
    wr_energy_config_init(&c);
    c.n_gauss = 1;
    wrt_check(wrt_refused(wr_track_energy(t, &c, 1, &om, 1, &xi, NULL, &out, NULL, &err),
                          WR_EINVAL, &err, "n_gauss = 1"), "n_gauss: %s", err.message);
    c.n_gauss = 12;
    c.max_piece = -1;
    wrt_check(wrt_refused(wr_track_energy(t, &c, 1, &om, 1, &xi, NULL, &out, NULL, &err),
                          WR_EINVAL, &err, "max_piece = -1"), "max_piece: %s", err.message);
    wrt_check(wrt_refused(wr_track_energy(t, NULL, 1, NULL, 1, &xi, NULL, &out, NULL, &err),
                          WR_EINVAL, &err, "omega is NULL"), "NULL omega: %s", err.message);
    wr_track_destroy(t);
}

void wrt_suite_energy(void)
{
    check_track(WR_PAD_STIFF, 0.544, 0);
    check_track(WR_PAD_SOFT, 0.594, 1);
    check_sleeper_mass();
    check_errors();
}
