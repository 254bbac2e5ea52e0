/* test_source_polygon.c — the polygonal (out-of-round) wheel (kind
 * "wheel_polygon" of wr_source.h).
 *
 * References, independent of the code under test: the wheel's outline
 * r(theta) = R - a cos(n theta) turned by phi rests on a straight rail at
 * the height of its support function max over theta of r(theta)
 * cos(theta - phi), found here by a dense search (the travel taken as
 * R phi, the first-order mapping the source states); the input is R minus
 * that height.  The source is first order in a: its error must stay
 * within the neglected term a n^2 / (2R) of a (plus the mapping's phase,
 * a/n of travel at a slope a n / R). */
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static double at(const wr_source *s, double x)
{
    double v = NAN;
    wr_source_sample(s, x, 1, 1.0, 0, &v, NULL);
    return v;
}

static wr_source *polygon(double n, double a, double pos, double R, wr_error *e)
{
    double p[4];
    p[0] = n, p[1] = a, p[2] = pos, p[3] = R;
    return wr_source_create(wr_source_kind_lookup("wheel_polygon"), p, e);
}

static double support_drop(double n, double a, double R, double phi)
{
    double best = -HUGE_VAL;
    int k;
    for (k = -20000; k <= 20000; k++) { /* contact within 0.05 rad of the bottom */
        double th = phi + 0.05 * k / 20000.0, h = (R - a * cos(n * th)) * cos(th - phi);
        if (h > best)
            best = h;
    }
    return R - best;
}

static void shape(void)
{
    const double R = 0.46, a = 1e-4, n = 8, pos = 0.7;
    wr_source *s = polygon(n, a, pos, R, NULL);
    double worst = 0, P = 2 * WRT_PI * R;
    int k, changes = 0;
    wrt_check(s != NULL, "polygon: created");
    if (!s)
        return;
    wrt_check(wr_source_period(s) == P && wr_source_depth(s) == a && at(s, pos) == a &&
                  fabs(at(s, pos + 3 * P + 0.01) - at(s, pos + 0.01)) < 1e-15,
              "polygon: period 2 pi R, depth a, a low spot at the position, recurring");
    for (k = 0; k < 1000; k++) { /* n whole waves per revolution: 2n sign changes */
        double z0 = at(s, pos + P * k / 1000.0 + 1e-4);
        double z1 = at(s, pos + P * (k + 1) / 1000.0 + 1e-4);
        changes += (z0 > 0) != (z1 > 0);
    }
    for (k = 0; k <= 100; k++) {
        double phi = 2 * WRT_PI / n * k / 100.0;
        double e = fabs(at(s, pos + R * phi) - support_drop(n, a, R, phi));
        if (e > worst)
            worst = e;
    }
    wrt_check(changes == 2 * (int)n, "polygon: order %g gives %d sign changes per turn", n,
              changes);
    wrt_check(worst < 1.2 * a * n * n / (2 * R) * a,
              "polygon: first order = support function of the outline within a n^2/(2R) a = "
              "%.2g m (worst %.2g m)", a * n * n / (2 * R) * a, worst);
    wr_source_destroy(s);
}

#define MADE(call) wrt_source_made(call)
#define GONE(call, needle) wrt_source_refused((call), &e, (needle))

static void limits(void)
{
    wr_error e;
    int k = wr_source_kind_lookup("wheel_polygon");
    wrt_check(k >= 0 && wr_source_kind_borne(k) == WR_ON_WHEEL &&
                  wr_source_kind_rolled(k) == WR_SOURCE_RADIUS_NEEDED,
              "polygon: in the table, on the wheel, needs the radius");
    wrt_check(MADE(polygon(40, 1e-6, 0, 0.46, NULL)) &&
                  GONE(polygon(41, 1e-6, 0, 0.46, &e), "order = 41: too large") &&
                  GONE(polygon(0, 1e-6, 0, 0.46, &e), "order = 0: too small") &&
                  GONE(polygon(2.5, 1e-6, 0, 0.46, &e), "order = 2.5: must be a whole") &&
                  MADE(polygon(1, 2e-3, 0, 0.46, NULL)) &&
                  GONE(polygon(1, 2.1e-3, 0, 0.46, &e), "amplitude = 0.0021 m: too large") &&
                  MADE(polygon(10, 4.6e-4, 0, 0.46, NULL)) &&
                  GONE(polygon(10, 4.7e-4, 0, 0.46, &e), "exceeds 0.1 radius") &&
                  GONE(polygon(3, 1e-4, 0, 0, &e), "radius = 0 m: too small"),
              "polygon: limits just inside accepted, just outside refused naming them");
}

void wrt_suite_source_polygon(void)
{
    shape();
    limits();
}
