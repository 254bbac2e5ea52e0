/* train_history.c — the history sums of the N-wheel stepper: the dot
 * products over the past forces (the single-wheel sums bit-identical to the
 * old stepper; several wheels batched through train_dots.c) and the cycles
 * of visits per phase. */
#include <stdint.h>
#include <stdlib.h>

#include "stepper/train_internal.h"

#if defined(__GNUC__) && defined(__x86_64__) && !defined(WR_NO_SIMD)
#define HISTORY_PAIRED 1
#include <immintrin.h>
#endif

/* sum_{s<m} a[s] b[s] with eight partial sums in a fixed order (as
 * contact.c always did: vectorises without reassociation); `af` instead of
 * `a`: single-precision coefficients, products in double.  dot_from takes
 * the partial sums acc of the blocks of eight before i (i a multiple of 8)
 * and goes on from there: the same sums as dot_body's. */
static inline double dot_from(const double acc0[8], int i, const double *a, const float *af,
                              const double *b, int m)
{
    double acc[8];
    int l;
    for (l = 0; l < 8; l++) /* a local copy: kept in registers whatever acc0 aliases */
        acc[l] = acc0[l];
    if (af) {
        for (; i + 8 <= m; i += 8)
            for (l = 0; l < 8; l++)
                acc[l] += (double)af[i + l] * b[i + l];
        for (; i < m; i++)
            acc[0] += (double)af[i] * b[i];
    } else {
        for (; i + 8 <= m; i += 8)
            for (l = 0; l < 8; l++)
                acc[l] += a[i + l] * b[i + l];
        for (; i < m; i++)
            acc[0] += a[i] * b[i];
    }
    return ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
}

static inline double dot_body(const double *a, const float *af, const double *b, int m)
{
    static const double zero[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    return dot_from(zero, 0, a, af, b, m);
}

/* The single-wheel stepper's sums (bit-identical to its past outputs on
 * every machine: built for the baseline ISA only). */
static double dot1(const double *a, const float *af, const double *b, int m)
{
    return dot_body(a, af, b, m);
}

/* Paired sums.  One wheel's sum is a chain of adds eight partial sums
 * wide, which the adds' latency bounds, not the loads.  Step s + 1's row
 * against its window needs the force of step s only in its last entry
 * (lag 1), so its blocks of eight before that entry are summed here,
 * during step s, beside step s's own: two independent chains in flight,
 * each partial sum the same products added in the same order as dot_body
 * (mul then add, no FMA, as the baseline build), so the outputs are
 * bit-identical; step s + 1 then sums only its last entries.  About 1.6x
 * faster sums for the same bits (the stepper's whole history part). */
static void blocks2_plain(const double *a0, const double *b0, const double *a1, const double *b1,
                          int end, double acc0[8], double acc1[8])
{
    int i, l;
    for (l = 0; l < 8; l++)
        acc0[l] = acc1[l] = 0.0;
    for (i = 0; i < end; i += 8)
        for (l = 0; l < 8; l++) {
            acc0[l] += a0[i + l] * b0[i + l];
            acc1[l] += a1[i + l] * b1[i + l];
        }
}

#ifdef HISTORY_PAIRED
__attribute__((target("avx2"))) static void blocks2_avx2(const double *a0, const double *b0,
                                                         const double *a1, const double *b1,
                                                         int end, double acc0[8], double acc1[8])
{
    __m256d x0 = _mm256_setzero_pd(), x1 = x0, y0 = x0, y1 = x0;
    int i;
    for (i = 0; i < end; i += 8) {
        x0 = _mm256_add_pd(x0, _mm256_mul_pd(_mm256_loadu_pd(a0 + i), _mm256_loadu_pd(b0 + i)));
        x1 = _mm256_add_pd(x1, _mm256_mul_pd(_mm256_loadu_pd(a0 + i + 4), _mm256_loadu_pd(b0 + i + 4)));
        y0 = _mm256_add_pd(y0, _mm256_mul_pd(_mm256_loadu_pd(a1 + i), _mm256_loadu_pd(b1 + i)));
        y1 = _mm256_add_pd(y1, _mm256_mul_pd(_mm256_loadu_pd(a1 + i + 4), _mm256_loadu_pd(b1 + i + 4)));
    }
    _mm256_storeu_pd(acc0, x0);
    _mm256_storeu_pd(acc0 + 4, x1);
    _mm256_storeu_pd(acc1, y0);
    _mm256_storeu_pd(acc1 + 4, y1);
}
#endif

int wr__train_history_can_pair(void)
{
#ifdef HISTORY_PAIRED
    return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
    return 0;
#endif
}

/* Each step reads one row of every pair's table, and a row comes back only
 * P steps later: for several wheels the tables (tens of MB) stream from
 * memory at every step.  So the steps are taken in cycles of blk P: at a
 * phase's first visit of the cycle, step s, its row is read whole and
 * serves, besides h(s), the later visits s + j P (j < blk) with the part of
 * their sums over forces already known at s (lags k > j P, times < s);
 * a later visit reads only its row's lags k <= j P.  The same products,
 * summed in another order: equal to the plain sum to rounding
 * (tests/c/test_train.c).  Rows read per blk visits: cnt + sum_j min(j P,
 * cnt) instead of blk cnt. */

/* blk minimising the entries read per visit for rows of cnt lags
 * (N = 1: 1, the single-wheel stepper's sums unchanged). */
int wr__train_cycle_blocks(int N, int P, int cnt)
{
    int best = 1, m, j;
    double best_cost = cnt;
    if (N == 1)
        return 1;
    for (m = 2; m <= 16; m++) {
        double read = cnt;
        for (j = 1; j < m; j++)
            read += (double)P * j < cnt ? (double)P * j : cnt;
        if (read / m < best_cost) {
            best_cost = read / m;
            best = m;
        }
    }
    return best;
}

/* Pair ij's reversed row entries [from, to) (entry e: lag k2 - e) against
 * wheel j's forces for the step whose ring index is ir:
 * sum K_ij[p][k] Q_j(step - k). */
static double pair_sum(const wr_train *t, int ij, int j, size_t row, size_t ir, int from, int to)
{
    const double *ring = t->hist.ring + (size_t)j * 2 * t->hist.Lr + ir + (t->hist.Lr - (size_t)t->tab.k2[ij]) + from;
    row += (size_t)from;
    const double *a = t->tab.krevf[ij] ? NULL : t->tab.krev[ij] + row;
    const float *af = t->tab.krevf[ij] ? t->tab.krevf[ij] + row : NULL;
    return dot1(a, af, ring, to - from);
}

/* How many leading entries of pair ij's reversed row have lags k > v P. */
static int older(const wr_train *t, int ij, int v)
{
    long n = (long)t->tab.k2[ij] - (long)v * t->P;
    return n < 0 ? 0 : n > t->tab.cnt[ij] ? t->tab.cnt[ij] : (int)n;
}

/* One wheel's h at the current step (phase p) by paired sums: from the
 * partial sums the previous step left for it, if any, else with the next
 * step's partial sums over its entries before lag 1 (see "Paired sums"). */
static double history_paired(wr_train *t, int p)
{
    train_history *hs = &t->hist;
    int c = t->tab.cnt[0], k2 = t->tab.k2[0], P = t->P, end;
    size_t steps = t->steps;
    const double *ring = hs->ring + (hs->Lr - (size_t)k2), *win = ring + steps % hs->Lr;
    const double *row = t->tab.krev[0] + (size_t)((p + t->tab.shift[0]) % P) * c, *next;
    double acc[8];
    if (hs->pre_step == steps)
        return dot_from(hs->pre_acc, hs->pre_end, row, NULL, win, c);
    /* entry e of the next step's window holds the force of step
     * steps + 1 - k2 + e: known now for e < k2 - 1 */
    end = ((c < k2 - 1 ? c : k2 - 1) / 8) * 8;
    if (end < 8)
        return dot1(row, NULL, win, c);
    next = t->tab.krev[0] + (size_t)((p + 1 + t->tab.shift[0]) % P) * c;
#ifdef HISTORY_PAIRED
    if (hs->paired == 2)
        blocks2_avx2(row, win, next, ring + (steps + 1) % hs->Lr, end, acc, hs->pre_acc);
    else
#endif
        blocks2_plain(row, win, next, ring + (steps + 1) % hs->Lr, end, acc, hs->pre_acc);
    hs->pre_step = steps + 1;
    hs->pre_end = end;
    return dot_from(acc, end, row, NULL, win, c);
}

/* h_i of the current step (phase p) into t->ws.h; at a first visit also the
 * cycle's later visits' sums over the forces known now.  The single-wheel
 * stepper's path: one product per pair, its sums unchanged. */
static void history_one(wr_train *t, int p)
{
    int N = t->N, P = t->P, i, j, v;
    size_t steps = t->steps, cyc = (size_t)t->hist.blk * P, ir = steps % t->hist.Lr;
    int u = (int)(steps % cyc), visit = u / P;
    for (i = 0; i < N; i++) {
        double h = visit ? t->hist.pend[(size_t)i * cyc + u] : 0.0, *pend = t->hist.pend + (size_t)i * cyc;
        if (visit == 0)
            for (v = 1; v < t->hist.blk; v++)
                pend[u + v * P] = 0.0;
        for (j = 0; j < N; j++) {
            int ij = i * N + j, c = t->tab.cnt[ij];
            size_t row = (size_t)((p + t->tab.shift[ij]) % P) * c;
            if (c <= 0)
                continue;
            if (visit) {
                h += pair_sum(t, ij, j, row, ir, older(t, ij, visit), c);
                continue;
            }
            h += pair_sum(t, ij, j, row, ir, 0, c);
            for (v = 1; v < t->hist.blk; v++) {
                int n = older(t, ij, v);
                if (n > 0)
                    pend[u + v * P] += pair_sum(t, ij, j, row, (steps + (size_t)v * P) % t->hist.Lr, 0, n);
            }
        }
        t->ws.h[i] = h;
    }
}

/* Several wheels: the pairs (i0, j) and (i1, j) (R = 1 or 2, equal lags)
 * against wheel j's forces together, and at a first visit the row against
 * the windows of up to four visits in one pass (wr__train_dots): entries
 * [0, n_v) serve visit v, n_v decreasing, so the pass is cut in segments
 * where the first w windows are live. */
static void batch_sums(wr_train *t, int p, const int *is, int R, int j)
{
    int N = t->N, P = t->P, ij = is[0] * N + j, c = t->tab.cnt[ij], r, v, g, w;
    size_t Lr = t->hist.Lr, cyc = (size_t)t->hist.blk * P, steps = t->steps;
    int u = (int)(steps % cyc), visit = u / P, nw = visit ? 1 : t->hist.blk;
    const double *ring = t->hist.ring + (size_t)j * 2 * Lr + (Lr - (size_t)t->tab.k2[ij]);
    train_row rows[2], seg[2];
    for (r = 0; r < R; r++) {
        int ab = is[r] * N + j, pr = (p + t->tab.shift[ab]) % P;
        size_t row = (size_t)pr * c;
        rows[r].d = t->tab.krev[ab] ? t->tab.krev[ab] + row : NULL;
        rows[r].f = t->tab.krevf[ab] ? t->tab.krevf[ab] + row : NULL;
        rows[r].h = t->tab.krevh[ab] ? t->tab.krevh[ab] + row : NULL;
        rows[r].scale = t->tab.krevh[ab] ? t->tab.hscale[ab][pr] : 1.0;
    }
    for (g = 0; g < nw; g += 4) { /* visits g .. g + 3 */
        const double *win[4];
        double out[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        int n[4], live = 0, from = visit ? older(t, ij, visit) : 0;
        for (v = 0; v < 4 && g + v < nw; v++) {
            n[v] = visit ? c : g + v ? older(t, ij, g + v) : c;
            live += n[v] > from;
            win[v] = ring + (steps + (size_t)(g + v) * P) % Lr;
        }
        for (w = live; w >= 1; w--) { /* entries [from, n[w - 1]): windows 0 .. w - 1 */
            const double *ws[4];
            if (n[w - 1] <= from)
                continue;
            for (r = 0; r < R; r++) {
                seg[r].d = rows[r].d ? rows[r].d + from : NULL;
                seg[r].f = rows[r].f ? rows[r].f + from : NULL;
                seg[r].h = rows[r].h ? rows[r].h + from : NULL;
                seg[r].scale = rows[r].scale;
            }
            for (v = 0; v < w; v++)
                ws[v] = win[v] + from;
            if (w == t->hist.blk) /* lags > (blk - 1) P: read once per cycle */
                wr__train_dots_once(seg, R, ws, w, n[w - 1] - from, out);
            else
                wr__train_dots(seg, R, ws, w, n[w - 1] - from, out);
            from = n[w - 1];
        }
        for (r = 0; r < R; r++)
            for (v = 0; v < 4 && g + v < nw; v++) {
                if (g + v == 0)
                    t->ws.h[is[r]] += out[r * 4 + v];
                else
                    t->hist.pend[(size_t)is[r] * cyc + u + (size_t)(g + v) * P] += out[r * 4 + v];
            }
    }
}

static void history_many(wr_train *t, int p)
{
    int N = t->N, P = t->P, i, j, v;
    size_t cyc = (size_t)t->hist.blk * P;
    int u = (int)(t->steps % cyc), visit = u / P;
    for (i = 0; i < N; i++) {
        double *pend = t->hist.pend + (size_t)i * cyc;
        t->ws.h[i] = visit ? pend[u] : 0.0;
        if (visit == 0)
            for (v = 1; v < t->hist.blk; v++)
                pend[u + v * P] = 0.0;
    }
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            int is[2], R = 1, a = i * N + j, b = (i + 1) * N + j;
            if (t->tab.cnt[a] <= 0)
                continue;
            is[0] = i;
            if (i + 1 < N && t->tab.cnt[b] == t->tab.cnt[a] && t->tab.k2[b] == t->tab.k2[a]) {
                is[1] = ++i;
                R = 2;
            }
            batch_sums(t, p, is, R, j);
        }
}

void wr__train_history_sums(wr_train *t, int p)
{
    if (t->hist.paired)
        t->ws.h[0] = history_paired(t, p);
    else if (t->N == 1)
        history_one(t, p);
    else
        history_many(t, p);
}

int wr__train_history_blocks(wr_train *t, int blk)
{
    double *pend;
    int old;
    if (!t || blk < 1 || blk > 16 || t->steps > 0)
        return -1;
    if (!(pend = calloc((size_t)t->N * blk * t->P + 1, sizeof *pend)))
        return -1;
    free(t->hist.pend);
    t->hist.pend = pend;
    old = t->hist.blk;
    t->hist.blk = blk;
    if (blk != 1) /* the pairs are the plain sum's, blk 1 */
        t->hist.paired = 0;
    return old;
}

/* Paired sums where they serve (one wheel, a double-precision row, AVX2):
 * hist.paired 2; 1 for the plain C pairs, which only the tests choose. */
static int can_pair(const wr_train *t)
{
    return t->N == 1 && t->hist.blk == 1 && t->tab.krev[0] && !t->tab.krevf[0] &&
           !t->tab.krevh[0] && t->tab.cnt[0] > 0;
}

void wr__train_history_init(wr_train *t)
{
    t->hist.pre_step = SIZE_MAX;
    t->hist.pre_end = 0;
    t->hist.paired = can_pair(t) && wr__train_history_can_pair() ? 2 : 0;
}

int wr__train_history_paired(wr_train *t, int mode)
{
    int old;
    if (!t || t->steps > 0 || mode < 0 || mode > 2 || (mode && !can_pair(t)) ||
        (mode == 2 && !wr__train_history_can_pair()))
        return -1;
    old = t->hist.paired;
    t->hist.pre_step = SIZE_MAX;
    t->hist.paired = mode;
    return old;
}
