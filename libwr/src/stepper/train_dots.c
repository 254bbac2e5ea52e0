/* train_dots.c — the several-wheel history sums' inner product: up to two
 * table rows against up to four windows of one wheel's past forces in one
 * pass, so that each row entry loaded (and widened from single precision
 * or 16-bit integers, as the set's cross_precision chose) serves up to
 * four products and each force up to two.  A plain C path,
 * and on x86-64 an AVX2/FMA one chosen at run time; the two agree to
 * rounding (the order of the sums differs), each is deterministic.  The
 * single-wheel stepper never comes here (its sums stay bit-identical). */
#include "stepper/train_internal.h"

#if defined(__GNUC__) && defined(__x86_64__) && !defined(WR_NO_SIMD)
#define TRAIN_DOTS_AVX2 1
#include <immintrin.h>
#endif

/* A row's entries read once per history cycle (lags beyond the cycle's
 * last visit, 70 % of the bytes at 3 001 lags and four visits) are
 * prefetched this many entries ahead with the non-temporal hint: they pass
 * through without displacing, in the shared cache, the recent lags that
 * the cycle's later visits read again.  Measured on the four-wheel bench
 * (CPU time, best of 5, interleaved): 128 entries 6-8 % faster, 256 2-7 %,
 * 512 none.  A prefetch changes no arithmetic. */
#define STREAM_AHEAD 128

/* sum_e row[e] win[e] with eight partial sums (vectorises without FMA or
 * reassociation on any target); a 16-bit row's sum times its scale. */
static double plain_dot(const train_row *r, const double *w, int m)
{
    double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int e = 0, l;
    if (r->h) {
        for (; e + 8 <= m; e += 8)
            for (l = 0; l < 8; l++)
                acc[l] += (double)r->h[e + l] * w[e + l];
        for (; e < m; e++)
            acc[0] += (double)r->h[e] * w[e];
        return r->scale * (((acc[0] + acc[1]) + (acc[2] + acc[3])) +
                           ((acc[4] + acc[5]) + (acc[6] + acc[7])));
    } else if (r->f) {
        for (; e + 8 <= m; e += 8)
            for (l = 0; l < 8; l++)
                acc[l] += (double)r->f[e + l] * w[e + l];
        for (; e < m; e++)
            acc[0] += (double)r->f[e] * w[e];
    } else {
        for (; e + 8 <= m; e += 8)
            for (l = 0; l < 8; l++)
                acc[l] += r->d[e + l] * w[e + l];
        for (; e < m; e++)
            acc[0] += r->d[e] * w[e];
    }
    return ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
}

#ifdef TRAIN_DOTS_AVX2
/* A row's kind: 0 double, 1 single, 2 16-bit integers. */
static int row_kind(const train_row *r) { return r->h ? 2 : r->f ? 1 : 0; }

/* Four entries of a row of kind k from e, widened to double (exactly).
 * 16-bit entries: sign-extended to 64 bits and added to the bits of
 * 1.5 * 2^52, whose last mantissa bits they become; subtracting 1.5 * 2^52
 * leaves the entry, exactly (one shuffle instead of the two of
 * int16 -> int32 -> double). */
__attribute__((target("avx2,fma"), always_inline)) static inline __m256d
row4(const train_row *r, int k, int e)
{
    if (k == 2) {
        __m256i q = _mm256_cvtepi16_epi64(_mm_loadl_epi64((const __m128i *)(r->h + e)));
        q = _mm256_add_epi64(q, _mm256_set1_epi64x(0x4338000000000000LL));
        return _mm256_sub_pd(_mm256_castsi256_pd(q), _mm256_set1_pd(6755399441055744.0));
    }
    return k == 1 ? _mm256_cvtps_pd(_mm_loadu_ps(r->f + e)) : _mm256_loadu_pd(r->d + e);
}

static const char *row_at(const train_row *r, int e)
{
    return r->h ? (const char *)(r->h + e) : r->f ? (const char *)(r->f + e) : (const char *)(r->d + e);
}

static double entry(const train_row *r, int e)
{
    return r->h ? (double)r->h[e] : r->f ? (double)r->f[e] : r->d[e];
}

/* R rows (kinds s0, s1) against W windows, U groups of four entries per
 * iteration (R W U independent FMA chains); constant R, W, U, s0, s1 after
 * inlining, so the accumulators live in registers; nta: the rows are read
 * once (STREAM_AHEAD). */
__attribute__((target("avx2,fma"), always_inline)) static inline void
dots_avx2_k(const train_row *rows, int R, int s0, int s1, const double *const *win, int W, int U,
            int m, double *out, int nta)
{
    __m256d acc[2][4][4];
    double lane[4];
    int e = 0, r, v, u;
    for (r = 0; r < R; r++)
        for (v = 0; v < W; v++)
            for (u = 0; u < U; u++)
                acc[r][v][u] = _mm256_setzero_pd();
    for (; e + 4 * U <= m; e += 4 * U) {
        if (nta)
            for (r = 0; r < R; r++)
                _mm_prefetch(row_at(&rows[r], e + STREAM_AHEAD), _MM_HINT_NTA);
        for (u = 0; u < U; u++) {
            __m256d a0 = row4(&rows[0], s0, e + 4 * u), a1 = R > 1 ? row4(&rows[1], s1, e + 4 * u) : a0;
            for (v = 0; v < W; v++) {
                __m256d x = _mm256_loadu_pd(win[v] + e + 4 * u);
                acc[0][v][u] = _mm256_fmadd_pd(a0, x, acc[0][v][u]);
                if (R > 1)
                    acc[1][v][u] = _mm256_fmadd_pd(a1, x, acc[1][v][u]);
            }
        }
    }
    for (r = 0; r < R; r++)
        for (v = 0; v < W; v++) {
            int k;
            __m256d s = acc[r][v][0];
            double tail = 0;
            for (u = 1; u < U; u++)
                s = _mm256_add_pd(s, acc[r][v][u]);
            _mm256_storeu_pd(lane, s);
            for (k = e; k < m; k++)
                tail += entry(&rows[r], k) * win[v][k];
            if (rows[r].h)
                out[r * 4 + v] += rows[r].scale * (((lane[0] + lane[1]) + (lane[2] + lane[3])) + tail);
            else
                out[r * 4 + v] += ((lane[0] + lane[1]) + (lane[2] + lane[3])) + tail;
        }
}

/* The instances: enough chains to hide the FMA latency, few enough for the
 * sixteen registers. */
#define DOTS_W(R, s0, s1)                                                                   \
    switch (W) {                                                                            \
    case 1: dots_avx2_k(rows, R, s0, s1, win, 1, 4, m, out, nta); break;                    \
    case 2: dots_avx2_k(rows, R, s0, s1, win, 2, R == 1 ? 4 : 2, m, out, nta); break;       \
    case 3: dots_avx2_k(rows, R, s0, s1, win, 3, R == 1 ? 2 : 1, m, out, nta); break;       \
    default: dots_avx2_k(rows, R, s0, s1, win, 4, R == 1 ? 2 : 1, m, out, nta); break;      \
    }

/* Two rows, the first of kind a. */
#define DOTS_R2(a)          \
    {                       \
        if (s1 == 2)        \
            DOTS_W(2, a, 2) \
        else if (s1 == 1)   \
            DOTS_W(2, a, 1) \
        else                \
            DOTS_W(2, a, 0) \
    }

__attribute__((target("avx2,fma"))) static void dots_avx2(const train_row *rows, int R,
                                                          const double *const *win, int W, int m,
                                                          double *out, int nta)
{
    int s0 = row_kind(&rows[0]), s1 = R > 1 ? row_kind(&rows[1]) : 0;
    if (R == 1) {
        if (s0 == 2)
            DOTS_W(1, 2, 0)
        else if (s0 == 1)
            DOTS_W(1, 1, 0)
        else
            DOTS_W(1, 0, 0)
    } else if (s0 == 2)
        DOTS_R2(2)
    else if (s0 == 1)
        DOTS_R2(1)
    else
        DOTS_R2(0)
}
#undef DOTS_R2
#undef DOTS_W
#endif

void wr__train_dots_plain(const train_row *rows, int R, const double *const *win, int W, int m,
                          double *out)
{
    int r, v;
    for (r = 0; r < R; r++)
        for (v = 0; v < W; v++)
            out[r * 4 + v] += plain_dot(&rows[r], win[v], m);
}

static void dots(const train_row *rows, int R, const double *const *win, int W, int m,
                 double *out, int nta)
{
#ifdef TRAIN_DOTS_AVX2
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        dots_avx2(rows, R, win, W, m, out, nta);
        return;
    }
#endif
    (void)nta;
    wr__train_dots_plain(rows, R, win, W, m, out);
}

void wr__train_dots(const train_row *rows, int R, const double *const *win, int W, int m,
                    double *out)
{
    dots(rows, R, win, W, m, out, 0);
}

void wr__train_dots_once(const train_row *rows, int R, const double *const *win, int W, int m,
                         double *out)
{
    dots(rows, R, win, W, m, out, 1);
}
