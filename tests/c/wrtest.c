/* wrtest.c — the harness's checks and the helpers shared by several suites
 * (declared in wrtest.h). */
#include <stdarg.h>
#include <string.h>

#include "wrtest.h"

int wrt_passed = 0, wrt_failed = 0;

void wrt_check(int ok, const char *fmt, ...)
{
    va_list ap;
    printf("%s ", ok ? "ok  " : "FAIL");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
    if (ok)
        wrt_passed++;
    else
        wrt_failed++;
}

double wrt_relerr(double complex got, double complex want)
{
    double d = cabs(got - want), s = cabs(want);
    return s > 0 ? d / s : d;
}

void wrt_rel(double complex got, double complex want, double tol, const char *what)
{
    double e = wrt_relerr(got, want);
    wrt_check(e <= tol, "%s: rel err %.3g <= %.3g (got %.10g%+.10gi, want %.10g%+.10gi)", what, e,
              tol, creal(got), cimag(got), creal(want), cimag(want));
}

double complex wrt_periodic_at(wr_periodic *p, double f_hz, double x, double xi)
{
    double g[2];
    if (wr_periodic_set_omega(p, WRT_TWO_PI * f_hz) || wr_periodic_set_source(p, xi) ||
        wr_periodic_eval(p, 1, &x, g, NULL))
        return NAN;
    return g[0] + I * g[1];
}

wr_track *wrt_paper_track(int pad, double bay, int dampers)
{
    wr_track_config c;
    wr_track *t;
    wr_track_config_paper(&c, pad, bay, dampers);
    t = wr_track_create(&c, NULL);
    wr_track_config_free(&c);
    return t;
}

wr_track *wrt_winkler_track(double eta)
{
    wr_track_config c;
    wr_attachment a;
    wr_track *t;
    wr_track_config_init(&c);
    c.bay = 0.02;
    a = wr_attachment_spring(0.0, 0.02 * 1.2e8, eta);
    wr_track_config_add(&c, &a);
    t = wr_track_create(&c, NULL);
    wr_track_config_free(&c);
    return t;
}

int wrt_has(const wr_error *e, const char *needle)
{
    return strstr(e->message, needle) != NULL;
}

int wrt_refused(int status, int want, const wr_error *e, const char *needle)
{
    return status == want && wrt_has(e, needle);
}

int wrt_source_made(wr_source *s)
{
    int made = s != NULL;
    wr_source_destroy(s);
    return made;
}

int wrt_source_refused(wr_source *s, const wr_error *e, const char *needle)
{
    int refused = s == NULL && wrt_has(e, needle);
    wr_source_destroy(s);
    return refused;
}
