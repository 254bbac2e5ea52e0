/* stretch_convergence.c — the time-domain stretch against the periodic
 * kernel method (wr_kernel + wr_contact) over element sizes: one wheel at
 * 40 m/s over the causal twin of the soft-pad track (0.6 m bays, 20 bays,
 * 10 m buffers), 2 mm steps (or the step given with -s; the stretch
 * takes `sub` steps per kernel step), both started from rest, smooth or rough rail (the cross-check's
 * 5 um at 0.2 m and 2.5 um at 0.05 m), or (rough = 2) a single 1 um line
 * at 13 mm (3.08 kHz at 40 m/s, no multiple of the elements' passing
 * frequencies).  Prints, per element, the RMS force difference over the
 * RMS of the kernel force's dynamic part in the window 4 m after the start
 * to 2 m before the end, split into the wheel within two elements of a
 * sleeper and elsewhere (each over the whole window's dynamic part); with
 * rough = 2 also the difference of the two forces' 3.08 kHz lines over the
 * kernel's (docs/stretch_validation.md, section 5).
 *     make build/tools/stretch_convergence
 *     build/tools/stretch_convergence [-s step_m] rough(0|1|2) sub element_m ... */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"

#define V 40.0
#define BAYS 20
#define BAY 0.6
#define TWO_PI 6.283185307179586
#define LINE 0.013 /* m: the single line's wavelength (rough = 2) */

/* The stretch's force at the kernel's steps (r at them, linear between). */
static int run_stretch(const wr_track_config *tc, double step, double element, int sub,
                       const double *r, int n, double *Q)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_stretch *s;
    wr_error e;
    int k, j, st = 0;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    sc.dt = step / V / sub;
    sc.speed = V;
    sc.f_max = 2000;
    sc.element = element;
    sc.buffer = 10.0;
    sc.start = WR_START_REST;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = -0.5 * BAYS * BAY + 1.0;
    s = wr_stretch_create(&sc, &e);
    if (!s) {
        fprintf(stderr, "stretch refused: %s\n", e.message);
        return -1;
    }
    for (k = 0; k < n && st >= 0; k++)
        for (j = 1; j <= sub && st >= 0; j++) {
            double rr = r[k] + (r[k + 1] - r[k]) * j / sub, out[3];
            st = wr_stretch_step(s, &rr, 0, NULL, NULL, out);
            Q[k] = out[0];
        }
    if (st < 0)
        fprintf(stderr, "stretch: %s\n", wr_stretch_errmsg(s));
    wr_stretch_destroy(s);
    return st < 0 ? -1 : 0;
}

int main(int argc, char **argv)
{
    /* the travel step of both methods (m): -s, else 2 mm */
    double step = argc > 2 && !strcmp(argv[1], "-s") ? atof(argv[2]) : 0.002;
    int shift = argc > 2 && !strcmp(argv[1], "-s") ? 2 : 0;
    int rough = argc > 1 + shift ? atoi(argv[1 + shift]) : 0;
    int sub = argc > 2 + shift ? atoi(argv[2 + shift]) : 1, a, k, n, k0, k1;
    double *r, *Qk, *Q;
    wr_track_config tc;
    wr_track *t;
    wr_kernel_config kc;
    wr_kernel *K;
    wr_contact_config cc;
    wr_contact *c;
    if (sub < 1 || argc < 4 + shift || !(step >= 1e-4 && step <= 0.01)) {
        fprintf(stderr, "usage: stretch_convergence [-s step_m, in [1e-4, 0.01]] rough(0|1|2) "
                "sub element_m ...\n");
        return 1;
    }
    n = (int)((BAYS * BAY - 2.0) / step);
    k0 = (int)(4.0 / step);
    k1 = n - (int)(2.0 / step);
    r = malloc((n + 1) * sizeof *r);
    Qk = malloc((n + 1) * sizeof *Qk);
    Q = malloc(n * sizeof *Q);
    if (!r || !Qk || !Q) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    wr_track_config_paper(&tc, WR_PAD_SOFT, BAY, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    t = wr_track_create(&tc, NULL);
    wr_kernel_config_init(&kc);
    kc.speed = V;
    kc.step = step;
    kc.memory = 0.2;
    K = wr_kernel_create(t, &kc, NULL);
    for (k = 0; k <= n; k++) { /* r[k]: at the kernel's step k (t = k dt) */
        double x = k * step;
        double z = rough == 2 ? 1e-6 * sin(TWO_PI * x / LINE)
                              : 5e-6 * (sin(TWO_PI * x / 0.2) + 0.5 * sin(TWO_PI * x / 0.05));
        r[k] = rough ? z * fmin(1.0, x) : 0.0;
    }
    wr_contact_config_init(&cc);
    cc.phase0 = (int)lround(fmod(1.0, BAY) / step);
    cc.start = WR_START_REST;
    c = K ? wr_contact_create(K, &cc, NULL) : NULL;
    if (!c || wr_contact_run(c, (size_t)n + 1, r, Qk, NULL, NULL) < 0) {
        fprintf(stderr, "kernel method failed\n");
        return 1;
    }
    for (a = 3 + shift; a < argc; a++) {
        double h = atof(argv[a]), mean = 0, dyn = 0, dif = 0, near = 0;
        double lk[2] = {0, 0}, ld[2] = {0, 0};
        if (run_stretch(&tc, step, h, sub, r, n, Q))
            return 1;
        for (k = k0; k < k1; k++)
            mean += Qk[k + 1] / (k1 - k0);
        for (k = k0; k < k1; k++) {
            /* the wheel at step k + 1, from the first sleeper (a bay's start) */
            double x = (k + 1) * step + 1.0, ph = TWO_PI * (k + 1) * step / LINE;
            double d = fabs(fmod(x + 0.5 * BAY, BAY) - 0.5 * BAY), e = Q[k] - Qk[k + 1];
            dyn += (Qk[k + 1] - mean) * (Qk[k + 1] - mean);
            dif += e * e;
            near += d < 2 * h ? e * e : 0.0;
            lk[0] += (Qk[k + 1] - mean) * cos(ph);
            lk[1] += (Qk[k + 1] - mean) * sin(ph);
            ld[0] += e * cos(ph);
            ld[1] += e * sin(ph);
        }
        printf("%s rail, element %.4g m, step %.3g mm: RMS difference %.5f of the dynamic part "
               "(%.1f N RMS); within 2 elements of a sleeper %.4f, elsewhere %.4f",
               rough == 2 ? "one-line" : rough ? "rough" : "smooth", h, step * 1e3 / sub,
               sqrt(dif / dyn), sqrt(dyn / (k1 - k0)), sqrt(near / dyn),
               sqrt((dif - near) / dyn));
        if (rough == 2)
            printf("; line %.4f of the kernel's", hypot(ld[0], ld[1]) / hypot(lk[0], lk[1]));
        printf("\n");
    }
    wr_contact_destroy(c);
    wr_kernel_destroy(K);
    wr_track_destroy(t);
    wr_track_config_free(&tc);
    free(r);
    free(Qk);
    free(Q);
    return 0;
}
