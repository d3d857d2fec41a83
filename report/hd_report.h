/* hd_report.h - one self-contained HTML page per folder (docs/report.md): a run folder
 * (`hoistdyn run`, optionally analysed), a sweep folder (`hoistdyn sweep`) or a study folder
 * (`hoistdyn study`, or any folder holding run or sweep folders). Figures are SVG written by
 * hd_chart.h; the analysis is computed in memory with the analysis library, as analyze does. */
#ifndef HD_REPORT_H
#define HD_REPORT_H

#include "hd_error.h"
#include "hd_strbuf.h"

typedef struct {
    int db;           /* scalogram power in dB relative to its largest value (1), else linear */
    double db_range;  /* dB shown below the largest value (40) */
    int modes;        /* natural frequencies along the trip, recomputed from run.json (1) */
} hd_report_opts;

void hd_report_default_opts(hd_report_opts *o);

typedef enum { HD_FOLDER_RUN, HD_FOLDER_SWEEP, HD_FOLDER_STUDY, HD_FOLDER_MODES, HD_FOLDER_UNKNOWN } hd_folder_kind;

/* What a folder holds: timeseries.csv is a run, sweep.csv a sweep, modes_along.csv the
 * resonance map of `modes --along`, study.json or subfolders that are runs or sweeps a
 * study. */
hd_folder_kind hd_report_kind(const char *dir);
const char *hd_report_kind_name(hd_folder_kind k);

/* The page for dir, appended to b. HD_EINPUT when dir is none of the kinds or its files are
 * malformed (the message names the file). */
hd_status hd_report_build(const char *dir, const hd_report_opts *o, hd_strbuf *b, hd_error *err);

#endif
