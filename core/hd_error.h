/* hd_error.h - error reporting for the hoistdyn library.
 *
 * Library functions never exit or abort on bad input: they return a status code and, when
 * the caller passes an hd_error, fill it with a message the caller can print as is. */
#ifndef HD_ERROR_H
#define HD_ERROR_H

#include <stdarg.h>
#include <stddef.h>

/* hd_status, hd_error and hd_status_name are public (include/hoistdyn/hd_status.h). */
#include "hoistdyn/hd_status.h"

/* Records a formatted message (printf style) and returns status. err may be NULL. */
hd_status hd_error_set(hd_error *err, hd_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Appends printf-style text to the NUL-terminated string in buf (of size bytes), cutting it
 * at the end of buf; for building messages piece by piece. */
void hd_strappend(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* A copy of s that is safe to print inside a message: control characters (newlines, escape
 * sequences, DEL) are written as \n, \t, \xNN (UTF-8 text is kept), and text past 200 bytes
 * is cut with "...", so a hostile argument cannot forge or garble lines of output. The copy
 * is in one of 8 rotating thread-local buffers: use it in the same message, not later. */
const char *hd_q(const char *s);

#endif
