/* wr_profile.h — the former name of wr_source.h (the excitation sources),
 * kept so that old includes compile; it will be removed at 1.0.  The
 * roughness sampler is wr_roughness_sampler (wr_roughness.h). */
#ifndef WR_PROFILE_H
#define WR_PROFILE_H
#include "wr_source.h"
typedef wr_source_side wr_profile_side;
#endif
