/* fuzz_sources.c — libFuzzer harness over the excitation sources of
 * wr_source.h: every constructor (and wr_source_create of every kind of the
 * table) with decoded arguments (fuzz_decode.h),
 * then sampling, queries and the flat profile on what it returns.
 *
 * Oracles besides the sanitizers: a constructor either refuses with a
 * message or returns a source whose samples are all finite, bounded by its
 * depth (a few ulps over for the rolled paths), zero outside its extent
 * (non-recurring sources), and the same when added to zeros; a bad
 * sampling request is refused with a known status. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_check.h"
#include "fuzz_decode.h"
#include "wr.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define N_MAX 64

static wr_source *make(src *s, wr_error *e)
{
    double x[N_MAX], z[N_MAX];
    size_t n, i;
    int kind;
    switch (u8(s) % 6) {
    case 0:
        return wr_source_flat_create(num(s, 0.05), num(s, 0.46), (int)pick(s, 0, 1), num(s, 0.1),
                                     num(s, 1.0), e);
    case 1:
        return wr_source_joint_create(num(s, 0.01), num(s, 0.6), num(s, 1.0),
                                      (u8(s) & 1) ? num(s, 0.46) : 0.0, e);
    case 2:
        return wr_source_step_create(num(s, 0.001), num(s, 1.0), (u8(s) & 1) ? num(s, 0.46) : 0.0, e);
    case 3:
        return wr_source_dip_create(num(s, 1e-4), num(s, 0.04), num(s, 1.0),
                                    (u8(s) & 1) ? num(s, 0.46) : 0.0, e);
    case 5: /* any kind of the table through wr_source_create, around its defaults */
        kind = (int)pick(s, 0, wr_source_kind_count() - 1);
        for (i = 0; i < (size_t)wr_source_param_count(kind) && i < N_MAX; i++) {
            double lo, hi, d = wr_source_param_default(kind, (int)i);
            int lo_open, hi_open;
            wr_source_param_range(kind, (int)i, &lo, &hi, &lo_open, &hi_open);
            x[i] = num(s, isnan(d) ? (lo > 0 ? sqrt(lo * hi) : 0.1 * hi) : d);
        }
        return wr_source_create(kind, x, e);
    default:
        n = cnt(s, N_MAX);
        for (i = 0; i < n; i++) {
            x[i] = (u8(s) < 32) ? num(s, 0.01 * (double)i) : 0.01 * (double)i;
            z[i] = num(s, 1e-4);
        }
        return wr_source_measured_create(n, x, z, (int)pick(s, 0, 1), (int)pick(s, 0, 1),
                                         num(s, 0.5), num(s, 0.46), e);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    src s;
    wr_error e;
    wr_source *q;
    double out[N_MAX], again[N_MAX], x0, step, depth, lo, hi;
    size_t n, k;
    int st;
    s.d = data;
    s.n = size;
    s.i = 0;
    memset(&e, 0, sizeof e);
    q = made(make(&s, &e), &e);
    if (!q)
        return 0;
    depth = wr_source_depth(q);
    CHECK(isfinite(depth) && depth >= 0 && wr_source_period(q) >= 0);
    CHECK(wr_source_extent(q, &lo, &hi) == WR_OK && !(lo > hi));
    x0 = num(&s, 0.9);
    step = num(&s, 0.002);
    n = cnt(&s, N_MAX);
    st = checked(wr_source_sample(q, x0, n, step, 0, out, &e), &e);
    if (st == WR_OK) {
        for (k = 0; k < n; k++) {
            double x = x0 + (double)k * step;
            CHECK(isfinite(out[k]) && fabs(out[k]) <= depth * (1 + 1e-12) + 1e-300);
            /* positions are formed as (x0 - position) + k step: at track-like
             * magnitudes (below 1e6 m) they are good to 1e-9 m */
            if (wr_source_period(q) == 0 && fabs(x0) < 1e6 && fabs(step) * N_MAX < 1e6 &&
                fabs(lo) < 1e6 && (x < lo - 1e-9 * fabs(lo) - 1e-12 ||
                                             x > hi + 1e-9 * fabs(hi) + 1e-12) &&
                wr_source_kind_of(q) != WR_SOURCE_STEP)
                CHECK(out[k] == 0);
            again[k] = 0;
        }
        CHECK(wr_source_sample(q, x0, n, step, 1, again, &e) == WR_OK);
        CHECK(memcmp(out, again, n * sizeof *out) == 0);
    }
    checked(wr_source_flat_profile(q, n, out, again, &e), &e);
    wr_source_destroy(q);
    return 0;
}
