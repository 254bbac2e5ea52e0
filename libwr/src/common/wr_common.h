/* wr_common.h — private helpers every stage of libwr may use: messages and
 * status, the hysteretic law, symmetric eigenvalues, FFT sizes, threads. */
#ifndef WR_COMMON_H
#define WR_COMMON_H

#include <complex.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>

#include "wr.h"

#define WR_PI 3.14159265358979323846

typedef double complex wr_cplx;

/* Fill a message buffer (size WR_ERRMSG_SIZE) printf-style; returns status. */
int wr__msg(char *buf, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Same, into a wr_error that may be NULL. */
int wr__err(wr_error *err, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* 1 if x is finite (not NaN, not inf); inline: the checks of whole tables
 * call it per entry. */
static inline int wr__finite(double x) { return isfinite(x) != 0; }

/* Physics helpers (physics.c).  sgn(omega) as used by hysteretic damping:
 * -1, 0 or +1. */
double wr__sgn(double omega);

/* Complex hysteretic stiffness k (1 + i eta sgn omega). */
wr_cplx wr__hyst(double k, double eta, double omega);

/* The eigenvalues of the real symmetric n x n matrix a, left on its
 * diagonal (a is overwritten; symeig.c, cyclic Jacobi). */
void wr__sym_eigenvalues(double *a, int n);

/* Smallest FFT-friendly length >= n (factors 2, 3, 5, 7 only; fourier.c).
 * The inversion itself (grid, tail, head, hat weights) is in inversion.h. */
size_t wr__fft_size(size_t n);

/* Run fn(ctx, worker, n_workers) on n_workers threads (worker 0 on the
 * calling thread) and wait for all (threads.c).  A worker whose thread
 * cannot be started runs on the calling thread instead, so fn must
 * partition its work by worker index only.  Returns WR_OK. */
typedef void (*wr__task)(void *ctx, int worker, int n_workers);
int wr__parallel(int n_workers, wr__task fn, void *ctx);

/* FFTW's planner is not thread-safe: hold this process-wide lock (a static
 * pthread mutex in threads.c, the one documented exception to "no mutable
 * globals") around every fftw_plan_* and fftw_destroy_plan call.
 * fftw_execute on distinct plans needs no lock. */
void wr__fftw_lock(void);
void wr__fftw_unlock(void);

#endif
