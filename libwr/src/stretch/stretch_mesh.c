/* stretch_mesh.c — where things are on the time-domain stretch: the
 * layout's attachments as the frequency-domain finite solver places them
 * (wr_finite_create sorts, snaps and checks them, so one layout means the
 * same in both), the cells of the periodic end tracks filling the
 * absorbing buffers, the rails of the three regions, the nodes (ends,
 * region boundaries, attachments, equal subdivisions of every gap) and
 * the Timoshenko shape functions of w along an element. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "stretch/stretch_internal.h"

#define SAME_NODE 1e-9 /* m: key points closer than this are one node */

static int by_x(const void *pa, const void *pb)
{
    double a = ((const st_att *)pa)->a.x, b = ((const st_att *)pb)->a.x;
    return (a > b) - (a < b);
}

static int by_double(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return (a > b) - (a < b);
}

/* The cells of a periodic end track within the buffer (left: x in
 * [x_start - buffer, x_start), right: [x_end, x_end + buffer]). */
static int add_buffer(wr_stretch *s, const wr_finite_config *lay, int side, size_t *k,
                      int count_only)
{
    const wr_track_config *t = side == 0 ? &lay->left.track : &lay->right.track;
    double L = s->cfg.buffer;
    int m, j;
    for (m = side == 0 ? 1 : 0;; m++) {
        int any = 0;
        for (j = 0; j < t->n_attachments; j++) {
            double x = side == 0 ? lay->x_start - m * t->bay + t->attachments[j].x
                                 : lay->x_end + m * t->bay + t->attachments[j].x;
            if (side == 0 ? (x < lay->x_start - L || x >= lay->x_start)
                          : (x > lay->x_end + L || x < lay->x_end))
                continue;
            any = 1;
            if (!count_only) {
                st_att *a = &s->att[*k];
                a->a = t->attachments[j];
                a->a.x = x;
                a->layout = -1;
                snprintf(a->where, sizeof a->where, "%s.track.attachments[%d]",
                         side == 0 ? "left" : "right", j);
            }
            (*k)++;
        }
        if (m * t->bay > L + t->bay || (!any && t->n_attachments == 0))
            break;
    }
    return WR_OK;
}

int wr__stretch_place(wr_stretch *s, const wr_finite_config *lay, wr_error *err)
{
    wr_error e2;
    wr_finite *f;
    size_t i, nl, k = 0, nb = 0;
    int side;
    memset(&e2, 0, sizeof e2);
    f = wr_finite_create(lay, &e2);
    if (!f)
        return wr__err(err, e2.status ? e2.status : WR_EINVAL, "layout: %s", e2.message);
    nl = wr_finite_attachment_count(f);
    s->x_lo = lay->x_start;
    s->x_hi = lay->x_end;
    for (side = 0; side < 2; side++)
        if ((side == 0 ? lay->left.kind : lay->right.kind) == WR_END_PERIODIC) {
            add_buffer(s, lay, side, &nb, 1);
            if (side == 0)
                s->x_lo -= s->cfg.buffer;
            else
                s->x_hi += s->cfg.buffer;
        }
    s->n_att = nl + nb;
    s->att = calloc(s->n_att ? s->n_att : 1, sizeof *s->att);
    if (!s->att) {
        wr_finite_destroy(f);
        return wr__err(err, WR_ENOMEM, "out of memory placing the attachments");
    }
    for (i = 0; i < nl; i++) {
        wr_finite_get_attachment(f, i, &s->att[k].a);
        s->att[k].a.points = NULL; /* measured tables are refused by the model */
        s->att[k].layout = (int)i;
        snprintf(s->att[k].where, sizeof s->att[k].where, "attachments[%zu] (x = %.6g m)", i,
                 s->att[k].a.x);
        if (s->att[k].a.kind == WR_ATTACH_MEASURED) {
            wr_finite_destroy(f);
            return wr__err(err, WR_EINVAL,
                           "%s: a measured table has no causal time-domain model; fit a "
                           "prony law to it (fit-damping) and use a spring kind",
                           s->att[k].where);
        }
        k++;
    }
    wr_finite_destroy(f);
    for (side = 0; side < 2; side++)
        if ((side == 0 ? lay->left.kind : lay->right.kind) == WR_END_PERIODIC)
            add_buffer(s, lay, side, &k, 0);
    qsort(s->att, s->n_att, sizeof *s->att, by_x);
    s->rails[0] = lay->rail;
    s->rails[1] = lay->left.kind == WR_END_PERIODIC ? lay->left.track.rail : lay->rail;
    s->rails[2] = lay->right.kind == WR_END_PERIODIC ? lay->right.track.rail : lay->rail;
    s->n_rails = ST_MAX_RAILS;
    return WR_OK;
}

/* The rail region of a point: 1 left buffer, 2 right buffer, 0 stretch. */
static int region(const wr_stretch *s, double x)
{
    if (x < s->cfg.layout.x_start)
        return 1;
    if (x > s->cfg.layout.x_end)
        return 2;
    return 0;
}

/* Sorted, distinct key points: the ends, the region boundaries, the
 * attachments.  Returns their count (in kp, room for n_att + 4). */
static size_t key_points(const wr_stretch *s, double *kp)
{
    size_t n = 0, i, m = 0;
    kp[n++] = s->x_lo;
    kp[n++] = s->x_hi;
    kp[n++] = s->cfg.layout.x_start;
    kp[n++] = s->cfg.layout.x_end;
    for (i = 0; i < s->n_att; i++)
        kp[n++] = s->att[i].a.x;
    qsort(kp, n, sizeof *kp, by_double);
    for (i = 0; i < n; i++)
        if (m == 0 || kp[i] - kp[m - 1] > SAME_NODE)
            kp[m++] = kp[i];
    return m;
}

static double phi_of(const wr_rail *r, double L)
{
    return 12.0 * r->E * r->second_moment / (r->kappa * r->G * r->area * L * L);
}

int wr__stretch_mesh(wr_stretch *s, wr_error *err)
{
    double *kp = malloc((s->n_att + 4) * sizeof *kp);
    size_t nk, i, cnt = 0, total = 1, j, a = 0;
    if (!kp)
        return wr__err(err, WR_ENOMEM, "out of memory building the mesh");
    nk = key_points(s, kp);
    for (i = 0; i + 1 < nk; i++)
        total += (size_t)ceil((kp[i + 1] - kp[i]) / s->h - 1e-9);
    if (total > 4000000) {
        free(kp);
        return wr__err(err, WR_ENOMEM, "the mesh would need %zu nodes (element %g m over %g m)",
                       total, s->h, s->x_hi - s->x_lo);
    }
    s->xn = malloc(total * sizeof *s->xn);
    s->el_rail = malloc(total * sizeof *s->el_rail);
    s->el_phi = malloc(total * sizeof *s->el_phi);
    s->att_node = malloc((s->n_att ? s->n_att : 1) * sizeof *s->att_node);
    if (!s->xn || !s->el_rail || !s->el_phi || !s->att_node) {
        free(kp);
        return wr__err(err, WR_ENOMEM, "out of memory building the mesh");
    }
    s->xn[cnt++] = kp[0];
    for (i = 0; i + 1 < nk; i++) {
        size_t m = (size_t)ceil((kp[i + 1] - kp[i]) / s->h - 1e-9);
        for (j = 1; j <= m; j++)
            s->xn[cnt++] = j == m ? kp[i + 1] : kp[i] + (kp[i + 1] - kp[i]) * (double)j / m;
    }
    free(kp);
    s->n_nodes = cnt;
    for (i = 0; i + 1 < cnt; i++) {
        int g = region(s, 0.5 * (s->xn[i] + s->xn[i + 1]));
        s->el_rail[i] = g;
        if (!s->rail_used[g])
            s->rg_lo[g] = 2 * (int)i;
        s->rg_hi[g] = 2 * (int)i + 4;
        s->rail_used[g] = 1;
        s->el_phi[i] = phi_of(&s->rails[g], s->xn[i + 1] - s->xn[i]);
    }
    for (i = 0; i < s->n_att; i++) {
        while (a + 1 < cnt && fabs(s->xn[a] - s->att[i].a.x) > SAME_NODE)
            a++;
        s->att_node[i] = (int)a;
    }
    return WR_OK;
}

size_t wr__stretch_shape(const wr_stretch *s, double x, size_t hint, double N[4])
{
    size_t e = hint < s->n_nodes - 1 ? hint : 0, lo, hi;
    double L, xi, phi, d;
    if (!(x >= s->xn[e] && x <= s->xn[e + 1])) {
        if (x > s->xn[e + 1] && e + 2 < s->n_nodes && x <= s->xn[e + 2])
            e++;
        else {
            lo = 0;
            hi = s->n_nodes - 1;
            while (hi - lo > 1) {
                size_t mid = lo + (hi - lo) / 2;
                if (s->xn[mid] <= x)
                    lo = mid;
                else
                    hi = mid;
            }
            e = lo;
        }
    }
    L = s->xn[e + 1] - s->xn[e];
    xi = (x - s->xn[e]) / L;
    phi = s->el_phi[e];
    d = 1.0 / (1.0 + phi);
    /* interdependent interpolation of the Timoshenko element (w part) */
    N[0] = d * (2 * xi * xi * xi - 3 * xi * xi - phi * xi + 1 + phi);
    N[1] = d * L * (xi * xi * xi - (2 + 0.5 * phi) * xi * xi + (1 + 0.5 * phi) * xi);
    N[2] = d * (-2 * xi * xi * xi + 3 * xi * xi + phi * xi);
    N[3] = d * L * (xi * xi * xi - (1 - 0.5 * phi) * xi * xi - 0.5 * phi * xi);
    return e;
}

size_t wr__stretch_spread(const wr_stretch *s, double x, size_t hint, double N[4])
{
    double M[4], xi, c;
    size_t e = wr__stretch_shape(s, x, hint + 1, M);
    xi = (x - s->xn[e]) / (s->xn[e + 1] - s->xn[e]);
    c = 1.0 - xi;
    N[0] = c * c * c / 6.0;
    N[1] = (3.0 * xi * xi * xi - 6.0 * xi * xi + 4.0) / 6.0;
    N[2] = (-3.0 * xi * xi * xi + 3.0 * xi * xi + 3.0 * xi + 1.0) / 6.0;
    N[3] = xi * xi * xi / 6.0;
    return e - 1;
}

double wr__stretch_local_compliance(const wr_stretch *s, size_t e, double x)
{
    const wr_rail *r = &s->rails[s->el_rail[e]];
    double L = s->xn[e + 1] - s->xn[e], a = x - s->xn[e], b = L - a, phi = s->el_phi[e];
    double EI = r->E * r->second_moment, S = r->kappa * r->G * r->area, V0, M0;
    if (!(a > 0 && b > 0))
        return 0.0;
    /* the clamped left end's shear force and moment (Timoshenko, unit load at a) */
    V0 = (phi * b * L * L + 3.0 * L * b * b - 2.0 * b * b * b) / (L * L * L * (1.0 + phi));
    M0 = 0.5 * V0 * L - 0.5 * b * b / L;
    return (M0 * a * a / 2.0 - V0 * a * a * a / 6.0) / EI + V0 * a / S;
}
