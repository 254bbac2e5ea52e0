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
 * 2 mm step, about 1 % of the dynamic part, and with both methods at 1 mm
 * steps the difference is below 1 % (docs/stretch_validation.md,
 * section 5). */
#include <stdlib.h>

#include "wr.h"
#include "wrtest.h"

#define V 40.0
#define BAYS 20
#define BAY 0.6

static void run_stretch(const wr_track_config *tc, double step, double element, const double *r,
                        int n, double *Q)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_stretch *s;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    sc.dt = step / V;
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

/* Both methods at the travel step `step` (m): the relative differences
 * e[rough][element] for the `ne` element sizes h[]. */
static void compare(const wr_track_config *tc, const wr_track *t, double step, int ne,
                    const double *h, double e[2][2])
{
    wr_kernel_config kc;
    wr_kernel *K;
    wr_contact_config cc;
    int n = (int)((BAYS * BAY - 2.0) / step), k, rough, i;
    int k0 = (int)(4.0 / step), k1 = n - (int)(2.0 / step);
    double *r = malloc((n + 1) * sizeof *r), *Qk = malloc((n + 1) * sizeof *Qk);
    double *Q = malloc(n * sizeof *Q);
    wr_kernel_config_init(&kc);
    kc.speed = V;
    kc.step = step;
    kc.memory = 0.2; /* the twin's slow creep (docs/model.md, time functions) */
    K = wr_kernel_create(t, &kc, NULL);
    wrt_check(K != NULL, "kernel of the causal twin built (step %g mm)", step * 1e3);
    for (rough = 0; rough < 2; rough++)
        for (i = 0; i < ne; i++)
            e[rough][i] = 1.0;
    for (rough = 0; rough < 2 && K && r && Qk && Q; rough++) {
        wr_contact *c;
        /* r[k] is the roughness at step k + 1 of the stretch = step k + 1 of
         * the kernel stepper, whose step 0 is the start (t = 0) */
        r[0] = 0;
        for (k = 0; k < n; k++) {
            double x = (k + 1) * step;
            r[k + 1] = rough ? 5e-6 * (sin(WRT_TWO_PI * x / 0.2) + 0.5 * sin(WRT_TWO_PI * x / 0.05)) *
                                   fmin(1.0, x)
                             : 0.0;
        }
        wr_contact_config_init(&cc);
        cc.phase0 = (int)lround(fmod(1.0, BAY) / step); /* x0 is 1 m into a cell */
        cc.start = WR_START_REST;
        c = wr_contact_create(K, &cc, NULL);
        wr_contact_run(c, (size_t)n + 1, r, Qk, NULL, NULL);
        wr_contact_destroy(c);
        for (i = 0; i < ne; i++) {
            run_stretch(tc, step, h[i], r + 1, n, Q);
            e[rough][i] = relative(Q, Qk + 1, k0, k1);
        }
    }
    wr_kernel_destroy(K);
    free(r);
    free(Qk);
    free(Q);
}

void wrt_suite_stretch_periodic(void)
{
    static const double h[2] = {0.02, 0.01};
    wr_track_config tc;
    wr_track *t;
    double e[2][2], f[2][2];
    int rough;
    wr_track_config_paper(&tc, WR_PAD_SOFT, BAY, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    t = wr_track_create(&tc, NULL);
    compare(&tc, t, 0.002, 2, h, e);
    compare(&tc, t, 0.001, 1, h, f);
    for (rough = 0; rough < 2; rough++) {
        const char *name = rough ? "rough" : "smooth";
        printf("# %s rail: contact force against the kernel method, 2 mm steps: elements 2 cm "
               "%.4f, 1 cm %.4f; 1 mm steps, 2 cm elements %.4f of the dynamic part\n", name,
               e[rough][0], e[rough][1], f[rough][0]);
        /* measured 1.14 % and 1.08 % (smooth), 1.07 % and 1.06 % (rough) at
         * 2 and 1 cm; before the kink and the split correction the error was
         * first order in the element (5.9 % and 3.0 % smooth).  What is left
         * is the step's (0.7 % at 1 cm with four stretch steps per 2 mm), so
         * within 1.5 % at both sizes, and the finer no worse */
        wrt_check(e[rough][0] < 0.015 && e[rough][1] < 0.015,
                  "%s rail: 2 cm and 1 cm elements within 1.5 %% of the dynamic part (%.4f, "
                  "%.4f)", name, e[rough][0], e[rough][1]);
        wrt_check(e[rough][1] < e[rough][0] + 0.001, "%s rail: 1 cm no worse than 2 cm (%.4f -> "
                  "%.4f)", name, e[rough][0], e[rough][1]);
        /* both methods at 1 mm: measured 0.90 % (smooth) and 0.81 % (rough)
         * with 2 cm elements; the step's floor falls with it, so the 1 %
         * the two methods should agree to holds */
        wrt_check(f[rough][0] < 0.01 && f[rough][0] < e[rough][0],
                  "%s rail: 1 mm steps, 2 cm elements within 1 %% of the dynamic part and "
                  "closer than at 2 mm (%.4f, 2 mm %.4f)", name, f[rough][0], e[rough][0]);
    }
    wr_track_destroy(t);
    wr_track_config_free(&tc);
}
