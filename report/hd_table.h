/* hd_table.h - a numeric CSV table in which empty cells are allowed (NaN): sweep.csv leaves a
 * cell empty where a column does not apply, and the report reads it. The text columns of
 * sweep.csv ("status", "error"; quoted cells may hold commas) read as NaN; any other text
 * cell is refused, naming the line and the column. */
#ifndef HD_TABLE_H
#define HD_TABLE_H

#include "hd_csv.h"

hd_status hd_table_read(const char *path, hd_csv *t, hd_error *err);

/* The column's values copied out (nrow of them), or NULL when the column is absent. */
double *hd_table_column(const hd_csv *t, const char *name);

/* The swept values of a sweep.csv: the column "value" (older files), else the column after
 * "run" (named by the key). *name gets the column's name. NULL when there is neither. */
double *hd_table_sweep_values(const hd_csv *t, const char **name);

#endif
