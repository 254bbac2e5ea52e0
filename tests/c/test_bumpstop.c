/* test_bumpstop.c — the vehicle interface (wr_train.h) and its second
 * implementation, the bump-stop vehicle.
 *
 * Independent references: the linear vehicle in both limits (a stop never
 * reached; a stop closed throughout with gap 0 = the linear vehicle with
 * the stop's spring), bit for bit; a fourth-order Runge-Kutta integration
 * of the piecewise-linear equations of motion at 1/64 of the step, with the
 * stop force evaluated continuously; the statics (the wheel loads carry the
 * weight); error paths.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static const double G = 9.81;

/* Two wheels (dofs 0, 1) under a bogie frame (bounce 2, pitch 3), primary
 * springs and dampers; wheel base 2.5 m. */
typedef struct bogie {
    double M[16], C[16], K[16], f[4], hz[2];
    int dof[2];
    wr_vehicle_config v;
    wr_train_config tc;
} bogie;

static void bogie_init(bogie *b, double kp, double cp)
{
    int w, p, q;
    memset(b, 0, sizeof *b);
    b->M[0] = b->M[5] = 800;
    b->M[10] = 2600;
    b->M[15] = 1500;
    b->f[0] = b->f[1] = 800 * G;
    b->f[2] = 2600 * G;
    for (w = 0; w < 2; w++) {
        double a = w ? -1.25 : 1.25, e[3] = {1, -1, -a};
        int d[3] = {w, 2, 3};
        for (p = 0; p < 3; p++)
            for (q = 0; q < 3; q++) {
                b->K[d[p] * 4 + d[q]] += kp * e[p] * e[q];
                b->C[d[p] * 4 + d[q]] += cp * e[p] * e[q];
            }
    }
    b->dof[0] = 0;
    b->dof[1] = 1;
    b->hz[0] = b->hz[1] = 118.6e9;
    b->v = (wr_vehicle_config){4, 2, b->M, b->C, b->K, b->f, b->dof};
    b->tc = (wr_train_config){b->hz, WR_START_STATIC, 0};
}

static double rough(int n, double a)
{
    double x = n * 0.002 + a;
    return 3e-6 * sin(2 * WRT_PI * x / 0.05) + 2e-6 * sin(2 * WRT_PI * x / 0.13 + 1.0);
}

/* nsteps steps of t; Q, w, z [nsteps][2][3]. */
static int run(wr_train *t, int nsteps, double amp, double *out)
{
    int n, ok = t != NULL;
    for (n = 0; ok && n < nsteps; n++) {
        double r[2] = {amp * rough(n, 0), amp * rough(n, -2.5)};
        ok = wr_train_step(t, r, out + 6 * n) >= 0;
    }
    return ok;
}

/* Limits: stops never reached and stops always closed are linear vehicles. */
static void linear_limits(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_error e;
    bogie b, b2;
    double off[2] = {0.0, -2.5}, dt, *o1, *o2, x1[4], x2[4];
    wr_bump_stop far[2] = {{2, 0, 1.0, 1e7}, {2, 1, 1.0, 1e7}}, shut[2] = {{2, 0, 0.0, 3e6},
                                                                           {2, 1, 0.0, 3e6}};
    wr_vehicle_model m;
    wr_train *ta, *tb;
    int n = 1500, ok, k;
    wr_kernel_config_init(&kc);
    kc.memory = 0.01;
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, &e);
    wr_kernel_set_size(s, NULL, NULL, &dt, NULL);
    o1 = malloc(sizeof(double) * 6 * n);
    o2 = malloc(sizeof(double) * 6 * n);
    bogie_init(&b, 1.2e6, 1.5e4);
    /* never reached: 1 m of travel (the frame sinks ~1 cm on its springs) */
    ta = wr_train_create(s, &b.v, &b.tc, &e);
    ok = wr_vehicle_bumpstop_model(&b.v, 2, far, dt, &m, &e) == WR_OK;
    tb = ok ? wr_train_create_model(s, &m, &b.tc, &e) : NULL;
    ok = ok && m.content == NULL && run(ta, n, 1.0, o1) && run(tb, n, 1.0, o2);
    wr_train_vehicle_state(ta, x1, NULL);
    wr_train_vehicle_state(tb, x2, NULL);
    wrt_check(ok && !memcmp(o1, o2, sizeof(double) * 6 * n) && !memcmp(x1, x2, sizeof x1),
              "stops never reached: the linear vehicle bit for bit (%s)", e.message);
    wr_train_destroy(ta);
    wr_train_destroy(tb);
    /* closed throughout (gap 0, the frame 1 cm below the wheels): the
     * linear vehicle with the stops' springs, bit for bit */
    bogie_init(&b2, 1.2e6, 1.5e4);
    for (k = 0; k < 2; k++) {
        int a = 2, c = k;
        b2.K[a * 4 + a] += 3e6;
        b2.K[c * 4 + c] += 3e6;
        b2.K[a * 4 + c] -= 3e6;
        b2.K[c * 4 + a] -= 3e6;
    }
    ta = wr_train_create(s, &b2.v, &b2.tc, &e);
    ok = wr_vehicle_bumpstop_model(&b.v, 2, shut, dt, &m, &e) == WR_OK;
    tb = ok ? wr_train_create_model(s, &m, &b.tc, &e) : NULL;
    ok = ok && run(ta, n, 1.0, o1) && run(tb, n, 1.0, o2);
    wr_train_vehicle_state(tb, x2, NULL);
    wrt_check(ok && !memcmp(o1, o2, sizeof(double) * 6 * n) && x2[2] - x2[0] > 0 &&
                  x2[2] - x2[1] > 0,
              "stops closed throughout: the linear vehicle with their springs bit for bit (%s)",
              e.message);
    wr_train_destroy(ta);
    wr_train_destroy(tb);
    free(o1);
    free(o2);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

/* ---------------------------------------------------------------- the reference */

/* Wheel (dof 0, 800 kg) held by a rail-like spring to ground, frame (dof
 * 1, 2600 kg) on the primary spring and damper, a stop between them
 * (closes when the frame is gap nearer the wheel than unloaded); the wheel
 * loaded by Q(t) = Qs + A sin(w t) from below. */
enum { RK_DOF = 2 };
static const double RK_M[2] = {800, 2600}, RK_KG = 8e7, RK_KP = 1.2e6, RK_CP = 1.5e4,
                    RK_KS = 2e7, RK_GAP = 0.012, RK_A = 3e4, RK_W = 2 * WRT_PI * 9;

static double rk_q(double t) { return (800 + 2600) * G + RK_A * sin(RK_W * t); }

static void rk_rhs(double t, const double *y, double *dy)
{
    double d = y[1] - y[0], v = y[3] - y[2];
    double fp = RK_KP * d + RK_CP * v + (d > RK_GAP ? RK_KS * (d - RK_GAP) : 0.0);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = (800 * G - RK_KG * y[0] + fp - rk_q(t)) / RK_M[0];
    dy[3] = (2600 * G - fp) / RK_M[1];
}

static void rk4(double t, double h, double *y)
{
    double k1[4], k2[4], k3[4], k4[4], yt[4];
    int i;
    rk_rhs(t, y, k1);
    for (i = 0; i < 4; i++)
        yt[i] = y[i] + 0.5 * h * k1[i];
    rk_rhs(t + 0.5 * h, yt, k2);
    for (i = 0; i < 4; i++)
        yt[i] = y[i] + 0.5 * h * k2[i];
    rk_rhs(t + 0.5 * h, yt, k3);
    for (i = 0; i < 4; i++)
        yt[i] = y[i] + h * k3[i];
    rk_rhs(t + h, yt, k4);
    for (i = 0; i < 4; i++)
        y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* Largest difference of the frame's motion relative to the wheel between
 * the model driven through its operations at step dt and RK4 at dt/64,
 * over 0.3 s from rest; *span: the largest relative motion. */
static double model_error(double dt, double *span, int *closed)
{
    double M[4] = {800, 0, 0, 2600}, K[4] = {RK_KG + RK_KP, -RK_KP, -RK_KP, RK_KP},
           C[4] = {RK_CP, -RK_CP, -RK_CP, RK_CP}, f[2] = {800 * G, 2600 * G};
    int dof[1] = {0}, n, steps = (int)lround(0.3 / dt), sub = 64, j;
    wr_vehicle_config v = {2, 1, M, C, K, f, dof};
    wr_bump_stop stop = {1, 0, RK_GAP, RK_KS};
    wr_vehicle_model m;
    double y[4] = {0, 0, 0, 0}, z0 = 0, q, zh, H, x[2], err = 0;
    *span = 0;
    *closed = 0;
    if (wr_vehicle_bumpstop_model(&v, 1, &stop, dt, &m, NULL))
        return HUGE_VAL;
    q = rk_q(0);
    m.ops->start(m.content, 0, &z0, &q);
    m.ops->commit(m.content);
    for (n = 1; n <= steps; n++) {
        for (j = 0; j < sub; j++)
            rk4((n - 1) * dt + j * dt / sub, dt / sub, y);
        q = rk_q(n * dt);
        m.ops->predict(m.content, &zh, &H);
        m.ops->correct(m.content, &q, &zh);
        m.ops->commit(m.content);
        m.ops->state(m.content, x, NULL);
        err = fmax(err, fabs((x[1] - x[0]) - (y[1] - y[0])));
        *span = fmax(*span, fabs(y[1] - y[0]));
        *closed += y[1] - y[0] > RK_GAP;
    }
    wr_vehicle_model_free(&m);
    return err;
}

static void against_rk4(void)
{
    double span, span2, e1, e2;
    int c1, c2;
    e1 = model_error(1e-4, &span, &c1);
    e2 = model_error(5e-5, &span2, &c2);
    /* the stop closes over part of each cycle; the only error of the
     * exact piecewise discretisation is the regime held over the step in
     * which the stop opens or closes (a force error over part of one step
     * per event): it must fall at least linearly with dt (measured: 5.5x
     * for half the step) */
    /* measured 1e-5 of the motion: the bound leaves a factor 10 */
    wrt_check(c1 > 100 && e1 < 1e-4 * span, "bump stop against RK4 at dt/64: relative motion "
              "%.3g mm, error %.2g mm at dt = 0.1 ms (stop closed %d steps)", span * 1e3, e1 * 1e3,
              c1);
    wrt_check(e2 < 0.7 * e1, "and the error falls with dt: %.2g mm at 0.05 ms (ratio %.2f)",
              e2 * 1e3, e2 / e1);
}

/* Statics with a stop closed under the static load; the run stays finite. */
static void statics_closed(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_error e;
    bogie b;
    double off[2] = {0.0, -2.5}, dt, q[2], x[4], *o;
    wr_bump_stop st[2] = {{2, 0, 0.004, 5e6}, {2, 1, 0.004, 5e6}};
    wr_vehicle_model m;
    wr_train *tr;
    int ok;
    wr_kernel_config_init(&kc);
    kc.memory = 0.01;
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, &e);
    wr_kernel_set_size(s, NULL, NULL, &dt, NULL);
    bogie_init(&b, 1.2e6, 1.5e4);
    ok = wr_vehicle_bumpstop_model(&b.v, 2, st, dt, &m, &e) == WR_OK;
    tr = ok ? wr_train_create_model(s, &m, &b.tc, &e) : NULL;
    ok = tr && wr_train_static_loads(tr, q) == WR_OK;
    o = malloc(sizeof(double) * 6 * 600);
    ok = ok && run(tr, 600, 1.0, o);
    wr_train_vehicle_state(tr, x, NULL);
    /* the frame's 2600 kg sink 1.06 cm on the primary springs alone: past
     * the 4 mm gap, so the stops carry part of it; the wheels sit at
     * different sleeper phases, so their loads differ a little (the rail's
     * static deflections differ by ~0.1 mm under the 1.2 MN/m springs) */
    wrt_check(ok && fabs(q[0] + q[1] - 4200 * G) < 1e-9 * 4200 * G && fabs(q[0] - q[1]) < 1e-2 * q[0] &&
                  x[2] - x[0] > 0.004 && x[2] - x[0] < 0.0106,
              "static start with closed stops: loads %.2f + %.2f N = the weight %.2f N, frame %.2f mm "
              "below the wheel (%s)", q[0], q[1], 4200 * G, (x[2] - x[0]) * 1e3, e.message);
    free(o);
    wr_train_destroy(tr);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

static void errors(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.6, 0);
    wr_kernel_config kc;
    wr_kernel_set *s;
    wr_error e;
    bogie b;
    double off[2] = {0.0, -2.5}, dt;
    wr_bump_stop st = {2, 0, 0.01, 1e6};
    wr_vehicle_model m;
    wr_kernel_config_init(&kc);
    kc.memory = 0.004;
    s = wr_kernel_set_create(t, &kc, 2, off, NULL, &e);
    wr_kernel_set_size(s, NULL, NULL, &dt, NULL);
    bogie_init(&b, 1.2e6, 1.5e4);
    wrt_check(wr_vehicle_bumpstop_model(&b.v, 0, &st, dt, &m, &e) == WR_EINVAL &&
                  wrt_has(&e, "stops = 0") && !m.content, "no stop refused: %s", e.message);
    st.dof_b = 2;
    wrt_check(wr_vehicle_bumpstop_model(&b.v, 1, &st, dt, &m, &e) == WR_EINVAL &&
                  wrt_has(&e, "stop[0].dof_b = 2"), "a stop on one dof refused: %s", e.message);
    st.dof_b = 0;
    st.gap = -1e-3;
    wrt_check(wr_vehicle_bumpstop_model(&b.v, 1, &st, dt, &m, &e) == WR_EINVAL &&
                  wrt_has(&e, "stop[0].gap"), "negative gap refused: %s", e.message);
    st.gap = 0.01;
    st.stiffness = 0;
    wrt_check(wr_vehicle_bumpstop_model(&b.v, 1, &st, dt, &m, &e) == WR_EINVAL &&
                  wrt_has(&e, "stop[0].stiffness"), "zero stiffness refused: %s", e.message);
    st.stiffness = 1e6;
    wrt_check(wr_vehicle_bumpstop_model(&b.v, 1, &st, 2 * dt, &m, &e) == WR_OK &&
                  !wr_train_create_model(s, &m, &b.tc, &e) && wrt_has(&e, "dt") && !m.content,
              "a model for another step refused and freed: %s", e.message);
    b.K[0] = -1e9;
    b.K[5] = -1e9;
    wrt_check(wr_vehicle_bumpstop_model(&b.v, 1, &st, dt, &m, &e) == WR_EINVAL &&
                  wrt_has(&e, "eigenvalue"), "a negative stiffness refused: %s", e.message);
    wrt_check(!wr_train_create_model(s, NULL, &b.tc, &e) && wrt_has(&e, "model"),
              "NULL model refused: %s", e.message);
    wr_vehicle_model_free(NULL);
    wr_kernel_set_destroy(s);
    wr_track_destroy(t);
}

void wrt_suite_bumpstop(void)
{
    linear_limits();
    against_rk4();
    statics_closed();
    errors();
}
