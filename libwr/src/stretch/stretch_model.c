/* stretch_model.c — the time-domain stretch's matrices: Timoshenko rail
 * elements (interdependent interpolation: exact static stiffness, no shear
 * locking; consistent or lumped mass), each attachment kind as masses and
 * springs, each spring's causal law as a static spring, a dashpot and
 * Maxwell branches, the buffers' graded dashpots to ground; then the
 * constant Newmark effective matrix K + G + (2/dt) C + (4/dt^2) M and its
 * one KLU factorisation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_internal.h"

/* Masses and springs of each kind: node 0 is the rail, 1 and 2 the
 * internal masses (parameter index mass_param), ST_GROUND the ground.
 * Spring s takes its stiffness, loss and law from
 * wr_attachment_spring_params(kind, s). */
typedef struct kind_topology {
    int n_mass, mass_param[2], n_spring, upper[2], lower[2];
} kind_topology;

static const kind_topology topology[] = {
    {0, {-1, -1}, 1, {0, 0}, {ST_GROUND, ST_GROUND}}, /* spring: rail -k- ground */
    {1, {2, -1}, 1, {0, 0}, {1, ST_GROUND}},          /* oscillator: rail -k- m */
    {1, {2, -1}, 2, {0, 1}, {1, ST_GROUND}},          /* sleeper: pad, ballast */
    {2, {2, 5}, 2, {0, 1}, {1, 2}},                   /* damper: k1, k2 */
};

typedef struct builder {
    wr__trip M, K, G, C, Kg[ST_MAX_RAILS];
    char *fixed;
    size_t n_spr, n_br;
    int n_rb;
} builder;

static int add(wr__trip *t, const char *fixed, int r, int c, double v)
{
    if (fixed[r] || fixed[c])
        return WR_OK;
    return wr__trip_add(t, r, c, v);
}

/* A law as static stiffness, dashpot and branches; refuses what has no
 * causal time-domain model, naming the spring. */
static int law_parts(wr_stretch *s, const wr_law *law, double eta, const char *where,
                     const char *name, double *c, int *nb, wr_error *err)
{
    *c = 0;
    *nb = 0;
    switch (law->type) {
    case WR_LAW_HYSTERETIC:
        if (eta == 0 || law->lossless)
            return WR_OK;
        return wr__err(err, WR_EINVAL,
                       "%s: eta%s = %g under the hysteretic law is not causal (no time-domain "
                       "model); give it a causal law: wr_law_constant_loss is its constant-loss "
                       "twin, wr_track_config_make_causal (Track.causal_twin(), --damping "
                       "causal) the twin of a whole track", where, name, eta);
    case WR_LAW_VISCOUS:
        *c = law->param[0];
        return WR_OK;
    case WR_LAW_PRONY:
        *nb = law->n_branches;
        return WR_OK;
    default:
        (void)s;
        return wr__err(err, WR_EINVAL,
                       "%s: law%s = zener has no finite time-domain state; replace it by a "
                       "prony fit (wr_law_constant_loss, or wheelrail fit-damping)", where, name);
    }
}

static void branch_of(const wr_stretch *s, double k, double tau, st_branch *b)
{
    double dt = s->cfg.dt, e = exp(-dt / tau);
    b->k = k;
    b->e = e;
    /* (tau/dt)(1 - e) without cancellation for tau >> dt */
    b->g = k * (tau / dt) * -expm1(-dt / tau);
}

static int add_spring(wr_stretch *s, builder *b, int up, int low, double k, const wr_law *law,
                      double eta, const char *where, const char *name, wr_error *err)
{
    st_spring *sp = &s->spr[b->n_spr];
    double c;
    int nb, st, j;
    if ((st = law_parts(s, law, eta, where, name, &c, &nb, err)))
        return st;
    sp->a = up;
    sp->b = low;
    sp->k = k;
    sp->c = c;
    sp->b0 = (int)b->n_br;
    sp->nb = nb;
    for (j = 0; j < nb; j++) {
        st_branch *br = &s->br[b->n_br++];
        branch_of(s, law->k_branch[j], law->tau_branch[j], br);
        br->group = -1;
    }
    b->n_spr++;
    return WR_OK;
}

/* Stamp a scalar spring of stiffness k between dofs a and b into t. */
static int stamp(wr__trip *t, const char *fixed, int a, int bb, double k)
{
    int st = add(t, fixed, a, a, k);
    if (bb != ST_GROUND && !st)
        st = add(t, fixed, bb, bb, k) || add(t, fixed, a, bb, -k) || add(t, fixed, bb, a, -k);
    return st ? WR_ENOMEM : WR_OK;
}

/* Masses and springs of attachment i; *next_mass is the next free dof. */
static int add_attachment(wr_stretch *s, builder *b, size_t i, int *next_mass, wr_error *err)
{
    const st_att *at = &s->att[i];
    const kind_topology *tp = &topology[at->a.kind];
    int dof[3], j, st;
    st_support *sup = at->layout >= 0 ? &s->sup[at->layout] : NULL;
    dof[0] = 2 * s->att_node[i];
    if (sup) {
        sup->x = at->a.x;
        sup->rail = dof[0];
        sup->mass[0] = sup->mass[1] = sup->spring[0] = sup->spring[1] = -1;
    }
    for (j = 0; j < tp->n_mass; j++) {
        dof[j + 1] = (*next_mass)++;
        if (add(&b->M, b->fixed, dof[j + 1], dof[j + 1], at->a.param[tp->mass_param[j]]))
            return WR_ENOMEM;
        if (sup)
            sup->mass[j] = dof[j + 1];
    }
    for (j = 0; j < tp->n_spring; j++) {
        int ki, ei, up = dof[tp->upper[j]];
        int low = tp->lower[j] == ST_GROUND ? ST_GROUND : dof[tp->lower[j]];
        size_t me = b->n_spr;
        const st_spring *sp;
        wr_attachment_spring_params(at->a.kind, j, &ki, &ei);
        if ((st = add_spring(s, b, up, low, at->a.param[ki], &at->a.law[j], at->a.param[ei],
                             at->where, wr_attachment_spring_name(at->a.kind, j), err)))
            return st;
        sp = &s->spr[me];
        if (stamp(&b->K, b->fixed, up, low, sp->k) || stamp(&b->C, b->fixed, up, low, sp->c))
            return WR_ENOMEM;
        for (ki = 0; ki < sp->nb; ki++)
            if (stamp(&b->G, b->fixed, up, low, s->br[sp->b0 + ki].g))
                return WR_ENOMEM;
        if (sup)
            sup->spring[j] = (int)me;
    }
    return WR_OK;
}

/* Element stiffness and mass (row-major 4x4) of length L on rail r. */
static void element(const wr_rail *r, double L, double phi, int lumped, double K[16],
                    double M[16])
{
    double EI = r->E * r->second_moment, d = 1.0 + phi, kf = EI / (d * L * L * L);
    double mA = r->rho * r->area * L / (210.0 * d * d);
    double mI = r->rho * r->second_moment / (30.0 * d * d * L), p2 = phi * phi;
    double Ks[16] = {12, 6 * L, -12, 6 * L, 6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L,
                     -12, -6 * L, 12, -6 * L, 6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L};
    double a1 = 70 * p2 + 147 * phi + 78, a2 = (35 * p2 + 77 * phi + 44) * L / 4;
    double a3 = 35 * p2 + 63 * phi + 27, a4 = (35 * p2 + 63 * phi + 26) * L / 4;
    double a5 = (7 * p2 + 14 * phi + 8) * L * L / 4, a6 = (7 * p2 + 14 * phi + 6) * L * L / 4;
    double MA[16] = {a1, a2, a3, -a4, a2, a5, a4, -a6, a3, a4, a1, -a2, -a4, -a6, -a2, a5};
    double b1 = 36, b2 = (3 - 15 * phi) * L, b3 = (10 * p2 + 5 * phi + 4) * L * L;
    double b4 = (5 * p2 - 5 * phi - 1) * L * L;
    double MI[16] = {b1, b2, -b1, b2, b2, b3, -b2, b4, -b1, -b2, b1, -b2, b2, b4, -b2, b3};
    int k;
    for (k = 0; k < 16; k++) {
        K[k] = kf * Ks[k];
        M[k] = lumped ? 0.0 : mA * MA[k] + mI * MI[k];
    }
    if (lumped) {
        M[0] = M[10] = 0.5 * r->rho * r->area * L;
        M[5] = M[15] = 0.5 * r->rho * r->second_moment * L;
    }
}

void wr__stretch_element_stiffness(const wr_stretch *s, size_t e, double K[16])
{
    double M[16];
    element(&s->rails[s->el_rail[e]], s->xn[e + 1] - s->xn[e], s->el_phi[e], 1, K, M);
}

static int add_rail(wr_stretch *s, builder *b)
{
    size_t e;
    int r, c;
    for (e = 0; e + 1 < s->n_nodes; e++) {
        double K[16], M[16], L = s->xn[e + 1] - s->xn[e];
        int o = 2 * (int)e, g = s->el_rail[e];
        element(&s->rails[g], L, s->el_phi[e], s->cfg.lumped, K, M);
        for (r = 0; r < 4; r++)
            for (c = 0; c < 4; c++)
                if (add(&b->Kg[g], b->fixed, o + r, o + c, K[4 * r + c]) ||
                    add(&b->M, b->fixed, o + r, o + c, M[4 * r + c]))
                    return WR_ENOMEM;
    }
    return WR_OK;
}

/* The rails' laws: prony branches on the static rail matrix. */
static int rail_laws(wr_stretch *s, builder *b, wr_error *err)
{
    static const char *names[ST_MAX_RAILS] = {"rail", "left.track.rail", "right.track.rail"};
    int g, j, st;
    size_t nrf = 0;
    for (g = 0; g < ST_MAX_RAILS; g++) {
        const wr_rail *r = &s->rails[g];
        double c;
        int nb;
        if (!s->rail_used[g])
            continue;
        if ((st = law_parts(s, &r->law, r->eta, names[g], "", &c, &nb, err)))
            return st;
        s->rb_first[g] = b->n_rb;
        s->rb_n[g] = nb;
        s->rf_off[g] = nrf;
        nrf += (size_t)nb * (size_t)((s->rg_hi[g] - s->rg_lo[g] + ST_RB_BLOCK - 1) /
                                     ST_RB_BLOCK * ST_RB_BLOCK);
        for (j = 0; j < nb; j++) {
            st_branch *br = &s->rb[b->n_rb++];
            branch_of(s, r->law.k_branch[j] / r->E, r->law.tau_branch[j], br);
            br->group = g;
            br->gam = br->k > 0 ? br->g / br->k : 0.0;
            br->hist = br->k * (1.0 - br->e);
        }
        s->rail_has_branches[g] = nb > 0;
    }
    s->n_rb = b->n_rb;
    return WR_OK;
}

/* Graded dashpots to ground on the buffers' rail nodes. */
static int add_buffers(wr_stretch *s, builder *b)
{
    size_t i;
    double x0 = s->cfg.layout.x_start, x1 = s->cfg.layout.x_end, L = s->cfg.buffer;
    for (i = 0; i < s->n_nodes; i++) {
        double x = s->xn[i], depth = x < x0 ? x0 - x : x > x1 ? x - x1 : 0, trib = 0, al;
        const wr_rail *r = &s->rails[x < x0 ? 1 : 2];
        if (depth <= 0)
            continue;
        if (i > 0)
            trib += 0.5 * (x - s->xn[i - 1]);
        if (i + 1 < s->n_nodes)
            trib += 0.5 * (s->xn[i + 1] - x);
        al = s->cfg.buffer_damping * (depth / L) * (depth / L);
        s->damp_dof[s->n_damp] = 2 * (int)i;
        s->damp_c[s->n_damp++] = al * r->rho * r->area * trib;
        s->damp_dof[s->n_damp] = 2 * (int)i + 1;
        s->damp_c[s->n_damp++] = al * r->rho * r->second_moment * trib;
        if (add(&b->C, b->fixed, 2 * (int)i, 2 * (int)i, s->damp_c[s->n_damp - 2]) ||
            add(&b->C, b->fixed, 2 * (int)i + 1, 2 * (int)i + 1, s->damp_c[s->n_damp - 1]))
            return WR_ENOMEM;
    }
    return WR_OK;
}

/* Sizes: dofs, springs, branches; the fixed dofs of pinned / clamped ends
 * (an end with a buffer is free). */
static int allocate(wr_stretch *s, builder *b, wr_error *err)
{
    size_t i, nspr = 0, nbr = 0, nmass = 0;
    int j, side, nrb = 0;
    for (i = 0; i < s->n_att; i++) {
        const st_att *at = &s->att[i];
        const kind_topology *tp = &topology[at->a.kind];
        nmass += (size_t)tp->n_mass;
        nspr += (size_t)tp->n_spring;
        for (j = 0; j < tp->n_spring; j++)
            if (at->a.law[j].type == WR_LAW_PRONY)
                nbr += (size_t)at->a.law[j].n_branches;
    }
    for (j = 0; j < ST_MAX_RAILS; j++)
        if (s->rail_used[j] && s->rails[j].law.type == WR_LAW_PRONY)
            nrb += s->rails[j].law.n_branches;
    s->n = (int)(2 * s->n_nodes + nmass);
    s->spr = calloc(nspr + 1, sizeof *s->spr);
    s->br = calloc(nbr + 1, sizeof *s->br);
    s->bf = calloc(nbr + 1, sizeof *s->bf);
    s->rb = calloc((size_t)nrb + 1, sizeof *s->rb);
    s->rf = calloc((size_t)nrb * (2 * s->n_nodes + ST_RB_BLOCK) + 1, sizeof *s->rf);
    s->rsum = calloc((ST_MAX_RAILS + 1) * (size_t)s->n, sizeof *s->rsum);
    s->damp_dof = malloc(2 * s->n_nodes * sizeof *s->damp_dof);
    s->damp_c = malloc(2 * s->n_nodes * sizeof *s->damp_c);
    s->sup = calloc(s->n_sup + 1, sizeof *s->sup);
    b->fixed = calloc((size_t)s->n, 1);
    if (!s->spr || !s->br || !s->bf || !s->rb || !s->rf || !s->rsum || !s->damp_dof || !s->damp_c ||
        !s->sup || !b->fixed)
        return wr__err(err, WR_ENOMEM, "out of memory assembling %d dofs", s->n);
    for (side = 0; side < 2; side++) {
        int kind = side == 0 ? s->cfg.layout.left.kind : s->cfg.layout.right.kind;
        int node = side == 0 ? 0 : (int)s->n_nodes - 1;
        if (kind == WR_END_PINNED || kind == WR_END_CLAMPED)
            b->fixed[2 * node] = 1;
        if (kind == WR_END_CLAMPED)
            b->fixed[2 * node + 1] = 1;
    }
    return WR_OK;
}

static void builder_free(builder *b)
{
    int g;
    wr__trip_free(&b->M);
    wr__trip_free(&b->K);
    wr__trip_free(&b->G);
    wr__trip_free(&b->C);
    for (g = 0; g < ST_MAX_RAILS; g++)
        wr__trip_free(&b->Kg[g]);
    free(b->fixed);
}

/* K (springs and rails at their static moduli), M and the effective
 * matrix from the triplets; identity rows on fixed dofs. */
static int matrices(wr_stretch *s, builder *b)
{
    const wr__trip *tk[3 + ST_MAX_RAILS], *tm[1] = {&b->M};
    double sk[3 + ST_MAX_RAILS], one = 1.0, dt = s->cfg.dt, gsum[ST_MAX_RAILS] = {0};
    wr__trip *eff;
    int g, d, j, nt = 0, st;
    for (j = 0; j < s->n_rb; j++)
        gsum[s->rb[j].group] += s->rb[j].g;
    for (d = 0; d < s->n; d++)
        if (b->fixed[d] && wr__trip_add(&b->K, d, d, 1.0))
            return WR_ENOMEM;
    tk[nt] = &b->K;
    sk[nt++] = 1.0;
    for (g = 0; g < ST_MAX_RAILS; g++) {
        tk[nt] = &b->Kg[g];
        sk[nt++] = 1.0;
    }
    if ((st = wr__csc_from_trips(s->n, nt, tk, sk, &s->K)) ||
        (st = wr__csc_from_trips(s->n, 1, tm, &one, &s->M)))
        return st;
    for (g = 0; g < ST_MAX_RAILS; g++) {
        const wr__trip *t1[1] = {&b->Kg[g]};
        if (s->rail_has_branches[g] && (st = wr__csc_from_trips(s->n, 1, t1, &one, &s->Kg[g])))
            return st;
        tk[1 + g] = &b->Kg[g];
        sk[1 + g] = 1.0 + gsum[g];
    }
    {
        const wr__csc *side[ST_MAX_RAILS + 1];
        for (g = 0; g < ST_MAX_RAILS; g++)
            side[g] = s->rail_has_branches[g] ? &s->Kg[g] : NULL;
        side[ST_MAX_RAILS] = &s->M;
        if ((st = wr__rows_side_by_side(s->n, ST_MAX_RAILS + 1, side, &s->MK)))
            return st;
    }
    eff = &b->M;
    tk[nt] = &b->G;
    sk[nt++] = 1.0;
    tk[nt] = &b->C;
    sk[nt++] = 2.0 / dt;
    {
        const wr__trip *all[4 + ST_MAX_RAILS + 1];
        double sc[4 + ST_MAX_RAILS + 1];
        for (j = 0; j < nt; j++) {
            all[j] = tk[j];
            sc[j] = sk[j];
        }
        all[nt] = eff;
        sc[nt] = 4.0 / (dt * dt);
        return wr__csc_from_trips(s->n, nt + 1, all, sc, &s->Keff);
    }
}

int wr__stretch_assemble(wr_stretch *s, wr_error *err)
{
    builder b;
    size_t i;
    int st, next_mass;
    wr_error e2;
    memset(&b, 0, sizeof b);
    if ((st = allocate(s, &b, err)) || (st = rail_laws(s, &b, err)))
        goto done;
    next_mass = (int)(2 * s->n_nodes);
    for (i = 0; i < s->n_att; i++)
        if ((st = add_attachment(s, &b, i, &next_mass, err)))
            goto done;
    if ((st = add_rail(s, &b)) || (st = add_buffers(s, &b)) || (st = matrices(s, &b))) {
        st = wr__err(err, st ? st : WR_ENOMEM, "out of memory assembling %d dofs", s->n);
        goto done;
    }
    s->n_spr = b.n_spr;
    s->n_br = b.n_br;
    s->n_rb = b.n_rb;
    if ((st = wr__stretch_gap_prepare(s, &s->cfg.layout, err)))
        goto done;
    memset(&e2, 0, sizeof e2);
    s->klu = wr__klu_create(&s->Keff, "effective matrix", &e2);
    if (!s->klu)
        st = wr__err(err, e2.status, "%s", e2.message);
done:
    builder_free(&b);
    return st;
}
