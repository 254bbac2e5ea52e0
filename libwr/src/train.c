/* train.c — the N-wheel contact stepper (see wr_train.h); wr_contact
 * (contact.c) is its N = 1 case. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "train_internal.h"
#include "vehicle.h"

#define ROUGHNESS_MAX 1.0 /* m: the largest roughness or defect depth a step accepts */

/* ------------------------------------------------------------ create */

void wr_train_destroy(wr_train *t)
{
    int i;
    if (!t)
        return;
    if (t->krev && t->owner)
        for (i = 0; i < t->N * t->N; i++)
            if (t->owner[i]) {
                free(t->krev[i]);
                free(t->krevf[i]);
            }
    free(t->krev);
    free(t->krevf);
    free(t->shift);
    free(t->owner);
    free(t->wd);
    free(t->wheel_of);
    free(t->hertz);
    free(t->f);
    free(t->h6);
    free(t->hv);
    free(t->Phi);
    free(t->Gd);
    free(t->G1);
    free(t->H);
    free(t->k2);
    free(t->cnt);
    free(t->k0);
    free(t->ring);
    free(t->pend);
    free(t->Q0);
    free(t->To);
    free(t->to);
    free(t->odof);
    free(t->lost);
    free(t->y);
    free(t->F);
    free(t->delta);
    free(t->yh);
    free(t->h);
    free(t->A);
    free(t->B);
    free(t->J);
    free(t->dl);
    free(t->dn);
    free(t->q);
    free(t->s);
    free(t->Qn);
    free(t->wn);
    free(t->o);
    free(t->tr);
    free(t->piv);
    free(t);
}

static int check_cfg(const wr_kernel_set *set, const wr_train_config *cfg, wr_error *err)
{
    int N = wr_kernel_set_wheels(set), P, i;
    if (!set || !cfg)
        return wr__err(err, WR_EINVAL, "%s is NULL", set ? "cfg" : "kernel set");
    wr_kernel_set_size(set, &P, NULL, NULL, NULL);
    if (!cfg->hertz)
        return wr__err(err, WR_EINVAL, "hertz is NULL");
    for (i = 0; i < N; i++)
        if (!wr__finite(cfg->hertz[i]) || cfg->hertz[i] <= 0)
            return wr__err(err, WR_EINVAL, "hertz[%d] = %g N/m^1.5: must be positive and finite", i,
                           cfg->hertz[i]);
    if (cfg->start != WR_START_STATIC && cfg->start != WR_START_REST)
        return wr__err(err, WR_EINVAL, "start = %d: must be WR_START_STATIC or WR_START_REST",
                       cfg->start);
    if (cfg->phase0 < 0 || cfg->phase0 >= P)
        return wr__err(err, WR_EINVAL, "phase0 = %d: must be in [0, %d)", cfg->phase0, P);
    return WR_OK;
}


/* Wheel i's offset in steps. */
static long wheel_steps(const wr_kernel_set *set, int i)
{
    double step;
    wr_kernel_set_size(set, NULL, NULL, NULL, &step);
    return lround(wr_kernel_set_offset(set, i) / step);
}

/* Everything but the stability check. */
static wr_train *build(const wr_kernel_set *set, const wr_vehicle_config *v,
                       const wr_train_config *cfg, wr_error *err)
{
    wr_train *t;
    int N, n, i, j, p, rigid = 0, st, Mmax = 0;
    if (check_cfg(set, cfg, err))
        return NULL;
    N = wr_kernel_set_wheels(set);
    if (wr__vehicle_check(v, N, &rigid, err))
        return NULL;
    n = v->dofs;
    if (!(t = calloc(1, sizeof *t))) {
        wr__err(err, WR_ENOMEM, "out of memory");
        return NULL;
    }
    t->N = N;
    t->n = n;
    t->rigid = rigid;
    t->start = cfg->start;
    t->phase0 = cfg->phase0;
    wr_kernel_set_size(set, &t->P, NULL, &t->dt, NULL);
    {
        const wr_kernel *K = wr_kernel_set_kernel(set);
        double vcr = wr_kernel_critical_speed(K), step;
        wr_kernel_set_size(set, NULL, NULL, NULL, &step);
        t->info = (vcr > 0 && step / t->dt >= WR_CRITICAL_RATIO * vcr) ? WR_INFO_NEAR_CRITICAL : 0;
    }
    for (i = 0; i < N * N; i++) {
        int f, L;
        wr_kernel_set_table(set, i / N, i % N, &f, &L);
        if (L > 0 && f + L - 1 > Mmax)
            Mmax = f + L - 1;
    }
    t->Lr = (size_t)Mmax + 1;
    t->blk = wr__train_cycle_blocks(N, t->P, Mmax);
#define ALLOC(ptr, count) ((ptr) = calloc((size_t)(count) + 1, sizeof *(ptr)))
    if (!ALLOC(t->wd, N) || !ALLOC(t->wheel_of, n) || !ALLOC(t->hertz, N) || !ALLOC(t->f, n) ||
        !ALLOC(t->h6, n) || !ALLOC(t->hv, n) || !ALLOC(t->H, N * N) || !ALLOC(t->k2, N * N) ||
        !ALLOC(t->cnt, N * N) || !ALLOC(t->krev, N * N) || !ALLOC(t->krevf, N * N) || !ALLOC(t->shift, N * N) || !ALLOC(t->owner, N * N) || !ALLOC(t->k0, (size_t)t->P * N * N) ||
        !ALLOC(t->ring, 2 * t->Lr * N) || !ALLOC(t->pend, (size_t)N * t->blk * t->P) || !ALLOC(t->Q0, N) || !ALLOC(t->To, (n - N) * N) ||
        !ALLOC(t->to, n - N) || !ALLOC(t->odof, n - N) || !ALLOC(t->lost, N) || !ALLOC(t->y, 2 * n) ||
        !ALLOC(t->F, n) || !ALLOC(t->delta, N) || !ALLOC(t->yh, 2 * n + N) || !ALLOC(t->h, N) ||
        !ALLOC(t->A, N) || !ALLOC(t->B, N * N) || !ALLOC(t->J, N * N) || !ALLOC(t->dl, N) ||
        !ALLOC(t->dn, N) || !ALLOC(t->q, N) || !ALLOC(t->s, N) || !ALLOC(t->Qn, N) ||
        !ALLOC(t->wn, N) || !ALLOC(t->o, 3 * N) || !ALLOC(t->tr, N) || !ALLOC(t->piv, N + n))
        goto nomem;
    for (i = 0; i < n; i++) {
        t->f[i] = v->force[i];
        t->wheel_of[i] = -1;
    }
    for (i = 0; i < N; i++) {
        t->wd[i] = v->wheel_dof[i];
        t->wheel_of[t->wd[i]] = i;
        t->hertz[i] = cfg->hertz[i];
    }
    for (i = 0, j = 0; i < n; i++)
        if (t->wheel_of[i] < 0)
            t->odof[j++] = i;
    if (rigid) {
        for (i = 0; i < n; i++) {
            double M = v->mass[(size_t)i * n + i];
            t->h6[i] = t->dt * t->dt / (6.0 * M);
            t->hv[i] = 0.5 * t->dt / M;
        }
        for (i = 0; i < N; i++)
            t->H[i * N + i] = t->h6[t->wd[i]];
    } else {
        size_t m2 = 2 * (size_t)n;
        t->Phi = malloc(m2 * m2 * sizeof(double));
        t->Gd = malloc(m2 * n * sizeof(double));
        t->G1 = malloc(m2 * n * sizeof(double));
        if (!t->Phi || !t->Gd || !t->G1)
            goto nomem;
        if (wr__vehicle_discretise(v, t->dt, t->Phi, t->Gd, t->G1, err))
            goto fail;
        for (i = 0; i < (int)(m2 * n); i++)
            t->Gd[i] -= t->G1[i];
        for (i = 0; i < N; i++)
            for (j = 0; j < N; j++)
                t->H[i * N + j] = t->G1[(size_t)t->wd[i] * n + t->wd[j]];
    }
    /* tables: reversed history lags and the lag-0 coefficients */
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            int ij = i * N + j, f, L, k1, k2, c, tt;
            const double *T = wr_kernel_set_table(set, i, j, &f, &L);
            if (L == 0)
                continue;
            for (p = 0; p < t->P; p++)
                if (f == 0)
                    t->k0[((size_t)p * N + i) * N + j] = T[(size_t)p * L];
            k1 = f > 1 ? f : 1;
            k2 = f + L - 1;
            c = k2 - k1 + 1;
            if (c <= 0)
                continue;
            t->k2[ij] = k2;
            t->cnt[ij] = c;
            /* a pair whose table is an earlier pair's with rows shifted (the
             * same offset difference: K_ij[p] = T_D[p + A_i]) shares its copy */
            {
                long Ai = wheel_steps(set, i), D = Ai - wheel_steps(set, j);
                int ab, found = 0;
                for (ab = 0; ab < ij && !found; ab++) {
                    int a = ab / N, b2 = ab % N, fa, La;
                    long Aa = wheel_steps(set, a), sh;
                    const double *Ta = wr_kernel_set_table(set, a, b2, &fa, &La);
                    if (!t->owner[ab] || Aa - wheel_steps(set, b2) != D || fa != f || La != L)
                        continue;
                    sh = ((Ai - Aa) % t->P + t->P) % t->P; /* row p of ij = row p + sh of ab */
                    found = 1;
                    for (p = 0; p < t->P && found; p++)
                        found = !memcmp(T + (size_t)p * L, Ta + (size_t)((p + sh) % t->P) * L,
                                        sizeof(double) * L);
                    if (found) {
                        t->krev[ij] = t->krev[ab];
                        t->krevf[ij] = t->krevf[ab];
                        t->shift[ij] = (int)((t->shift[ab] + sh) % t->P);
                    }
                }
                if (found)
                    continue;
            }
            t->owner[ij] = 1;
            if (i == j) {
                if (!(t->krev[ij] = malloc(((size_t)t->P * c + 1) * sizeof(double))))
                    goto nomem;
                for (p = 0; p < t->P; p++)
                    for (tt = 0; tt < c; tt++)
                        t->krev[ij][(size_t)p * c + tt] = T[(size_t)p * L + (k2 - tt - f)];
            } else {
                if (!(t->krevf[ij] = malloc(((size_t)t->P * c + 1) * sizeof(float))))
                    goto nomem;
                for (p = 0; p < t->P; p++)
                    for (tt = 0; tt < c; tt++)
                        t->krevf[ij][(size_t)p * c + tt] = (float)T[(size_t)p * L + (k2 - tt - f)];
            }
        }
    for (p = 0; p < t->P; p++)
        for (i = 0; i < N; i++)
            if (!(t->k0[((size_t)p * N + i) * N + i] + t->H[i * N + i] > 0)) {
                wr__err(err, WR_EINVAL, "kernel K_%d%d[%d][0] = %g m/N: with the vehicle's "
                        "instantaneous compliance %g m/N the sum must be > 0", i, i, p,
                        t->k0[((size_t)p * N + i) * N + i], t->H[i * N + i]);
                goto fail;
            }
    if ((st = wr__train_statics(t, v, set, err))) {
        if (cfg->start == WR_START_STATIC)
            goto fail;
        /* a rest start needs no statics; the loads then only enter the step
         * limit: use the constant forces on the wheels */
        for (i = 0; i < N; i++)
            t->Q0[i] = fmax(0.0, v->force[t->wd[i]]);
        wr__err(err, WR_OK, "%s", "");
    }
    {
        double q;
        size_t l;
        for (i = 0; i < N; i++) {
            q = cfg->start == WR_START_STATIC ? t->Q0[i] : 0.0;
            for (l = 0; l < 2 * t->Lr; l++)
                t->ring[(size_t)i * 2 * t->Lr + l] = q;
        }
    }
    return t;
#undef ALLOC
nomem:
    wr__err(err, WR_ENOMEM, "out of memory for a %d-wheel stepper", N);
fail:
    wr_train_destroy(t);
    return NULL;
}

int wr_train_dt_limit(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                      const wr_train_config *cfg, double *dt_max, wr_error *err)
{
    wr_train *t;
    int st;
    if (!dt_max)
        return wr__err(err, WR_EINVAL, "dt_max is NULL");
    if (!(t = build(set, vehicle, cfg, err)))
        return err ? err->status : WR_EINVAL;
    st = wr__train_dt_limit(t, vehicle, set, dt_max, err);
    wr_train_destroy(t);
    return st ? st : wr__err(err, WR_OK, "%s", "");
}

wr_train *wr_train_create(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                          const wr_train_config *cfg, wr_error *err)
{
    wr_train *t = build(set, vehicle, cfg, err);
    double lim;
    if (!t)
        return NULL;
    if (wr__train_dt_limit(t, vehicle, set, &lim, err)) {
        wr_train_destroy(t);
        return NULL;
    }
    if (!(t->dt <= lim)) {
        double step;
        wr_kernel_set_size(set, NULL, NULL, NULL, &step);
        wr__err(err, WR_EINVAL,
                "dt = %.4g s exceeds the stability limit %s%.4g s of the wheels on this rail and "
                "vehicle: use a step below %.4g m", t->dt, lim > 0 ? "" : "(rail unstable) ",
                lim, lim * step / t->dt);
        wr_train_destroy(t);
        return NULL;
    }
    wr__err(err, WR_OK, "%s", "");
    return t;
}


void wr__train_set_info(wr_train *t, double v_cr, double V)
{
    t->info = (v_cr > 0 && V >= WR_CRITICAL_RATIO * v_cr) ? WR_INFO_NEAR_CRITICAL : 0;
}

const char *wr_train_errmsg(const wr_train *t) { return t ? t->errmsg : ""; }
int wr_train_wheels(const wr_train *t) { return t ? t->N : 0; }
size_t wr_train_steps(const wr_train *t) { return t ? t->steps : 0; }
size_t wr_train_lost_steps(const wr_train *t, int i)
{
    return (t && i >= 0 && i < t->N) ? t->lost[i] : 0;
}

int wr_train_static_loads(const wr_train *t, double *loads)
{
    if (!t || !loads)
        return WR_EINVAL;
    memcpy(loads, t->Q0, sizeof(double) * t->N);
    return WR_OK;
}

int wr_train_vehicle_state(const wr_train *t, double *x, double *v)
{
    if (!t)
        return WR_EINVAL;
    if (x)
        memcpy(x, t->y, sizeof(double) * t->n);
    if (v)
        memcpy(v, t->y + t->n, sizeof(double) * t->n);
    return WR_OK;
}

/* ------------------------------------------------------------ the step */

int wr_train_step(wr_train *t, const double *r, double *out)
{
    int N, n, i, j, p, st = WR_OK;
    size_t ir;
    const double *k0;
    double *x, *v, *yh = NULL;
    if (!t)
        return WR_EINVAL;
    N = t->N;
    n = t->n;
    for (i = 0; r && i < N; i++) {
        if (!wr__finite(r[i]))
            return wr__msg(t->errmsg, WR_EINVAL, "roughness r[%d] = %g m at step %zu: must be finite",
                           i, r[i], t->steps);
        /* a larger input is no roughness; at step 0 it would be built into
         * the wheel's start position and overflow every later step */
        if (fabs(r[i]) > ROUGHNESS_MAX)
            return wr__msg(t->errmsg, WR_EINVAL, "roughness r[%d] = %g m at step %zu overflows the "
                           "contact model: |r| must be at most %g m", i, r[i], t->steps,
                           ROUGHNESS_MAX);
    }
    p = (int)(((size_t)t->phase0 + t->steps) % (size_t)t->P);
    ir = t->steps % t->Lr;
    k0 = t->k0 + (size_t)p * N * N;
    x = t->y;
    v = t->y + n;
    wr__train_history_sums(t, p);
    /* the new state is formed in scratch and committed only if finite */
    if (t->steps == 0) {
        for (i = 0; i < N; i++) {
            double Q;
            if (t->start == WR_START_STATIC) {
                Q = t->Q0[i];
                t->dl[i] = pow(Q / t->hertz[i], 2.0 / 3.0);
            } else {
                Q = 0;
                t->dl[i] = 0;
            }
            t->Qn[i] = Q;
        }
        for (i = 0; i < N; i++) {
            double w = 0, ri = r ? r[i] : 0.0;
            for (j = 0; j < N; j++)
                w = (j == 0) ? k0[i * N] * t->Qn[0] : w + k0[i * N + j] * t->Qn[j];
            t->wn[i] = w + t->h[i];
            /* wheel on the deflected rail, compressed by delta (static) or touching (rest) */
            t->yh[t->wd[i]] = t->start == WR_START_STATIC ? t->wn[i] + t->dl[i] + ri : ri;
        }
        yh = t->yh;
        for (i = 0; i < n - N; i++) {
            double xo = 0;
            if (t->start == WR_START_STATIC) {
                xo = t->to[i];
                for (j = 0; j < N; j++)
                    xo -= t->To[i * N + j] * yh[t->wd[j]];
            }
            yh[t->odof[i]] = xo;
        }
        for (i = 0; i < n; i++)
            yh[n + i] = 0.0;
    } else {
        /* predictor: the state with this step's contact forces zero */
        if (t->rigid) {
            for (i = 0; i < n; i++)
                t->yh[i] = x[i] + t->dt * v[i] + t->h6[i] * (2.0 * t->F[i] + t->f[i]);
        } else {
            int m = 2 * n, a, b;
            for (a = 0; a < m; a++) {
                double s = 0;
                for (b = 0; b < m; b++)
                    s += t->Phi[a * m + b] * t->y[b];
                for (b = 0; b < n; b++)
                    s += t->Gd[a * n + b] * t->F[b] + t->G1[a * n + b] * t->f[b];
                t->yh[a] = s;
            }
        }
        for (i = 0; i < N; i++) {
            t->A[i] = t->yh[t->wd[i]] - t->h[i] - (r ? r[i] : 0.0);
            for (j = 0; j < N; j++)
                t->B[i * N + j] = k0[i * N + j] + t->H[i * N + j];
        }
        if (N == 1) {
            /* the single-wheel equation, exactly as it always was */
            double A = t->A[0], B = t->B[0];
            if (A > 0) {
                if (wr__hertz_root(A, B * t->hertz[0], t->delta[0], &t->dl[0]))
                    return wr__msg(t->errmsg, WR_EINTERNAL,
                                   "Hertz iteration did not converge at step %zu", t->steps);
            } else
                t->dl[0] = 0;
        } else {
            for (i = 0; i < N; i++)
                t->dl[i] = t->delta[i];
            if (wr__train_coupled_root(t))
                return wr__msg(t->errmsg, WR_EINTERNAL,
                               "coupled Hertz iteration did not converge at step %zu", t->steps);
        }
        for (i = 0; i < N; i++) {
            double d = t->dl[i];
            t->Qn[i] = d > 0 ? t->hertz[i] * d * sqrt(d) : 0.0;
        }
        for (i = 0; i < N; i++) {
            double w = 0;
            for (j = 0; j < N; j++)
                w = (j == 0) ? k0[i * N] * t->Qn[0] : w + k0[i * N + j] * t->Qn[j];
            t->wn[i] = w + t->h[i];
        }
        /* corrector: this step's forces; velocities */
        if (t->rigid) {
            for (i = 0; i < n; i++) {
                int wi = t->wheel_of[i];
                double Q = wi >= 0 ? t->Qn[wi] : 0.0;
                t->yh[n + i] = v[i] + t->hv[i] * (t->F[i] + (t->f[i] - Q));
                t->yh[i] = t->yh[i] - t->h6[i] * Q;
            }
        } else {
            int m = 2 * n, a;
            for (a = 0; a < m; a++)
                for (j = 0; j < N; j++)
                    t->yh[a] -= t->G1[a * n + t->wd[j]] * t->Qn[j];
        }
        yh = t->yh;
    }
    for (i = 0; i < N; i++)
        if (!isfinite(t->Qn[i]) || !isfinite(t->wn[i]))
            return wr__msg(t->errmsg, WR_EINVAL,
                           "step %zu overflows (contact force %g N at wheel %d, roughness %g m): "
                           "the inputs are far outside the model's range", t->steps, t->Qn[i], i,
                           r ? r[i] : 0.0);
    for (i = 0; i < 2 * n; i++)
        if (!isfinite(yh[i]))
            return wr__msg(t->errmsg, WR_EINVAL,
                           "step %zu overflows (vehicle dof %d): the inputs are far outside the "
                           "model's range", t->steps, i % n);
    /* commit */
    memcpy(t->y, yh, sizeof(double) * 2 * n);
    for (i = 0; i < n; i++) {
        int wi = t->wheel_of[i];
        t->F[i] = t->f[i] - (wi >= 0 ? t->Qn[wi] : 0.0);
    }
    for (i = 0; i < N; i++) {
        double *ring = t->ring + (size_t)i * 2 * t->Lr;
        int lost = t->steps > 0 && !(t->dl[i] > 0);
        if (lost)
            st = WR_INFO_CONTACT_LOST;
        t->lost[i] += (size_t)lost;
        /* N = 1 keeps the single-wheel guess (0 after separation) */
        t->delta[i] = (N == 1 && !(t->dl[i] > 0)) ? 0.0 : t->dl[i];
        ring[ir] = ring[ir + t->Lr] = t->Qn[i];
        if (out) {
            out[3 * i] = t->Qn[i];
            out[3 * i + 1] = t->wn[i];
            out[3 * i + 2] = t->y[t->wd[i]];
        }
    }
    t->steps++;
    return st | t->info;
}

int wr_train_run(wr_train *t, size_t n, const double *r, double *force, double *rail, double *wheel)
{
    size_t s;
    int flags = 0, i, N;
    double *o;
    if (!t)
        return WR_EINVAL;
    N = t->N;
    o = t->o;
    for (s = 0; s < n; s++) {
        int st = wr_train_step(t, r ? r + s * N : NULL, o);
        if (st < 0)
            return st;
        flags |= st;
        for (i = 0; i < N; i++) {
            if (force)
                force[s * N + i] = o[3 * i];
            if (rail)
                rail[s * N + i] = o[3 * i + 1];
            if (wheel)
                wheel[s * N + i] = o[3 * i + 2];
        }
    }
    return flags | (n == 0 ? t->info : 0);
}
