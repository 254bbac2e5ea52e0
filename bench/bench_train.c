/* bench_train.c — the N-wheel stepper: 4 rigid wheels (two bogies of
 * 2.5 m, centres 17.5 m apart) on the stiff-pad paper track at 60 m/s,
 * 2 mm steps, 0.1 s memory (3000 lags), 60 000 steps on one core, printed
 * beside the single-wheel stepper on the same kernel in the same run; and
 * the build time of the cross tables (the kernel set minus its one
 * wr_kernel_create, on the kernel's threads).  Targets: cross tables
 * < 3 s, stepping < 1 s, four wheels within 8x one.  The four wheels step
 * with each cross_precision of the set (single, the default; double;
 * scaled 16-bit integers: the bytes the steps stream from memory), each
 * on its own set.  The stepping is timed in wall and in process CPU time
 * (clock(): what a shared machine's other jobs take from the core leaves
 * it out, not what they take from the memory bus); best of 5, the runs
 * interleaved. */
#include "bench_timer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "wr.h"

int main(void)
{
    enum { NW = 4, N = 60000 };
    double off[NW] = {0.0, -2.5, -17.5, -20.0}, M[NW * NW] = {0}, f[NW], hz[NW];
    double *r = malloc(sizeof(double) * N * NW), *Q = malloc(sizeof(double) * N * NW);
    double t_self, t_set, t1 = 1e30, tN[3] = {1e30, 1e30, 1e30}, c1 = 1e30,
           cN[3] = {1e30, 1e30, 1e30}, t0;
    static const char *pname[3] = {"single", "double", "int16"};
    size_t bytes[3] = {0, 0, 0};
    clock_t c0;
    int dof[NW], i, n, rep, P, L, p, lags_total = 0;
    wr_track_config tc;
    wr_track *t;
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    wr_kernel *K;
    wr_kernel_set *s, *sp[3] = {NULL, NULL, NULL};
    wr_error e;
    wr_track_config_paper(&tc, WR_PAD_STIFF, 0.6, 0);
    t = wr_track_create(&tc, NULL);
    wr_track_config_free(&tc);
    wr_kernel_config_init(&kc);
    t0 = bench_now();
    K = wr_kernel_create(t, &kc, &e);
    t_self = bench_now() - t0;
    t0 = bench_now();
    s = wr_kernel_set_create(t, &kc, NW, off, NULL, &e);
    t_set = bench_now() - t0;
    wr_kernel_set_config_init(&sc);
    sp[WR_CROSS_SINGLE] = s;
    for (p = WR_CROSS_DOUBLE; p <= WR_CROSS_INT16 && s; p++) {
        sc.cross_precision = p;
        if (!(sp[p] = wr_kernel_set_create(t, &kc, NW, off, &sc, &e)))
            s = NULL;
    }
    if (!K || !s) {
        printf("bench_train: %s\n", e.message);
        return 1;
    }
    wr_kernel_set_size(s, &P, &L, NULL, NULL);
    for (i = 0; i < NW * NW; i++) {
        int fl, l;
        wr_kernel_set_table(s, i / NW, i % NW, &fl, &l);
        lags_total += l;
    }
    for (i = 0; i < NW; i++) {
        M[i * NW + i] = 800;
        f[i] = 70e3;
        hz[i] = 118.6e9;
        dof[i] = i;
    }
    for (n = 0; n < N; n++)
        for (i = 0; i < NW; i++) {
            double x = n * 0.002 + off[i];
            r[n * NW + i] = 2e-6 * sin(2 * 3.14159265 * x / 0.04) + 1e-6 * sin(2 * 3.14159265 * x / 0.27);
        }
    for (rep = 0; rep < 5; rep++) {
        wr_contact_config cc;
        wr_contact *c;
        wr_vehicle_config v = {NW, NW, M, NULL, NULL, f, dof};
        wr_train_config trc = {hz, WR_START_STATIC, 0};
        wr_contact_config_init(&cc);
        c = wr_contact_create(K, &cc, NULL);
        t0 = bench_now();
        c0 = clock();
        wr_contact_run(c, N, r, Q, NULL, NULL);
        c1 = fmin(c1, (double)(clock() - c0) / CLOCKS_PER_SEC);
        t1 = fmin(t1, bench_now() - t0);
        wr_contact_destroy(c);
        for (p = 0; p < 3; p++) {
            wr_train *tr = wr_train_create(sp[p], &v, &trc, NULL);
            bytes[p] = wr_train_table_bytes(tr);
            t0 = bench_now();
            c0 = clock();
            wr_train_run(tr, N, r, Q, NULL, NULL);
            cN[p] = fmin(cN[p], (double)(clock() - c0) / CLOCKS_PER_SEC);
            tN[p] = fmin(tN[p], bench_now() - t0);
            wr_train_destroy(tr);
        }
    }
    printf("train: %d wheels (2 bogies, 2.5 m, 17.5 m), %d phases x %d lags, %d table lags kept "
           "in %d tables, %.0f MB\n", NW, P, L, lags_total, NW * NW,
           wr_kernel_set_bytes(s) / 1048576.0);
    printf("kernel set build %.2f s = single-wheel kernel %.2f s + cross tables %.2f s (%d threads)\n",
           t_set, t_self, t_set - t_self, kc.threads);
    printf("stepping %d steps, one core (best of 5), 1 wheel: %.3f s wall, %.3f s CPU\n", N, t1, c1);
    for (p = 0; p < 3; p++)
        printf("  %d wheels, cross tables in %-6s (%.1f MB streamed%s): %.3f s wall (%.1f x), "
               "%.3f s CPU (%.1f x; target <= 8, < 1 s)\n", NW, pname[p], bytes[p] / 1048576.0,
               p == WR_CROSS_SINGLE ? ", the default" : "", tN[p], tN[p] / t1, cN[p], cN[p] / c1);
    {
        /* how busy the machine was (the figures scale with it); Linux only */
        FILE *la = fopen("/proc/loadavg", "r");
        double l1;
        if (la && fscanf(la, "%lf", &l1) == 1)
            printf("load average (1 min) %.2f on this machine's cores during the run\n", l1);
        if (la)
            fclose(la);
    }
    for (p = 0; p < 3; p++)
        wr_kernel_set_destroy(sp[p]);
    wr_kernel_destroy(K);
    wr_track_destroy(t);
    free(r);
    free(Q);
    return 0;
}
