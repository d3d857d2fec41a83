/* hd_rundir.h - the contents of a run folder written by `hoistdyn run`: timeseries.csv
 * (required), fields.csv (optional: `run --no-fields` skips it) and run.json (optional: the
 * effective scenario, from which the drum radius and the speed for the excitation frequency
 * are taken; without it the scenario defaults are assumed). */
#ifndef HD_RUNDIR_H
#define HD_RUNDIR_H

#include "hd_csv.h"
#include "hd_stats.h"

typedef struct {
    hd_csv series;          /* timeseries.csv */
    hd_csv fields;          /* fields.csv; nrow = 0 when absent */
    int has_fields;
    int has_record;         /* run.json was read */
    int tensioned;          /* run.json's variant, else whether P_U_dyn exists */
    double v_max, R_d;      /* from run.json's scenario, else the defaults */
    double t0, dt;          /* uniform sampling of the time series */
} hd_rundir;

/* Reads the folder. A missing folder or timeseries.csv, a time series without a "t" column or
 * not uniformly sampled is HD_EINPUT; an unreadable fields.csv or run.json that exists too. */
hd_status hd_rundir_load(const char *dir, hd_rundir *r, hd_error *err);
void hd_rundir_free(hd_rundir *r);

/* The excitation frequency at constant speed, v / (2 pi R_d), with v the largest |v| of the
 * time series (v_max when there is no v column). */
double hd_rundir_excitation_freq(const hd_rundir *r);

/* A view of the u columns of fields.csv (S{k}_u_{xi}, k = 1..4, those present). */
hd_status hd_field_view_from_csv(const hd_csv *t, hd_field_view *v, hd_error *err);

/* t0 and dt of the time column t[0], t[stride], ...; HD_EINPUT when the steps differ by more
 * than 1e-6 of dt (plus the 1e-6 s of the CSV's six decimals). */
hd_status hd_uniform_sampling(const double *t, int n, int stride, double *t0, double *dt, hd_error *err);

#endif
