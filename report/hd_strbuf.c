/* hd_strbuf.c - growable text buffer. */
#include "hd_strbuf.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int reserve(hd_strbuf *b, size_t extra)
{
    if (b->failed) return -1;
    if (b->len + extra + 1 <= b->cap) return 0;
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->len + extra + 1) cap *= 2;
    char *s = realloc(b->s, cap);
    if (!s) {
        b->failed = 1;
        return -1;
    }
    b->s = s, b->cap = cap;
    return 0;
}

void hd_sb_printf(hd_strbuf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0 || reserve(b, (size_t)n)) return;
    va_start(ap, fmt);
    vsnprintf(b->s + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void hd_sb_puts(hd_strbuf *b, const char *text)
{
    size_t n = strlen(text);
    if (reserve(b, n)) return;
    memcpy(b->s + b->len, text, n + 1);
    b->len += n;
}

void hd_sb_escape(hd_strbuf *b, const char *text)
{
    for (const char *p = text; *p; p++) {
        switch (*p) {
        case '&': hd_sb_puts(b, "&amp;"); break;
        case '<': hd_sb_puts(b, "&lt;"); break;
        case '>': hd_sb_puts(b, "&gt;"); break;
        case '"': hd_sb_puts(b, "&quot;"); break;
        case '\'': hd_sb_puts(b, "&#39;"); break;
        default: {
            char c[2] = {*p, 0};
            hd_sb_puts(b, c);
        }
        }
    }
}

void hd_sb_free(hd_strbuf *b)
{
    free(b->s);
    memset(b, 0, sizeof *b);
}
