/* test_limits.c — the plausibility limits: each one just inside (accepted,
 * or refused only by a later check, which shows the limit let it through)
 * and just outside (refused, naming the field): the rail's table (read
 * through wr_rail_param_range), G >= E / 3, the bay, the kernel's speed and
 * memory, the contact's wheel mass and load, a custom table's dt and step,
 * and the tour's typos (E = 1.4e5 Pa, G = 0.5 Pa, kappa = 40). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

/* Above / below v by a relative 1e-9 (or the smallest step for 0). */
static double above(double v) { return v == 0 ? 1e-300 : v * (1 + 1e-9); }
static double below(double v) { return v == 0 ? -1e-300 : v * (1 - 1e-9); }

static int track_status(const wr_rail *r, double bay, wr_error *e)
{
    wr_track_config c;
    wr_track *t;
    wr_track_config_init(&c);
    c.rail = *r;
    c.bay = bay;
    t = wr_track_create(&c, e);
    wr_track_destroy(t);
    return t ? WR_OK : e->status;
}

/* Set rail parameter i to v (G raised to E / 3 when E is pushed up, so the
 * cross-check does not mask the range). */
static void set_rail(wr_rail *r, int i, double v)
{
    double *f[7];
    f[0] = &r->E;
    f[1] = &r->G;
    f[2] = &r->rho;
    f[3] = &r->area;
    f[4] = &r->second_moment;
    f[5] = &r->kappa;
    f[6] = &r->eta;
    *f[i] = v;
    if (i == 0 && r->G < r->E / 3)
        r->G = r->E / 3;
    if (i == 1 && v < r->E / 3) /* G's own lower limit: with the lowest E */
        r->E = fmax(3 * v, 1e9);
}

static void rail_table(void)
{
    int i, n = wr_rail_param_count();
    wr_track_config c;
    wr_error e;
    wrt_check(n == 7 && strcmp(wr_rail_param_name(0), "E") == 0 &&
                  strcmp(wr_rail_param_unit(2), "kg/m^3") == 0 && !wr_rail_param_name(7) &&
                  !wr_rail_param_unit(-1) && wr_rail_param_range(7, NULL, NULL) == WR_EINVAL,
              "the rail's table: 7 parameters, names and units, bad indices refused");
    wr_track_config_init(&c);
    for (i = 0; i < n; i++) {
        double lo, hi, v[4];
        const char *name = wr_rail_param_name(i);
        char want[32];
        int k;
        wr_rail_param_range(i, &lo, &hi);
        v[0] = i == 6 ? 1e-9 : lo; /* eta = 0 only off a periodic track */
        v[1] = hi;
        v[2] = below(lo);
        v[3] = hi == DBL_MAX ? INFINITY : above(hi);
        snprintf(want, sizeof want, "rail.%s = ", name);
        for (k = 0; k < 4; k++) {
            wr_rail r = c.rail;
            int st;
            set_rail(&r, i, v[k]);
            st = track_status(&r, 0.6, &e);
            if (k < 2)
                wrt_check(st == WR_OK, "rail.%s = %.17g (inside [%g, %g]) accepted (%s)", name,
                          v[k], lo, hi, st ? e.message : "ok");
            else
                wrt_check(st == WR_EINVAL && wrt_has(&e, want),
                          "rail.%s = %.17g (outside) refused: \"%s\"", name, v[k],
                          st ? e.message : "accepted");
        }
    }
}

static void rail_cross_and_typos(void)
{
    wr_track_config c;
    wr_error e;
    wr_rail r;
    wr_track_config_init(&c);
    r = c.rail;
    r.G = r.E / 3;
    wrt_check(track_status(&r, 0.6, &e) == WR_OK, "G = E / 3 (Poisson ratio 1/2) accepted");
    r.G = below(r.E / 3);
    wrt_check(track_status(&r, 0.6, &e) == WR_EINVAL && wrt_has(&e, "rail.G") &&
                  wrt_has(&e, "Poisson"),
              "G just below E / 3 refused: \"%s\"", e.message);
    r = c.rail;
    r.E = 1.4e5;
    wrt_check(track_status(&r, 0.6, &e) == WR_EINVAL && wrt_has(&e, "rail.E = 140000"),
              "E = 1.4e5 Pa (a typo) refused: \"%s\"", e.message);
    r = c.rail;
    r.G = 0.5;
    wrt_check(track_status(&r, 0.6, &e) == WR_EINVAL && wrt_has(&e, "rail.G = 0.5"),
              "G = 0.5 Pa refused: \"%s\"", e.message);
    r = c.rail;
    r.kappa = 40;
    wrt_check(track_status(&r, 0.6, &e) == WR_EINVAL && wrt_has(&e, "rail.kappa = 40") &&
                  wrt_has(&e, "at most 1"),
              "kappa = 40 refused: \"%s\"", e.message);
    r = c.rail;
    wrt_check(track_status(&r, WR_BAY_MAX, &e) == WR_OK, "bay = WR_BAY_MAX accepted");
    wrt_check(track_status(&r, above(WR_BAY_MAX), &e) == WR_EINVAL && wrt_has(&e, "bay = "),
              "bay just above WR_BAY_MAX refused: \"%s\"", e.message);
    wrt_check(track_status(&r, 1e308, &e) == WR_EINVAL && wrt_has(&e, "bay = 1e+308"),
              "bay = 1e308 refused: \"%s\"", e.message);
}

/* The kernel's limits, checked before anything is built: a value at the
 * limit passes it and is then refused by threads = 0, which comes later. */
static void kernel_limits(void)
{
    wr_track *t = wrt_paper_track(WR_PAD_STIFF, 0.544, 0);
    wr_kernel_config k;
    wr_error e;
    wr_kernel *K;
    wr_kernel_config_init(&k);
    k.threads = 0;
    k.speed = WR_SPEED_MAX;
    K = wr_kernel_create(t, &k, &e);
    wrt_check(!K && wrt_has(&e, "threads"), "speed = WR_SPEED_MAX passes its limit (%s)",
              e.message);
    k.speed = above(WR_SPEED_MAX);
    K = wr_kernel_create(t, &k, &e);
    wrt_check(!K && wrt_has(&e, "speed = ") && wrt_has(&e, "WR_SPEED_MAX"),
              "speed just above WR_SPEED_MAX refused: \"%s\"", e.message);
    k.speed = 60;
    k.memory = WR_MEMORY_MAX;
    K = wr_kernel_create(t, &k, &e);
    wrt_check(!K && wrt_has(&e, "threads"), "memory = WR_MEMORY_MAX passes its limit (%s)",
              e.message);
    k.memory = above(WR_MEMORY_MAX);
    K = wr_kernel_create(t, &k, &e);
    wrt_check(!K && wrt_has(&e, "memory = ") && wrt_has(&e, "WR_MEMORY_MAX"),
              "memory just above WR_MEMORY_MAX refused: \"%s\"", e.message);
    wr_track_destroy(t);
}

static void table_and_contact_limits(void)
{
    static const double tab[2] = {1e-9, 5e-10};
    wr_error e;
    wr_kernel *K = wr_kernel_from_table(1, 2, 1.0, WR_BAY_MAX, tab, &e);
    wr_contact_config cc;
    wr_contact *c;
    wrt_check(K != NULL, "a custom table with dt = 1 s, step = WR_BAY_MAX accepted");
    wr_kernel_destroy(K);
    K = wr_kernel_from_table(1, 2, above(1.0), 1e-3, tab, &e);
    wrt_check(!K && wrt_has(&e, "dt = "), "dt just above 1 s refused: \"%s\"", e.message);
    K = wr_kernel_from_table(1, 2, 1e-4, 1e308, tab, &e);
    wrt_check(!K && wrt_has(&e, "step = 1e+308"), "step = 1e308 refused: \"%s\"", e.message);
    K = wr_kernel_from_table(1, 2, 1e-4, 2e-3, tab, &e);
    wr_contact_config_init(&cc);
    cc.load = WR_LOAD_MAX;
    cc.wheel_mass = WR_MASS_MAX;
    c = wr_contact_create(K, &cc, &e);
    wrt_check(c || (!wrt_has(&e, "WR_LOAD_MAX") && !wrt_has(&e, "WR_MASS_MAX")),
              "wheel_mass = WR_MASS_MAX, load = WR_LOAD_MAX pass their limits (%s)",
              c ? "ok" : e.message);
    wr_contact_destroy(c);
    cc.load = above(WR_LOAD_MAX);
    c = wr_contact_create(K, &cc, &e);
    wrt_check(!c && wrt_has(&e, "load = ") && wrt_has(&e, "WR_LOAD_MAX"),
              "load just above WR_LOAD_MAX refused: \"%s\"", e.message);
    cc.load = 7e4;
    cc.wheel_mass = above(WR_MASS_MAX);
    c = wr_contact_create(K, &cc, &e);
    wrt_check(!c && wrt_has(&e, "wheel_mass = ") && wrt_has(&e, "WR_MASS_MAX"),
              "wheel_mass just above WR_MASS_MAX refused: \"%s\"", e.message);
    wr_kernel_destroy(K);
}

void wrt_suite_limits(void)
{
    rail_table();
    rail_cross_and_typos();
    kernel_limits();
    table_and_contact_limits();
}
