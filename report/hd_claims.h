/* hd_claims.h - the paper's claims checked against a study folder written by
 * `hoistdyn study paper`: for each claim the statement, the measured numbers and a verdict
 * computed from them by a fixed rule. docs/studies.md gives every rule; the rule's text is
 * also stored with the verdict. */
#ifndef HD_CLAIMS_H
#define HD_CLAIMS_H

#include <cJSON.h>

#include "hd_error.h"

typedef enum { HD_HOLDS, HD_HOLDS_IF, HD_FAILS, HD_NOT_EVALUATED } hd_verdict;

const char *hd_verdict_name(hd_verdict v);   /* "holds", "holds with a condition", ... */

/* Evaluates every claim from the files under dir (study.json, the runs' analysis.json,
 * dangerous_sections.csv and timeseries.csv, the sweeps' sweep.csv, modes_along.csv).
 * Returns the claims document ({"claims": [...]}), or NULL with err set when study.json is
 * missing or malformed. A claim whose data are missing is "not evaluated", saying what is
 * missing. */
cJSON *hd_claims_evaluate(const char *dir, hd_error *err);

/* The same document as CSV rows (id,study,verdict,measured,condition,statement,rule). Returns
 * a malloc'ed string. */
char *hd_claims_csv(const cJSON *doc);

#endif
