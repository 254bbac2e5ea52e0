/* test_finite.c — the finite-track solver (wr_finite) against the exact
 * periodic solver, the finite-row reference, the free-rail closed form and
 * closed-form static beams; end independence, defects, reciprocity, and
 * every error code the module returns (except WR_EINTERNAL, a KLU failure
 * that valid input cannot provoke). */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

#define MAXA 256

static wr_attachment abuf[MAXA];

/* Stretch of cells [first, first + n) of a paper track, periodic ends. */
static wr_finite *paper_stretch(int pad, double bay, int dampers, int first, int n,
                                double max_element, wr_track_config *tc)
{
    wr_finite_config fc;
    wr_error err;
    wr_finite *f;
    wr_track_config_paper(tc, pad, bay, dampers);
    wr_finite_config_init(&fc);
    fc.max_element = max_element;
    if (wr_finite_config_periodic(&fc, tc, first, n, abuf, MAXA, &err)) {
        wrt_check(0, "config_periodic: %s", err.message);
        return NULL;
    }
    f = wr_finite_create(&fc, &err);
    if (!f)
        wrt_check(0, "create: %s", err.message);
    return f;
}

/* Max relative error (w) and normwise error (theta) against wr_periodic over
 * every (source, receiver) pair and frequency. */
static void compare_periodic(wr_finite *f, const wr_track_config *tc, size_t nf,
                             const double *fhz, size_t ns, const double *xi, size_t nr,
                             const double *x, double *ew, double *et)
{
    wr_error err;
    wr_track *t = wr_track_create(tc, &err);
    wr_periodic *p = wr_periodic_create(t, &err);
    double *w = malloc(2 * ns * nr * sizeof *w), *th = malloc(2 * ns * nr * sizeof *th);
    double *wp = malloc(2 * nr * sizeof *wp), *tp = malloc(2 * nr * sizeof *tp);
    size_t k, s, r;
    *ew = *et = 0;
    for (k = 0; k < nf; k++) {
        double om = WRT_TWO_PI * fhz[k];
        if (wr_finite_set_omega(f, om) || wr_periodic_set_omega(p, om) ||
            wr_finite_solve(f, ns, xi, nr, x, w, th)) {
            *ew = *et = HUGE_VAL;
            wrt_check(0, "solve at %g Hz: %s", fhz[k], wr_finite_errmsg(f));
            break;
        }
        for (s = 0; s < ns; s++) {
            double tmax = 0;
            wr_periodic_set_source(p, xi[s]);
            wr_periodic_eval(p, nr, x, wp, tp);
            /* theta normwise: against max |theta| and max |w| / bay */
            for (r = 0; r < nr; r++)
                tmax = fmax(tmax, fmax(cabs(WRT_C(tp, r)), cabs(WRT_C(wp, r)) / tc->bay));
            for (r = 0; r < nr; r++) {
                double e = wrt_relerr(WRT_C(w, s * nr + r), WRT_C(wp, r));
                double e2 = cabs(WRT_C(th, s * nr + r) - WRT_C(tp, r)) / tmax;
                if (!(e <= *ew))
                    *ew = e;
                if (!(e2 <= *et))
                    *et = e2;
            }
        }
    }
    free(w);
    free(th);
    free(wp);
    free(tp);
    wr_periodic_destroy(p);
    wr_track_destroy(t);
}

static void test_periodic_agreement(void)
{
    static const struct {
        int pad, dampers;
        double bay;
    } cases[] = {{WR_PAD_STIFF, 1, 0.544}, {WR_PAD_SOFT, 0, 0.594}};
    double fhz[30], x[25], xi[6];
    size_t i, c;
    for (i = 0; i < 30; i++)
        fhz[i] = 20.0 * pow(250.0, (double)i / 29.0); /* 20 Hz .. 5 kHz */
    for (c = 0; c < 2; c++) {
        wr_track_config tc;
        wr_finite_info info;
        double bay = cases[c].bay, x0 = -4 * bay, L = 8 * bay, ew, et;
        wr_finite *f = paper_stretch(cases[c].pad, bay, cases[c].dampers, -4, 8, 0, &tc);
        if (!f)
            return;
        for (i = 0; i < 25; i++)
            x[i] = x0 + L * (double)i / 24.0 + (i % 2 ? 0.0123 : 0.0); /* nodes and between */
        x[24] = x0 + L;
        xi[0] = x0;          /* left end node */
        xi[1] = 0.0;         /* a sleeper */
        xi[2] = 0.5 * bay;   /* mid-bay (a damper, or mid-element) */
        xi[3] = 0.3137 * bay; /* inside an element */
        xi[4] = 2.9 * bay;
        xi[5] = x0 + L;      /* right end node */
        compare_periodic(f, &tc, 30, fhz, 6, xi, 25, x, &ew, &et);
        wr_finite_get_info(f, &info);
        wrt_check(ew <= 1e-6 && et <= 1e-6,
                  "periodic layout (%s pad, bay %g, %s dampers), 8 bays = %g m, %zu nodes "
                  "(max element %.3g m), 20 Hz-5 kHz, 6 sources x 25 receivers over the whole "
                  "stretch: max rel err w %.2e, theta %.2e <= 1e-6",
                  cases[c].pad == WR_PAD_STIFF ? "stiff" : "soft", bay,
                  cases[c].dampers ? "with" : "without", L, info.n_nodes, info.max_element, ew,
                  et);
        wrt_check(info.n_refactor > 0, "refactorisation reused the pivot order (%zu fresh, %zu "
                  "reused)", info.n_factor, info.n_refactor);
        /* static case */
        {
            double z = 0;
            compare_periodic(f, &tc, 1, &z, 6, xi, 25, x, &ew, &et);
            wrt_check(ew <= 1e-9, "periodic layout at omega = 0 (static): max rel err %.2e", ew);
        }
        wr_finite_destroy(f);
        wr_track_config_free(&tc);
        if (c == 0) {
            /* the elements are exact: a much finer mesh changes nothing */
            wr_finite *g = paper_stretch(cases[c].pad, bay, cases[c].dampers, -4, 8, 0.05, &tc);
            if (!g)
                return;
            compare_periodic(g, &tc, 30, fhz, 6, xi, 25, x, &ew, &et);
            wr_finite_get_info(g, &info);
            wrt_check(ew <= 1e-6 && et <= 1e-6,
                      "same with max_element 0.05 m (%zu nodes): max rel err w %.2e, theta %.2e",
                      info.n_nodes, ew, et);
            wr_finite_destroy(g);
            wr_track_config_free(&tc);
        }
    }
    {
        /* a cell whose attachments are all inside it (none at the boundary),
         * of three kinds, on an uneven grid */
        wr_track_config tc;
        wr_finite_config fc;
        wr_error err;
        wr_finite *f;
        wr_attachment a;
        double ew, et, xs[7] = {-1.3, -0.77, -0.05, 0.0, 0.31, 0.9, 1.632};
        wr_track_config_init(&tc);
        tc.bay = 0.544;
        a = wr_attachment_spring(0.05, 120e6, 0.2);
        wr_track_config_add(&tc, &a);
        a = wr_attachment_sleeper(0.3, 300e6, 0.3, 131.0, 40e6, 0.6);
        wr_track_config_add(&tc, &a);
        a = wr_attachment_oscillator(0.41, 9e6, 0.15, 12.0);
        wr_track_config_add(&tc, &a);
        wr_finite_config_init(&fc);
        wr_finite_config_periodic(&fc, &tc, -3, 6, abuf, MAXA, &err);
        f = wr_finite_create(&fc, &err);
        if (!f) {
            wrt_check(0, "create: %s", err.message);
            return;
        }
        compare_periodic(f, &tc, 30, fhz, 7, xs, 7, xs, &ew, &et);
        wrt_check(ew <= 1e-6 && et <= 1e-6,
                  "periodic cell with spring/sleeper/oscillator inside it, 6 bays: max rel err w "
                  "%.2e, theta %.2e", ew, et);
        wr_finite_destroy(f);
        wr_track_config_free(&tc);
    }
    {
        /* long stretch: 100 bays */
        wr_track_config tc;
        double fh[3] = {50, 630, 2500}, xs[5] = {-27.2, -13.6, 0.1, 13.6, 27.2}, ew, et;
        wr_finite *f = paper_stretch(WR_PAD_STIFF, 0.544, 1, -50, 100, 0, &tc);
        if (!f)
            return;
        compare_periodic(f, &tc, 3, fh, 5, xs, 5, xs, &ew, &et);
        wrt_check(ew <= 1e-6 && et <= 1e-6, "100 bays (54.4 m): max rel err w %.2e, theta %.2e",
                  ew, et);
        wr_finite_destroy(f);
        wr_track_config_free(&tc);
    }
}

/* A layout of cells [first, first+n) with the sleeper at x = 0 voided
 * (k_pad -> 1 kN/m) or the damper at 0.272 removed. */
static wr_finite *defect_stretch(int first, int n, int hanging, wr_track_config *tc)
{
    wr_finite_config fc;
    wr_error err;
    wr_finite *f;
    size_t i, j;
    wr_track_config_paper(tc, WR_PAD_STIFF, 0.544, 1);
    wr_finite_config_init(&fc);
    wr_finite_config_periodic(&fc, tc, first, n, abuf, MAXA, &err);
    for (i = j = 0; i < fc.n_attachments; i++) {
        wr_attachment a = abuf[i];
        if (hanging && a.kind == WR_ATTACH_SLEEPER && fabs(a.x) < 1e-9)
            a.param[0] = 1e3;
        if (!hanging && a.kind == WR_ATTACH_DAMPER && fabs(a.x - 0.272) < 1e-9)
            continue;
        abuf[j++] = a;
    }
    fc.n_attachments = j;
    f = wr_finite_create(&fc, &err);
    if (!f)
        wrt_check(0, "create defect: %s", err.message);
    return f;
}

/* Largest relative difference between the receptances of two stretches over
 * every (source, receiver) pair of the nx points x at the nf frequencies fh
 * (Hz); NaN when a solve fails. */
static double stretch_difference(wr_finite *a, wr_finite *b, size_t nx, const double *x,
                                 size_t nf, const double *fh)
{
    double *wa = malloc(4 * nx * nx * sizeof *wa), *wb = wa + 2 * nx * nx, emax = 0;
    size_t k, i;
    for (k = 0; k < nf; k++) {
        if (wr_finite_set_omega(a, WRT_TWO_PI * fh[k]) || wr_finite_set_omega(b, WRT_TWO_PI * fh[k]) ||
            wr_finite_solve(a, nx, x, nx, x, wa, NULL) || wr_finite_solve(b, nx, x, nx, x, wb, NULL)) {
            emax = NAN;
            break;
        }
        for (i = 0; i < nx * nx; i++) {
            double e = wrt_relerr(WRT_C(wa, i), WRT_C(wb, i));
            if (!(e <= emax))
                emax = e;
        }
    }
    free(wa);
    return emax;
}

static void test_end_independence(void)
{
    wr_track_config tc;
    wr_track_config tc2;
    wr_finite *a = defect_stretch(-4, 8, 1, &tc), *b = defect_stretch(-15, 26, 1, &tc2);
    wr_track_config_free(&tc);
    wr_track_config_free(&tc2);
    double x[9] = {-1.0, -0.544, -0.2, 0.0, 0.1, 0.272, 0.5, 0.9, 1.3};
    double fh[4] = {63, 400, 1250, 4000}, emax;
    if (!a || !b)
        return;
    emax = stretch_difference(a, b, 9, x, 4, fh);
    wrt_check(emax <= 1e-9,
              "hanging sleeper: stretch [-2.18, 2.18] m vs [-8.16, 5.98] m (periodic ends): "
              "max rel diff %.2e <= 1e-9 near the defect", emax);
    wr_finite_destroy(a);
    wr_finite_destroy(b);
}

/* A transition from the soft-pad 0.594 m track (x < 0) to the stiff-pad
 * 0.544 m track with dampers (x >= 0), n_left and n_right cells of each on
 * the stretch, each end continued by its own track. */
static wr_finite *transition(int n_left, int n_right)
{
    wr_track_config soft, stiff;
    wr_finite_config fc;
    wr_error err;
    wr_finite *f;
    size_t n = 0;
    int i, j;
    wr_track_config_paper(&soft, WR_PAD_SOFT, 0.594, 0);
    wr_track_config_paper(&stiff, WR_PAD_STIFF, 0.544, 1);
    for (i = -n_left; i < 0; i++)
        for (j = 0; j < soft.n_attachments; j++) {
            abuf[n] = soft.attachments[j];
            abuf[n++].x += i * soft.bay;
        }
    for (i = 0; i < n_right; i++)
        for (j = 0; j < stiff.n_attachments; j++) {
            abuf[n] = stiff.attachments[j];
            abuf[n++].x += i * stiff.bay;
        }
    wr_finite_config_init(&fc);
    fc.x_start = -n_left * soft.bay;
    fc.x_end = n_right * stiff.bay;
    fc.n_attachments = n;
    fc.attachments = abuf;
    fc.left.kind = fc.right.kind = WR_END_PERIODIC;
    fc.left.track = soft;
    fc.right.track = stiff;
    f = wr_finite_create(&fc, &err);
    wr_track_config_free(&soft); /* the finite track holds its own copies */
    wr_track_config_free(&stiff);
    if (!f)
        wrt_check(0, "create transition: %s", err.message);
    return f;
}

static void test_transition(void)
{
    wr_finite *a = transition(3, 3), *b = transition(9, 7);
    double x[6] = {-1.7, -0.594, -0.2, 0.0, 0.4, 1.6}, fh[3] = {80, 700, 2500};
    double emax;
    if (!a || !b)
        return;
    emax = stretch_difference(a, b, 6, x, 3, fh);
    wrt_check(emax <= 1e-9, "transition soft 0.594 m -> stiff 0.544 m with dampers, different "
              "end tracks: 3+3 vs 9+7 bays on the stretch agree to %.2e <= 1e-9", emax);
    wr_finite_destroy(a);
    wr_finite_destroy(b);
}

static void test_defect_local(void)
{
    int hanging;
    for (hanging = 1; hanging >= 0; hanging--) {
        wr_track_config tc;
        wr_error err;
        wr_finite *f = defect_stretch(-4, 24, hanging, &tc);
        wr_track *t = wr_track_create(&tc, &err);
        wr_periodic *p = wr_periodic_create(t, &err);
        double fh[4] = {100, 500, 1000, 1250}, x0 = hanging ? 0.0 : 0.272;
        size_t k;
        if (!f)
            return;
        for (k = 0; k < 4; k++) {
            double r[16], near = 0;
            int n, mono = 1;
            wr_finite_set_omega(f, WRT_TWO_PI * fh[k]);
            wr_periodic_set_omega(p, WRT_TWO_PI * fh[k]);
            for (n = 0; n < 16; n++) {
                double xx = x0 + 0.544 * n, w[2], wp[2];
                wr_finite_solve(f, 1, &xx, 1, &xx, w, NULL);
                wr_periodic_set_source(p, xx);
                wr_periodic_eval(p, 1, &xx, wp, NULL);
                r[n] = wrt_relerr(WRT_C(w, 0), WRT_C(wp, 0));
                if (n <= 1 && r[n] > near)
                    near = r[n];
                if (n > 2 && !(r[n] < r[n - 1] || r[n] < 1e-10)) /* or at round-off */
                    mono = 0;
            }
            wrt_check(near >= 0.02 && mono && r[15] <= 0.05 * near,
                      "%s at %g Hz: point receptance changes by %.3g at the defect, %.3g one bay "
                      "away, %.3g at 4 bays, %.3g at 15 bays (decreasing beyond 2 bays)",
                      hanging ? "hanging sleeper (k_pad 1 kN/m)" : "missing damper", fh[k], r[0],
                      r[1], r[4], r[15]);
        }
        wr_finite_destroy(f);
        wr_track_config_free(&tc);
        wr_periodic_destroy(p);
        wr_track_destroy(t);
    }
}

/* An uneven layout with every attachment kind and mixed ends. */
static wr_finite *uneven(int left, int right, double eta_rail)
{
    wr_finite_config fc;
    wr_error err;
    wr_finite *f;
    wr_finite_config_init(&fc);
    fc.rail.eta = eta_rail;
    fc.x_start = -0.37;
    fc.x_end = 3.91;
    abuf[0] = wr_attachment_sleeper(-0.37, 183e6, 0.25, 127.0, 41e6, 0.55);
    abuf[1] = wr_attachment_sleeper(0.21, 251e6, 0.31, 134.0, 38e6, 0.62);
    abuf[2] = wr_attachment_damper(0.47, 50.62e6, 0.35, 3.65, 5.617e6, 0.25, 3.514);
    abuf[3] = wr_attachment_sleeper(0.83, 12e6, 0.30, 131.0, 40e6, 0.60);
    abuf[4] = wr_attachment_oscillator(1.33, 8.3e6, 0.12, 17.0);
    abuf[5] = wr_attachment_spring(2.02, 74e6, 0.21);
    abuf[6] = wr_attachment_sleeper(3.1, 290e6, 0.30, 131.0, 40e6, 0.60);
    fc.n_attachments = 7;
    fc.attachments = abuf;
    fc.left.kind = left;
    fc.right.kind = right;
    wr_track_config_paper(&fc.left.track, WR_PAD_SOFT, 0.594, 0);
    wr_track_config_paper(&fc.right.track, WR_PAD_STIFF, 0.544, 1);
    f = wr_finite_create(&fc, &err);
    wr_track_config_free(&fc.left.track);
    wr_track_config_free(&fc.right.track);
    if (!f)
        wrt_check(0, "create uneven: %s", err.message);
    return f;
}

static void test_reciprocity(void)
{
    static const int ends[3][2] = {{WR_END_PERIODIC, WR_END_PERIODIC},
                                   {WR_END_FREE, WR_END_CLAMPED},
                                   {WR_END_PINNED, WR_END_PERIODIC}};
    double x[8] = {-0.37, -0.1, 0.21, 0.6, 1.33, 1.7, 2.9, 3.91};
    double fh[4] = {31.5, 250, 1600, 4500};
    size_t e, k, i, j;
    for (e = 0; e < 3; e++) {
        wr_finite *f = uneven(ends[e][0], ends[e][1], 0.01);
        double w[128], emax = 0, herm = 0;
        if (!f)
            return;
        for (k = 0; k < 4; k++) {
            double wm[128];
            wr_finite_set_omega(f, WRT_TWO_PI * fh[k]);
            wr_finite_solve(f, 8, x, 8, x, w, NULL);
            for (i = 0; i < 8; i++)
                for (j = 0; j < 8; j++) {
                    double r = wrt_relerr(WRT_C(w, i * 8 + j), WRT_C(w, j * 8 + i));
                    if (!(r <= emax))
                        emax = r;
                }
            wr_finite_set_omega(f, -WRT_TWO_PI * fh[k]);
            wr_finite_solve(f, 8, x, 8, x, wm, NULL);
            for (i = 0; i < 64; i++) {
                double r = wrt_relerr(conj(WRT_C(wm, i)), WRT_C(w, i));
                if (!(r <= herm))
                    herm = r;
            }
        }
        wrt_check(emax <= 1e-10, "reciprocity, uneven layout, ends %d/%d: max |G(x,xi) - "
                  "G(xi,x)|/|G| = %.2e <= 1e-10", ends[e][0], ends[e][1], emax);
        wrt_check(herm <= 1e-12, "G(-omega) = conj G(omega), ends %d/%d: %.2e", ends[e][0],
                  ends[e][1], herm);
        wr_finite_destroy(f);
    }
}

/* Finitely many supports on an infinite rail: bare-rail periodic ends versus
 * the dense free-rail superposition (wr_row_receptance). */
static void test_row_reference(void)
{
    wr_track_config tc, bare;
    wr_finite_config fc;
    wr_error err;
    wr_track *t;
    wr_finite *f;
    double fh[4] = {80, 500, 1250, 3150}, x[7] = {-1.6, -0.9, -0.272, 0.0, 0.1, 1.2, 2.1};
    double xi = 0.1, w[14], wr_[14], emax = 0;
    size_t k, i;
    wr_track_config_paper(&tc, WR_PAD_STIFF, 0.544, 1);
    t = wr_track_create(&tc, &err);
    wr_finite_config_init(&fc);
    wr_finite_config_periodic(&fc, &tc, -3, 7, abuf, MAXA, &err);
    wr_track_config_init(&bare); /* the same rail, no attachments */
    fc.left.track = fc.right.track = bare;
    f = wr_finite_create(&fc, &err);
    if (!f) {
        wrt_check(0, "create row: %s", err.message);
        return;
    }
    for (k = 0; k < 4; k++) {
        wr_finite_set_omega(f, WRT_TWO_PI * fh[k]);
        wr_finite_solve(f, 1, &xi, 7, x, w, NULL);
        wr_row_receptance(t, 3, WRT_TWO_PI * fh[k], xi, 7, x, wr_, &err);
        for (i = 0; i < 7; i++) {
            double e = wrt_relerr(WRT_C(w, i), WRT_C(wr_, i));
            if (!(e <= emax))
                emax = e;
        }
    }
    wrt_check(emax <= 1e-8, "7 cells of supports on an infinite rail vs wr_row_receptance: "
              "max rel err %.2e <= 1e-8", emax);
    wr_finite_destroy(f);
    wr_track_destroy(t);
    wr_track_config_free(&tc);
}

static void test_free_rail(void)
{
    wr_finite_config fc;
    wr_error err;
    wr_finite *f;
    double x[6] = {-1.0, -0.31, 0.0, 0.05, 0.7, 1.5}, xi = 0.05, fh[3] = {40, 900, 6000};
    double w[12], th[12], dx[6], wf[12], tf[12], ew = 0, et = 0;
    size_t k, i;
    wr_finite_config_init(&fc);
    fc.x_start = -1.0;
    fc.x_end = 1.5;
    fc.left.kind = fc.right.kind = WR_END_PERIODIC; /* bare rail continues both ways */
    f = wr_finite_create(&fc, &err);
    if (!f) {
        wrt_check(0, "create free rail: %s", err.message);
        return;
    }
    for (i = 0; i < 6; i++)
        dx[i] = x[i] - xi;
    for (k = 0; k < 3; k++) {
        double tmax = 0;
        wr_finite_set_omega(f, WRT_TWO_PI * fh[k]);
        wr_finite_solve(f, 1, &xi, 6, x, w, th);
        wr_rail_free_receptance(&fc.rail, 0, 0, WRT_TWO_PI * fh[k], 6, dx, wf, tf, &err);
        for (i = 0; i < 6; i++)
            tmax = fmax(tmax, cabs(WRT_C(tf, i)));
        for (i = 0; i < 6; i++) {
            double e = wrt_relerr(WRT_C(w, i), WRT_C(wf, i));
            double e2 = cabs(WRT_C(th, i) - WRT_C(tf, i)) / tmax;
            if (!(e <= ew))
                ew = e;
            if (!(e2 <= et))
                et = e2;
        }
    }
    wrt_check(ew <= 1e-9 && et <= 1e-9, "infinite free rail (bare periodic ends) vs closed "
              "form: w %.2e, theta %.2e (normwise) <= 1e-9", ew, et);
    wr_finite_destroy(f);
}

static void test_beams(void)
{
    wr_finite_config fc;
    wr_error err;
    wr_finite *f;
    const wr_rail *r = &fc.rail;
    double L = 3.0, kGS, EI, m, rI, xc = 1.8, w[2];
    int n, kind;
    wr_finite_config_init(&fc);
    fc.rail.eta = 0;
    fc.x_start = 0.3;
    fc.x_end = 0.3 + L;
    kGS = r->kappa * r->G * r->area;
    EI = r->E * r->second_moment;
    m = r->rho * r->area;
    rI = r->rho * r->second_moment;
    /* Static Timoshenko beams, central unit load. */
    for (kind = WR_END_PINNED; kind <= WR_END_CLAMPED; kind++) {
        double want = L * L * L / ((kind == WR_END_PINNED ? 48.0 : 192.0) * EI) + L / (4 * kGS);
        fc.left.kind = fc.right.kind = kind;
        f = wr_finite_create(&fc, &err);
        if (!f || wr_finite_set_omega(f, 0) || wr_finite_solve(f, 1, &xc, 1, &xc, w, NULL)) {
            wrt_check(0, "static beam: %s", f ? wr_finite_errmsg(f) : err.message);
            wr_finite_destroy(f);
            return;
        }
        wrt_rel(WRT_C(w, 0), want, 1e-12,
                kind == WR_END_PINNED ? "static pinned-pinned beam: F L^3/48EI + F L/4kGS"
                                      : "static clamped-clamped beam: F L^3/192EI + F L/4kGS");
        wr_finite_destroy(f);
    }
    /* Undamped pinned-pinned rail: singular exactly at the analytic natural
     * frequencies (w = sin(n pi x / L)), regular just beside them. */
    fc.left.kind = fc.right.kind = WR_END_PINNED;
    f = wr_finite_create(&fc, &err);
    if (!f)
        return;
    for (n = 1; n <= 6; n++) {
        double k = n * WRT_PI / L, a = kGS * k * k, b = EI * k * k + kGS;
        double q = kGS * EI * k * k * k * k, s = a * rI + b * m;
        double om = sqrt(2 * q / (s + sqrt(s * s - 4 * m * rI * q)));
        int st0 = wr_finite_set_omega(f, om);
        int has_omega = strstr(wr_finite_errmsg(f), "omega") != NULL;
        int st1 = wr_finite_set_omega(f, om * (1 + 1e-6));
        int st2 = st1 ? st1 : wr_finite_solve(f, 1, &xc, 1, &xc, w, NULL);
        wrt_check(st0 == WR_ESINGULAR && has_omega && st2 == WR_OK && isfinite(w[0]),
                  "undamped pinned-pinned rail, mode %d at %.4f Hz: WR_ESINGULAR (%d) naming "
                  "omega; at 1 + 1e-6 times it: status %d", n, om / WRT_TWO_PI, st0, st2);
    }
    wr_finite_destroy(f);
}

static void test_attachment_response(void)
{
    wr_finite *f = uneven(WR_END_PERIODIC, WR_END_FREE, 0.01);
    double rail[14], m1[14], m2[14], w[14], x[7], om = WRT_TWO_PI * 700, xi = 1.0;
    double ew = 0, eb = 0;
    size_t i, n;
    wr_attachment a;
    if (!f)
        return;
    n = wr_finite_attachment_count(f);
    wr_finite_set_omega(f, om);
    wr_finite_attachment_response(f, xi, rail, m1, m2);
    for (i = 0; i < n; i++) {
        wr_finite_get_attachment(f, i, &a);
        x[i] = a.x;
    }
    wr_finite_solve(f, 1, &xi, n, x, w, NULL);
    for (i = 0; i < n; i++) {
        double complex k1, k2, K, d1, d2, wr0 = WRT_C(rail, i), z1 = WRT_C(m1, i),
                                          z2 = WRT_C(m2, i);
        double err1;
        double e = wrt_relerr(wr0, WRT_C(w, i));
        wr_finite_get_attachment(f, i, &a);
        k1 = a.param[0] * (1 + I * a.param[1]);
        k2 = a.param[3] * (1 + I * a.param[4]);
        /* force balance on the rail side: k1 (w - z1) = K w */
        switch (a.kind) {
        case WR_ATTACH_SPRING: K = k1; break;
        case WR_ATTACH_OSCILLATOR: K = k1 * (-om * om * a.param[2]) / (k1 - om * om * a.param[2]); break;
        case WR_ATTACH_SLEEPER: K = k1 * (k2 - om * om * a.param[2]) / (k1 + k2 - om * om * a.param[2]); break;
        default:
            d2 = k2 - om * om * a.param[5];
            d1 = k1 + k2 - om * om * a.param[2] - k2 * k2 / d2;
            K = k1 * (d1 - k1) / d1;
        }
        err1 = a.kind == WR_ATTACH_SPRING ? cabs(z1) : cabs(k1 * (wr0 - z1) - K * wr0) / cabs(K * wr0);
        if (a.kind == WR_ATTACH_DAMPER)
            err1 += cabs(k2 * (z1 - z2) + om * om * a.param[5] * z2) / cabs(k2 * z1); /* M2 balance */
        else
            err1 += cabs(z2);
        if (!(e <= ew))
            ew = e;
        if (!(err1 <= eb))
            eb = err1;
    }
    wrt_check(n == 7 && ew <= 1e-13 && eb <= 1e-12,
              "attachment responses: rail = G(x_att, xi) (%.2e), masses satisfy their force "
              "balance (%.2e)", ew, eb);
    wr_finite_destroy(f);
}

/* ------------------------------------------------------------ errors */

static int create_status(const wr_finite_config *fc, const char *needle, char *msg)
{
    wr_error err;
    wr_finite *f;
    memset(&err, 0, sizeof err);
    f = wr_finite_create(fc, &err);
    strcpy(msg, err.message);
    if (f) {
        wr_finite_destroy(f);
        return WR_OK;
    }
    if (needle && !strstr(err.message, needle))
        return 999; /* wrong message */
    return err.status;
}

/* A stretch [0, 2] m of bare rail with free ends: the base of the refused
 * configurations below, each of which changes one thing. */
static wr_finite_config bare_stretch(void)
{
    wr_finite_config fc;
    wr_finite_config_init(&fc);
    fc.x_start = 0.0;
    fc.x_end = 2.0;
    return fc;
}

/* The bare stretch holding two sleepers, at 0.5 m and at x1. */
static wr_finite_config two_sleepers(wr_attachment two[2], double x1)
{
    wr_finite_config fc = bare_stretch();
    two[0] = wr_attachment_sleeper(0.5, 300e6, 0.3, 131, 40e6, 0.6);
    two[1] = wr_attachment_sleeper(x1, 300e6, 0.3, 131, 40e6, 0.6);
    fc.attachments = two;
    fc.n_attachments = 2;
    return fc;
}

static void refuses_bad_extent_and_rail(void)
{
    wr_finite_config base = bare_stretch(), fc;
    wr_error err;
    char msg[WR_ERRMSG_SIZE];
    int st;

    wrt_check(wr_finite_create(NULL, &err) == NULL && err.status == WR_EINVAL,
              "create(NULL) -> WR_EINVAL: %s", err.message);
    fc = base;
    fc.x_end = 0.0;
    st = create_status(&fc, "length", msg);
    wrt_check(st == WR_EINVAL, "zero length -> WR_EINVAL: %s", msg);
    fc.x_end = -1.0;
    st = create_status(&fc, "length", msg);
    wrt_check(st == WR_EINVAL, "negative length -> WR_EINVAL: %s", msg);
    fc = base;
    fc.x_start = NAN;
    wrt_check(create_status(&fc, "x_start", msg) == WR_EINVAL, "NaN x_start -> WR_EINVAL: %s",
              msg);
    fc = base;
    fc.rail.E = -1;
    wrt_check(create_status(&fc, "rail.E", msg) == WR_EINVAL, "bad rail -> WR_EINVAL: %s", msg);
}

static void refuses_bad_attachments(void)
{
    wr_attachment two[2];
    wr_finite_config fc = two_sleepers(two, 2.5);
    char msg[WR_ERRMSG_SIZE];

    wrt_check(create_status(&fc, "attachments[1].x = 2.5", msg) == WR_EINVAL,
              "attachment outside the stretch -> WR_EINVAL: %s", msg);
    two[1].x = 0.5;
    wrt_check(create_status(&fc, "overlap", msg) == WR_EINVAL,
              "overlapping attachments -> WR_EINVAL: %s", msg);
    two[1].x = 0.5 + 1e-5;
    wrt_check(create_status(&fc, "overlap", msg) == WR_EINVAL,
              "attachments 10 um apart -> WR_EINVAL: %s", msg);
    two[1].x = 1.0;
    two[1].param[0] = 0;
    wrt_check(create_status(&fc, "attachments[1].k_pad", msg) == WR_EINVAL,
              "bad attachment stiffness -> WR_EINVAL: %s", msg);
    two[1].param[0] = 300e6;
    two[1].kind = 17;
    wrt_check(create_status(&fc, "kind", msg) == WR_EINVAL, "bad attachment kind -> WR_EINVAL: %s",
              msg);
    two[1].kind = WR_ATTACH_SLEEPER;
    fc.attachments = NULL;
    wrt_check(create_status(&fc, "NULL", msg) == WR_EINVAL, "NULL attachments -> WR_EINVAL: %s",
              msg);
}

static void refuses_bad_ends(void)
{
    wr_attachment two[2];
    wr_finite_config fc = two_sleepers(two, 2.0);
    char msg[WR_ERRMSG_SIZE];

    /* the right end track has a sleeper at cell position 0, i.e. at x_end */
    fc.right.kind = WR_END_PERIODIC;
    wr_track_config_paper(&fc.right.track, WR_PAD_STIFF, 0.544, 0);
    wrt_check(create_status(&fc, "right end", msg) == WR_EINVAL,
              "attachment on the periodic end's first sleeper -> WR_EINVAL: %s", msg);
    fc.right.track.bay = 0;
    fc.n_attachments = 1;
    wrt_check(create_status(&fc, "right.track", msg) == WR_EINVAL,
              "bad periodic end track -> WR_EINVAL: %s", msg);
    wr_track_config_free(&fc.right.track);
    fc = bare_stretch();
    fc.left.kind = 9;
    wrt_check(create_status(&fc, "left.kind", msg) == WR_EINVAL, "bad end kind -> WR_EINVAL: %s",
              msg);
}

static void refuses_bad_mesh_limits(void)
{
    wr_finite_config base = bare_stretch(), fc;
    wr_track_config tc;
    wr_error err;
    char msg[WR_ERRMSG_SIZE];

    fc = base;
    fc.max_element = -0.1;
    wrt_check(create_status(&fc, "max_element", msg) == WR_EINVAL,
              "negative max_element -> WR_EINVAL: %s", msg);
    fc = base;
    fc.max_sources = 100000;
    wrt_check(create_status(&fc, "max_sources", msg) == WR_EINVAL,
              "absurd max_sources -> WR_EINVAL: %s", msg);
    fc = base;
    fc.x_end = 9e5;
    fc.max_element = 1e-4;
    wrt_check(create_status(&fc, "nodes", msg) == WR_ENOMEM, "absurd mesh -> WR_ENOMEM: %s", msg);
    wr_track_config_paper(&tc, WR_PAD_STIFF, 0.544, 1);
    wrt_check(wr_finite_config_periodic(&fc, &tc, 0, 0, abuf, MAXA, &err) == WR_EINVAL,
              "config_periodic with 0 cells -> WR_EINVAL: %s", err.message);
    wrt_check(wr_finite_config_periodic(&fc, &tc, 0, 10, abuf, 5, &err) == WR_EINVAL,
              "config_periodic with a small buffer -> WR_EINVAL: %s", err.message);
    wr_track_config_free(&tc);
}

/* Per-frequency and per-solve errors on a bare stretch closed on the left by
 * the paper track (so that omega = 0 is not a rigid-body case). */
static void refuses_bad_frequency_and_points(void)
{
    wr_finite_config fc = bare_stretch();
    wr_attachment a;
    wr_error err;
    wr_finite *f;
    double x = 0.1, bad = 9.0, nanv = NAN, w[4] = {7, 7, 7, 7};
    int st;

    fc.left.kind = WR_END_PERIODIC;
    wr_track_config_paper(&fc.left.track, WR_PAD_STIFF, 0.544, 0);
    f = wr_finite_create(&fc, &err);
    wr_track_config_free(&fc.left.track);
    if (!f) {
        wrt_check(0, "create: %s", err.message);
        return;
    }
    st = wr_finite_solve(f, 1, &x, 1, &x, w, NULL);
    wrt_check(st == WR_ENOTREADY, "solve before set_omega -> WR_ENOTREADY: %s",
              wr_finite_errmsg(f));
    st = wr_finite_set_omega(f, NAN);
    wrt_check(st == WR_EINVAL, "set_omega(NaN) -> WR_EINVAL: %s", wr_finite_errmsg(f));
    st = wr_finite_set_omega(f, WR_OMEGA_MAX);
    wrt_check(st == WR_EINVAL && strstr(wr_finite_errmsg(f), "max_element"),
              "set_omega(WR_OMEGA_MAX) -> WR_EINVAL (mesh too coarse): %s", wr_finite_errmsg(f));
    wr_finite_set_omega(f, 1000.0);
    st = wr_finite_solve(f, 1, &x, 1, &bad, w, NULL);
    wrt_check(st == WR_EINVAL && strstr(wr_finite_errmsg(f), "x[0] = 9") && w[0] == 7,
              "receiver outside the stretch -> WR_EINVAL, nothing written: %s",
              wr_finite_errmsg(f));
    st = wr_finite_solve(f, 1, &nanv, 1, &x, w, NULL);
    wrt_check(st == WR_EINVAL && strstr(wr_finite_errmsg(f), "xi[0]"),
              "NaN source -> WR_EINVAL: %s", wr_finite_errmsg(f));
    st = wr_finite_solve(f, 1, &x, 1, &x, NULL, NULL);
    wrt_check(st == WR_EINVAL, "NULL output -> WR_EINVAL: %s", wr_finite_errmsg(f));
    st = wr_finite_attachment_response(f, bad, w, NULL, NULL);
    wrt_check(st == WR_EINVAL, "attachment_response outside -> WR_EINVAL: %s",
              wr_finite_errmsg(f));
    st = wr_finite_receptance(f, 1, &nanv, 1, &x, &x, w, NULL);
    wrt_check(st == WR_EINVAL, "receptance with NaN omega -> WR_EINVAL: %s", wr_finite_errmsg(f));
    st = wr_finite_attachment_response(f, x, w, NULL, NULL);
    wrt_check(st == WR_ENOTREADY, "attachment_response after a failed set_omega -> "
              "WR_ENOTREADY: %s", wr_finite_errmsg(f));
    wrt_check(wr_finite_get_attachment(f, 5, &a) == WR_EINVAL,
              "get_attachment out of range -> WR_EINVAL");
    /* the left end has sleepers, so omega = 0 is fine */
    wrt_check(wr_finite_set_omega(f, 0.0) == WR_OK, "static case with one supported end: ok");
    wr_finite_destroy(f);
}

/* Systems that are singular at one frequency: WR_ESINGULAR, and the stretch
 * stays unusable until a successful set_omega. */
static void singular_systems_are_reported(void)
{
    wr_finite_config fc = bare_stretch();
    wr_attachment one;
    wr_error err;
    wr_finite *f;
    double x = 0.1, w[4];
    int st;

    /* a free stretch at omega = 0 is a rigid body */
    f = wr_finite_create(&fc, &err);
    st = wr_finite_set_omega(f, 0.0);
    wrt_check(st == WR_ESINGULAR, "free-free stretch without supports at omega = 0 -> "
              "WR_ESINGULAR: %s", wr_finite_errmsg(f));
    st = wr_finite_solve(f, 1, &x, 1, &x, w, NULL);
    wrt_check(st == WR_ENOTREADY, "solve after a failed set_omega -> WR_ENOTREADY");
    wr_finite_destroy(f);
    fc.left.kind = WR_END_PERIODIC;
    wr_track_config_init(&fc.left.track);
    f = wr_finite_create(&fc, &err);
    st = wr_finite_set_omega(f, 0.0);
    wrt_check(st == WR_ESINGULAR && strstr(wr_finite_errmsg(f), "left end"),
              "bare-rail periodic end at omega = 0 -> WR_ESINGULAR: %s", wr_finite_errmsg(f));
    wr_finite_destroy(f);
    /* an undamped oscillator exactly at its own resonance */
    fc = bare_stretch();
    one = wr_attachment_oscillator(0.7, 1e6, 0.0, 4.0); /* omega^2 m = k exactly at 500 */
    fc.attachments = &one;
    fc.n_attachments = 1;
    f = wr_finite_create(&fc, &err);
    st = wr_finite_set_omega(f, 500.0);
    wrt_check(st == WR_ESINGULAR && strstr(wr_finite_errmsg(f), "resonance"),
              "undamped oscillator at its resonance -> WR_ESINGULAR: %s", wr_finite_errmsg(f));
    wr_finite_destroy(f);
}

static void null_handle_is_refused(void)
{
    wrt_check(strcmp(wr_finite_errmsg(NULL), "") == 0, "errmsg(NULL) is \"\"");
    wr_finite_destroy(NULL);
    wrt_check(wr_finite_set_omega(NULL, 1.0) == WR_EINVAL &&
                  wr_finite_solve(NULL, 0, NULL, 0, NULL, NULL, NULL) == WR_EINVAL,
              "NULL handle -> WR_EINVAL");
}

void wrt_suite_finite(void)
{
    test_periodic_agreement();
    test_end_independence();
    test_transition();
    test_defect_local();
    test_reciprocity();
    test_row_reference();
    test_free_rail();
    test_beams();
    test_attachment_response();
    refuses_bad_extent_and_rail();
    refuses_bad_attachments();
    refuses_bad_ends();
    refuses_bad_mesh_limits();
    refuses_bad_frequency_and_points();
    singular_systems_are_reported();
    null_handle_is_refused();
}
