#include "hd_stats.h"

#include <math.h>
#include <string.h>

int hd_loop_side(int slot) { return slot == 0 || slot == 1 ? HD_SIDE_LEFT : HD_SIDE_RIGHT; }

double hd_loop_position(int slot, int j, int points)
{
    double xi = (double)j / (points - 1);
    int lifting = slot == 0 || slot == 3;
    return lifting ? 0.5 * xi : 1.0 - 0.5 * xi;
}

int hd_loop_bin(double pos, int nbins)
{
    int b = (int)floor(pos * nbins);
    if (b < 0) b = 0;
    if (b >= nbins) b = nbins - 1;
    return b;
}

/* order within a side: lifting rope first, then compensating */
static const int side_slots[2][2] = {{0, 1}, {3, 2}};

void hd_envelope_at(const hd_field_view *f, int k, hd_side_max out[2])
{
    for (int side = 0; side < 2; side++) {
        hd_side_max m = {0, NAN, -1, -1};
        for (int q = 0; q < 2; q++) {
            int s = side_slots[side][q];
            if (!f->u[s]) continue;
            const double *row = f->u[s] + (long)k * f->stride;
            for (int j = 0; j < f->points; j++) {
                double a = fabs(row[j]);
                if (m.slot < 0 || a > m.amp) m.amp = a, m.slot = s, m.j = j;
            }
        }
        if (m.slot >= 0) m.pos = hd_loop_position(m.slot, m.j, f->points);
        out[side] = m;
    }
}

hd_status hd_dangerous_sections(const hd_field_view *f, int nbins, long *count_left, long *count_right,
                                hd_error *err)
{
    if (nbins < 1) return hd_error_set(err, HD_EINPUT, "dangerous sections: need at least one bin, got %d", nbins);
    if (f->points < 2) return hd_error_set(err, HD_EINPUT, "dangerous sections: need at least 2 grid points per section");
    memset(count_left, 0, (size_t)nbins * sizeof *count_left);
    memset(count_right, 0, (size_t)nbins * sizeof *count_right);
    long *count[2] = {count_left, count_right};
    for (int k = 0; k < f->n_t; k++) {
        hd_side_max m[2];
        hd_envelope_at(f, k, m);
        for (int side = 0; side < 2; side++)
            if (m[side].slot >= 0) count[side][hd_loop_bin(m[side].pos, nbins)]++;
    }
    return HD_OK;
}

void hd_qs_compute(const hd_field_view *f, int n_bodies, const double *const *body, hd_qs *out)
{
    /* two passes (mean, then squared deviations) rather than sum and sum of squares: the
     * values are small vibrations on a possible offset, where the one-pass formula cancels */
    double sum = 0, q = 0;
    long n = 0;
    int npts = n_bodies;
    for (int s = 0; s < 4; s++) {
        if (!f->u[s]) continue;
        npts += f->points;
        for (int k = 0; k < f->n_t; k++)
            for (int j = 0; j < f->points; j++) {
                double v = hd_field_u(f, s, k, j);
                sum += v, q += v * v, n++;
            }
    }
    for (int b = 0; b < n_bodies; b++)
        for (int k = 0; k < f->n_t; k++) sum += body[b][k], q += body[b][k] * body[b][k], n++;
    double mean = n ? sum / n : 0, dev = 0;
    for (int s = 0; s < 4; s++) {
        if (!f->u[s]) continue;
        for (int k = 0; k < f->n_t; k++)
            for (int j = 0; j < f->points; j++) {
                double d = hd_field_u(f, s, k, j) - mean;
                dev += d * d;
            }
    }
    for (int b = 0; b < n_bodies; b++)
        for (int k = 0; k < f->n_t; k++) dev += (body[b][k] - mean) * (body[b][k] - mean);
    out->Q_total = q;
    out->S_total = n > 1 ? sqrt(dev / (n - 1)) : 0;
    out->mean = mean;
    out->rms = n ? sqrt(q / n) : 0;
    out->n_values = n;
    out->n_points = npts;
}
