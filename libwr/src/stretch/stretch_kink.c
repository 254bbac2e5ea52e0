/* stretch_kink.c — the rail's kink over a support, which the wheel's
 * spread force misses.  At a support the rail's slope jumps by the
 * support's force F over kappa G S: near it the rail is its smooth part
 * plus F |x - x_s| / (2 kappa G S).  The spread (the cubic B-spline
 * weights N_k on the w of four nodes) reads that kink as
 * sum_k N_k |x_k - x_s|, so the wheel's rail lacks c(x) F,
 *     c(x) = (|x - x_s| - sum_k N_k |x_k - x_s|) / (2 kappa G S)
 * (c <= 0, nonzero while the four nodes straddle the support), with F
 * the support spring's own force: its dashpot and Maxwell branches, what
 * it does dynamically, which the static correction cannot restore.
 *
 * Symmetry: the wheel reads S^T u + c F with F = L[e^T u - chi], L the
 * spring's law, e its two dofs (+1 upper, -1 lower) and chi = c Q an
 * offset of its elongation: then the wheel's force loads the rail with
 * S Q plus the law's force on the offset, G = L[chi], as a pair on the
 * spring's dofs, and the step's contact compliance is
 * S'^T Keff^-1 S' - keff c^2 with S' = S + keff c e (keff the law's force
 * per elongation over one step).  G is kept for every spring a wheel has
 * straddled: after the wheel has gone chi is 0 and G relaxes through the
 * law's branches.  The static part of all this comes off the static
 * correction dc (wr__stretch_kink_static), so the statics stay exact.
 * One spring per support node: the first on the node's w. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_internal.h"

/* the shadow states of spring i: chi, its rate, the force (during a step
 * H = G_{n+1} - keff chi_{n+1}; after its commit G), the next step's H,
 * then the branches' (the layout of kx, which stretch_internal.h's
 * wr__stretch_kink_shadow reads too) */
#define CHI(s, i) ((s)->kx[(size_t)(i)])
#define CHID(s, i) ((s)->kx[(s)->n_spr + (size_t)(i)])
#define SHADOW(s, i) ((s)->kx[2 * (s)->n_spr + (size_t)(i)])
#define HNEXT(s, i) ((s)->kx[3 * (s)->n_spr + (size_t)(i)])
#define BFX(s, j) ((s)->kx[4 * (s)->n_spr + (size_t)(j)])

/* u[a] - u[b] of spring sp (b may be the ground). */
static double rel(const st_spring *sp, const double *u)
{
    return u[sp->a] - (sp->b == ST_GROUND ? 0.0 : u[sp->b]);
}

/* The spring's force change per elongation change over one step. */
static double keff_of(const wr_stretch *s, const st_spring *sp)
{
    double k = sp->k + 2.0 * sp->c / s->cfg.dt;
    int j;
    for (j = sp->b0; j < sp->b0 + sp->nb; j++)
        k += s->br_g[j];
    return k;
}

int wr__stretch_kink_setup(wr_stretch *s)
{
    size_t i, n = (size_t)s->n;
    int j;
    s->kink_on = s->nw > 0;
    if (!s->kink_on)
        return 0;
    s->node_spr = malloc(s->n_nodes * sizeof *s->node_spr);
    s->kx = calloc(4 * s->n_spr + s->n_br + 1, sizeof *s->kx);
    s->touched = calloc(s->n_spr + 1, 1);
    s->tl = malloc((s->n_spr + 1) * sizeof *s->tl);
    if (!s->node_spr || !s->kx || !s->touched || !s->tl)
        return -1;
    s->n_tl = 0;
    for (i = 0; i < s->n_nodes; i++)
        s->node_spr[i] = -1;
    for (i = s->n_spr; i-- > 0;) /* the first spring on a rail node's w */
        if (s->spr[i].a < 2 * (int)s->n_nodes && s->spr[i].a % 2 == 0)
            s->node_spr[s->spr[i].a / 2] = (int)i;
    for (j = 0; j < s->nw; j++) {
        st_wheel *w = &s->w[j];
        w->kcb = calloc(2 * n, sizeof *w->kcb);
        if (!w->kcb)
            return -1;
        w->kcbs = w->kcb + n;
        w->kspr = w->kcol_spr = -1;
    }
    return 0;
}

/* Columns of Keff^-1 and K^-1 at the lower dof of spring i (zero for the
 * ground), and the range of the first one's nonzeros. */
static int lower_columns(wr_stretch *s, st_wheel *w, int i)
{
    const st_spring *sp = &s->spr[i];
    size_t n = (size_t)s->n, d;
    memset(w->kcb, 0, 2 * n * sizeof *w->kcb);
    w->kcb_lo = w->kcb_hi = 0;
    w->kcol_spr = i;
    if (sp->b == ST_GROUND)
        return 0;
    w->kcb[sp->b] = w->kcbs[sp->b] = 1.0;
    s->solves += 2;
    if (wr__klu_solve(s->klu, 1, w->kcb) || wr__klu_solve(s->kst, 1, w->kcbs))
        return -1;
    for (d = 0; d < n && w->kcb[d] == 0; d++)
        ;
    w->kcb_lo = d;
    for (d = n; d > w->kcb_lo && w->kcb[d - 1] == 0; d--)
        ;
    w->kcb_hi = d;
    return 0;
}

int wr__stretch_kink_locate(wr_stretch *s, st_wheel *w, double x)
{
    size_t k, node = 0;
    int i = -1, kk = 0;
    double delta;
    const wr_rail *r;
    w->kspr = -1;
    w->kc = 0;
    if (!s->kink_on)
        return 0;
    for (k = 1; k <= 2 && i < 0; k++) /* a support strictly inside the four nodes */
        if (s->node_spr[w->n0 + k] >= 0) {
            node = w->n0 + k;
            i = s->node_spr[node];
            kk = (int)k;
        }
    if (i < 0)
        return 0;
    r = &s->rails[s->el_rail[node]];
    delta = fabs(x - s->xn[node]);
    for (k = 0; k < 4; k++)
        delta -= w->N[k] * fabs(s->xn[w->n0 + k] - s->xn[node]);
    w->kc = delta / (2.0 * r->kappa * r->G * r->area);
    if (w->kc == 0)
        return 0;
    w->kspr = i;
    w->kk = kk;
    return w->kcol_spr == i ? 0 : lower_columns(s, w, i);
}

/* e^T Keff^-1 S_j of spring sp (e: +1 at a, -1 at b) and wheel j. */
static double e_keff_s(const wr_stretch *s, const st_spring *sp, const st_wheel *wj)
{
    size_t n = (size_t)s->n;
    double c = 0;
    int k;
    for (k = 0; k < 4; k++)
        c += wj->N[k] * rel(sp, wj->cols + (size_t)k * n);
    return c;
}

/* Keff^-1 e of wheel w's kink spring at dof d. */
static double keff_e(const wr_stretch *s, const st_wheel *w, size_t d)
{
    return w->cols[(size_t)w->kk * (size_t)s->n + d] - w->kcb[d];
}

double wr__stretch_kink_cross(const wr_stretch *s, int i, int j)
{
    const st_wheel *wi = &s->w[i], *wj = &s->w[j];
    double c = 0, ki = 0, kj = 0;
    if (!s->kink_on)
        return 0.0;
    if (wi->kspr >= 0) {
        ki = keff_of(s, &s->spr[wi->kspr]) * wi->kc;
        c += ki * e_keff_s(s, &s->spr[wi->kspr], wj);
    }
    if (wj->kspr >= 0) {
        const st_spring *sp = &s->spr[wj->kspr];
        size_t k;
        kj = keff_of(s, sp) * wj->kc;
        for (k = 0; k < 4; k++)
            c += kj * wi->N[k] * keff_e(s, wj, 2 * (wi->n0 + k));
        if (wi->kspr >= 0) {
            const st_spring *si = &s->spr[wi->kspr];
            c += ki * kj * (keff_e(s, wj, (size_t)si->a) -
                            (si->b == ST_GROUND ? 0.0 : keff_e(s, wj, (size_t)si->b)));
        }
    }
    if (wi->kspr >= 0 && wi->kspr == wj->kspr) /* the read-back's own -keff c_i c_j */
        c -= keff_of(s, &s->spr[wi->kspr]) * wi->kc * wj->kc;
    return c;
}

double wr__stretch_kink_known(const wr_stretch *s, const st_wheel *w)
{
    const st_spring *sp;
    double f;
    int j;
    if (!s->kink_on || w->kspr < 0)
        return 0.0;
    sp = &s->spr[w->kspr];
    /* the spring's force at t_{n+1} less the wheels' part: its history,
     * keff e^T du (the predictor), less the shadow's known part */
    f = sp->k * rel(sp, s->u) - sp->c * rel(sp, s->v) + keff_of(s, sp) * rel(sp, s->du);
    for (j = sp->b0; j < sp->b0 + sp->nb; j++)
        f += s->br_e[j] * s->bf[j];
    if (s->touched[w->kspr])
        f -= SHADOW(s, w->kspr);
    return w->kc * f;
}

double wr__stretch_kink_on(const wr_stretch *s, const st_wheel *w, const double *col)
{
    if (!s->kink_on || w->kspr < 0)
        return 0.0;
    return keff_of(s, &s->spr[w->kspr]) * w->kc * rel(&s->spr[w->kspr], col);
}

double wr__stretch_kink_static_on(const wr_stretch *s, const st_wheel *w, const double *col)
{
    if (!s->kink_on || w->kspr < 0)
        return 0.0;
    return s->spr[w->kspr].k * w->kc * rel(&s->spr[w->kspr], col);
}

double wr__stretch_kink_static(const wr_stretch *s, const st_wheel *w)
{
    const st_spring *sp;
    double S[6], eS = 0, ee, k, c = w->kc;
    size_t d[6];
    int j, ia;
    if (!s->kink_on || w->kspr < 0)
        return 0.0;
    sp = &s->spr[w->kspr];
    k = sp->k;
    /* the static block's dofs (stretch_step.c): w(n0), w(n0+1), theta(n0+1),
     * w(n0+2), theta(n0+2), w(n0+3); the spring's rail dof is 1 or 3 */
    S[0] = w->N[0], S[1] = w->N[1], S[2] = 0, S[3] = w->N[2], S[4] = 0, S[5] = w->N[3];
    d[0] = 2 * w->n0, d[1] = 2 * (w->n0 + 1), d[2] = d[1] + 1;
    d[3] = 2 * (w->n0 + 2), d[4] = d[3] + 1, d[5] = 2 * (w->n0 + 3);
    ia = w->kk == 1 ? 1 : 3;
    for (j = 0; j < 6; j++)
        eS += S[j] * (w->C6[6 * ia + j] - w->kcbs[d[j]]);
    ee = w->C6[6 * ia + ia] - (sp->b == ST_GROUND ? 0.0 : 2 * w->kcbs[sp->a] - w->kcbs[sp->b]);
    /* S'^T K^-1 S' - k c^2 - S^T K^-1 S with S' = S + k c e, taken off dc */
    return -(2 * k * c * eS + k * k * c * c * ee - k * c * c);
}

void wr__stretch_kink_predict(wr_stretch *s, double *rhs)
{
    size_t t;
    if (!s->kink_on)
        return;
    for (t = 0; t < s->n_tl; t++) { /* H, from the last commit */
        const st_spring *sp = &s->spr[s->tl[t]];
        double h = HNEXT(s, s->tl[t]);
        SHADOW(s, s->tl[t]) = h;
        rhs[sp->a] += h;
        if (sp->b != ST_GROUND)
            rhs[sp->b] -= h;
    }
}

void wr__stretch_kink_add(wr_stretch *s, const st_wheel *w, double Q)
{
    size_t n = (size_t)s->n, d, b;
    const unsigned char *nz;
    const double *ca;
    double f;
    if (!s->kink_on || w->kspr < 0)
        return;
    ca = w->cols + (size_t)w->kk * n;
    f = Q * keff_of(s, &s->spr[w->kspr]) * w->kc;
    nz = s->col_nz + (size_t)(w - s->w) * s->n_col_blocks;
    for (b = 0; b < s->n_col_blocks; b++) /* the blocks where the column is not zero */
        if (nz[b]) {
            size_t d1 = (b + 1) * ST_COL_BLOCK < n ? (b + 1) * ST_COL_BLOCK : n;
            for (d = b * ST_COL_BLOCK; d < d1; d++)
                s->du[d] += f * ca[d];
        }
    for (d = w->kcb_lo; d < w->kcb_hi; d++)
        s->du[d] -= f * w->kcb[d];
}

/* One spring's shadow over the step to chi1: branches, rate, force; and
 * the next step's H = G_{n+2} - keff chi_{n+2} of its state now. */
static double shadow_commit(wr_stretch *s, size_t i, double chi1)
{
    const st_spring *sp = &s->spr[i];
    double dchi = chi1 - CHI(s, i), keff = keff_of(s, sp), h;
    int b;
    CHID(s, i) = 2.0 * dchi / s->cfg.dt - CHID(s, i);
    CHI(s, i) = chi1;
    h = (sp->k - keff) * chi1 - sp->c * CHID(s, i);
    for (b = sp->b0; b < sp->b0 + sp->nb; b++) {
        double f = s->br_e[b] * BFX(s, b) + s->br_g[b] * dchi;
        BFX(s, b) = f;
        h += s->br_e[b] * f;
    }
    HNEXT(s, i) = h;
    return SHADOW(s, i) += keff * chi1;
}

void wr__stretch_kink_load_commit(wr_stretch *s, double *p, const double *Q)
{
    size_t t;
    int j;
    if (!s->kink_on)
        return;
    for (j = 0; j < s->nw; j++)
        if (s->w[j].kspr >= 0 && !s->touched[s->w[j].kspr]) {
            s->touched[s->w[j].kspr] = 1;
            s->tl[s->n_tl++] = s->w[j].kspr;
            SHADOW(s, s->w[j].kspr) = 0; /* no history: H = 0 */
        }
    for (t = 0; t < s->n_tl; t++) {
        size_t i = (size_t)s->tl[t];
        double chi1 = 0, G;
        for (j = 0; j < s->nw; j++)
            if (s->w[j].kspr == (int)i)
                chi1 += s->w[j].kc * Q[j];
        G = shadow_commit(s, i, chi1);
        p[s->spr[i].a] += G;
        if (s->spr[i].b != ST_GROUND)
            p[s->spr[i].b] -= G;
    }
}

double wr__stretch_kink_read(const wr_stretch *s, const st_wheel *w)
{
    if (!s->kink_on || w->kspr < 0)
        return 0.0;
    return w->kc * wr__stretch_spring_force(s, (size_t)w->kspr);
}



void wr__stretch_kink_start(wr_stretch *s, const st_wheel *w, double Q, double *p)
{
    const st_spring *sp;
    double G;
    if (!s->kink_on || w->kspr < 0 || Q == 0)
        return;
    sp = &s->spr[w->kspr];
    /* a static start: the shadow relaxed at chi = c Q, its force k chi */
    if (!s->touched[w->kspr])
        s->tl[s->n_tl++] = w->kspr;
    s->touched[w->kspr] = 1;
    CHI(s, w->kspr) += w->kc * Q;
    G = sp->k * w->kc * Q;
    SHADOW(s, w->kspr) += G;
    HNEXT(s, w->kspr) += (sp->k - keff_of(s, sp)) * w->kc * Q; /* the branches relaxed */
    p[sp->a] += G;
    if (sp->b != ST_GROUND)
        p[sp->b] -= G;
}
