/* train_precision.c — what the precision of the stepper's cross tables
 * (wr_kernel_set_config.cross_precision) does to a four-wheel run: two
 * bogies of rigid 800 kg wheels (2.5 m, centres 17.5 m, 70 kN each) at
 * 60 m/s, 2 mm steps, 0.1 s memory (3000 lags: the bench's case) on the
 * paper's stiff-pad track and its soft-pad track with rail dampers, smooth and rough (2 um at 4 cm plus 1 um
 * at 27 cm), 30 000 steps.  Against WR_CROSS_DOUBLE it prints the largest
 * change of a contact force relative to the static load and to the
 * dynamic part (the largest |Q - Q0| of the double run), and of a rail
 * displacement relative to the largest displacement and to its dynamic
 * part (the largest |w - w at the first step|).  Six kernel sets: about a
 * minute.
 *     make build/tools/train_precision && build/tools/train_precision */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "wr.h"

enum { NW = 4, NS = 30000 };

static const double off[NW] = {0.0, -2.5, -17.5, -20.0};

/* The set of the given cross precision, NULL after a message. */
static wr_kernel_set *make_set(const wr_track *t, int prec)
{
    wr_kernel_config kc;
    wr_kernel_set_config sc;
    wr_kernel_set *s;
    wr_error e;
    wr_kernel_config_init(&kc);
    wr_kernel_set_config_init(&sc);
    sc.cross_precision = prec;
    if (!(s = wr_kernel_set_create(t, &kc, NW, off, &sc, &e)))
        printf("train_precision: %s\n", e.message);
    return s;
}

/* Forces Q and rail displacements w [NS][NW] of one run; Q0 the static loads. */
static int run(const wr_kernel_set *s, const double *r, double *Q, double *w, double *Q0)
{
    double M[NW * NW] = {0}, f[NW], hz[NW];
    int dof[NW], i, st;
    wr_train *tr;
    wr_error e;
    for (i = 0; i < NW; i++) {
        M[i * NW + i] = 800;
        f[i] = 70e3;
        hz[i] = 118.6e9;
        dof[i] = i;
    }
    {
        wr_vehicle_config v = {NW, NW, M, NULL, NULL, f, dof};
        wr_train_config trc = {hz, WR_START_STATIC, 0};
        tr = wr_train_create(s, &v, &trc, &e);
    }
    if (!tr) {
        printf("train_precision: %s\n", e.message);
        return -1;
    }
    st = wr_train_run(tr, NS, r, Q, w, NULL);
    wr_train_static_loads(tr, Q0);
    wr_train_destroy(tr);
    return st < 0 ? st : 0;
}

/* max |a - b| and max |c - ref| over the runs (ref per wheel, NULL: 0). */
static double maxdiff(const double *a, const double *b, const double *ref)
{
    double m = 0;
    int k;
    for (k = 0; k < NS * NW; k++)
        m = fmax(m, fabs(a[k] - (b ? b[k] : ref[k % NW])));
    return m;
}

static void compare(const char *name, wr_kernel_set *const *sets, const double *r)
{
    static double Qd[NS * NW], wd[NS * NW], Q[NS * NW], w[NS * NW];
    double Q0[NW], w0[NW], zero[NW] = {0};
    int p, i;
    static const char *pname[] = {"single", "double", "int16"};
    if (run(sets[WR_CROSS_DOUBLE], r, Qd, wd, Q0))
        return;
    for (i = 0; i < NW; i++)
        w0[i] = wd[i]; /* the static start: the first step's displacement */
    for (p = WR_CROSS_SINGLE; p <= WR_CROSS_INT16; p += 2) {
        double dQ, dw, load = 70e3;
        if (run(sets[p], r, Q, w, Q0))
            return;
        dQ = maxdiff(Q, Qd, NULL);
        dw = maxdiff(w, wd, NULL);
        printf("%-12s %-6s  force: %.2e of the load, %.2e of the dynamic part (%.0f N) | "
               "rail: %.2e of max |w|, %.2e of its dynamic part\n",
               name, pname[p], dQ / load, dQ / maxdiff(Qd, NULL, Q0), maxdiff(Qd, NULL, Q0),
               dw / maxdiff(wd, NULL, zero), dw / maxdiff(wd, NULL, w0));
        fflush(stdout);
    }
}

int main(void)
{
    static double smooth[NS * NW], rough[NS * NW];
    int n, i, pad, p;
    for (n = 0; n < NS; n++)
        for (i = 0; i < NW; i++) {
            double x = n * 0.002 + off[i];
            rough[n * NW + i] = 2e-6 * sin(2 * 3.14159265358979 * x / 0.04) +
                                1e-6 * sin(2 * 3.14159265358979 * x / 0.27);
        }
    for (pad = 0; pad < 2; pad++) {
        wr_track_config tc;
        wr_track *t;
        wr_kernel_set *sets[3];
        char name[32];
        wr_track_config_paper(&tc, pad ? WR_PAD_SOFT : WR_PAD_STIFF, 0.6, pad);
        t = wr_track_create(&tc, NULL);
        wr_track_config_free(&tc);
        for (p = 0; p < 3; p++)
            sets[p] = make_set(t, p);
        if (sets[0] && sets[1] && sets[2]) {
            sprintf(name, "%s smooth", pad ? "soft+damp" : "stiff");
            compare(name, sets, smooth);
            sprintf(name, "%s rough", pad ? "soft+damp" : "stiff");
            compare(name, sets, rough);
        }
        for (p = 0; p < 3; p++)
            wr_kernel_set_destroy(sets[p]);
        wr_track_destroy(t);
    }
    return 0;
}
