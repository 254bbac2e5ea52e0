/* test_source_table.c — the table of source kinds (wr_source.h): every
 * kind is described completely, every parameter refuses values just
 * outside its limits naming itself, and the physical limits of the
 * existing kinds hold just inside and just outside (a flat of 1 mm, a
 * worn flat no steeper than the fresh one, a joint at most 50 mm deep,
 * measured heights within 50 mm, positions within 1e8 m). */
#include <float.h>
#include <stdio.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* A value inside [lo, hi] away from the ends (a whole one where needed). */
static double inside(int kind, int i)
{
    double lo, hi, v;
    int lo_open, hi_open, role = wr_source_param_role(kind, i);
    wr_source_param_range(kind, i, &lo, &hi, &lo_open, &hi_open);
    if (!isnan(wr_source_param_default(kind, i)))
        return wr_source_param_default(kind, i);
    v = lo > 0 ? sqrt(lo * hi) : 0.1 * hi;
    return role == WR_SOURCE_PARAM_INTEGER ? floor(v) : v;
}

static void every_kind(void)
{
    int k, i, n = wr_source_kind_count(), bad = 0, refused = 0, tried = 0;
    wr_error e;
    for (k = 0; k < n; k++) {
        double p[WR_SOURCE_MAX_PARAMS];
        const char *name = wr_source_kind_name(k);
        int np = wr_source_param_count(k);
        if (!name || wr_source_kind_lookup(name) != k || !wr_source_kind_summary(k) ||
            wr_source_kind_borne(k) < 0 || np < 0 || np > WR_SOURCE_MAX_PARAMS) {
            bad++;
            continue;
        }
        for (i = 0; i < np; i++) {
            double lo, hi;
            int lo_open, hi_open;
            if (!wr_source_param_name(k, i) || !wr_source_param_unit(k, i) ||
                !wr_source_param_reason(k, i) ||
                wr_source_param_index(k, wr_source_param_name(k, i)) != i ||
                wr_source_param_range(k, i, &lo, &hi, &lo_open, &hi_open) != WR_OK || !(lo < hi))
                bad++;
            p[i] = inside(k, i);
        }
        if (wr_source_kind_needs_points(k))
            continue;
        {
            double back[WR_SOURCE_MAX_PARAMS];
            wr_source *s = wr_source_create(k, p, &e);
            wrt_check(s != NULL && wr_source_kind_of(s) == k &&
                          wr_source_params(s, back) == WR_OK &&
                          memcmp(back, p, (size_t)np * sizeof *p) == 0,
                      "%s: made from values inside its limits, which it gives back (%s)", name,
                      s ? "ok" : e.message);
            wr_source_destroy(s);
        }
        for (i = 0; i < np; i++) { /* just outside each end */
            double lo, hi, keep = p[i], out[2];
            int lo_open, hi_open, j;
            char needle[96];
            wr_source_param_range(k, i, &lo, &hi, &lo_open, &hi_open);
            out[0] = lo_open ? lo : lo - 1e-6 * fmax(1.0, fabs(lo));
            out[1] = hi_open ? hi : hi + 1e-6 * fmax(1.0, fabs(hi));
            for (j = 0; j < 2; j++) {
                wr_source *s;
                if (wr_source_param_role(k, i) == WR_SOURCE_PARAM_RADIUS && j == 0 &&
                    wr_source_kind_rolled(k) >= 0)
                    out[0] = 0.5 * lo; /* 0 is the raw profile: refuse between 0 and lo */
                p[i] = out[j];
                memset(&e, 0, sizeof e);
                s = wr_source_create(k, p, &e);
                snprintf(needle, sizeof needle, "%s: %s = ", name, wr_source_param_name(k, i));
                tried++;
                refused += s == NULL && wrt_has(&e, needle);
                if (!(s == NULL && wrt_has(&e, needle)))
                    wrt_check(0, "%s: %s = %g accepted or not named (%s)", name,
                              wr_source_param_name(k, i), out[j], e.message);
                wr_source_destroy(s);
            }
            p[i] = keep;
        }
    }
    wrt_check(bad == 0 && n >= 7, "table: %d kinds, names, summaries, parameters, units, "
              "reasons and limits complete (%d incomplete)", n, bad);
    wrt_check(refused == tried && tried > 0, "table: %d of %d values just outside a limit "
              "refused naming the kind and the parameter", refused, tried);
    wrt_check(wr_source_kind_name(n) == NULL && wr_source_param_count(-1) == -1 &&
                  wr_source_create(n, NULL, &e) == NULL && wrt_has(&e, "unknown") &&
                  wr_source_create(WR_SOURCE_MEASURED, NULL, &e) == NULL &&
                  wrt_has(&e, "wr_source_measured_create"),
              "table: unknown kinds and measured through wr_source_create refused");
}


/* shorthands of the checks below: made, or refused with `needle` */
#define MADE(call) wrt_source_made(call)
#define GONE(call, needle) wrt_source_refused((call), &e, (needle))

static void plausible(void)
{
    wr_error e;
    double x[2] = {0, 0.1}, z_ok[2] = {0, 0.05}, z_no[2] = {0, 0.0501}, z_m[2] = {0, 1.0};
    const double R = 0.46, L = 0.05, a = 0.5 * L, SH = WR_FLAT_SHARP, RO = WR_FLAT_ROUNDED;
    /* the worn flat's shortest length: pi d sqrt(R^2 - a^2) / a; the
     * longest joint 50 mm deep at 0.1 rad: 2 (0.05) / tan(0.05) */
    double d = R - sqrt(R * R - a * a), lr_min = WRT_PI * d * sqrt(R * R - a * a) / a;
    double l_deep = 2 * 0.05 / tan(0.05);
    wrt_check(MADE(wr_source_flat_create(1e-3, R, SH, 0, 0, NULL)) &&
                  GONE(wr_source_flat_create(0.999e-3, R, SH, 0, 0, &e), "length = 0.000999 m"),
              "flat: 1 mm accepted, 0.999 mm refused");
    wrt_check(MADE(wr_source_flat_create(L, R, RO, lr_min * (1 + 1e-9), 0, NULL)) &&
                  GONE(wr_source_flat_create(L, R, RO, lr_min * (1 - 1e-9), 0, &e),
                       "steeper than the fresh flat") &&
                  GONE(wr_source_flat_create(L, R, RO, 1e-9, 0, &e),
                       "rounded_length = 1e-09 m: too small"),
              "rounded flat: no steeper than the fresh flat (%.6g m = %.3f L), a 1 nm one "
              "refused", lr_min, lr_min / L);
    wrt_check(MADE(wr_source_joint_create(0.005, 20, 0, 0, NULL)) &&
                  GONE(wr_source_joint_create(0.005, 20.001, 0, 0, &e), "length = 20.001 m") &&
                  GONE(wr_source_joint_create(0.02, 1e9, 0, 0, &e), "too large") &&
                  MADE(wr_source_joint_create(0.1, l_deep * (1 - 1e-9), 0, 0, NULL)) &&
                  GONE(wr_source_joint_create(0.1, l_deep * (1 + 1e-9), 0, 0, &e), "too deep"),
              "joint: 20 m and 50 mm deep accepted, longer or deeper refused (1e9 m too)");
    wrt_check(MADE(wr_source_measured_create(2, x, z_ok, 0, 0, 0, 0, NULL)) &&
                  GONE(wr_source_measured_create(2, x, z_no, 0, 0, 0, 0, &e), "z[1] = 0.0501 m") &&
                  GONE(wr_source_measured_create(2, x, z_m, 0, 0, 0, 0, &e), "a profile in mm?"),
              "measured: heights of 50 mm accepted, 50.1 mm and 1 m refused");
    wrt_check(MADE(wr_source_step_create(0.05, 0, R, NULL)) &&
                  GONE(wr_source_step_create(0.0501, 0, R, &e), "step: height = 0.0501 m") &&
                  MADE(wr_source_dip_create(0.05, 0.5, 0, 0, NULL)) &&
                  GONE(wr_source_dip_create(0.0501, 0.5, 0, 0, &e), "dip: depth = 0.0501 m"),
              "step and dip: 50 mm accepted, 50.1 mm refused");
    wrt_check(MADE(wr_source_flat_create(L, 0.1, SH, 0, 0, NULL)) &&
                  GONE(wr_source_flat_create(L, 0.0999, SH, 0, 0, &e), "radius = 0.0999") &&
                  MADE(wr_source_flat_create(L, 1.5, SH, 0, 0, NULL)) &&
                  GONE(wr_source_flat_create(L, 1.501, SH, 0, 0, &e), "radius = 1.501"),
              "wheel radius: 0.1 .. 1.5 m");
}

static void far_positions(void)
{
    wr_error e;
    wr_source *near, *far;
    const double R = 0.46, L = 0.05, P_far = 1e8 - 1;
    double a[400], b[400], worst = 0, lo = HUGE_VAL, hi = -HUGE_VAL;
    int k;
    wrt_check(GONE(wr_source_flat_create(L, R, WR_FLAT_SHARP, 0, 1e15, &e),
                   "position = 1e+15 m: too large") &&
                  GONE(wr_source_flat_create(L, R, WR_FLAT_SHARP, 0, 1.000001e8, &e), "position"),
              "flat: positions beyond 1e8 m refused (at 1e15 m every sample rounded to one)");
    near = wr_source_flat_create(L, R, WR_FLAT_SHARP, 0, 0.0, NULL);
    far = wr_source_flat_create(L, R, WR_FLAT_SHARP, 0, P_far, NULL);
    wrt_check(near && far && wr_source_sample(near, -0.04, 400, 2e-4, 0, a, NULL) == WR_OK &&
                  wr_source_sample(far, P_far - 0.04, 400, 2e-4, 0, b, NULL) == WR_OK,
              "flat at 1e8 - 1 m: sampled");
    for (k = 0; k < 400; k++) {
        if (fabs(a[k] - b[k]) > worst)
            worst = fabs(a[k] - b[k]);
        lo = fmin(lo, b[k]), hi = fmax(hi, b[k]);
    }
    /* the ulp of 1e8 m is 1.5e-8 m, times the path's slope L/(2R) ~ 0.05 */
    wrt_check(worst < 2e-9 && hi - lo > 0.99 * wr_source_depth(far),
              "flat at 1e8 - 1 m: the same path as at 0 within %.2g m (its full depth range "
              "%.3g m)",
              worst, hi - lo);
    wrt_check(wrt_refused(wr_source_sample(near, 1.5e8, 1, 1e-3, 0, a, &e), WR_EINVAL, &e,
                          "beyond the travel limit") &&
                  wrt_refused(wr_source_sample(near, 1e8 - 1, 3, 1.0, 0, a, &e), WR_EINVAL, &e,
                              "beyond the travel limit"),
              "sample: positions beyond 1e8 m refused");
    wr_source_destroy(near);
    wr_source_destroy(far);
}

void wrt_suite_source_table(void)
{
    every_kind();
    plausible();
    far_positions();
}
