/* attachment.c — the table of attachment kinds: for each kind its name, its
 * parameters (names, units, limits), its table columns, the check of its
 * values, its dynamic stiffness K(omega) and the motion of its internal
 * masses.  Everything else (track, finite stretch, file readers, decay
 * rate, Python) reads kinds through this table, so a new kind is one entry
 * here plus its K(omega). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "wr_internal.h"

/* What a scalar parameter is; the role fixes its limits and lets the decay
 * rate's loss-free twin find the loss factors of any kind. */
enum { ROLE_STIFFNESS, ROLE_LOSS, ROLE_MASS };

/* What the kind is in a track, for the decay rate's default accelerometer
 * (EN 15461: on the rail damper, else mid-span between supports). */
enum { PLACE_OTHER, PLACE_SUPPORT, PLACE_ABSORBER };

typedef struct param_spec {
    const char *name;
    const char *unit;
    int role;
} param_spec;

typedef struct kind_spec {
    const char *name;
    int n_param;
    param_spec param[WR_ATTACHMENT_MAX_PARAMS];
    int n_col; /* table columns (0: not table-valued) */
    param_spec col[3];
    int n_mass; /* internal masses reported by masses() */
    int place;  /* PLACE_* */
    wr_cplx (*stiffness)(const wr_attachment *a, double omega);
    /* Displacements z[j] of the internal masses when the rail at the
     * attachment moves by w (z[j] = 0 for j >= n_mass). */
    void (*masses)(const wr_attachment *a, double omega, wr_cplx w, wr_cplx z[2]);
} kind_spec;

/* Loss factors above 10 would be a very odd material. */
#define LOSS_MAX 10.0
/* A measured table longer than this is not a measurement (and would make a
 * file or a cffi call absurdly large). */
#define MAX_POINTS 1000000

#define P(a) (a)->param

/* ---------------------------------------------------------------- K(omega) */

static wr_cplx spring_K(const wr_attachment *a, double omega)
{
    return wr__hyst(P(a)[0], P(a)[1], omega);
}

static wr_cplx oscillator_K(const wr_attachment *a, double omega)
{
    double w2 = omega * omega;
    wr_cplx k1 = wr__hyst(P(a)[0], P(a)[1], omega);
    return k1 * (-w2 * P(a)[2]) / (k1 - w2 * P(a)[2]);
}

static void oscillator_masses(const wr_attachment *a, double omega, wr_cplx w, wr_cplx z[2])
{
    double w2 = omega * omega;
    wr_cplx k1 = wr__hyst(P(a)[0], P(a)[1], omega);
    z[0] = k1 * w / (k1 - w2 * P(a)[2]);
    z[1] = 0;
}

/* rail -pad k1- half-sleeper m1 -ballast k2- ground */
static wr_cplx sleeper_K(const wr_attachment *a, double omega)
{
    double w2 = omega * omega;
    wr_cplx k1 = wr__hyst(P(a)[0], P(a)[1], omega), k2 = wr__hyst(P(a)[3], P(a)[4], omega);
    return k1 * (k2 - w2 * P(a)[2]) / (k1 + k2 - w2 * P(a)[2]);
}

static void sleeper_masses(const wr_attachment *a, double omega, wr_cplx w, wr_cplx z[2])
{
    double w2 = omega * omega;
    wr_cplx k1 = wr__hyst(P(a)[0], P(a)[1], omega), k2 = wr__hyst(P(a)[3], P(a)[4], omega);
    z[0] = k1 * w / (k1 + k2 - w2 * P(a)[2]);
    z[1] = 0;
}

/* rail -k1- M1 -k2- M2 */
static wr_cplx damper_K(const wr_attachment *a, double omega)
{
    double w2 = omega * omega;
    wr_cplx k1 = wr__hyst(P(a)[0], P(a)[1], omega), k2 = wr__hyst(P(a)[3], P(a)[4], omega);
    wr_cplx d1 = k1 + k2 - w2 * P(a)[2] - k2 * k2 / (k2 - w2 * P(a)[5]);
    return k1 * (d1 - k1) / d1;
}

static void damper_masses(const wr_attachment *a, double omega, wr_cplx w, wr_cplx z[2])
{
    double w2 = omega * omega;
    wr_cplx k1 = wr__hyst(P(a)[0], P(a)[1], omega), k2 = wr__hyst(P(a)[3], P(a)[4], omega);
    wr_cplx d2 = k2 - w2 * P(a)[5];
    z[0] = k1 * w / (k1 + k2 - w2 * P(a)[2] - k2 * k2 / d2);
    z[1] = k2 * z[0] / d2;
}

/* Measured table: linear in f = |omega| / 2 pi between rows, held outside,
 * conjugated for omega < 0, real at omega = 0 (see wr.h). */
static wr_cplx measured_K(const wr_attachment *a, double omega)
{
    const double *p = a->points;
    size_t n = a->n_points, lo = 0, hi = n - 1;
    double f = fabs(omega) / (2.0 * WR_PI), re, im, t;
    if (f <= p[0]) {
        re = p[1];
        im = p[2];
    } else if (f >= p[3 * hi]) {
        re = p[3 * hi + 1];
        im = p[3 * hi + 2];
    } else {
        /* p[3 lo] < f < p[3 hi]: bisect to adjacent rows. */
        while (hi - lo > 1) {
            size_t mid = lo + (hi - lo) / 2;
            if (p[3 * mid] <= f)
                lo = mid;
            else
                hi = mid;
        }
        t = (f - p[3 * lo]) / (p[3 * hi] - p[3 * lo]);
        re = p[3 * lo + 1] + t * (p[3 * hi + 1] - p[3 * lo + 1]);
        im = p[3 * lo + 2] + t * (p[3 * hi + 2] - p[3 * lo + 2]);
    }
    return re + I * (im * wr__sgn(omega));
}

static void no_masses(const wr_attachment *a, double omega, wr_cplx w, wr_cplx z[2])
{
    (void)a;
    (void)omega;
    (void)w;
    z[0] = z[1] = 0;
}

/* ---------------------------------------------------------------- the table */

#define STIFF(n) {n, "N/m", ROLE_STIFFNESS}
#define LOSS(n) {n, "-", ROLE_LOSS}
#define MASS(n) {n, "kg", ROLE_MASS}

static const kind_spec kinds[] = {
    {"spring", 2, {STIFF("k"), LOSS("eta")}, 0, {{0}}, 0, PLACE_OTHER, spring_K, no_masses},
    {"oscillator", 3, {STIFF("k"), LOSS("eta"), MASS("m")}, 0, {{0}}, 1, PLACE_OTHER,
     oscillator_K, oscillator_masses},
    {"sleeper", 5,
     {STIFF("k_pad"), LOSS("eta_pad"), MASS("m_sleeper"), STIFF("k_ballast"), LOSS("eta_ballast")},
     0, {{0}}, 1, PLACE_SUPPORT, sleeper_K, sleeper_masses},
    {"damper", 6,
     {STIFF("k1"), LOSS("eta1"), MASS("m1"), STIFF("k2"), LOSS("eta2"), MASS("m2")}, 0, {{0}}, 2,
     PLACE_ABSORBER, damper_K, damper_masses},
    {"measured", 0, {{0}}, 3, {{"freq", "Hz", 0}, STIFF("k_real"), STIFF("k_imag")}, 0,
     PLACE_OTHER, measured_K, no_masses},
};

#define N_KINDS ((int)(sizeof kinds / sizeof kinds[0]))

static const kind_spec *spec(int kind)
{
    return kind >= 0 && kind < N_KINDS ? &kinds[kind] : NULL;
}

int wr_attachment_kind_count(void) { return N_KINDS; }

const char *wr_attachment_kind_name(int kind) { return spec(kind) ? spec(kind)->name : NULL; }

int wr_attachment_kind_lookup(const char *name)
{
    int k;
    if (name)
        for (k = 0; k < N_KINDS; k++)
            if (strcmp(name, kinds[k].name) == 0)
                return k;
    return -1;
}

int wr_attachment_param_count(int kind) { return spec(kind) ? spec(kind)->n_param : -1; }

static const param_spec *param(int kind, int i)
{
    const kind_spec *s = spec(kind);
    return s && i >= 0 && i < s->n_param ? &s->param[i] : NULL;
}

static const param_spec *column(int kind, int j)
{
    const kind_spec *s = spec(kind);
    return s && j >= 0 && j < s->n_col ? &s->col[j] : NULL;
}

const char *wr_attachment_param_name(int kind, int i)
{
    return param(kind, i) ? param(kind, i)->name : NULL;
}

const char *wr_attachment_param_unit(int kind, int i)
{
    return param(kind, i) ? param(kind, i)->unit : NULL;
}

int wr_attachment_param_range(int kind, int i, double *lo, double *hi, int *lo_inclusive)
{
    const param_spec *ps = param(kind, i);
    if (!ps || !lo || !hi || !lo_inclusive)
        return WR_EINVAL;
    *lo = 0;
    *hi = ps->role == ROLE_LOSS ? LOSS_MAX : DBL_MAX;
    *lo_inclusive = ps->role == ROLE_LOSS;
    return WR_OK;
}

int wr_attachment_param_index(int kind, const char *name)
{
    const kind_spec *s = spec(kind);
    int i;
    if (s && name)
        for (i = 0; i < s->n_param; i++)
            if (strcmp(name, s->param[i].name) == 0)
                return i;
    return -1;
}

int wr_attachment_column_count(int kind) { return spec(kind) ? spec(kind)->n_col : -1; }

const char *wr_attachment_column_name(int kind, int j)
{
    return column(kind, j) ? column(kind, j)->name : NULL;
}

const char *wr_attachment_column_unit(int kind, int j)
{
    return column(kind, j) ? column(kind, j)->unit : NULL;
}

int wr_attachment_mass_count(int kind) { return spec(kind) ? spec(kind)->n_mass : -1; }

wr_attachment wr_attachment_make(int kind, double x)
{
    wr_attachment a;
    memset(&a, 0, sizeof a);
    a.kind = kind;
    a.x = x;
    return a;
}

int wr_attachment_set(wr_attachment *a, const char *name, double value)
{
    int i = a ? wr_attachment_param_index(a->kind, name) : -1;
    if (i < 0)
        return WR_EINVAL;
    a->param[i] = value;
    return WR_OK;
}

int wr_attachment_get(const wr_attachment *a, const char *name, double *value)
{
    int i = a ? wr_attachment_param_index(a->kind, name) : -1;
    if (i < 0 || !value)
        return WR_EINVAL;
    *value = a->param[i];
    return WR_OK;
}

wr_attachment wr_attachment_spring(double x, double k, double eta)
{
    wr_attachment a = wr_attachment_make(WR_ATTACH_SPRING, x);
    a.param[0] = k;
    a.param[1] = eta;
    return a;
}

wr_attachment wr_attachment_oscillator(double x, double k, double eta, double m)
{
    wr_attachment a = wr_attachment_spring(x, k, eta);
    a.kind = WR_ATTACH_OSCILLATOR;
    a.param[2] = m;
    return a;
}

wr_attachment wr_attachment_sleeper(double x, double k_pad, double eta_pad, double m_sleeper,
                                    double k_ballast, double eta_ballast)
{
    wr_attachment a = wr_attachment_oscillator(x, k_pad, eta_pad, m_sleeper);
    a.kind = WR_ATTACH_SLEEPER;
    a.param[3] = k_ballast;
    a.param[4] = eta_ballast;
    return a;
}

wr_attachment wr_attachment_damper(double x, double k1, double eta1, double m1, double k2,
                                   double eta2, double m2)
{
    wr_attachment a = wr_attachment_sleeper(x, k1, eta1, m1, k2, eta2);
    a.kind = WR_ATTACH_DAMPER;
    a.param[5] = m2;
    return a;
}

wr_attachment wr_attachment_measured(double x, size_t n_points, const double *points)
{
    wr_attachment a = wr_attachment_make(WR_ATTACH_MEASURED, x);
    a.n_points = n_points;
    a.points = points;
    return a;
}

/* ---------------------------------------------------------------- checks */

/* The rule wr_attachment_param_range states. */
static int check_param(const param_spec *ps, const char *where, double v, wr_error *err)
{
    const char *dot = where && *where ? "." : "";
    if (!where)
        where = "";
    if (ps->role == ROLE_LOSS) {
        if (!wr__finite(v) || v < 0 || v > LOSS_MAX)
            return wr__err(err, WR_EINVAL, "%s%s%s = %g: loss factor must be in [0, %g]", where,
                           dot, ps->name, v, LOSS_MAX);
    } else if (!wr__finite(v) || v <= 0)
        return wr__err(err, WR_EINVAL, "%s%s%s = %g: must be positive and finite (%s)", where,
                       dot, ps->name, v, ps->unit);
    return WR_OK;
}

static int check_table(const kind_spec *s, const wr_attachment *a, const char *where,
                       wr_error *err)
{
    const char *dot = *where ? "." : "";
    size_t i;
    int j;
    if (a->n_points < 2 || a->n_points > MAX_POINTS)
        return wr__err(err, WR_EINVAL,
                       "%s%sn_points = %zu: a %s table needs 2 .. %d rows (%s, %s, %s)", where,
                       dot, a->n_points, s->name, MAX_POINTS, s->col[0].name, s->col[1].name,
                       s->col[2].name);
    if (!a->points)
        return wr__err(err, WR_EINVAL, "%s%spoints is NULL with n_points = %zu", where, dot,
                       a->n_points);
    for (i = 0; i < a->n_points; i++) {
        const double *r = a->points + 3 * i;
        for (j = 0; j < 3; j++)
            if (!wr__finite(r[j]))
                return wr__err(err, WR_EINVAL, "%s%s%s[%zu] = %g %s: must be finite", where,
                               dot, s->col[j].name, i, r[j], s->col[j].unit);
        if (r[0] < 0)
            return wr__err(err, WR_EINVAL,
                           "%s%s%s[%zu] = %g Hz: must be >= 0 (K(-f) is conj K(f))", where, dot,
                           s->col[0].name, i, r[0]);
        if (i > 0 && !(r[0] > r[-3]))
            return wr__err(err, WR_EINVAL,
                           "%s%s%s[%zu] = %g Hz: must be greater than %s[%zu] = %g Hz "
                           "(strictly increasing)", where, dot, s->col[0].name, i, r[0],
                           s->col[0].name, i - 1, r[-3]);
        if (r[2] < 0)
            return wr__err(err, WR_EINVAL,
                           "%s%s%s[%zu] = %g N/m: must be >= 0 (a passive element dissipates)",
                           where, dot, s->col[2].name, i, r[2]);
        /* Re K < 0 is allowed above 0 Hz (an element with internal mass
         * above its resonance: the sleeper and damper kinds do it too), but
         * the first row, held down to 0 Hz, is the static stiffness, which
         * a passive element cannot have negative. */
        if (i == 0 && r[1] < 0)
            return wr__err(err, WR_EINVAL,
                           "%s%s%s[0] = %g N/m: the static stiffness (the first row, held down "
                           "to 0 Hz) must be >= 0 (start the table at 0 Hz; 0 for an absorber)",
                           where, dot, s->col[1].name, r[1]);
        if (r[0] == 0 && r[2] != 0)
            return wr__err(err, WR_EINVAL,
                           "%s%s%s[%zu] = %g N/m at %s = 0: a static stiffness is real (must "
                           "be 0)", where, dot, s->col[2].name, i, r[2], s->col[0].name);
    }
    return WR_OK;
}

int wr_attachment_check(const wr_attachment *a, const char *where, wr_error *err)
{
    const kind_spec *s;
    int i, st;
    if (!where)
        where = "";
    if (!a)
        return wr__err(err, WR_EINVAL, "%s%sattachment is NULL", where, *where ? ": " : "");
    s = spec(a->kind);
    if (!s)
        return wr__err(err, WR_EINVAL, "%s%skind = %d: unknown attachment kind (0 .. %d)", where,
                       *where ? "." : "", a->kind, N_KINDS - 1);
    for (i = 0; i < s->n_param; i++)
        if ((st = check_param(&s->param[i], where, a->param[i], err)))
            return st;
    if (s->n_col && (st = check_table(s, a, where, err)))
        return st;
    return WR_OK;
}

int wr_attachment_stiffness(const wr_attachment *a, double omega, double out[2])
{
    wr_cplx k;
    if (!a || !out || !wr__finite(omega) || wr_attachment_check(a, NULL, NULL))
        return WR_EINVAL;
    k = wr__attachment_stiffness(a, omega);
    out[0] = creal(k);
    out[1] = cimag(k);
    return WR_OK;
}

/* ---------------------------------------------------------------- internal */

wr_cplx wr__attachment_stiffness(const wr_attachment *a, double omega)
{
    return kinds[a->kind].stiffness(a, omega);
}

void wr__attachment_masses(const wr_attachment *a, double omega, wr_cplx w, wr_cplx z[2])
{
    kinds[a->kind].masses(a, omega, w, z);
}

void wr__attachment_free_table(wr_attachment *a)
{
    if (wr__attachment_has_table(a))
        free((void *)(uintptr_t)a->points);
    a->points = NULL;
}

int wr__attachment_is_support(const wr_attachment *a)
{
    return spec(a->kind) && spec(a->kind)->place == PLACE_SUPPORT;
}

int wr__attachment_is_absorber(const wr_attachment *a)
{
    return spec(a->kind) && spec(a->kind)->place == PLACE_ABSORBER;
}

int wr__attachment_has_table(const wr_attachment *a)
{
    return spec(a->kind) && spec(a->kind)->n_col > 0;
}

void wr__attachment_make_lossless(wr_attachment *a, double eta)
{
    const kind_spec *s = &kinds[a->kind];
    int i;
    size_t r;
    for (i = 0; i < s->n_param; i++)
        if (s->param[i].role == ROLE_LOSS)
            a->param[i] = eta;
    if (s->n_col) {
        /* Only called on owned copies (see wr_internal.h). */
        double *p = (double *)(uintptr_t)a->points;
        for (r = 0; r < a->n_points; r++)
            p[3 * r + 2] = p[3 * r] > 0 ? eta * fabs(p[3 * r + 1]) : 0.0;
    }
}
