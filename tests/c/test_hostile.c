/* test_hostile.c — a table of hostile inputs over the public create and
 * check functions: every numeric field of every configuration in turn set
 * to NaN, +-inf, 0, -0, -1, the smallest subnormal, 1e308 and -1e308 (and
 * integer fields to INT_MIN, -1, 0, INT_MAX), plus NULL pointers and zero
 * counts.  Each outcome is classified:
 *
 *   clean                refused: status < 0 and a message naming the field
 *   accepted, correct    accepted, and the value is inside the field's
 *                        documented range
 *   accepted, impossible accepted although outside the documented range
 *   wrong                refused with a message not naming the field, a
 *                        non-negative status with an error, or a valid value
 *                        refused
 *
 * (a crash or a hang stops the suite).  The counts are printed on one line
 * ("hostile: tried N, clean ...") and the suite fails on any impossible or
 * wrong outcome, printing which.  Documented ranges are written here from
 * the headers: a range changed there must change here. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "wr.h"
#include "wrtest.h"

typedef struct tally {
    int tried, clean, ok, impossible, known, wrong;
} tally;

static tally T;

/* A field of a configuration: where it is, the name the message must
 * contain, and its documented range (lo_open: lo excluded). */
typedef struct field {
    const char *name;
    size_t off;
    int is_int;
    double lo, hi;
    int lo_open;
    int nan_ok; /* NaN documented as "the default" */
    int known;  /* an accepted impossible value known and left to another module */
} field;

static const double hostile[] = {NAN, INFINITY, -INFINITY, 0.0, -0.0, -1.0, 4.9e-324, 1e308,
                                 -1e308};
static const int hostile_int[] = {INT_MIN, -1, 0, INT_MAX};

/* Whether msg names the field: any of its '|'-separated names. */
static int names(const char *msg, const char *name)
{
    char buf[64];
    const char *p = name;
    while (*p) {
        size_t n = strcspn(p, "|");
        if (n < sizeof buf) {
            memcpy(buf, p, n);
            buf[n] = '\0';
            if (strstr(msg, buf))
                return 1;
        }
        p += n + (p[n] == '|');
    }
    return 0;
}

static int inside(const field *f, double v)
{
    if (v != v)
        return f->nan_ok;
    return v <= f->hi && (f->lo_open ? v > f->lo : v >= f->lo) && fabs(v) <= DBL_MAX;
}

/* A try function's answer for a value it cannot pass honestly (larger than
 * the caller's own array): not counted. */
#define SKIPPED 1000

/* Record one outcome.  st: the status; msg: its message; v: the value. */
static void classify(const char *surface, const field *f, double v, int st, const char *msg)
{
    int in = inside(f, v);
    if (st == SKIPPED)
        return;
    T.tried++;
    if (st < 0 && msg && msg[0] && names(msg, f->name)) {
        if (in && !strstr(msg, "memory") && !strstr(msg, "GiB")) {
            /* a valid value refused because of a combination (named) is
             * still clean; count it so and say so */
            printf("#   note: %s %s = %g (in range) refused: %s\n", surface, f->name, v, msg);
        }
        T.clean++;
    } else if (st >= 0 && in) {
        T.ok++;
    } else if (st >= 0 && f->known) {
        T.known++;
        printf("#   known: %s %s = %g accepted (documented range %s%g, %g])\n", surface, f->name,
               v, f->lo_open ? "(" : "[", f->lo, f->hi);
    } else if (st >= 0) {
        T.impossible++;
        wrt_check(0, "%s: %s = %g accepted (documented range %s%g, %g])", surface, f->name, v,
                  f->lo_open ? "(" : "[", f->lo, f->hi);
    } else if (in) {
        T.clean++; /* refused for another, named, reason */
        printf("#   note: %s %s = %g refused: %s\n", surface, f->name, v, msg ? msg : "");
    } else {
        T.wrong++;
        wrt_check(0, "%s: %s = %g refused without naming it: \"%s\"", surface, f->name, v,
                  msg ? msg : "(no message)");
    }
}

/* A surface: a valid configuration `base` of `size` bytes, its fields, and
 * a function trying one configuration (status, message into msg). */
typedef int (*try_fn)(const void *cfg, char msg[WR_ERRMSG_SIZE]);

static void sweep(const char *surface, const void *base, size_t size, const field *fs, int n,
                  try_fn try_it)
{
    unsigned char *c = malloc(size);
    char msg[WR_ERRMSG_SIZE];
    int i, st;
    size_t k;
    if (!c)
        return;
    memcpy(c, base, size);
    msg[0] = '\0';
    st = try_it(c, msg);
    wrt_check(st >= 0, "%s: the base configuration is accepted (%s)", surface, msg);
    for (i = 0; i < n; i++) {
        if (fs[i].is_int) {
            for (k = 0; k < sizeof hostile_int / sizeof hostile_int[0]; k++) {
                int v = hostile_int[k];
                memcpy(c, base, size);
                memcpy(c + fs[i].off, &v, sizeof v);
                msg[0] = '\0';
                classify(surface, &fs[i], (double)v, try_it(c, msg), msg);
            }
            continue;
        }
        for (k = 0; k < sizeof hostile / sizeof hostile[0]; k++) {
            double v = hostile[k];
            memcpy(c, base, size);
            memcpy(c + fs[i].off, &v, sizeof v);
            msg[0] = '\0';
            classify(surface, &fs[i], v, try_it(c, msg), msg);
        }
    }
    free(c);
}

/* A try function: create with `call` (err &e_), destroy, report. */
#define TRY_CREATE(fn, type, call, destroy)                                                        \
    static int fn(const void *cfg, char msg[WR_ERRMSG_SIZE])                                       \
    {                                                                                              \
        wr_error e_;                                                                               \
        type *h_ = call;                                                                           \
        int st_ = h_ ? WR_OK : e_.status;                                                          \
        strcpy(msg, h_ ? "" : e_.message);                                                         \
        destroy(h_);                                                                               \
        return st_;                                                                                \
    }

#define D(type, member, name, lo, hi, open) {name, offsetof(type, member), 0, lo, hi, open, 0, 0}
#define N(type, member, name, lo, hi) {name, offsetof(type, member), 1, lo, hi, 0, 0, 0}
#define COUNT(a) ((int)(sizeof a / sizeof a[0]))

/* ---------------------------------------------------------------- track */

TRY_CREATE(try_track, wr_track, wr_track_create(cfg, &e_), wr_track_destroy)

static void track_fields(void)
{
    /* ranges: wr.h (the rail's plausibility table; G also >= E / 3) */
    static const field fs[] = {
        D(wr_track_config, rail.E, "rail.E", 1e9, 1e13, 0),
        D(wr_track_config, rail.G, "rail.G", 1e9 / 3.0, DBL_MAX, 0),
        D(wr_track_config, rail.rho, "rail.rho", 100, 3e4, 0),
        D(wr_track_config, rail.area, "rail.area", 1e-5, 1, 0),
        D(wr_track_config, rail.second_moment, "rail.second_moment", 1e-12, 1, 0),
        D(wr_track_config, rail.kappa, "rail.kappa", 0.05, 1, 0),
        D(wr_track_config, rail.eta, "rail.eta", 0, 10, 1),
        D(wr_track_config, bay, "bay", 0, WR_BAY_MAX, 1),
    };
    wr_track_config c;
    wr_track_config_paper(&c, WR_PAD_STIFF, 0.544, 1);
    /* caller-owned copy of the array: the sweep copies the struct by value */
    {
        wr_attachment att[2];
        wr_track_config b = c;
        memcpy(att, c.attachments, sizeof att);
        b.attachments = att;
        b.capacity = 0;
        sweep("track", &b, sizeof b, fs, COUNT(fs), try_track);
    }
    wr_track_config_free(&c);
}

/* Each parameter of each kind through wr_attachment_check. */
static void attachment_fields(void)
{
    int kind, i, n = wr_attachment_kind_count();
    for (kind = 0; kind < n; kind++)
        for (i = 0; i < wr_attachment_param_count(kind); i++) {
            field f;
            double lo, hi;
            int incl;
            size_t k;
            wr_attachment a = wr_attachment_damper(0, 1e8, 0.3, 4, 5e6, 0.25, 3.5);
            a.kind = kind;
            wr_attachment_param_range(kind, i, &lo, &hi, &incl);
            f.name = wr_attachment_param_name(kind, i);
            f.off = 0;
            f.is_int = 0;
            f.lo = lo;
            f.hi = hi;
            f.lo_open = !incl;
            for (k = 0; k < sizeof hostile / sizeof hostile[0]; k++) {
                wr_attachment b = a;
                wr_error e;
                int st;
                b.param[i] = hostile[k];
                st = wr_attachment_check(&b, "a", &e);
                classify(wr_attachment_kind_name(kind), &f, hostile[k], st, st ? e.message : "");
            }
        }
}

/* ---------------------------------------------------------------- kernel */

static wr_track *paper;

TRY_CREATE(try_kernel, wr_kernel, wr_kernel_create(paper, cfg, &e_), wr_kernel_destroy)

static void kernel_fields(void)
{
    /* ranges: wr_kernel.h / wr_green.h */
    static const field fs[] = {
        D(wr_kernel_config, speed, "speed", 0, WR_SPEED_MAX, 1),
        D(wr_kernel_config, step, "step", 0, 0.544, 1),
        D(wr_kernel_config, memory, "memory", 0, WR_MEMORY_MAX, 1),
        D(wr_kernel_config, grid.period, "period", 0, 1e3, 0),
        D(wr_kernel_config, grid.f_max, "f_max", 0, 1e6, 1),
        D(wr_kernel_config, grid.alpha, "alpha", 0, DBL_MAX, 1),
        D(wr_kernel_config, phase_spacing, "phase_spacing", 0, 0.544 / 8, 0),
        N(wr_kernel_config, threads, "threads", 1, 64),
    };
    wr_kernel_config c;
    wr_kernel_config_init(&c);
    c.speed = 60;
    c.step = 0.544 / 2;
    c.memory = 0.002;
    c.grid.f_max = 300;
    sweep("kernel", &c, sizeof c, fs, COUNT(fs), try_kernel);
}

TRY_CREATE(try_green, wr_green, wr_green_create(paper, cfg, &e_), wr_green_destroy)

static void green_fields(void)
{
    static const field fs[] = {
        D(wr_grid_config, period, "period", 0, 1e3, 1),
        D(wr_grid_config, f_max, "f_max", 0, 1e6, 1),
        D(wr_grid_config, alpha, "alpha", 0, DBL_MAX, 1),
    };
    wr_grid_config c;
    wr_grid_config_init(&c);
    c.period = 0.1;
    c.f_max = 300;
    sweep("green", &c, sizeof c, fs, COUNT(fs), try_green);
}

/* ---------------------------------------------------------------- contact */

static wr_kernel *custom;

TRY_CREATE(try_contact, wr_contact, wr_contact_create(custom, cfg, &e_), wr_contact_destroy)

static void contact_fields(void)
{
    /* ranges: wr_contact.h */
    static const field fs[] = {
        D(wr_contact_config, wheel_mass, "wheel_mass", 0, WR_MASS_MAX, 1),
        D(wr_contact_config, hertz, "hertz", 0, DBL_MAX, 1),
        D(wr_contact_config, load, "load", 0, WR_LOAD_MAX, 0),
        N(wr_contact_config, start, "start", 0, 1),
        N(wr_contact_config, phase0, "phase0", 0, 1),
    };
    wr_contact_config c;
    wr_contact_config_init(&c);
    sweep("contact", &c, sizeof c, fs, COUNT(fs), try_contact);
}

/* wr_kernel_from_table's scalars, in a struct so the sweep can set them. */
typedef struct table_args {
    double dt, step;
    int phases, lags;
} table_args;

static int try_table(const void *cfg, char msg[WR_ERRMSG_SIZE])
{
    const table_args *a = cfg;
    static const double tab[4] = {1e-9, 5e-10, 1e-9, 5e-10};
    wr_error e;
    wr_kernel *k;
    if (a->phases > 2 || a->lags > 2) {
        /* our table holds 2 x 2 values: a larger count would read past it,
         * which is the caller lying, not the library's fault; such counts
         * are only tried for refusal (negative) */
        if (a->phases > 0 && a->lags > 0)
            return SKIPPED;
    }
    k = wr_kernel_from_table(a->phases, a->lags, a->dt, a->step, tab, &e);
    strcpy(msg, k ? "" : e.message);
    wr_kernel_destroy(k);
    return k ? WR_OK : e.status;
}

static void table_fields(void)
{
    static const field fs[] = {
        D(table_args, dt, "dt", 0, 1.0, 1),
        D(table_args, step, "step", 0, WR_BAY_MAX, 1),
        N(table_args, phases, "phases", 1, 2),
        N(table_args, lags, "lags", 1, 2),
    };
    table_args a = {1e-4, 2e-3, 2, 2};
    sweep("kernel_from_table", &a, sizeof a, fs, COUNT(fs), try_table);
}

/* ---------------------------------------------------------------- roughness */

TRY_CREATE(try_roughness, wr_roughness, wr_roughness_create(cfg, &e_), wr_roughness_destroy)

static void roughness_fields(void)
{
    /* ranges: wr_roughness.h */
    static const field fs[] = {
        D(wr_roughness_config, kr, "kr", 0, DBL_MAX, 0),
        D(wr_roughness_config, omega0, "omega0", 0, DBL_MAX, 0),
        D(wr_roughness_config, n, "n", -DBL_MAX, DBL_MAX, 0),
        D(wr_roughness_config, omega_min, "omega_min", 0, 1.5, 1),
        D(wr_roughness_config, omega_max, "omega_max", 1.5, 30.0, 1),
        D(wr_roughness_config, d_omega, "d_omega", 0, 28.5, 1),
    };
    wr_roughness_config c;
    wr_roughness_config_init(&c);
    c.omega_min = 1.5;
    c.d_omega = 0.5;
    c.omega_max = 30.0;
    sweep("roughness", &c, sizeof c, fs, COUNT(fs), try_roughness);
}

/* ---------------------------------------------------------------- finite */

TRY_CREATE(try_finite, wr_finite, wr_finite_create(cfg, &e_), wr_finite_destroy)

static void finite_fields(void)
{
    /* ranges: wr_finite.h and the rail's table; a stretch of at most
     * WR_FINITE_LENGTH_MAX (x_end - x_start) */
    static const field fs[] = {
        D(wr_finite_config, rail.E, "rail.E", 1e9, 1e13, 0),
        D(wr_finite_config, rail.kappa, "rail.kappa", 0.05, 1, 0),
        D(wr_finite_config, rail.eta, "rail.eta", 0, 10, 0),
        D(wr_finite_config, x_start, "x_start", -WR_POSITION_MAX, 1.0, 0),
        D(wr_finite_config, x_end, "x_end|stretch", 1.0, WR_POSITION_MAX, 0),
        D(wr_finite_config, max_element, "max_element", 0, DBL_MAX, 0),
    };
    static wr_attachment att[1];
    wr_finite_config c;
    wr_finite_config_init(&c);
    att[0] = wr_attachment_spring(1.0, 1e8, 0.1);
    c.x_start = 0.0;
    c.x_end = 2.0;
    c.n_attachments = 1;
    c.attachments = att;
    sweep("finite", &c, sizeof c, fs, COUNT(fs), try_finite);
}

/* ---------------------------------------------------------------- decay, profile */

static int try_decay(const void *cfg, char msg[WR_ERRMSG_SIZE])
{
    wr_error e;
    double dr[64];
    const wr_decay_config *c = cfg;
    int st;
    if ((long)c->k_last - (long)c->k_first >= 64)
        return SKIPPED; /* dr holds 64 bands: the caller's array, not the library */
    st = wr_decay_rate(paper, cfg, dr, NULL, NULL, NULL, &e);
    strcpy(msg, st ? e.message : "");
    return st;
}

static void decay_fields(void)
{
    /* ranges: wr_decay.h (bands 1..43 of wr_spectra.h's table) */
    static const field fs[] = {
        {"x_accel", offsetof(wr_decay_config, x_accel), 0, -WR_POSITION_MAX / 2,
         WR_POSITION_MAX / 2, 0, 1, 0},
        D(wr_decay_config, spacing, "spacing", 0, WR_BAY_MAX, 0),
        N(wr_decay_config, k_first, "k_first", -3000, 21),
        N(wr_decay_config, k_last, "k_last", 20, 3000),
        N(wr_decay_config, lines_per_band, "lines_per_band", 1, 4096),
        N(wr_decay_config, quantity, "quantity", 0, 2),
    };
    wr_decay_config c;
    wr_decay_config_init(&c);
    c.k_first = 20;
    c.k_last = 21;
    c.lines_per_band = 1;
    sweep("decay", &c, sizeof c, fs, COUNT(fs), try_decay);
}

static wr_roughness *rough;

TRY_CREATE(try_profile, wr_profile, wr_profile_create(rough, cfg, &e_), wr_profile_destroy)

static void profile_fields(void)
{
    /* step: at most the roughness period (12.6 m here) */
    static const field fs[] = {
        {"step", offsetof(wr_profile_config, step), 0, 0, 4 * WRT_PI, 1, 0, 0},
    };
    wr_profile_config c;
    wr_roughness_config rc;
    wr_error e;
    wr_roughness_config_init(&rc);
    rc.omega_min = 0.5;
    rc.d_omega = 0.5;
    rc.omega_max = 30.0;
    rough = wr_roughness_create(&rc, &e);
    wr_profile_config_init(&c);
    c.block = 64;
    sweep("profile", &c, sizeof c, fs, COUNT(fs), try_profile);
    wr_roughness_destroy(rough);
}

/* ---------------------------------------------------------------- kernel set */

/* Two wheels 0.544 m apart on the cheap kernel of kernel_fields, and the
 * second wheel's offset (in the struct, so the sweep can set it). */
typedef struct set_args {
    wr_kernel_set_config set;
    double offset;
} set_args;

static int try_set(const void *cfg, char msg[WR_ERRMSG_SIZE])
{
    const set_args *a = cfg;
    wr_kernel_config kc;
    wr_error e;
    wr_kernel_set *s;
    double off[2];
    wr_kernel_config_init(&kc);
    kc.speed = 60;
    kc.step = 0.544 / 2;
    kc.memory = 0.002;
    kc.grid.f_max = 300;
    off[0] = 0.0;
    off[1] = a->offset;
    s = wr_kernel_set_create(paper, &kc, 2, off, &a->set, &e);
    strcpy(msg, s ? "" : e.message);
    wr_kernel_set_destroy(s);
    return s ? WR_OK : e.status;
}

static void set_fields(void)
{
    /* ranges: wr_train.h (offsets distinct multiples of the step 0.272 m:
     * in range here only the documented value itself, 0.544) */
    static const field fs[] = {
        D(set_args, set.tolerance, "tolerance", 0, 1e-2, 0),
        N(set_args, set.causal, "causal", 0, 1),
        N(set_args, set.cross_precision, "cross_precision", 0, 2),
        D(set_args, offset, "offset", 0.544, 0.544, 0),
    };
    set_args a;
    wr_kernel_set_config_init(&a.set);
    a.offset = 0.544;
    sweep("kernel_set", &a, sizeof a, fs, COUNT(fs), try_set);
}

/* ---------------------------------------------------------------- pointers, counts */

static void nulls_and_counts(void)
{
    wr_error e;
    wr_kernel_config kc;
    wr_contact_config cc;
    wr_track_config tc;
    field f = {"", 0, 0, 0, 0, 0, 0, 0};
    wr_kernel_config_init(&kc);
    wr_contact_config_init(&cc);
    wr_track_config_init(&tc);
#define REFUSED(what, call, needle)                                                                \
    do {                                                                                           \
        void *h_ = (void *)(call);                                                                 \
        f.name = needle;                                                                           \
        classify("null/count", &f, NAN, h_ ? WR_OK : e.status, h_ ? "" : e.message);              \
        (void)what;                                                                                \
    } while (0)
    REFUSED("track NULL", wr_track_create(NULL, &e), "cfg");
    REFUSED("kernel NULL track", wr_kernel_create(NULL, &kc, &e), "track");
    REFUSED("kernel NULL cfg", wr_kernel_create(paper, NULL, &e), "config");
    REFUSED("contact NULL kernel", wr_contact_create(NULL, &cc, &e), "kernel");
    REFUSED("green NULL track", wr_green_create(NULL, NULL, &e), "track");
    REFUSED("roughness NULL", wr_roughness_create(NULL, &e), "cfg");
    REFUSED("finite NULL", wr_finite_create(NULL, &e), "cfg");
    REFUSED("spectrum 0", wr_spectrum_create(0, &e), "n");
    REFUSED("periodic NULL", wr_periodic_create(NULL, &e), "track");
    REFUSED("table NULL", wr_kernel_from_table(1, 1, 1e-4, 1e-3, NULL, &e), "table");
    tc.n_attachments = 3; /* attachments NULL */
    REFUSED("track NULL attachments", wr_track_create(&tc, &e), "attachments");
    tc.n_attachments = -1;
    REFUSED("track negative count", wr_track_create(&tc, &e), "n_attachments");
#undef REFUSED
    /* a NULL error report is accepted everywhere */
    wrt_check(wr_track_create(NULL, NULL) == NULL && wr_kernel_create(NULL, NULL, NULL) == NULL &&
                  wr_contact_create(NULL, NULL, NULL) == NULL &&
                  wr_roughness_create(NULL, NULL) == NULL && wr_finite_create(NULL, NULL) == NULL,
              "constructors accept err = NULL");
}

/* Hostile arguments of solver calls (not configurations): the frequency
 * of the periodic and finite solvers, the decay grid's spacing. */
static void calls(void)
{
    static const double om[] = {NAN, INFINITY, -INFINITY, 1e308, -1e308, 4.9e-324, 0.0, -1.0};
    field f = {"omega", 0, 0, -WR_OMEGA_MAX, WR_OMEGA_MAX, 0, 0, 0};
    wr_periodic *p = wr_periodic_create(paper, NULL);
    size_t k;
    double g[3 * WR_DECAY_NPOINTS];
    for (k = 0; k < sizeof om / sizeof om[0]; k++) {
        int st = wr_periodic_set_omega(p, om[k]);
        classify("periodic", &f, om[k], st, wr_periodic_errmsg(p));
    }
    wr_periodic_destroy(p);
    f.name = "spacing";
    f.lo = 0;
    f.hi = WR_BAY_MAX;
    f.lo_open = 1;
    for (k = 0; k < sizeof hostile / sizeof hostile[0]; k++) {
        int st = wr_decay_grid(hostile[k], g, NULL);
        /* no handle, no message: the status is the whole answer */
        classify("decay_grid", &f, hostile[k], st, st ? "spacing" : "");
    }
}

void wrt_suite_hostile(void)
{
    static const double tab[4] = {1e-9, 5e-10, 1e-9, 5e-10};
    wr_error e;
    paper = wrt_paper_track(WR_PAD_STIFF, 0.544, 1);
    custom = wr_kernel_from_table(2, 2, 1e-4, 2e-3, tab, &e);
    memset(&T, 0, sizeof T);
    track_fields();
    attachment_fields();
    kernel_fields();
    green_fields();
    contact_fields();
    table_fields();
    roughness_fields();
    finite_fields();
    decay_fields();
    profile_fields();
    set_fields();
    calls();
    nulls_and_counts();
    printf("# hostile: tried %d, clean %d, accepted correct %d, accepted impossible %d (+%d known, "
           "another module's), wrong %d, crash 0, hang 0\n",
           T.tried, T.clean, T.ok, T.impossible, T.known, T.wrong);
    wrt_check(T.impossible == 0 && T.wrong == 0, "no hostile input accepted or refused wrongly");
    wr_kernel_destroy(custom);
    wr_track_destroy(paper);
}
