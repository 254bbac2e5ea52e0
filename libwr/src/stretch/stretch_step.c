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
    return f - wr__stretch_kink_shadow(s, i); /* its law on the elongation less the offset */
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

/* Which blocks of wheel w's four columns hold a nonzero. */
static void column_blocks(wr_stretch *s, const st_wheel *w)
{
    size_t n = (size_t)s->n, b, d, nb = s->n_col_blocks;
    unsigned char *nz = s->col_nz + (size_t)(w - s->w) * nb;
    int k;
    for (b = 0; b < nb; b++) {
        size_t d1 = (b + 1) * ST_COL_BLOCK < n ? (b + 1) * ST_COL_BLOCK : n;
        nz[b] = 0;
        for (k = 0; k < 4 && !nz[b]; k++)
            for (d = b * ST_COL_BLOCK; d < d1 && !nz[b]; d++)
                nz[b] = w->cols[(size_t)k * n + d] != 0;
    }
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
    column_blocks(s, w);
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
    w->have6p = s->ql_on && !wr__stretch_patch_block(s, e, w->C6p);
    return 0;
}

/* The quasi-static correction of a wheel at x: the exact static compliance
 * of the point force (nodal interpolation plus the element's own) minus
 * that of the spread force the dynamics carry (with the support's kink,
 * stretch_kink.c).  Split, when the stretch has supports, into the part
 * the bare rail around the wheel holds (dc, at once: the shear kink under
 * the force and the element's own deflection, quasi-static up to the
 * element's modes) and the rest (dr: the spread's sampling of the
 * curvature of the supported rail's static deflection, which acts through
 * the low-passed force ql; stretch_nearfield.c). */
static int correction(wr_stretch *s, st_wheel *w, double x)
{
    double M[4], P[6], Sp[6], cp = 0, cs = 0, cf = 0;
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
            cf += (P[i] * P[j] - Sp[i] * Sp[j]) * w->C6p[6 * i + j];
        }
    w->dc = cp - cs + wr__stretch_local_compliance(s, e, x) + wr__stretch_kink_static(s, w);
    w->dr = 0;
    if (w->have6p) {
        /* the bare rail's part acts at once, the rest through ql */
        w->dr = w->dc - cf - wr__stretch_local_compliance(s, e, x);
        w->dc -= w->dr;
    }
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
    size_t i;
    double *rhs = s->rhs;
    int j;
    /* M y and the rail branches' history sum_g Kg[g] rsum_g together (y
     * and the history from the last commit) */
    wr__rows_mul(&s->MK, s->rsum, s->p0, rhs);
    for (i = 0; i < nf; i++) {
        double N[4];
        size_t e = wr__stretch_shape(s, xf[i], 0, N);
        load(rhs, e, N, F[i]);
    }
    for (i = 0; i < s->n_spr; i++) {
        const st_spring *sp = &s->spr[i];
        rhs[sp->a] += s->sf[i];
        if (sp->b != ST_GROUND)
            rhs[sp->b] -= s->sf[i];
    }
    for (i = 0; i < s->n_damp; i++)
        rhs[s->damp_dof[i]] += 2.0 * s->damp_c[i] * s->v[s->damp_dof[i]];
    wr__stretch_kink_predict(s, rhs);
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

/* The rail branches are the step's one loop bound by arithmetic (ten
 * branches a dof): on x86-64 also an AVX2 build of it, chosen at run time.
 * Without FMA the two builds make the same operations in the same order
 * (the loops run over independent dofs): bit for bit the same states. */
#if defined(__GNUC__) && defined(__x86_64__) && !defined(WR_NO_SIMD)
#define RAIL_AVX2 1
#define RAIL_INLINE __attribute__((always_inline)) static inline
#else
#define RAIL_INLINE static
#endif

/* One block of ST_RB_BLOCK rail dofs (du zero-padded past the group's
 * end): every branch's state q_j = e_j q_j + (tau_j/dt)(1 - e_j) du, and
 * their history sum in the branches' order.  The fixed block keeps the
 * sums in registers; the innermost loop runs over independent dofs (it
 * vectorises) and the states are read in one stream. */
RAIL_INLINE void rail_block(const st_branch *restrict b, int nb, const double *restrict du,
                            double *restrict q, double *restrict sum)
{
    double acc[ST_RB_BLOCK] = {0}, dd[ST_RB_BLOCK];
    int j, k;
    for (k = 0; k < ST_RB_BLOCK; k++)
        dd[k] = du[k];
    for (j = 0; j < nb; j++, q += ST_RB_BLOCK) {
        const double e = b[j].e, gam = b[j].gam, hist = b[j].hist;
        for (k = 0; k < ST_RB_BLOCK; k++) {
            double qd = e * q[k] + gam * dd[k];
            q[k] = qd;
            acc[k] += hist * qd;
        }
    }
    for (k = 0; k < ST_RB_BLOCK; k++)
        sum[k] = acc[k];
}

/* A group's len rail dofs from du: states q, history sums into acc. */
RAIL_INLINE void rail_group_body(const st_branch *b, int nb, const double *du, double *q,
                                 double *acc, int len)
{
    int d0, k;
    for (d0 = 0; d0 + ST_RB_BLOCK <= len; d0 += ST_RB_BLOCK, q += nb * ST_RB_BLOCK)
        rail_block(b, nb, du + d0, q, acc + d0);
    if (d0 < len) { /* the padded last block */
        double dd[ST_RB_BLOCK] = {0}, sum[ST_RB_BLOCK];
        for (k = 0; k < len - d0; k++)
            dd[k] = du[d0 + k];
        rail_block(b, nb, dd, q, sum);
        for (k = 0; k < len - d0; k++)
            acc[d0 + k] = sum[k];
    }
}

#ifdef RAIL_AVX2
__attribute__((target("avx2"))) static void rail_group_avx2(const st_branch *b, int nb,
                                                            const double *du, double *q,
                                                            double *acc, int len)
{
    rail_group_body(b, nb, du, q, acc, len);
}
#endif

/* The rail's Maxwell branches on each group's own rail dofs, and their
 * history sum per group (the next predictor's). */
static void rail_branches(wr_stretch *s)
{
    size_t n = (size_t)s->n;
    int g;
#ifdef RAIL_AVX2
    int avx2 = __builtin_cpu_supports("avx2");
#endif
    for (g = 0; g < ST_MAX_RAILS; g++) {
        const st_branch *b = s->rb + s->rb_first[g];
        const int nb = s->rb_n[g], lo = s->rg_lo[g], len = s->rg_hi[g] - s->rg_lo[g];
        double *q = s->rf + s->rf_off[g], *acc = s->rsum + (size_t)g * n + lo;
        if (!s->rail_has_branches[g])
            continue;
#ifdef RAIL_AVX2
        if (avx2) {
            rail_group_avx2(b, nb, s->du + lo, q, acc, len);
            continue;
        }
#endif
        rail_group_body(b, nb, s->du + lo, q, acc, len);
    }
}

/* du += Q sum_k N_k col_k over wheel j's four columns in one pass (the
 * additions in the order k = 0 .. 3, as four passes would make them),
 * only on the blocks where a column is not zero (adding zeros leaves du
 * as it is). */
static void add_columns(wr_stretch *s, int j, double Q)
{
    const size_t n = (size_t)s->n, nb = s->n_col_blocks;
    const unsigned char *nz = s->col_nz + (size_t)j * nb;
    const double *restrict c0 = s->w[j].cols, *N = s->w[j].N;
    const double *restrict c1 = c0 + n, *restrict c2 = c0 + 2 * n, *restrict c3 = c0 + 3 * n;
    const double f0 = Q * N[0], f1 = Q * N[1], f2 = Q * N[2], f3 = Q * N[3];
    double *restrict du = s->du;
    size_t b, d;
    for (b = 0; b < nb; b++) {
        size_t d1 = (b + 1) * ST_COL_BLOCK < n ? (b + 1) * ST_COL_BLOCK : n;
        if (nz[b])
            for (d = b * ST_COL_BLOCK; d < d1; d++)
                du[d] = (((du[d] + f0 * c0[d]) + f1 * c1[d]) + f2 * c2[d]) + f3 * c3[d];
    }
}

/* 1 if every x[d] is finite: x 0 is 0 for a finite x, else NaN, summed in
 * four lanes (a loop the compiler vectorises, which it does not with a
 * flag). */
static int all_finite(const double *restrict x, size_t n)
{
    double m[4] = {0, 0, 0, 0};
    size_t d;
    int l;
    for (d = 0; d + 4 <= n; d += 4)
        for (l = 0; l < 4; l++)
            m[l] += x[d + l] * 0.0;
    for (; d < n; d++)
        m[0] += x[d] * 0.0;
    return m[0] == 0 && m[1] == 0 && m[2] == 0 && m[3] == 0;
}

/* Velocities, accelerations, displacements, and the vector
 * y = 4/dt v + 2 a the next predictor multiplies by M, in one pass. */
static void newmark(wr_stretch *s)
{
    const size_t n = (size_t)s->n;
    const double dt = s->cfg.dt, c_a = 4.0 / (dt * dt), c_av = 4.0 / dt, c_v = 2.0 / dt;
    const double *restrict du = s->du;
    double *restrict u = s->u, *restrict v = s->v, *restrict a = s->a;
    double *restrict y = s->rsum + ST_MAX_RAILS * n;
    size_t d;
    for (d = 0; d < n; d++) {
        double a1 = c_a * du[d] - c_av * v[d] - a[d], v1 = c_v * du[d] - v[d];
        v[d] = v1;
        a[d] = a1;
        u[d] += du[d];
        y[d] = c_av * v1 + 2.0 * a1;
    }
}

/* A spring's force in the next predictor: its dashpot's 2 c dv and its
 * branches' (1 - e) f. */
static double spring_history(const wr_stretch *s, const st_spring *sp)
{
    double f = 2.0 * sp->c * (s->v[sp->a] - (sp->b == ST_GROUND ? 0.0 : s->v[sp->b]));
    int j;
    for (j = sp->b0; j < sp->b0 + sp->nb; j++)
        f += (1.0 - s->br_e[j]) * s->bf[j];
    return f;
}

/* The springs' Maxwell branches over the step (du), then each spring's
 * force in the next predictor (after the velocities' update). */
static void springs(wr_stretch *s)
{
    const double *restrict be = s->br_e, *restrict bg = s->br_g, *restrict du = s->du;
    double *restrict bf = s->bf;
    size_t i;
    int j;
    for (i = 0; i < s->n_spr; i++) {
        const st_spring *sp = &s->spr[i];
        double rel = du[sp->a] - (sp->b == ST_GROUND ? 0.0 : du[sp->b]);
        for (j = sp->b0; j < sp->b0 + sp->nb; j++)
            bf[j] = be[j] * bf[j] + bg[j] * rel;
        s->sf[i] = spring_history(s, sp);
    }
}

/* Whether a block of WORK_BLOCK dofs carries a load: a sum of magnitudes
 * in four lanes (it vectorises), positive if any is not zero. */
#define WORK_BLOCK 16
static int loaded_block(const double *restrict p0, const double *restrict p1)
{
    double m[4] = {0, 0, 0, 0};
    int d, l;
    for (d = 0; d < WORK_BLOCK; d += 4)
        for (l = 0; l < 4; l++)
            m[l] += fabs(p0[d + l]) + fabs(p1[d + l]);
    return (m[0] + m[1]) + (m[2] + m[3]) > 0;
}

/* The loads' work over the step, sum_d (p0 + p1)_d du_d / 2 in the order
 * of the dofs.  The loads are zero on all but a few dofs: a block of
 * them adds zeros (which leave the sum as it is), so only blocks with a
 * load are summed. */
static double load_work(const double *restrict p0, const double *restrict p1,
                        const double *restrict du, size_t n)
{
    double work = 0;
    size_t d0, d;
    for (d0 = 0; d0 < n; d0 += WORK_BLOCK) {
        size_t d1 = d0 + WORK_BLOCK < n ? d0 + WORK_BLOCK : n;
        if (d1 - d0 < WORK_BLOCK || loaded_block(p0 + d0, p1 + d0))
            for (d = d0; d < d1; d++)
                work += 0.5 * (p0[d] + p1[d]) * du[d];
    }
    return work;
}

/* Branches, velocities, accelerations, displacements, loads, wheels. */
static void commit(wr_stretch *s, const double *Q, const double *delta, const double *zhat)
{
    double dt = s->cfg.dt;
    int j;
    newmark(s);
    springs(s);
    if (s->n_rb)
        rail_branches(s);
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        double a1 = (w->p.load - Q[j]) / w->p.mass;
        w->z = zhat[j] - dt * dt / (4.0 * w->p.mass) * Q[j];
        w->v += 0.5 * dt * (w->a + a1);
        w->a = a1;
        w->ql = s->ql_a * w->ql + s->ql_b * (w->Q + Q[j]);
        w->Q = Q[j];
        w->delta = delta[j];
        w->w = at_w(s->u, w->n0, w->N) + w->dc * Q[j] + w->dr * w->ql +
               wr__stretch_kink_read(s, w);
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
        if (columns(s, w, w->n0) || wr__stretch_kink_locate(s, w, x) || correction(s, w, x))
            return -1;
        zhat[i] = w->z + dt * w->v + 0.25 * dt * dt * w->a + dt * dt / (4.0 * w->p.mass) * w->p.load;
        A[i] = zhat[i] - at_w(s->u, w->n0, w->N) - at_w(s->du, w->n0, w->N) -
               (r ? r[i] : 0.0) - w->dr * (s->ql_a * w->ql + s->ql_b * w->Q) -
               wr__stretch_kink_known(s, w);
    }
    for (i = 0; i < s->nw; i++)
        for (j = 0; j < s->nw; j++)
            B[i][j] = compliance(s, i, j) + wr__stretch_kink_cross(s, i, j) +
                      (i == j ? dt * dt / (4.0 * s->w[i].p.mass) + s->w[i].dc +
                                    s->ql_b * s->w[i].dr : 0.0);
    return 0;
}

int wr_stretch_step(wr_stretch *s, const double *r, size_t nf, const double *xf,
                    const double *F, double *out)
{
    double A[WR_STRETCH_MAX_WHEELS], B[WR_STRETCH_MAX_WHEELS][WR_STRETCH_MAX_WHEELS];
    double Q[WR_STRETCH_MAX_WHEELS], delta[WR_STRETCH_MAX_WHEELS], zhat[WR_STRETCH_MAX_WHEELS];
    size_t n, i;
    int st, j, flags = WR_OK;
    double work = 0, *tmp;
    if (!s)
        return WR_EINVAL;
    if ((st = check_inputs(s, r, nf, xf, F, s->errmsg)))
        return st;
    n = (size_t)s->n;
    predictor_rhs(s, nf, xf, F);
    s->solves++;
    if (wr__klu_solve_to(s->klu, s->rhs, s->du) || wheels_setup(s, r, A, B, zhat))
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
    for (j = 0; j < s->nw; j++) {
        add_columns(s, j, Q[j]);
        wr__stretch_kink_add(s, &s->w[j], Q[j]);
    }
    memset(s->p1, 0, n * sizeof *s->p1);
    for (i = 0; i < nf; i++) {
        double N[4];
        load(s->p1, wr__stretch_shape(s, xf[i], 0, N), N, F[i]);
    }
    for (j = 0; j < s->nw; j++)
        load_w(s->p1, s->w[j].n0, s->w[j].N, Q[j]);
    wr__stretch_gap_load(s, s->p1);
    wr__stretch_kink_load_commit(s, s->p1, Q);
    if (!all_finite(s->du, n))
        return wr__msg(s->errmsg, WR_EINTERNAL, "non-finite state at step %zu", s->steps + 1);
    work = load_work(s->p0, s->p1, s->du, n);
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

/* The step's own arrays: the springs' branch parameters side by side,
 * their predictor forces, the wheels' column zero maps. */
static int step_arrays(wr_stretch *s)
{
    size_t i, n = (size_t)s->n;
    s->br_e = malloc((s->n_br + 1) * sizeof *s->br_e);
    s->br_g = malloc((s->n_br + 1) * sizeof *s->br_g);
    s->sf = malloc((s->n_spr + 1) * sizeof *s->sf);
    s->n_col_blocks = (n + ST_COL_BLOCK - 1) / ST_COL_BLOCK;
    s->col_nz = calloc((size_t)(s->nw ? s->nw : 1) * s->n_col_blocks, 1);
    if (!s->br_e || !s->br_g || !s->sf || !s->col_nz)
        return -1;
    for (i = 0; i < s->n_br; i++) {
        s->br_e[i] = s->br[i].e;
        s->br_g[i] = s->br[i].g;
    }
    return 0;
}

/* What commit keeps for the next predictor, from the start state: the
 * springs' forces, y. */
static void predictor_inputs(wr_stretch *s)
{
    size_t i, n = (size_t)s->n;
    for (i = 0; i < s->n_spr; i++)
        s->sf[i] = spring_history(s, &s->spr[i]);
    for (i = 0; i < n; i++)
        s->rsum[ST_MAX_RAILS * n + i] = 4.0 / s->cfg.dt * s->v[i] + 2.0 * s->a[i];
}

int wr__stretch_start(wr_stretch *s, wr_error *err)
{
    int j, loaded = 0;
    wr_error e2;
    if (step_arrays(s))
        return wr__err(err, WR_ENOMEM, "out of memory for the step's %zu branch forces",
                       s->n_br);
    wr__stretch_nearfield_setup(s);
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        w->n0 = wr__stretch_spread(s, w->p.x0, 0, w->N);
        if (s->cfg.start == WR_START_STATIC && w->p.load > 0) {
            load_w(s->p0, w->n0, w->N, w->p.load);
            loaded = 1;
        }
    }
    if (wr__stretch_kink_setup(s))
        return wr__err(err, WR_ENOMEM, "out of memory for the wheels' support columns");
    if (s->nw) {
        memset(&e2, 0, sizeof e2);
        s->kst = wr__klu_create(&s->K, "static stiffness matrix (wheels)", &e2);
        s->scr6 = malloc(6 * (size_t)s->n * sizeof *s->scr6);
        if (!s->kst)
            return wr__err(err, e2.status, "%s", e2.message);
        if (!s->scr6)
            return wr__err(err, WR_ENOMEM, "out of memory for the wheels' static solves");
    }
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        if (wr__stretch_kink_locate(s, w, w->p.x0))
            return wr__err(err, WR_EINTERNAL, "KLU solve failed (a wheel's support columns)");
        if (s->cfg.start == WR_START_STATIC && w->p.load > 0)
            wr__stretch_kink_start(s, w, w->p.load, s->p0);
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
        w->ql = w->Q;
        w->w = at_w(s->u, w->n0, w->N) + (w->dc + w->dr) * w->Q + wr__stretch_kink_read(s, w);
        w->z = w->w + w->delta;
        w->v = 0;
        w->a = on ? 0.0 : w->p.load / w->p.mass;
    }
    if (s->n_gap && (j = wr__stretch_gap_start(s, loaded, err)) != WR_OK)
        return j;
    predictor_inputs(s);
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
