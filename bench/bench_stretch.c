/* bench_stretch.c — the time-domain finite stretch (wr_stretch.h): one
 * wheel over 100 m at 2 mm steps resolving 5 kHz (100 m/s, dt = 20 us:
 * Newmark's period error 3.3 % at 5 kHz), on the causal twin of the
 * publication's soft-pad track (0.6 m bays; every spring and the rail a
 * 10-branch prony law), with a rough rail; beside it the periodic kernel
 * method (wr_kernel + wr_contact) over the same 100 m.  Prints wall and
 * CPU times on one core (the target: the stretch within 10 s of CPU). */
#include "bench_timer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "wr.h"

int main(void)
{
    const double V = 100.0, step = 0.002, bay = 0.6, run = 100.0;
    const int cells = 172, n = (int)(run / step);
    wr_track_config tc;
    wr_attachment *buf = malloc(cells * sizeof *buf);
    wr_stretch_config sc;
    wr_stretch_info info;
    wr_stretch *s;
    wr_kernel_config kc;
    wr_kernel *K;
    wr_contact_config cc;
    wr_contact *c;
    wr_track *t;
    wr_error e;
    double *r = malloc(n * sizeof *r), *Q = malloc(n * sizeof *Q), t0, t_create, t_run, t_k, t_c;
    double c0, cpu_s, cpu_k;
    int k;
    wr_track_config_paper(&tc, WR_PAD_SOFT, bay, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    for (k = 0; k < n; k++) {
        double x = (k + 1) * step;
        r[k] = 5e-6 * sin(6.283185307 * x / 0.2) + 2e-6 * sin(6.283185307 * x / 0.05);
    }
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, &tc, -cells / 2, cells, buf, (size_t)cells, NULL);
    sc.dt = step / V;
    sc.speed = V;
    sc.f_max = 5000.0;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = -0.5 * cells * bay + 1.0;
    c0 = (double)clock() / CLOCKS_PER_SEC;
    t0 = bench_now();
    s = wr_stretch_create(&sc, &e);
    t_create = bench_now() - t0;
    if (!s) {
        printf("stretch refused: %s\n", e.message);
        return 1;
    }
    t0 = bench_now();
    if (wr_stretch_run(s, (size_t)n, r, Q, NULL, NULL) < 0) {
        printf("run failed: %s\n", wr_stretch_errmsg(s));
        wr_stretch_destroy(s);
        return 1;
    }
    t_run = bench_now() - t0;
    cpu_s = (double)clock() / CLOCKS_PER_SEC - c0;
    wr_stretch_get_info(s, &info);
    printf("stretch: %.0f m at %.0f mm steps, %.0f m/s, f_max %.0f Hz: %zu dofs (%zu nodes, "
           "element %.3f m, %d Maxwell branches), create %.2f s, %d steps %.2f s "
           "(%.1f us/step, %zu solves)\n",
           run, step * 1e3, V, sc.f_max, info.n_dof, info.n_nodes, info.element, info.n_branches,
           t_create, n, t_run, 1e6 * t_run / n, info.solves);
    printf("stretch: CPU time %.2f s (wall time above counts other processes' share of the "
           "core)\n", cpu_s);
    wr_stretch_destroy(s);
    t = wr_track_create(&tc, NULL);
    wr_kernel_config_init(&kc);
    kc.speed = V;
    kc.step = step;
    kc.memory = 0.1;
    kc.threads = 1;
    c0 = (double)clock() / CLOCKS_PER_SEC;
    t0 = bench_now();
    K = wr_kernel_create(t, &kc, &e);
    t_k = bench_now() - t0;
    wr_contact_config_init(&cc);
    c = K ? wr_contact_create(K, &cc, &e) : NULL;
    if (!c) {
        printf("kernel refused: %s\n", e.message);
        return 1;
    }
    t0 = bench_now();
    wr_contact_run(c, (size_t)n, r, Q, NULL, NULL);
    t_c = bench_now() - t0;
    cpu_k = (double)clock() / CLOCKS_PER_SEC - c0;
    printf("periodic kernel, same run: kernel table %.2f s (0.1 s memory, one thread), "
           "%d contact steps %.2f s; total %.2f s against the stretch's %.2f s\n",
           t_k, n, t_c, t_k + t_c, t_create + t_run);
    printf("CPU time: periodic kernel %.2f s, stretch %.2f s (%.1f times the kernel's; "
           "target 10 s)\n", cpu_k, cpu_s, cpu_s / cpu_k);
    wr_contact_destroy(c);
    wr_kernel_destroy(K);
    wr_track_destroy(t);
    wr_track_config_free(&tc);
    free(buf);
    free(r);
    free(Q);
    return 0;
}
