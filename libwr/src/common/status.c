/* status.c — status codes, messages and the finiteness check. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "common/wr_common.h"

const char *wr_version(void) { return WR_VERSION_STRING; }

const char *wr_strerror(int status)
{
    switch (status) {
    case WR_OK: return "success";
    case WR_INFO_CONTACT_LOST: return "success; the wheel lost contact with the rail";
    case WR_INFO_NEAR_CRITICAL:
        return "success; the speed is near or above the track's critical speed";
    case WR_INFO_CONTACT_LOST | WR_INFO_NEAR_CRITICAL:
        return "success; the wheel lost contact with the rail, at a speed near or above the "
               "track's critical speed";
    case WR_EINVAL: return "invalid argument";
    case WR_ENOMEM: return "out of memory or allocation too large";
    case WR_ESINGULAR: return "singular problem: no unique solution";
    case WR_ENOTREADY: return "a prerequisite call is missing";
    case WR_EINTERNAL: return "internal numerical check failed";
    case WR_EIO: return "input/output error";
    case WR_EUNAVAILABLE: return "not available in this build of libwr (core-only)";
    default: return "unknown status code";
    }
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 0)))
#endif
static void vmsg(char *buf, const char *fmt, va_list ap)
{
    vsnprintf(buf, WR_ERRMSG_SIZE, fmt, ap);
}

int wr__msg(char *buf, int status, const char *fmt, ...)
{
    if (buf) {
        va_list ap;
        va_start(ap, fmt);
        vmsg(buf, fmt, ap);
        va_end(ap);
    }
    return status;
}

int wr__err(wr_error *err, int status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        err->status = status;
        va_start(ap, fmt);
        vmsg(err->message, fmt, ap);
        va_end(ap);
    }
    return status;
}

