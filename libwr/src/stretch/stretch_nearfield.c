/* stretch_nearfield.c — the part of a wheel's static near-field correction
 * (stretch_step.c) that a short piece of bare rail around the wheel holds:
 * the correction's static compliance P^T C P - S^T C S (P the point force
 * on the element's shape functions, S the spread force) computed on the
 * five elements around the wheel, clamped at both ends, instead of on the
 * whole supported stretch.  That part is the rail's shear kink under the
 * force as the spread samples it, which the rail has at every frequency;
 * what the whole stretch adds to it comes from the curvature of the
 * supported rail's static deflection, which the rail's dynamic deflection
 * does not have at kilohertz frequencies (docs/stretch_validation.md,
 * section 5). */
#include <math.h>
#include <string.h>

#include "stretch/stretch_internal.h"
#include "vehicle/vehicle.h"

#define PATCH_NODES 6 /* nodes e-2 .. e+3 */
#define PATCH_DOFS (2 * PATCH_NODES)

/* The patch's stiffness (dofs w, theta of each node, element by element). */
static void patch_stiffness(const wr_stretch *s, size_t a, size_t b, double *K)
{
    size_t m = 2 * (b - a + 1), e;
    int r, c;
    memset(K, 0, m * m * sizeof *K);
    for (e = a; e < b; e++) {
        double Ke[16];
        size_t o = 2 * (e - a);
        wr__stretch_element_stiffness(s, e, Ke);
        for (r = 0; r < 4; r++)
            for (c = 0; c < 4; c++)
                K[(o + (size_t)r) * m + o + (size_t)c] += Ke[4 * r + c];
    }
}

int wr__stretch_patch_block(const wr_stretch *s, size_t e, double C6[36])
{
    double K[PATCH_DOFS * PATCH_DOFS], A[PATCH_DOFS * PATCH_DOFS], x[6 * PATCH_DOFS];
    int free_dof[PATCH_DOFS], loc[6], piv[PATCH_DOFS], nf = 0, i, j;
    size_t a = e >= 2 ? e - 2 : 0, b = e + 3 < s->n_nodes ? e + 3 : s->n_nodes - 1, m, d;
    size_t want[6];
    if (e < 1 || e + 2 >= s->n_nodes || (e < 2 && e + 3 >= s->n_nodes))
        return -1; /* no node beyond the spread's at either end to clamp */
    m = 2 * (b - a + 1);
    patch_stiffness(s, a, b, K);
    /* clamp the end nodes outside the spread's nodes e-1 .. e+2 */
    for (d = 0; d < m; d++) {
        size_t node = a + d / 2;
        if (!((node == e - 2 && a == e - 2) || (node == e + 3 && b == e + 3)))
            free_dof[nf++] = (int)d;
    }
    /* the six dofs of the correction: w(e-1), w(e), theta(e), w(e+1),
     * theta(e+1), w(e+2) */
    want[0] = 2 * (e - 1 - a), want[1] = 2 * (e - a), want[2] = 2 * (e - a) + 1;
    want[3] = 2 * (e + 1 - a), want[4] = 2 * (e + 1 - a) + 1, want[5] = 2 * (e + 2 - a);
    for (j = 0; j < 6; j++)
        for (loc[j] = -1, i = 0; i < nf; i++)
            if ((size_t)free_dof[i] == want[j])
                loc[j] = i;
    for (i = 0; i < nf; i++)
        for (j = 0; j < nf; j++)
            A[i * nf + j] = K[(size_t)free_dof[i] * m + (size_t)free_dof[j]];
    memset(x, 0, 6 * (size_t)nf * sizeof *x);
    for (j = 0; j < 6; j++)
        x[6 * loc[j] + j] = 1.0;
    if (wr__lu_solve(nf, A, 6, x, piv))
        return -1;
    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++)
            C6[6 * i + j] = x[6 * loc[i] + j];
    return 0;
}

/* The rest of the correction is the spread's sampling of the supported
 * rail's static curvature under the wheel; the rail's deflection keeps
 * that shape while its supports hold it, up to about the rail-on-support
 * resonance, above which the rail bends on its own (its bending wavenumber
 * grows past the static decay rate).  So the rest acts through the
 * contact force low-passed at that resonance, sqrt(k / (rho A)), k the
 * unrelaxed stiffness per metre of the springs on the rail (static plus
 * every Maxwell branch) along the layout's stretch: one pole, by the
 * trapezoidal rule as the Newmark step integrates everything else. */
void wr__stretch_nearfield_setup(wr_stretch *s)
{
    const wr_rail *r = &s->rails[0];
    double k = 0, len = s->cfg.layout.x_end - s->cfg.layout.x_start, q;
    size_t i;
    int j;
    for (i = 0; i < s->n_spr; i++) {
        const st_spring *sp = &s->spr[i];
        double x;
        if (sp->a >= 2 * (int)s->n_nodes || sp->a % 2)
            continue; /* not on a rail node's w */
        x = s->xn[sp->a / 2];
        if (x < s->cfg.layout.x_start || x > s->cfg.layout.x_end)
            continue;
        k += sp->k;
        for (j = sp->b0; j < sp->b0 + sp->nb; j++)
            k += s->br[j].k;
    }
    s->ql_on = len > 0 && k > 0 && r->rho * r->area > 0;
    s->ql_a = s->ql_b = 0;
    if (!s->ql_on)
        return;
    q = 0.5 * s->cfg.dt * sqrt(k / len / (r->rho * r->area));
    s->ql_a = (1.0 - q) / (1.0 + q);
    s->ql_b = q / (1.0 + q);
}
