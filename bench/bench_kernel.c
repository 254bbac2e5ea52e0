/* bench_kernel.c — building the moving-wheel kernel table at paper
 * resolution: 272 phases, 0.1 s of memory at 60 m/s (3001 lags), frequencies
 * to 15 kHz.  Prints the build time on 1 and 2 threads, the ratio to a
 * DGEMM of the size of the build's product timed in the same run (the
 * floor the hardware sets), and the accuracy reached against a 30 kHz
 * table.  Then fine steps (20 us): the kernel's build time at 5, 30 and
 * 120 m/s, and a 10-revolution wheel-flat run at 30 m/s, kernel included.
 * Never fails on time. */
#include "bench_timer.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "wr.h"

/* Builds and products timed per figure: the best is the least disturbed
 * on a shared machine. */
#define REPS 5

/* The kernel at paper resolution; *secs the best of `reps` builds (the
 * machine may be shared: the best is the least disturbed). */
static wr_kernel *build(const wr_track *t, double fmax, int threads, int reps, double *secs,
                        double *cpu)
{
    wr_kernel_config kc;
    wr_kernel *k = NULL;
    int rep;
    double c_best = 1e30;
    wr_kernel_config_init(&kc);
    kc.grid.f_max = fmax;
    kc.threads = threads;
    *secs = 1e30;
    for (rep = 0; rep < reps; rep++) {
        double t0;
        clock_t c0;
        wr_kernel_destroy(k);
        t0 = bench_now();
        c0 = clock();
        k = wr_kernel_create(t, &kc, NULL);
        c_best = fmin(c_best, (double)(clock() - c0) / CLOCKS_PER_SEC);
        t0 = bench_now() - t0;
        if (t0 < *secs)
            *secs = t0;
    }
    if (cpu)
        *cpu = c_best;
    return k;
}

#ifdef WR_HAVE_BLAS
void dgemm_(const char *transa, const char *transb, const int *m, const int *n, const int *k,
            const double *alpha, const double *a, const int *lda, const double *b, const int *ldb,
            const double *beta, double *c, const int *ldc);

/* One worker's share of the reference product: a column range of C. */
typedef struct gemm_job {
    int m, n, k;
    const double *a, *b;
    double *c;
} gemm_job;

static void *gemm_run(void *arg)
{
    gemm_job *j = arg;
    const double one = 1.0, zero = 0.0;
    dgemm_("N", "N", &j->m, &j->n, &j->k, &one, j->a, &j->m, j->b, &j->k, &zero, j->c, &j->m);
    return NULL;
}

/* The reference product's operands, made once. */
typedef struct gemm_data {
    int m, k, n;
    double *a, *b, *c;
} gemm_data;

static int gemm_make(gemm_data *g, int m, int k, int n)
{
    size_t i;
    g->m = m;
    g->k = k;
    g->n = n;
    g->a = malloc((size_t)m * k * sizeof *g->a);
    g->b = malloc((size_t)k * n * sizeof *g->b);
    g->c = malloc((size_t)m * n * sizeof *g->c);
    if (!g->a || !g->b || !g->c)
        return -1;
    for (i = 0; i < (size_t)m * k; i++)
        g->a[i] = sin(0.001 * (double)i);
    for (i = 0; i < (size_t)k * n; i++)
        g->b[i] = cos(0.001 * (double)i);
    return 0;
}

/* One timing of C (m x n) = A (m x k) B (k x n) by the serial BLAS, split
 * in column ranges over `threads` threads (libwr's default count is two):
 * the wall seconds, and *cpu the process CPU seconds. */
static double dgemm_once(const gemm_data *g, int threads, double *cpu)
{
    pthread_t th[2];
    gemm_job job[2];
    double t0 = bench_now();
    clock_t c0 = clock();
    int w;
    for (w = 0; w < threads; w++) {
        int n0 = g->n * w / threads, n1 = g->n * (w + 1) / threads;
        job[w].m = g->m;
        job[w].n = n1 - n0;
        job[w].k = g->k;
        job[w].a = g->a;
        job[w].b = g->b + (size_t)g->k * n0;
        job[w].c = g->c + (size_t)g->m * n0;
        if (w > 0)
            pthread_create(&th[w], NULL, gemm_run, &job[w]);
    }
    gemm_run(&job[0]);
    for (w = 1; w < threads; w++)
        pthread_join(th[w], NULL);
    *cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    return bench_now() - t0;
}
#endif

/* Fine steps: the kernel at time step dt (step V dt, rounded to divide
 * the bay) with the automatic phase scheme, its build time in *secs. */
static wr_kernel *fine_kernel(const wr_track *t, double speed, double dt, double *secs)
{
    wr_kernel_config kc;
    wr_error e;
    wr_kernel *k;
    double t0;
    wr_kernel_config_init(&kc);
    kc.speed = speed;
    kc.step = speed * dt;
    kc.adjust_step = 1;
    t0 = bench_now();
    k = wr_kernel_create(t, &kc, &e);
    *secs = bench_now() - t0;
    if (!k)
        printf("kernel at %g m/s, dt %g s: %s\n", speed, dt, e.message);
    return k;
}

static void fine_kernel_time(const wr_track *t, double speed)
{
    wr_kernel_config used;
    double secs;
    int P, L;
    wr_kernel *k = fine_kernel(t, speed, 20e-6, &secs);
    if (!k)
        return;
    wr_kernel_size(k, &P, &L, NULL, NULL);
    wr_kernel_get_config(k, &used);
    printf("  %5.0f m/s: %4d phases x %d lags, exact rows every %.2f mm: %.2f s\n", speed, P, L,
           used.phase_spacing * 1e3, secs);
    wr_kernel_destroy(k);
}

/* A wheel of radius 0.46 m with a 50 mm flat rolling `revs` revolutions
 * at `speed`, time step dt, kernel included.  The input is the rounded
 * flat's path: a cosine dip of depth L^2 / (16 R) over the length L
 * (positive downward, as roughness), recurring every 2 pi R, the first
 * centred at 1 m. */
typedef struct flat_out {
    double kernel_s, run_s, dt, peak, lost_s;
    size_t steps;
} flat_out;

static int flat_case(const wr_track *t, double speed, double dt_want, double revs, flat_out *o)
{
    const double R = 0.46, Lf = 0.05, depth = Lf * Lf / (16 * R), circ = 2 * 3.14159265358979 * R;
    wr_kernel *k;
    wr_contact_config cc;
    wr_contact *c;
    double t0, step, *r, *q;
    size_t n, N;
    t0 = bench_now();
    if (!(k = fine_kernel(t, speed, dt_want, &o->kernel_s)))
        return -1;
    wr_kernel_size(k, NULL, NULL, &o->dt, &step);
    N = (size_t)ceil(revs * circ / step);
    r = malloc(N * sizeof *r);
    q = malloc(N * sizeof *q);
    for (n = 0; n < N; n++) {
        double x = fmod(n * step - 1.0 + 0.5 * circ, circ) - 0.5 * circ; /* from the nearest flat centre */
        if (x < -0.5 * circ)
            x += circ;
        r[n] = fabs(x) < 0.5 * Lf ? 0.5 * depth * (1 + cos(2 * 3.14159265358979 * x / Lf)) : 0.0;
    }
    wr_contact_config_init(&cc);
    c = wr_contact_create(k, &cc, NULL);
    wr_kernel_destroy(k);
    if (c)
        wr_contact_run(c, N, r, q, NULL, NULL);
    o->run_s = bench_now() - t0 - o->kernel_s;
    o->steps = N;
    o->peak = 0;
    for (n = 0; n < N; n++)
        o->peak = fmax(o->peak, q[n]);
    o->lost_s = c ? wr_contact_lost_steps(c) * o->dt : 0;
    wr_contact_destroy(c);
    free(r);
    free(q);
    return c ? 0 : -1;
}

static void flat_runs(const wr_track *t)
{
    static const double dts[4] = {80e-6, 40e-6, 20e-6, 10e-6};
    flat_out o;
    int i;
    if (!flat_case(t, 30, 20e-6, 10, &o))
        printf("wheel-flat run (R 0.46 m, 50 mm rounded flat, depth 0.34 mm, 30 m/s, dt %.2f us, 10 "
               "revolutions = %zu steps): %.2f s in all (kernel %.2f s, contact run %.2f s; target < "
               "10 s); peak force %.1f kN, %.2f ms without contact\n",
               o.dt * 1e6, o.steps, o.kernel_s + o.run_s, o.kernel_s, o.run_s, o.peak * 1e-3,
               o.lost_s * 1e3);
    printf("convergence with the step (the same flat at 30 m/s, 2 revolutions):\n"
           "     dt (us)  peak force (kN)  time without contact (ms)  kernel + run (s)\n");
    for (i = 0; i < 4; i++)
        if (!flat_case(t, 30, dts[i], 2, &o))
            printf("  %10.2f  %15.2f  %25.3f  %16.2f\n", o.dt * 1e6, o.peak * 1e-3, o.lost_s * 1e3,
                   o.kernel_s + o.run_s);
}

int main(void)
{
    wr_track_config c;
    wr_track *t;
    wr_kernel *k1, *k2, *ref;
    wr_kernel_config used;
    double s1, s2, sr, c1 = 0, c2 = 0, worst = 0, peak = 0, worst0 = 0;
    int P, L, i;
    wr_track_config_paper(&c, WR_PAD_STIFF, 0.544, 1);
    t = wr_track_create(&c, NULL);
    k1 = build(t, 15000, 1, 1, &s1, &c1);
    k2 = build(t, 15000, 2, 1, &s2, &c2);
    ref = build(t, 30000, 2, 1, &sr, NULL);
    wr_kernel_size(k2, &P, &L, NULL, NULL);
    wr_kernel_get_config(k2, &used);
    for (i = 0; i < P * L; i++) {
        double a = wr_kernel_table(k2)[i], b = wr_kernel_table(ref)[i];
        peak = fmax(peak, fabs(b));
        worst = fmax(worst, fabs(a - b));
        if (i % L == 0)
            worst0 = fmax(worst0, fabs(a - b) / fabs(b));
    }
    printf("kernel table %d phases x %d lags (stiff pad, bay 0.544 m, dampers, 60 m/s, 2 mm steps)\n",
           P, L);
#ifdef WR_HAVE_BLAS
    {
        /* the build's product: P rows x (frequencies x 2 waves x re/im)
         * inner terms x P (nmax + 1) source columns */
        int nf = (int)ceil(used.grid.f_max * used.grid.period), nmax = (P - 1 + L - 1) / P;
        int inner = 4 * nf, ncol = P * (nmax + 1), rep;
        double g1 = 1e30, g2 = 1e30, gc1 = 1e30, gc2 = 1e30;
        gemm_data g;
        /* What is compared: all of wr_kernel_create (Bloch waves, factor
         * assembly, the product, lag corrections, the table) against one
         * DGEMM call of the product's m, k, n (its flops: the floor).  The
         * build does its product in chunks of 128 frequencies and column
         * blocks fixed by the shape (the order that keeps the tables
         * bit-identical on any thread count), which BLIS runs ~1.05 times
         * slower than the one large call: that share of the ratio is the
         * price of determinism, not of the other stages.  Builds and
         * DGEMMs alternate, REPS rounds, the best of each (a disturbed
         * DGEMM alone would flatter the ratio); CPU time first: on a
         * shared machine the wall time also counts other jobs. */
        int ok = gemm_make(&g, P, inner, ncol) == 0;
        for (rep = 0; ok && rep < REPS; rep++) {
            double ws, wc;
            wr_kernel_destroy(k1);
            wr_kernel_destroy(k2);
            k1 = build(t, 15000, 1, 1, &ws, &wc);
            s1 = fmin(s1, ws);
            c1 = fmin(c1, wc);
            g1 = fmin(g1, dgemm_once(&g, 1, &wc));
            gc1 = fmin(gc1, wc);
            k2 = build(t, 15000, 2, 1, &ws, &wc);
            s2 = fmin(s2, ws);
            c2 = fmin(c2, wc);
            g2 = fmin(g2, dgemm_once(&g, 2, &wc));
            gc2 = fmin(gc2, wc);
        }
        free(g.a);
        free(g.b);
        free(g.c);
        printf("build time, f_max 15 kHz (best of %d%s): %.3f s on 1 thread, %.3f s on 2 "
               "threads\n", ok ? REPS + 1 : 1, ok ? ", alternating with the DGEMMs" : "", s1, s2);
        if (!ok) {
            printf("same-size DGEMM: out of memory for its operands (the ratio not measured)\n");
        } else {
            printf("same-size DGEMM (%d x %d x %d, serial BLAS (BLIS) per thread, best of %d): "
                   "%.3f s on 1 thread, %.3f s on 2\n", P, inner, ncol, REPS, g1, g2);
            printf("kernel build / DGEMM in CPU time: %.2f on 1 thread (build %.3f s, DGEMM "
                   "%.3f s), %.2f on 2 threads (%.3f s, %.3f s; target <= 1.5)\n", c1 / gc1, c1,
                   gc1, c2 / gc2, c2, gc2);
            printf("  in wall time: %.2f on 1 thread, %.2f on 2 threads (counts other jobs' share "
                   "of the cores)\n", s1 / g1, s2 / g2);
        }
    }
#else
    printf("build time, f_max 15 kHz: %.3f s on 1 thread, %.3f s on 2 threads\n", s1, s2);
    printf("kernel build / DGEMM: not measured (built without BLAS)\n");
#endif
    printf("identical tables on 1 and 2 threads: %s\n",
           memcmp(wr_kernel_table(k1), wr_kernel_table(k2), (size_t)P * L * sizeof(double)) ? "NO"
                                                                                           : "yes");
    printf("accuracy vs f_max 30 kHz (%.2f s): max |diff| %.1e of the peak entry; K[p][0] %.1e "
           "relative\n", sr, worst / peak, worst0);
    wr_kernel_destroy(k1);
    wr_kernel_destroy(k2);
    wr_kernel_destroy(ref);
    printf("fine steps, dt = 20 us, memory 0.1 s, 2 threads (kernel build):\n");
    fine_kernel_time(t, 5);
    fine_kernel_time(t, 30);
    fine_kernel_time(t, 120);
    flat_runs(t);
    wr_track_destroy(t);
    return 0;
}
