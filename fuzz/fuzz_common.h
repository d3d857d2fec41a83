/* fuzz_common.h - what the fuzz targets share: the property every error message must have
 * (one line, no control characters: issue 11, defect 12), checked on every refusal. */
#ifndef FUZZ_COMMON_H
#define FUZZ_COMMON_H

#include <stdlib.h>
#include <string.h>

#include "hd_error.h"

static inline void fuzz_check_message(const hd_error *err)
{
    if (!err->msg[0]) abort();   /* a refusal always says why */
    for (const char *c = err->msg; *c; c++)
        if ((unsigned char)*c < 0x20 || *c == 0x7f) abort();
}

#endif
