#include "hd_error.h"

#include <stdio.h>
#include <string.h>

hd_status hd_error_set(hd_error *err, hd_status status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        err->status = status;
    }
    return status;
}

void hd_strappend(char *buf, size_t size, const char *fmt, ...)
{
    size_t len = strlen(buf);
    if (len + 1 >= size) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + len, size - len, fmt, ap);
    va_end(ap);
}

const char *hd_q(const char *s)
{
    enum { SLOTS = 8, SHOWN = 200 };
    static _Thread_local char buf[SLOTS][4 * SHOWN + 8];
    static _Thread_local int next;
    char *out = buf[next];
    next = (next + 1) % SLOTS;
    if (!s) s = "(null)";
    size_t o = 0, k = 0;
    for (; s[k] && k < SHOWN; k++) {
        unsigned char c = (unsigned char)s[k];
        if (c == '\n') out[o++] = '\\', out[o++] = 'n';
        else if (c == '\t') out[o++] = '\\', out[o++] = 't';
        else if (c < 0x20 || c == 0x7f) o += (size_t)sprintf(out + o, "\\x%02x", c);
        else out[o++] = (char)c;
    }
    if (s[k]) memcpy(out + o, "...", 3), o += 3;
    out[o] = 0;
    return out;
}
