/* test_stretch_vehicle.c — a vehicle (wr_vehicle_ops) over the time-domain
 * stretch: two bogies on primary suspensions, four wheels.  Checks: the
 * statics (the mean contact forces carry the vehicle's weight), the limit
 * of a soft suspension (each wheel an independent rigid wheel with its
 * share of the static load, run without a vehicle), and the refusals. */
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "two_bogies.h"
#include "wrtest.h"

#define BAYS 30
#define NW TB_WHEELS
#define MW 600.0   /* kg, the wheel */
#define LOAD 70e3  /* N per wheel */
#define WX0 (-7.0) /* m, the first wheel */
#define BD 4.0     /* m between the frame centres (short: the stretch is 18 m) */

static void layout(wr_stretch_config *sc, const wr_track_config *tc, wr_attachment *buf)
{
    wr_stretch_config_init(sc);
    wr_finite_config_periodic(&sc->layout, tc, -BAYS / 2, BAYS, buf, BAYS, NULL);
    sc->dt = 0.002 / 40.0;
    sc->speed = 40.0;
    sc->f_max = 2000;
    sc->element = 0.03;
    sc->buffer = 10.0;
}

/* Run n steps with the vehicle of primary stiffness kp (kp < 0: no vehicle,
 * rigid wheels of mass MW carrying LOAD); forces into Q[n][NW]. */
static int run(const wr_track_config *tc, double kp, double cp, size_t n, double *Q)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_vehicle_model vm;
    tb_vehicle v;
    int i, st;
    wr_stretch *s;
    wr_error e;
    layout(&sc, tc, buf);
    tb_build(&v, MW, LOAD, kp > 0 ? kp : 1.0, cp, 1.25, BD);
    sc.n_wheels = NW;
    for (i = 0; i < NW; i++) {
        sc.wheel[i].x0 = WX0 + v.offset[i];
        sc.wheel[i].mass = MW;
        sc.wheel[i].load = LOAD;
    }
    memset(&vm, 0, sizeof vm);
    if (kp > 0) {
        if (wr_vehicle_linear_model(&v.vc, sc.dt, &vm, &e))
            return wrt_check(0, "vehicle model (%s)", e.message), -1;
        sc.vehicle = &vm;
    }
    s = wr_stretch_create(&sc, &e);
    wrt_check(s != NULL, "stretch with %s created (%s)", kp > 0 ? "a vehicle" : "rigid wheels",
              e.message);
    st = s ? wr_stretch_run(s, n, NULL, Q, NULL, NULL) : -1;
    wrt_check(st >= 0, "run (%s)", s ? wr_stretch_errmsg(s) : "");
    wr_stretch_destroy(s);
    wr_vehicle_model_free(&vm);
    return st < 0 ? -1 : 0;
}

static void statics_and_limit(const wr_track_config *tc)
{
    size_t n = 2000, k; /* 4 m */
    double *Qv = malloc(n * NW * sizeof *Qv), *Qs = malloc(n * NW * sizeof *Qs);
    double *Qr = malloc(n * NW * sizeof *Qr), mean = 0, dsoft = 0, dyn = 0, dstiff = 0;
    if (!Qv || !Qs || !Qr || run(tc, 1.2e6, 1.5e4, n, Qv) || run(tc, 1e2, 0, n, Qs) ||
        run(tc, -1, 0, n, Qr)) {
        free(Qv), free(Qs), free(Qr);
        return;
    }
    for (k = 0; k < n * NW; k++) {
        mean += Qv[k] / (double)n;
        dsoft = fmax(dsoft, fabs(Qs[k] - Qr[k]));
        dstiff = fmax(dstiff, fabs(Qv[k] - Qr[k]));
        dyn = fmax(dyn, fabs(Qr[k] - LOAD));
    }
    printf("# vehicle: mean contact force sum %.1f N (weight %.1f N); soft suspension "
           "(100 N/m) against rigid wheels %.3g N, the primary suspension (1.2 MN/m) %.3g N; "
           "dynamic part %.0f N\n", mean, NW * LOAD, dsoft, dstiff, dyn);
    /* the mean over 4 m of a smooth rail: the sleeper-passing ripple
     * averages out over whole bays to about 1e-4 of the load */
    wrt_check(fabs(mean / (NW * LOAD) - 1) < 1e-3, "the mean forces carry the weight (%.6g)",
              mean / (NW * LOAD));
    /* the soft suspension: the frames are isolated, the wheels rigid; the
     * vehicle's exact rigid-body update differs from Newmark's wheel at
     * second order in the step: 1 % of the dynamic part */
    wrt_check(dsoft < 1e-2 * dyn, "a soft suspension gives independent wheels (%.3g N)", dsoft);
    free(Qv);
    free(Qs);
    free(Qr);
}

static void refusals(const wr_track_config *tc)
{
    wr_attachment buf[BAYS];
    wr_stretch_config sc;
    wr_vehicle_model vm;
    tb_vehicle v;
    wr_error e;
    layout(&sc, tc, buf);
    tb_build(&v, MW, LOAD, 1.2e6, 0, 1.25, BD);
    wr_vehicle_linear_model(&v.vc, 2 * sc.dt, &vm, &e);
    sc.vehicle = &vm;
    sc.n_wheels = NW;
    wrt_check(!wr_stretch_create(&sc, &e) && strstr(e.message, "vehicle") != NULL,
              "a vehicle at another step is refused (%s)", e.message);
    sc.n_wheels = 2;
    wrt_check(!wr_stretch_create(&sc, &e) && strstr(e.message, "n_wheels = 2") != NULL,
              "a vehicle with other wheels is refused (%s)", e.message);
    wr_vehicle_model_free(&vm);
}

void wrt_suite_stretch_vehicle(void)
{
    wr_track_config tc;
    wr_track_config_paper(&tc, WR_PAD_SOFT, 0.6, 0);
    wr_track_config_make_causal(&tc, WR_CAUSAL_F_LO, WR_CAUSAL_F_HI, 0, NULL);
    refusals(&tc);
    statics_and_limit(&tc);
    wr_track_config_free(&tc);
}
