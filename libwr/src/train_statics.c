/* train_statics.c — the static start: the vehicle's loads on the rail. */
#include <math.h>
#include <stdlib.h>

#include "train_internal.h"
#include "vehicle.h"

/* Static loads Q0 = fc - Kc z(Q0) (wr_train.h, "Static start"), with the
 * condensation x_o = to - To z of the other dofs. */
int wr__train_statics(wr_train *t, const wr_vehicle_config *v, const wr_kernel_set *set, wr_error *err)
{
    int N = t->N, n = t->n, no = n - N, i, j, a, b, it, st = WR_OK, nonzero = 0;
    double *Koo = NULL, *rhs = NULL, *Kc = NULL, *fc = NULL, *S = NULL, *Jm = NULL, *r = NULL;
    int *piv = NULL;
    const double *K = v->stiffness;
#define KK(i, j) (K ? K[(size_t)(i) * n + (j)] : 0.0)
    Kc = calloc((size_t)N * N, sizeof *Kc);
    fc = calloc((size_t)N, sizeof *fc);
    S = calloc((size_t)N * N, sizeof *S);
    Jm = calloc((size_t)N * N, sizeof *Jm);
    r = calloc((size_t)N, sizeof *r);
    piv = calloc((size_t)(n + 1), sizeof *piv);
    if (no > 0) {
        Koo = malloc(sizeof(double) * no * no);
        rhs = malloc(sizeof(double) * no * (N + 1));
    }
    if (!Kc || !fc || !S || !Jm || !r || !piv || (no > 0 && (!Koo || !rhs))) {
        st = wr__err(err, WR_ENOMEM, "out of memory");
        goto done;
    }
    for (a = 0; a < no; a++) {
        for (b = 0; b < no; b++)
            Koo[a * no + b] = KK(t->odof[a], t->odof[b]);
        for (j = 0; j < N; j++)
            rhs[a * (N + 1) + j] = KK(t->odof[a], t->wd[j]);
        rhs[a * (N + 1) + N] = v->force[t->odof[a]];
    }
    if (no > 0) {
        /* positive definite: every other dof held by springs */
        double *tmp = malloc(sizeof(double) * no * no);
        int ok;
        if (!tmp) {
            st = wr__err(err, WR_ENOMEM, "out of memory");
            goto done;
        }
        ok = wr__pos_def(Koo, no, tmp);
        free(tmp);
        if (!ok || wr__lu_solve(no, Koo, N + 1, rhs, piv)) {
            st = wr__err(err, WR_EINVAL, "static start: the vehicle's non-wheel dofs are not all "
                         "held by springs (stiffness K_oo not positive definite); use WR_START_REST");
            goto done;
        }
        for (a = 0; a < no; a++) {
            for (j = 0; j < N; j++)
                t->To[a * N + j] = rhs[a * (N + 1) + j];
            t->to[a] = rhs[a * (N + 1) + N];
        }
    }
    /* Kc = K_ww - K_wo To, fc = f_w - K_wo to */
    for (i = 0; i < N; i++) {
        fc[i] = v->force[t->wd[i]];
        for (a = 0; a < no; a++)
            fc[i] -= KK(t->wd[i], t->odof[a]) * t->to[a];
        for (j = 0; j < N; j++) {
            double k = KK(t->wd[i], t->wd[j]);
            for (a = 0; a < no; a++)
                k -= KK(t->wd[i], t->odof[a]) * t->To[a * N + j];
            Kc[i * N + j] = k;
            nonzero |= (k != 0);
        }
    }
    for (i = 0; i < N; i++)
        t->Q0[i] = fc[i];
    if (nonzero) {
        /* moving static compliances at phase0 */
        for (i = 0; i < N; i++)
            for (j = 0; j < N; j++) {
                int f, L, k;
                const double *T = wr_kernel_set_table(set, i, j, &f, &L);
                double sum = 0;
                for (k = 0; k < L; k++)
                    sum += T[(size_t)t->phase0 * L + k];
                S[i * N + j] = sum;
            }
        for (it = 0; it < 100; it++) {
            double upd = 0, mx = 0;
            for (i = 0; i < N; i++)
                if (!(t->Q0[i] > 0)) {
                    st = wr__err(err, WR_EINVAL, "static start: wheel %d carries no load (%g N): the "
                                 "vehicle lifts it; use WR_START_REST", i, t->Q0[i]);
                    goto done;
                }
            for (i = 0; i < N; i++) {
                double zi = 0;
                for (j = 0; j < N; j++)
                    zi += S[i * N + j] * t->Q0[j];
                r[i] = zi + pow(t->Q0[i] / t->hertz[i], 2.0 / 3.0); /* z_i */
            }
            for (i = 0; i < N; i++) {
                double res = t->Q0[i] - fc[i];
                for (j = 0; j < N; j++)
                    res += Kc[i * N + j] * r[j];
                for (j = 0; j < N; j++) {
                    double dz = 0;
                    int l;
                    for (l = 0; l < N; l++)
                        dz += Kc[i * N + l] * (S[l * N + j] + (l == j ? 2.0 / 3.0 *
                              pow(t->Q0[j] / t->hertz[j], 2.0 / 3.0) / t->Q0[j] : 0.0));
                    Jm[i * N + j] = (i == j) + dz;
                }
                t->dn[i] = -res;
            }
            if (wr__lu_solve(N, Jm, 1, t->dn, piv))
                break;
            for (i = 0; i < N; i++) {
                double qn = t->Q0[i] + t->dn[i];
                if (qn < 0.5 * t->Q0[i]) /* keep the loads positive while converging */
                    qn = 0.5 * t->Q0[i];
                upd = fmax(upd, fabs(qn - t->Q0[i]));
                mx = fmax(mx, fabs(qn));
                t->Q0[i] = qn;
            }
            if (upd <= 1e-13 * mx)
                break;
        }
        if (it == 100) {
            st = wr__err(err, WR_EINTERNAL, "static start: the static loads did not converge");
            goto done;
        }
    }
    for (i = 0; i < N; i++)
        if (!(t->Q0[i] >= 0) || !isfinite(t->Q0[i])) {
            st = wr__err(err, WR_EINVAL, "static start: wheel %d has the static load %g N: the "
                         "vehicle lifts it; use WR_START_REST", i, t->Q0[i]);
            goto done;
        }
done:
#undef KK
    free(Koo);
    free(rhs);
    free(Kc);
    free(fc);
    free(S);
    free(Jm);
    free(r);
    free(piv);
    return st;
}
