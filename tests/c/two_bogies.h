/* two_bogies.h — the matrices of a two-bogie vehicle (four wheels on
 * primary springs and dampers to two frames, bounce and pitch; no car
 * body: each frame carries a dead load so that every wheel's static load
 * is `load`), as wr.Vehicle.two_bogies builds them, for the C tests and
 * the benchmarks. */
#ifndef TWO_BOGIES_H
#define TWO_BOGIES_H

#include <string.h>

#include "wr.h"

#define TB_WHEELS 4
#define TB_DOFS 8 /* 4 wheels, then bounce and pitch of each frame */

typedef struct tb_vehicle {
    double M[TB_DOFS * TB_DOFS], C[TB_DOFS * TB_DOFS], K[TB_DOFS * TB_DOFS], f[TB_DOFS];
    int wd[TB_WHEELS];
    double offset[TB_WHEELS]; /* m: 0 and 2a for the rear frame, then + distance */
    wr_vehicle_config vc;
} tb_vehicle;

/* Wheel mass mw (kg), static load per wheel (N), primary stiffness kp and
 * damping cp per wheel, half wheelbase a and frame centres distance apart
 * (m); frames of 1300 kg and 1050 kg m^2 (half a 2.6 t frame). */
static void tb_build(tb_vehicle *v, double mw, double load, double kp, double cp, double a,
                     double distance)
{
    const int n = TB_DOFS;
    const double mb = 1300.0, jb = 1050.0, g = 9.81;
    int i, r, c, b;
    memset(v, 0, sizeof *v);
    for (i = 0; i < TB_WHEELS; i++) {
        double u[TB_DOFS] = {0};
        b = i / 2;
        v->wd[i] = i;
        v->offset[i] = b * distance + (i % 2) * 2 * a;
        v->M[i * n + i] = mw;
        v->f[i] = mw * g;
        u[i] = 1.0; /* the spring's stretch: wheel down, frame point up */
        u[4 + 2 * b] = -1.0;
        u[5 + 2 * b] = (i % 2) ? -a : a;
        for (r = 0; r < n; r++)
            for (c = 0; c < n; c++) {
                v->K[r * n + c] += kp * u[r] * u[c];
                v->C[r * n + c] += cp * u[r] * u[c];
            }
    }
    for (b = 0; b < 2; b++) {
        v->M[(4 + 2 * b) * n + 4 + 2 * b] = mb;
        v->M[(5 + 2 * b) * n + 5 + 2 * b] = jb;
        v->f[4 + 2 * b] = 2 * (load - mw * g); /* the frame's weight and its dead load */
    }
    v->vc.dofs = n;
    v->vc.wheels = TB_WHEELS;
    v->vc.mass = v->M;
    v->vc.damping = v->C;
    v->vc.stiffness = v->K;
    v->vc.force = v->f;
    v->vc.wheel_dof = v->wd;
}

#endif
