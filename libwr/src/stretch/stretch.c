/* stretch.c — moving wheels over a finite, non-periodic stretch in the
 * time domain (wr_stretch.h): configuration, the resolution checks, create
 * as a list of steps, queries.  Files: stretch_mesh.c (where things are),
 * stretch_model.c (matrices, laws, factorisation), stretch_step.c (the
 * Newmark step and the contact), stretch_sparse.c (KLU). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_internal.h"

#define DEFAULT_F_MAX 5000.0
#define DEFAULT_BUFFER 20.0      /* m */
#define DEFAULT_DAMPING 4000.0   /* 1/s */

void wr_stretch_config_init(wr_stretch_config *cfg)
{
    wr_contact_config cc;
    int i;
    if (!cfg)
        return;
    memset(cfg, 0, sizeof *cfg);
    wr_finite_config_init(&cfg->layout);
    cfg->f_max = DEFAULT_F_MAX;
    cfg->start = WR_START_STATIC;
    wr_contact_config_init(&cc);
    for (i = 0; i < WR_STRETCH_MAX_WHEELS; i++) {
        cfg->wheel[i].mass = cc.wheel_mass;
        cfg->wheel[i].hertz = cc.hertz;
        cfg->wheel[i].load = cc.load;
    }
}

/* The shortest bending wavelength (m) of a rail at f (Hz): the propagating
 * root of the Timoshenko dispersion relation at the static moduli (the
 * softest: the shortest). */
static double bending_wavelength(const wr_rail *r, double f)
{
    double w = 2.0 * WR_PI * f, EI = r->E * r->second_moment;
    double kGS = r->kappa * r->G * r->area, m = r->rho * r->area, rI = r->rho * r->second_moment;
    double p = w * w * (rI / EI + m / kGS), q = (w * w * m / EI) * (w * w * rI / kGS - 1.0);
    double sneg = 0.5 * (-p - sqrt(p * p - 4.0 * q));
    return 2.0 * WR_PI / sqrt(-sneg);
}

static int check_config(const wr_stretch_config *c, wr_error *err)
{
    int i;
    if (!c)
        return wr__err(err, WR_EINVAL, "cfg is NULL");
    if (!wr__finite(c->dt) || !(c->dt > 0))
        return wr__err(err, WR_EINVAL, "dt = %g s: must be positive and finite", c->dt);
    if (!wr__finite(c->speed) || c->speed < 0 || c->speed > WR_SPEED_MAX)
        return wr__err(err, WR_EINVAL, "speed = %g m/s: must be in [0, %g]", c->speed,
                       WR_SPEED_MAX);
    if (!wr__finite(c->f_max) || !(c->f_max > 0) || c->f_max > 1e5)
        return wr__err(err, WR_EINVAL, "f_max = %g Hz: must be in (0, 1e5]", c->f_max);
    if (!wr__finite(c->element) || c->element < 0 || !wr__finite(c->buffer) || c->buffer < 0 ||
        !wr__finite(c->buffer_damping) || c->buffer_damping < 0)
        return wr__err(err, WR_EINVAL,
                       "element = %g m, buffer = %g m, buffer_damping = %g 1/s: must be >= 0 "
                       "(0 = automatic) and finite", c->element, c->buffer, c->buffer_damping);
    if (c->start != WR_START_STATIC && c->start != WR_START_REST)
        return wr__err(err, WR_EINVAL, "start = %d: must be WR_START_STATIC or WR_START_REST",
                       c->start);
    if (c->n_wheels < 0 || c->n_wheels > WR_STRETCH_MAX_WHEELS)
        return wr__err(err, WR_EINVAL, "n_wheels = %d: must be in [0, %d]", c->n_wheels,
                       WR_STRETCH_MAX_WHEELS);
    for (i = 0; i < c->n_wheels; i++) {
        const wr_stretch_wheel *w = &c->wheel[i];
        if (!wr__finite(w->mass) || !(w->mass > 0) || w->mass > WR_MASS_MAX ||
            !wr__finite(w->hertz) || !(w->hertz > 0) || !wr__finite(w->load) || w->load < 0 ||
            w->load > WR_LOAD_MAX)
            return wr__err(err, WR_EINVAL,
                           "wheel[%d]: mass = %g kg, hertz = %g N/m^1.5, load = %g N: need mass "
                           "in (0, %g], hertz > 0, load in [0, %g]", i, w->mass, w->hertz,
                           w->load, WR_MASS_MAX, WR_LOAD_MAX);
        if (!wr__finite(w->x0) || w->x0 < c->layout.x_start || w->x0 > c->layout.x_end)
            return wr__err(err, WR_EINVAL, "wheel[%d].x0 = %g m: outside the stretch [%g, %g] m",
                           i, w->x0, c->layout.x_start, c->layout.x_end);
    }
    return WR_OK;
}

/* The element length from f_max and the refusals of what cannot resolve
 * it. */
static int resolution(wr_stretch *s, wr_error *err)
{
    double lam = HUGE_VAL, w = 2.0 * WR_PI * s->cfg.f_max;
    int g;
    for (g = 0; g < s->n_rails; g++)
        lam = fmin(lam, bending_wavelength(&s->rails[g], s->cfg.f_max));
    s->wavelength = lam;
    s->h = s->cfg.element > 0 ? s->cfg.element : lam / WR_STRETCH_PER_WAVELENGTH;
    if (s->h > lam / WR_STRETCH_PER_WAVELENGTH_MIN)
        return wr__err(err, WR_EINVAL,
                       "element = %g m cannot resolve f_max = %g Hz: the bending wavelength "
                       "there is %g m, elements must be <= %g m (a %g-th of it)", s->h,
                       s->cfg.f_max, lam, lam / WR_STRETCH_PER_WAVELENGTH_MIN,
                       WR_STRETCH_PER_WAVELENGTH_MIN);
    s->period_error = (w * s->cfg.dt) * (w * s->cfg.dt) / 12.0;
    if (s->period_error > WR_STRETCH_PERIOD_ERROR_MAX)
        return wr__err(err, WR_EINVAL,
                       "dt = %g s cannot resolve f_max = %g Hz: Newmark's period error "
                       "(omega dt)^2/12 would be %.3g > %g; use dt <= %.3g s (or a lower f_max)",
                       s->cfg.dt, s->cfg.f_max, s->period_error, WR_STRETCH_PERIOD_ERROR_MAX,
                       sqrt(12.0 * WR_STRETCH_PERIOD_ERROR_MAX) / w);
    return WR_OK;
}

static int allocate_state(wr_stretch *s, wr_error *err)
{
    size_t n = (size_t)s->n, i;
    int j;
    s->u = calloc(n, sizeof *s->u);
    s->v = calloc(n, sizeof *s->v);
    s->a = calloc(n, sizeof *s->a);
    s->p0 = calloc(n, sizeof *s->p0);
    s->p1 = calloc(n, sizeof *s->p1);
    s->du = calloc(n, sizeof *s->du);
    s->rhs = calloc(n, sizeof *s->rhs);
    s->y = calloc(n, sizeof *s->y);
    s->env_max = calloc(WR_STRETCH_N_QUANTITIES * s->n_sup + 1, sizeof *s->env_max);
    s->env_min = calloc(WR_STRETCH_N_QUANTITIES * s->n_sup + 1, sizeof *s->env_min);
    if (!s->u || !s->v || !s->a || !s->p0 || !s->p1 || !s->du || !s->rhs || !s->y ||
        !s->env_max || !s->env_min)
        return wr__err(err, WR_ENOMEM, "out of memory for the state of %zu dofs", n);
    s->nw = s->cfg.n_wheels;
    for (j = 0; j < s->nw; j++) {
        double x0 = s->cfg.wheel[j].x0;
        if (x0 < s->xn[1] || x0 > s->xn[s->n_nodes - 2])
            return wr__err(err, WR_EINVAL,
                           "wheel[%d].x0 = %g m: within an element of the modelled rail's end "
                           "[%g, %g] m (the force spreads over two elements each side)", j, x0,
                           s->x_lo, s->x_hi);
        s->w[j].p = s->cfg.wheel[j];
        s->w[j].cols = malloc(4 * n * sizeof *s->w[j].cols);
        if (!s->w[j].cols)
            return wr__err(err, WR_ENOMEM, "out of memory for the wheels' columns");
    }
    for (i = 0; i < 2; i++) {
        int kind = i == 0 ? s->cfg.layout.left.kind : s->cfg.layout.right.kind;
        int node = i == 0 ? 0 : (int)s->n_nodes - 1;
        if (kind == WR_END_PINNED || kind == WR_END_CLAMPED)
            s->fixed[s->n_fixed++] = 2 * node;
        if (kind == WR_END_CLAMPED)
            s->fixed[s->n_fixed++] = 2 * node + 1;
    }
    return WR_OK;
}

wr_stretch *wr_stretch_create(const wr_stretch_config *cfg, wr_error *err)
{
    wr_stretch *s;
    wr_finite_config lay;
    size_t i;
    int st;
    if (check_config(cfg, err))
        return NULL;
    s = calloc(1, sizeof *s);
    if (!s) {
        wr__err(err, WR_ENOMEM, "out of memory allocating a stretch");
        return NULL;
    }
    s->cfg = *cfg;
    if (s->cfg.buffer == 0)
        s->cfg.buffer = DEFAULT_BUFFER;
    if (s->cfg.buffer_damping == 0)
        s->cfg.buffer_damping = DEFAULT_DAMPING;
    lay = cfg->layout; /* the gaps are this model's, not the placement's */
    lay.n_gaps = 0;
    lay.gaps = NULL;
    st = wr__stretch_place(s, &lay, err);
    s->cfg.layout.attachments = NULL;
    s->cfg.layout.n_attachments = 0;
    for (i = 0; !st && i < s->n_att; i++)
        if (s->att[i].layout >= 0)
            s->n_sup++;
    if (st || (st = resolution(s, err)) || (st = wr__stretch_mesh(s, err)) ||
        (st = wr__stretch_assemble(s, err)) || (st = allocate_state(s, err)) ||
        (st = wr__stretch_vehicle_setup(s, err)) || (st = wr__stretch_start(s, err)) ||
        (st = wr__stretch_vehicle_start(s, err))) {
        wr_stretch_destroy(s);
        return NULL;
    }
    s->cfg.layout.gaps = NULL;
    wr__err(err, WR_OK, "%s", "");
    return s;
}

void wr_stretch_destroy(wr_stretch *s)
{
    int g, j;
    if (!s)
        return;
    wr__klu_destroy(s->klu);
    wr__klu_destroy(s->kst);
    wr__stretch_gap_free(s);
    free(s->scr6);
    wr__csc_free(&s->M);
    wr__csc_free(&s->K);
    wr__csc_free(&s->Keff);
    wr__rows_free(&s->MK);
    for (g = 0; g < ST_MAX_RAILS; g++)
        wr__csc_free(&s->Kg[g]);
    for (j = 0; j < WR_STRETCH_MAX_WHEELS; j++) {
        free(s->w[j].cols);
        free(s->w[j].kcb); /* kcbs is its second half */
    }
    free(s->node_spr);
    free(s->kx);
    free(s->touched);
    free(s->tl);
    free(s->att);
    free(s->xn);
    free(s->el_rail);
    free(s->el_phi);
    free(s->att_node);
    free(s->spr);
    free(s->br);
    free(s->bf);
    free(s->br_e);
    free(s->br_g);
    free(s->sf);
    free(s->col_nz);
    free(s->rb);
    free(s->rf);
    free(s->rsum);
    free(s->damp_dof);
    free(s->damp_c);
    free(s->sup);
    free(s->env_max);
    free(s->env_min);
    free(s->u);
    free(s->v);
    free(s->a);
    free(s->p0);
    free(s->p1);
    free(s->du);
    free(s->rhs);
    free(s->y);
    free(s);
}

const char *wr_stretch_errmsg(const wr_stretch *s) { return s ? s->errmsg : ""; }

size_t wr_stretch_support_count(const wr_stretch *s) { return s ? s->n_sup : 0; }

size_t wr_stretch_support_x(const wr_stretch *s, size_t n, double *x)
{
    size_t i;
    if (!s)
        return 0;
    for (i = 0; x && i < n && i < s->n_sup; i++)
        x[i] = s->sup[i].x;
    return s->n_sup;
}

static int check_query(const wr_stretch *s, int q, size_t n)
{
    return !s || q < 0 || q >= WR_STRETCH_N_QUANTITIES || n < s->n_sup;
}

int wr_stretch_support_values(const wr_stretch *s, int q, size_t n, double *out)
{
    size_t i;
    if (check_query(s, q, n) || (!out && s->n_sup))
        return WR_EINVAL;
    for (i = 0; i < s->n_sup; i++) {
        const st_support *p = &s->sup[i];
        if (q <= WR_STRETCH_SPRING1_FORCE)
            out[i] = p->spring[q] >= 0 ? wr__stretch_spring_force(s, (size_t)p->spring[q]) : 0;
        else if (q == WR_STRETCH_RAIL)
            out[i] = s->u[p->rail];
        else
            out[i] = p->mass[q - WR_STRETCH_MASS1] >= 0 ? s->u[p->mass[q - WR_STRETCH_MASS1]] : 0;
    }
    return WR_OK;
}

int wr_stretch_envelope(const wr_stretch *s, int q, size_t n, double *max, double *min)
{
    size_t i;
    if (check_query(s, q, n))
        return WR_EINVAL;
    for (i = 0; i < s->n_sup; i++) {
        if (max)
            max[i] = s->env_max[(size_t)q * s->n_sup + i];
        if (min)
            min[i] = s->env_min[(size_t)q * s->n_sup + i];
    }
    return WR_OK;
}

int wr_stretch_rail(const wr_stretch *s, size_t n, const double *x, double *w)
{
    size_t i, e = 0;
    if (!s || (n && (!x || !w)))
        return WR_EINVAL;
    for (i = 0; i < n; i++)
        if (!(x[i] >= s->x_lo && x[i] <= s->x_hi))
            return WR_EINVAL;
    for (i = 0; i < n; i++) {
        double N[4];
        e = wr__stretch_shape(s, x[i], e, N);
        w[i] = N[0] * s->u[2 * e] + N[1] * s->u[2 * e + 1] + N[2] * s->u[2 * e + 2] +
               N[3] * s->u[2 * e + 3];
    }
    return WR_OK;
}

static double quad(const wr__csc *A, const double *x, double *y)
{
    double e = 0;
    int d;
    wr__csc_mul(A, x, y, 0);
    for (d = 0; d < A->n; d++)
        e += x[d] * y[d];
    return 0.5 * e;
}

int wr_stretch_get_energy(const wr_stretch *s, wr_stretch_energy *e)
{
    size_t i;
    int j;
    if (!s || !e)
        return WR_EINVAL;
    memset(e, 0, sizeof *e);
    e->kinetic = quad(&s->M, s->v, s->y);
    e->strain = quad(&s->K, s->u, s->y) + wr__stretch_gap_energy(s);
    for (i = 0; i < s->n_br; i++)
        if (s->br[i].k > 0)
            e->strain += 0.5 * s->bf[i] * s->bf[i] / s->br[i].k;
    for (j = 0; j < s->nw; j++) {
        const st_wheel *w = &s->w[j];
        e->wheel_kinetic += 0.5 * w->p.mass * w->v * w->v;
        if (w->delta > 0)
            e->hertz += 0.4 * w->p.hertz * w->delta * w->delta * sqrt(w->delta);
    }
    e->work = s->work;
    return WR_OK;
}

void wr_stretch_get_info(const wr_stretch *s, wr_stretch_info *info)
{
    if (!info)
        return;
    memset(info, 0, sizeof *info);
    if (!s)
        return;
    info->n_dof = (size_t)s->n;
    info->n_nodes = s->n_nodes;
    info->n_elements = s->n_nodes - 1;
    info->nnz_factor = s->klu ? wr__klu_nnz(s->klu) : 0;
    info->steps = s->steps;
    info->lost_steps = s->lost;
    info->solves = s->solves;
    info->element = s->h;
    info->x_min = s->x_lo;
    info->x_max = s->x_hi;
    info->wavelength = s->wavelength;
    info->period_error = s->period_error;
    info->n_branches = (int)s->n_br + s->n_rb;
}
