/* contact.c — the moving-wheel Hertz contact stepper (see wr_contact.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stepper/train.h"

/* The single-wheel stepper is the N = 1 case of the train (train.c): one
 * rigid wheel (n = 1, M = M_w, C = K = 0, f = Q0) on a one-table set. */
struct wr_contact {
    wr_train *t;
};

/*
 * Stability limit of the step (see wr_contact.h).  Linearise about the
 * static load: Q = Q0 + q, the Hertz spring k_H = dQ/d(delta) =
 * 1.5 C_H^(2/3) Q0^(1/3).  In z-transforms (u = 1/zeta, zeta^n the growth
 * per step) the wheel recurrence gives z = -W(u) q with
 *     W(u) = dt^2/(6 M_w) (1 + 4u + u^2) / (1 - u)^2,
 * the rail with the phase frozen at p gives w = K_p(u) q, K_p(u) =
 * sum_k K[p][k] u^k, and the contact q / k_H = z - w, so the step modes
 * solve 1/k_H + W(u) + K_p(u) = 0; a root with |zeta| >= 1 grows.  The
 * mode the unstable runs show alternates sign from step to step (zeta =
 * -1, the Nyquist frequency), where W(-1) = -dt^2/(12 M_w) and K_p(-1) =
 * K_N(p) = sum_k (-1)^k K[p][k], the rail's compliance at the Nyquist
 * frequency.  That root crosses the unit circle when
 *     dt^2 = 12 M_w (1/k_H + K_N):
 * with a rigid rail (K_N = 0) the linear-acceleration limit w dt = 2 sqrt(3)
 * of the wheel on the Hertz spring (2.54 ms for the publication's wheel);
 * a negative K_N (the discretised rail looks like a mass m_r there, K_N ~
 * -dt^2/(12 m_r), about 80 kg on the soft pads) shortens it to the limit of
 * the reduced mass, and K_N <= -1/k_H is unstable for any wheel.  A
 * positive K_N moves that crossing out, but then a complex pair near the
 * wheel-on-Hertz resonance crosses first, at 0.87-0.95 of the rigid-rail
 * value for the publication's tracks (frozen-phase roots and runs), so it
 * is not credited:
 *     dt_max = 0.8 sqrt(12 M_w (1/k_H + min(0, min_p K_N(p)))).
 * The factor 0.8 keeps that complex crossing, the phase-to-phase variation
 * and the Hertz stiffening under dynamic load on the stable side in every
 * case checked (tests/python/test_contact_stability.py).
 */
#define DT_MARGIN 0.8

static int check_config(const wr_contact_config *cfg, wr_error *err)
{
    if (!wr__finite(cfg->wheel_mass) || cfg->wheel_mass <= 0 || cfg->wheel_mass > WR_MASS_MAX)
        return wr__err(err, WR_EINVAL, "wheel_mass = %g kg: must be in (0, %g] kg (WR_MASS_MAX)",
                       cfg->wheel_mass, WR_MASS_MAX);
    if (!wr__finite(cfg->hertz) || cfg->hertz <= 0)
        return wr__err(err, WR_EINVAL, "hertz = %g N/m^1.5: must be positive and finite", cfg->hertz);
    if (!wr__finite(cfg->load) || cfg->load < 0 || cfg->load > WR_LOAD_MAX)
        return wr__err(err, WR_EINVAL, "load = %g N: must be in [0, %g] N (WR_LOAD_MAX)", cfg->load,
                       WR_LOAD_MAX);
    if (cfg->start != WR_START_STATIC && cfg->start != WR_START_REST)
        return wr__err(err, WR_EINVAL, "start = %d: must be WR_START_STATIC or WR_START_REST",
                       cfg->start);
    return WR_OK;
}

/* 1/k_H + min(0, min_p K_N(p)) (m/N); +inf without load (no Hertz spring). */
static double nyquist_compliance(const wr_kernel *kernel, const wr_contact_config *cfg)
{
    double kH = 1.5 * pow(cfg->hertz, 2.0 / 3.0) * cbrt(cfg->load), kn = 0;
    int P = 0, lags = 0, p, k;
    if (!(kH > 0))
        return HUGE_VAL;
    if (kernel) {
        const double *tab = wr_kernel_table(kernel);
        wr_kernel_size(kernel, &P, &lags, NULL, NULL);
        for (p = 0; p < P; p++) {
            double sum = 0;
            for (k = 0; k < lags; k++) /* sum + (-x) is sum - x exactly */
                sum = (k & 1) ? sum - tab[(size_t)p * lags + k] : sum + tab[(size_t)p * lags + k];
            kn = fmin(kn, sum);
        }
    }
    return 1.0 / kH + kn;
}

int wr_contact_dt_limit(const wr_kernel *kernel, const wr_contact_config *cfg, double *dt_max,
                        wr_error *err)
{
    double C;
    int st;
    if (!cfg || !dt_max)
        return wr__err(err, WR_EINVAL, "%s is NULL", cfg ? "dt_max" : "cfg");
    if ((st = check_config(cfg, err)))
        return st;
    C = nyquist_compliance(kernel, cfg);
    *dt_max = C > 0 ? DT_MARGIN * sqrt(12.0 * cfg->wheel_mass * C) : 0.0;
    return wr__err(err, WR_OK, "%s", "");
}

/* The rail as an added mass m_r: K_N(dt') = K_N (dt'/dt)^2 for K_N < 0, so
 * dt'^2 = c^2 12 M_w (1/k_H - |K_N| dt'^2/dt^2) with c = DT_MARGIN. */
int wr_contact_dt_guess(const wr_kernel *kernel, const wr_contact_config *cfg, double *dt_next,
                        wr_error *err)
{
    double rigid, kn, dt = 0, a;
    int st;
    if (!kernel || !dt_next)
        return wr__err(err, WR_EINVAL, "%s is NULL", kernel ? "dt_next" : "kernel");
    if ((st = wr_contact_dt_limit(NULL, cfg, &rigid, err)))
        return st;
    kn = nyquist_compliance(kernel, cfg) - nyquist_compliance(NULL, cfg); /* min(0, K_N) */
    wr_kernel_size(kernel, NULL, NULL, &dt, NULL);
    a = DT_MARGIN * DT_MARGIN * 12.0 * cfg->wheel_mass * -kn / (dt * dt);
    *dt_next = (kn < 0 && isfinite(rigid)) ? rigid / sqrt(1.0 + a) : rigid;
    return wr__err(err, WR_OK, "%s", "");
}

void wr_contact_config_init(wr_contact_config *cfg)
{
    cfg->wheel_mass = 800.0;
    cfg->hertz = 118.6e9;
    cfg->load = 70e3;
    cfg->start = WR_START_STATIC;
    cfg->phase0 = 0;
}

wr_contact *wr_contact_create(const wr_kernel *kernel, const wr_contact_config *cfg, wr_error *err)
{
    wr_contact *c;
    const double *tab;
    int P, lags, p;
    double dt, step;
    if (!kernel || !cfg) {
        wr__err(err, WR_EINVAL, "%s is NULL", kernel ? "cfg" : "kernel");
        return NULL;
    }
    if (check_config(cfg, err))
        return NULL;
    wr_kernel_size(kernel, &P, &lags, &dt, &step);
    if (cfg->phase0 < 0 || cfg->phase0 >= P) {
        wr__err(err, WR_EINVAL, "phase0 = %d: must be in [0, %d)", cfg->phase0, P);
        return NULL;
    }
    {
        /* refuse an unstable step; lim = 0 (the rail-contact loop alone is
         * unstable) still has the rigid-rail value as an upper bound */
        double lim, rigid, V = step / dt;
        wr_contact_dt_limit(kernel, cfg, &lim, NULL);
        wr_contact_dt_limit(NULL, cfg, &rigid, NULL);
        if (!(dt <= lim)) {
            wr__err(err, WR_EINVAL,
                    "dt = %.4g s (step %.4g m at %.4g m/s) exceeds the contact's stability limit "
                    "%s%.4g s: use a step below %.4g m (the limit moves with the step; the default "
                    "step is chosen from the speed)", dt, step, V, lim > 0 ? "" : "(rail unstable "
                    "at this step) below ", lim > 0 ? lim : rigid, (lim > 0 ? lim : rigid) * V);
            return NULL;
        }
    }
    tab = wr_kernel_table(kernel);
    for (p = 0; p < P; p++)
        /* the step equation needs a positive instantaneous compliance */
        if (!(tab[(size_t)p * lags] + dt * dt / (6.0 * cfg->wheel_mass) > 0)) {
            wr__err(err, WR_EINVAL, "kernel K[%d][0] = %g m/N: K[p][0] + dt^2/(6 M_w) must be > 0",
                    p, tab[(size_t)p * lags]);
            return NULL;
        }
    c = calloc(1, sizeof *c);
    if (!c) {
        wr__err(err, WR_ENOMEM, "out of memory");
        return NULL;
    }
    {
        double zero = 0.0, M = cfg->wheel_mass, f = cfg->load;
        int first = 0, dof = 0;
        wr_kernel_set *set = wr_kernel_set_from_tables(1, &zero, P, dt, step, &first, &lags, &tab, err);
        wr_vehicle_config v;
        wr_train_config tc;
        v.dofs = 1;
        v.wheels = 1;
        v.mass = &M;
        v.damping = NULL;
        v.stiffness = NULL;
        v.force = &f;
        v.wheel_dof = &dof;
        tc.hertz = &cfg->hertz;
        tc.start = cfg->start;
        tc.phase0 = cfg->phase0;
        if (set) {
            /* the critical speed flag is the kernel's */
            c->t = wr_train_create(set, &v, &tc, err);
            wr_kernel_set_destroy(set);
        }
        if (!c->t) {
            free(c);
            return NULL;
        }
        wr__train_set_info(c->t, wr_kernel_critical_speed(kernel), step / dt);
    }
    wr__err(err, WR_OK, "%s", "");
    return c;
}

void wr_contact_destroy(wr_contact *c)
{
    if (!c)
        return;
    wr_train_destroy(c->t);
    free(c);
}

const char *wr_contact_errmsg(const wr_contact *c) { return c ? wr_train_errmsg(c->t) : ""; }

size_t wr_contact_steps(const wr_contact *c) { return c ? wr_train_steps(c->t) : 0; }

size_t wr_contact_lost_steps(const wr_contact *c) { return c ? wr_train_lost_steps(c->t, 0) : 0; }

int wr_contact_flags(const wr_contact *c) { return c ? wr_train_flags(c->t) : 0; }

int wr_contact_passivity(const wr_contact *c, wr_passivity *out)
{
    return c ? wr_train_passivity(c->t, out) : WR_EINVAL;
}

int wr_contact_step(wr_contact *c, double r, double out[3])
{
    if (!c)
        return WR_EINVAL;
    return wr_train_step(c->t, &r, out);
}

int wr_contact_run(wr_contact *c, size_t n, const double *r, double *force, double *rail,
                   double *wheel)
{
    if (!c)
        return WR_EINVAL;
    return wr_train_run(c->t, n, r, force, rail, wheel);
}
