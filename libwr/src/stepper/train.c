/* train.c — the N-wheel contact stepper (see wr_train.h): create as named
 * steps, the step, the accessors.  wr_contact (contact.c) is its N = 1
 * case; the vehicle is reached only through its operations. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stepper/train_internal.h"
#include "vehicle/vehicle.h"

#define ROUGHNESS_MAX 1.0 /* m: the largest roughness or defect depth a step accepts */

/* ------------------------------------------------------------ destroy */

static void free_tables(train_tables *tb, int N)
{
    int i;
    if (tb->krev && tb->owner)
        for (i = 0; i < N * N; i++)
            if (tb->owner[i]) {
                free(tb->krev[i]);
                free(tb->krevf[i]);
                free(tb->krevh[i]);
                free(tb->hscale[i]);
            }
    free(tb->krev);
    free(tb->krevf);
    free(tb->krevh);
    free(tb->hscale);
    free(tb->shift);
    free(tb->owner);
    free(tb->k2);
    free(tb->cnt);
    free(tb->k0);
}

static void free_work(train_work *w)
{
    free(w->h);
    free(w->A);
    free(w->B);
    free(w->J);
    free(w->dl);
    free(w->dn);
    free(w->q);
    free(w->s);
    free(w->tr);
    free(w->wn);
    free(w->Qn);
    free(w->zh);
    free(w->zn);
    free(w->H);
    free(w->o);
    free(w->piv);
}

void wr_train_destroy(wr_train *t)
{
    if (!t)
        return;
    free_tables(&t->tab, t->N);
    free_work(&t->ws);
    free(t->hist.ring);
    free(t->hist.pend);
    free(t->hertz);
    free(t->Q0);
    free(t->delta);
    free(t->lost);
    wr_vehicle_model_free(&t->veh);
    free(t);
}

/* ------------------------------------------------------------ create steps */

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

static int check_model(const wr_kernel_set *set, const wr_vehicle_model *m, wr_error *err)
{
    const wr_vehicle_ops *o = m ? m->ops : NULL;
    int N = wr_kernel_set_wheels(set);
    double dt;
    wr_kernel_set_size(set, NULL, NULL, &dt, NULL);
    if (!o || !o->start || !o->predict || !o->correct || !o->commit || !o->statics ||
        !o->nyquist || !o->wheel_force || !o->state)
        return wr__err(err, WR_EINVAL, "vehicle model: %s", !m ? "NULL" : "an operation is NULL");
    if (m->wheels != N)
        return wr__err(err, WR_EINVAL, "vehicle wheels = %d: the kernel set has %d", m->wheels, N);
    if (m->dofs < N)
        return wr__err(err, WR_EINVAL, "vehicle dofs = %d: must be >= wheels = %d", m->dofs, N);
    if (!(fabs(m->dt - dt) <= 1e-12 * dt))
        return wr__err(err, WR_EINVAL, "vehicle model dt = %g s: the kernel set's is %g s", m->dt, dt);
    return WR_OK;
}

/* The scalars, and the near-critical flag from the set's kernel. */
static void set_scalars(wr_train *t, const wr_kernel_set *set, const wr_train_config *cfg)
{
    const wr_kernel *K = wr_kernel_set_kernel(set);
    double vcr = wr_kernel_critical_speed(K), step;
    int i, Mmax = 0, N = wr_kernel_set_wheels(set);
    t->N = N;
    t->n = t->veh.dofs;
    t->start = cfg->start;
    t->phase0 = cfg->phase0;
    wr_kernel_set_size(set, &t->P, NULL, &t->dt, &step);
    t->info = (vcr > 0 && step / t->dt >= WR_CRITICAL_RATIO * vcr) ? WR_INFO_NEAR_CRITICAL : 0;
    for (i = 0; i < N * N; i++) {
        int f, L;
        wr_kernel_set_table(set, i / N, i % N, &f, &L);
        if (L > 0 && f + L - 1 > Mmax)
            Mmax = f + L - 1;
    }
    t->hist.Lr = (size_t)Mmax + 1;
    t->hist.blk = wr__train_cycle_blocks(N, t->P, Mmax);
}

#define ALLOC(ptr, count) ((ptr) = calloc((size_t)(count) + 1, sizeof *(ptr)))

static int allocate(wr_train *t)
{
    int N = t->N, n = t->n;
    train_tables *tb = &t->tab;
    train_work *w = &t->ws;
    int ok = ALLOC(tb->k2, N * N) && ALLOC(tb->cnt, N * N) && ALLOC(tb->krev, N * N) &&
             ALLOC(tb->krevf, N * N) && ALLOC(tb->krevh, N * N) && ALLOC(tb->hscale, N * N) &&
             ALLOC(tb->shift, N * N) && ALLOC(tb->owner, N * N) &&
             ALLOC(tb->k0, (size_t)t->P * N * N);
    ok = ok && ALLOC(t->hist.ring, 2 * t->hist.Lr * N) &&
         ALLOC(t->hist.pend, (size_t)N * t->hist.blk * t->P);
    ok = ok && ALLOC(t->hertz, N) && ALLOC(t->Q0, N) && ALLOC(t->delta, N) && ALLOC(t->lost, N);
    ok = ok && ALLOC(w->h, N) && ALLOC(w->A, N) && ALLOC(w->B, N * N) && ALLOC(w->J, N * N) &&
         ALLOC(w->dl, N) && ALLOC(w->dn, N) && ALLOC(w->q, N) && ALLOC(w->s, N) &&
         ALLOC(w->tr, N) && ALLOC(w->wn, N) && ALLOC(w->Qn, N) && ALLOC(w->zh, N) &&
         ALLOC(w->zn, N) && ALLOC(w->H, N * N) && ALLOC(w->o, 3 * N) && ALLOC(w->piv, N + n);
    return ok ? WR_OK : WR_ENOMEM;
}

/* Wheel i's offset in steps. */
static long wheel_steps(const wr_kernel_set *set, int i)
{
    double step;
    wr_kernel_set_size(set, NULL, NULL, NULL, &step);
    return lround(wr_kernel_set_offset(set, i) / step);
}

/* A pair whose table is an earlier owning pair's with rows shifted (the
 * same offset difference: K_ij[p] = T_D[p + A_i]) shares that copy. */
static int share_rows(wr_train *t, const wr_kernel_set *set, int ij, const double *T, int f, int L)
{
    train_tables *tb = &t->tab;
    int N = t->N, i = ij / N, j = ij % N, ab, p;
    long Ai = wheel_steps(set, i), D = Ai - wheel_steps(set, j);
    for (ab = 0; ab < ij; ab++) {
        int a = ab / N, b2 = ab % N, fa, La, found = 1;
        long Aa = wheel_steps(set, a), sh;
        const double *Ta = wr_kernel_set_table(set, a, b2, &fa, &La);
        if (!tb->owner[ab] || Aa - wheel_steps(set, b2) != D || fa != f || La != L)
            continue;
        sh = ((Ai - Aa) % t->P + t->P) % t->P; /* row p of ij = row p + sh of ab */
        for (p = 0; p < t->P && found; p++)
            found = !memcmp(T + (size_t)p * L, Ta + (size_t)((p + sh) % t->P) * L,
                            sizeof(double) * L);
        if (found) {
            tb->krev[ij] = tb->krev[ab];
            tb->krevf[ij] = tb->krevf[ab];
            tb->krevh[ij] = tb->krevh[ab];
            tb->hscale[ij] = tb->hscale[ab];
            tb->shift[ij] = (int)((tb->shift[ab] + sh) % t->P);
            return 1;
        }
    }
    return 0;
}

/* Pair ij's cross rows as scaled 16-bit integers: each phase row by its
 * largest |entry| / 32766, rounded with error feedback along the lags
 * (each entry's rounding error carried into the next one, |carry| <=
 * 1/2): the errors e_k = c_(k-1) - c_k telescope, so a sum over the row
 * against forces Q(n - k) is off by sum_k c_k (Q(n-k-1) - Q(n-k)) scale,
 * bounded by the forces' change per step, not by their size.  Plain
 * rounding (error up to 1/2 per entry, uncorrelated) moved the forces of
 * the four-wheel bench by 2.4e-4 of the load. */
static int int16_rows(wr_train *t, int ij, const double *T, int f, int L)
{
    train_tables *tb = &t->tab;
    int c = tb->cnt[ij], k2 = tb->k2[ij], p, tt;
    if (!(tb->krevh[ij] = malloc(((size_t)t->P * c + 1) * sizeof(int16_t))) ||
        !(tb->hscale[ij] = malloc(((size_t)t->P + 1) * sizeof(double))))
        return WR_ENOMEM;
    for (p = 0; p < t->P; p++) {
        const double *row = T + (size_t)p * L + (k2 - f);
        double peak = 0, sc, carry = 0;
        for (tt = 0; tt < c; tt++)
            peak = fmax(peak, fabs(row[-tt]));
        sc = peak / 32766.0;
        tb->hscale[ij][p] = sc;
        for (tt = 0; tt < c; tt++) {
            double x = sc > 0 ? row[-tt] / sc + carry : 0.0; /* |x| <= 32766.5 */
            long q = lround(x);
            carry = x - (double)q;
            tb->krevh[ij][(size_t)p * c + tt] = (int16_t)q;
        }
    }
    return WR_OK;
}

/* Pair ij's reversed history lags k2 .. k1 (self pairs in double, cross
 * pairs in the set's cross_precision). */
static int reverse_rows(wr_train *t, const wr_kernel_set *set, int ij, const double *T, int f,
                        int L)
{
    train_tables *tb = &t->tab;
    int c = tb->cnt[ij], k2 = tb->k2[ij], p, tt, prec = wr_kernel_set_cross_precision(set);
    tb->owner[ij] = 1;
    if (ij / t->N != ij % t->N && prec == WR_CROSS_INT16)
        return int16_rows(t, ij, T, f, L);
    if (ij / t->N == ij % t->N || prec == WR_CROSS_DOUBLE) {
        if (!(tb->krev[ij] = malloc(((size_t)t->P * c + 1) * sizeof(double))))
            return WR_ENOMEM;
        for (p = 0; p < t->P; p++)
            for (tt = 0; tt < c; tt++)
                tb->krev[ij][(size_t)p * c + tt] = T[(size_t)p * L + (k2 - tt - f)];
    } else {
        if (!(tb->krevf[ij] = malloc(((size_t)t->P * c + 1) * sizeof(float))))
            return WR_ENOMEM;
        for (p = 0; p < t->P; p++)
            for (tt = 0; tt < c; tt++)
                tb->krevf[ij][(size_t)p * c + tt] = (float)T[(size_t)p * L + (k2 - tt - f)];
    }
    return WR_OK;
}

/* The tables: reversed history lags and the lag-0 coefficients. */
static int copy_tables(wr_train *t, const wr_kernel_set *set)
{
    int N = t->N, ij, p;
    for (ij = 0; ij < N * N; ij++) {
        int f, L, k1;
        const double *T = wr_kernel_set_table(set, ij / N, ij % N, &f, &L);
        if (L == 0)
            continue;
        for (p = 0; p < t->P; p++)
            if (f == 0)
                t->tab.k0[(size_t)p * N * N + ij] = T[(size_t)p * L];
        k1 = f > 1 ? f : 1;
        t->tab.k2[ij] = f + L - 1;
        t->tab.cnt[ij] = t->tab.k2[ij] - k1 + 1;
        if (t->tab.cnt[ij] <= 0) {
            t->tab.k2[ij] = t->tab.cnt[ij] = 0;
            continue;
        }
        if (!share_rows(t, set, ij, T, f, L) && reverse_rows(t, set, ij, T, f, L))
            return WR_ENOMEM;
    }
    return WR_OK;
}

/* The rail's lag-0 compliance plus the vehicle's instantaneous one must be
 * positive on every wheel at every phase (the vehicle's H as its first
 * predict gives it, before the start). */
static int check_instantaneous(wr_train *t, wr_error *err)
{
    int N = t->N, p, i;
    t->veh.ops->predict(t->veh.content, t->ws.zh, t->ws.H);
    for (p = 0; p < t->P; p++)
        for (i = 0; i < N; i++) {
            double k0 = t->tab.k0[((size_t)p * N + i) * N + i], Hi = t->ws.H[i * N + i];
            if (!(k0 + Hi > 0))
                return wr__err(err, WR_EINVAL, "kernel K_%d%d[%d][0] = %g m/N: with the vehicle's "
                               "instantaneous compliance %g m/N the sum must be > 0", i, i, p, k0,
                               Hi);
        }
    return WR_OK;
}

/* The static loads; a rest start needs none (its loads then only enter the
 * step limit: the constant forces on the wheels). */
static int start_loads(wr_train *t, const wr_kernel_set *set, wr_error *err)
{
    int st = wr__train_statics(t, set, err), i;
    if (!st || t->start == WR_START_STATIC)
        return st;
    t->veh.ops->wheel_force(t->veh.content, t->Q0);
    for (i = 0; i < t->N; i++)
        t->Q0[i] = fmax(0.0, t->Q0[i]);
    wr__err(err, WR_OK, "%s", "");
    return WR_OK;
}

/* The history before step 0: the static loads (static start) or none. */
static void fill_ring(wr_train *t)
{
    size_t l, Lr2 = 2 * t->hist.Lr;
    int i;
    for (i = 0; i < t->N; i++) {
        double q = t->start == WR_START_STATIC ? t->Q0[i] : 0.0;
        for (l = 0; l < Lr2; l++)
            t->hist.ring[(size_t)i * Lr2 + l] = q;
    }
}

/* Everything but the stability check; takes the model (also on failure). */
static wr_train *build(const wr_kernel_set *set, wr_vehicle_model *model,
                       const wr_train_config *cfg, wr_error *err)
{
    wr_train *t;
    int st;
    if ((st = check_cfg(set, cfg, err)) || (st = check_model(set, model, err)) ||
        !(t = calloc(1, sizeof *t))) {
        if (!st)
            wr__err(err, WR_ENOMEM, "out of memory");
        wr_vehicle_model_free(model);
        return NULL;
    }
    t->veh = *model;
    memset(model, 0, sizeof *model);
    set_scalars(t, set, cfg);
    if ((st = allocate(t)) || (st = copy_tables(t, set))) {
        wr__err(err, st, "out of memory for a %d-wheel stepper", t->N);
        wr_train_destroy(t);
        return NULL;
    }
    memcpy(t->hertz, cfg->hertz, sizeof(double) * t->N);
    if ((st = check_instantaneous(t, err)) || (st = start_loads(t, set, err))) {
        wr_train_destroy(t);
        return NULL;
    }
    fill_ring(t);
    wr__train_history_init(t);
    return t;
}

/* The linear vehicle of a configuration as a model at the set's step. */
static int linear_model(const wr_kernel_set *set, const wr_vehicle_config *v,
                        const wr_train_config *cfg, wr_vehicle_model *m, wr_error *err)
{
    int rigid = 0, st;
    double dt;
    memset(m, 0, sizeof *m);
    if ((st = check_cfg(set, cfg, err)) ||
        (st = wr__vehicle_check(v, wr_kernel_set_wheels(set), &rigid, err)))
        return st;
    wr_kernel_set_size(set, NULL, NULL, &dt, NULL);
    return wr__vehicle_linear_model(v, dt, rigid, m, err);
}

int wr_train_dt_limit(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                      const wr_train_config *cfg, double *dt_max, wr_error *err)
{
    wr_vehicle_model m;
    wr_train *t;
    int st;
    if (!dt_max)
        return wr__err(err, WR_EINVAL, "dt_max is NULL");
    if ((st = linear_model(set, vehicle, cfg, &m, err)))
        return st;
    if (!(t = build(set, &m, cfg, err)))
        return err ? err->status : WR_EINVAL;
    st = wr__train_dt_limit(t, set, dt_max, err);
    wr_train_destroy(t);
    return st ? st : wr__err(err, WR_OK, "%s", "");
}

wr_train *wr_train_create_model(const wr_kernel_set *set, wr_vehicle_model *model,
                                const wr_train_config *cfg, wr_error *err)
{
    wr_train *t = build(set, model, cfg, err);
    double lim;
    if (!t)
        return NULL;
    if (wr__train_dt_limit(t, set, &lim, err)) {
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
    if (wr_kernel_set_passivity(set, &t->pas, err)) {
        wr_train_destroy(t);
        return NULL;
    }
    if (t->pas.relative > WR_PASSIVITY_TOLERANCE)
        t->info |= WR_INFO_NOT_PASSIVE;
    wr__err(err, WR_OK, "%s", "");
    return t;
}

wr_train *wr_train_create(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                          const wr_train_config *cfg, wr_error *err)
{
    wr_vehicle_model m;
    if (linear_model(set, vehicle, cfg, &m, err))
        return NULL;
    return wr_train_create_model(set, &m, cfg, err);
}

void wr__train_set_info(wr_train *t, double v_cr, double V)
{
    t->info = (t->info & ~WR_INFO_NEAR_CRITICAL) |
              ((v_cr > 0 && V >= WR_CRITICAL_RATIO * v_cr) ? WR_INFO_NEAR_CRITICAL : 0);
}

int wr_train_flags(const wr_train *t) { return t ? t->seen | t->info : 0; }

int wr_train_passivity(const wr_train *t, wr_passivity *out)
{
    if (!t || !out)
        return WR_EINVAL;
    *out = t->pas;
    return WR_OK;
}

const char *wr_train_errmsg(const wr_train *t) { return t ? t->errmsg : ""; }
int wr_train_wheels(const wr_train *t) { return t ? t->N : 0; }
size_t wr_train_steps(const wr_train *t) { return t ? t->steps : 0; }

size_t wr_train_table_bytes(const wr_train *t)
{
    size_t b = 0;
    int ij;
    if (!t)
        return 0;
    for (ij = 0; ij < t->N * t->N; ij++) {
        size_t e = (size_t)t->P * (size_t)t->tab.cnt[ij];
        if (!t->tab.owner[ij])
            continue;
        b += t->tab.krev[ij] ? e * sizeof(double) : 0;
        b += t->tab.krevf[ij] ? e * sizeof(float) : 0;
        b += t->tab.krevh[ij] ? e * sizeof(int16_t) + (size_t)t->P * sizeof(double) : 0;
    }
    return b;
}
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
    t->veh.ops->state(t->veh.content, x, v);
    return WR_OK;
}

/* ------------------------------------------------------------ the step */

static int check_roughness(wr_train *t, const double *r)
{
    int i;
    for (i = 0; r && i < t->N; i++) {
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
    return WR_OK;
}

/* w = h + K0 Q of this step's forces into ws.wn. */
static void rail_deflection(wr_train *t, const double *k0)
{
    int N = t->N, i, j;
    for (i = 0; i < N; i++) {
        double w = 0;
        for (j = 0; j < N; j++)
            w = (j == 0) ? k0[i * N] * t->ws.Qn[0] : w + k0[i * N + j] * t->ws.Qn[j];
        t->ws.wn[i] = w + t->ws.h[i];
    }
}

/* Step 0: the wheels on the deflected rail, compressed by delta (static)
 * or touching it (rest); the vehicle's start staged.  Returns its status. */
static int first_step(wr_train *t, const double *r, const double *k0)
{
    int N = t->N, i, stat = t->start == WR_START_STATIC;
    for (i = 0; i < N; i++) {
        t->ws.Qn[i] = stat ? t->Q0[i] : 0.0;
        t->ws.dl[i] = stat ? pow(t->Q0[i] / t->hertz[i], 2.0 / 3.0) : 0.0;
    }
    rail_deflection(t, k0);
    for (i = 0; i < N; i++) {
        double ri = r ? r[i] : 0.0;
        t->ws.zn[i] = stat ? t->ws.wn[i] + t->ws.dl[i] + ri : ri;
    }
    return t->veh.ops->start(t->veh.content, stat, t->ws.zn, t->ws.Qn);
}

/* A later step: the vehicle's prediction, the coupled Hertz equations
 * delta = A - B Q(delta), the forces, the vehicle's correction.  Returns
 * the vehicle's status, or a negative status (message set). */
static int next_step(wr_train *t, const double *r, const double *k0)
{
    int N = t->N, i, j;
    train_work *w = &t->ws;
    t->veh.ops->predict(t->veh.content, w->zh, w->H);
    for (i = 0; i < N; i++) {
        w->A[i] = w->zh[i] - w->h[i] - (r ? r[i] : 0.0);
        for (j = 0; j < N; j++)
            w->B[i * N + j] = k0[i * N + j] + w->H[i * N + j];
    }
    if (N == 1) {
        /* the single-wheel equation, exactly as it always was */
        double A = w->A[0], B = w->B[0];
        if (A > 0) {
            if (wr__hertz_root(A, B * t->hertz[0], t->delta[0], &w->dl[0]))
                return wr__msg(t->errmsg, WR_EINTERNAL,
                               "Hertz iteration did not converge at step %zu", t->steps);
        } else
            w->dl[0] = 0;
    } else {
        for (i = 0; i < N; i++)
            w->dl[i] = t->delta[i];
        if (wr__train_coupled_root(t))
            return wr__msg(t->errmsg, WR_EINTERNAL,
                           "coupled Hertz iteration did not converge at step %zu", t->steps);
    }
    for (i = 0; i < N; i++) {
        double d = w->dl[i];
        w->Qn[i] = d > 0 ? t->hertz[i] * d * sqrt(d) : 0.0;
    }
    rail_deflection(t, k0);
    return t->veh.ops->correct(t->veh.content, w->Qn, w->zn);
}

/* Refuse a step whose forces, rail or vehicle are not finite. */
static int check_overflow(wr_train *t, const double *r, int vehicle_bad)
{
    int i;
    for (i = 0; i < t->N; i++)
        if (!isfinite(t->ws.Qn[i]) || !isfinite(t->ws.wn[i]))
            return wr__msg(t->errmsg, WR_EINVAL,
                           "step %zu overflows (contact force %g N at wheel %d, roughness %g m): "
                           "the inputs are far outside the model's range", t->steps, t->ws.Qn[i],
                           i, r ? r[i] : 0.0);
    if (vehicle_bad > 0)
        return wr__msg(t->errmsg, WR_EINVAL,
                       "step %zu overflows (vehicle dof %d): the inputs are far outside the "
                       "model's range", t->steps, vehicle_bad - 1);
    return WR_OK;
}

/* Keep the step: vehicle, compressions, lost contacts, ring, outputs. */
static int commit(wr_train *t, double *out)
{
    int N = t->N, i, st = WR_OK;
    size_t ir = t->steps % t->hist.Lr;
    t->veh.ops->commit(t->veh.content);
    for (i = 0; i < N; i++) {
        double *ring = t->hist.ring + (size_t)i * 2 * t->hist.Lr, d = t->ws.dl[i];
        int lost = t->steps > 0 && !(d > 0);
        if (lost)
            st = WR_INFO_CONTACT_LOST;
        t->lost[i] += (size_t)lost;
        /* N = 1 keeps the single-wheel guess (0 after separation) */
        t->delta[i] = (N == 1 && !(d > 0)) ? 0.0 : d;
        ring[ir] = ring[ir + t->hist.Lr] = t->ws.Qn[i];
        if (out) {
            out[3 * i] = t->ws.Qn[i];
            out[3 * i + 1] = t->ws.wn[i];
            out[3 * i + 2] = t->ws.zn[i];
        }
    }
    t->steps++;
    return st;
}

int wr_train_step(wr_train *t, const double *r, double *out)
{
    int p, st, i;
    const double *k0;
    if (!t)
        return WR_EINVAL;
    if ((st = check_roughness(t, r)))
        return st;
    p = (int)(((size_t)t->phase0 + t->steps) % (size_t)t->P);
    k0 = t->tab.k0 + (size_t)p * t->N * t->N;
    wr__train_history_sums(t, p);
    /* the new state is staged and committed only if finite */
    st = t->steps == 0 ? first_step(t, r, k0) : next_step(t, r, k0);
    if (st < 0 || (st = check_overflow(t, r, st)))
        return st;
    st = commit(t, out);
    for (i = 0; r && i < t->N; i++)
        t->excited |= r[i] != 0;
    /* contact lost although nothing but the model excited the wheels */
    if (st && !t->excited && t->start == WR_START_STATIC)
        st |= WR_INFO_SELF_EXCITED;
    t->seen |= st;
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
    o = t->ws.o;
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
