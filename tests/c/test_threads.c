/* test_threads.c — thread safety: work on separate handles in two threads
 * gives bit for bit the single-thread results (a receptance sweep with
 * wr_periodic; a roughness profile synthesis and a kernel build), kernel
 * tables do not depend on the worker count, and FFTW-using handles
 * (wr_green, wr_roughness_sampler, wr_spectrum) may be created and destroyed
 * concurrently (libwr serialises FFTW's planner).  Built with ASan in
 * `make test-asan`, a planner race would show as a crash or a report.
 * The second job ends with a contact run on its kernel and profile, so a
 * receptance sweep and a contact run proceed in two threads at once. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

#define NF 400 /* frequencies of the sweep */
#define NP 3   /* (x, xi) pairs */

/* ---------------------------------------------------------------- jobs */

typedef struct sweep_job {
    const wr_track *track; /* shared: immutable */
    double out[2 * NF * NP];
    int status;
} sweep_job;

static void *run_sweep(void *arg)
{
    sweep_job *j = arg;
    static const double x[NP] = {0.2713, 0.0, 1.1377}, xi[NP] = {0.2713, 0.1291, 0.1291};
    double omega[NF];
    wr_periodic *p = wr_periodic_create(j->track, NULL);
    int f;
    for (f = 0; f < NF; f++)
        omega[f] = 6.283185307179586 * (10.0 + 12.37 * f);
    j->status = p ? wr_periodic_receptance(p, NF, omega, NP, x, xi, j->out, NULL) : -100;
    wr_periodic_destroy(p);
    return NULL;
}

#define NS 20000 /* profile samples */

typedef struct synth_job {
    const wr_track *track;
    double profile[NS];
    double *table; /* malloc'd copy of the kernel table */
    size_t table_len;
    double force[NS]; /* contact force of a run over the profile */
    int threads;   /* kernel workers */
    int status;
} synth_job;

static void *run_synth(void *arg)
{
    synth_job *j = arg;
    wr_roughness_config rc;
    wr_roughness_sampler_config pc;
    wr_kernel_config kc;
    wr_roughness *r;
    wr_roughness_sampler *pr = NULL;
    wr_kernel *k = NULL;
    int P, M;
    wr_roughness_config_init(&rc);
    rc.omega_min = 2.0;
    rc.omega_max = 352.0;
    rc.d_omega = 0.05;
    rc.seed = 20250918;
    r = wr_roughness_create(&rc, NULL);
    wr_roughness_sampler_config_init(&pc);
    pc.block = 4096;
    if (r)
        pr = wr_roughness_sampler_create(r, &pc, NULL);
    j->status = pr ? wr_roughness_sampler_sample(pr, 12.5, NS, j->profile) : -100;
    wr_roughness_sampler_destroy(pr);
    wr_roughness_destroy(r);
    wr_kernel_config_init(&kc);
    kc.memory = 0.01;
    kc.grid.f_max = 3000.0;
    kc.threads = j->threads;
    if (j->status == WR_OK && !(k = wr_kernel_create(j->track, &kc, NULL)))
        j->status = -101;
    if (k) {
        wr_contact_config cc;
        wr_contact *c;
        wr_contact_config_init(&cc);
        c = wr_contact_create(k, &cc, NULL);
        if (!c || wr_contact_run(c, NS, j->profile, j->force, NULL, NULL) < 0)
            j->status = -103;
        wr_contact_destroy(c);
        wr_kernel_size(k, &P, &M, NULL, NULL);
        j->table_len = (size_t)P * (size_t)M;
        j->table = malloc(j->table_len * sizeof(double));
        if (j->table)
            memcpy(j->table, wr_kernel_table(k), j->table_len * sizeof(double));
        else
            j->status = -102;
    }
    wr_kernel_destroy(k);
    return NULL;
}

/* ---------------------------------------------------------------- tests */

static void two_threads_match_one(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 1), *t2 = wrt_paper_track(WR_PAD_SOFT, 0.594, 1);
    static sweep_job s1, s2;     /* single-thread references */
    static synth_job y1, y2;
    static sweep_job ts;         /* the same work, in threads */
    static synth_job ty;
    pthread_t a, b;
    int ok;
    s1.track = t;
    run_sweep(&s1);
    y1.track = t2;
    y1.threads = 1;
    run_synth(&y1);
    wrt_check(s1.status == WR_OK && y1.status == WR_OK, "single-thread references computed");

    ts.track = t;
    ty.track = t2;
    ty.threads = 1;
    ok = pthread_create(&a, NULL, run_sweep, &ts) == 0;
    ok &= pthread_create(&b, NULL, run_synth, &ty) == 0;
    if (ok) {
        pthread_join(a, NULL);
        pthread_join(b, NULL);
    }
    wrt_check(ok && ts.status == WR_OK && ty.status == WR_OK, "two threads ran (status %d, %d)",
              ts.status, ty.status);
    wrt_check(memcmp(ts.out, s1.out, sizeof s1.out) == 0,
              "receptance sweep in a thread (%d frequencies x %d pairs) is bit-identical", NF, NP);
    wrt_check(memcmp(ty.profile, y1.profile, sizeof y1.profile) == 0,
              "profile synthesis in a thread (%d samples) is bit-identical", NS);
    wrt_check(memcmp(ty.force, y1.force, sizeof y1.force) == 0,
              "contact run in a thread (%d steps, beside a receptance sweep) is bit-identical", NS);
    wrt_check(ty.table && y1.table && ty.table_len == y1.table_len &&
                  memcmp(ty.table, y1.table, y1.table_len * sizeof(double)) == 0,
              "kernel table built in a thread is bit-identical (%zu entries)", y1.table_len);

    /* both threads on the same shared, immutable track */
    memset(&s2, 0, sizeof s2);
    s2.track = t;
    memset(&ts, 0, sizeof ts);
    ts.track = t;
    ok = pthread_create(&a, NULL, run_sweep, &ts) == 0;
    ok &= pthread_create(&b, NULL, run_sweep, &s2) == 0;
    if (ok) {
        pthread_join(a, NULL);
        pthread_join(b, NULL);
    }
    wrt_check(ok && memcmp(ts.out, s1.out, sizeof s1.out) == 0 &&
                  memcmp(s2.out, s1.out, sizeof s1.out) == 0,
              "two sweeps sharing one wr_track are bit-identical to the reference");

    /* determinism across worker counts: the kernel with 3 workers */
    memset(&y2, 0, sizeof y2);
    y2.track = t2;
    y2.threads = 3;
    run_synth(&y2);
    wrt_check(y2.status == WR_OK && y2.table_len == y1.table_len &&
                  memcmp(y2.table, y1.table, y1.table_len * sizeof(double)) == 0 &&
                  memcmp(y2.profile, y1.profile, sizeof y1.profile) == 0,
              "kernel table with 3 workers is bit-identical to 1 worker");
    free(y1.table);
    free(y2.table);
    free(ty.table);
    wr_track_destroy(t);
    wr_track_destroy(t2);
}

/* Each worker creates and destroys FFTW-using handles of varied sizes (so
 * the planner really plans) and checks each result. */
typedef struct churn_job {
    const wr_track *track;
    const wr_roughness *rough;
    int seed, rounds, bad;
} churn_job;

static void *run_churn(void *arg)
{
    churn_job *j = arg;
    int i;
    for (i = 0; i < j->rounds; i++) {
        size_t n = 64 + (size_t)((j->seed * 7919 + i * 104729) % 1500), k;
        wr_spectrum *s = wr_spectrum_create(n, NULL);
        double *x = malloc(n * sizeof *x), *amp = malloc((n / 2 + 1) * sizeof *amp);
        if (!s || !x || !amp) {
            j->bad++;
        } else {
            /* cosine of amplitude 0.37 at bin 5 */
            for (k = 0; k < n; k++)
                x[k] = 0.37 * cos(6.283185307179586 * 5.0 * (double)k / (double)n);
            if (wr_spectrum_amplitude(s, x, amp) || fabs(amp[5] - 0.37) > 1e-12 ||
                fabs(amp[4]) > 1e-12)
                j->bad++;
        }
        free(x);
        free(amp);
        wr_spectrum_destroy(s);
        if (i % 8 == 0) {
            wr_grid_config g;
            wr_green *gr;
            wr_grid_config_init(&g);
            g.period = 0.02 + 0.001 * (i % 5);
            g.f_max = 2000.0;
            gr = wr_green_create(j->track, &g, NULL);
            if (!gr || wr_green_set_pair(gr, 0.272, 0.272))
                j->bad++;
            else {
                size_t nt;
                double *smp;
                wr_green_size(gr, NULL, &nt, NULL);
                smp = malloc(nt * sizeof *smp);
                if (!smp || wr_green_samples(gr, smp) || !isfinite(smp[1]))
                    j->bad++;
                free(smp);
            }
            wr_green_destroy(gr);
        }
        if (i % 4 == 1) {
            wr_roughness_sampler_config pc;
            wr_roughness_sampler *p;
            double r[16];
            wr_roughness_sampler_config_init(&pc);
            pc.block = 100 + (size_t)(i % 7) * 13;
            p = wr_roughness_sampler_create(j->rough, &pc, NULL);
            if (!p || wr_roughness_sampler_sample(p, 1.0, 16, r) || !isfinite(r[0]))
                j->bad++;
            wr_roughness_sampler_destroy(p);
        }
    }
    return NULL;
}

static void concurrent_create_destroy(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_roughness_config rc;
    wr_roughness *r;
    churn_job jobs[3];
    pthread_t th[3];
    int i, started = 0, bad = 0;
    wr_roughness_config_init(&rc);
    rc.omega_min = 2.0;
    rc.omega_max = 52.0;
    rc.d_omega = 0.05;
    r = wr_roughness_create(&rc, NULL);
    for (i = 0; i < 3; i++) {
        jobs[i].track = t;
        jobs[i].rough = r;
        jobs[i].seed = i + 1;
        jobs[i].rounds = 120;
        jobs[i].bad = 0;
        started += pthread_create(&th[i], NULL, run_churn, &jobs[i]) == 0;
    }
    for (i = 0; i < started; i++) {
        pthread_join(th[i], NULL);
        bad += jobs[i].bad;
    }
    wrt_check(started == 3 && bad == 0,
              "3 threads creating/destroying wr_spectrum, wr_green, wr_roughness_sampler concurrently: "
              "%d bad results", bad);
    wr_roughness_destroy(r);
    wr_track_destroy(t);
}

void wrt_suite_threads(void)
{
    two_threads_match_one();
    concurrent_create_destroy();
}
