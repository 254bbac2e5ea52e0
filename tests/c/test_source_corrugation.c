/* test_source_corrugation.c — the rail corrugation patch (kind
 * "corrugation" of wr_source.h).
 *
 * References, independent of the code under test: the sine itself; for
 * the rolled path, the wheel resting on two crests over a short wavelength
 * (-a + R - sqrt(R^2 - lambda^2/4) at the trough), following the profile
 * exactly where its curvature a k^2 stays below 1/R, and a brute-force
 * minimum of z(t) + R - sqrt(R^2 - (u - t)^2) over 200 001 rail points.
 * Tolerances: 1e-15 m where the arithmetic is the same, 1e-12 m against
 * formulas, 2e-11 m against the brute force (its grid spacing 1e-7 m at
 * slopes of about 0.03 gives errors of a few 1e-12 m). */
#include <float.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

static double at(const wr_source *s, double x)
{
    double v = NAN;
    wr_source_sample(s, x, 1, 1.0, 0, &v, NULL);
    return v;
}

static wr_source *corrugation(double a, double lambda, double count, double pos, double R,
                              wr_error *e)
{
    double p[5];
    p[0] = a, p[1] = lambda, p[2] = count, p[3] = pos, p[4] = R;
    return wr_source_create(wr_source_kind_lookup("corrugation"), p, e);
}

static double brute(double a, double lambda, double patch, double R, double u)
{
    double best = HUGE_VAL;
    int k;
    for (k = -100000; k <= 100000; k++) {
        double t = u + 0.02 * k / 100000.0, z, d;
        z = t >= 0 && t <= patch ? a * sin(2 * WRT_PI * t / lambda) : 0.0;
        d = z + (R - sqrt(R * R - (u - t) * (u - t)));
        if (d < best)
            best = d;
    }
    for (k = 0; k < 2; k++) { /* the corners where the patch meets the level rail */
        double t = k ? patch : 0.0, d = R - sqrt(R * R - (u - t) * (u - t));
        if (fabs(u - t) <= 0.02 && d < best)
            best = d;
    }
    return best;
}

static void raw_patch(void)
{
    const double a = 3e-5, lambda = 0.05, pos = 2.0;
    wr_source *s = corrugation(a, lambda, 10, pos, 0, NULL);
    double lo, hi, worst = 0;
    int k;
    wrt_check(s != NULL, "corrugation: created");
    if (!s)
        return;
    for (k = 0; k <= 1000; k++) {
        double u = 0.5 * k / 1000.0;
        double e = fabs(at(s, pos + u) - a * sin(2 * WRT_PI * u / lambda));
        if (e > worst)
            worst = e;
    }
    wr_source_extent(s, &lo, &hi);
    wrt_check(worst < 1e-15 && at(s, pos - 1e-9) == 0 && at(s, pos + 0.5 + 1e-9) == 0 &&
              wr_source_depth(s) == a && wr_source_period(s) == 0 && lo == pos &&
              fabs(hi - (pos + 0.5)) < 1e-15,
              "corrugation raw: a sin(2 pi u / lambda) on 10 wavelengths, 0 outside (worst %.2g m)",
              worst);
    wr_source_destroy(s);
}

static void rolled_patch(void)
{
    const double R = 0.46, a = 1e-4;
    /* long wavelength: curvature a k^2 = 0.016 / m < 1/R, the wheel follows */
    wr_source *slow = corrugation(a, 0.5, 4, 1.0, R, NULL);
    /* short wavelength: a k^2 = 9.9 / m > 1/R, it rests on the crests */
    wr_source *fast = corrugation(a, 0.02, 20, 1.0, R, NULL);
    /* between the two: the contact moves onto the flanks */
    wr_source *mid = corrugation(5e-5, 0.03, 10, 1.0, R, NULL);
    double follow = 0, worst = 0, trough, crest, lo, hi;
    int k;
    wrt_check(slow && fast && mid, "corrugation rolled: created");
    if (!slow || !fast || !mid)
        return;
    for (k = 0; k <= 400; k++) {
        double t = 0.05 + 1.9 * k / 400.0, kw = 2 * WRT_PI / 0.5;
        double yp = -a * kw * cos(kw * t), q = sqrt(1 + yp * yp);
        double e = fabs(at(slow, 1.0 + t - R * yp / q) - (a * sin(kw * t) + R * (1 - 1 / q)));
        if (e > follow)
            follow = e;
    }
    wrt_check(follow < 1e-12, "corrugation rolled, long wavelength: the offset curve of the "
              "profile (worst %.2g m)", follow);
    crest = at(fast, 1.0 + 0.015 + 0.02 * 5); /* sin = -1 */
    trough = at(fast, 1.0 + 0.005 + 0.02 * 5);
    wrt_check(fabs(crest + a) < 1e-15 && trough < 0 &&
                  fabs(trough - brute(a, 0.02, 0.4, R, 0.105)) < 2e-11,
              "corrugation rolled, short wavelength: crests %.6g m = -a, trough %.6g m = brute "
              "force (raw +a: the contact filter keeps %.3g of the peak-to-peak)", crest, trough,
              (trough - crest) / (2 * a));
    for (k = 0; k <= 60; k++) {
        double u = -0.01 + 0.32 * k / 60.0;
        double e = fabs(at(mid, 1.0 + u) - brute(5e-5, 0.03, 0.3, R, u));
        if (e > worst)
            worst = e;
    }
    wrt_check(worst < 2e-11, "corrugation rolled: = brute-force envelope, worst %.2g m", worst);
    wr_source_extent(fast, &lo, &hi);
    wrt_check(lo < 1.0 && at(fast, lo - 1e-9) == 0 && at(fast, hi + 1e-9) == 0 &&
              fabs(lo - (1.0 - sqrt(a * (2 * R - a)))) < 1e-15,
              "corrugation rolled: 0 outside its extent [%.6g, %.6g] m (the first crest is "
              "touched sqrt(a (2R - a)) before)", lo, hi);
    wr_source_destroy(slow);
    wr_source_destroy(fast);
    wr_source_destroy(mid);
}

#define MADE(call) wrt_source_made(call)
#define GONE(call, needle) wrt_source_refused((call), &e, (needle))

static void limits(void)
{
    wr_error e;
    int k = wr_source_kind_lookup("corrugation");
    wrt_check(k >= 0 && wr_source_kind_borne(k) == WR_ON_RAIL &&
                  wr_source_kind_rolled(k) == WR_SOURCE_RAW_DEFAULT,
              "corrugation: in the table, on the rail, raw by default");
    wrt_check(MADE(corrugation(1e-3, 0.05, 3, 0, 0, NULL)) &&
                  GONE(corrugation(1.001e-3, 0.05, 3, 0, 0, &e), "amplitude = 0.001001 m") &&
                  GONE(corrugation(1.001e-3, 0.05, 3, 0, 0, &e), "too large") &&
                  MADE(corrugation(1e-5, 0.01, 3, 0, 0, NULL)) &&
                  GONE(corrugation(1e-5, 0.0099, 3, 0, 0, &e), "0.0099 m: too small") &&
                  MADE(corrugation(1e-5, 3.0, 3, 0, 0, NULL)) &&
                  GONE(corrugation(1e-5, 3.01, 3, 0, 0, &e), "wavelength = 3.01 m: too large") &&
                  MADE(corrugation(1e-5, 0.05, 1, 0, 0, NULL)) &&
                  GONE(corrugation(1e-5, 0.05, 0, 0, 0, &e), "count = 0: too small") &&
                  GONE(corrugation(1e-5, 0.05, 2.5, 0, 0, &e), "2.5: must be a whole") &&
                  GONE(corrugation(0, 0.05, 2, 0, 0, &e), "0 m: must be positive") &&
                  GONE(corrugation(1e-5, 0.05, 2, 1e8 - 0.05, 0, &e), "beyond the travel limit"),
              "corrugation: limits just inside accepted, just outside refused naming them");
}

void wrt_suite_source_corrugation(void)
{
    raw_patch();
    rolled_patch();
    limits();
}
