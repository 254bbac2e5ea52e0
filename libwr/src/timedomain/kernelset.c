/* kernelset.c — the kernel set: self and cross tables K_ij (wr_train.h).
 *
 * The self tables are wr_kernel_create's table, rows shifted by each
 * wheel's phase.  A cross table depends on the pair only through
 * D = A_i - A_j (offsets in steps) and the receiver phase, so one table
 * T_D[pr][k] (pr = receiver phase) is built per distinct D and read by
 * every pair with that D, K_ij[p][k] = T_D[(p + A_i) mod P][k].
 *
 * T_D[pr][k] = (dw/pi) sum_f Re[G(x_pr, x_pr - (k + D) s, w_f) Phi_k(w_f)]
 *              + tail_D[k] + Im G(x_pr, x_pr - (k + D) s, 0+) head[k].
 * With the source grid index sigma = pr - k - D and the time lag
 * k = pr - sigma - D, the phase e^{i w k dt} splits into a receiver part
 * e^{i w (pr - D) dt} and a source part e^{-i w sigma dt}, as in kernel.c:
 *   behind (sigma <= pr, sigma = q - n P, n >= 0):
 *     G = sum_w R_w(pr) S_w(q) lambda_w^n,
 *     A[pr] = hat R(pr) e^{i w (pr - D) dt}, C[sigma] = S(q) e^{-i w q dt} (lambda e^{i w P dt})^n;
 *   ahead (sigma > pr, sigma = qa + n P, n >= 0), by reciprocity:
 *     G = sum_w R_w(qa) S_w(pr) lambda_w^n,
 *     A[pr] = hat S(pr) e^{i w (pr - D) dt}, C[sigma] = R(qa) e^{-i w qa dt} (lambda e^{-i w P dt})^n.
 * Each is a real matrix product over (frequency, wave) with rows pr and
 * columns sigma; lag 0 uses the causal half hat (a column of its own).  The
 * tail has the pair's delay |k + D| s / c_s; the head's time weights are
 * the self table's (functions of k only, wr__inversion_lag_corrections).
 *
 * Every D shares one pass over the frequencies: C (and the ahead columns)
 * are computed once over a window of M + 2P - 1 source indices, and a D
 * whose sources lie n_D cells farther takes the window's columns with the
 * power (lambda e^{+-i w P dt})^{n_D} moved onto its rows, with its phase
 * e^{-i w D dt} (task_xrows).  For far D the rows (frequency, wave) whose
 * bounded contributions sum to at most 1e-3 tolerance max|K| are left out
 * of its product (xprune).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "timedomain/inversion.h"
#include "timedomain/kernel_product.h"
#include "timedomain/kernel_waves.h"
#include "receptance/periodic_internal.h"
#include "track/track_internal.h"

struct wr_kernel_set {
    int N, P, M;
    double dt, step;
    double *offsets; /* [N] m */
    long *A;         /* [N] offsets in steps */
    wr_kernel *base; /* the single-wheel kernel (self table at phase 0) */
    int *first, *lags; /* [N*N] lag ranges */
    double **tab;    /* [N*N] tables [P][lags] */
    size_t bytes;
    int cross_precision; /* a wr_cross_precision: the stepper's copy of the cross rows */
};

void wr_kernel_set_config_init(wr_kernel_set_config *cfg)
{
    if (cfg) {
        cfg->tolerance = 1e-6;
        cfg->causal = 0;
        cfg->cross_precision = WR_CROSS_SINGLE;
    }
}

static long pmod(long a, long P) { return ((a % P) + P) % P; }
/* floor(a / P) for P > 0 */
static long fdiv(long a, long P) { return (a - pmod(a, P)) / P; }

/* ------------------------------------------------------------ build of T_D */

/* One offset difference D: its columns and its grid sums. */
typedef struct xdiff {
    long D;
    long sb, nb, cb;     /* behind: sigma = sb .. sb + nb - 1 (nb = 0: none), window column cb */
    long nsh;            /* behind: the columns' cells shifted into the window, n_D */
    long sa, na, ca;     /* ahead: sigma = sa .. sa + na - 1 (na = 0: none), window column ca */
    long msh;            /* ahead: cells shifted, m_D */
    double *outb, *outa; /* [P][nb], [P][na] */
    double *k0;          /* [P] lag 0 (half hat) */
    unsigned char *keepb, *keepa; /* [nfreq nw]: 1 = row (f, wave) enters the product; NULL: all */
} xdiff;

typedef struct xbuild {
    wr__inversion inv;
    int P, M, threads;
    int impl, chunk;           /* product implementation and frequencies per chunk */
    int nw;                    /* rows per frequency: 2 waves, or 4 with their conjugates (causal) */
    double mirror;             /* causal: g_c = H(t) (g(t) + mirror g(-t)), mirror = -1 or +1 */
    double dt, step;
    /* the base kernel's waves (a set with cross tables always shares them):
     * R, S, lam and the 0+ data are theirs */
    wr_kernel_waves *waves;
    const wr_cplx (*R)[2], (*S)[2]; /* [nfreq * P] separable factors of every frequency */
    const wr_cplx (*lam)[2];   /* [nfreq] */
    xdiff *dl;                 /* [nd] the offset differences */
    int nd, cur;               /* cur: the one task_xrows works on */
    /* the product, per chunk of frequencies */
    size_t f0, nf;
    long Wb, Wa;               /* window widths (Wa = 0: no difference has sources ahead) */
    double *A0r, *A0i, *B0r, *B0i; /* [P][nw chunk]: row factors without D's phase */
    double *Ar, *Ai, *Br, *Bi; /* [P][nw chunk]: the current D's */
    double *Cr, *Ci;           /* [nw chunk][Wb] behind: sigma = -(M + P - 1) + c */
    double *Er, *Ei;           /* [nw chunk][Wa] ahead: sigma = c */
    int *mapb, *mapa;          /* [nw chunk] the current D's kept rows: compact index or -1 */
    int nkb, nka;              /* how many */
    double *Gr, *Gi;           /* [nw chunk][Wb] the kept rows of the window, gathered */
} xbuild;

/* Wave j of frequency f (j >= 2: the conjugate waves, causal). */
static wr_cplx wave_lam(const xbuild *b, size_t f, int j)
{
    return j < 2 ? b->lam[f][j] : conj(b->lam[f][j - 2]);
}

/* Shared by every D (one pass over the frequencies): the window columns of
 * C (behind) and E (ahead) for this worker's source phases q, and the row
 * factors without D's phase for its receiver phases. */
static void task_xcols(void *ctx, int w, int nworkers)
{
    xbuild *b = ctx;
    long P = b->P, sbw = -(b->M + P - 1), q, pr, n;
    int nw = b->nw, R2 = nw * (int)b->nf;
    long lo = P * w / nworkers, hi = P * (w + 1) / nworkers;
    double wgt = b->inv.dw / WR_PI, dt = b->dt;
    size_t i;
    for (i = 0; i < b->nf; i++) {
        size_t f = b->f0 + i;
        double om = wr__inversion_omega(&b->inv, f);
        double hat = wgt * wr__hat_ft(om, dt);
        wr_cplx Lb[4], La[4];
        const wr_cplx (*R)[2] = (const wr_cplx (*)[2])b->R + f * P;
        const wr_cplx (*S)[2] = (const wr_cplx (*)[2])b->S + f * P;
        int j;
        for (j = 0; j < nw; j++) {
            Lb[j] = wave_lam(b, f, j) * cexp(I * (om * P * dt));
            La[j] = wave_lam(b, f, j) * cexp(-I * (om * P * dt));
        }
        for (q = lo; q < hi; q++) {
            wr_cplx eq = cexp(-I * (om * q * dt));
            for (j = 0; j < nw; j++) {
                /* behind: sigma = q - n P >= sbw, n >= 0 */
                double *cr = b->Cr + (size_t)(nw * i + j) * b->Wb, *ci = b->Ci + (size_t)(nw * i + j) * b->Wb;
                wr_cplx v = (j < 2 ? S[q][j] : conj(S[q][j - 2])) * eq;
                for (n = 0; q - n * P >= sbw; n++) {
                    cr[q - n * P - sbw] = creal(v);
                    ci[q - n * P - sbw] = cimag(v);
                    v *= Lb[j];
                }
                if (b->Wa > 0) {
                    /* ahead: sigma = q + n P < Wa, n >= 0 */
                    double *er = b->Er + (size_t)(nw * i + j) * b->Wa, *ei = b->Ei + (size_t)(nw * i + j) * b->Wa;
                    v = (j < 2 ? R[q][j] : conj(R[q][j - 2])) * eq;
                    for (n = 0; q + n * P < b->Wa; n++) {
                        er[q + n * P] = creal(v);
                        ei[q + n * P] = cimag(v);
                        v *= La[j];
                    }
                }
            }
        }
        for (pr = lo; pr < hi; pr++) {
            wr_cplx e = cexp(I * (om * (double)pr * dt)) * hat;
            for (j = 0; j < nw; j++) {
                wr_cplx a = j < 2 ? R[pr][j] * e : b->mirror * conj(R[pr][j - 2]) * e;
                wr_cplx s = j < 2 ? S[pr][j] * e : b->mirror * conj(S[pr][j - 2]) * e;
                b->A0r[(size_t)pr * R2 + nw * i + j] = creal(a);
                b->A0i[(size_t)pr * R2 + nw * i + j] = cimag(a);
                b->B0r[(size_t)pr * R2 + nw * i + j] = creal(s);
                b->B0i[(size_t)pr * R2 + nw * i + j] = cimag(s);
            }
        }
    }
}

/* The current D's row factors for this worker's receiver phases: the shared
 * ones times e^{-i w D dt} and the window shift's (lambda e^{+-i w P dt})^n_D
 * (the columns' own powers then stay within the window); and its lag-0
 * column. */
static void task_xrows(void *ctx, int w, int nworkers)
{
    xbuild *b = ctx;
    xdiff *d = b->dl + b->cur;
    long P = b->P, D = d->D, pr;
    int nw = b->nw, R2 = nw * (int)b->nf;
    long lo = P * w / nworkers, hi = P * (w + 1) / nworkers;
    double wgt = b->inv.dw / WR_PI, dt = b->dt;
    size_t i, at;
    (void)R2;
    for (i = 0; i < b->nf; i++) {
        size_t f = b->f0 + i;
        double om = wr__inversion_omega(&b->inv, f);
        wr_cplx half = wgt * wr__halfhat_ft(om, dt), ed = cexp(-I * (om * (double)D * dt)), phi[4], psi[4];
        const wr_cplx (*R)[2] = (const wr_cplx (*)[2])b->R + f * P;
        const wr_cplx (*S)[2] = (const wr_cplx (*)[2])b->S + f * P;
        long pn[2] = {-1, -1};
        wr_cplx pw[2] = {1.0, 1.0};
        int j;
        /* causal: the conjugate waves carry G(-w) = conj G(w), the mirror
         * image g(-t) of the time function, subtracted (see the top) */
        if (nw == 4)
            half = half + b->mirror * conj(half);
        for (j = 0; j < nw; j++) {
            wr_cplx l = wave_lam(b, f, j);
            phi[j] = d->nsh ? ed * cpow(l * cexp(I * (om * P * dt)), (double)d->nsh) : ed;
            psi[j] = d->msh ? ed * cpow(l * cexp(-I * (om * P * dt)), (double)d->msh) : ed;
        }
        for (pr = lo; pr < hi; pr++) {
            long sig = pr - D; /* the lag-0 source */
            wr_cplx g0 = 0;
            for (j = 0; j < nw; j++) {
                int r = nw * (int)i + j, cb = b->mapb[r], ca = b->mapa[r];
                at = (size_t)pr * R2 + (size_t)r;
                if (d->nb > 0 && cb >= 0) {
                    wr_cplx a = (b->A0r[at] + I * b->A0i[at]) * phi[j];
                    b->Ar[(size_t)pr * b->nkb + cb] = creal(a);
                    b->Ai[(size_t)pr * b->nkb + cb] = cimag(a);
                }
                if (d->na > 0 && ca >= 0) {
                    wr_cplx s = (b->B0r[at] + I * b->B0i[at]) * psi[j];
                    b->Br[(size_t)pr * b->nka + ca] = creal(s);
                    b->Bi[(size_t)pr * b->nka + ca] = cimag(s);
                }
                if (j >= 2)
                    continue;
                {
                    /* cells between: at most two values over pr, so the
                     * power is cached */
                    long qq = pmod(sig, P), n = sig <= pr ? (qq - sig) / P : (sig - qq) / P;
                    if (n != pn[j]) {
                        pn[j] = n;
                        pw[j] = cpow(b->lam[f][j], (double)n);
                    }
                    g0 += sig <= pr ? R[pr][j] * S[qq][j] * pw[j] : R[qq][j] * S[pr][j] * pw[j];
                }
            }
            d->k0[pr] += creal(g0 * half);
        }
    }
}

/* out += the chunk's product of row factors [P][inner] and ncol columns
 * (leading dimension ldc), by kernel_product.h (the single-wheel kernel's
 * product, on its threads). */
static void xproduct(const xbuild *b, const double *Ar, const double *Ai, int inner, long ncol,
                     const double *Cr, const double *Ci, long ldc, double *out)
{
    wr__product pr = {0, 0, 0, NULL, NULL, NULL, NULL, NULL, 0, 0, 0};
    pr.rows = b->P, pr.ncol = (int)ncol, pr.inner = inner;
    pr.Ar = Ar, pr.Ai = Ai, pr.lda = (size_t)inner;
    pr.Cr = Cr, pr.Ci = Ci, pr.ldc = (size_t)ldc;
    pr.out = out, pr.ldo = (size_t)ncol;
    wr__product_run(b->impl, b->threads, &pr);
}

/* The chunk's rows r = nw i + j (frequency f0 + i, wave j) that enter a
 * product (keep NULL: all): map[r] = compact index or -1.  Returns how many. */
static int kept_rows(const xbuild *b, const unsigned char *keep, int *map)
{
    int r, n = 0, R2 = b->nw * (int)b->nf;
    for (r = 0; r < R2; r++)
        map[r] = (!keep || keep[b->f0 * b->nw + (size_t)r]) ? n++ : -1;
    return n;
}

/* One side's product: the window's columns as they are when every row is
 * kept, else its kept rows gathered first. */
static void side_product(xbuild *b, const double *Ar, const double *Ai, int nk, const int *map,
                         long ncol, const double *Cr, const double *Ci, long ldc, double *out)
{
    int r, R2 = b->nw * (int)b->nf;
    if (nk == R2) {
        xproduct(b, Ar, Ai, nk, ncol, Cr, Ci, ldc, out);
        return;
    }
    for (r = 0; r < R2; r++)
        if (map[r] >= 0) {
            memcpy(b->Gr + (size_t)map[r] * ncol, Cr + (size_t)r * ldc, (size_t)ncol * sizeof(double));
            memcpy(b->Gi + (size_t)map[r] * ncol, Ci + (size_t)r * ldc, (size_t)ncol * sizeof(double));
        }
    xproduct(b, Ar, Ai, nk, ncol, b->Gr, b->Gi, ncol, out);
}

typedef struct xbound {
    double v;
    size_t r;
} xbound;

static int cmp_bound(const void *a, const void *b)
{
    double x = ((const xbound *)a)->v, y = ((const xbound *)b)->v;
    return x < y ? -1 : x > y;
}

/* Rows left out of a far D's product.  Row (f, j) adds to every entry of
 * the side at most (dw/pi) |hat(w_f)| max_p |R_j(p)| max_q |S_j(q)|
 * |lambda_j|^shift (the row factor's size, times the window's columns' at
 * most max |S| or max |R|: |lambda| < 1): the smallest rows are left out
 * while these bounds sum to at most eps, so that every entry moves by
 * eps or less.  rs[f][j]: the bound without the power. */
static int prune_side(const xbuild *b, const double (*rs)[2], long shift, double eps,
                      unsigned char **keep, xbound *tmp)
{
    size_t f, r, n = b->inv.N * (size_t)b->nw;
    double sum = 0;
    if (shift <= 0 || !(eps > 0))
        return WR_OK; /* near sources: every row (keep NULL) */
    if (!(*keep = malloc(n)))
        return WR_ENOMEM;
    for (f = 0; f < b->inv.N; f++)
        for (r = 0; r < (size_t)b->nw; r++) {
            int j = (int)r % 2; /* waves 2, 3 (causal) are 0, 1 conjugated */
            tmp[f * b->nw + r].v = rs[f][j] * pow(cabs(b->lam[f][j]), (double)shift);
            tmp[f * b->nw + r].r = f * b->nw + r;
        }
    qsort(tmp, n, sizeof *tmp, cmp_bound);
    memset(*keep, 1, n);
    for (r = 0; r < n && sum + tmp[r].v <= eps; r++) {
        sum += tmp[r].v;
        (*keep)[tmp[r].r] = 0;
    }
    return WR_OK;
}

/* Every far D's rows to leave out, each entry moved by eps at most. */
static int xprune(xbuild *b, double eps)
{
    size_t f, n = b->inv.N;
    double (*rs)[2] = malloc(n * sizeof *rs), wgt = b->inv.dw / WR_PI;
    xbound *tmp = malloc(n * b->nw * sizeof *tmp);
    int d, st = WR_OK;
    long p;
    if (!rs || !tmp)
        st = WR_ENOMEM;
    for (f = 0; !st && f < n; f++) {
        double om = wr__inversion_omega(&b->inv, f), hw = wgt * fabs(wr__hat_ft(om, b->dt));
        int j;
        for (j = 0; j < 2; j++) {
            double mr = 0, ms = 0;
            for (p = 0; p < b->P; p++) {
                mr = fmax(mr, cabs(b->R[f * b->P + (size_t)p][j]));
                ms = fmax(ms, cabs(b->S[f * b->P + (size_t)p][j]));
            }
            rs[f][j] = hw * mr * ms;
        }
    }
    for (d = 0; !st && d < b->nd; d++) {
        xdiff *x = b->dl + d;
        if (x->D == 0)
            continue; /* the causal self tables: exact */
        if (x->nb > 0)
            st = prune_side(b, (const double (*)[2])rs, x->nsh, eps, &x->keepb, tmp);
        if (!st && x->na > 0)
            st = prune_side(b, (const double (*)[2])rs, x->msh, eps, &x->keepa, tmp);
    }
    free(rs);
    free(tmp);
    return st;
}

/* D's columns: behind sigma = pr - k - D for lags k >= max(0, -D), ahead
 * for k < -D; each range shifted by whole cells into its window. */
static void xdiff_geometry(xdiff *d, long D, long P, long M)
{
    long kb_lo = D >= 0 ? 0 : -D;                          /* first lag with the source behind */
    long ka_hi = D >= 0 ? -1 : (M < -D - 1 ? M : -D - 1); /* last lag ahead */
    d->D = D;
    d->sb = -D - M;
    d->nb = kb_lo > M ? 0 : P + M - kb_lo;
    d->nsh = D > 0 ? fdiv(D, P) : 0;
    d->cb = d->sb + d->nsh * P + (M + P - 1);
    d->na = ka_hi >= 0 ? P + ka_hi : 0;
    d->sa = -D - ka_hi;
    d->msh = d->na > 0 ? fdiv(d->sa, P) : 0;
    d->ca = d->sa - d->msh * P;
}

/* The frequency sum of every D: one pass over the frequencies, the columns
 * shared, one product per D and side per chunk. */
static int xgrid_sums(xbuild *b, wr_error *err)
{
    long P = b->P;
    int d;
    size_t rows = (size_t)4 * b->chunk;
    b->Wb = b->M + 2 * P - 1;
    b->Wa = 0;
    for (d = 0; d < b->nd; d++) {
        xdiff *x = b->dl + d;
        if (x->na > 0)
            b->Wa = b->Wb;
        x->outb = x->nb ? calloc((size_t)P * x->nb, sizeof(double)) : NULL;
        x->outa = x->na ? calloc((size_t)P * x->na, sizeof(double)) : NULL;
        x->k0 = calloc((size_t)P, sizeof(double));
        if ((x->nb && !x->outb) || (x->na && !x->outa) || !x->k0)
            return wr__err(err, WR_ENOMEM, "out of memory for %d cross tables of %ld x %d", b->nd,
                           P, b->M + 1);
    }
    b->Cr = malloc(rows * b->Wb * sizeof(double));
    b->Ci = malloc(rows * b->Wb * sizeof(double));
    b->Er = b->Wa ? malloc(rows * b->Wa * sizeof(double)) : NULL;
    b->Ei = b->Wa ? malloc(rows * b->Wa * sizeof(double)) : NULL;
    b->Gr = malloc(rows * b->Wb * sizeof(double));
    b->Gi = malloc(rows * b->Wb * sizeof(double));
    b->mapb = malloc(rows * sizeof *b->mapb);
    b->mapa = malloc(rows * sizeof *b->mapa);
    if (!b->Cr || !b->Ci || (b->Wa && (!b->Er || !b->Ei)) || !b->Gr || !b->Gi || !b->mapb || !b->mapa)
        return wr__err(err, WR_ENOMEM, "out of memory for %d cross tables of %ld x %d", b->nd, P,
                       b->M + 1);
    for (b->f0 = 0; b->f0 < b->inv.N; b->f0 += (size_t)b->chunk) {
        b->nf = (b->inv.N - b->f0 < (size_t)b->chunk) ? b->inv.N - b->f0 : (size_t)b->chunk;
        wr__parallel(b->threads, task_xcols, b);
        for (d = 0; d < b->nd; d++) {
            xdiff *x = b->dl + d;
            b->cur = d;
            b->nkb = kept_rows(b, x->keepb, b->mapb);
            b->nka = kept_rows(b, x->keepa, b->mapa);
            wr__parallel(b->threads, task_xrows, b);
            if (x->nb > 0 && b->nkb > 0)
                side_product(b, b->Ar, b->Ai, b->nkb, b->mapb, x->nb, b->Cr + x->cb, b->Ci + x->cb,
                             b->Wb, x->outb);
            if (x->na > 0 && b->nka > 0)
                side_product(b, b->Br, b->Bi, b->nka, b->mapa, x->na, b->Er + x->ca, b->Ei + x->ca,
                             b->Wa, x->outa);
        }
    }
    return WR_OK;
}

/* (exact - grid sum) of the shear-wave tail at distance |k + D| s against
 * the hat at lag k (k = 0: the causal half hat), k = 0..M. */
static void cross_tail(const wr__inversion *inv, double h, double step, long D, int M, double mirror,
                       double *tail)
{
    double wgt = inv->dw / WR_PI, c = inv->c, cs = inv->cs, alpha = inv->alpha;
    size_t f;
    int k;
    /* the lags k >= 1 within the reach, |k + D| <= M (none for far wheels:
     * their tables then cost no tail sum) */
    long k_lo = -D - M > 1 ? -D - M : 1, k_hi = M - D < M ? M - D : M;
    /* The tail stands for G beyond f_max only where the shear wave has not
     * decayed, as over the self table's distances (<= M steps, kernel.c);
     * farther, G on the grid is already negligible at f_max, and the
     * model's truncated grid sum would only add its own ringing. */
    for (k = 0; k <= M; k++)
        tail[k] = labs(k + D) <= M ? wr__tail_hat(c, cs, alpha, fabs((double)(k + D)) * step, k, h)
                                   : 0.0;
    for (f = 0; f < inv->N; f++) {
        double om = wr__inversion_omega(inv, f), hat = wr__hat_ft(om, h);
        wr_cplx amp = c * hat / (I * om + alpha), e = 0, stp = 0, em = 0, stpm = 0;
        {
            wr_cplx h0 = wr__halfhat_ft(om, h);
            /* causal: the mirror image tail(-t) (the half hat at -t) */
            h0 = h0 + mirror * conj(h0);
            if (labs(D) <= M)
                tail[0] -= wgt * creal(c * h0 / (I * om + alpha) *
                                       cexp(-I * (om * fabs((double)D) * step / cs)));
        }
        for (k = (int)k_lo; k <= k_hi; k++) {
            /* phase w (k h - |k + D| s / c_s): linear in k on each side of
             * k = -D; restarted there and every 128 lags */
            if (k % 128 == 1 || k == k_lo || k + D == 0 || k + D == 1) {
                double d = fabs((double)(k + D)) * step;
                e = cexp(I * (om * (k * h - d / cs)));
                stp = cexp(I * (om * (h - (k + D >= 0 ? step : -step) / cs)));
                em = cexp(I * (om * (-k * h - d / cs)));
                stpm = cexp(I * (om * (-h - (k + D >= 0 ? step : -step) / cs)));
            }
            tail[k] -= wgt * creal(amp * (e + mirror * em));
            e *= stp;
            em *= stpm;
        }
    }
}

/* Im G at omega -> 0+ between receiver phase pr and source index sigma;
 * lpow[n][j] = lambda_j^n at 0+. */
static double head_g0(const wr_cplx (*R0)[2], const wr_cplx (*S0)[2], const wr_cplx (*lpow)[2],
                      long P, long pr, long sigma)
{
    wr_cplx g = 0;
    int j;
    long q = pmod(sigma, P);
    for (j = 0; j < 2; j++) {
        if (sigma <= pr)
            g += R0[pr][j] * S0[q][j] * lpow[(q - sigma) / P][j];
        else
            g += R0[q][j] * S0[pr][j] * lpow[(sigma - q) / P][j];
    }
    return cimag(g);
}

/* T[pr][k] for D (rows pr = 0..P-1, lags 0..M) from its grid sums. */
static int build_cross(xbuild *b, const xdiff *x, const double *head, double *T, wr_error *err)
{
    long P = b->P, D = x->D, M = b->M, pr, k;
    int st = WR_OK;
    double *tail = NULL;
    /* omega -> 0+: the base kernel's waves */
    const wr_cplx (*R0)[2] = (const wr_cplx (*)[2])b->waves->R0,
                  (*S0)[2] = (const wr_cplx (*)[2])b->waves->S0, *lam = b->waves->lam0;
    wr_cplx (*lpow)[2] = NULL;
    long npow = (labs(D) + M + P) / P + 2, n;
    tail = malloc((size_t)(M + 1) * sizeof *tail);
    lpow = malloc((size_t)npow * sizeof *lpow);
    if (!tail || !lpow) {
        st = wr__err(err, WR_ENOMEM, "out of memory for a %ld x %ld cross table", P, M + 1);
        goto done;
    }
    cross_tail(&b->inv, b->dt, b->step, D, (int)M, b->nw == 4 ? b->mirror : 0.0, tail);
    lpow[0][0] = lpow[0][1] = 1.0;
    for (n = 1; n < npow; n++) {
        lpow[n][0] = lpow[n - 1][0] * lam[0];
        lpow[n][1] = lpow[n - 1][1] * lam[1];
    }
    for (pr = 0; pr < P; pr++) {
        double *row = T + (size_t)pr * (M + 1);
        for (k = 0; k <= M; k++) {
            long sig = pr - k - D;
            double v;
            if (k == 0)
                v = x->k0[pr];
            else if (sig <= pr)
                v = x->outb[(size_t)pr * x->nb + (sig - x->sb)];
            else
                v = x->outa[(size_t)pr * x->na + (sig - x->sa)];
            /* causal: the head is odd in t, head(t) + mirror head(-t) =
             * (1 - mirror) head(t) */
            row[k] = v + tail[k] + head_g0(R0, S0, (const wr_cplx (*)[2])lpow, P, pr, sig) *
                                       (b->nw == 4 ? 1.0 - b->mirror : 1.0) * head[k];
        }
    }
done:
    free(tail);
    free(lpow);
    return st;
}

/* Everything an xbuild owns (NULL members included). */
static void xbuild_free(xbuild *b)
{
    double *arrays[] = {b->A0r, b->A0i, b->B0r, b->B0i, b->Ar, b->Ai,
                        b->Br, b->Bi, b->Cr, b->Ci, b->Er, b->Ei, b->Gr, b->Gi};
    size_t i;
    for (i = 0; b->dl && i < (size_t)b->nd; i++) {
        free(b->dl[i].outb);
        free(b->dl[i].outa);
        free(b->dl[i].k0);
        free(b->dl[i].keepb);
        free(b->dl[i].keepa);
    }
    for (i = 0; i < sizeof arrays / sizeof *arrays; i++)
        free(arrays[i]);
    free(b->dl);
    free(b->mapb);
    free(b->mapa);
}

/* ------------------------------------------------------------ the set */

void wr_kernel_set_destroy(wr_kernel_set *set)
{
    int i;
    if (!set)
        return;
    if (set->tab)
        for (i = 0; i < set->N * set->N; i++)
            free(set->tab[i]);
    free(set->tab);
    free(set->first);
    free(set->lags);
    free(set->offsets);
    free(set->A);
    wr_kernel_destroy(set->base);
    free(set);
}

/* Common checks: wheels, offsets as multiples of step, distinct.  Fills A. */
static int check_offsets(int wheels, const double *offsets, double step, long *A, wr_error *err)
{
    int i, j;
    if (wheels < 1 || wheels > 256)
        return wr__err(err, WR_EINVAL, "wheels = %d: must be in [1, 256]", wheels);
    if (!offsets)
        return wr__err(err, WR_EINVAL, "offsets is NULL");
    for (i = 0; i < wheels; i++) {
        double a = offsets[i], n;
        if (!wr__finite(a) || fabs(a) > 1e4)
            return wr__err(err, WR_EINVAL, "offsets[%d] = %g m: must be finite and within 1e4 m", i, a);
        n = floor(a / step + 0.5);
        if (fabs(a - n * step) > 1e-9 * fmax(step, fabs(a)))
            return wr__err(err, WR_EINVAL,
                           "offsets[%d] = %.10g m is not a multiple of the step %.10g m: the "
                           "nearest is %.10g m", i, a, step, n * step);
        A[i] = (long)n;
    }
    for (i = 0; i < wheels; i++)
        for (j = 0; j < i; j++)
            if (A[i] == A[j])
                return wr__err(err, WR_EINVAL, "offsets[%d] = offsets[%d] = %g m: wheels must be "
                               "at distinct positions", j, i, offsets[i]);
    return WR_OK;
}

static wr_kernel_set *set_alloc(int N, const double *offsets, wr_error *err)
{
    wr_kernel_set *s = calloc(1, sizeof *s);
    size_t NN = (size_t)N * N;
    if (s) {
        s->N = N;
        s->offsets = malloc((size_t)N * sizeof *s->offsets);
        s->A = malloc((size_t)N * sizeof *s->A);
        s->first = calloc(NN, sizeof *s->first);
        s->lags = calloc(NN, sizeof *s->lags);
        s->tab = calloc(NN, sizeof *s->tab);
    }
    if (!s || !s->offsets || !s->A || !s->first || !s->lags || !s->tab) {
        wr_kernel_set_destroy(s);
        wr__err(err, WR_ENOMEM, "out of memory for a %d-wheel kernel set", N);
        return NULL;
    }
    memcpy(s->offsets, offsets, (size_t)N * sizeof *offsets);
    return s;
}

/* Pair (i, j) gets rows (p + A_i) mod P of T[.][first .. first + lags). */
static int set_pair(wr_kernel_set *s, int i, int j, const double *T, int Tlags, int first, int lags,
                    wr_error *err)
{
    long P = s->P, p;
    size_t ij = (size_t)i * s->N + j;
    s->first[ij] = first;
    s->lags[ij] = lags;
    if (lags == 0)
        return WR_OK;
    if (!(s->tab[ij] = malloc((size_t)P * lags * sizeof(double))))
        return wr__err(err, WR_ENOMEM, "out of memory for table (%d, %d)", i, j);
    for (p = 0; p < P; p++)
        memcpy(s->tab[ij] + (size_t)p * lags, T + (size_t)pmod(p + s->A[i], P) * Tlags + first,
               (size_t)lags * sizeof(double));
    s->bytes += (size_t)P * lags * sizeof(double);
    return WR_OK;
}

/* ------------------------------------------------------------ create steps */

static int check_set_config(wr_kernel_set_config *sc, const wr_kernel_set_config *set_cfg,
                            int wheels, const double *offsets, wr_error *err)
{
    if (set_cfg)
        *sc = *set_cfg;
    else
        wr_kernel_set_config_init(sc);
    if (sc->causal != 0 && sc->causal != 1)
        return wr__err(err, WR_EINVAL, "causal = %d: must be 0 or 1", sc->causal);
    if (!wr__finite(sc->tolerance) || sc->tolerance < 0 || sc->tolerance > 1e-2)
        return wr__err(err, WR_EINVAL, "tolerance = %g: must be in [0, 1e-2]", sc->tolerance);
    if (sc->cross_precision != WR_CROSS_SINGLE && sc->cross_precision != WR_CROSS_DOUBLE &&
        sc->cross_precision != WR_CROSS_INT16)
        return wr__err(err, WR_EINVAL, "cross_precision = %d: must be WR_CROSS_SINGLE (%d), "
                       "WR_CROSS_DOUBLE (%d) or WR_CROSS_INT16 (%d)", sc->cross_precision,
                       WR_CROSS_SINGLE, WR_CROSS_DOUBLE, WR_CROSS_INT16);
    if (wheels < 1 || wheels > 256 || !offsets) {
        check_offsets(wheels, offsets, 1.0, NULL, err);
        return WR_EINVAL;
    }
    return WR_OK;
}

/* The single-wheel kernel; bad offsets are refused before the expensive
 * build when the step is known (not adjusted), after it otherwise.  With
 * cross tables to build (`shared`), the Bloch waves of every frequency
 * first: the base kernel and the cross tables use the same ones. */
static int base_kernel(wr_kernel_set *s, const wr_track *track, const wr_kernel_config *kernel_cfg,
                       const double *offsets, int shared, wr_kernel_config *kc,
                       wr_kernel_waves **waves, wr_error *err)
{
    if (kernel_cfg && !kernel_cfg->adjust_step && wr__finite(kernel_cfg->step) &&
        kernel_cfg->step > 0 && check_offsets(s->N, offsets, kernel_cfg->step, s->A, err))
        return WR_EINVAL;
    if (shared && !(*waves = wr_kernel_waves_create(track, kernel_cfg, err)))
        return err ? err->status : WR_EINVAL;
    if (!(s->base = *waves ? wr_kernel_create_with(track, *waves, kernel_cfg, err)
                           : wr_kernel_create(track, kernel_cfg, err)))
        return err ? err->status : WR_EINVAL;
    wr_kernel_size(s->base, &s->P, &s->M, &s->dt, &s->step);
    s->M -= 1;
    wr_kernel_get_config(s->base, kc);
    return check_offsets(s->N, offsets, s->step, s->A, err);
}

static double table_peak(const double *T, size_t n)
{
    double peak = 0;
    size_t i;
    for (i = 0; i < n; i++)
        peak = fmax(peak, fabs(T[i]));
    return peak;
}

/* Every wheel's self table from one [P][M + 1] table. */
static int self_tables(wr_kernel_set *s, const double *T, wr_error *err)
{
    int i, st;
    for (i = 0; i < s->N; i++)
        if ((st = set_pair(s, i, i, T, s->M + 1, 0, s->M + 1, err)))
            return st;
    return WR_OK;
}

/* The distinct offset differences (causal: the self tables, D = 0, first). */
static int offset_differences(const wr_kernel_set *s, int causal, long *Dlist)
{
    int nD = 0, i, j, d;
    if (causal)
        Dlist[nD++] = 0;
    for (i = 0; i < s->N; i++)
        for (j = 0; j < s->N; j++) {
            long D = s->A[i] - s->A[j];
            if (i == j)
                continue;
            for (d = 0; d < nD && Dlist[d] != D; d++)
                ;
            if (d == nD)
                Dlist[nD++] = D;
        }
    return nD;
}

/* The cross build's scalars and arrays for nD offset differences. */
static int xbuild_setup(xbuild *b, const wr_kernel_set *s, const wr_track *track,
                        const wr_kernel_config *kc, int causal, const long *Dlist, int nD)
{
    size_t rowb;
    int d;
    b->P = s->P;
    b->M = s->M;
    b->dt = s->dt;
    b->step = s->step;
    b->threads = kc->threads;
    b->impl = kc->builtin_product ? WR__PRODUCT_BUILTIN : WR__PRODUCT_AUTO;
    b->chunk = wr__product_chunk(b->impl);
    b->nw = causal ? 4 : 2;
    /* -1: g(t) - g(-t), which keeps Im G (passive).  (+1, g(t) + g(-t),
     * would keep Re G and the statics, but is not passive: tried, the
     * soft-pad bogie then diverges faster than with the truncated tables) */
    b->mirror = -1.0;
    wr__inversion_init(&b->inv, &track->cfg.rail, &kc->grid);
    b->R = (const wr_cplx (*)[2])b->waves->R;
    b->S = (const wr_cplx (*)[2])b->waves->S;
    b->lam = (const wr_cplx (*)[2])b->waves->lam;
    b->dl = calloc((size_t)nD, sizeof *b->dl);
    b->nd = nD;
    rowb = (size_t)s->P * 4 * b->chunk * sizeof(double);
    b->A0r = malloc(rowb);
    b->A0i = malloc(rowb);
    b->B0r = malloc(rowb);
    b->B0i = malloc(rowb);
    b->Ar = malloc(rowb);
    b->Ai = malloc(rowb);
    b->Br = malloc(rowb);
    b->Bi = malloc(rowb);
    if (!b->dl || !b->A0r || !b->A0i || !b->B0r || !b->B0i || !b->Ar || !b->Ai || !b->Br || !b->Bi)
        return WR_ENOMEM;
    for (d = 0; d < nD; d++)
        xdiff_geometry(b->dl + d, Dlist[d], s->P, s->M);
    return WR_OK;
}

/* The contiguous lag range [*first, *last] of T's entries above cut (NaN
 * kept, and refused by the caller); *last = -1 for none. */
static void lag_range(const wr_kernel_set *s, const double *T, double cut, int *first, int *last)
{
    int k;
    long p;
    *first = 0;
    *last = -1;
    for (k = 0; k <= s->M; k++) {
        double mx = 0;
        for (p = 0; p < s->P; p++)
            mx = fmax(mx, fabs(T[(size_t)p * (s->M + 1) + k]));
        if (!(mx <= cut)) {
            if (*last < 0)
                *first = k;
            *last = k;
        }
    }
}

/* The cross tables of offset difference D from its table T. */
static int cross_pairs(wr_kernel_set *s, long D, const double *T, double cut, wr_error *err)
{
    int first, last, i, j, st;
    size_t n;
    lag_range(s, T, cut, &first, &last);
    for (n = 0; n < (size_t)s->P * (s->M + 1); n++)
        if (!wr__finite(T[n]))
            return wr__err(err, WR_EINTERNAL, "cross table for offset difference %g m: entry %zu "
                           "is not finite", (double)D * s->step, n);
    for (i = 0; i < s->N; i++)
        for (j = 0; j < s->N; j++)
            if (i != j && s->A[i] - s->A[j] == D &&
                (st = set_pair(s, i, j, T, s->M + 1, last < 0 ? 0 : first,
                               last < 0 ? 0 : last - first + 1, err)))
                return st;
    return WR_OK;
}

/* The cross (and causal self) tables: one frequency pass for every D, one
 * product per D.  Rows of far D's frequency sums that move no entry by
 * more than 1e-3 of the lag cut's threshold are left out (xprune). */
static int build_tables(wr_kernel_set *s, xbuild *b, const wr_kernel_set_config *sc,
                        const long *Dlist, int nD, double peak, wr_error *err)
{
    size_t nt = (size_t)s->P * (s->M + 1);
    double *T = malloc(nt * sizeof *T), *head = malloc((size_t)(s->M + 1) * sizeof *head),
           *headtail = malloc((size_t)(s->M + 1) * sizeof *headtail);
    int d, st = (T && head && headtail) ? WR_OK : WR_ENOMEM;
    if (st)
        wr__err(err, st, "out of memory for a %d-wheel kernel set", s->N);
    if (!st) {
        /* the head's time weights (functions of k only) */
        wr__inversion_lag_corrections(&b->inv, s->dt, s->step, 0, s->M + 1, headtail, head);
        if (xprune(b, 1e-3 * sc->tolerance * table_peak(wr_kernel_table(s->base), nt)))
            st = wr__err(err, WR_ENOMEM, "out of memory for a %d-wheel kernel set", s->N);
    }
    if (!st)
        st = xgrid_sums(b, err);
    for (d = 0; !st && d < nD; d++) {
        if ((st = build_cross(b, b->dl + d, head, T, err)))
            break;
        if (Dlist[d] == 0) { /* causal self tables: all lags, and the peak for the cut */
            peak = fmax(peak, table_peak(T, nt));
            st = self_tables(s, T, err);
        } else
            st = cross_pairs(s, Dlist[d], T, sc->tolerance * peak, err);
    }
    free(T);
    free(head);
    free(headtail);
    return st;
}

wr_kernel_set *wr_kernel_set_create(const wr_track *track, const wr_kernel_config *kernel_cfg,
                                    int wheels, const double *offsets,
                                    const wr_kernel_set_config *set_cfg, wr_error *err)
{
    wr_kernel_set *s = NULL;
    wr_kernel_set_config sc;
    wr_kernel_config kc;
    xbuild b;
    long *Dlist = NULL;
    double peak = 0;
    int nD = 0, st;
    memset(&b, 0, sizeof b);
    if (check_set_config(&sc, set_cfg, wheels, offsets, err) ||
        !(s = set_alloc(wheels, offsets, err)))
        return NULL;
    s->cross_precision = sc.cross_precision;
    /* cross tables (offset differences) exist with a second wheel or causal tables */
    if ((st = base_kernel(s, track, kernel_cfg, offsets, wheels > 1 || sc.causal, &kc, &b.waves, err)))
        goto fail;
    if (!sc.causal) {
        peak = table_peak(wr_kernel_table(s->base), (size_t)s->P * (s->M + 1));
        if ((st = self_tables(s, wr_kernel_table(s->base), err)))
            goto fail;
    }
    if (!(Dlist = malloc(((size_t)wheels * wheels + 1) * sizeof *Dlist)))
        goto nomem;
    nD = offset_differences(s, sc.causal, Dlist);
    if (nD > 0 && !b.waves) { /* base_kernel shares its waves whenever cross tables exist */
        st = wr__err(err, WR_EINTERNAL, "kernel set: cross tables without the base kernel's waves");
        goto fail;
    }
    if (nD > 0 && xbuild_setup(&b, s, track, &kc, sc.causal, Dlist, nD))
        goto nomem;
    if (nD > 0 && (st = build_tables(s, &b, &sc, Dlist, nD, peak, err)))
        goto fail;
    wr__err(err, WR_OK, "%s", "");
    goto done;
nomem:
    wr__err(err, WR_ENOMEM, "out of memory for a %d-wheel kernel set", wheels);
fail:
    wr_kernel_set_destroy(s);
    s = NULL;
done:
    xbuild_free(&b);
    wr_kernel_waves_destroy(b.waves);
    free(Dlist);
    return s;
}

wr_kernel_set *wr_kernel_set_from_tables(int wheels, const double *offsets, int phases, double dt,
                                         double step, const int *lag_first, const int *lags,
                                         const double *const *tables, wr_error *err)
{
    wr_kernel_set *s;
    int i, j, k;
    if (!wr__finite(step) || step <= 0 || !wr__finite(dt) || dt <= 0) {
        wr__err(err, WR_EINVAL, "dt = %g s, step = %g m: must be positive and finite", dt, step);
        return NULL;
    }
    if (phases < 1 || phases > 1000000) {
        wr__err(err, WR_EINVAL, "phases = %d: must be in [1, 1e6]", phases);
        return NULL;
    }
    if (wheels < 1 || wheels > 256 || !offsets) {
        check_offsets(wheels, offsets, step, NULL, err);
        return NULL;
    }
    if (!lag_first || !lags || !tables) {
        wr__err(err, WR_EINVAL, "%s is NULL", !lag_first ? "lag_first" : !lags ? "lags" : "tables");
        return NULL;
    }
    if (!(s = set_alloc(wheels, offsets, err)))
        return NULL;
    if (check_offsets(wheels, offsets, step, s->A, err))
        goto fail;
    s->P = phases;
    s->dt = dt;
    s->step = step;
    for (i = 0; i < wheels; i++)
        for (j = 0; j < wheels; j++) {
            int ij = i * wheels + j, f = lag_first[ij], L = lags[ij];
            size_t m;
            if (f < 0 || L < 0 || (double)f + L > 1e8 || (double)phases * L > 268435456.0 ||
                (L > 0 && !tables[ij]) || (i == j && (f != 0 || L < 1))) {
                wr__err(err, WR_EINVAL, "pair (%d, %d): lag_first = %d, lags = %d%s: need lag_first "
                        ">= 0, lags >= 0 (self pairs: 0 and >= 1), a table when lags > 0",
                        i, j, f, L, (L > 0 && !tables[ij]) ? ", table NULL" : "");
                goto fail;
            }
            for (m = 0; m < (size_t)phases * L; m++)
                if (!wr__finite(tables[ij][m])) {
                    wr__err(err, WR_EINVAL, "table (%d, %d)[%zu] = %g: must be finite", i, j, m,
                            tables[ij][m]);
                    goto fail;
                }
            if (i == j && L - 1 > s->M)
                s->M = L - 1;
        }
    for (i = 0; i < wheels; i++)
        if (lags[i * wheels + i] != s->M + 1) {
            wr__err(err, WR_EINVAL, "self table %d has %d lags, self table of another wheel %d: "
                    "all must have the same", i, lags[i * wheels + i], s->M + 1);
            goto fail;
        }
    for (i = 0; i < wheels; i++)
        for (j = 0; j < wheels; j++) {
            int ij = i * wheels + j;
            size_t bytes = (size_t)phases * lags[ij] * sizeof(double);
            s->first[ij] = lag_first[ij];
            s->lags[ij] = lags[ij];
            if (!lags[ij])
                continue;
            if (!(s->tab[ij] = malloc(bytes))) {
                wr__err(err, WR_ENOMEM, "out of memory for table (%d, %d)", i, j);
                goto fail;
            }
            memcpy(s->tab[ij], tables[ij], bytes);
            s->bytes += bytes;
        }
    /* the single-wheel kernel: wheel 0's self table at the reference phase
     * (the table itself when wheel 0 is there: every single-wheel stepper) */
    if (pmod(s->A[0], phases) == 0) {
        if (!(s->base = wr_kernel_from_table(phases, s->M + 1, dt, step, s->tab[0], err)))
            goto fail;
    } else {
        double *K0 = malloc((size_t)phases * (s->M + 1) * sizeof *K0);
        long p;
        if (!K0) {
            wr__err(err, WR_ENOMEM, "out of memory");
            goto fail;
        }
        for (p = 0; p < phases; p++)
            memcpy(K0 + (size_t)pmod(p + s->A[0], phases) * (s->M + 1), s->tab[0] + (size_t)p * (s->M + 1),
                   (size_t)(s->M + 1) * sizeof *K0);
        s->base = wr_kernel_from_table(phases, s->M + 1, dt, step, K0, err);
        free(K0);
        if (!s->base)
            goto fail;
    }
    (void)k;
    wr__err(err, WR_OK, "%s", "");
    return s;
fail:
    wr_kernel_set_destroy(s);
    return NULL;
}

int wr_kernel_set_wheels(const wr_kernel_set *set) { return set ? set->N : 0; }

void wr_kernel_set_size(const wr_kernel_set *set, int *phases, int *lags, double *dt, double *step)
{
    if (phases)
        *phases = set ? set->P : 0;
    if (lags)
        *lags = set ? set->M + 1 : 0;
    if (dt)
        *dt = set ? set->dt : 0.0;
    if (step)
        *step = set ? set->step : 0.0;
}

double wr_kernel_set_offset(const wr_kernel_set *set, int i)
{
    return (set && i >= 0 && i < set->N) ? set->offsets[i] : 0.0;
}

const double *wr_kernel_set_table(const wr_kernel_set *set, int i, int j, int *lag_first, int *lags)
{
    size_t ij;
    if (lag_first)
        *lag_first = 0;
    if (lags)
        *lags = 0;
    if (!set || i < 0 || j < 0 || i >= set->N || j >= set->N)
        return NULL;
    ij = (size_t)i * set->N + j;
    if (lag_first)
        *lag_first = set->first[ij];
    if (lags)
        *lags = set->lags[ij];
    return set->tab[ij];
}

size_t wr_kernel_set_bytes(const wr_kernel_set *set) { return set ? set->bytes : 0; }

int wr_kernel_set_cross_precision(const wr_kernel_set *set)
{
    return set ? set->cross_precision : WR_CROSS_SINGLE;
}

const wr_kernel *wr_kernel_set_kernel(const wr_kernel_set *set) { return set ? set->base : NULL; }
