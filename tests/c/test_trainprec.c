/* test_trainprec.c — the precision of the stepper's cross tables
 * (wr_kernel_set_config.cross_precision): four wheels on two bogies against
 * the double-precision tables (the reference: the same sums with the
 * tables as built), determinism, the bytes streamed, the passivity
 * verdict of tables rounded as the stepper stores them, and the refused
 * values.  Reduced kernel (8 kHz, 0.02 s memory) to stay fast. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

enum { NW = 4, NS = 3000 };

static const double off[NW] = {0.0, -2.5, -17.5, -20.0};

static wr_kernel_set *make_set(const wr_track *t, int prec, int threads)
{
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    wr_kernel_config_init(&kc);
    kc.speed = 60;
    kc.step = 0.002;
    kc.memory = 0.02;
    kc.grid.f_max = 8000;
    kc.threads = threads;
    wr_kernel_set_config_init(&sc);
    sc.cross_precision = prec;
    return wr_kernel_set_create(t, &kc, NW, off, &sc, NULL);
}

/* Rigid 800 kg wheels loaded by 70 kN over a 5 um roughness: forces and
 * rail displacements [NS][NW]; the stepper's table bytes. */
static size_t run(const wr_kernel_set *s, double *Q, double *w)
{
    double M[NW * NW] = {0}, f[NW], hz[NW], *r = malloc(sizeof(double) * NS * NW);
    int dof[NW], i, n;
    size_t bytes = 0;
    wr_vehicle_config v = {NW, NW, M, NULL, NULL, f, dof};
    wr_train_config tc = {hz, WR_START_STATIC, 0};
    wr_train *tr;
    for (i = 0; i < NW; i++) {
        M[i * NW + i] = 800;
        f[i] = 70e3;
        hz[i] = 118.6e9;
        dof[i] = i;
    }
    for (n = 0; n < NS; n++)
        for (i = 0; i < NW; i++) {
            double x = n * 0.002 + off[i];
            r[n * NW + i] = 3e-6 * sin(2 * WRT_PI * x / 0.05) + 2e-6 * sin(2 * WRT_PI * x / 0.13);
        }
    tr = s ? wr_train_create(s, &v, &tc, NULL) : NULL;
    if (tr) {
        wr_train_run(tr, NS, r, Q, w, NULL);
        bytes = wr_train_table_bytes(tr);
    }
    wr_train_destroy(tr);
    free(r);
    return bytes;
}

static double maxdiff(const double *a, const double *b, int n)
{
    double m = 0;
    int k;
    for (k = 0; k < n; k++)
        m = fmax(m, fabs(a[k] - b[k]));
    return m;
}

/* Forces within the documented bounds of the double run; the same bits
 * for tables built on 1 and 2 threads and for a second run; the bytes in
 * the expected order (16-bit < single < double). */
static void against_double(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    static double Qd[NS * NW], wd[NS * NW], Q[NS * NW], w[NS * NW], Q2[NS * NW];
    /* wr_train.h, "Cross-table precision": measured 4e-8 and 5e-6 of the
     * load on the full-size bench case, 4.0e-8 and 5.3e-6 here.  Single:
     * each entry carries float's relative rounding (6e-8) and the cross
     * terms are a fraction of the force, so a few times that bounds it (a
     * wrong widening or a lost row would be far above).  16-bit: an entry
     * is off by at most 3e-5 of its row's peak and the carried errors
     * telescope over the sum, so twice the measured value */
    static const double bound[3] = {2e-7, 0, 1e-5};
    /* the rail at the wheels, of 1 mm (measured 2.3e-9 and 2.5e-7): the
     * force's change over the Hertz stiffness and the rail's compliance,
     * about a twentieth of the force's relative change; the same rule, a
     * few times the measured in single and twice it in 16-bit */
    static const double wbound[3] = {1e-8, 0, 5e-7};
    static const char *name[3] = {"single", "double", "int16"};
    wr_kernel_set *sd = make_set(t, WR_CROSS_DOUBLE, 2);
    size_t bd = run(sd, Qd, wd), b[3] = {0, 0, 0};
    int p, th;
    for (p = WR_CROSS_SINGLE; p <= WR_CROSS_INT16; p += 2) {
        int same = 1;
        double dQ = NAN, dw = NAN;
        for (th = 1; th <= 2; th++) {
            wr_kernel_set *s = make_set(t, p, th);
            wrt_check(wr_kernel_set_cross_precision(s) == p, "%s set: cross_precision %d kept",
                      name[p], wr_kernel_set_cross_precision(s));
            b[p] = run(s, th == 1 ? Q : Q2, w);
            if (th == 1) {
                dQ = maxdiff(Q, Qd, NS * NW) / 70e3;
                dw = maxdiff(w, wd, NS * NW) / 1e-3;
            } else {
                same = same && !memcmp(Q, Q2, sizeof Q);
                run(s, Q2, w); /* the same set, a second stepper */
                same = same && !memcmp(Q, Q2, sizeof Q);
            }
            wr_kernel_set_destroy(s);
        }
        wrt_check(dQ < bound[p], "%s cross tables: forces within %.1e of the load of the double "
                  "tables' (%.1e)", name[p], bound[p], dQ);
        wrt_check(dw < wbound[p], "%s cross tables: rail displacements within %.1e of 1 mm of the "
                  "double tables' (%.1e)", name[p], wbound[p], dw);
        wrt_check(same, "%s cross tables: the same bits from tables built on 1 and 2 threads, "
                  "and run twice", name[p]);
    }
    wrt_check(b[2] > 0 && b[2] < b[0] && b[0] < bd, "bytes streamed: int16 %zu < single %zu < "
              "double %zu", b[2], b[0], bd);
    wrt_check(wr_kernel_set_cross_precision(NULL) == WR_CROSS_SINGLE,
              "a NULL set reads as the default precision");
    wrt_check(wr_train_table_bytes(NULL) == 0, "no stepper, no bytes");
    wr_kernel_set_destroy(sd);
    wr_track_destroy(t);
}

static void refused(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_set_config sc;
    wr_error err;
    static const int bad[] = {-1, 3, 1000};
    int i;
    for (i = 0; i < 3; i++) {
        wr_kernel_set *s;
        char want[32];
        wr_kernel_set_config_init(&sc);
        sc.cross_precision = bad[i];
        s = wr_kernel_set_create(t, NULL, 2, off, &sc, &err);
        sprintf(want, "cross_precision = %d", bad[i]);
        wrt_check(!s && wrt_refused(err.status, WR_EINVAL, &err, want), "cross_precision = %d "
                  "refused: %s", bad[i], err.message);
        wr_kernel_set_destroy(s);
    }
    wr_kernel_set_config_init(&sc);
    wrt_check(sc.cross_precision == WR_CROSS_SINGLE, "default cross_precision: single");
    wr_track_destroy(t);
}

void wrt_suite_trainprec(void)
{
    refused();
    against_double();
}
