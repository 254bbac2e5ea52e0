/* test_old_names.c — code written for 0.1 still compiles and runs: the
 * header wr_profile.h (now wr_source.h), the enum name wr_profile_side
 * and the roughness sampler's names wr_profile_* (now
 * wr_roughness_sampler_*, kept as macros until 1.0): wr_profile_config_init
 * is wr_roughness_sampler_config_init (which the core-only build lacks). */
#include "wr.h"
#include "wr_profile.h"
#include "wrtest.h"

void wrt_suite_old_names(void)
{
    wr_profile_config cfg;
    wr_profile_side side = WR_ON_WHEEL;
    wr_source *s = wr_source_flat_create(0.05, 0.46, WR_FLAT_SHARP, 0, 0, NULL);
    wr_profile_config_init(&cfg);
    wrt_check(cfg.step == 0.002 && side == 1 && s != NULL && wr_source_depth(s) > 0,
              "0.1 names: wr_profile.h, wr_profile_side, wr_profile_config_init");
    wr_source_destroy(s);
}
