/* hd_stats.h - vibration statistics of the rope fields (docs/analysis.md, the paper's
 * Figures 16, 17 and 20): the largest longitudinal amplitude along each side of the loop versus
 * time, the "dangerous section" histogram, and Q_total / S_total.
 *
 * The loop axis of one side (docs/analysis.md): 0 at the drum end of the lifting rope, 0.5 at the
 * conveyance, 1 at the pulley end of the compensating rope. The left side (C1) is sections 1
 * and 2, the right side (C2) sections 4 and 3. In the fields (hd_observe.h) every section's
 * xi runs from its reeling end to its conveyance: drum -> car for 1 and 4, pulley -> car for
 * 2 and 3. So grid point xi of a lifting section sits at 0.5 xi and of a compensating section
 * at 1 - 0.5 xi. The traditional variant has no sections 2 and 3; its axis stops at 0.5. */
#ifndef HD_STATS_H
#define HD_STATS_H

#include "hd_error.h"

enum { HD_SIDE_LEFT = 0, HD_SIDE_RIGHT = 1 };

/* A read-only view of the longitudinal fields, whatever holds them (a CSV table, a run result):
 * u of grid point j of section slot s (0..3 for sections 1..4) at time sample k is
 * u[s][k * stride + j], xi_j = j / (points - 1). u[s] is NULL for a section that is absent. */
typedef struct {
    int n_t, points, stride;
    const double *t;   /* time of sample k: t[k * t_stride] */
    int t_stride;
    const double *u[4];
} hd_field_view;

static inline double hd_field_u(const hd_field_view *f, int s, int k, int j)
{
    return f->u[s][(long)k * f->stride + j];
}

/* Side of a section slot and the loop-axis position of its grid point j. */
int hd_loop_side(int slot);
double hd_loop_position(int slot, int j, int points);

typedef struct {
    double amp;   /* largest |u| on the side [m] */
    double pos;   /* where, on the 0..1 axis */
    int slot, j;  /* section slot and grid point */
} hd_side_max;

/* Largest |u| on each side at time sample k (ties: the first in the order lifting rope drum ->
 * car, then compensating rope pulley -> car). A side with no section gets amp = 0, pos = NAN. */
void hd_envelope_at(const hd_field_view *f, int k, hd_side_max out[2]);

/* The histogram over nbins equal bins of [0, 1] of the position of the largest |u| of each side,
 * one count per time sample; bin b covers [b, b + 1) / nbins and the last bin includes 1.
 * count_left, count_right: nbins entries each, overwritten. the paper's 100 segments per rope
 * are nbins = 200. */
hd_status hd_dangerous_sections(const hd_field_view *f, int nbins, long *count_left, long *count_right,
                                hd_error *err);

/* Bin index of a position on the loop axis. */
int hd_loop_bin(double pos, int nbins);

typedef struct {
    double Q_total;   /* sum of u^2 over all observation values [m^2] */
    double S_total;   /* standard deviation of all observation values [m] (divisor n_values - 1) */
    double mean;      /* their mean [m] */
    double rms;       /* sqrt(Q_total / n_values) [m] */
    long n_values;    /* observation points x time samples */
    int n_points;     /* observation points (rope grid points + bodies) */
} hd_qs;

/* Q_total and S_total over every grid point of every section present and n_bodies body
 * channels, each body[b] holding f->n_t values at the field times; n_bodies may be 0. */
void hd_qs_compute(const hd_field_view *f, int n_bodies, const double *const *body, hd_qs *out);

#endif
