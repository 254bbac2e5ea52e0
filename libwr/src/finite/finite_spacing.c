/* finite_spacing.c — sleeper positions with random spacing from a seed
 * (wr_finite.h): the gaps are the mean plus a standard deviation times a
 * standard normal draw truncated at three deviations (redrawn beyond, so
 * no gap is shorter than mean - 3 std > 0), the draws by Box and Muller's
 * transform of libwr's own generator (wr_rng), one pair per two gaps. */
#include <math.h>

#include "common/wr_common.h"
#include "wr_finite.h"
#include "wr_roughness.h"

#define TRUNCATE 3.0 /* standard deviations */

/* The next standard normal draw, truncated to |z| <= TRUNCATE. */
static double normal(wr_rng *g, double *spare, int *have)
{
    for (;;) {
        double z;
        if (*have) {
            *have = 0;
            z = *spare;
        } else {
            double u1 = 1.0 - wr_rng_uniform(g), u2 = wr_rng_uniform(g); /* u1 in (0, 1] */
            double r = sqrt(-2.0 * log(u1));
            z = r * cos(2.0 * WR_PI * u2);
            *spare = r * sin(2.0 * WR_PI * u2);
            *have = 1;
        }
        if (fabs(z) <= TRUNCATE)
            return z;
    }
}

int wr_finite_random_spacing(double x_start, double x_end, double spacing, double std,
                             uint64_t seed, size_t cap, double *x, size_t *n, wr_error *err)
{
    wr_rng g;
    double xk = x_start, dmin = spacing - TRUNCATE * std, spare = 0;
    size_t k = 0;
    int have = 0;
    if (!n)
        return wr__err(err, WR_EINVAL, "n is NULL");
    *n = 0;
    if (!wr__finite(x_start) || !wr__finite(x_end) || !(x_end > x_start) ||
        fabs(x_start) > WR_POSITION_MAX || fabs(x_end) > WR_POSITION_MAX)
        return wr__err(err, WR_EINVAL, "x_start = %g m, x_end = %g m: need finite x_start < "
                       "x_end within +-%g m", x_start, x_end, WR_POSITION_MAX);
    if (!wr__finite(spacing) || !(spacing > 0) || !wr__finite(std) || std < 0 ||
        !(dmin > 0))
        return wr__err(err, WR_EINVAL, "spacing = %g m, std = %g m: need spacing > 0 and "
                       "0 <= std < spacing / %g (no gap shorter than spacing - %g std may be "
                       "zero or negative)", spacing, std, TRUNCATE, TRUNCATE);
    if (cap && !x)
        return wr__err(err, WR_EINVAL, "x is NULL with cap = %zu", cap);
    wr_rng_seed(&g, seed);
    /* the slack keeps a sleeper that rounding puts a hair beyond the limit
     * (regular spacing summed up: x_start + k spacing) */
    while (xk <= x_end - dmin + 1e-9 * spacing) {
        if (k < cap)
            x[k] = xk;
        k++;
        if (k > 100000000)
            return wr__err(err, WR_EINVAL, "more than 1e8 sleepers: spacing = %g m over %g m",
                           spacing, x_end - x_start);
        xk += spacing + std * normal(&g, &spare, &have);
    }
    *n = k;
    if (k > cap)
        return wr__err(err, WR_EINVAL, "cap = %zu: the region holds %zu sleepers", cap, k);
    return wr__err(err, WR_OK, "%s", "");
}
