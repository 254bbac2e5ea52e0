/* stretch_hanging.c — a voided sleeper (its ballast removed: the sleeper
 * hangs on its pad) and a hanging one (its ballast a unilateral contact
 * 1 mm below it) in the causal twin of the soft-pad track (0.6 m bays),
 * one wheel at 10, 40 and 80 m/s over 12 m of a 30-bay stretch (2 cm
 * elements, 2 mm steps): the peak contact force and the peak ballast
 * force of the sleepers around it, intact, voided and over the gap.
 * Prints two lines per speed (docs/stretch.md, "A voided sleeper", "A
 * hanging sleeper with a gap").
 *     make build/tools/stretch_hanging && build/tools/stretch_hanging */
#include <stdio.h>
#include <stdlib.h>

#include "wr.h"

#define BAYS 30

/* voided: 0 intact, 1 the ballast removed, 2 a 1 mm gap */
static int run(const wr_track_config *tc, int voided, double speed, double *ballast,
               double *qmax)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_ballast_gap gap = {0.0, 1e-3};
    wr_stretch *s;
    wr_error e;
    double lo[BAYS], *Q;
    int n = (int)(12.0 / 0.002), k;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    if (voided == 2) {
        sc.layout.gaps = &gap;
        sc.layout.n_gaps = 1;
    }
    if (voided == 1) { /* the sleeper at x = 0 keeps its pad and mass, loses its ballast */
        wr_attachment a = wr_attachment_oscillator(buf[15].x, buf[15].param[0], buf[15].param[1],
                                                   buf[15].param[2]);
        a.law[0] = buf[15].law[0];
        buf[15] = a;
    }
    sc.dt = 0.002 / speed;
    sc.speed = speed;
    sc.f_max = 0.12 / sc.dt;
    sc.element = 0.02;
    sc.buffer = 10.0;
    sc.n_wheels = 1;
    sc.wheel[0].x0 = -6.0;
    s = wr_stretch_create(&sc, &e);
    Q = malloc((size_t)n * sizeof *Q);
    if (!s || !Q || wr_stretch_run(s, (size_t)n, NULL, Q, NULL, NULL) < 0) {
        printf("failed: %s\n", s ? wr_stretch_errmsg(s) : e.message);
        return -1;
    }
    wr_stretch_envelope(s, WR_STRETCH_SPRING1_FORCE, BAYS, ballast, lo);
    *qmax = 0;
    for (k = 0; k < n; k++)
        if (Q[k] > *qmax)
            *qmax = Q[k];
    wr_stretch_destroy(s);
    free(Q);
    return 0;
}

int main(void)
{
    const double speeds[3] = {10.0, 40.0, 80.0};
    wr_track_config tc;
    int j, i;
    wr_track_config_paper(&tc, WR_PAD_SOFT, 0.6, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    for (j = 0; j < 3; j++) {
        double b0[BAYS], b1[BAYS], b2[BAYS], q0, q1, q2;
        if (run(&tc, 0, speeds[j], b0, &q0) || run(&tc, 1, speeds[j], b1, &q1) ||
            run(&tc, 2, speeds[j], b2, &q2))
            return 1;
        printf("V %g m/s: peak contact force %.0f -> %.0f N; peak ballast force (kN) at "
               "x = -1.2 .. 1.2 m: intact", speeds[j], q0, q1);
        for (i = 13; i <= 17; i++)
            printf(" %.2f", b0[i] / 1e3);
        printf(", voided at 0:");
        for (i = 13; i <= 17; i++)
            printf(" %.2f", b1[i] / 1e3);
        printf("; neighbours %+.0f %%, %+.0f %%\n", 100 * (b1[14] / b0[14] - 1),
               100 * (b1[16] / b0[16] - 1));
        printf("V %g m/s: 1 mm gap at 0: peak contact force %.0f N; peak ballast force (kN)",
               speeds[j], q2);
        for (i = 13; i <= 17; i++)
            printf(" %.2f", b2[i] / 1e3);
        printf("; neighbours %+.0f %%, %+.0f %%\n", 100 * (b2[14] / b0[14] - 1),
               100 * (b2[16] / b0[16] - 1));
    }
    wr_track_config_free(&tc);
    return 0;
}
