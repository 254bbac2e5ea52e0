/* test_source.c — the excitation sources of wr_source.h.
 *
 * References, each independent of the code under test:
 *   - sharp flat: the wheel-centre height written from the rotation of the
 *     flat's edge about the wheel centre (the edge at angle phi from the
 *     bottom is R cos(phi) ... the pivot, see flat_by_rotation), the
 *     sagitta R - sqrt(R^2 - L^2/4), the period from rolling without slip;
 *   - joint rolled over: the circle resting in a V of slope m sits
 *     R (sqrt(1 + m^2) - 1) above the bottom's drop, and a step is climbed
 *     along the circle about its edge;
 *   - measured: values at the points, linear between them, PCHIP slopes
 *     worked by hand for four points.
 * Tolerances: 1e-15 m (a few ulps of sub-millimetre values) where the
 * formula is the same arithmetic, 1e-12 m where it is rearranged (e.g. the
 * rotation form of the flat vs the pivot-distance form).
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static double at(const wr_source *s, double x)
{
    double v = NAN;
    wr_source_sample(s, x, 1, 1.0, 0, &v, NULL);
    return v;
}

/* Height drop of the centre of a wheel whose flat's centre direction is at
 * angle phi from straight down (phi in [0, theta0], theta0 = asin(L/2R)):
 * the lowest point is the flat's edge at angle theta0 - phi from the
 * bottom, so the centre is R cos(theta0 - phi) above the rail; the centre
 * is then R sin(theta0 - phi) behind the edge, which the wheel pivots on. */
static void flat_by_rotation(double R, double L, double phi, double *u, double *drop)
{
    double t0 = asin(0.5 * L / R);
    *drop = R - R * cos(t0 - phi);
    *u = -(0.5 * L - R * sin(t0 - phi)); /* travel from the flat's centre */
}

static void sharp_flat(void)
{
    const double R = 0.46, L = 0.05, pos = 0.3;
    wr_error e;
    wr_source *s = wr_source_flat_create(L, R, WR_FLAT_SHARP, 0, pos, &e);
    double P, worst = 0, d, u, drop;
    int i;
    wrt_check(s != NULL, "flat: created");
    if (!s)
        return;
    d = R - sqrt(R * R - 0.25 * L * L);
    wrt_check(fabs(wr_source_depth(s) - d) < 1e-15, "flat: depth %.9g m = sagitta %.9g m",
              wr_source_depth(s), d);
    /* next term of the sagitta's series: L^4 / (128 R^3), 5e-7 m here */
    wrt_check(fabs(d - L * L / (8 * R)) < 1e-3 * d && fabs(d - L * L / (16 * R)) > 0.4 * d,
              "flat: depth is about L^2/(8R) = %.6g m, not L^2/(16R) = %.6g m", L * L / (8 * R),
              L * L / (16 * R));
    wrt_check(fabs(at(s, pos) - d) < 1e-15, "flat: the path's drop at the flat's centre is the depth");
    P = 2 * WRT_PI * R - 2 * R * asin(L / (2 * R)) + L;
    wrt_check(fabs(wr_source_period(s) - P) < 1e-15 && P < 2 * WRT_PI * R &&
              fabs(2 * WRT_PI * R - P - L * L * L / (24 * R * R)) < 1e-7, /* + 3 L^5/(640 R^4) */
              "flat: period %.12g m = 2 pi R - L^3/(24 R^2) + O(L^5)", P);
    for (i = 0; i <= 200; i++) {
        double got;
        flat_by_rotation(R, L, asin(0.5 * L / R) * i / 200.0, &u, &drop);
        got = at(s, pos + u);
        if (fabs(got - drop) > worst)
            worst = fabs(got - drop);
        got = at(s, pos - u + 3 * P); /* symmetric, and every period */
        if (fabs(got - drop) > worst)
            worst = fabs(got - drop);
    }
    wrt_check(worst < 1e-12, "flat: path = pivot on the edges (rotation form), worst %.2g m", worst);
    wrt_check(at(s, pos + 0.5 * L + 1e-9) == 0 && at(s, pos - 0.5 * L - 1e-9) == 0 &&
              at(s, pos + 0.5 * P) == 0 && fabs(at(s, pos - 2 * P) - d) < 1e-15,
              "flat: zero off the flat, recurs at position - 2 P");
    {
        double u3[3] = {0, 0.01, 0.03}, p3[3];
        wr_source_flat_profile(s, 3, u3, p3, NULL);
        wrt_check(fabs(p3[0] - d) < 1e-15 &&
                  fabs(p3[1] - (sqrt(R * R - 1e-4) - sqrt(R * R - 0.25 * L * L))) < 1e-15 &&
                  p3[2] == 0 && p3[1] > at(s, pos + 0.01),
                  "flat: raw profile depth (bowl) lies below the path (cusp) off the centre");
    }
    wr_source_destroy(s);
}

static void rounded_flat(void)
{
    const double R = 0.46, L = 0.05, Lr = 0.1;
    wr_source *s = wr_source_flat_create(L, R, WR_FLAT_ROUNDED, Lr, 0.0, NULL);
    double d = R - sqrt(R * R - 0.25 * L * L);
    wrt_check(s && fabs(at(s, 0) - d) < 1e-15 && fabs(at(s, 0.25 * Lr) - 0.5 * d) < 1e-15 &&
              at(s, -0.5 * Lr) == 0 && wr_source_period(s) == 2 * WRT_PI * R &&
              fabs(at(s, 2 * WRT_PI * R * 5 + 0.25 * Lr) - 0.5 * d) < 1e-15,
              "rounded flat: d/2 (1 + cos 2 pi u/L_r), depth of the fresh flat, period 2 pi R");
    wr_source_destroy(s);
}

static void joints_and_steps(void)
{
    const double th = 0.02, l = 0.6, R = 0.46, pos = 5.0, m = tan(0.5 * th), D = m * 0.5 * l;
    wr_source *raw = wr_source_joint_create(th, l, pos, 0, NULL);
    wr_source *rol = wr_source_joint_create(th, l, pos, R, NULL);
    wr_source *up, *down;
    double zmin = D - R * (sqrt(1 + m * m) - 1), worst = 0;
    int i;
    wrt_check(raw && rol, "joint: created");
    if (!raw || !rol)
        return;
    wrt_check(fabs(at(raw, pos) - D) < 1e-15 && fabs(at(raw, pos + 0.15) - 0.5 * D) < 1e-15 &&
              at(raw, pos - 0.31) == 0 && fabs(wr_source_depth(raw) - D) < 1e-18,
              "joint raw: V of depth tan(theta/2) l/2 = %.6g m", D);
    wrt_check(fabs(at(rol, pos) - zmin) < 1e-15, "joint rolled: the wheel bridges the V's bottom "
              "(%.6g m instead of %.6g m)", at(rol, pos), D);
    /* off the bottom and the corners the wheel touches one ramp: the path
     * is the ramp shifted down by R (sqrt(1 + m^2) - 1), the offset of a
     * circle tangent to a line of slope m */
    for (i = 1; i < 10; i++) {
        double u = -0.3 + 0.6 * i / 10.0, want;
        if (fabs(u) < 2 * R * m || fabs(fabs(u) - 0.3) < 2 * R * m)
            continue;
        want = D * (1 - fabs(u) / 0.15 * 0.5) - R * (sqrt(1 + m * m) - 1);
        if (fabs(at(rol, pos + u) - want) > worst)
            worst = fabs(at(rol, pos + u) - want);
    }
    wrt_check(worst < 1e-15, "joint rolled: on a ramp = the ramp's tangent circle, worst %.2g m", worst);
    up = wr_source_step_create(0.001, 2.0, R, NULL);
    down = wr_source_step_create(-0.001, 2.0, R, NULL);
    wrt_check(up && down, "step: created");
    if (up && down) {
        double a = 0.01, s0, e0;
        wrt_check(fabs(at(up, 2.0 - a) - (R - sqrt(R * R - a * a) - 0.001)) < 1e-15 &&
                  at(up, 1.9) == 0 && at(up, 2.0) == -0.001 && at(up, 50.0) == -0.001,
                  "step up: climbs on the circle about the edge, then -h");
        wrt_check(fabs(at(down, 2.0 + a) - (R - sqrt(R * R - a * a))) < 1e-15 &&
                  at(down, 2.1) == 0.001 && at(down, 1.999) == 0,
                  "step down: pivots on the edge, then +|h|");
        wr_source_extent(up, &s0, &e0);
        wrt_check(fabs(s0 - (2.0 - sqrt(R * R - (R - 0.001) * (R - 0.001)))) < 1e-12 &&
                  e0 == HUGE_VAL, "step up: extent starts where the wheel first touches the edge");
    }
    wr_source_destroy(up);
    wr_source_destroy(down);
    wr_source_destroy(raw);
    wr_source_destroy(rol);
}

static void dip_and_sum(void)
{
    wr_source *dip = wr_source_dip_create(2e-4, 0.04, 1.0, 0, NULL);
    wr_source *j = wr_source_joint_create(0.01, 0.4, 1.1, 0, NULL);
    double a[200], b[200], c[200];
    int i, ok = 1;
    wrt_check(dip && fabs(at(dip, 1.0) - 2e-4) < 1e-18 && fabs(at(dip, 1.01) - 1e-4) < 1e-17 &&
              at(dip, 1.02) == 0, "dip: d/2 (1 + cos 2 pi u/l)");
    wr_source_sample(dip, 0.9, 200, 0.001, 0, a, NULL);
    wr_source_sample(j, 0.9, 200, 0.001, 0, b, NULL);
    wr_source_sample(dip, 0.9, 200, 0.001, 0, c, NULL);
    wr_source_sample(j, 0.9, 200, 0.001, 1, c, NULL);
    for (i = 0; i < 200; i++)
        ok &= c[i] == a[i] + b[i] && fabs(a[i] - at(dip, 0.9 + i * 0.001)) < 1e-15;
    wrt_check(ok, "sources add (add = 1) and sampling matches one point at a time");
    wr_source_destroy(dip);
    wr_source_destroy(j);
}

/* Rolled over: the cosine dip (numeric minimum) against its own raw form
 * where the wheel follows it (a long shallow dip: they differ by less than
 * R z'^2 / 2), and bridging a short deep one; a measured V (rolled as a
 * polyline, with the outward search) against the rolled joint. */
static void rolled(void)
{
    const double R = 0.46;
    wr_source *soft = wr_source_dip_create(1e-4, 0.5, 2.0, R, NULL);
    wr_source *soft_raw = wr_source_dip_create(1e-4, 0.5, 2.0, 0, NULL);
    wr_source *deep = wr_source_dip_create(2e-3, 0.04, 2.0, R, NULL);
    wr_source *joint = wr_source_joint_create(0.02, 0.6, 5.0, R, NULL);
    double xs[3] = {-0.3, 0.0, 0.3}, zs[3] = {0, tan(0.01) * 0.3, 0}, worst = 0, bound;
    wr_source *mv = wr_source_measured_create(3, xs, zs, WR_INTERP_LINEAR, WR_ON_RAIL, 5.0, R, NULL);
    int i;
    wrt_check(soft && soft_raw && deep && joint && mv, "rolled sources: created");
    if (!(soft && soft_raw && deep && joint && mv))
        goto done;
    bound = 0.5 * R * pow(WRT_PI * 1e-4 / 0.5, 2); /* R z'^2 / 2 with z' <= pi d / l */
    for (i = -30; i <= 30; i++)
        worst = fmax(worst, fabs(at(soft, 2.0 + 0.01 * i) - at(soft_raw, 2.0 + 0.01 * i)));
    wrt_check(worst > 0 && worst <= bound, "rolled dip: a shallow dip is followed (%.2g <= %.2g m)",
              worst, bound);
    wrt_check(at(deep, 2.0) < 0.5 * 2e-3 && at(deep, 2.0) > 0 && at(deep, 2.03) == 0,
              "rolled dip: the wheel bridges a short deep dip (%.3g of 2e-3 m)", at(deep, 2.0));
    worst = 0;
    for (i = -40; i <= 40; i++)
        worst = fmax(worst, fabs(at(mv, 5.0 + 0.01 * i) - at(joint, 5.0 + 0.01 * i)));
    wrt_check(worst < 1e-17, "rolled measured V = rolled joint (worst %.2g m)", worst);
done:
    wr_source_destroy(soft);
    wr_source_destroy(soft_raw);
    wr_source_destroy(deep);
    wr_source_destroy(joint);
    wr_source_destroy(mv);
}

static void measured(void)
{
    /* four points; PCHIP slopes by hand: secants 1, 2, -1 over widths
     * 1, 1, 2; at x = 1: w1 = 3, w2 = 3, slope 6 / (3/1 + 3/2) = 4/3; at
     * x = 2: secants of opposite sign, 0; end x = 0: ((2+1) 1 - 1 2)/2 =
     * 1/2; end x = 4: ((4 + 1)(-1) - 2 (2)) / 3 = -3, opposite-sign
     * secants and |-3| <= 3 |-1|: kept; heights in mm (S = 1e-3 m), the
     * interpolant being linear in them */
    const double S = 1e-3, x[4] = {0, 1, 2, 4}, z[4] = {0, 1 * S, 3 * S, 1 * S};
    wr_source *lin = wr_source_measured_create(4, x, z, WR_INTERP_LINEAR, WR_ON_RAIL, 10.0, 0, NULL);
    wr_source *pc = wr_source_measured_create(4, x, z, WR_INTERP_PCHIP, WR_ON_RAIL, 10.0, 0, NULL);
    wr_source *wh;
    double t = 0.5, h = 1.0, want, C = 2 * WRT_PI * 0.46;
    wrt_check(lin && pc, "measured: created");
    if (!lin || !pc)
        return;
    wrt_check(at(lin, 10.5) == 0.5 * S && fabs(at(lin, 13.0) - 2.0 * S) < 1e-18 &&
              at(lin, 9.99) == 0 && at(lin, 14.01) == 0 && at(pc, 12.0) == 3.0 * S,
              "measured linear: points, between, outside");
    /* Hermite on [1, 2] at t = 1/2: z = (z0 + z1)/2 + h (d0 - d1)/8 */
    want = S * (0.5 * (1 + 3) + h * (4.0 / 3.0 - 0.0) / 8.0);
    wrt_check(fabs(at(pc, 11.0 + t) - want) < 1e-18, "measured PCHIP: %.15g = hand %.15g",
              at(pc, 11.5), want);
    want = S * (0.5 * (3 + 1) + 2.0 * (0.0 - (-3.0)) / 8.0);
    wrt_check(fabs(at(pc, 13.0) - want) < 1e-18, "measured PCHIP: end slope by hand");
    {
        const double xw[3] = {0.0, 1.0, 2.0}, zw[3] = {1e-4, 0, 0};
        wh = wr_source_measured_create(3, xw, zw, WR_INTERP_LINEAR, WR_ON_WHEEL, 0.5, 0.46, NULL);
        wrt_check(wh && at(wh, 0.5) == 1e-4 && fabs(at(wh, 0.5 + 3 * C) - 1e-4) < 1e-18 &&
                  fabs(at(wh, 0.5 - 0.5 * (C - 2.0)) - 0.5e-4) < 1e-15 &&
                  wr_source_period(wh) == C, "measured wheel: wraps around 2 pi R");
    }
    wr_source_destroy(wh);
    wr_source_destroy(lin);
    wr_source_destroy(pc);
}

static void errors(void)
{
    wr_error e;
    double out[1], xs[3] = {0, 2, 1}, zs[3] = {0, 0, 0}, xn[2] = {0, NAN};
    wr_source *s;
#define REFUSED(call, needle)                                                                  \
    do {                                                                                       \
        memset(&e, 0, sizeof e);                                                               \
        s = (call);                                                                            \
        wrt_check(s == NULL && e.status == WR_EINVAL && strstr(e.message, needle) != NULL,     \
                  "refused %s: %s", #call, e.message);                                         \
        wr_source_destroy(s);                                                                  \
    } while (0)
    REFUSED(wr_source_flat_create(-0.05, 0.46, WR_FLAT_SHARP, 0, 0, &e), "flat: length = -0.05");
    REFUSED(wr_source_flat_create(0.0, 0.46, WR_FLAT_SHARP, 0, 0, &e), "flat: length = 0");
    REFUSED(wr_source_flat_create(NAN, 0.46, WR_FLAT_SHARP, 0, 0, &e), "flat: length = nan");
    REFUSED(wr_source_flat_create(0.95, 0.46, WR_FLAT_SHARP, 0, 0, &e), "diameter");
    REFUSED(wr_source_flat_create(0.05, 0.0, WR_FLAT_SHARP, 0, 0, &e), "flat: radius = 0 m: too small");
    REFUSED(wr_source_flat_create(0.05, 0.46, 7, 0, 0, &e), "shape = 7");
    REFUSED(wr_source_flat_create(0.05, 0.46, WR_FLAT_ROUNDED, 0, 0, &e), "rounded_length = 0");
    REFUSED(wr_source_flat_create(0.05, 0.46, WR_FLAT_ROUNDED, 3.0, 0, &e), "circumference");
    REFUSED(wr_source_flat_create(0.05, 0.46, WR_FLAT_SHARP, 0, INFINITY, &e), "position = inf");
    REFUSED(wr_source_joint_create(-0.01, 0.5, 0, 0, &e), "joint: angle = -0.01");
    REFUSED(wr_source_joint_create(2.0, 0.5, 0, 0, &e), "joint: angle = 2 rad: too large");
    REFUSED(wr_source_joint_create(0.01, 0, 0, 0, &e), "joint: length = 0");
    REFUSED(wr_source_joint_create(0.01, 0.5, 0, -1, &e), "radius = -1");
    REFUSED(wr_source_step_create(0, 0, 0.46, &e), "step: height = 0");
    REFUSED(wr_source_step_create(0.5, 0, 0.46, &e), "step: height = 0.5 m: too large");
    REFUSED(wr_source_dip_create(-1e-4, 0.04, 0, 0, &e), "dip: depth = -0.0001");
    REFUSED(wr_source_dip_create(1e-4, NAN, 0, 0, &e), "dip: length = nan");
    REFUSED(wr_source_measured_create(1, xs, zs, 0, 0, 0, 0, &e), "at least 2 points");
    REFUSED(wr_source_measured_create(3, xs, zs, 0, 0, 0, 0, &e), "x[2] = 1 m is not above x[1]");
    REFUSED(wr_source_measured_create(2, xn, zs, 0, 0, 0, 0, &e), "point 1");
    REFUSED(wr_source_measured_create(2, xs, zs, 5, 0, 0, 0, &e), "method = 5");
    REFUSED(wr_source_measured_create(2, xs, zs, 0, 3, 0, 0, &e), "side = 3");
    REFUSED(wr_source_measured_create(2, xs, zs, 0, WR_ON_WHEEL, 0, 0.2, &e), "[0, 2 pi radius");
    REFUSED(wr_source_measured_create(2, xs, zs, WR_INTERP_PCHIP, WR_ON_RAIL, 0, 0.46, &e),
            "needs WR_INTERP_LINEAR");
    REFUSED(wr_source_dip_create(1e-4, 0.04, 0, -0.46, &e), "dip: radius = -0.46");
    {
        double zbig[2] = {-DBL_MAX, DBL_MAX};
        double xt[2] = {0, 5e-324}, zt[2] = {0, 0.01};
        REFUSED(wr_source_measured_create(2, xs, zbig, 0, 0, 0, 0, &e), "z[0] = -1.79769e+308 m: too large");
        REFUSED(wr_source_measured_create(2, xt, zt, 0, 0, 0, 0, &e), "interpolant overflows");
    }
    REFUSED(wr_source_flat_create(0.05, 1e200, WR_FLAT_SHARP, 0, 0, &e), "too large");
    REFUSED(wr_source_joint_create(0.01, 0.5, 0, 1e200, &e), "too large");
#undef REFUSED
    s = wr_source_dip_create(1e-4, 0.04, 0, 0, NULL);
    memset(&e, 0, sizeof e);
    wrt_check(wrt_refused(wr_source_sample(s, 0, 1, -1e-3, 0, out, &e), WR_EINVAL, &e, "step = -0.001") &&
              wrt_refused(wr_source_sample(s, NAN, 1, 1e-3, 0, out, &e), WR_EINVAL, &e, "x0 = nan") &&
              wrt_refused(wr_source_sample(s, 0, 0, 1e-3, 0, out, &e), WR_EINVAL, &e, "n = 0") &&
              wrt_refused(wr_source_sample(s, 0, 1, 1e-3, 0, NULL, &e), WR_EINVAL, &e, "out") &&
              wrt_refused(wr_source_sample(s, DBL_MAX, 3, DBL_MAX, 0, out, &e), WR_EINVAL, &e,
                          "overflow") &&
              wrt_refused(wr_source_flat_profile(s, 1, out, out, &e), WR_EINVAL, &e, "not a flat"),
              "sample and flat_profile refuse bad arguments");
    wr_source_destroy(s);
}

void wrt_suite_source(void)
{
    sharp_flat();
    rounded_flat();
    joints_and_steps();
    dip_and_sum();
    rolled();
    measured();
    errors();
}
