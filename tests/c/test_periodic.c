/* test_periodic.c — the exact infinite-periodic receptance against
 * independent methods, analytic limits and symmetries.
 *
 * Tolerances: the exact solver works in double precision with transfer
 * matrices whose condition number is at most exp(2 k l) ~ 1e5 for the paper
 * cells below 5 kHz, so ~1e-11 relative is its expected accuracy.  The
 * finite-row reference is truncated: its error is about |lambda|^(2N) for N
 * cells each side, so the row length is chosen per frequency from the
 * slowest Bloch decay to put that below 1e-10; the 1e-8 bound
 * then has two orders of margin for both methods' rounding.
 *
 * Long cells (the last tests) never form the transfer matrix; their
 * rounding grows with the number of pieces, ~1e-12 for 60 m, so 1e-9
 * (against the single bay) and 1e-8 (against the finite-track solver) keep
 * two or more orders of margin.
 */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wr_decay.h"
#include "wr_finite.h"
#include "wr_green.h"
#include "wrtest.h"


#define exact wrt_periodic_at

static double slowest_decay(wr_periodic *p, double f)
{
    double lam[8];
    wr_periodic_set_omega(p, WRT_TWO_PI * f);
    wr_periodic_bloch(p, lam);
    return fmax(hypot(lam[0], lam[1]), hypot(lam[2], lam[3]));
}

/* Reference by superposition over a finite row, long enough for 1e-10. */
static void against_row(int pad, double bay, int dampers)
{
    static const double freqs[] = {20, 63, 200, 630, 1070, 2000, 3150, 5000, 8000, 15000};
    wr_track *t = wrt_paper_track(pad, bay, dampers);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double worst = 0, wf = 0;
    size_t i;
    for (i = 0; i < sizeof freqs / sizeof freqs[0]; i++) {
        double f = freqs[i], lam = slowest_decay(p, f), x[3], ref[6];
        int n = (int)ceil(log(1e-10) / (2 * log(lam))) + 5, j;
        /* receivers: mid-bay, on the sleeper, two cells away; source off-centre */
        double xi = 0.31 * bay;
        x[0] = 0.5 * bay;
        x[1] = 0.0;
        x[2] = 2.37 * bay;
        if (n > 700)
            n = 700;
        if (wr_row_receptance(t, n, WRT_TWO_PI * f, xi, 3, x, ref, NULL) != WR_OK) {
            worst = INFINITY;
            break;
        }
        for (j = 0; j < 3; j++) {
            double e = wrt_relerr(exact(p, f, x[j], xi), WRT_C(ref, j));
            if (!(e <= worst)) {
                worst = e;
                wf = f;
            }
        }
    }
    wrt_check(worst <= 1e-8,
              "exact vs finite-row superposition, %s pad, bay %.3f, dampers %d, 20 Hz-15 kHz: "
              "max rel err %.2e (at %.0f Hz) <= 1e-8",
              pad == WR_PAD_STIFF ? "stiff" : "soft", bay, dampers, worst, wf);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* The reference itself converges as the row grows (its error ~ lambda^2N). */
static void row_convergence(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double f = 1070, x = 0.272, g[2], e[3];
    int ns[3] = {25, 50, 100}, i;
    double complex ex = exact(p, f, x, x);
    for (i = 0; i < 3; i++) {
        wr_row_receptance(t, ns[i], WRT_TWO_PI * f, x, 1, &x, g, NULL);
        e[i] = wrt_relerr(WRT_C(g, 0), ex);
    }
    wrt_check(e[1] < 0.2 * e[0] && e[2] < 0.2 * e[1],
              "finite-row error shrinks with the row at 1070 Hz: %.2e (51 supports) > %.2e (101) > "
              "%.2e (201)", e[0], e[1], e[2]);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* A cell with no attachment is the free rail: the Bloch machinery must give
 * the closed-form Green's function, across many cells, w and theta. */
static void free_rail(void)
{
    wr_track_config c;
    wr_track *t;
    wr_periodic *p;
    double worst = 0, worst_t = 0, fs[] = {3, 47, 610, 5200, 14000};
    size_t i;
    int j;
    wr_track_config_init(&c);
    c.bay = 0.613;
    t = wr_track_create(&c, NULL);
    p = wr_periodic_create(t, NULL);
    for (i = 0; i < 5; i++) {
        double x[4] = {0.2, 0.9, 3.1, -1.7}, xi = 0.4, dx[4], g[8], th[8], gf[8], tf[8];
        wr_periodic_set_omega(p, WRT_TWO_PI * fs[i]);
        wr_periodic_set_source(p, xi);
        wr_periodic_eval(p, 4, x, g, th);
        for (j = 0; j < 4; j++)
            dx[j] = x[j] - xi;
        wr_rail_free_receptance(&c.rail, 0, 0, WRT_TWO_PI * fs[i], 4, dx, gf, tf, NULL);
        for (j = 0; j < 4; j++) {
            worst = fmax(worst, wrt_relerr(WRT_C(g, j), WRT_C(gf, j)));
            worst_t = fmax(worst_t, wrt_relerr(WRT_C(th, j), WRT_C(tf, j)));
        }
    }
    wrt_check(worst <= 1e-10, "free rail: exact periodic solver = closed form, w rel err %.2e <= 1e-10",
              worst);
    wrt_check(worst_t <= 1e-10,
              "free rail: rotation response = closed form, rel err %.2e <= 1e-10", worst_t);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* Euler-Bernoulli limit: with kappa G S -> infinity the point receptance of
 * the free rail tends to the Rayleigh-beam closed form
 * G(0) = (1/k2 - 1/k1) / (2 EI (k1^2 - k2^2)), EI k^4 + w^2 rho I k^2 - w^2 m = 0,
 * derived from w alone (no shear).  The shear correction is O(EI k^2/kGS),
 * so with kappa*G scaled by 1e8 the error must be below ~1e-7 at 1 kHz. */
static void euler_bernoulli_limit(void)
{
    wr_track_config c;
    wr_track *t;
    wr_periodic *p;
    double f = 1000, om = WRT_TWO_PI * f, EIr, m, rI;
    double complex EI, nu, mu, disc, s1, s2, k1, k2, want, got;
    wr_track_config_init(&c);
    c.rail.G *= 1e8;
    t = wr_track_create(&c, NULL);
    p = wr_periodic_create(t, NULL);
    EIr = c.rail.E * c.rail.second_moment;
    m = c.rail.rho * c.rail.area;
    rI = c.rail.rho * c.rail.second_moment;
    EI = EIr * (1 + I * c.rail.eta);
    nu = om * om * rI;
    mu = om * om * m;
    disc = csqrt(nu * nu + 4 * EI * mu);
    s1 = (-nu + disc) / (2 * EI);
    s2 = (-nu - disc) / (2 * EI);
    k1 = csqrt(s1);
    k2 = csqrt(s2);
    want = (1 / k2 - 1 / k1) / (2 * EI * (s1 - s2));
    got = exact(p, f, 0.1, 0.1);
    wrt_rel(got, want, 1e-7, "Euler-Bernoulli (Rayleigh) limit of the free rail at 1 kHz");
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* Winkler limit: springs k = s*b every b metres tend to a continuous
 * foundation s as b -> 0; the discreteness error falls like b^2. */
static void winkler_limit(void)
{
    double s = 1.1e8, f = 137, bays[3] = {0.08, 0.04, 0.02}, err[3], gf[2], dx = 0;
    wr_track_config c;
    int i;
    wr_track_config_init(&c);
    wr_rail_free_receptance(&c.rail, s, 0.2, WRT_TWO_PI * f, 1, &dx, gf, NULL, NULL);
    for (i = 0; i < 3; i++) {
        wr_attachment a = wr_attachment_spring(0.0, s * bays[i], 0.2);
        wr_track *t;
        wr_periodic *p;
        c.bay = bays[i];
        c.n_attachments = 0;
        wr_track_config_add(&c, &a);
        t = wr_track_create(&c, NULL);
        p = wr_periodic_create(t, NULL);
        err[i] = wrt_relerr(exact(p, f, 0.5 * bays[i], 0.5 * bays[i]), WRT_C(gf, 0));
        wr_periodic_destroy(p);
        wr_track_destroy(t);
    }
    wr_track_config_free(&c);
    wrt_check(err[2] < 1e-4 && err[1] < 0.3 * err[0] && err[2] < 0.3 * err[1],
              "Winkler limit: rel err %.2e, %.2e, %.2e for bays 0.08, 0.04, 0.02 m (O(b^2))", err[0],
              err[1], err[2]);
}

/* Static reference: a long free-free rail on the supports, exact static
 * Timoshenko elements (cubic w is exact for point loads), dense complex
 * solve.  Gives G(omega = 0) with real stiffnesses and G(0+) with the
 * hysteretic ones; 120 cells each side leave exp(-beta*65 m) ~ 1e-30. */
static double complex static_fe(const wr_track_config *c, int hysteretic, double xi_frac,
                                double x_frac)
{
    enum { NC = 120 };
    const int ncell = 2 * NC + 1, nodes_per_cell = 3; /* sleeper, xi, mid-bay/x */
    int nn = ncell * nodes_per_cell + 1, ndof = 2 * nn, i, j, k, cell;
    double *xs = malloc((size_t)nn * sizeof *xs), l = c->bay;
    double complex *K = calloc((size_t)ndof * ndof, sizeof *K), *b = calloc((size_t)ndof, sizeof *b);
    double complex sgn = hysteretic ? I : 0, EI, kGS, res;
    int src = -1, rec = -1;
    EI = c->rail.E * c->rail.second_moment * (1 + sgn * c->rail.eta);
    kGS = c->rail.kappa * c->rail.G * c->rail.area * (1 + sgn * c->rail.eta);
    for (cell = 0; cell < ncell; cell++) {
        double x0 = (cell - NC) * l;
        double p1 = fmin(xi_frac, x_frac), p2 = fmax(xi_frac, x_frac);
        if (p2 == p1) /* x = xi: one node, plus a distinct spare one */
            p2 = 0.5 * (p1 + 1.0);
        xs[3 * cell] = x0;
        xs[3 * cell + 1] = x0 + p1 * l;
        xs[3 * cell + 2] = x0 + p2 * l;
    }
    xs[nn - 1] = (ncell - NC) * l;
    for (i = 0; i + 1 < nn; i++) {
        double L = xs[i + 1] - xs[i];
        double complex phi, e[4][4], cst;
        int d[4] = {2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3};
        phi = 12 * EI / (kGS * L * L);
        cst = EI / ((1 + phi) * L * L * L);
        e[0][0] = 12; e[0][1] = 6 * L; e[0][2] = -12; e[0][3] = 6 * L;
        e[1][1] = (4 + phi) * L * L; e[1][2] = -6 * L; e[1][3] = (2 - phi) * L * L;
        e[2][2] = 12; e[2][3] = -6 * L;
        e[3][3] = (4 + phi) * L * L;
        for (j = 0; j < 4; j++)
            for (k = 0; k < j; k++)
                e[j][k] = e[k][j];
        for (j = 0; j < 4; j++)
            for (k = 0; k < 4; k++)
                K[d[j] * ndof + d[k]] += cst * e[j][k];
    }
    for (i = 0; i < nn; i++) {
        double r = xs[i] - floor(xs[i] / l + 0.5) * l;
        if (fabs(r) < 1e-12 * l) { /* sleeper node */
            const wr_attachment *a = &c->attachments[0];
            double complex kp = a->param[0] * (1 + sgn * a->param[1]), kb = a->param[3] * (1 + sgn * a->param[4]);
            K[(2 * i) * ndof + 2 * i] += kp * kb / (kp + kb);
        }
        if (i / 3 == NC && src < 0 && fabs(xs[i] - (xs[3 * NC] + xi_frac * l)) < 1e-12)
            src = i;
        if (i / 3 == NC && fabs(xs[i] - (xs[3 * NC] + x_frac * l)) < 1e-12)
            rec = i;
    }
    b[2 * src] = 1.0;
    /* dense Gaussian elimination (the matrix is SPD-like, no pivoting needed) */
    for (k = 0; k < ndof; k++)
        for (i = k + 1; i < ndof && i <= k + 8; i++) {
            double complex fct = K[i * ndof + k] / K[k * ndof + k];
            if (fct == 0)
                continue;
            for (j = k; j < ndof && j <= k + 8; j++)
                K[i * ndof + j] -= fct * K[k * ndof + j];
            b[i] -= fct * b[k];
        }
    for (i = ndof - 1; i >= 0; i--) {
        double complex sum = b[i];
        for (j = i + 1; j < ndof && j <= i + 8; j++)
            sum -= K[i * ndof + j] * b[j];
        b[i] = sum / K[i * ndof + i];
    }
    res = b[2 * rec];
    free(xs);
    free(K);
    free(b);
    return res;
}

static void static_limit(void)
{
    wr_track_config c;
    wr_track *t;
    wr_periodic *p;
    double complex g0, g0p, r0, r0p, gx, rx;
    wr_track_config_paper(&c, WR_PAD_STIFF, 0.544, 0);
    t = wr_track_create(&c, NULL);
    p = wr_periodic_create(t, NULL);
    g0 = exact(p, 0.0, 0.272, 0.272);
    r0 = static_fe(&c, 0, 0.5, 0.5);
    wrt_rel(g0, r0, 1e-10, "static deflection (omega = 0, real stiffness) = static FE rail");
    wrt_check(cimag(g0) == 0 || fabs(cimag(g0)) < 1e-14 * creal(g0),
              "static point receptance is real and positive: %.6e %+.1ei m/N", creal(g0), cimag(g0));
    /* omega -> 0+: hysteretic stiffnesses, inertia ~ w^2 m / k ~ 1e-18 */
    g0p = exact(p, 1e-7, 0.272, 0.272);
    r0p = static_fe(&c, 1, 0.5, 0.5);
    wrt_rel(g0p, r0p, 1e-10, "omega -> 0+ limit (hysteretic, 1e-7 Hz) = static FE rail");
    gx = exact(p, 0.0, 0.1, 0.2);
    rx = static_fe(&c, 0, 0.2 / 0.544, 0.1 / 0.544);
    wrt_rel(gx, rx, 1e-10, "static transfer receptance x = 0.1 m, xi = 0.2 m = static FE rail");
    /* sub-Hz frequencies where superposition loses all digits: smooth */
    {
        double complex a = exact(p, 1e-3, 0.272, 0.272), b = exact(p, 1e-2, 0.272, 0.272);
        wrt_check(wrt_relerr(a, g0p) < 1e-9 && wrt_relerr(b, g0p) < 1e-7,
                  "G at 1e-3 and 1e-2 Hz tends smoothly to G(0+): %.1e, %.1e", wrt_relerr(a, g0p),
                  wrt_relerr(b, g0p));
    }
    wr_periodic_destroy(p);
    wr_track_destroy(t);
    wr_track_config_free(&c);
}

static void symmetries(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_SOFT, 0.594, 1);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double worst_r = 0, worst_p = 0, worst_h = 0, fs[] = {31, 420, 1013, 2890, 7300};
    double pts[4] = {0.0, 0.1337, 0.297, 1.9};
    int i, a, b;
    for (i = 0; i < 5; i++)
        for (a = 0; a < 4; a++)
            for (b = 0; b < 4; b++) {
                double f = fs[i], x = pts[a] - 0.77, xi = pts[b];
                double complex g = exact(p, f, x, xi);
                worst_r = fmax(worst_r, wrt_relerr(exact(p, f, xi, x), g));
                worst_p = fmax(worst_p, wrt_relerr(exact(p, f, x + 3 * 0.594, xi + 3 * 0.594), g));
                worst_h = fmax(worst_h, wrt_relerr(exact(p, -f, x, xi), conj(g)));
            }
    wrt_check(worst_r <= 1e-10, "reciprocity G(x, xi) = G(xi, x): max rel err %.2e <= 1e-10", worst_r);
    wrt_check(worst_p <= 1e-10, "periodicity G(x + 3l, xi + 3l) = G(x, xi): max rel err %.2e",
              worst_p);
    wrt_check(worst_h <= 1e-13, "Hermitian symmetry G(-w) = conj G(w): max rel err %.2e", worst_h);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* The Bloch eigenvalues are roots of det(T - lambda) and come in pairs
 * because that polynomial is palindromic; check both on the physical T. */
static void bloch_pairing(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double fs[] = {15, 333, 1070, 4400, 9000}, worst_pal = 0, worst_root = 0;
    int i, j, k;
    for (i = 0; i < 5; i++) {
        double Tr[32], lam[8];
        double complex T[16], c1, c3, det, l, M[16];
        wr_periodic_set_omega(p, WRT_TWO_PI * fs[i]);
        wr_periodic_transfer(p, Tr);
        wr_periodic_bloch(p, lam);
        for (j = 0; j < 16; j++)
            T[j] = Tr[2 * j] + I * Tr[2 * j + 1];
        /* similarity-invariant coefficients: trace and sum of 3x3 minors
         * (= trace of T^-1 when det = 1) are computed in the scaled basis */
        {
            double d[4];
            d[0] = 1 / 0.544; d[1] = 1; d[2] = 0.544 * 0.544 / (210e9 * 18.16e-6);
            d[3] = 0.544 / (210e9 * 18.16e-6);
            for (j = 0; j < 4; j++)
                for (k = 0; k < 4; k++)
                    M[4 * j + k] = T[4 * j + k] * d[j] / d[k];
        }
        /* det via Gaussian elimination; c3 = -trace; c1 = -det * trace(T^-1) */
        {
            double complex A[16], inv_tr = 0;
            int r;
            memcpy(A, M, sizeof A);
            c3 = -(M[0] + M[5] + M[10] + M[15]);
            det = 1;
            for (r = 0; r < 4; r++) {
                int q, s;
                det *= A[5 * r];
                for (q = r + 1; q < 4; q++) {
                    double complex fct = A[4 * q + r] / A[5 * r];
                    for (s = r; s < 4; s++)
                        A[4 * q + s] -= fct * A[4 * r + s];
                }
            }
            for (j = 0; j < 4; j++) {
                double complex e[4] = {0, 0, 0, 0}, B[16];
                e[j] = 1;
                memcpy(B, M, sizeof B);
                /* solve M y = e_j with a tiny local elimination */
                for (r = 0; r < 4; r++) {
                    int q, s, piv = r;
                    for (q = r + 1; q < 4; q++)
                        if (cabs(B[4 * q + r]) > cabs(B[4 * piv + r]))
                            piv = q;
                    for (s = 0; s < 4; s++) {
                        double complex tmp = B[4 * r + s];
                        B[4 * r + s] = B[4 * piv + s];
                        B[4 * piv + s] = tmp;
                    }
                    { double complex tmp = e[r]; e[r] = e[piv]; e[piv] = tmp; }
                    for (q = r + 1; q < 4; q++) {
                        double complex fct = B[4 * q + r] / B[5 * r];
                        for (s = r; s < 4; s++)
                            B[4 * q + s] -= fct * B[4 * r + s];
                        e[q] -= fct * e[r];
                    }
                }
                for (r = 3; r >= 0; r--) {
                    double complex sum = e[r];
                    for (k = r + 1; k < 4; k++)
                        sum -= B[4 * r + k] * e[k];
                    e[r] = sum / B[5 * r];
                }
                inv_tr += e[j];
            }
            c1 = -det * inv_tr;
        }
        worst_pal = fmax(worst_pal, fmax(cabs(det - 1), cabs(c1 - c3) / (cabs(c3) + 1)));
        for (j = 0; j < 4; j++) {
            double complex A[16], d = 1;
            int r, q, s;
            l = lam[2 * j] + I * lam[2 * j + 1];
            memcpy(A, M, sizeof A);
            for (r = 0; r < 4; r++)
                A[5 * r] -= l;
            for (r = 0; r < 4; r++) {
                int piv = r;
                for (q = r + 1; q < 4; q++)
                    if (cabs(A[4 * q + r]) > cabs(A[4 * piv + r]))
                        piv = q;
                if (piv != r) {
                    d = -d;
                    for (s = 0; s < 4; s++) {
                        double complex tmp = A[4 * r + s];
                        A[4 * r + s] = A[4 * piv + s];
                        A[4 * piv + s] = tmp;
                    }
                }
                d *= A[5 * r];
                for (q = r + 1; q < 4; q++) {
                    double complex fct = A[4 * q + r] / A[5 * r];
                    for (s = r; s < 4; s++)
                        A[4 * q + s] -= fct * A[4 * r + s];
                }
            }
            /* |det(T - lambda)| relative to the product of the other root gaps */
            {
                double complex gap = 1;
                for (k = 0; k < 4; k++)
                    if (k != j)
                        gap *= (lam[2 * k] + I * lam[2 * k + 1]) - l;
                worst_root = fmax(worst_root, cabs(d) / cabs(gap));
            }
        }
        for (j = 0; j < 2; j++) {
            double complex a = lam[2 * j] + I * lam[2 * j + 1], b = lam[2 * j + 4] + I * lam[2 * j + 5];
            worst_pal = fmax(worst_pal, cabs(a * b - 1));
        }
    }
    wrt_check(worst_pal <= 1e-9,
              "cell transfer matrix: det = 1 and palindromic characteristic polynomial (pairs "
              "lambda, 1/lambda): max dev %.2e", worst_pal);
    wrt_check(worst_root <= 1e-6,
              "Bloch eigenvalues are roots of det(T - lambda): max |root error| %.2e", worst_root);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* x or xi exactly on an attachment: w and theta are continuous there. */
static void on_attachments(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    wr_periodic *p = wr_periodic_create(t, NULL);
    double worst = 0, pts[] = {0.0, 0.272, 0.544, -0.544}, fs[] = {80, 1000, 6000};
    int i, j;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) {
            double a = pts[j], h = 1e-9;
            double complex g = exact(p, fs[i], a, a), gl = exact(p, fs[i], a - h, a),
                           gr = exact(p, fs[i], a + h, a), gs = exact(p, fs[i], 0.1, a),
                           gsl = exact(p, fs[i], 0.1, a - h);
            worst = fmax(worst, fmax(wrt_relerr(gl, g), wrt_relerr(gr, g)));
            worst = fmax(worst, wrt_relerr(gsl, gs));
        }
    /* a 1 nm shift changes G by |dG/dx| h, with |dG/dx| / |G| below ~20 /m
     * for these waves: 2e-8; 1e-7 flags a jump */
    wrt_check(worst <= 1e-7,
              "receiver/source exactly on a sleeper or damper: continuous within 1 nm (rel %.2e)",
              worst);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* Far above the Timoshenko second cut-off (~6 kHz) the point receptance of
 * the rail tends to that of a pure shear beam, -i / (2 w sqrt(kGS m)): the
 * displacement impulse response starts with a finite step (the inversion's
 * closed-form tail relies on it).  The deviation must shrink as the frequency grows. */
static void high_frequency(void)
{
    wr_track_config c;
    double f[2] = {2e5, 2e6}, e[2], dx = 0, g[2];
    int i;
    wr_track_config_init(&c);
    for (i = 0; i < 2; i++) {
        double om = WRT_TWO_PI * f[i], kGS = c.rail.kappa * c.rail.G * c.rail.area;
        double complex want = -I / (2 * om * csqrt(kGS * (1 + I * c.rail.eta) * c.rail.rho * c.rail.area));
        wr_rail_free_receptance(&c.rail, 0, 0, om, 1, &dx, g, NULL, NULL);
        e[i] = wrt_relerr(WRT_C(g, 0), want);
    }
    wrt_check(e[0] < 1e-2 && e[1] < 0.5 * e[0],
              "free rail point receptance approaches the shear-wave asymptote "
              "-i/(2 w sqrt(kGS m)): rel dev %.2e at 200 kHz, %.2e at 2 MHz", e[0], e[1]);
}

/* Each rail, bay and attachment parameter out of range: refused with a
 * message naming it. */
static void refuses_bad_track_parameters(void)
{
    wr_track_config c;
    wr_error e;
    wr_track *t;
    struct {
        const char *name;
        int field;
        double value;
    } cases[] = {{"rail.E", 0, -1}, {"rail.G", 1, 0}, {"rail.rho", 2, NAN}, {"rail.area", 3, INFINITY},
                 {"rail.second_moment", 4, -2}, {"rail.kappa", 5, 0}, {"rail.eta", 6, 0},
                 {"bay", 7, -0.5}, {"attachments[0].k_pad", 8, 0}, {"attachments[0].eta_pad", 9, -0.1},
                 {"attachments[0].m_sleeper", 10, NAN}, {"attachments[0].k_ballast", 11, -4e7},
                 {"attachments[1].m2", 12, 0}, {"attachments[1].x", 13, 0.544},
                 {"attachments[0].x", 14, -0.01}};
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        wr_track_config_paper(&c, WR_PAD_STIFF, 0.544, 1);
        switch (cases[i].field) {
        case 0: c.rail.E = cases[i].value; break;
        case 1: c.rail.G = cases[i].value; break;
        case 2: c.rail.rho = cases[i].value; break;
        case 3: c.rail.area = cases[i].value; break;
        case 4: c.rail.second_moment = cases[i].value; break;
        case 5: c.rail.kappa = cases[i].value; break;
        case 6: c.rail.eta = cases[i].value; break;
        case 7: c.bay = cases[i].value; break;
        case 8: c.attachments[0].param[0] = cases[i].value; break;
        case 9: c.attachments[0].param[1] = cases[i].value; break;
        case 10: c.attachments[0].param[2] = cases[i].value; break;
        case 11: c.attachments[0].param[3] = cases[i].value; break;
        case 12: c.attachments[1].param[5] = cases[i].value; break;
        case 13: c.attachments[1].x = cases[i].value; break;
        default: c.attachments[0].x = cases[i].value; break;
        }
        memset(&e, 0, sizeof e);
        t = wr_track_create(&c, &e);
        wrt_check(t == NULL && e.status == WR_EINVAL && strstr(e.message, cases[i].name) != NULL,
                  "bad %s = %g refused: \"%s\"", cases[i].name, cases[i].value, e.message);
        wr_track_destroy(t);
        wr_track_config_free(&c);
    }
}

static void refuses_bad_attachment_lists(void)
{
    wr_track_config c;
    wr_error e;
    wr_track *t;

    wr_track_config_paper(&c, WR_PAD_STIFF, 0.544, 1);
    c.attachments[1].x = 0.0;
    t = wr_track_create(&c, &e);
    wrt_check(!t && strstr(e.message, "coincide"), "coinciding attachments refused: \"%s\"", e.message);
    c.attachments[1].x = 0.272;
    c.attachments[1].kind = 7;
    t = wr_track_create(&c, &e);
    wrt_check(!t && strstr(e.message, "kind"), "unknown attachment kind refused: \"%s\"", e.message);
    c.n_attachments = -1;
    t = wr_track_create(&c, &e);
    wrt_check(!t && strstr(e.message, "n_attachments = -1"), "negative n_attachments refused: "
              "\"%s\"", e.message);
    c.n_attachments = c.capacity + 1;
    t = wr_track_create(&c, &e);
    wrt_check(!t && strstr(e.message, "capacity"), "n_attachments beyond an owned array's "
              "capacity refused: \"%s\"", e.message);
    c.n_attachments = 2;
    wr_track_config_free(&c);
    t = wr_track_create(NULL, &e);
    wrt_check(!t && e.status == WR_EINVAL, "NULL config refused");
    wrt_check(wr_track_config_paper(&c, 5, 0.544, 0) == WR_EINVAL &&
                  wr_track_config_paper(&c, WR_PAD_SOFT, -1, 0) == WR_EINVAL,
              "paper preset refuses an unknown pad and a negative bay");
}

static void refuses_solver_calls_out_of_order_or_out_of_range(void)
{
    wr_error e;
    wr_track *t;
    wr_periodic *p;
    double x = 0.1, g[2], lam[8];
    int st;

    t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    p = wr_periodic_create(t, &e);
    wrt_check(wr_periodic_set_source(p, 0.1) == WR_ENOTREADY, "set_source before set_omega: %s",
              wr_periodic_errmsg(p));
    wrt_check(wr_periodic_bloch(p, lam) == WR_ENOTREADY, "bloch before set_omega refused");
    st = wr_periodic_set_omega(p, NAN);
    wrt_check(st == WR_EINVAL && strstr(wr_periodic_errmsg(p), "omega"), "omega = NaN: %s",
              wr_periodic_errmsg(p));
    wr_periodic_set_omega(p, 100);
    wrt_check(wr_periodic_eval(p, 1, &x, g, NULL) == WR_ENOTREADY, "eval before set_source: %s",
              wr_periodic_errmsg(p));
    wrt_check(wr_periodic_set_source(p, INFINITY) == WR_EINVAL, "xi = inf: %s", wr_periodic_errmsg(p));
    wr_periodic_set_source(p, 0.1);
    x = NAN;
    wrt_check(wr_periodic_eval(p, 1, &x, g, NULL) == WR_EINVAL && strstr(wr_periodic_errmsg(p), "x[0]"),
              "x = NaN: %s", wr_periodic_errmsg(p));
    wrt_check(wr_periodic_create(NULL, &e) == NULL && e.status == WR_EINVAL, "NULL track refused");
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

/* A free rail has no static Green's function. */
static void free_rail_at_zero_frequency_is_singular(void)
{
    wr_track_config c;
    wr_error e;
    wr_track *t;
    wr_periodic *p;
    double x = NAN, g[2];
    int st;

    wr_track_config_init(&c);
    t = wr_track_create(&c, &e);
    p = wr_periodic_create(t, &e);
    st = wr_periodic_set_omega(p, 0.0);
    wrt_check(st == WR_ESINGULAR, "free rail at omega = 0 is singular: %s", wr_periodic_errmsg(p));
    wr_periodic_destroy(p);
    wr_track_destroy(t);
    wrt_check(wr_rail_free_receptance(&c.rail, 0, 0, 0.0, 1, &x, g, NULL, &e) == WR_ESINGULAR,
              "free closed form at omega = 0 refused: %s", e.message);
}

static void refuses_bad_row_references(void)
{
    wr_error e;
    wr_track *t;
    double x = NAN, g[2];

    t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wrt_check(wr_row_receptance(t, -1, 100, 0, 1, &x, g, &e) == WR_EINVAL, "row with -1 cells: %s",
              e.message);
    wrt_check(wr_row_receptance(t, 5000, 100, 0, 0, &x, g, &e) == WR_ENOMEM,
              "absurd dense row refused before allocating: %s", e.message);
    wr_track_destroy(t);
}

static void status_strings_and_null_handles(void)
{
    wrt_check(strcmp(wr_strerror(WR_OK), "success") == 0 && strlen(wr_strerror(WR_EINVAL)) > 0 &&
                  strlen(wr_strerror(WR_ENOMEM)) && strlen(wr_strerror(WR_ESINGULAR)) &&
                  strlen(wr_strerror(WR_ENOTREADY)) && strlen(wr_strerror(WR_EINTERNAL)) &&
                  strlen(wr_strerror(WR_EIO)) && strlen(wr_strerror(12345)),
              "wr_strerror describes every status");
    wr_track_destroy(NULL); /* documented no-ops: a crash here fails the run */
    wr_periodic_destroy(NULL);
}

/* ------------------------------------------------------------ long cells */

/* The paper track (stiff pad, bay 0.6 m, with or without dampers) written
 * as one cell of n identical sub-bays: physically the same track. */
static wr_track *sub_bays(int n, int dampers)
{
    wr_track_config one, c;
    wr_track *t = NULL;
    wr_error e;
    int b, i, st = WR_OK;
    wr_track_config_paper(&one, WR_PAD_STIFF, 0.6, dampers);
    wr_track_config_init(&c);
    c.rail = one.rail;
    c.bay = n * one.bay;
    for (b = 0; b < n && st == WR_OK; b++)
        for (i = 0; i < one.n_attachments && st == WR_OK; i++) {
            wr_attachment a = one.attachments[i];
            a.x += b * one.bay;
            st = wr_track_config_add(&c, &a);
        }
    if (st == WR_OK)
        t = wr_track_create(&c, &e);
    wr_track_config_free(&c);
    wr_track_config_free(&one);
    return t;
}

/* n sub-bays against the single bay, 1 Hz-15 kHz, sources in the first,
 * middle and last sub-bay, receivers in several sub-bays of the source's
 * cell and of both neighbouring cells.  The single bay is the direct
 * method's home ground (1e-12); 1e-9 leaves room for the long cell's
 * rounding (~1e-11 at n = 100). */
static void long_cell_sub_bays(int n)
{
    wr_track *t1 = wrt_paper_track(WR_PAD_STIFF, 0.6, 1), *tn = sub_bays(n, 1);
    wr_periodic *p1 = wr_periodic_create(t1, NULL), *pn = wr_periodic_create(tn, NULL);
    double L = 0.6 * n, worst = 0, wf = 0, xi[3], x[8];
    int k, s, r, nf = 40, fails = 0;
    xi[0] = 0.27;
    xi[1] = 0.5 * L + 0.05;
    xi[2] = L - 0.1;
    x[0] = 0.1;
    x[1] = 0.3;
    x[2] = 1.37;
    x[3] = 0.5 * L - 0.8;
    x[4] = L - 0.05;
    x[5] = L + 0.2;
    x[6] = -0.31;
    x[7] = -0.6 * L + 0.02;
    for (k = -2; k < nf; k++) {
        /* the static case, the omega -> 0+ probe of the kernel, 1 Hz-15 kHz */
        double f = k < 0 ? (k + 2) * 1e-9 / WRT_TWO_PI : exp(log(15000.0) * k / (nf - 1));
        double om = WRT_TWO_PI * f;
        if (wr_periodic_set_omega(p1, om) || wr_periodic_set_omega(pn, om)) {
            fails++;
            continue;
        }
        for (s = 0; s < 3; s++) {
            double g1[16], gn[16];
            if (wr_periodic_set_source(p1, xi[s]) || wr_periodic_set_source(pn, xi[s]) ||
                wr_periodic_eval(p1, 8, x, g1, NULL) || wr_periodic_eval(pn, 8, x, gn, NULL)) {
                fails++;
                continue;
            }
            for (r = 0; r < 8; r++) {
                double e = wrt_relerr(WRT_C(gn, r), WRT_C(g1, r));
                if (!(e <= worst)) {
                    worst = e;
                    wf = f;
                }
            }
        }
    }
    wrt_check(tn && fails == 0 && worst <= 1e-9,
              "%d identical sub-bays in one %.1f m cell = the single bay, omega = 0, 1e-9 rad/s "
              "and 1 Hz-15 kHz, 3 sources x 8 receivers: max rel err %.2e (at %.3g Hz) <= 1e-9, "
              "%d failures",
              n, L, worst, wf, fails);
    wr_periodic_destroy(p1);
    wr_periodic_destroy(pn);
    wr_track_destroy(t1);
    wr_track_destroy(tn);
}

/* Max relative error of wr_periodic against the finite-track solver (an
 * exact stretch of n_cells cells, closed by the periodic track) over every
 * pair of the given points and frequencies. */
static double against_finite(const wr_track_config *tc, int first, int n_cells, size_t nf,
                             const double *fhz, size_t np, const double *pts, double *at_f)
{
    wr_finite_config fc;
    wr_attachment *buf = malloc((size_t)n_cells * (size_t)tc->n_attachments * sizeof *buf);
    wr_track *t = wr_track_create(tc, NULL);
    wr_periodic *p = wr_periodic_create(t, NULL);
    wr_finite *f = NULL;
    double worst = 0, *w = malloc(2 * np * np * sizeof *w), wp[2];
    size_t k, s, r;
    wr_finite_config_init(&fc);
    if (buf && !wr_finite_config_periodic(&fc, tc, first, n_cells, buf,
                                          (size_t)n_cells * (size_t)tc->n_attachments, NULL))
        f = wr_finite_create(&fc, NULL);
    *at_f = 0;
    if (!f || !p || !w)
        worst = HUGE_VAL;
    for (k = 0; k < nf && worst < HUGE_VAL; k++) {
        double om = WRT_TWO_PI * fhz[k];
        if (wr_finite_set_omega(f, om) || wr_periodic_set_omega(p, om) ||
            wr_finite_solve(f, np, pts, np, pts, w, NULL)) {
            worst = HUGE_VAL;
            break;
        }
        for (s = 0; s < np; s++) {
            wr_periodic_set_source(p, pts[s]);
            for (r = 0; r < np; r++) {
                double e;
                wr_periodic_eval(p, 1, &pts[r], wp, NULL);
                e = wrt_relerr(WRT_C(wp, 0), WRT_C(w, s * np + r));
                if (!(e <= worst)) {
                    worst = e;
                    *at_f = fhz[k];
                }
            }
        }
    }
    wr_finite_destroy(f);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
    free(buf);
    free(w);
    return worst;
}

/* A sparse cell (one sleeper every 8 m, x = xi = 2.6667 m, 2677 Hz) and
 * an irregular 18 m pattern (a damper in every third bay, a soft pad in
 * one bay of ten) against the finite-track solver.  The finite solver's
 * elements are exact and its ends are three or more cells away, so the two
 * agree to rounding (~1e-12 for the long cell, see the top of the file):
 * 1e-8 keeps orders of margin. */
static void long_cell_against_finite(void)
{
    static const double fh[] = {10, 100, 500, 1000, 2677, 4000, 6300};
    wr_track_config c, one;
    wr_attachment a;
    double at, e, pts[4] = {2.6667, 0.0, -5.1, 13.0};
    int b;
    /* one sleeper every 8 m: the sleeper of the paper's stiff track */
    wr_track_config_paper(&one, WR_PAD_STIFF, 0.6, 0);
    one.bay = 8.0;
    e = against_finite(&one, -5, 10, 7, fh, 4, pts, &at);
    wr_track_config_free(&one);
    wrt_check(e <= 1e-8,
              "one sleeper every 8 m: periodic = finite track (10 cells), 10 Hz-6.3 kHz, x, xi in "
              "{2.6667, 0, -5.1, 13} m: max rel err %.2e (at %.0f Hz) <= 1e-8", e, at);
    /* 30 bays of 0.6 m: dampers in bays 0, 3, 6, ...; bay 7 on a soft pad */
    wr_track_config_paper(&one, WR_PAD_STIFF, 0.6, 1);
    wr_track_config_init(&c);
    c.rail = one.rail;
    c.bay = 18.0;
    for (b = 0; b < 30; b++) {
        a = one.attachments[0];
        a.x = 0.6 * b;
        if (b == 7)
            wr_attachment_set(&a, "k_pad", 60e6);
        wr_track_config_add(&c, &a);
        if (b % 3 == 0) {
            a = one.attachments[1];
            a.x += 0.6 * b;
            wr_track_config_add(&c, &a);
        }
    }
    pts[0] = 0.3;
    pts[1] = 4.27;
    pts[2] = 9.1;
    pts[3] = 17.9;
    e = against_finite(&c, -1, 3, 7, fh, 4, pts, &at);
    wr_track_config_free(&c);
    wr_track_config_free(&one);
    wrt_check(e <= 1e-8,
              "irregular 18 m cell (damper every third bay, one soft pad in ten): periodic = finite "
              "track (3 cells), 10 Hz-6.3 kHz: max rel err %.2e (at %.0f Hz) <= 1e-8", e, at);
}

/* Bloch analysis of a long cell: the n-sub-bay cell's eigenvalues are the
 * single bay's to the power n, so the decay per metre is the same; at
 * 150 m the evanescent wave (e^-770 per cell at 2.7 kHz) underflows lambda
 * but not log lambda. */
static void long_cell_bloch(void)
{
    static const double fh[] = {1, 30, 250, 1070, 2700, 5000, 9000, 15000};
    wr_track *t1 = wrt_paper_track(WR_PAD_STIFF, 0.6, 1), *t12 = sub_bays(12, 1), *t100 = sub_bays(100, 1);
    double om[8], d1[16], d12[16], d100[16], worst = 0, lworst = 0, l1[8], ln[8], lam[8];
    int k, j, under = 0, p1pass[8], p100pass[8], same_pass = 1;
    wr_periodic *p1 = wr_periodic_create(t1, NULL), *pn = wr_periodic_create(t100, NULL);
    wr_error e;
    for (k = 0; k < 8; k++)
        om[k] = WRT_TWO_PI * fh[k];
    if (wr_decay_bloch(t1, 8, om, d1, NULL, p1pass, &e) ||
        wr_decay_bloch(t12, 8, om, d12, NULL, NULL, &e) ||
        wr_decay_bloch(t100, 8, om, d100, NULL, p100pass, &e))
        worst = HUGE_VAL;
    for (k = 0; k < 16 && worst < HUGE_VAL; k++)
        worst = fmax(worst, fmax(fabs(d12[k] - d1[k]), fabs(d100[k] - d1[k])) / d1[k]);
    for (k = 0; k < 8 && worst < HUGE_VAL; k++)
        same_pass &= p1pass[k] == p100pass[k];
    wrt_check(worst <= 1e-9 && same_pass,
              "decay rate of both Bloch waves per metre: 12 and 100 sub-bays = the single bay, "
              "1 Hz-15 kHz: max rel err %.2e <= 1e-9; pass bands agree: %d", worst, same_pass);
    wr_periodic_destroy(p1);
    wr_periodic_destroy(pn);
    wr_track_destroy(t1);
    wr_track_destroy(t12);
    wr_track_destroy(t100);
    /* 250 sub-bays without dampers (150 m): log lambda = 250 log lambda of
     * one bay (phase mod 2 pi), also where lambda underflows to 0 */
    t1 = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    t100 = sub_bays(250, 0);
    p1 = wr_periodic_create(t1, NULL);
    pn = wr_periodic_create(t100, NULL);
    for (k = 0; k < 8; k++) {
        if (wr_periodic_set_omega(p1, om[k]) || wr_periodic_set_omega(pn, om[k])) {
            lworst = HUGE_VAL;
            break;
        }
        wr_periodic_bloch_log(p1, l1);
        wr_periodic_bloch_log(pn, ln);
        wr_periodic_bloch(pn, lam);
        for (j = 0; j < 4; j++) {
            /* pair by the decay: the two waves may come in another order */
            int m = fabs(ln[2 * j] - 250 * l1[2 * j]) <= fabs(ln[2 * j] - 250 * l1[2 * (j ^ 1)])
                        ? j : j ^ 1;
            double dre = fabs(ln[2 * j] - 250 * l1[2 * m]);
            double dim = fabs(remainder(ln[2 * j + 1] - 250 * l1[2 * m + 1], WRT_TWO_PI));
            lworst = fmax(lworst, (dre + dim) / fabs(250 * l1[2 * m]));
            under += j < 2 && lam[2 * j] == 0 && lam[2 * j + 1] == 0 && ln[2 * j] < -745;
        }
    }
    wrt_check(lworst <= 1e-9 && under > 0,
              "log lambda of 250 sub-bays (150 m) = 250 x the single bay's, 1 Hz-15 kHz: max rel "
              "err %.2e <= 1e-9, also where lambda itself underflows to 0 (%d cases)",
              lworst, under);
    {
        /* the receptance there, in the source's cell and one cell away */
        double x[3] = {0.31, 2.9, 150.3}, g1[6], gn[6], eg = 0;
        wr_periodic_set_omega(p1, WRT_TWO_PI * 2700);
        wr_periodic_set_omega(pn, WRT_TWO_PI * 2700);
        wr_periodic_set_source(p1, 0.2);
        wr_periodic_set_source(pn, 0.2);
        wr_periodic_eval(p1, 3, x, g1, NULL);
        wr_periodic_eval(pn, 3, x, gn, NULL);
        for (j = 0; j < 3; j++)
            eg = fmax(eg, wrt_relerr(WRT_C(gn, j), WRT_C(g1, j)));
        wrt_check(eg <= 1e-9, "150 m cell at 2.7 kHz (lambda underflows): receptance at 0.31, "
                  "2.9 and 150.3 m = the single bay's: max rel err %.1e <= 1e-9", eg);
    }
    wr_periodic_destroy(p1);
    wr_periodic_destroy(pn);
    wr_track_destroy(t1);
    wr_track_destroy(t100);
}

/* The moving-wheel kernel is built from the separable form, which carries
 * the waves' scales as exp(g) split evenly between receiver and source
 * factors: a cell of 30 sub-bays (18 m) must give the single bay's table
 * K[p mod P1][k] (a physically identical track).  Both tables come from
 * the same frequency sum, so they agree to rounding; 1e-10 of max |K|. */
static void long_cell_kernel(void)
{
    wr_track *t1 = wrt_paper_track(WR_PAD_STIFF, 0.6, 1), *tn = sub_bays(30, 1);
    wr_kernel_config kc;
    wr_kernel *k1, *kn;
    double dt, step, kmax = 0, diff = HUGE_VAL;
    int P1, M1, Pn, Mn, p, q;
    wr_kernel_config_init(&kc);
    kc.step = 0.05; /* 12 phases per bay: a small table */
    kc.memory = 0.05;
    k1 = wr_kernel_create(t1, &kc, NULL);
    kn = wr_kernel_create(tn, &kc, NULL);
    if (k1 && kn) {
        const double *a = wr_kernel_table(k1), *b = wr_kernel_table(kn);
        wr_kernel_size(k1, &P1, &M1, &dt, &step);
        wr_kernel_size(kn, &Pn, &Mn, &dt, &step);
        diff = 0;
        for (p = 0; p < Pn; p++)
            for (q = 0; q < M1 && q < Mn; q++) {
                kmax = fmax(kmax, fabs(a[(p % P1) * M1 + q]));
                diff = fmax(diff, fabs(a[(p % P1) * M1 + q] - b[p * Mn + q]));
            }
    }
    wrt_check(diff <= 1e-10 * kmax,
              "moving-wheel kernel of one 18 m cell of 30 sub-bays = the single bay's table: max "
              "diff %.2e of max |K| %.2e", diff / kmax, kmax);
    wr_kernel_destroy(k1);
    wr_kernel_destroy(kn);
    wr_track_destroy(t1);
    wr_track_destroy(tn);
}

/* A long cell's limits are reported, never wrong numbers: an absurd
 * frequency would need too many pieces (refused before allocating, and
 * the solver stays usable), and the transfer matrix of a 150 m cell, which
 * the solver never forms, overflows (refused, where it used to be returned
 * as inf or NaN silently). */
static void long_cell_errors(void)
{
    wr_track *t = sub_bays(100, 1), *t150 = sub_bays(250, 0);
    wr_periodic *p = wr_periodic_create(t, NULL), *q = wr_periodic_create(t150, NULL);
    double T[32], x = 0.3, g[2];
    char msg[WR_ERRMSG_SIZE];
    int st = wr_periodic_set_omega(p, WRT_TWO_PI * 1e12);
    snprintf(msg, sizeof msg, "%s", wr_periodic_errmsg(p));
    wrt_check(st == WR_EINVAL && strstr(msg, "WR_OMEGA_MAX") &&
                  wr_periodic_set_source(p, 0.1) == WR_ENOTREADY,
              "60 m cell at 1e12 Hz: beyond WR_OMEGA_MAX, refused (%d): %s", st, msg);
    st = wr_periodic_set_omega(p, WRT_TWO_PI * 1000) || wr_periodic_set_source(p, 0.3) ||
         wr_periodic_eval(p, 1, &x, g, NULL);
    wrt_check(st == WR_OK && isfinite(g[0]) && g[0] != 0, "the same solver at 1 kHz afterwards: %s",
              wr_periodic_errmsg(p));
    wr_periodic_set_omega(q, WRT_TWO_PI * 2700);
    st = wr_periodic_transfer(q, T);
    wrt_check(st == WR_ESINGULAR, "transfer matrix of a 150 m cell at 2.7 kHz overflows: status %d",
              st);
    wr_periodic_destroy(p);
    wr_periodic_destroy(q);
    wr_track_destroy(t);
    wr_track_destroy(t150);
}

/* An empty 60 m cell is the free rail: the long-cell method against the
 * closed form (an independent formula), up to 1 MHz where |G| is 1e-189 at
 * 65 m; and at omega = 0 no wave decays, which stays an error. */
static void long_cell_free_rail(void)
{
    static const double fs[] = {3, 47, 610, 5200, 14000, 1e6};
    wr_track_config c;
    wr_track *t;
    wr_periodic *p;
    double worst = 0;
    size_t i;
    int j, st;
    wr_track_config_init(&c);
    c.bay = 60.0;
    t = wr_track_create(&c, NULL);
    p = wr_periodic_create(t, NULL);
    for (i = 0; i < sizeof fs / sizeof fs[0]; i++) {
        double x[3] = {0.2, 30.9, 75.1}, xi = 10.4, dx[3], g[6], gf[6];
        if (wr_periodic_set_omega(p, WRT_TWO_PI * fs[i]) || wr_periodic_set_source(p, xi) ||
            wr_periodic_eval(p, 3, x, g, NULL)) {
            worst = HUGE_VAL;
            break;
        }
        for (j = 0; j < 3; j++)
            dx[j] = x[j] - xi;
        wr_rail_free_receptance(&c.rail, 0, 0, WRT_TWO_PI * fs[i], 3, dx, gf, NULL, NULL);
        for (j = 0; j < 3; j++)
            worst = fmax(worst, wrt_relerr(WRT_C(g, j), WRT_C(gf, j)));
    }
    wrt_check(worst <= 1e-9, "empty 60 m cell = the free rail's closed form, 3 Hz-1 MHz, receivers "
              "up to 65 m away: max rel err %.2e <= 1e-9", worst);
    st = wr_periodic_set_omega(p, 0.0);
    wrt_check(st == WR_ESINGULAR, "empty 60 m cell at omega = 0: no decaying wave (%d): %s", st,
              wr_periodic_errmsg(p));
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

void wrt_suite_periodic(void)
{
    against_row(WR_PAD_STIFF, 0.544, 0);
    against_row(WR_PAD_STIFF, 0.544, 1);
    against_row(WR_PAD_STIFF, 0.594, 0);
    against_row(WR_PAD_STIFF, 0.594, 1);
    against_row(WR_PAD_SOFT, 0.544, 1);
    row_convergence();
    free_rail();
    euler_bernoulli_limit();
    winkler_limit();
    static_limit();
    symmetries();
    bloch_pairing();
    on_attachments();
    high_frequency();
    refuses_bad_track_parameters();
    refuses_bad_attachment_lists();
    refuses_solver_calls_out_of_order_or_out_of_range();
    free_rail_at_zero_frequency_is_singular();
    refuses_bad_row_references();
    status_strings_and_null_handles();
    long_cell_sub_bays(2);
    long_cell_sub_bays(12);
    long_cell_sub_bays(100);
    long_cell_against_finite();
    long_cell_bloch();
    long_cell_kernel();
    long_cell_errors();
    long_cell_free_rail();
}
