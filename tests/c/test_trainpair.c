/* test_trainpair.c — the single wheel's paired history sums (train_history.c,
 * "Paired sums": the next step's older lags summed beside this step's)
 * against the plain sum, bit for bit: the same products added in the same
 * order, so the forces and displacements must be identical, not close.
 * Each run is made three ways (pairs off, plain C pairs, AVX2 pairs where
 * the CPU has them) and compared with memcmp, on hand-made tables whose
 * lag counts put the pairs' cut at every position in a block of eight
 * (and below one block, where the pairs step aside), with and without lost
 * contact, and on a computed kernel. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* train.h's test entries */
int wr__train_history_paired(wr_train *t, int mode);
int wr__train_history_can_pair(void);

/* Forces, rail and wheel displacements of nsteps steps of one 600 kg
 * wheel (load 70 kN) on s, pairs in `mode`; the mode the stepper chose
 * itself into *automatic.  0, or -1 if the mode was refused or a step failed. */
static int run(const wr_kernel_set *s, int mode, int nsteps, const double *r, double *out,
               int *automatic, size_t *lost)
{
    double M[1] = {600}, f[1] = {70e3}, hz[1] = {118.6e9};
    int dof[1] = {0}, st;
    wr_vehicle_config v = {1, 1, M, NULL, NULL, f, dof};
    wr_train_config tc = {hz, WR_START_STATIC, 0};
    wr_train *tr = wr_train_create(s, &v, &tc, NULL);
    if (!tr)
        return -1;
    *automatic = wr__train_history_paired(tr, mode);
    st = *automatic < 0 ? -1 : wr_train_run(tr, (size_t)nsteps, r, out, out + nsteps, out + 2 * nsteps);
    *lost = wr_train_lost_steps(tr, 0);
    wr_train_destroy(tr);
    return st < 0 ? -1 : 0;
}

/* The ways on set s (pairs off, plain, AVX2 if the CPU has it), compared. */
static void compare(const char *what, const wr_kernel_set *s, int nsteps, const double *r,
                    int loses)
{
    size_t bytes = sizeof(double) * 3 * (size_t)nsteps, lost = 0, lost2 = 0;
    double *ref = malloc(bytes), *out = malloc(bytes);
    int automatic = -1, mode, ok, same = 1, ways = 0;
    ok = ref && out && run(s, 0, nsteps, r, ref, &automatic, &lost) == 0;
    if (loses) /* the profile's steps must part wheel and rail, for that path's sake */
        wrt_check(ok && lost > 0, "%s: %zu steps without contact", what, lost);
    wrt_check(ok && automatic == (wr__train_history_can_pair() ? 2 : 0),
              "%s: a new stepper pairs its sums exactly where the CPU has AVX2 (mode %d)", what,
              automatic);
    for (mode = 1; ok && mode <= 2; mode++) {
        int a;
        if (mode == 2 && !wr__train_history_can_pair())
            break;
        ok = run(s, mode, nsteps, r, out, &a, &lost2) == 0;
        same = same && ok && lost2 == lost && memcmp(out, ref, bytes) == 0;
        ways++;
    }
    wrt_check(ok && same, "%s: %d paired way(s) bit-identical to the plain sums over %d steps",
              what, ways, nsteps);
    free(ref);
    free(out);
}

/* One wheel on 5 phases of `lags` lags (lag 0 included), decaying and
 * varying with the phase. */
static wr_kernel_set *hand_made(int lags)
{
    enum { P = 5 };
    double off[1] = {0.0}, *tab = malloc(sizeof(double) * P * lags);
    const double *tabs[1] = {tab};
    int first[1] = {0}, n[1] = {lags}, p, k;
    wr_kernel_set *s;
    for (p = 0; p < P; p++)
        for (k = 0; k < lags; k++)
            tab[p * lags + k] = k ? 2e-10 * exp(-0.08 * k) * cos(0.7 * k + 0.3 * p)
                                  : 6e-10 * (1 + 0.2 * cos(p));
    s = wr_kernel_set_from_tables(1, off, P, 1e-4, 0.1, first, n, tabs, NULL);
    free(tab);
    return s;
}

static void hand_made_tables(void)
{
    /* history entries lags - 1: below one block (2, 8), then every cut of
     * the block (the last entry at each of the eight positions), and long */
    static const int lags[] = {3, 9, 10, 17, 18, 19, 20, 21, 22, 23, 24, 25, 200};
    int nsteps = 600, n, i;
    double *smooth = malloc(sizeof(double) * nsteps), *jumpy = malloc(sizeof(double) * nsteps);
    for (n = 0; n < nsteps; n++) {
        smooth[n] = 2e-7 * sin(0.21 * n) + 1e-7 * cos(0.13 * n);
        /* a 0.5 mm step up every 150 steps: the wheel leaves the rail */
        jumpy[n] = (n / 150 % 2) ? -5e-4 : 0.0;
    }
    for (i = 0; i < (int)(sizeof lags / sizeof lags[0]); i++) {
        wr_kernel_set *s = hand_made(lags[i]);
        char what[64];
        wrt_check(s != NULL, "a one-wheel set of %d lags", lags[i]);
        if (!s)
            continue;
        snprintf(what, sizeof what, "%d lags, smooth", lags[i]);
        compare(what, s, nsteps, smooth, 0);
        snprintf(what, sizeof what, "%d lags, losing contact", lags[i]);
        compare(what, s, nsteps, jumpy, 1);
        wr_kernel_set_destroy(s);
    }
    free(smooth);
    free(jumpy);
}

/* The paper's stiff-pad track, 60 m/s, 0.05 s of memory (1 500 lags). */
static void computed(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    double off[1] = {0.0};
    int nsteps = 4000, n;
    double *r = malloc(sizeof(double) * nsteps);
    wr_kernel_set *s;
    wr_kernel_config_init(&kc);
    kc.step = 0.002;
    kc.memory = 0.05;
    kc.grid.f_max = 8000;
    s = wr_kernel_set_create(t, &kc, 1, off, NULL, NULL);
    for (n = 0; n < nsteps; n++)
        r[n] = 3e-6 * sin(2 * WRT_PI * n * 0.002 / 0.05) + 2e-6 * sin(2 * WRT_PI * n * 0.002 / 0.13 + 1.0);
    wrt_check(s != NULL, "a one-wheel kernel set of the stiff-pad track");
    if (s)
        compare("computed kernel", s, nsteps, r, 0);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
    free(r);
}

/* The pairs serve one wheel only: a two-wheel stepper refuses them. */
static void refused(void)
{
    double M[4] = {600, 0, 0, 600}, f[2] = {70e3, 70e3}, hz[2] = {118.6e9, 118.6e9};
    int dof[2] = {0, 1};
    double off[2] = {0.0, -0.3}, tab[5 * 4] = {0};
    const double *tabs[4];
    int first[4] = {0, 0, 0, 0}, lags[4] = {4, 4, 4, 4}, k;
    wr_vehicle_config v = {2, 2, M, NULL, NULL, f, dof};
    wr_train_config tc = {hz, WR_START_STATIC, 0};
    wr_kernel_set *s2;
    wr_train *tr;
    wr_error err;
    for (k = 0; k < 5; k++)
        tab[k * 4] = 5e-11;
    for (k = 0; k < 4; k++)
        tabs[k] = tab;
    s2 = wr_kernel_set_from_tables(2, off, 5, 1e-4, 0.05, first, lags, tabs, &err);
    tr = s2 ? wr_train_create(s2, &v, &tc, &err) : NULL;
    wrt_check(s2 && tr, "a two-wheel stepper on hand-made tables (%s)", tr ? "" : err.message);
    wrt_check(tr && wr__train_history_paired(tr, 1) == -1 && wr__train_history_paired(tr, 0) == 0,
              "two wheels: pairs refused, off accepted");
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s2);
}

void wrt_suite_trainpair(void)
{
    hand_made_tables();
    computed();
    refused();
}
