/* train_limit.c — the step limit of the N-wheel stepper (wr_train.h, "Step
 * limit"). */
#include <math.h>
#include <stdlib.h>

#include "train_internal.h"
#include "vehicle.h"

#define DT_MARGIN 0.8 /* wr_contact.h's margin on dt */

/* Nyquist response W (N x N) of the discrete vehicle, z = -W q at zeta = -1
 * (rigid: -dt^2 / (12 M)).  Needs Phi, Gd, G1 (general) or h6 (rigid). */
static int nyquist_vehicle(const wr_train *t, double *W)
{
    int N = t->N, n = t->n, m = 2 * n, i, j, st = 0;
    double *IP, *R;
    int *piv;
    if (t->rigid) {
        for (i = 0; i < N; i++)
            for (j = 0; j < N; j++)
                W[i * N + j] = i == j ? -0.5 * t->h6[t->wd[i]] : 0.0; /* -dt^2/(12 M) */
        return 0;
    }
    IP = malloc(sizeof(double) * m * m);
    R = malloc(sizeof(double) * m * N);
    piv = malloc(sizeof(int) * m);
    if (!IP || !R || !piv)
        st = -1;
    else {
        /* (I + Phi) Y = (2 G1 - G0) E = (G1 - Gd) E, W = Y at the wheel rows */
        for (i = 0; i < m * m; i++)
            IP[i] = t->Phi[i] + (i / m == i % m);
        for (i = 0; i < m; i++)
            for (j = 0; j < N; j++)
                R[i * N + j] = t->G1[i * n + t->wd[j]] - t->Gd[i * n + t->wd[j]];
        st = wr__lu_solve(m, IP, N, R, piv);
        if (!st)
            for (i = 0; i < N; i++)
                for (j = 0; j < N; j++)
                    W[i * N + j] = R[t->wd[i] * N + j];
    }
    free(IP);
    free(R);
    free(piv);
    return st;
}

/* The step limit (wr_train.h) from the built stepper. */
int wr__train_dt_limit(const wr_train *t, const wr_vehicle_config *v, const wr_kernel_set *set,
                    double *dt_max, wr_error *err)
{
    int N = t->N, P = t->P, i, j, p;
    double *W = malloc(sizeof(double) * N * N), lim = HUGE_VAL;
    if (!W)
        return wr__err(err, WR_ENOMEM, "out of memory");
    if (nyquist_vehicle(t, W)) {
        free(W);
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
                for (k = 0; k < L; k++)
                    sum += ((f + k) % 2 ? -1.0 : 1.0) * T[(size_t)p * L + k];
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
        meff = (t->rigid && off == 0) ? v->mass[(size_t)t->wd[i] * t->n + t->wd[i]]
                                      : t->dt * t->dt / (12.0 * e);
        lim = fmin(lim, DT_MARGIN * sqrt(12.0 * meff * C));
    }
    free(W);
    *dt_max = lim;
    return WR_OK;
}
