/* hd_strbuf.h - a growable text buffer for building documents (SVG, HTML) in memory. Writing
 * never fails visibly: when memory runs out the buffer is marked failed, further appends are
 * ignored, and the caller checks hd_strbuf.failed once at the end. */
#ifndef HD_STRBUF_H
#define HD_STRBUF_H

#include <stddef.h>

typedef struct {
    char *s;       /* NUL-terminated text (NULL until the first append) */
    size_t len, cap;
    int failed;    /* an allocation failed: the text is incomplete */
} hd_strbuf;

void hd_sb_printf(hd_strbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void hd_sb_puts(hd_strbuf *b, const char *text);
/* Appends text with &, <, >, " and ' replaced by entities (SVG and HTML text, attributes). */
void hd_sb_escape(hd_strbuf *b, const char *text);
void hd_sb_free(hd_strbuf *b);

#endif
