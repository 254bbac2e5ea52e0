/* train_limit.c — the step limit of the N-wheel stepper (wr_train.h, "Step
 * limit"). */
#include <math.h>
#include <stdlib.h>

#include "stepper/train_internal.h"
#include "vehicle/vehicle.h"

#define DT_MARGIN 0.8 /* wr_contact.h's margin on dt */

/* The step limit (wr_train.h) from the built stepper. */
int wr__train_dt_limit(const wr_train *t, const wr_kernel_set *set, double *dt_max, wr_error *err)
{
    int N = t->N, P = t->P, i, j, p;
    double *W = malloc(sizeof(double) * N * N), *mass = malloc(sizeof(double) * N), lim = HUGE_VAL;
    if (!W || !mass) {
        free(W);
        free(mass);
        return wr__err(err, WR_ENOMEM, "out of memory");
    }
    if (t->veh.ops->nyquist(t->veh.content, W, mass)) {
        free(W);
        free(mass);
        return wr__err(err, WR_ESINGULAR, "vehicle: a mode at exactly the Nyquist frequency (no "
                       "damping): the step limit is undefined; change the step");
    }
    for (i = 0; i < N; i++) {
        double kH = 1.5 * pow(t->hertz[i], 2.0 / 3.0) * cbrt(t->Q0[i]), knii = 0, off = 0, C, e, meff;
        for (j = 0; j < N; j++) {
            int f, L, k;
            const double *T = wr_kernel_set_table(set, i, j, &f, &L);
            double mx = 0, mn = 0;
            for (p = 0; p < P; p++) {
                double sum = 0;
                /* (-1) x is -x exactly, and sum + (-x) is sum - x: the
                 * alternating sum without a multiply or a modulo */
                for (k = 0; k < L; k++)
                    sum = ((f + k) & 1) ? sum - T[(size_t)p * L + k] : sum + T[(size_t)p * L + k];
                mx = fmax(mx, fabs(sum));
                mn = fmin(mn, sum);
            }
            if (i == j)
                knii = mn;
            else
                off += mx + fabs(W[i * N + j]);
        }
        if (!(kH > 0))
            continue; /* no load: no Hertz spring */
        C = 1.0 / kH + knii;
        e = -W[i * N + i] + off;
        if (!(C > 0)) {
            lim = 0;
            break;
        }
        if (!(e > 0))
            continue;
        /* W is mass-like at the Nyquist frequency, e ~ dt^2 / (12 m_eff) */
        meff = (mass[i] > 0 && off == 0) ? mass[i] : t->dt * t->dt / (12.0 * e);
        lim = fmin(lim, DT_MARGIN * sqrt(12.0 * meff * C));
    }
    free(W);
    free(mass);
    *dt_max = lim;
    return WR_OK;
}
