#include "hd_csv.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void chomp(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r')) s[--n] = 0;
}

static int is_blank(const char *s)
{
    for (; *s; s++)
        if (*s != ' ' && *s != '\t') return 0;
    return 1;
}

/* Splits the header in place; returns the number of names or -1 when out of memory. */
static int split_header(hd_csv *t)
{
    int n = 1;
    for (const char *p = t->names_buf; *p; p++) n += *p == ',';
    t->name = malloc((size_t)n * sizeof *t->name);
    if (!t->name) return -1;
    char *p = t->names_buf;
    for (int k = 0; k < n; k++) {
        t->name[k] = p;
        char *c = strchr(p, ',');
        if (c) *c = 0, p = c + 1;
    }
    return n;
}

/* Parses one data line into row (ncol values); 0 on success, else the failing field's index + 1. */
static int parse_row(const char *line, int ncol, double *row)
{
    const char *p = line;
    for (int c = 0; c < ncol; c++) {
        char *end;
        row[c] = strtod(p, &end);
        if (end == p) return c + 1;
        while (*end == ' ' || *end == '\t') end++;
        if (c + 1 < ncol) {
            if (*end != ',') return c + 2;
            p = end + 1;
        } else if (*end) {
            return c + 2;
        }
    }
    return 0;
}

hd_status hd_csv_read(const char *path, hd_csv *t, hd_error *err)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) return hd_error_set(err, HD_EINPUT, "cannot read %s: %s", path, strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    hd_status st = HD_OK;
    long lineno = 1;
    if (getline(&line, &cap, f) < 0) {
        st = hd_error_set(err, HD_EINPUT, "%s: empty file (no header line)", path);
        goto done;
    }
    chomp(line);
    t->names_buf = strdup(line);
    if (!t->names_buf || (t->ncol = split_header(t)) < 0) {
        st = hd_error_set(err, HD_ESYSTEM, "%s: out of memory", path);
        goto done;
    }
    long rows_cap = 0;
    while (getline(&line, &cap, f) >= 0) {
        lineno++;
        chomp(line);
        if (is_blank(line)) continue;
        if (t->nrow == rows_cap) {
            /* grow geometrically: one realloc per doubling, not per row */
            long nc = rows_cap ? 2 * rows_cap : 1024;
            double *d = realloc(t->data, (size_t)nc * (size_t)t->ncol * sizeof(double));
            if (!d) {
                st = hd_error_set(err, HD_ESYSTEM, "%s: out of memory at line %ld", path, lineno);
                goto done;
            }
            t->data = d, rows_cap = nc;
        }
        int bad = parse_row(line, t->ncol, t->data + (size_t)t->nrow * (size_t)t->ncol);
        if (bad) {
            st = hd_error_set(err, HD_EINPUT, "%s:%ld: field %d is missing or not a number (%d columns expected)",
                              path, lineno, bad, t->ncol);
            goto done;
        }
        t->nrow++;
    }
    if (ferror(f)) st = hd_error_set(err, HD_ESYSTEM, "%s: read error: %s", path, strerror(errno));
done:
    free(line);
    fclose(f);
    if (st != HD_OK) hd_csv_free(t);
    return st;
}

void hd_csv_free(hd_csv *t)
{
    free(t->name);
    free(t->names_buf);
    free(t->data);
    memset(t, 0, sizeof *t);
}

int hd_csv_find(const hd_csv *t, const char *name)
{
    for (int k = 0; k < t->ncol; k++)
        if (strcmp(t->name[k], name) == 0) return k;
    return -1;
}
