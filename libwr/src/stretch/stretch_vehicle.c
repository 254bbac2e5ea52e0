/* stretch_vehicle.c — a vehicle above the stretch's wheels through the
 * vehicle interface (wr_vehicle_ops, wr_train.h): each step the vehicle
 * predicts its wheels' displacements with zero contact force at the
 * step's end, zhat, and its instantaneous compliance H (z = zhat - H Q),
 * which replace the rigid wheels' Newmark prediction z = zhat_r -
 * dt^2/(4 m) Q in the contact equations delta = A - B Q; once the step's
 * forces are solved the vehicle stages, and then keeps, its step end. */
#include <math.h>
#include <string.h>

#include "stretch/stretch_internal.h"

int wr__stretch_vehicle_setup(wr_stretch *s, wr_error *err)
{
    const wr_vehicle_model *v = s->cfg.vehicle;
    double z[WR_STRETCH_MAX_WHEELS] = {0}, Q[WR_STRETCH_MAX_WHEELS] = {0};
    double res[WR_STRETCH_MAX_WHEELS], J[WR_STRETCH_MAX_WHEELS * WR_STRETCH_MAX_WHEELS];
    int i, st;
    if (!v)
        return WR_OK;
    if (!v->ops || !v->ops->predict || !v->ops->correct || !v->ops->commit || !v->ops->start ||
        !v->ops->statics || v->wheels != s->nw || !(fabs(v->dt - s->cfg.dt) <= 1e-12 * s->cfg.dt))
        return wr__err(err, WR_EINVAL,
                       "vehicle: %d wheels at dt = %g s, operations %s: the stretch needs "
                       "n_wheels = %d wheels at dt = %g s and every operation", v->wheels,
                       v->dt, v->ops ? "given" : "missing", s->nw, s->cfg.dt);
    /* its wheels held at z = 0: res = Q - Q_v(0), so Q_v(0) = -res at Q = 0 */
    if ((st = v->ops->statics(v->content, z, Q, res, J)) < 0)
        return wr__err(err, st, "vehicle: no static equilibrium (a dof not held by springs)");
    for (i = 0; i < s->nw; i++) {
        if (!(-res[i] >= 0) || -res[i] > WR_LOAD_MAX)
            return wr__err(err, WR_EINVAL, "vehicle: wheel %d's static load %g N: must be in "
                           "[0, %g]", i, -res[i], WR_LOAD_MAX);
        s->w[i].p.load = -res[i];
    }
    return WR_OK;
}

int wr__stretch_vehicle_start(wr_stretch *s, wr_error *err)
{
    const wr_vehicle_model *v = s->cfg.vehicle;
    double z[WR_STRETCH_MAX_WHEELS], Q[WR_STRETCH_MAX_WHEELS];
    int i, st;
    if (!v)
        return WR_OK;
    for (i = 0; i < s->nw; i++) {
        z[i] = s->cfg.start == WR_START_STATIC ? s->w[i].z : 0.0;
        Q[i] = s->w[i].Q;
    }
    if ((st = v->ops->start(v->content, s->cfg.start == WR_START_STATIC, z, Q)) != 0)
        return wr__err(err, WR_EINTERNAL, "vehicle: its start is not finite (dof %d)", st - 1);
    v->ops->commit(v->content); /* start only stages */
    return WR_OK;
}

int wr__stretch_vehicle_predict(wr_stretch *s, double *A, double B[][WR_STRETCH_MAX_WHEELS],
                                double *zhat)
{
    const wr_vehicle_model *v = s->cfg.vehicle;
    double zv[WR_STRETCH_MAX_WHEELS], H[WR_STRETCH_MAX_WHEELS * WR_STRETCH_MAX_WHEELS];
    double dt = s->cfg.dt;
    int i, j;
    if (v->ops->predict(v->content, zv, H))
        return -1;
    for (i = 0; i < s->nw; i++) {
        A[i] += zv[i] - zhat[i];
        zhat[i] = zv[i];
        for (j = 0; j < s->nw; j++)
            B[i][j] += H[i * s->nw + j];
        B[i][i] -= dt * dt / (4.0 * s->w[i].p.mass);
    }
    return 0;
}

int wr__stretch_vehicle_correct(wr_stretch *s, const double *Q)
{
    const wr_vehicle_model *v = s->cfg.vehicle;
    return v->ops->correct(v->content, Q, s->vz) ? -1 : 0;
}

void wr__stretch_vehicle_commit(wr_stretch *s)
{
    const wr_vehicle_model *v = s->cfg.vehicle;
    int i;
    v->ops->commit(v->content);
    for (i = 0; i < s->nw; i++)
        s->w[i].z = s->vz[i];
}
