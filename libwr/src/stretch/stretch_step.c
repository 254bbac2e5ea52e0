/* stretch_step.c — the time-domain stretch's step: Newmark's average-
 * acceleration rule in incremental form (the equilibrium of the last step
 * stands in for K u_n, so one matrix product with M per step),
 *   Keff du = P_{n+1} - P_n + M (4/dt v_n + 2 a_n) + 2 C v_n
 *             + sum_b (1 - e_b) f_b,n,
 * the load-free predictor solved once, the wheels' compliance from cached
 * columns of Keff^-1 at their elements' dofs, the Hertz equations of the
 * step, then the Maxwell branches, velocities and accelerations. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_internal.h"
#include "stepper/train_internal.h"

#define GS_MAX 200   /* Gauss-Seidel sweeps of the coupled wheels */
#define GS_TOL 1e-13 /* relative change of the forces that ends them */

double wr__stretch_spring_force(const wr_stretch *s, size_t i)
{
    const st_spring *sp = &s->spr[i];
    double du = s->u[sp->a] - (sp->b == ST_GROUND ? 0.0 : s->u[sp->b]);
    double dv = s->v[sp->a] - (sp->b == ST_GROUND ? 0.0 : s->v[sp->b]);
    double f = sp->k * du + sp->c * dv;
    int j;
    if (sp->gap)
        return wr__stretch_gap_force(s, sp->gap - 1);
    for (j = 0; j < sp->nb; j++)
        f += s->bf[sp->b0 + j];
    return f;
}

static double quantity(const wr_stretch *s, const st_support *p, int q)
{
    switch (q) {
    case WR_STRETCH_SPRING0_FORCE:
    case WR_STRETCH_SPRING1_FORCE:
        return p->spring[q] >= 0 ? wr__stretch_spring_force(s, (size_t)p->spring[q]) : 0.0;
    case WR_STRETCH_RAIL:
        return s->u[p->rail];
    default:
        return p->mass[q - WR_STRETCH_MASS1] >= 0 ? s->u[p->mass[q - WR_STRETCH_MASS1]] : 0.0;
    }
}

void wr__stretch_envelope_update(wr_stretch *s)
{
    size_t i;
    int q;
    for (q = 0; q < WR_STRETCH_N_QUANTITIES; q++)
        for (i = 0; i < s->n_sup; i++) {
            double v = quantity(s, &s->sup[i], q);
            size_t k = (size_t)q * s->n_sup + i;
            if (s->steps == 0 && !s->env_init) {
                s->env_max[k] = s->env_min[k] = v;
                continue;
            }
            if (v > s->env_max[k])
                s->env_max[k] = v;
            if (v < s->env_min[k])
                s->env_min[k] = v;
        }
    s->env_init = 1;
}

/* Add N F at x (element e) into vector p. */
static void load(double *p, size_t e, const double N[4], double F)
{
    int k;
    for (k = 0; k < 4; k++)
        p[2 * e + (size_t)k] += N[k] * F;
}

/* The same on the w dofs of nodes n0 .. n0+3 (a wheel's spread force). */
static void load_w(double *p, size_t n0, const double N[4], double F)
{
    int k;
    for (k = 0; k < 4; k++)
        p[2 * (n0 + (size_t)k)] += N[k] * F;
}

static double at_w(const double *u, size_t n0, const double N[4])
{
    return N[0] * u[2 * n0] + N[1] * u[2 * n0 + 2] + N[2] * u[2 * n0 + 4] + N[3] * u[2 * n0 + 6];
}

/* The columns of Keff^-1 at the w dofs of nodes e .. e+3 (one new solve
 * when the wheel has moved on by one element). */
static int columns(wr_stretch *s, st_wheel *w, size_t e)
{
    size_t n = (size_t)s->n;
    int k0 = 0, k;
    if (w->have && w->el == e)
        return 0;
    if (w->have && e == w->el + 1) {
        memmove(w->cols, w->cols + n, 3 * n * sizeof *w->cols);
        k0 = 3;
    }
    memset(w->cols + (size_t)k0 * n, 0, (size_t)(4 - k0) * n * sizeof *w->cols);
    for (k = k0; k < 4; k++)
        w->cols[(size_t)k * n + 2 * (e + (size_t)k)] = 1.0;
    s->solves += (size_t)(4 - k0);
    if (wr__klu_solve(s->klu, 4 - k0, w->cols + (size_t)k0 * n))
        return -1;
    w->el = e;
    w->have = 1;
    return 0;
}

/* The static compliance block of the six dofs around element e (w of
 * nodes e-1 .. e+2, theta of e and e+1), six static solves per element. */
static int static_block(wr_stretch *s, st_wheel *w, size_t e)
{
    size_t n = (size_t)s->n, d[6];
    int i, j;
    if (w->have6 && w->c6_el == e)
        return 0;
    d[0] = 2 * (e - 1);
    d[1] = 2 * e;
    d[2] = 2 * e + 1;
    d[3] = 2 * (e + 1);
    d[4] = 2 * (e + 1) + 1;
    d[5] = 2 * (e + 2);
    memset(s->scr6, 0, 6 * n * sizeof *s->scr6);
    for (j = 0; j < 6; j++)
        s->scr6[(size_t)j * n + d[j]] = 1.0;
    for (j = 0; j < s->n_fixed; j++)
        for (i = 0; i < 6; i++)
            s->scr6[(size_t)i * n + (size_t)s->fixed[j]] = 0.0;
    s->solves += 6;
    if (wr__klu_solve(s->kst, 6, s->scr6))
        return -1;
    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++)
            w->C6[6 * i + j] = s->scr6[(size_t)j * n + d[i]];
    w->c6_el = e;
    w->have6 = 1;
    return 0;
}

/* The quasi-static correction of a wheel at x: the exact static compliance
 * of the point force (nodal interpolation plus the element's own) minus
 * that of the spread force the dynamics carry. */
static int correction(wr_stretch *s, st_wheel *w, double x)
{
    double M[4], P[6], Sp[6], cp = 0, cs = 0;
    size_t e = w->n0 + 1;
    int i, j;
    if (static_block(s, w, e))
        return -1;
    wr__stretch_shape(s, x, e, M);
    P[0] = 0;
    P[1] = M[0];
    P[2] = M[1];
    P[3] = M[2];
    P[4] = M[3];
    P[5] = 0;
    Sp[0] = w->N[0];
    Sp[1] = w->N[1];
    Sp[2] = 0;
    Sp[3] = w->N[2];
    Sp[4] = 0;
    Sp[5] = w->N[3];
    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++) {
            cp += P[i] * w->C6[6 * i + j] * P[j];
            cs += Sp[i] * w->C6[6 * i + j] * Sp[j];
        }
    w->dc = cp - cs + wr__stretch_local_compliance(s, e, x);
    return 0;
}

/* Compliance of wheel i's contact point to a unit force at wheel j's. */
static double compliance(const wr_stretch *s, int i, int j)
{
    const st_wheel *wi = &s->w[i], *wj = &s->w[j];
    size_t n = (size_t)s->n;
    double c = 0;
    int k;
    for (k = 0; k < 4; k++)
        c += wj->N[k] * at_w(wj->cols + (size_t)k * n, wi->n0, wi->N);
    return c;
}

/* The compressions and forces of the step: one wheel the scalar root,
 * several by nonlinear Gauss-Seidel over the coupled equations
 * delta_i = A_i - sum_j B_ij Q_j. */
static int contact(wr_stretch *s, const double *A, double B[][WR_STRETCH_MAX_WHEELS],
                   double *Q, double *delta)
{
    int i, j, it;
    for (it = 0; it < GS_MAX; it++) {
        double change = 0, scale = 0;
        for (i = 0; i < s->nw; i++) {
            double Ai = A[i], q;
            const wr_stretch_wheel *p = &s->w[i].p;
            for (j = 0; j < s->nw; j++)
                if (j != i)
                    Ai -= B[i][j] * Q[j];
            if (Ai <= 0) {
                delta[i] = Ai;
                q = 0;
            } else {
                if (wr__hertz_root(Ai, B[i][i] * p->hertz, delta[i] > 0 ? delta[i] : Ai,
                                   &delta[i]))
                    return -1;
                q = p->hertz * delta[i] * sqrt(delta[i]);
            }
            change = fmax(change, fabs(q - Q[i]));
            scale = fmax(scale, fmax(fabs(q), p->load));
            Q[i] = q;
        }
        if (s->nw == 1 || change <= GS_TOL * scale)
            return 0;
    }
    return -1;
}

/* The right-hand side of the load-free predictor into s->rhs. */
static void predictor_rhs(wr_stretch *s, size_t nf, const double *xf, const double *F)
{
    size_t i, n = (size_t)s->n, d;
    double dt = s->cfg.dt, *y = s->rsum + ST_MAX_RAILS * n, *rhs = s->rhs;
    int j;
    for (d = 0; d < n; d++)
        y[d] = 4.0 / dt * s->v[d] + 2.0 * s->a[d];
    /* M y and the rail branches' history sum_g Kg[g] rsum_g together */
    wr__rows_mul(&s->MK, s->rsum, rhs);
    for (d = 0; d < n; d++)
        rhs[d] -= s->p0[d];
    for (i = 0; i < nf; i++) {
        double N[4];
        size_t e = wr__stretch_shape(s, xf[i], 0, N);
        load(rhs, e, N, F[i]);
    }
    for (i = 0; i < s->n_spr; i++) {
        const st_spring *sp = &s->spr[i];
        double f = 2.0 * sp->c * (s->v[sp->a] - (sp->b == ST_GROUND ? 0.0 : s->v[sp->b]));
        for (j = 0; j < sp->nb; j++)
            f += (1.0 - s->br[sp->b0 + j].e) * s->bf[sp->b0 + j];
        rhs[sp->a] += f;
        if (sp->b != ST_GROUND)
            rhs[sp->b] -= f;
    }
    for (i = 0; i < s->n_damp; i++)
        rhs[s->damp_dof[i]] += 2.0 * s->damp_c[i] * s->v[s->damp_dof[i]];
    for (j = 0; j < s->n_fixed; j++)
        rhs[s->fixed[j]] = 0;
}

static int check_inputs(const wr_stretch *s, const double *r, size_t nf, const double *xf,
                        const double *F, char *msg)
{
    size_t i;
    double t1 = (double)(s->steps + 1) * s->cfg.dt;
    if (nf && (!xf || !F))
        return wr__msg(msg, WR_EINVAL, "xf or F is NULL with nf = %zu", nf);
    for (i = 0; i < nf; i++)
        if (!wr__finite(F[i]) || !(xf[i] >= s->x_lo && xf[i] <= s->x_hi))
            return wr__msg(msg, WR_EINVAL,
                           "force %zu: F = %g N at xf = %g m: must be finite and on the "
                           "modelled rail [%g, %g] m", i, F[i], xf[i], s->x_lo, s->x_hi);
    for (i = 0; i < (size_t)s->nw; i++) {
        double x = s->w[i].p.x0 + s->cfg.speed * t1;
        if (r && (!wr__finite(r[i]) || fabs(r[i]) > 1.0))
            return wr__msg(msg, WR_EINVAL, "r[%zu] = %g m: must be finite, |r| <= 1 m", i,
                           r[i]);
        if (x > s->cfg.layout.x_end || x > s->xn[s->n_nodes - 2])
            return wr__msg(msg, WR_EINVAL,
                           "wheel %zu would be at x = %g m at step %zu, beyond the stretch's "
                           "end x_end = %g m (or within an element of the rail's end)", i, x,
                           s->steps + 1, s->cfg.layout.x_end);
    }
    return WR_OK;
}

/* The rail's Maxwell branches: q_j = e_j q_j + (tau_j/dt)(1 - e_j) du on
 * each group's own rail dofs, and their history sum per group (in the
 * branches' order).  Blocks of RB_BLOCK dofs, all branches per block: the
 * sums stay in registers and the innermost loop runs over independent
 * dofs (it vectorises; a loop over the branches of one dof would be a
 * chain of dependent additions). */
#define RB_BLOCK 8
static void rail_branches(wr_stretch *s)
{
    size_t n = (size_t)s->n;
    const double *du = s->du;
    int g, j, d0, k;
    for (g = 0; g < ST_MAX_RAILS; g++) {
        const st_branch *b = s->rb + s->rb_first[g];
        const int nb = s->rb_n[g], lo = s->rg_lo[g], len = s->rg_hi[g] - s->rg_lo[g];
        double *q0 = s->rf + s->rf_off[g], *acc = s->rsum + (size_t)g * n + lo;
        if (!s->rail_has_branches[g])
            continue;
        for (d0 = 0; d0 < len; d0 += RB_BLOCK) {
            double sum[RB_BLOCK] = {0};
            const double *dud = du + lo + d0;
            int m = len - d0 < RB_BLOCK ? len - d0 : RB_BLOCK;
            for (j = 0; j < nb; j++) {
                double *q = q0 + (size_t)j * (size_t)len + d0;
                const double e = b[j].e, gam = b[j].gam, hist = b[j].hist;
                for (k = 0; k < m; k++) {
                    double qd = e * q[k] + gam * dud[k];
                    q[k] = qd;
                    sum[k] += hist * qd;
                }
            }
            for (k = 0; k < m; k++)
                acc[d0 + k] = sum[k];
        }
    }
}

/* Branches, velocities, accelerations, displacements, loads, wheels. */
static void commit(wr_stretch *s, const double *Q, const double *delta, const double *zhat)
{
    size_t i, n = (size_t)s->n, d;
    double dt = s->cfg.dt, *du = s->du;
    int j;
    for (i = 0; i < s->n_spr; i++) {
        const st_spring *sp = &s->spr[i];
        double rel = du[sp->a] - (sp->b == ST_GROUND ? 0.0 : du[sp->b]);
        for (j = 0; j < sp->nb; j++) {
            const st_branch *b = &s->br[sp->b0 + j];
            s->bf[sp->b0 + j] = b->e * s->bf[sp->b0 + j] + b->g * rel;
        }
    }
    if (s->n_rb)
        rail_branches(s);
    for (d = 0; d < n; d++) {
        double a1 = 4.0 / (dt * dt) * du[d] - 4.0 / dt * s->v[d] - s->a[d];
        s->v[d] = 2.0 / dt * du[d] - s->v[d];
        s->a[d] = a1;
        s->u[d] += du[d];
    }
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        double a1 = (w->p.load - Q[j]) / w->p.mass;
        w->z = zhat[j] - dt * dt / (4.0 * w->p.mass) * Q[j];
        w->v += 0.5 * dt * (w->a + a1);
        w->a = a1;
        w->Q = Q[j];
        w->delta = delta[j];
        w->w = at_w(s->u, w->n0, w->N) + w->dc * Q[j];
    }
}

/* The wheels at t_{n+1}: elements, shape functions, cached columns, the
 * contact equations' A and B (the predictor du already solved). */
static int wheels_setup(wr_stretch *s, const double *r, double *A,
                        double B[][WR_STRETCH_MAX_WHEELS], double *zhat)
{
    double dt = s->cfg.dt, t1 = (double)(s->steps + 1) * dt;
    int i, j;
    for (i = 0; i < s->nw; i++) {
        st_wheel *w = &s->w[i];
        double x = w->p.x0 + s->cfg.speed * t1;
        w->n0 = wr__stretch_spread(s, x, w->n0, w->N);
        if (columns(s, w, w->n0) || correction(s, w, x))
            return -1;
        zhat[i] = w->z + dt * w->v + 0.25 * dt * dt * w->a + dt * dt / (4.0 * w->p.mass) * w->p.load;
        A[i] = zhat[i] - at_w(s->u, w->n0, w->N) - at_w(s->du, w->n0, w->N) -
               (r ? r[i] : 0.0);
    }
    for (i = 0; i < s->nw; i++)
        for (j = 0; j < s->nw; j++)
            B[i][j] = compliance(s, i, j) +
                      (i == j ? dt * dt / (4.0 * s->w[i].p.mass) + s->w[i].dc : 0.0);
    return 0;
}

int wr_stretch_step(wr_stretch *s, const double *r, size_t nf, const double *xf,
                    const double *F, double *out)
{
    double A[WR_STRETCH_MAX_WHEELS], B[WR_STRETCH_MAX_WHEELS][WR_STRETCH_MAX_WHEELS];
    double Q[WR_STRETCH_MAX_WHEELS], delta[WR_STRETCH_MAX_WHEELS], zhat[WR_STRETCH_MAX_WHEELS];
    size_t n, d, i;
    int st, j, k, flags = WR_OK;
    double work = 0, *tmp;
    if (!s)
        return WR_EINVAL;
    if ((st = check_inputs(s, r, nf, xf, F, s->errmsg)))
        return st;
    n = (size_t)s->n;
    predictor_rhs(s, nf, xf, F);
    memcpy(s->du, s->rhs, n * sizeof *s->du);
    s->solves++;
    if (wr__klu_solve(s->klu, 1, s->du) || wheels_setup(s, r, A, B, zhat))
        return wr__msg(s->errmsg, WR_EINTERNAL, "KLU solve failed at step %zu", s->steps + 1);
    if (s->cfg.vehicle && wr__stretch_vehicle_predict(s, A, B, zhat))
        return wr__msg(s->errmsg, WR_EINTERNAL, "the vehicle's prediction failed at step %zu",
                       s->steps + 1);
    for (j = 0; j < s->nw; j++) {
        Q[j] = s->w[j].Q;
        delta[j] = s->w[j].delta;
    }
    if (s->n_gap ? wr__stretch_gap_contact(s, A, B, Q, delta)
                 : s->nw && contact(s, A, B, Q, delta))
        return wr__msg(s->errmsg, WR_EINTERNAL,
                       "the contact equations did not converge at step %zu", s->steps + 1);
    if (s->cfg.vehicle && wr__stretch_vehicle_correct(s, Q))
        return wr__msg(s->errmsg, WR_EINTERNAL, "the vehicle's state is not finite at step %zu",
                       s->steps + 1);
    for (j = 0; j < s->nw; j++)
        for (k = 0; k < 4; k++) {
            const double *c = s->w[j].cols + (size_t)k * n;
            double f = Q[j] * s->w[j].N[k];
            for (d = 0; d < n; d++)
                s->du[d] += f * c[d];
        }
    memset(s->p1, 0, n * sizeof *s->p1);
    for (i = 0; i < nf; i++) {
        double N[4];
        load(s->p1, wr__stretch_shape(s, xf[i], 0, N), N, F[i]);
    }
    for (j = 0; j < s->nw; j++)
        load_w(s->p1, s->w[j].n0, s->w[j].N, Q[j]);
    wr__stretch_gap_load(s, s->p1);
    for (d = 0; d < n; d++) {
        if (!wr__finite(s->du[d]))
            return wr__msg(s->errmsg, WR_EINTERNAL, "non-finite state at step %zu",
                           s->steps + 1);
        work += 0.5 * (s->p0[d] + s->p1[d]) * s->du[d];
    }
    commit(s, Q, delta, zhat);
    wr__stretch_gap_commit(s);
    if (s->cfg.vehicle)
        wr__stretch_vehicle_commit(s);
    tmp = s->p0;
    s->p0 = s->p1;
    s->p1 = tmp;
    s->work += work;
    s->steps++;
    for (j = 0; j < s->nw; j++) {
        if (Q[j] == 0 && s->w[j].p.load > 0)
            flags = WR_INFO_CONTACT_LOST;
        if (out) {
            out[3 * j] = Q[j];
            out[3 * j + 1] = s->w[j].w;
            out[3 * j + 2] = s->w[j].z;
        }
    }
    if (flags)
        s->lost++;
    wr__stretch_envelope_update(s);
    return flags;
}

int wr_stretch_run(wr_stretch *s, size_t n, const double *r, double *force, double *rail,
                   double *wheel)
{
    double out[3 * WR_STRETCH_MAX_WHEELS];
    size_t k;
    int flags = 0, st, j;
    if (!s)
        return WR_EINVAL;
    for (k = 0; k < n; k++) {
        st = wr_stretch_step(s, r ? r + k * (size_t)s->nw : NULL, 0, NULL, NULL, out);
        if (st < 0)
            return st;
        flags |= st;
        for (j = 0; j < s->nw; j++) {
            size_t o = k * (size_t)s->nw + (size_t)j;
            if (force)
                force[o] = out[3 * j];
            if (rail)
                rail[o] = out[3 * j + 1];
            if (wheel)
                wheel[o] = out[3 * j + 2];
        }
    }
    return flags;
}

int wr__stretch_start(wr_stretch *s, wr_error *err)
{
    int j, loaded = 0;
    wr_error e2;
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        w->n0 = wr__stretch_spread(s, w->p.x0, 0, w->N);
        if (s->cfg.start == WR_START_STATIC && w->p.load > 0) {
            load_w(s->p0, w->n0, w->N, w->p.load);
            loaded = 1;
        }
    }
    if (s->nw) {
        memset(&e2, 0, sizeof e2);
        s->kst = wr__klu_create(&s->K, "static stiffness matrix (wheels)", &e2);
        s->scr6 = malloc(6 * (size_t)s->n * sizeof *s->scr6);
        if (!s->kst)
            return wr__err(err, e2.status, "%s", e2.message);
        if (!s->scr6)
            return wr__err(err, WR_ENOMEM, "out of memory for the wheels' static solves");
    }
    if (loaded) {
        memcpy(s->u, s->p0, (size_t)s->n * sizeof *s->u);
        for (j = 0; j < s->n_fixed; j++)
            s->u[s->fixed[j]] = 0;
        if (wr__klu_solve(s->kst, 1, s->u))
            return wr__err(err, WR_EINTERNAL, "KLU solve failed (static start)");
    }
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        int on = s->cfg.start == WR_START_STATIC && w->p.load > 0;
        w->Q = on ? w->p.load : 0.0;
        w->delta = on ? pow(w->p.load / w->p.hertz, 2.0 / 3.0) : 0.0;
        if (correction(s, w, w->p.x0))
            return wr__err(err, WR_EINTERNAL, "KLU solve failed (static start)");
        w->w = at_w(s->u, w->n0, w->N) + w->dc * w->Q;
        w->z = w->w + w->delta;
        w->v = 0;
        w->a = on ? 0.0 : w->p.load / w->p.mass;
    }
    if (s->n_gap && (j = wr__stretch_gap_start(s, loaded, err)) != WR_OK)
        return j;
    wr__stretch_envelope_update(s);
    return WR_OK;
}

int wr_stretch_wheel_state(const wr_stretch *s, int i, double out[3])
{
    if (!s || !out || i < 0 || i >= s->nw)
        return WR_EINVAL;
    out[0] = s->w[i].Q;
    out[1] = s->w[i].w;
    out[2] = s->w[i].z;
    return WR_OK;
}

int wr_stretch_wheel_load(const wr_stretch *s, int i, double x[4], double weight[4])
{
    int k;
    if (!s || !x || !weight || i < 0 || i >= s->nw)
        return WR_EINVAL;
    for (k = 0; k < 4; k++) {
        x[k] = s->xn[s->w[i].n0 + (size_t)k];
        weight[k] = s->w[i].N[k];
    }
    return WR_OK;
}
