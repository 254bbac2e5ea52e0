/* train.c — the N-wheel contact stepper (see wr_train.h); wr_contact
 * (contact.c) is its N = 1 case. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "train.h"
#include "vehicle.h"

#define DT_MARGIN 0.8 /* wr_contact.h's margin on dt */

struct wr_train {
    char errmsg[WR_ERRMSG_SIZE];
    int N, n, P, start, phase0, rigid;
    size_t Lr;          /* ring length: the longest lag + 1 */
    double dt;
    int *wd;            /* [N] wheel dofs */
    int *wheel_of;      /* [n] wheel at a dof, -1 */
    double *hertz;      /* [N] */
    double *f;          /* [n] constant forces */
    double *h6, *hv;    /* [n] rigid: dt^2/(6 M), dt/(2 M) */
    double *Phi, *Gd, *G1; /* general: [2n][2n], G0 - G1 and G1 [2n][n] */
    double *H;          /* [N][N] instantaneous vehicle compliance */
    int *k2, *cnt;      /* [N*N] history lags k2 - cnt + 1 .. k2 */
    double **krev;      /* [N*N] [P][cnt] K_ij[p - shift][k2 - t], shared by the pairs
                           whose tables are row shifts of one another */
    float **krevf;      /* [N*N] the same for the cross pairs (i != j), in single
                           precision: half the bytes streamed per step, and
                           6e-8 relative per entry, far below the lag cut */
    int *shift, *owner; /* [N*N] row shift, 1 if the pair owns its krev */
    double *k0;         /* [P][N][N] lag-0 coefficients */
    double *ring;       /* [N][2 Lr] past forces, each stored twice */
    int blk;            /* visits of a phase per history cycle (1: the plain sum, N = 1) */
    double *pend;       /* [N][blk P] the cycle's later visits: their sums over older forces */
    double *Q0;         /* [N] static loads */
    double *To, *to;    /* statics of the other dofs: x_o = to - To z ([n-N][N], [n-N]) */
    int *odof;          /* [n - N] the other dofs */
    size_t steps, *lost;
    int info;           /* flags of every step: near critical, not passive */
    int seen, excited;  /* flags returned so far; 1 once any roughness was nonzero */
    wr_passivity pas;   /* the tables' passivity (passivity.c) */
    double *y;          /* [2n] x then v */
    double *F;          /* [n] last force u = f - E Q */
    double *delta;      /* [N] last compressions */
    /* scratch (no allocation in the step) */
    double *yh, *h, *A, *B, *J, *dl, *dn, *q, *s, *Qn, *wn, *o, *tr;
    int *piv;
};

/* ------------------------------------------------------------ helpers */

/* sum_{s<m} a[s] b[s] with eight partial sums in a fixed order (as
 * contact.c always did: vectorises without reassociation); `af` instead of
 * `a`: single-precision coefficients, products in double. */
static inline double dot_body(const double *a, const float *af, const double *b, int m)
{
    double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int i = 0, l;
    if (af) {
        for (; i + 8 <= m; i += 8)
            for (l = 0; l < 8; l++)
                acc[l] += (double)af[i + l] * b[i + l];
        for (; i < m; i++)
            acc[0] += (double)af[i] * b[i];
    } else {
        for (; i + 8 <= m; i += 8)
            for (l = 0; l < 8; l++)
                acc[l] += a[i + l] * b[i + l];
        for (; i < m; i++)
            acc[0] += a[i] * b[i];
    }
    return ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
}

/* The single-wheel stepper's sums (bit-identical to its past outputs on
 * every machine: built for the baseline ISA only). */
static double dot1(const double *a, const float *af, const double *b, int m)
{
    return dot_body(a, af, b, m);
}

/* Several wheels: also an AVX2/FMA clone chosen at load time (the last bits
 * may then differ between machines, never between runs on one). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("arch=x86-64-v3", "default")))
#endif
static double dotn(const double *a, const float *af, const double *b, int m)
{
    return dot_body(a, af, b, m);
}

/* Root of delta + BC delta^{3/2} = A in (0, A], A > 0: Newton from `guess`,
 * kept in the bracket by bisection (the single-wheel equation). */
static int hertz_root(double A, double BC, double guess, double *delta)
{
    double lo = 0, hi = A, d = (guess > 0 && guess < A) ? guess : A;
    int it;
    for (it = 0; it < 100; it++) {
        double sq = sqrt(d), g = d + BC * d * sq - A, dg = 1.0 + 1.5 * BC * sq, dn;
        if (g > 0)
            hi = d;
        else
            lo = d;
        dn = d - g / dg;
        if (!(dn > lo && dn < hi))
            dn = 0.5 * (lo + hi);
        if (fabs(dn - d) <= 1e-14 * A) {
            *delta = dn;
            return 0;
        }
        d = dn;
    }
    *delta = d;
    return -1;
}

static double hertz_q(double C, double d) { return d > 0 ? C * d * sqrt(d) : 0.0; }

/* F(delta) = delta + B Q(delta) - A into res; returns sum res^2. */
static double residual(const wr_train *t, const double *d, double *q, double *res)
{
    int N = t->N, i, j;
    double s2 = 0;
    for (j = 0; j < N; j++)
        q[j] = hertz_q(t->hertz[j], d[j]);
    for (i = 0; i < N; i++) {
        double r = d[i] - t->A[i];
        for (j = 0; j < N; j++)
            r += t->B[i * N + j] * q[j];
        res[i] = r;
        s2 += r * r;
    }
    return s2;
}

/* The coupled Hertz equations delta = A - B Q(delta) (wr_train.h):
 * Newton with step halving, then nonlinear Gauss-Seidel.  t->dl holds the
 * guess and receives the root. */
static int coupled_root(wr_train *t)
{
    int N = t->N, i, j, it, h;
    double scale = 0, f2;
    double *d = t->dl, *res = t->dn, *q = t->q, *s = t->s;
    for (i = 0; i < N; i++) {
        scale = fmax(scale, fabs(t->A[i]));
        if (!isfinite(d[i]))
            d[i] = t->A[i];
    }
    if (!(scale > 0))
        scale = 1e-300;
    f2 = residual(t, d, q, res);
    for (it = 0; it < 100; it++) {
        double lam = 1, fn = 0, upd = 0;
        for (i = 0; i < N; i++) {
            for (j = 0; j < N; j++) {
                double dq = d[j] > 0 ? 1.5 * t->hertz[j] * sqrt(d[j]) : 0.0;
                t->J[i * N + j] = (i == j) + t->B[i * N + j] * dq;
            }
            s[i] = -res[i];
        }
        if (wr__lu_solve(N, t->J, 1, s, t->piv))
            break;
        for (h = 0; h < 40; h++) {
            for (i = 0; i < N; i++)
                t->tr[i] = d[i] + lam * s[i];
            fn = residual(t, t->tr, q, t->wn);
            if (fn < f2 || fn == 0)
                break;
            lam *= 0.5;
        }
        for (i = 0; i < N; i++) {
            upd = fmax(upd, fabs(t->tr[i] - d[i]));
            d[i] = t->tr[i];
            res[i] = t->wn[i];
        }
        f2 = fn;
        if (upd <= 1e-14 * scale || f2 == 0)
            return 0;
        if (h == 40)
            break; /* no descent: try Gauss-Seidel */
    }
    /* Gauss-Seidel: each wheel's scalar equation with the others fixed */
    for (it = 0; it < 1000; it++) {
        double upd = 0;
        for (i = 0; i < N; i++) {
            double a = t->A[i], di;
            for (j = 0; j < N; j++)
                if (j != i)
                    a -= t->B[i * N + j] * hertz_q(t->hertz[j], d[j]);
            if (a > 0) {
                if (hertz_root(a, t->B[i * N + i] * t->hertz[i], d[i], &di))
                    return -1;
            } else
                di = a;
            upd = fmax(upd, fabs(di - d[i]));
            d[i] = di;
        }
        if (upd <= 1e-14 * scale)
            return 0;
    }
    return -1;
}

/* ------------------------------------------------------------ history sums */

/* Each step reads one row of every pair's table, and a row comes back only
 * P steps later: for several wheels the tables (tens of MB) stream from
 * memory at every step.  So the steps are taken in cycles of blk P: at a
 * phase's first visit of the cycle, step s, its row is read whole and
 * serves, besides h(s), the later visits s + j P (j < blk) with the part of
 * their sums over forces already known at s (lags k > j P, times < s);
 * a later visit reads only its row's lags k <= j P.  The same products,
 * summed in another order: equal to the plain sum to rounding
 * (tests/c/test_train.c).  Rows read per blk visits: cnt + sum_j min(j P,
 * cnt) instead of blk cnt. */

/* blk minimising the entries read per visit for rows of cnt lags
 * (N = 1: 1, the single-wheel stepper's sums unchanged). */
static int history_blocks(int N, int P, int cnt)
{
    int best = 1, m, j;
    double best_cost = cnt;
    if (N == 1)
        return 1;
    for (m = 2; m <= 16; m++) {
        double read = cnt;
        for (j = 1; j < m; j++)
            read += (double)P * j < cnt ? (double)P * j : cnt;
        if (read / m < best_cost) {
            best_cost = read / m;
            best = m;
        }
    }
    return best;
}

/* Pair ij's reversed row entries [from, to) (entry e: lag k2 - e) against
 * wheel j's forces for the step whose ring index is ir:
 * sum K_ij[p][k] Q_j(step - k). */
static double pair_sum(const wr_train *t, int ij, int j, size_t row, size_t ir, int from, int to)
{
    const double *ring = t->ring + (size_t)j * 2 * t->Lr + ir + (t->Lr - (size_t)t->k2[ij]) + from;
    row += (size_t)from;
    const double *a = t->krevf[ij] ? NULL : t->krev[ij] + row;
    const float *af = t->krevf[ij] ? t->krevf[ij] + row : NULL;
    return t->N == 1 ? dot1(a, af, ring, to - from) : dotn(a, af, ring, to - from);
}

/* How many leading entries of pair ij's reversed row have lags k > v P. */
static int older(const wr_train *t, int ij, int v)
{
    long n = (long)t->k2[ij] - (long)v * t->P;
    return n < 0 ? 0 : n > t->cnt[ij] ? t->cnt[ij] : (int)n;
}

/* h_i of the current step (phase p) into t->h; at a first visit also the
 * cycle's later visits' sums over the forces known now. */
static void history_sums(wr_train *t, int p)
{
    int N = t->N, P = t->P, i, j, v;
    size_t steps = t->steps, cyc = (size_t)t->blk * P, ir = steps % t->Lr;
    int u = (int)(steps % cyc), visit = u / P;
    for (i = 0; i < N; i++) {
        double h = visit ? t->pend[(size_t)i * cyc + u] : 0.0, *pend = t->pend + (size_t)i * cyc;
        if (visit == 0)
            for (v = 1; v < t->blk; v++)
                pend[u + v * P] = 0.0;
        for (j = 0; j < N; j++) {
            int ij = i * N + j, c = t->cnt[ij];
            size_t row = (size_t)((p + t->shift[ij]) % P) * c;
            if (c <= 0)
                continue;
            if (visit) {
                h += pair_sum(t, ij, j, row, ir, older(t, ij, visit), c);
                continue;
            }
            h += pair_sum(t, ij, j, row, ir, 0, c);
            for (v = 1; v < t->blk; v++) {
                int n = older(t, ij, v);
                if (n > 0)
                    pend[u + v * P] += pair_sum(t, ij, j, row, (steps + (size_t)v * P) % t->Lr, 0, n);
            }
        }
        t->h[i] = h;
    }
}

/* ------------------------------------------------------------ create */

void wr_train_destroy(wr_train *t)
{
    int i;
    if (!t)
        return;
    if (t->krev && t->owner)
        for (i = 0; i < t->N * t->N; i++)
            if (t->owner[i]) {
                free(t->krev[i]);
                free(t->krevf[i]);
            }
    free(t->krev);
    free(t->krevf);
    free(t->shift);
    free(t->owner);
    free(t->wd);
    free(t->wheel_of);
    free(t->hertz);
    free(t->f);
    free(t->h6);
    free(t->hv);
    free(t->Phi);
    free(t->Gd);
    free(t->G1);
    free(t->H);
    free(t->k2);
    free(t->cnt);
    free(t->k0);
    free(t->ring);
    free(t->pend);
    free(t->Q0);
    free(t->To);
    free(t->to);
    free(t->odof);
    free(t->lost);
    free(t->y);
    free(t->F);
    free(t->delta);
    free(t->yh);
    free(t->h);
    free(t->A);
    free(t->B);
    free(t->J);
    free(t->dl);
    free(t->dn);
    free(t->q);
    free(t->s);
    free(t->Qn);
    free(t->wn);
    free(t->o);
    free(t->tr);
    free(t->piv);
    free(t);
}

static int check_cfg(const wr_kernel_set *set, const wr_train_config *cfg, wr_error *err)
{
    int N = wr_kernel_set_wheels(set), P, i;
    if (!set || !cfg)
        return wr__err(err, WR_EINVAL, "%s is NULL", set ? "cfg" : "kernel set");
    wr_kernel_set_size(set, &P, NULL, NULL, NULL);
    if (!cfg->hertz)
        return wr__err(err, WR_EINVAL, "hertz is NULL");
    for (i = 0; i < N; i++)
        if (!wr__finite(cfg->hertz[i]) || cfg->hertz[i] <= 0)
            return wr__err(err, WR_EINVAL, "hertz[%d] = %g N/m^1.5: must be positive and finite", i,
                           cfg->hertz[i]);
    if (cfg->start != WR_START_STATIC && cfg->start != WR_START_REST)
        return wr__err(err, WR_EINVAL, "start = %d: must be WR_START_STATIC or WR_START_REST",
                       cfg->start);
    if (cfg->phase0 < 0 || cfg->phase0 >= P)
        return wr__err(err, WR_EINVAL, "phase0 = %d: must be in [0, %d)", cfg->phase0, P);
    return WR_OK;
}

/* Static loads Q0 = fc - Kc z(Q0) (wr_train.h, "Static start"), with the
 * condensation x_o = to - To z of the other dofs. */
static int statics(wr_train *t, const wr_vehicle_config *v, const wr_kernel_set *set, wr_error *err)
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
static int dt_limit(const wr_train *t, const wr_vehicle_config *v, const wr_kernel_set *set,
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

/* Wheel i's offset in steps. */
static long wheel_steps(const wr_kernel_set *set, int i)
{
    double step;
    wr_kernel_set_size(set, NULL, NULL, NULL, &step);
    return lround(wr_kernel_set_offset(set, i) / step);
}

/* Everything but the stability check. */
static wr_train *build(const wr_kernel_set *set, const wr_vehicle_config *v,
                       const wr_train_config *cfg, wr_error *err)
{
    wr_train *t;
    int N, n, i, j, p, rigid = 0, st, Mmax = 0;
    if (check_cfg(set, cfg, err))
        return NULL;
    N = wr_kernel_set_wheels(set);
    if (wr__vehicle_check(v, N, &rigid, err))
        return NULL;
    n = v->dofs;
    if (!(t = calloc(1, sizeof *t))) {
        wr__err(err, WR_ENOMEM, "out of memory");
        return NULL;
    }
    t->N = N;
    t->n = n;
    t->rigid = rigid;
    t->start = cfg->start;
    t->phase0 = cfg->phase0;
    wr_kernel_set_size(set, &t->P, NULL, &t->dt, NULL);
    {
        const wr_kernel *K = wr_kernel_set_kernel(set);
        double vcr = wr_kernel_critical_speed(K), step;
        wr_kernel_set_size(set, NULL, NULL, NULL, &step);
        t->info = (vcr > 0 && step / t->dt >= WR_CRITICAL_RATIO * vcr) ? WR_INFO_NEAR_CRITICAL : 0;
    }
    if (wr_kernel_set_passivity(set, &t->pas, err))
        goto fail;
    if (t->pas.relative > WR_PASSIVITY_TOLERANCE)
        t->info |= WR_INFO_NOT_PASSIVE;
    for (i = 0; i < N * N; i++) {
        int f, L;
        wr_kernel_set_table(set, i / N, i % N, &f, &L);
        if (L > 0 && f + L - 1 > Mmax)
            Mmax = f + L - 1;
    }
    t->Lr = (size_t)Mmax + 1;
    t->blk = history_blocks(N, t->P, Mmax);
#define ALLOC(ptr, count) ((ptr) = calloc((size_t)(count) + 1, sizeof *(ptr)))
    if (!ALLOC(t->wd, N) || !ALLOC(t->wheel_of, n) || !ALLOC(t->hertz, N) || !ALLOC(t->f, n) ||
        !ALLOC(t->h6, n) || !ALLOC(t->hv, n) || !ALLOC(t->H, N * N) || !ALLOC(t->k2, N * N) ||
        !ALLOC(t->cnt, N * N) || !ALLOC(t->krev, N * N) || !ALLOC(t->krevf, N * N) || !ALLOC(t->shift, N * N) || !ALLOC(t->owner, N * N) || !ALLOC(t->k0, (size_t)t->P * N * N) ||
        !ALLOC(t->ring, 2 * t->Lr * N) || !ALLOC(t->pend, (size_t)N * t->blk * t->P) || !ALLOC(t->Q0, N) || !ALLOC(t->To, (n - N) * N) ||
        !ALLOC(t->to, n - N) || !ALLOC(t->odof, n - N) || !ALLOC(t->lost, N) || !ALLOC(t->y, 2 * n) ||
        !ALLOC(t->F, n) || !ALLOC(t->delta, N) || !ALLOC(t->yh, 2 * n + N) || !ALLOC(t->h, N) ||
        !ALLOC(t->A, N) || !ALLOC(t->B, N * N) || !ALLOC(t->J, N * N) || !ALLOC(t->dl, N) ||
        !ALLOC(t->dn, N) || !ALLOC(t->q, N) || !ALLOC(t->s, N) || !ALLOC(t->Qn, N) ||
        !ALLOC(t->wn, N) || !ALLOC(t->o, 3 * N) || !ALLOC(t->tr, N) || !ALLOC(t->piv, N + n))
        goto nomem;
    for (i = 0; i < n; i++) {
        t->f[i] = v->force[i];
        t->wheel_of[i] = -1;
    }
    for (i = 0; i < N; i++) {
        t->wd[i] = v->wheel_dof[i];
        t->wheel_of[t->wd[i]] = i;
        t->hertz[i] = cfg->hertz[i];
    }
    for (i = 0, j = 0; i < n; i++)
        if (t->wheel_of[i] < 0)
            t->odof[j++] = i;
    if (rigid) {
        for (i = 0; i < n; i++) {
            double M = v->mass[(size_t)i * n + i];
            t->h6[i] = t->dt * t->dt / (6.0 * M);
            t->hv[i] = 0.5 * t->dt / M;
        }
        for (i = 0; i < N; i++)
            t->H[i * N + i] = t->h6[t->wd[i]];
    } else {
        size_t m2 = 2 * (size_t)n;
        t->Phi = malloc(m2 * m2 * sizeof(double));
        t->Gd = malloc(m2 * n * sizeof(double));
        t->G1 = malloc(m2 * n * sizeof(double));
        if (!t->Phi || !t->Gd || !t->G1)
            goto nomem;
        if (wr__vehicle_discretise(v, t->dt, t->Phi, t->Gd, t->G1, err))
            goto fail;
        for (i = 0; i < (int)(m2 * n); i++)
            t->Gd[i] -= t->G1[i];
        for (i = 0; i < N; i++)
            for (j = 0; j < N; j++)
                t->H[i * N + j] = t->G1[(size_t)t->wd[i] * n + t->wd[j]];
    }
    /* tables: reversed history lags and the lag-0 coefficients */
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            int ij = i * N + j, f, L, k1, k2, c, tt;
            const double *T = wr_kernel_set_table(set, i, j, &f, &L);
            if (L == 0)
                continue;
            for (p = 0; p < t->P; p++)
                if (f == 0)
                    t->k0[((size_t)p * N + i) * N + j] = T[(size_t)p * L];
            k1 = f > 1 ? f : 1;
            k2 = f + L - 1;
            c = k2 - k1 + 1;
            if (c <= 0)
                continue;
            t->k2[ij] = k2;
            t->cnt[ij] = c;
            /* a pair whose table is an earlier pair's with rows shifted (the
             * same offset difference: K_ij[p] = T_D[p + A_i]) shares its copy */
            {
                long Ai = wheel_steps(set, i), D = Ai - wheel_steps(set, j);
                int ab, found = 0;
                for (ab = 0; ab < ij && !found; ab++) {
                    int a = ab / N, b2 = ab % N, fa, La;
                    long Aa = wheel_steps(set, a), sh;
                    const double *Ta = wr_kernel_set_table(set, a, b2, &fa, &La);
                    if (!t->owner[ab] || Aa - wheel_steps(set, b2) != D || fa != f || La != L)
                        continue;
                    sh = ((Ai - Aa) % t->P + t->P) % t->P; /* row p of ij = row p + sh of ab */
                    found = 1;
                    for (p = 0; p < t->P && found; p++)
                        found = !memcmp(T + (size_t)p * L, Ta + (size_t)((p + sh) % t->P) * L,
                                        sizeof(double) * L);
                    if (found) {
                        t->krev[ij] = t->krev[ab];
                        t->krevf[ij] = t->krevf[ab];
                        t->shift[ij] = (int)((t->shift[ab] + sh) % t->P);
                    }
                }
                if (found)
                    continue;
            }
            t->owner[ij] = 1;
            if (i == j) {
                if (!(t->krev[ij] = malloc(((size_t)t->P * c + 1) * sizeof(double))))
                    goto nomem;
                for (p = 0; p < t->P; p++)
                    for (tt = 0; tt < c; tt++)
                        t->krev[ij][(size_t)p * c + tt] = T[(size_t)p * L + (k2 - tt - f)];
            } else {
                if (!(t->krevf[ij] = malloc(((size_t)t->P * c + 1) * sizeof(float))))
                    goto nomem;
                for (p = 0; p < t->P; p++)
                    for (tt = 0; tt < c; tt++)
                        t->krevf[ij][(size_t)p * c + tt] = (float)T[(size_t)p * L + (k2 - tt - f)];
            }
        }
    for (p = 0; p < t->P; p++)
        for (i = 0; i < N; i++)
            if (!(t->k0[((size_t)p * N + i) * N + i] + t->H[i * N + i] > 0)) {
                wr__err(err, WR_EINVAL, "kernel K_%d%d[%d][0] = %g m/N: with the vehicle's "
                        "instantaneous compliance %g m/N the sum must be > 0", i, i, p,
                        t->k0[((size_t)p * N + i) * N + i], t->H[i * N + i]);
                goto fail;
            }
    if ((st = statics(t, v, set, err))) {
        if (cfg->start == WR_START_STATIC)
            goto fail;
        /* a rest start needs no statics; the loads then only enter the step
         * limit: use the constant forces on the wheels */
        for (i = 0; i < N; i++)
            t->Q0[i] = fmax(0.0, v->force[t->wd[i]]);
        wr__err(err, WR_OK, "%s", "");
    }
    {
        double q;
        size_t l;
        for (i = 0; i < N; i++) {
            q = cfg->start == WR_START_STATIC ? t->Q0[i] : 0.0;
            for (l = 0; l < 2 * t->Lr; l++)
                t->ring[(size_t)i * 2 * t->Lr + l] = q;
        }
    }
    return t;
#undef ALLOC
nomem:
    wr__err(err, WR_ENOMEM, "out of memory for a %d-wheel stepper", N);
fail:
    wr_train_destroy(t);
    return NULL;
}

int wr_train_dt_limit(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                      const wr_train_config *cfg, double *dt_max, wr_error *err)
{
    wr_train *t;
    int st;
    if (!dt_max)
        return wr__err(err, WR_EINVAL, "dt_max is NULL");
    if (!(t = build(set, vehicle, cfg, err)))
        return err ? err->status : WR_EINVAL;
    st = dt_limit(t, vehicle, set, dt_max, err);
    wr_train_destroy(t);
    return st ? st : wr__err(err, WR_OK, "%s", "");
}

wr_train *wr_train_create(const wr_kernel_set *set, const wr_vehicle_config *vehicle,
                          const wr_train_config *cfg, wr_error *err)
{
    wr_train *t = build(set, vehicle, cfg, err);
    double lim;
    if (!t)
        return NULL;
    if (dt_limit(t, vehicle, set, &lim, err)) {
        wr_train_destroy(t);
        return NULL;
    }
    if (!(t->dt <= lim)) {
        double step;
        wr_kernel_set_size(set, NULL, NULL, NULL, &step);
        wr__err(err, WR_EINVAL,
                "dt = %.4g s exceeds the stability limit %s%.4g s of the wheels on this rail and "
                "vehicle: use a step below %.4g m", t->dt, lim > 0 ? "" : "(rail unstable) ",
                lim, lim * step / t->dt);
        wr_train_destroy(t);
        return NULL;
    }
    wr__err(err, WR_OK, "%s", "");
    return t;
}

int wr__train_history_blocks(wr_train *t, int blk)
{
    double *pend;
    int old;
    if (!t || blk < 1 || blk > 16 || t->steps > 0)
        return -1;
    if (!(pend = calloc((size_t)t->N * blk * t->P + 1, sizeof *pend)))
        return -1;
    free(t->pend);
    t->pend = pend;
    old = t->blk;
    t->blk = blk;
    return old;
}

void wr__train_set_info(wr_train *t, double v_cr, double V)
{
    t->info = (t->info & ~WR_INFO_NEAR_CRITICAL) |
              ((v_cr > 0 && V >= WR_CRITICAL_RATIO * v_cr) ? WR_INFO_NEAR_CRITICAL : 0);
}

int wr_train_flags(const wr_train *t) { return t ? t->seen | t->info : 0; }

int wr_train_passivity(const wr_train *t, wr_passivity *out)
{
    if (!t || !out)
        return WR_EINVAL;
    *out = t->pas;
    return WR_OK;
}

const char *wr_train_errmsg(const wr_train *t) { return t ? t->errmsg : ""; }
int wr_train_wheels(const wr_train *t) { return t ? t->N : 0; }
size_t wr_train_steps(const wr_train *t) { return t ? t->steps : 0; }
size_t wr_train_lost_steps(const wr_train *t, int i)
{
    return (t && i >= 0 && i < t->N) ? t->lost[i] : 0;
}

int wr_train_static_loads(const wr_train *t, double *loads)
{
    if (!t || !loads)
        return WR_EINVAL;
    memcpy(loads, t->Q0, sizeof(double) * t->N);
    return WR_OK;
}

int wr_train_vehicle_state(const wr_train *t, double *x, double *v)
{
    if (!t)
        return WR_EINVAL;
    if (x)
        memcpy(x, t->y, sizeof(double) * t->n);
    if (v)
        memcpy(v, t->y + t->n, sizeof(double) * t->n);
    return WR_OK;
}

/* ------------------------------------------------------------ the step */

int wr_train_step(wr_train *t, const double *r, double *out)
{
    int N, n, i, j, p, st = WR_OK;
    size_t ir;
    const double *k0;
    double *x, *v, *yh = NULL;
    if (!t)
        return WR_EINVAL;
    N = t->N;
    n = t->n;
    for (i = 0; r && i < N; i++)
        if (!wr__finite(r[i]))
            return wr__msg(t->errmsg, WR_EINVAL, "roughness r[%d] = %g m at step %zu: must be finite",
                           i, r[i], t->steps);
    p = (int)(((size_t)t->phase0 + t->steps) % (size_t)t->P);
    ir = t->steps % t->Lr;
    k0 = t->k0 + (size_t)p * N * N;
    x = t->y;
    v = t->y + n;
    history_sums(t, p);
    /* the new state is formed in scratch and committed only if finite */
    if (t->steps == 0) {
        for (i = 0; i < N; i++) {
            double Q;
            if (t->start == WR_START_STATIC) {
                Q = t->Q0[i];
                t->dl[i] = pow(Q / t->hertz[i], 2.0 / 3.0);
            } else {
                Q = 0;
                t->dl[i] = 0;
            }
            t->Qn[i] = Q;
        }
        for (i = 0; i < N; i++) {
            double w = 0, ri = r ? r[i] : 0.0;
            for (j = 0; j < N; j++)
                w = (j == 0) ? k0[i * N] * t->Qn[0] : w + k0[i * N + j] * t->Qn[j];
            t->wn[i] = w + t->h[i];
            /* wheel on the deflected rail, compressed by delta (static) or touching (rest) */
            t->yh[t->wd[i]] = t->start == WR_START_STATIC ? t->wn[i] + t->dl[i] + ri : ri;
        }
        yh = t->yh;
        for (i = 0; i < n - N; i++) {
            double xo = 0;
            if (t->start == WR_START_STATIC) {
                xo = t->to[i];
                for (j = 0; j < N; j++)
                    xo -= t->To[i * N + j] * yh[t->wd[j]];
            }
            yh[t->odof[i]] = xo;
        }
        for (i = 0; i < n; i++)
            yh[n + i] = 0.0;
    } else {
        /* predictor: the state with this step's contact forces zero */
        if (t->rigid) {
            for (i = 0; i < n; i++)
                t->yh[i] = x[i] + t->dt * v[i] + t->h6[i] * (2.0 * t->F[i] + t->f[i]);
        } else {
            int m = 2 * n, a, b;
            for (a = 0; a < m; a++) {
                double s = 0;
                for (b = 0; b < m; b++)
                    s += t->Phi[a * m + b] * t->y[b];
                for (b = 0; b < n; b++)
                    s += t->Gd[a * n + b] * t->F[b] + t->G1[a * n + b] * t->f[b];
                t->yh[a] = s;
            }
        }
        for (i = 0; i < N; i++) {
            t->A[i] = t->yh[t->wd[i]] - t->h[i] - (r ? r[i] : 0.0);
            for (j = 0; j < N; j++)
                t->B[i * N + j] = k0[i * N + j] + t->H[i * N + j];
        }
        if (N == 1) {
            /* the single-wheel equation, exactly as it always was */
            double A = t->A[0], B = t->B[0];
            if (A > 0) {
                if (hertz_root(A, B * t->hertz[0], t->delta[0], &t->dl[0]))
                    return wr__msg(t->errmsg, WR_EINTERNAL,
                                   "Hertz iteration did not converge at step %zu", t->steps);
            } else
                t->dl[0] = 0;
        } else {
            for (i = 0; i < N; i++)
                t->dl[i] = t->delta[i];
            if (coupled_root(t))
                return wr__msg(t->errmsg, WR_EINTERNAL,
                               "coupled Hertz iteration did not converge at step %zu", t->steps);
        }
        for (i = 0; i < N; i++) {
            double d = t->dl[i];
            t->Qn[i] = d > 0 ? t->hertz[i] * d * sqrt(d) : 0.0;
        }
        for (i = 0; i < N; i++) {
            double w = 0;
            for (j = 0; j < N; j++)
                w = (j == 0) ? k0[i * N] * t->Qn[0] : w + k0[i * N + j] * t->Qn[j];
            t->wn[i] = w + t->h[i];
        }
        /* corrector: this step's forces; velocities */
        if (t->rigid) {
            for (i = 0; i < n; i++) {
                int wi = t->wheel_of[i];
                double Q = wi >= 0 ? t->Qn[wi] : 0.0;
                t->yh[n + i] = v[i] + t->hv[i] * (t->F[i] + (t->f[i] - Q));
                t->yh[i] = t->yh[i] - t->h6[i] * Q;
            }
        } else {
            int m = 2 * n, a;
            for (a = 0; a < m; a++)
                for (j = 0; j < N; j++)
                    t->yh[a] -= t->G1[a * n + t->wd[j]] * t->Qn[j];
        }
        yh = t->yh;
    }
    for (i = 0; i < N; i++)
        if (!isfinite(t->Qn[i]) || !isfinite(t->wn[i]))
            return wr__msg(t->errmsg, WR_EINVAL,
                           "step %zu overflows (contact force %g N at wheel %d, roughness %g m): "
                           "the inputs are far outside the model's range", t->steps, t->Qn[i], i,
                           r ? r[i] : 0.0);
    for (i = 0; i < 2 * n; i++)
        if (!isfinite(yh[i]))
            return wr__msg(t->errmsg, WR_EINVAL,
                           "step %zu overflows (vehicle dof %d): the inputs are far outside the "
                           "model's range", t->steps, i % n);
    /* commit */
    memcpy(t->y, yh, sizeof(double) * 2 * n);
    for (i = 0; i < n; i++) {
        int wi = t->wheel_of[i];
        t->F[i] = t->f[i] - (wi >= 0 ? t->Qn[wi] : 0.0);
    }
    for (i = 0; i < N; i++) {
        double *ring = t->ring + (size_t)i * 2 * t->Lr;
        int lost = t->steps > 0 && !(t->dl[i] > 0);
        if (lost)
            st = WR_INFO_CONTACT_LOST;
        t->lost[i] += (size_t)lost;
        /* N = 1 keeps the single-wheel guess (0 after separation) */
        t->delta[i] = (N == 1 && !(t->dl[i] > 0)) ? 0.0 : t->dl[i];
        ring[ir] = ring[ir + t->Lr] = t->Qn[i];
        if (out) {
            out[3 * i] = t->Qn[i];
            out[3 * i + 1] = t->wn[i];
            out[3 * i + 2] = t->y[t->wd[i]];
        }
    }
    for (i = 0; r && i < N; i++)
        t->excited |= r[i] != 0;
    t->steps++;
    if (st && !t->excited && t->start == WR_START_STATIC)
        st |= WR_INFO_SELF_EXCITED;
    t->seen |= st;
    return st | t->info;
}

int wr_train_run(wr_train *t, size_t n, const double *r, double *force, double *rail, double *wheel)
{
    size_t s;
    int flags = 0, i, N;
    double *o;
    if (!t)
        return WR_EINVAL;
    N = t->N;
    o = t->o;
    for (s = 0; s < n; s++) {
        int st = wr_train_step(t, r ? r + s * N : NULL, o);
        if (st < 0)
            return st;
        flags |= st;
        for (i = 0; i < N; i++) {
            if (force)
                force[s * N + i] = o[3 * i];
            if (rail)
                rail[s * N + i] = o[3 * i + 1];
            if (wheel)
                wheel[s * N + i] = o[3 * i + 2];
        }
    }
    return flags | (n == 0 ? t->info : 0);
}
