/* hd_status.h - status codes and error messages, shared by the public API and the library's
 * internals.
 *
 * No function of the library exits or aborts on bad input: each returns a status and, when
 * the caller passes an hd_error, fills it with a message that can be printed as it is (for
 * bad input it names the key or field, what was expected and what was given). */
#ifndef HOISTDYN_STATUS_H
#define HOISTDYN_STATUS_H

#include "hd_export.h"

typedef enum {
    HD_OK = 0,
    HD_EINPUT = 1,    /* bad scenario, bad option value: the caller's input is wrong */
    HD_ENUMERIC = 2,  /* Newton divergence, NaN, singular matrix: the computation failed */
    HD_ESYSTEM = 3,   /* out of memory, I/O error, missing plugin */
} hd_status;

typedef struct {
    hd_status status;
    char msg[1024];
} hd_error;

/* "ok", "bad input", "numerical failure", "system error" ("unknown status" otherwise). */
HD_API const char *hd_status_name(hd_status status);

#endif
