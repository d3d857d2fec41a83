/* bench_json.h - the benchmarks' tables as JSON, so that a later change can be compared with
 * them: one document per benchmark with the machine it ran on (CPU model and count from
 * /proc/cpuinfo, memory, kernel, load average at the start, compiler, build type, the
 * commit if the sources are a git checkout, date) and named tables of rows (cJSON objects).
 * Files go to benchmarks/results/<benchmark>.json unless the program is told otherwise, and
 * are written under a temporary name and renamed into place. */
#ifndef BENCH_JSON_H
#define BENCH_JSON_H

#include <cjson/cJSON.h>

/* A new document {"benchmark": name, "about": about, "machine": {...}, "tables": {}}.
 * NULL when out of memory. */
cJSON *bench_json_new(const char *name, const char *about);

/* The machine description alone (what bench_json_new puts under "machine"). */
cJSON *bench_json_machine(void);

/* Adds the table `name` ({"about": about, "rows": []}) and returns its rows array, to which
 * the caller appends objects (cJSON_CreateObject + cJSON_AddNumberToObject ...). */
cJSON *bench_json_table(cJSON *doc, const char *name, const char *about);

/* Appends a row object to rows and returns it. */
cJSON *bench_json_row(cJSON *rows);

/* Writes doc into dir/<benchmark>.json (dir created if missing; NULL: $HD_BENCH_RESULTS, or
 * benchmarks/results under the current directory when that is not set).
 * Returns 0, or -1 after printing why to stderr. Does not free doc. */
int bench_json_write(const cJSON *doc, const char *dir);

#endif
