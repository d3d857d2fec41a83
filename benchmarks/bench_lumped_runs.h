/* bench_lumped_runs.h - what bench_lumped compares: a run of either method reduced to the
 * same channels at the same output samples, its CPU time, and the error measures. */
#ifndef BENCH_LUMPED_RUNS_H
#define BENCH_LUMPED_RUNS_H

#include "hd_scenario.h"
#include "lumped.h"

enum { BL_C1_U, BL_C2_U, BL_P_U, BL_C1_Y, BL_C2_Y, BL_NCH };
extern const char *const bl_channel[BL_NCH];   /* hoistdyn's names: C1_U_dyn ... C2_Y */

typedef struct {
    int n;                  /* samples at k / output.rate, k = 0 .. n - 1 */
    double dt;              /* output interval */
    double *x[BL_NCH];
    double h;               /* time step used */
    double cpu_s, wall_s;   /* of the time loop (process CPU: every thread counts) */
} bl_series;

void bl_free(bl_series *s);

/* Assumed modes through the library (hd_hoist_build + hd_run_trip[_until]): N_u, N_y, step h;
 * t_end 0 is the whole trip. Exits with status 1 on failure (a benchmark, not a tool). */
void bl_run_modes(const hd_scenario *sc, int N_u, int N_y, double h, double t_end, bl_series *out);

/* The same on the loop frozen at t = 0 with constant forces f_u (up) and f_y on C1 from t = 0. */
void bl_run_modes_frozen(const hd_scenario *sc, int N_u, int N_y, double h, double t_end, double f_u,
                         double f_y, bl_series *out);

/* The lumped-mass code with options o. */
void bl_run_lumped(const hd_scenario *sc, const lumped_opts *o, bl_series *out);

/* Relative L2 distance of channel c of a from ref over the samples with t0 <= t <= t1. */
double bl_rel_l2(const bl_series *a, const bl_series *ref, int c, double t0, double t1);

/* Richardson extrapolation of a method of order p from a fine and a coarse run (refinement
 * ratio r): fine + (fine - coarse) / (r^p - 1). CPU times are summed. */
void bl_richardson(const bl_series *fine, const bl_series *coarse, double r, double p, bl_series *out);

#endif
