/* fuzz_check.h — what the libFuzzer harnesses share: CHECK (an oracle that
 * traps, so libFuzzer saves the input) and known() (a status code the
 * library documents). */
#ifndef FUZZ_CHECK_H
#define FUZZ_CHECK_H

#include "wr.h"

#define CHECK(c)                                                                                   \
    do {                                                                                           \
        if (!(c))                                                                                  \
            __builtin_trap();                                                                      \
    } while (0)

/* A documented status: an error code, WR_OK, or success with info flags. */
static inline int known(int st)
{
    const int info = WR_INFO_CONTACT_LOST | WR_INFO_NEAR_CRITICAL | WR_INFO_NOT_PASSIVE |
                     WR_INFO_SELF_EXCITED;
    return st >= WR_EIO && (st <= 0 || (st & ~info) == 0);
}

#endif
