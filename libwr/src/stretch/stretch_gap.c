/* stretch_gap.c — the real hanging sleeper: a ballast that carries no
 * tension and meets its sleeper only once the sleeper has moved down by a
 * gap.  The ballast (its static spring k and its Maxwell branches; a
 * dashpot is refused) acts on a massless surface s (m, down positive).
 * While the sleeper u presses on it, s = u - gap; otherwise the surface
 * relaxes freely under zero force.  Over a step the branches are updated
 * exactly for s linear in time (stretch_model.c), so the ballast force is
 *   F_lin(s_{n+1}) = F0 + b (s_{n+1} - s_n),  F0 = k s_n + sum_j e_j f_j,
 *   b = k + sum_j g_j,
 * and the contact gives the continuous, monotone, piecewise-linear law
 *   F = max(0, F0 + b (u_{n+1} - gap - s_n)).
 * That is exact for the discretisation: the spring is taken out of K_eff,
 * its force enters like a wheel's through a column of K_eff^-1 at the
 * sleeper (one solve per ballast, in create), and each step solves the
 * wheels' Hertz equations and these laws together.  With gap 0 and the
 * ballast always in compression the equations are those of the bilateral
 * sleeper.  The static start solves the same law at rest. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_internal.h"
#include "stepper/train_internal.h"
#include "vehicle/vehicle.h"

#define AT_TOL 1e-6       /* m: a gap names the sleeper within this */
#define SWEEPS_MAX 1000   /* Gauss-Seidel sweeps of wheels and ballasts */
#define SWEEP_TOL 1e-13   /* relative change of the forces that ends them */
#define STATIC_ITER 100   /* active-set iterations of the static start */

struct st_gap {
    int spring, dof, b0, nb; /* its spring, the sleeper, its branches in s->bf */
    double gap, k, b;
    double surf, F, F0; /* surface, force now; F_lin(s_n) of the step */
    double Fn;          /* the force at the step's start */
    double uh;          /* sleeper displacement with no ballast force change */
    double E[WR_STRETCH_MAX_WHEELS]; /* compliance wheel contact - sleeper */
};

static int find_sleeper(const wr_stretch *s, double x, size_t *sup)
{
    size_t i;
    for (i = 0; i < s->n_att; i++) {
        const st_att *a = &s->att[i];
        if (a->layout >= 0 && fabs(a->a.x - x) <= AT_TOL && a->a.kind == WR_ATTACH_SLEEPER) {
            *sup = (size_t)a->layout;
            return 1;
        }
    }
    return 0;
}

/* One layout gap onto its sleeper's ballast spring: checks, K_eff. */
static int take_ballast(wr_stretch *s, size_t g, const wr_ballast_gap *in, wr_error *err)
{
    struct st_gap *q = &s->gap[g];
    st_spring *sp;
    size_t sup;
    int j, p;
    if (!wr__finite(in->x) || !wr__finite(in->gap) || in->gap < 0)
        return wr__err(err, WR_EINVAL, "layout.gaps[%zu]: x = %g m, gap = %g m: need a finite x "
                       "and a finite gap >= 0", g, in->x, in->gap);
    if (!find_sleeper(s, in->x, &sup))
        return wr__err(err, WR_EINVAL, "layout.gaps[%zu]: no sleeper of the layout at x = %g m "
                       "(within %g m): only a sleeper has a ballast", g, in->x, AT_TOL);
    sp = &s->spr[s->sup[sup].spring[1]];
    if (sp->gap)
        return wr__err(err, WR_EINVAL, "layout.gaps[%zu]: the sleeper at x = %g m has a gap "
                       "already", g, in->x);
    if (sp->c > 0)
        return wr__err(err, WR_EINVAL,
                       "layout.gaps[%zu]: the sleeper at x = %g m has a viscous ballast "
                       "(c_ballast = %g N s/m): a unilateral ballast takes a spring or a prony "
                       "law (wr_law_constant_loss gives the causal twin as prony branches)", g,
                       in->x, sp->c);
    q->spring = s->sup[sup].spring[1];
    q->dof = sp->a;
    q->gap = in->gap;
    q->k = sp->k;
    q->b = sp->k;
    q->b0 = sp->b0;
    q->nb = sp->nb;
    for (j = 0; j < sp->nb; j++)
        q->b += s->br[sp->b0 + j].g;
    /* out of K_eff: the ballast stamped k + sum g on the sleeper's diagonal */
    for (p = s->Keff.p[q->dof]; p < s->Keff.p[q->dof + 1]; p++)
        if (s->Keff.i[p] == q->dof)
            s->Keff.x[p] -= q->b;
    sp->gap = (int)g + 1;
    return WR_OK;
}

int wr__stretch_gap_prepare(wr_stretch *s, const wr_finite_config *lay, wr_error *err)
{
    size_t g;
    int st;
    if (!lay->n_gaps)
        return WR_OK;
    if (!lay->gaps || lay->n_gaps > WR_STRETCH_MAX_GAPS)
        return wr__err(err, WR_EINVAL, "layout.n_gaps = %zu: must be <= %d with gaps given",
                       lay->n_gaps, WR_STRETCH_MAX_GAPS);
    s->gap = calloc(lay->n_gaps, sizeof *s->gap);
    if (!s->gap)
        return wr__err(err, WR_ENOMEM, "out of memory for the ballast gaps");
    s->n_gap = (int)lay->n_gaps;
    for (g = 0; g < lay->n_gaps; g++)
        if ((st = take_ballast(s, g, &lay->gaps[g], err)))
            return st;
    /* the generic spring loops leave these springs to this file: their
     * branch forces stay in s->bf, updated here */
    for (g = 0; g < lay->n_gaps; g++) {
        st_spring *sp = &s->spr[s->gap[g].spring];
        sp->k = 0;
        sp->nb = 0;
    }
    return WR_OK;
}

/* The static law at rest: with the bilateral solution u of K u = P, the
 * missing force r_k = k u_k - F_k = min(k u_k, k gap_k) gives
 * u = u_bilateral + sum_m S_m r_m (S = K^-1 at the sleepers); the open /
 * closed sets are found by active-set iteration on the small system. */
static int statics(wr_stretch *s, wr_error *err)
{
    size_t n = (size_t)s->n;
    int ng = s->n_gap, k, m, it, *open = s->gap_piv + ng, *piv = s->gap_piv, st = WR_OK;
    double *S = s->gap_static, *A = s->gap_work, *u = A + ng * ng, *uh = u + ng;
    for (k = 0; k < ng; k++) {
        uh[k] = s->u[s->gap[k].dof];
        open[k] = uh[k] < s->gap[k].gap;
    }
    for (it = 0; it < STATIC_ITER; it++) {
        int changed = 0;
        for (k = 0; k < ng; k++) {
            u[k] = uh[k];
            for (m = 0; m < ng; m++) {
                double Dkm = S[(size_t)m * n + (size_t)s->gap[k].dof];
                A[k * ng + m] = (k == m) - (open[m] ? Dkm * s->gap[m].k : 0.0);
                if (!open[m])
                    u[k] += Dkm * s->gap[m].k * s->gap[m].gap;
            }
        }
        if (wr__lu_solve(ng, A, 1, u, piv))
            return wr__err(err, WR_ESINGULAR, "the static start with ballast gaps is singular "
                           "(sleepers that hang free carry the rail alone)");
        for (k = 0; k < ng; k++) {
            int o = u[k] < s->gap[k].gap;
            changed |= o != open[k];
            open[k] = o;
        }
        if (!changed)
            break;
    }
    if (it == STATIC_ITER)
        return wr__err(err, WR_EINTERNAL, "the static start with ballast gaps did not settle");
    for (m = 0; m < ng; m++) {
        struct st_gap *q = &s->gap[m];
        double r = open[m] ? q->k * u[m] : q->k * q->gap;
        size_t d;
        for (d = 0; d < n; d++)
            s->u[d] += S[(size_t)m * n + d] * r;
        q->F = q->k * u[m] - r;
        q->surf = open[m] ? 0.0 : u[m] - q->gap;
        s->p0[q->dof] -= q->F;
    }
    return st;
}

/* The change of a wheel's local static correction (stretch_step.c) from
 * the static matrix with every ballast closed, which kst factorises, to
 * that of the ballasts open now (F = 0): by Woodbury's identity the static
 * compliance gains S_o (K_o^-1 - D_oo)^-1 S_o^T, S_o the static columns
 * at the open sleepers, D_oo their values there, K_o their stiffnesses. */
static double correction_change(wr_stretch *s, const st_wheel *w, double x)
{
    size_t n = (size_t)s->n, e = w->n0 + 1, d[6];
    double M[4], P[6], Sp[6], *A = s->gap_work, *y = A + s->n_gap * s->n_gap;
    double *z = y + s->n_gap, dc = 0;
    int *o = s->gap_piv + s->n_gap, no = 0, g, h, j;
    for (g = 0; g < s->n_gap; g++)
        if (s->gap[g].F <= 0)
            o[no++] = g;
    if (!no)
        return 0.0;
    wr__stretch_shape(s, x, e, M);
    d[0] = 2 * (e - 1), d[1] = 2 * e, d[2] = 2 * e + 1;
    d[3] = 2 * (e + 1), d[4] = 2 * (e + 1) + 1, d[5] = 2 * (e + 2);
    P[0] = 0, P[1] = M[0], P[2] = M[1], P[3] = M[2], P[4] = M[3], P[5] = 0;
    Sp[0] = w->N[0], Sp[1] = w->N[1], Sp[2] = 0, Sp[3] = w->N[2], Sp[4] = 0, Sp[5] = w->N[3];
    for (g = 0; g < no; g++) {
        const double *col = s->gap_static + (size_t)o[g] * n;
        y[g] = z[g] = 0;
        for (j = 0; j < 6; j++) {
            y[g] += P[j] * col[d[j]];
            z[g] += Sp[j] * col[d[j]];
        }
        z[g] += wr__stretch_kink_static_on(s, w, col); /* the spread's with the kink's */
        for (h = 0; h < no; h++)
            A[g * no + h] = (g == h ? 1.0 / s->gap[o[g]].k : 0.0) -
                            s->gap_static[(size_t)o[h] * n + (size_t)s->gap[o[g]].dof];
    }
    for (g = 0; g < no; g++) { /* y, z -> y - z, y + z: one solve */
        double a = y[g], b = z[g];
        y[g] = a - b;
        z[g] = a + b;
    }
    if (wr__lu_solve(no, A, 1, y, s->gap_piv))
        return 0.0; /* K' singular: no static state to correct to */
    for (g = 0; g < no; g++)
        dc += y[g] * z[g]; /* (a - b)^T A^-1 (a + b) = a A^-1 a - b A^-1 b */
    return dc;
}

static int allocate(wr_stretch *s, wr_error *err)
{
    size_t n = (size_t)s->n, ng = (size_t)s->n_gap;
    s->gap_cols = calloc(ng * n, sizeof *s->gap_cols);
    s->gap_static = calloc(ng * n, sizeof *s->gap_static);
    s->gap_work = malloc((ng * ng + 3 * ng) * sizeof *s->gap_work);
    s->gap_piv = malloc(2 * ng * sizeof *s->gap_piv);
    if (!s->gap_cols || !s->gap_static || !s->gap_work || !s->gap_piv)
        return wr__err(err, WR_ENOMEM, "out of memory for the ballast gaps' columns");
    return WR_OK;
}

int wr__stretch_gap_start(wr_stretch *s, int loaded, wr_error *err)
{
    size_t n = (size_t)s->n;
    int g, st, j;
    if (!s->n_gap)
        return WR_OK;
    if ((st = allocate(s, err)))
        return st;
    for (g = 0; g < s->n_gap; g++) {
        s->gap_cols[(size_t)g * n + (size_t)s->gap[g].dof] = 1.0;
        s->gap_static[(size_t)g * n + (size_t)s->gap[g].dof] = 1.0;
    }
    s->solves += (size_t)s->n_gap * (s->kst ? 2 : 1);
    if (wr__klu_solve(s->klu, s->n_gap, s->gap_cols) ||
        (s->kst && wr__klu_solve(s->kst, s->n_gap, s->gap_static)))
        return wr__err(err, WR_EINTERNAL, "KLU solve failed (ballast gaps' columns)");
    if (loaded && (st = statics(s, err)))
        return st;
    for (j = 0; j < s->nw; j++) { /* the wheels' rail with the ballasts' static state */
        st_wheel *w = &s->w[j];
        if (s->ql_on)
            w->dr += correction_change(s, w, w->p.x0);
        else
            w->dc += correction_change(s, w, w->p.x0);
        w->w = (w->dc + w->dr) * w->Q + wr__stretch_kink_read(s, w);
        for (g = 0; g < 4; g++)
            w->w += w->N[g] * s->u[2 * (w->n0 + (size_t)g)];
        w->z = w->w + w->delta;
    }
    return WR_OK;
}

/* The step's constants: sleeper displacements with the ballast forces of
 * t_n kept (the predictor), F0, and the wheel - sleeper compliances. */
static void step_setup(wr_stretch *s, double *A, double B[][WR_STRETCH_MAX_WHEELS])
{
    size_t n = (size_t)s->n;
    int g, i, j;
    for (g = 0; g < s->n_gap; g++) {
        struct st_gap *q = &s->gap[g];
        const double *col = s->gap_cols + (size_t)g * n;
        q->uh = s->u[q->dof] + s->du[q->dof];
        q->Fn = q->F;
        q->F0 = q->k * q->surf;
        for (j = 0; j < q->nb; j++)
            q->F0 += s->br[q->b0 + j].e * s->bf[q->b0 + j];
        for (i = 0; i < s->nw; i++) {
            const st_wheel *w = &s->w[i];
            q->E[i] = 0;
            for (j = 0; j < 4; j++)
                q->E[i] += w->N[j] * col[2 * (w->n0 + (size_t)j)];
            q->E[i] += wr__stretch_kink_on(s, w, col);
        }
    }
    for (i = 0; i < s->nw; i++) {
        st_wheel *w = &s->w[i];
        /* x exactly as wheels_setup computes it (the same element) */
        double t1 = (double)(s->steps + 1) * s->cfg.dt, x = w->p.x0 + s->cfg.speed * t1;
        double c = s->kst ? correction_change(s, w, x) : 0.0;
        if (s->ql_on) { /* a support's flexibility: the rest, through ql */
            w->dr += c;
            B[i][i] += s->ql_b * c;
            A[i] -= c * (s->ql_a * w->ql + s->ql_b * w->Q);
        } else {
            w->dc += c;
            B[i][i] += c;
        }
    }
}

/* One Gauss-Seidel sweep over the wheels; returns the largest change. */
static double sweep_wheels(wr_stretch *s, const double *A, double B[][WR_STRETCH_MAX_WHEELS],
                           double *Q, double *delta, double *scale, int *bad)
{
    double change = 0;
    int i, j, g;
    for (i = 0; i < s->nw; i++) {
        const wr_stretch_wheel *p = &s->w[i].p;
        double Ai = A[i], q;
        for (j = 0; j < s->nw; j++)
            if (j != i)
                Ai -= B[i][j] * Q[j];
        for (g = 0; g < s->n_gap; g++)
            Ai += s->gap[g].E[i] * s->gap[g].F;
        if (Ai <= 0) {
            delta[i] = Ai;
            q = 0;
        } else {
            if (wr__hertz_root(Ai, B[i][i] * p->hertz, delta[i] > 0 ? delta[i] : Ai, &delta[i]))
                *bad = 1;
            q = p->hertz * delta[i] * sqrt(delta[i]);
        }
        change = fmax(change, fabs(q - Q[i]));
        *scale = fmax(*scale, fmax(fabs(q), p->load));
        Q[i] = q;
    }
    return change;
}

static double sweep_ballasts(wr_stretch *s, const double *Q, double *scale)
{
    size_t n = (size_t)s->n;
    double change = 0;
    int g, m, i;
    for (g = 0; g < s->n_gap; g++) {
        struct st_gap *q = &s->gap[g];
        double u = q->uh, Dgg = s->gap_cols[(size_t)g * n + (size_t)q->dof], F;
        for (i = 0; i < s->nw; i++)
            u += q->E[i] * Q[i];
        for (m = 0; m < s->n_gap; m++)
            if (m != g)
                u -= s->gap_cols[(size_t)m * n + (size_t)q->dof] * s->gap[m].F;
        F = fmax(0.0, (q->F0 + q->b * (u - q->gap - q->surf)) / (1.0 + q->b * Dgg));
        change = fmax(change, fabs(F - q->F));
        *scale = fmax(*scale, fabs(F));
        q->F = F;
    }
    return change;
}

int wr__stretch_gap_contact(wr_stretch *s, const double *A, double B[][WR_STRETCH_MAX_WHEELS],
                            double *Q, double *delta)
{
    size_t n = (size_t)s->n, d;
    int it, g, bad = 0;
    double Ag[WR_STRETCH_MAX_WHEELS];
    for (g = 0; g < s->nw; g++)
        Ag[g] = A[g];
    step_setup(s, Ag, B);
    for (it = 0; it < SWEEPS_MAX; it++) {
        double scale = 0, change = sweep_wheels(s, Ag, B, Q, delta, &scale, &bad);
        change = fmax(change, sweep_ballasts(s, Q, &scale));
        if (bad)
            break;
        if (change <= SWEEP_TOL * scale)
            break;
    }
    if (bad || it == SWEEPS_MAX) { /* a refused step leaves the state as it was */
        for (g = 0; g < s->n_gap; g++)
            s->gap[g].F = s->gap[g].Fn;
        return -1;
    }
    for (g = 0; g < s->n_gap; g++) {
        const double *col = s->gap_cols + (size_t)g * n;
        double F = s->gap[g].F;
        for (d = 0; d < n; d++)
            s->du[d] -= F * col[d];
    }
    return 0;
}

void wr__stretch_gap_load(const wr_stretch *s, double *p)
{
    int g;
    for (g = 0; g < s->n_gap; g++)
        p[s->gap[g].dof] -= s->gap[g].F;
}

void wr__stretch_gap_commit(wr_stretch *s)
{
    int g, j;
    for (g = 0; g < s->n_gap; g++) {
        struct st_gap *q = &s->gap[g];
        double s1 = q->F > 0 ? s->u[q->dof] - q->gap : q->surf - q->F0 / q->b;
        /* the step's work counted the ballast as a load: it is the track's */
        s->work += 0.5 * (q->Fn + q->F) * s->du[q->dof];
        for (j = 0; j < q->nb; j++) {
            const st_branch *br = &s->br[q->b0 + j];
            s->bf[q->b0 + j] = br->e * s->bf[q->b0 + j] + br->g * (s1 - q->surf);
        }
        q->surf = s1;
    }
}

double wr__stretch_gap_force(const wr_stretch *s, int gap) { return s->gap[gap].F; }

double wr__stretch_gap_energy(const wr_stretch *s)
{
    double e = 0;
    int g;
    for (g = 0; g < s->n_gap; g++) {
        const struct st_gap *q = &s->gap[g];
        double u = s->u[q->dof];
        e += 0.5 * q->k * (q->surf * q->surf - u * u);
    }
    return e;
}

void wr__stretch_gap_free(wr_stretch *s)
{
    free(s->gap);
    free(s->gap_cols);
    free(s->gap_static);
    free(s->gap_work);
    free(s->gap_piv);
}
