/* bench_stretch.c — the time-domain finite stretch (wr_stretch.h): one
 * wheel over 100 m at 2 mm steps resolving 5 kHz (100 m/s, dt = 20 us:
 * Newmark's period error 3.3 % at 5 kHz), on the causal twin of the
 * publication's soft-pad track (0.6 m bays; every spring and the rail a
 * 10-branch prony law), with a rough rail; beside it the periodic kernel
 * method (wr_kernel + wr_contact) over the same 100 m.  Prints wall and
 * CPU times on one core (the target: the stretch within 10 s of CPU).
 *
 * Each method runs RUNS times and the best CPU time is the figure, as
 * bench_train and bench_kernel report theirs: other processes and the
 * virtual machine only ever add time (single runs of the stretch scatter
 * by 20 % on an idle machine here).  Every run is printed, and the runs
 * must give the same forces bit for bit. */
#include "bench_timer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "wr.h"

#define RUNS 3

static double cpu_now(void)
{
    return (double)clock() / CLOCKS_PER_SEC;
}

/* One stretch run from create to destroy: CPU time, or -1 on failure. */
static double time_stretch(const wr_stretch_config *sc, int n, const double *r, double *Q,
                           wr_stretch_info *info, double *wall_create, double *wall_run)
{
    double c0 = cpu_now(), t0 = bench_now(), cpu;
    wr_error e;
    wr_stretch *s = wr_stretch_create(sc, &e);
    *wall_create = bench_now() - t0;
    if (!s) {
        printf("stretch refused: %s\n", e.message);
        return -1;
    }
    t0 = bench_now();
    if (wr_stretch_run(s, (size_t)n, r, Q, NULL, NULL) < 0) {
        printf("run failed: %s\n", wr_stretch_errmsg(s));
        wr_stretch_destroy(s);
        return -1;
    }
    *wall_run = bench_now() - t0;
    cpu = cpu_now() - c0;
    wr_stretch_get_info(s, info);
    wr_stretch_destroy(s);
    return cpu;
}

/* One periodic kernel run (table and contact steps): CPU time, or -1. */
static double time_kernel(const wr_track_config *tc, double V, double step, int n,
                          const double *r, double *Q, double *wall_table, double *wall_steps)
{
    double c0 = cpu_now(), t0 = bench_now(), cpu = -1;
    wr_kernel_config kc;
    wr_contact_config cc;
    wr_contact *c = NULL;
    wr_error e;
    wr_track *t = wr_track_create(tc, &e);
    wr_kernel *K = NULL;
    wr_kernel_config_init(&kc);
    kc.speed = V;
    kc.step = step;
    kc.memory = 0.1;
    kc.threads = 1;
    K = t ? wr_kernel_create(t, &kc, &e) : NULL;
    *wall_table = bench_now() - t0;
    wr_contact_config_init(&cc);
    c = K ? wr_contact_create(K, &cc, &e) : NULL;
    if (!c)
        printf("kernel refused: %s\n", e.message);
    t0 = bench_now();
    if (c && wr_contact_run(c, (size_t)n, r, Q, NULL, NULL) >= 0)
        cpu = cpu_now() - c0;
    *wall_steps = bench_now() - t0;
    wr_contact_destroy(c);
    wr_kernel_destroy(K);
    wr_track_destroy(t);
    return cpu;
}

static double best(const double *v)
{
    double b = v[0];
    int i;
    for (i = 1; i < RUNS; i++)
        b = v[i] < b ? v[i] : b;
    return b;
}

int main(void)
{
    const double V = 100.0, step = 0.002, bay = 0.6, run = 100.0;
    const int cells = 172, n = (int)(run / step);
    wr_track_config tc;
    wr_attachment *buf = malloc(cells * sizeof *buf);
    wr_stretch_config sc;
    wr_stretch_info info;
    double *r = malloc(n * sizeof *r), *Q = malloc(n * sizeof *Q), *Q0 = malloc(n * sizeof *Q0);
    double cpu_s[RUNS], cpu_k[RUNS], t_create = 0, t_run = 0, t_k = 0, t_c = 0;
    int k, same = 1;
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
    for (k = 0; k < RUNS; k++) {
        if ((cpu_s[k] = time_stretch(&sc, n, r, k ? Q : Q0, &info, &t_create, &t_run)) < 0)
            return 1;
        same = same && (k == 0 || memcmp(Q, Q0, (size_t)n * sizeof *Q) == 0);
        printf("stretch run %d: %.0f m at %.0f mm steps, %.0f m/s, f_max %.0f Hz: %zu dofs "
               "(%zu nodes, element %.3f m, %d Maxwell branches), create %.2f s, %d steps "
               "%.2f s (%.1f us/step, %zu solves), CPU %.2f s\n",
               k + 1, run, step * 1e3, V, sc.f_max, info.n_dof, info.n_nodes, info.element,
               info.n_branches, t_create, n, t_run, 1e6 * t_run / n, info.solves, cpu_s[k]);
    }
    for (k = 0; k < RUNS; k++)
        if ((cpu_k[k] = time_kernel(&tc, V, step, n, r, Q, &t_k, &t_c)) < 0)
            return 1;
    printf("periodic kernel, same run (last of %d): kernel table %.2f s (0.1 s memory, one "
           "thread), %d contact steps %.2f s\n", RUNS, t_k, n, t_c);
    printf("the %d stretch runs' forces %s\n", RUNS,
           same ? "identical bit for bit" : "DIFFER (not deterministic)");
    printf("CPU time, best of %d (the runs: %.2f, %.2f, %.2f s): periodic kernel %.2f s, "
           "stretch %.2f s (%.1f times the kernel's; target 10 s)\n",
           RUNS, cpu_s[0], cpu_s[1], cpu_s[2], best(cpu_k), best(cpu_s),
           best(cpu_s) / best(cpu_k));
    wr_track_config_free(&tc);
    free(buf);
    free(r);
    free(Q);
    free(Q0);
    return same ? 0 : 1;
}
