/* test_stretch_periodic.c — the time-domain stretch against today's
 * periodic kernel method (exact periodic receptance, wr_kernel +
 * wr_contact) on a periodic stretch with causal laws: one wheel at 40 m/s
 * over the causal twin of the soft-pad track, smooth and rough rail.
 *
 * What is measured: the RMS difference of the contact forces over a window
 * after the start transient, relative to the RMS of the kernel force's
 * dynamic part.  Both start from rest (no history, the load applied from
 * t = 0): the two methods' static starts differ (the kernel's wheel has
 * rolled for its whole memory, the stretch's stood still), and that
 * difference decays slowly through the twin's creep branches, into the
 * window.  With the support's kink read from its dynamic force and the
 * static correction's support part acting below the rail-on-pad resonance
 * (docs/stretch.md, "Convergence"), the element is no longer what limits
 * the stretch here: 2 cm and 1 cm elements are both at the floor of the
 * 2 mm step, about 1 % of the dynamic part (docs/stretch_validation.md,
 * section 5). */
#include <stdlib.h>

#include "wr.h"
#include "wrtest.h"

#define V 40.0
#define STEP 0.002
#define BAYS 20
#define BAY 0.6

static void run_stretch(const wr_track_config *tc, double element, const double *r, int n,
                        double *Q)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_stretch *s;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    sc.dt = STEP / V;
    sc.speed = V;
    sc.f_max = 2000;
    sc.element = element;
    sc.buffer = 10.0;
    sc.start = WR_START_REST;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = -0.5 * BAYS * BAY + 1.0;
    s = wr_stretch_create(&sc, NULL);
    if (!s || wr_stretch_run(s, (size_t)n, r, Q, NULL, NULL) < 0)
        for (int k = 0; k < n; k++)
            Q[k] = 0;
    wr_stretch_destroy(s);
}

/* RMS(Q - Qk) / RMS(Qk - mean) over steps k0 .. k1 - 1. */
static double relative(const double *Q, const double *Qk, int k0, int k1)
{
    double mean = 0, dyn = 0, dif = 0;
    int k;
    for (k = k0; k < k1; k++)
        mean += Qk[k] / (k1 - k0);
    for (k = k0; k < k1; k++) {
        dyn += (Qk[k] - mean) * (Qk[k] - mean);
        dif += (Q[k] - Qk[k]) * (Q[k] - Qk[k]);
    }
    return sqrt(dif / dyn);
}

void wrt_suite_stretch_periodic(void)
{
    wr_track_config tc;
    wr_track *t;
    wr_kernel_config kc;
    wr_kernel *K;
    wr_contact_config cc;
    int n = (int)((BAYS * BAY - 2.0) / STEP), k, rough;
    int k0 = (int)(4.0 / STEP), k1 = n - (int)(2.0 / STEP);
    double *r = malloc((n + 1) * sizeof *r), *Qk = malloc((n + 1) * sizeof *Qk);
    double *Q1 = malloc(n * sizeof *Q1), *Q2 = malloc(n * sizeof *Q2);
    wr_track_config_paper(&tc, WR_PAD_SOFT, BAY, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    t = wr_track_create(&tc, NULL);
    wr_kernel_config_init(&kc);
    kc.speed = V;
    kc.step = STEP;
    kc.memory = 0.2; /* the twin's slow creep (docs/model.md, time functions) */
    K = wr_kernel_create(t, &kc, NULL);
    wrt_check(K != NULL, "kernel of the causal twin built");
    for (rough = 0; rough < 2 && K; rough++) {
        wr_contact *c;
        double e1, e2;
        /* r[k] is the roughness at step k + 1 of the stretch = step k + 1 of
         * the kernel stepper, whose step 0 is the start (t = 0) */
        r[0] = 0;
        for (k = 0; k < n; k++) {
            double x = (k + 1) * STEP;
            r[k + 1] = rough ? 5e-6 * (sin(WRT_TWO_PI * x / 0.2) + 0.5 * sin(WRT_TWO_PI * x / 0.05)) *
                                   fmin(1.0, x)
                             : 0.0;
        }
        wr_contact_config_init(&cc);
        cc.phase0 = (int)lround(fmod(1.0, BAY) / STEP); /* x0 is 1 m into a cell */
        cc.start = WR_START_REST;
        c = wr_contact_create(K, &cc, NULL);
        wr_contact_run(c, (size_t)n + 1, r, Qk, NULL, NULL);
        wr_contact_destroy(c);
        run_stretch(&tc, 0.02, r + 1, n, Q1);
        run_stretch(&tc, 0.01, r + 1, n, Q2);
        e1 = relative(Q1, Qk + 1, k0, k1);
        e2 = relative(Q2, Qk + 1, k0, k1);
        printf("# %s rail: contact force against the kernel method, elements 2 cm %.4f, "
               "1 cm %.4f of the dynamic part\n", rough ? "rough" : "smooth", e1, e2);
        /* measured 1.14 % and 1.08 % (smooth), 1.07 % and 1.06 % (rough) at
         * 2 and 1 cm; before the kink and the split correction the error was
         * first order in the element (5.9 % and 3.0 % smooth).  What is left
         * is the step's (0.7 % at 1 cm with four stretch steps per 2 mm), so
         * within 1.5 % at both sizes, and the finer no worse */
        wrt_check(e1 < 0.015 && e2 < 0.015,
                  "%s rail: 2 cm and 1 cm elements within 1.5 %% of the dynamic part (%.4f, "
                  "%.4f)", rough ? "rough" : "smooth", e1, e2);
        wrt_check(e2 < e1 + 0.001, "%s rail: 1 cm no worse than 2 cm (%.4f -> %.4f)",
                  rough ? "rough" : "smooth", e1, e2);
    }
    wr_kernel_destroy(K);
    wr_track_destroy(t);
    wr_track_config_free(&tc);
    free(r);
    free(Qk);
    free(Q1);
    free(Q2);
}
