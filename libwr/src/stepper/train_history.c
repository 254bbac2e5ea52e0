/* train_history.c — the history sums of the N-wheel stepper: the dot
 * products over the past forces (the single-wheel sums bit-identical to the
 * old stepper; several wheels batched through train_dots.c) and the cycles
 * of visits per phase. */
#include <stdlib.h>

#include "stepper/train_internal.h"

/* sum_{s<m} a[s] b[s] with eight partial sums in a fixed order (as
 * contact.c always did: vectorises without reassociation); `af` instead of
 * `a`: single-precision coefficients, products in double. */
static inline double dot_body(const double *a, const float *af, const double *b, int m)
{
    double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int i = 0, l;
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

/* The single-wheel stepper's sums (bit-identical to its past outputs on
 * every machine: built for the baseline ISA only). */
static double dot1(const double *a, const float *af, const double *b, int m)
{
    return dot_body(a, af, b, m);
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
    if (t->N == 1)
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
    return old;
}
