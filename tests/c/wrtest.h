/* wrtest.h — a tiny test harness: one line per check, a summary line
 * "N passed, N failed" that sets the exit code (GSL's gsl_test style), and
 * the helpers that several suites share (tests/c/wrtest.c).  The helpers
 * call only core functions, so the core-only build (make CORE=1) links
 * them like any suite. */
#ifndef WRTEST_H
#define WRTEST_H

#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "wr.h"

#define WRT_PI 3.14159265358979323846
#define WRT_TWO_PI 6.283185307179586 /* the double nearest 2 pi, as WRT_PI * 2 */

extern int wrt_passed, wrt_failed;

/* Record one check; prints "ok" or "FAIL" with the description. */
void wrt_check(int ok, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* |got - want| <= tol * |want| (complex). Prints both on failure. */
void wrt_rel(double complex got, double complex want, double tol, const char *what);
/* Relative error of a complex number (|got - want| / |want|). */
double wrt_relerr(double complex got, double complex want);

#define WRT_C(arr, i) ((arr)[2 * (i)] + I * (arr)[2 * (i) + 1])

/* Receptance G(x, xi) of a periodic solver at f_hz (Hz), or NaN on error. */
double complex wrt_periodic_at(wr_periodic *p, double f_hz, double x, double xi);

/* The publication's track (wr_track_config_paper), or NULL on error; the
 * caller destroys it. */
wr_track *wrt_paper_track(int pad, double bay, int dampers);
/* A Winkler-like track: springs of 1.2e8 N/m per m every 2 cm, loss eta
 * (one kernel row describes it: almost no parametric excitation). */
wr_track *wrt_winkler_track(double eta);

/* Whether e's message contains needle. */
int wrt_has(const wr_error *e, const char *needle);
/* Whether a call refused as expected: status == want and e's message
 * contains needle. */
int wrt_refused(int status, int want, const wr_error *e, const char *needle);

/* An excitation source from a constructor's call: 1 if it was made (then
 * destroyed), or 1 if it was refused with e's message containing needle. */
int wrt_source_made(wr_source *s);
int wrt_source_refused(wr_source *s, const wr_error *e, const char *needle);

#endif
