/* bench_stretch_vehicle.c — a two-bogie vehicle (four wheels on primary
 * suspensions, the wr.Vehicle.two_bogies defaults: 2.5 m wheelbase, bogie
 * centres 19 m apart) over 60 m of a transition in the time-domain
 * stretch: the causal twin of the soft-pad track (0.6 m bays) whose
 * ballast stiffens linearly to four times over 10 m (x = 0 .. 10 m) and
 * stays so (the right end's track is the stiff one).  60 m/s, 2 mm steps
 * (dt = 33 us, f_max 3.6 kHz, automatic elements), smooth rail.  Prints
 * wall and CPU time on one core, the peak and mean contact forces and the
 * peak ballast force before and after the transition. */
#include "bench_timer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../tests/c/two_bogies.h"
#include "wr.h"

#define NW TB_WHEELS
#define CELLS 146 /* x in [-30, 57.6] m */

/* The ballast of a sleeper (static spring and its branches) times s. */
static void scale_ballast(wr_attachment *a, double s)
{
    int j;
    a->param[3] *= s;
    for (j = 0; j < a->law[1].n_branches; j++)
        a->law[1].k_branch[j] *= s;
}

int main(void)
{
    const double V = 60.0, step = 0.002, run = 60.0;
    const int n = (int)(run / step);
    wr_track_config soft, stiff;
    wr_attachment buf[CELLS];
    wr_stretch_config sc;
    wr_stretch_info info;
    tb_vehicle v;
    wr_vehicle_model vm;
    wr_stretch *s;
    wr_error e;
    double hi[CELLS], lo[CELLS], xs[CELLS];
    double *Q = malloc((size_t)n * NW * sizeof *Q), t0, t_create, t_run, c0, cpu, qmax = 0;
    double mean = 0, bsoft = 0, bstiff = 0;
    int k, i;
    wr_track_config_paper(&soft, WR_PAD_SOFT, 0.6, 0);
    wr_track_config_make_causal(&soft, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    wr_track_config_copy(&stiff, &soft);
    scale_ballast((wr_attachment *)&stiff.attachments[0], 4.0);
    wr_stretch_config_init(&sc);
    wr_finite_config_periodic(&sc.layout, &soft, -50, CELLS, buf, CELLS, NULL);
    for (i = 0; i < CELLS; i++) /* the ramp over x = 0 .. 10 m, then 4 times */
        scale_ballast(&buf[i], 1.0 + 3.0 * fmin(1.0, fmax(0.0, buf[i].x / 10.0)));
    sc.layout.right.track = stiff;
    sc.dt = step / V;
    sc.speed = V;
    sc.f_max = 0.12 / sc.dt;
    sc.n_wheels = NW;
    tb_build(&v, sc.wheel[0].mass, sc.wheel[0].load, 1.2e6, 1.5e4, 1.25, 19.0);
    for (i = 0; i < NW; i++)
        sc.wheel[i].x0 = -28.0 + v.offset[i];
    c0 = (double)clock() / CLOCKS_PER_SEC;
    t0 = bench_now();
    if (!Q || wr_vehicle_linear_model(&v.vc, sc.dt, &vm, &e)) {
        printf("vehicle refused: %s\n", e.message);
        return 1;
    }
    sc.vehicle = &vm;
    s = wr_stretch_create(&sc, &e);
    t_create = bench_now() - t0;
    if (!s) {
        printf("stretch refused: %s\n", e.message);
        return 1;
    }
    t0 = bench_now();
    if (wr_stretch_run(s, (size_t)n, NULL, Q, NULL, NULL) < 0) {
        printf("run failed: %s\n", wr_stretch_errmsg(s));
        return 1;
    }
    t_run = bench_now() - t0;
    cpu = (double)clock() / CLOCKS_PER_SEC - c0;
    wr_stretch_get_info(s, &info);
    for (k = 0; k < n * NW; k++) {
        qmax = fmax(qmax, Q[k]);
        mean += Q[k] / n;
    }
    wr_stretch_envelope(s, WR_STRETCH_SPRING1_FORCE, CELLS, hi, lo);
    wr_stretch_support_x(s, CELLS, xs);
    for (i = 0; i < CELLS; i++) {
        if (xs[i] > -20 && xs[i] < -5)
            bsoft = fmax(bsoft, hi[i]);
        if (xs[i] > 15 && xs[i] < 30)
            bstiff = fmax(bstiff, hi[i]);
    }
    printf("stretch + two_bogies (4 wheels), 60 m of a transition (ballast x4 over 10 m) at "
           "%g m/s, 2 mm steps: %zu dofs, element %.3g m, %zu KLU solves\n", V, info.n_dof,
           info.element, info.solves);
    printf("  create %.2f s, run %.2f s (wall), %.2f s CPU; peak contact force %.1f kN, mean "
           "sum %.1f kN (weight %.1f kN); peak ballast force %.1f kN soft, %.1f kN stiff\n",
           t_create, t_run, cpu, qmax / 1e3, mean / 1e3, NW * sc.wheel[0].load / 1e3,
           bsoft / 1e3, bstiff / 1e3);
    printf("  target: 30 s on one core (the periodic kernel run of a vehicle: bench_train)\n");
    wr_stretch_destroy(s);
    wr_vehicle_model_free(&vm);
    wr_track_config_free(&soft);
    wr_track_config_free(&stiff);
    free(Q);
    return 0;
}
