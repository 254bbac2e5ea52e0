/* stretch_gap.c — the hanging sleeper three ways in the causal twin of the
 * soft-pad track (0.6 m bays): intact, voided (its ballast removed) and
 * hanging over a 1 mm gap (a unilateral ballast that touches once the
 * sleeper has gone down 1 mm); one wheel at 40 and 80 m/s over 12 m of a
 * 30-bay stretch (2 cm elements, 2 mm steps).  Prints the peak contact
 * force and the rise of the neighbouring sleepers' peak ballast force
 * (docs/stretch.md, "A hanging sleeper").
 *     make build/tools/stretch_gap && build/tools/stretch_gap */
#include <stdio.h>
#include <stdlib.h>

#include "wr.h"

#define BAYS 30
#define MID (BAYS / 2)

/* kind 0 intact, 1 voided, 2 a gap of `gap` m at the sleeper at x = 0 */
static int run(const wr_track_config *tc, int kind, double gap, double speed, double *ballast,
               double *qmax)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_ballast_gap g;
    wr_stretch *s;
    wr_error e;
    double lo[BAYS], *Q;
    int n = (int)(12.0 / 0.002), k;
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    if (kind == 1) {
        wr_attachment a = wr_attachment_oscillator(buf[MID].x, buf[MID].param[0],
                                                   buf[MID].param[1], buf[MID].param[2]);
        a.law[0] = buf[MID].law[0];
        buf[MID] = a;
    }
    g.x = buf[MID].x;
    g.gap = gap;
    if (kind == 2) {
        sc.layout.gaps = &g;
        sc.layout.n_gaps = 1;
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
    const double speeds[2] = {40.0, 80.0};
    const char *names[3] = {"intact", "voided", "1 mm gap"};
    wr_track_config tc;
    int j, c;
    wr_track_config_paper(&tc, WR_PAD_SOFT, 0.6, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    for (j = 0; j < 2; j++) {
        double b[3][BAYS], q[3];
        for (c = 0; c < 3; c++)
            if (run(&tc, c, 1e-3, speeds[j], b[c], &q[c]))
                return 1;
        for (c = 0; c < 3; c++) {
            printf("V %g m/s, %-8s: peak contact force %.1f kN; peak ballast force (kN) at "
                   "x = -0.6, 0, 0.6 m: %.2f %.2f %.2f", speeds[j], names[c], q[c] / 1e3,
                   b[c][MID - 1] / 1e3, b[c][MID] / 1e3, b[c][MID + 1] / 1e3);
            if (c)
                printf("; neighbours %+.0f %%, %+.0f %%", 100 * (b[c][MID - 1] / b[0][MID - 1] - 1),
                       100 * (b[c][MID + 1] / b[0][MID + 1] - 1));
            printf("\n");
        }
    }
    wr_track_config_free(&tc);
    return 0;
}
