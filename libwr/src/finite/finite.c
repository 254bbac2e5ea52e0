/* finite.c — receptance of a finite, arbitrary stretch of track: exact
 * dynamic-stiffness Timoshenko elements, exact semi-infinite periodic ends,
 * a sparse complex symmetric system solved with KLU (SuiteSparse).
 *
 * Unknowns: (w/L0, theta) at every node, in the scaled units of dsm.h
 * (L0 = the longest element).  Nodes: the two ends, the attachments, and
 * subdivision points that keep elements no longer than max_element (the
 * elements are exact at any length; the bound only limits round-off, which
 * grows like e^{|Re k| d}).  The matrix is block tridiagonal with 2x2
 * blocks; its compressed-column pattern is fixed at create, where KLU
 * orders it once (klu_analyze).  Per frequency:
 *   1. one element stiffness per distinct element length (dsm.c), the
 *      attachment stiffnesses K(omega) on the w diagonal, the end
 *      stiffnesses (periodic: from the decaying Bloch waves of wr_periodic,
 *      (T, M) = Y (w, theta) on the space of waves that decay away from the
 *      stretch, Y = U_TM U_wtheta^-1; pinned/clamped: identity rows);
 *   2. klu_z_refactor with the previous pivot order (no allocation),
 *      checked by the reciprocal pivot growth; klu_z_factor afresh when it
 *      has deteriorated; a tiny pivot ratio triggers klu_z_condest to tell
 *      a singular system (an undamped resonance) from a merely stiff one.
 * Per batch of sources: a force at a node is a unit load; a force inside an
 * element is replaced by the element's exact fixed-end forces (dsm.c);
 * one klu_z_solve for all right-hand sides.  A receiver inside an element
 * is evaluated from the nearer node's full state (displacements plus the
 * element end forces) with the exact field matrix, plus the fixed-end
 * solution when the source is in the same element.
 *
 * Files: this one (configuration, create as a list of steps, per-frequency
 * set-up, solves), finite_mesh.c (attachments, nodes, element lengths),
 * finite_sparse.c (the matrix and KLU), finite_internal.h (shared state).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "finite/finite_internal.h"
#include "track/track_internal.h"
#include "rail/rail_internal.h"
#include "receptance/periodic_internal.h"

#define DEFAULT_MAX_SOURCES 32
#define MAX_SOURCES 4096
#define KD_MAX 18.0          /* |Re k| d beyond which an element loses ~1e-8 */
#define AUTO_KD 4.0          /* automatic mesh: |Re k| d <= 4 up to 20 kHz */
#define AUTO_F_MAX 20000.0   /* Hz */
#define WARMUP_OMEGA (2.0 * WR_PI * 100.0) /* trial factorisation in create, rad/s */

/* ------------------------------------------------------------ config */

void wr_finite_config_init(wr_finite_config *cfg)
{
    wr_track_config t;
    if (!cfg)
        return;
    memset(cfg, 0, sizeof *cfg);
    wr_track_config_init(&t);
    cfg->rail = t.rail;
    cfg->x_start = cfg->x_end = 0.0;
    cfg->n_attachments = 0;
    cfg->attachments = NULL;
    cfg->left.kind = cfg->right.kind = WR_END_FREE;
    cfg->left.track = cfg->right.track = t;
    cfg->max_element = 0.0;
    cfg->max_sources = 0;
}

static int by_x(const void *pa, const void *pb)
{
    double a = ((const wr_attachment *)pa)->x, b = ((const wr_attachment *)pb)->x;
    return (a > b) - (a < b);
}

int wr_finite_config_periodic(wr_finite_config *cfg, const wr_track_config *track, int first_cell,
                              int n_cells, wr_attachment *buf, size_t buf_len, wr_error *err)
{
    wr_track_config t;
    size_t need, k = 0;
    int st, i, j;
    if (!cfg)
        return wr__err(err, WR_EINVAL, "cfg is NULL");
    if ((st = wr_track_config_check(track, err)))
        return st;
    if (n_cells < 1)
        return wr__err(err, WR_EINVAL, "n_cells = %d: must be >= 1", n_cells);
    /* A borrowed view of the caller's configuration (never freed here). */
    t = *track;
    t.capacity = 0;
    need = (size_t)n_cells * (size_t)t.n_attachments;
    if (need > 0 && (!buf || buf_len < need))
        return wr__err(err, WR_EINVAL, "buf_len = %zu: %d cells of %d attachments need %zu",
                       buf ? buf_len : 0, n_cells, t.n_attachments, need);
    /* The first cell, sorted by position within the cell, is the pattern
     * of every cell; it is shifted to its own cell last. */
    if (need > 0) {
        memcpy(buf, t.attachments, (size_t)t.n_attachments * sizeof *buf);
        qsort(buf, (size_t)t.n_attachments, sizeof(wr_attachment), by_x);
    }
    for (i = n_cells - 1; i >= 0; i--)
        for (j = 0; j < t.n_attachments; j++) {
            k = (size_t)i * (size_t)t.n_attachments + (size_t)j;
            buf[k] = buf[j];
            buf[k].x = ((double)first_cell + i) * t.bay + buf[j].x;
        }
    cfg->rail = t.rail;
    cfg->x_start = (double)first_cell * t.bay;
    cfg->x_end = ((double)first_cell + n_cells) * t.bay;
    cfg->n_attachments = need;
    cfg->attachments = need ? buf : NULL;
    cfg->left.kind = cfg->right.kind = WR_END_PERIODIC;
    cfg->left.track = cfg->right.track = t;
    return wr__err(err, WR_OK, "%s", "");
}

/* ------------------------------------------------------------ checks */

static int check_attachment(const wr_attachment *a, size_t i, const wr_finite_config *cfg,
                            wr_error *err)
{
    char where[48];
    if (!wr__finite(a->x) || a->x < cfg->x_start || a->x > cfg->x_end)
        return wr__err(err, WR_EINVAL,
                       "attachments[%zu].x = %.17g m: outside the stretch [%.17g, %.17g] m", i,
                       a->x, cfg->x_start, cfg->x_end);
    snprintf(where, sizeof where, "attachments[%zu]", i);
    return wr_attachment_check(a, where, err);
}

/* 4 / max |Re k| of the rail's waves over 1 Hz .. 20 kHz. */
static double auto_element(const wr_rail *r)
{
    double kmax = 0;
    int i;
    for (i = 0; i <= 400; i++) {
        wr_beam b;
        double f = pow(AUTO_F_MAX, i / 400.0), k;
        wr__beam_init(&b, r, 2.0 * WR_PI * f);
        k = fmax(fabs(creal(b.k1)), fabs(creal(b.k2)));
        if (k > kmax)
            kmax = k;
    }
    return kmax > 0 ? AUTO_KD / kmax : HUGE_VAL;
}

/* ------------------------------------------------------------ create */

const char *wr__finite_side_name(int side) { return side == LEFT ? "left" : "right"; }
#define side_name wr__finite_side_name

static int setup_end(wr_finite *f, int side, const wr_finite_end *e, wr_error *err)
{
    end_data *d = &f->end[side];
    wr_error e2;
    d->kind = e->kind;
    if (e->kind < WR_END_PERIODIC || e->kind > WR_END_CLAMPED)
        return wr__err(err, WR_EINVAL, "%s.kind = %d: unknown end kind", side_name(side),
                       e->kind);
    if (e->kind != WR_END_PERIODIC)
        return WR_OK;
    memset(&e2, 0, sizeof e2);
    d->track = wr_track_create(&e->track, &e2);
    if (!d->track)
        return wr__err(err, e2.status ? e2.status : WR_EINVAL, "%s.track: %s", side_name(side),
                       e2.message);
    d->per = wr_periodic_create(d->track, &e2);
    if (!d->per)
        return wr__err(err, e2.status ? e2.status : WR_ENOMEM, "%s.track: %s", side_name(side),
                       e2.message);
    return WR_OK;
}

/* The degrees of freedom pinned and clamped ends fix. */
static int constrain_ends(wr_finite *f)
{
    int side;
    for (side = 0; side < 2; side++) {
        int node = side == LEFT ? 0 : (int)f->n_nodes - 1;
        if (f->end[side].kind == WR_END_PINNED || f->end[side].kind == WR_END_CLAMPED)
            f->fixed[f->n_fixed++] = 2 * node;
        if (f->end[side].kind == WR_END_CLAMPED)
            f->fixed[f->n_fixed++] = 2 * node + 1;
    }
    return WR_OK;
}

/* The solve workspace: n_dof x max_sources solutions and the sources. */
static int allocate_solves(wr_finite *f, wr_error *err)
{
    f->n = (int)(2 * f->n_nodes);
    /* refuse an absurd workspace before allocating it */
    if (!((double)f->n * (double)f->max_src * (double)sizeof *f->rhs <= 4294967296.0))
        return wr__err(err, WR_ENOMEM,
                       "max_sources = %zu with %zu nodes needs a solve workspace over 4 GiB; "
                       "lower max_sources", f->max_src, f->n_nodes);
    f->rhs = malloc((size_t)f->n * f->max_src * sizeof *f->rhs);
    f->src = malloc(f->max_src * sizeof *f->src);
    if (!f->rhs || !f->src)
        return wr__err(err, WR_ENOMEM, "out of memory allocating the solve workspace");
    return WR_OK;
}

static wr_finite *fail(wr_finite *f, wr_error *err, int status, const char *what)
{
    if (what)
        wr__err(err, status, "%s", what);
    wr_finite_destroy(f);
    return NULL;
}

/* Everything about cfg that can be checked before allocating. */
static int check_config(const wr_finite_config *cfg, wr_error *err)
{
    size_t i, na;
    double length;
    int st;
    if (!cfg)
        return wr__err(err, WR_EINVAL, "cfg is NULL");
    /* The stretch may have a loss-free rail (a finite beam has discrete
     * resonances, refused only exactly on them); its periodic ends may not. */
    if ((st = wr__rail_check(&cfg->rail, "rail", 0, err)))
        return st;
    if (!wr__finite(cfg->x_start) || !wr__finite(cfg->x_end) ||
        fabs(cfg->x_start) > WR_POSITION_MAX || fabs(cfg->x_end) > WR_POSITION_MAX)
        return wr__err(err, WR_EINVAL, "x_start = %g m, x_end = %g m: must be finite and within "
                       "+-%g m (WR_POSITION_MAX)", cfg->x_start, cfg->x_end, WR_POSITION_MAX);
    length = cfg->x_end - cfg->x_start;
    if (!(length > 0))
        return wr__err(err, WR_EINVAL,
                       "stretch length x_end - x_start = %g - %g = %g m: must be positive",
                       cfg->x_end, cfg->x_start, length);
    if (cfg->n_gaps > 0)
        return wr__err(err, WR_EINVAL,
                       "gaps[0]: the sleeper at x = %g m has ballast_gap = %g m, a unilateral "
                       "ballast contact: it is not linear, so the frequency-domain solver has no "
                       "model of it; run the layout in the time domain (wr_stretch, wr.simulate), "
                       "or remove that sleeper's ballast for a fully voided sleeper",
                       cfg->gaps ? cfg->gaps[0].x : 0.0, cfg->gaps ? cfg->gaps[0].gap : 0.0);
    if (!wr__finite(cfg->max_element) || cfg->max_element < 0)
        return wr__err(err, WR_EINVAL,
                       "max_element = %g m: must be >= 0 (0 = automatic) and finite",
                       cfg->max_element);
    if (cfg->max_sources > MAX_SOURCES)
        return wr__err(err, WR_EINVAL, "max_sources = %zu: must be <= %d (0 = %d)",
                       cfg->max_sources, MAX_SOURCES, DEFAULT_MAX_SOURCES);
    na = cfg->n_attachments;
    if (na > 0 && !cfg->attachments)
        return wr__err(err, WR_EINVAL, "attachments is NULL with n_attachments = %zu", na);
    if (na > (size_t)MAX_NODES)
        return wr__err(err, WR_ENOMEM, "n_attachments = %zu: more than %d", na, MAX_NODES);
    for (i = 0; i < na; i++)
        if ((st = check_attachment(&cfg->attachments[i], i, cfg, err)))
            return st;
    return WR_OK;
}

/* Stretch, rail and mesh scalars from the (checked) configuration. */
static void set_scalars(wr_finite *f, const wr_finite_config *cfg)
{
    double length = cfg->x_end - cfg->x_start;
    f->rail = cfg->rail;
    f->x0 = cfg->x_start;
    f->x1 = cfg->x_end;
    f->B = cfg->rail.E * cfg->rail.second_moment;
    f->h = cfg->max_element > 0 ? cfg->max_element : auto_element(&cfg->rail);
    if (f->h > length)
        f->h = length;
    f->min_gap = GAP_FRACTION * f->h;
    f->max_src = cfg->max_sources ? cfg->max_sources : DEFAULT_MAX_SOURCES;
}

static int setup_ends(wr_finite *f, const wr_finite_config *cfg, wr_error *err)
{
    int st, side;
    for (side = 0; side < 2; side++)
        if ((st = setup_end(f, side, side == LEFT ? &cfg->left : &cfg->right, err)))
            return st;
    return WR_OK;
}

/* The sparse matrix's pattern and KLU's symbolic analysis. */
static int create_matrix(wr_finite *f, wr_error *err)
{
    wr_error e2;
    memset(&e2, 0, sizeof e2);
    f->sp = wr__sparse_create(f->n_nodes, &e2);
    if (!f->sp)
        return wr__err(err, e2.status ? e2.status : WR_ENOMEM, "%s", e2.message);
    return WR_OK;
}

wr_finite *wr_finite_create(const wr_finite_config *cfg, wr_error *err)
{
    wr_finite *f;
    int st;
    if (check_config(cfg, err))
        return NULL;
    f = calloc(1, sizeof *f);
    if (!f) {
        wr__err(err, WR_ENOMEM, "out of memory allocating a finite track");
        return NULL;
    }
    set_scalars(f, cfg);
    if ((st = setup_ends(f, cfg, err)) || (st = wr__finite_place_attachments(f, cfg, err)) ||
        (st = wr__finite_build_nodes(f, err)) || (st = wr__finite_element_lengths(f, err)) ||
        (st = constrain_ends(f)) || (st = allocate_solves(f, err)) ||
        (st = create_matrix(f, err)))
        return fail(f, err, st, NULL);
    /* A first numeric factorisation at a typical frequency allocates KLU's
     * factors now, so that set_omega normally only refactorises.  Failure is
     * harmless (set_omega then factorises afresh). */
    (void)wr_finite_set_omega(f, WARMUP_OMEGA);
    f->have_omega = 0;
    f->errmsg[0] = 0;
    wr__err(err, WR_OK, "%s", "");
    return f;
}

void wr_finite_destroy(wr_finite *f)
{
    int side;
    if (!f)
        return;
    wr__sparse_destroy(f->sp);
    for (side = 0; side < 2; side++) {
        wr_periodic_destroy(f->end[side].per);
        wr_track_destroy(f->end[side].track);
    }
    if (f->att) {
        size_t i;
        for (i = 0; i < f->n_att; i++)
            wr__attachment_free_table(&f->att[i]);
    }
    free(f->att);
    free(f->att_node);
    free(f->katt);
    free(f->xn);
    free(f->len);
    free(f->el_len);
    free(f->Kel);
    free(f->rhs);
    free(f->src);
    free(f);
}

const char *wr_finite_errmsg(const wr_finite *f) { return f ? f->errmsg : ""; }

size_t wr_finite_attachment_count(const wr_finite *f) { return f ? f->n_att : 0; }

int wr_finite_get_attachment(const wr_finite *f, size_t i, wr_attachment *out)
{
    if (!f || !out || i >= f->n_att)
        return WR_EINVAL;
    *out = f->att[i];
    return WR_OK;
}

void wr_finite_get_info(const wr_finite *f, wr_finite_info *info)
{
    if (!info)
        return;
    if (!f) {
        memset(info, 0, sizeof *info);
        return;
    }
    info->n_nodes = f->n_nodes;
    info->n_dof = (size_t)f->n;
    info->nnz = f->sp ? wr__sparse_nnz(f->sp) : 0;
    info->n_lengths = f->n_len;
    info->max_element = f->L0;
    info->min_gap = f->min_gap;
    if (f->sp)
        wr__sparse_stats(f->sp, &info->n_factor, &info->n_refactor, &info->rcond);
}

size_t wr_finite_get_nodes(const wr_finite *f, size_t n, double *x)
{
    size_t i;
    if (!f)
        return 0;
    for (i = 0; x && i < n && i < f->n_nodes; i++)
        x[i] = f->xn[i];
    return f->n_nodes;
}

/* ------------------------------------------------------------ per frequency */

static int end_stiffness(wr_finite *f, int side)
{
    end_data *d = &f->end[side];
    wr_cplx lam[4], u[4][4], Uu[4], Ut[4], Ui[4], Y[4];
    double sc[4];
    int st, j0 = side == RIGHT ? 0 : 2, i, j;
    memset(d->K, 0, sizeof d->K);
    if (d->kind != WR_END_PERIODIC)
        return WR_OK;
    if ((st = wr_periodic_set_omega(d->per, f->omega)))
        return wr__msg(f->errmsg, st, "%s end: %s", side_name(side), wr_periodic_errmsg(d->per));
    if ((st = wr__periodic_waves(d->per, lam, u)))
        return wr__msg(f->errmsg, WR_EINTERNAL, "%s end: Bloch waves unavailable",
                       side_name(side));
    sc[0] = 1.0 / f->L0;
    sc[1] = 1.0;
    sc[2] = f->L0 * f->L0 / f->B;
    sc[3] = f->L0 / f->B;
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++) {
            Uu[2 * i + j] = u[j0 + j][i] * sc[i];
            Ut[2 * i + j] = u[j0 + j][i + 2] * sc[i + 2];
        }
    if (wr__mat2_inv(Uu, Ui))
        return wr__msg(f->errmsg, WR_ESINGULAR,
                       "%s end: the decaying waves of the end track cannot match (w, theta) at "
                       "omega = %g rad/s", side_name(side), f->omega);
    for (i = 0; i < 2; i++)
        for (j = 0; j < 2; j++)
            Y[2 * i + j] = Ut[2 * i] * Ui[j] + Ut[2 * i + 1] * Ui[2 + j];
    Y[1] = Y[2] = 0.5 * (Y[1] + Y[2]); /* reciprocity */
    for (i = 0; i < 4; i++)
        d->K[i] = side == RIGHT ? -Y[i] : Y[i];
    return WR_OK;
}

/* The global matrix at the current omega: elements, attachments, ends,
 * constraints. */
static void assemble(wr_finite *f)
{
    size_t e, i;
    int r, c, k, q;
    wr__sparse_zero(f->sp);
    for (e = 0; e + 1 < f->n_nodes; e++)
        wr__sparse_add_element(f->sp, (int)(2 * e), f->Kel + 16 * f->el_len[e]);
    for (i = 0; i < f->n_att; i++) {
        int d = (int)(2 * f->att_node[i]);
        wr__sparse_add(f->sp, d, d, f->katt[i]);
    }
    for (k = 0; k < 2; k++) {
        int o = k == LEFT ? 0 : f->n - 2;
        for (r = 0; r < 2; r++)
            for (c = 0; c < 2; c++)
                wr__sparse_add(f->sp, o + r, o + c, f->end[k].K[2 * r + c]);
    }
    for (q = 0; q < f->n_fixed; q++)
        wr__sparse_fix(f->sp, f->fixed[q]);
}

int wr_finite_set_omega(wr_finite *f, double omega)
{
    double kd;
    size_t i;
    int st, side;
    if (!f)
        return WR_EINVAL;
    f->have_omega = 0;
    if (!wr__finite(omega) || fabs(omega) > WR_OMEGA_MAX)
        return wr__msg(f->errmsg, WR_EINVAL,
                       "omega = %g rad/s: must be finite and within +-%g rad/s (WR_OMEGA_MAX)",
                       omega, WR_OMEGA_MAX);
    f->omega = omega;
    wr__dsm_init(&f->dsm, &f->rail, omega, f->L0);
    kd = wr__dsm_decay(&f->dsm) * f->L0;
    if (!(kd <= KD_MAX))
        return wr__msg(f->errmsg, WR_EINVAL,
                       "omega = %g rad/s is too high for elements of %g m (|Re k| d = %.3g > %g): "
                       "lower max_element", omega, f->L0, kd, KD_MAX);
    for (i = 0; i < f->n_len; i++)
        if (wr__dsm_element(&f->dsm, f->len[i], f->Kel + 16 * i))
            return wr__msg(f->errmsg, WR_ESINGULAR,
                           "an element of %g m is at a clamped-clamped natural frequency at "
                           "omega = %g rad/s (give the rail a loss factor, or change max_element)",
                           f->len[i], omega);
    for (i = 0; i < f->n_att; i++) {
        wr_cplx K = wr__attachment_stiffness(&f->att[i], omega);
        if (!isfinite(creal(K)) || !isfinite(cimag(K)))
            return wr__msg(f->errmsg, WR_ESINGULAR,
                           "attachment %zu (x = %g m) is exactly at resonance at omega = %g "
                           "rad/s (give it a loss factor)", i, f->att[i].x, omega);
        f->katt[i] = K * (f->L0 * f->L0 * f->L0 / f->B);
    }
    for (side = 0; side < 2; side++)
        if ((st = end_stiffness(f, side)))
            return st;
    assemble(f);
    if ((st = wr__sparse_factor(f->sp, f->omega, f->errmsg)))
        return st;
    f->have_omega = 1;
    f->errmsg[0] = 0;
    return WR_OK;
}

/* ------------------------------------------------------------ solves */

static int check_points(wr_finite *f, size_t n, const double *x, const char *name)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!wr__finite(x[i]) || x[i] < f->x0 || x[i] > f->x1)
            return wr__msg(f->errmsg, WR_EINVAL,
                           "%s[%zu] = %.17g m: outside the stretch [%.17g, %.17g] m", name, i,
                           x[i], f->x0, f->x1);
    return WR_OK;
}

/* Solve for the sources f->src[0..nb-1].xi; solutions in f->rhs. */
static int solve_batch(wr_finite *f, size_t nb)
{
    size_t b, i;
    int q;
    for (b = 0; b < nb; b++) {
        source *s = &f->src[b];
        wr_cplx *col = f->rhs + (size_t)f->n * b;
        size_t node, e = wr__finite_locate(f, s->xi, &node);
        memset(col, 0, (size_t)f->n * sizeof *col);
        if (node != NONE) {
            s->el = NONE;
            col[2 * node] = 1.0;
        } else {
            double d = f->len[f->el_len[e]];
            s->el = e;
            s->s = s->xi - f->xn[e];
            if (s->s > d)
                s->s = d;
            if (wr__dsm_clamped(&f->dsm, d, s->s, s->ta, s->tb))
                return wr__msg(f->errmsg, WR_EINTERNAL,
                               "fixed-end forces not finite at xi = %g m, omega = %g rad/s",
                               s->xi, f->omega);
            col[2 * e] += s->ta[0];
            col[2 * e + 1] += s->ta[1];
            col[2 * e + 2] -= s->tb[0];
            col[2 * e + 3] -= s->tb[1];
        }
        for (q = 0; q < f->n_fixed; q++)
            col[f->fixed[q]] = 0;
    }
    if (wr__sparse_solve(f->sp, (int)nb, f->rhs, f->errmsg))
        return WR_EINTERNAL;
    for (i = 0; i < (size_t)f->n * nb; i++)
        if (!isfinite(creal(f->rhs[i])) || !isfinite(cimag(f->rhs[i])))
            return wr__msg(f->errmsg, WR_EINTERNAL,
                           "non-finite solution at omega = %g rad/s", f->omega);
    return WR_OK;
}

/* Scaled (w/L0, theta) at x for the solved source b. */
static void eval_point(const wr_finite *f, size_t b, double x, wr_cplx out[2])
{
    const wr_cplx *u = f->rhs + (size_t)f->n * b;
    const source *s = &f->src[b];
    size_t node, e = wr__finite_locate(f, x, &node);
    if (node != NONE) {
        out[0] = u[2 * node];
        out[1] = u[2 * node + 1];
        return;
    }
    {
        const wr_cplx *K = f->Kel + 16 * f->el_len[e], *ue = u + 2 * e;
        double sa = x - f->xn[e], sb = f->xn[e + 1] - x;
        wr_cplx y[4], part[2];
        int r;
        if (sa <= sb) {
            y[0] = ue[0];
            y[1] = ue[1];
            for (r = 0; r < 2; r++)
                y[2 + r] = -(K[4 * r] * ue[0] + K[4 * r + 1] * ue[1] + K[4 * r + 2] * ue[2] +
                             K[4 * r + 3] * ue[3]);
            wr__dsm_state(&f->dsm, sa, y, out);
        } else {
            y[0] = ue[2];
            y[1] = ue[3];
            for (r = 2; r < 4; r++)
                y[r] = K[4 * r] * ue[0] + K[4 * r + 1] * ue[1] + K[4 * r + 2] * ue[2] +
                       K[4 * r + 3] * ue[3];
            wr__dsm_state(&f->dsm, -sb, y, out);
        }
        if (s->el == e) {
            /* fixed-end (particular) solution of the loaded element */
            y[0] = y[1] = 0;
            if (x <= s->xi) {
                y[2] = s->ta[0];
                y[3] = s->ta[1];
                wr__dsm_state(&f->dsm, sa, y, part);
            } else {
                y[2] = s->tb[0];
                y[3] = s->tb[1];
                wr__dsm_state(&f->dsm, -sb, y, part);
            }
            out[0] += part[0];
            out[1] += part[1];
        }
    }
}

static void put(const wr_finite *f, const wr_cplx v[2], double *w, double *theta, size_t o)
{
    double gw = f->L0 * f->L0 * f->L0 / f->B, gt = f->L0 * f->L0 / f->B;
    w[2 * o] = creal(v[0]) * gw;
    w[2 * o + 1] = cimag(v[0]) * gw;
    if (theta) {
        theta[2 * o] = creal(v[1]) * gt;
        theta[2 * o + 1] = cimag(v[1]) * gt;
    }
}

int wr_finite_solve(wr_finite *f, size_t ns, const double *xi, size_t nr, const double *x,
                    double *w, double *theta)
{
    size_t s0, b, r;
    int st;
    if (!f)
        return WR_EINVAL;
    if (!f->have_omega)
        return wr__msg(f->errmsg, WR_ENOTREADY, "solve before a successful set_omega");
    if ((ns > 0 && !xi) || (nr > 0 && !x) || (ns > 0 && nr > 0 && !w))
        return wr__msg(f->errmsg, WR_EINVAL, "xi, x or w is NULL");
    if ((st = check_points(f, ns, xi, "xi")) || (st = check_points(f, nr, x, "x")))
        return st;
    for (s0 = 0; s0 < ns; s0 += f->max_src) {
        size_t nb = ns - s0 < f->max_src ? ns - s0 : f->max_src;
        for (b = 0; b < nb; b++)
            f->src[b].xi = xi[s0 + b];
        if ((st = solve_batch(f, nb)))
            return st;
        for (b = 0; b < nb; b++)
            for (r = 0; r < nr; r++) {
                wr_cplx v[2];
                eval_point(f, b, x[r], v);
                put(f, v, w, theta, (s0 + b) * nr + r);
            }
    }
    return WR_OK;
}

int wr_finite_receptance(wr_finite *f, size_t nf, const double *omega, size_t np,
                         const double *x, const double *xi, double *out, double *theta)
{
    size_t k, j, j1, j2, nb, b;
    int st;
    if (!f)
        return WR_EINVAL;
    if ((nf > 0 && !omega) || (np > 0 && (!x || !xi || !out)))
        return wr__msg(f->errmsg, WR_EINVAL, "a required array is NULL");
    if ((st = check_points(f, np, xi, "xi")) || (st = check_points(f, np, x, "x")))
        return st;
    for (k = 0; k < nf; k++) {
        if ((st = wr_finite_set_omega(f, omega[k])))
            return st;
        for (j = 0; j < np; j = j1) {
            /* a batch: up to max_src distinct consecutive sources */
            nb = 0;
            for (j1 = j; j1 < np; j1++) {
                if (nb > 0 && xi[j1] == f->src[nb - 1].xi)
                    continue;
                if (nb == f->max_src)
                    break;
                f->src[nb++].xi = xi[j1];
            }
            if ((st = solve_batch(f, nb)))
                return st;
            for (j2 = j, b = 0; j2 < j1; j2++) {
                wr_cplx v[2];
                if (j2 > j && xi[j2] != xi[j2 - 1])
                    b++;
                eval_point(f, b, x[j2], v);
                put(f, v, out, theta, k * np + j2);
            }
        }
    }
    return WR_OK;
}

int wr_finite_attachment_response(wr_finite *f, double xi, double *rail, double *mass1,
                                  double *mass2)
{
    size_t i;
    int st;
    double g;
    if (!f)
        return WR_EINVAL;
    if (!f->have_omega)
        return wr__msg(f->errmsg, WR_ENOTREADY, "attachment_response before set_omega");
    if (f->n_att > 0 && !rail)
        return wr__msg(f->errmsg, WR_EINVAL, "rail is NULL");
    if ((st = check_points(f, 1, &xi, "xi")))
        return st;
    f->src[0].xi = xi;
    if ((st = solve_batch(f, 1)))
        return st;
    g = f->L0 * f->L0 * f->L0 / f->B;
    for (i = 0; i < f->n_att; i++) {
        const wr_attachment *a = &f->att[i];
        wr_cplx w = f->rhs[2 * f->att_node[i]] * g, z[2], z1, z2;
        wr__attachment_masses(a, f->omega, w, z);
        z1 = z[0];
        z2 = z[1];
        rail[2 * i] = creal(w);
        rail[2 * i + 1] = cimag(w);
        if (mass1) {
            mass1[2 * i] = creal(z1);
            mass1[2 * i + 1] = cimag(z1);
        }
        if (mass2) {
            mass2[2 * i] = creal(z2);
            mass2[2 * i + 1] = cimag(z2);
        }
    }
    return WR_OK;
}
