/* lumped.h - an explicit lumped-mass code of the whole planar hoist loop, independent of
 * hoistdyn's assumed modes (docs/benchmarks.md): the four rope sections as chains of point
 * masses that move with the rope material (nodes are inserted where material comes off the
 * drum or the pulley and removed where it goes onto them), the conveyances on their guides,
 * the pulley with its damping cylinder, the drum's motion and runout, central differences
 * at the stability limit. It reads the same hd_scenario and produces hoistdyn's channels
 * with the same names, meanings, signs and output sampling (docs/model.md). */
#ifndef LUMPED_H
#define LUMPED_H

#include "hd_scenario.h"

/* The string law of a rope segment. MODEL is the continuum hoistdyn discretises
 * (eps = u_x + y_x^2 / 2, lateral force (T + EA eps) y_x); EXACT is the geometrically exact
 * planar string (tension EA (stretch - 1) along the deformed segment), whose lateral force is
 * (T + EA eps) y_x / (1 + eps_total): T / (1 + T / EA) where the model has T. */
typedef enum { LUMPED_LAW_MODEL = 0, LUMPED_LAW_EXACT = 1 } lumped_law;

typedef struct {
    double dx;        /* material spacing of the nodes [m], 0 < dx <= 10 */
    double cfl;       /* step = cfl * dx / sqrt(EA / rho), rounded down to divide the output
                         interval; 1 is the central-difference limit of the uniform chain */
    lumped_law law;
    int frozen;       /* lengths frozen at t = 0, no drum motion and no runout (validation) */
    double f_u_c1;    /* constant force on C1 from t = 0, upwards [N] (validation) */
    double f_y_c1;    /* constant lateral force on C1 from t = 0 [N] (validation) */
    double t_end;     /* > 0: stop early; 0: trip + motion.t_after */
} lumped_opts;

void lumped_default_opts(lumped_opts *o);

/* The law matching hoistdyn's numerics.lateral_tension: EXACT for "stretched" (T / (1 + eps),
 * docs/model.md), MODEL for the default "unstretched". */
lumped_law lumped_law_of(const hd_scenario *sc);

enum { LUMPED_MAX_CH = 8 };

typedef struct {
    int n_ch, n_samples;
    const char *name[LUMPED_MAX_CH];   /* hoistdyn's channel names, "t" first */
    double *series;                     /* n_samples x n_ch, samples at k / output.rate */
    double h;                           /* step used */
    long steps, inserted, removed;      /* steps taken, nodes inserted and removed */
    int max_nodes;                      /* largest number of moving nodes at one time */
    double cpu_s, wall_s;               /* of the time loop */
} lumped_result;

/* Runs the scenario. HD_EINPUT for bad options (message naming the option), HD_ENUMERIC with
 * the time and the state when the solution stops being finite, HD_ESYSTEM out of memory. */
hd_status lumped_run(const hd_scenario *sc, const lumped_opts *o, lumped_result *res, hd_error *err);
void lumped_result_free(lumped_result *res);

/* Column of a channel in res, or -1. */
int lumped_find(const lumped_result *res, const char *name);

#endif
