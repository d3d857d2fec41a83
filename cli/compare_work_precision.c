/* The work-precision report of hoistdyn compare: error against CPU time per backend and
 * step, and the observed order of each backend (scripts/plot_work_precision.gp draws the
 * CSV as a log-log diagram). */
#include <math.h>

#include "compare.h"

/* least-squares slope of log e against log h over the levels with a positive error */
static double fitted_order(const level_result *r, int levels)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (int l = 0; l < levels; l++) {
        if (!(r[l].worst > 0)) continue;
        double x = log(r[l].h), y = log(r[l].worst);
        sx += x, sy += y, sxx += x * x, sxy += x * y, n++;
    }
    if (n < 2) return NAN;
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void compare_work_precision(FILE *out, FILE *csv, char specs[][128], int nb, int levels,
                            level_result res[][COMPARE_MAX_LEVELS])
{
    fprintf(out, "\nwork-precision: error = the largest relative L2 error over the channels");
    for (int c = 0; c < COMPARE_NCH; c++) fprintf(out, "%s%s", c ? ", " : " (", compare_channels[c]);
    fprintf(out, "); CPU time of the run without its set-up\n");
    fprintf(out, "  %-26s %10s %12s %10s %8s %8s\n", "backend", "h [s]", "error [%]", "CPU [s]", "iter/st", "order");
    for (int b = 0; b < nb; b++) {
        for (int l = 0; l < levels; l++) {
            const level_result *r = &res[b][l];
            double order = l > 0 ? log(res[b][l - 1].worst / r->worst) / log(res[b][l - 1].h / r->h) : NAN;
            fprintf(out, "  %-26s %10.4g %12.5f %10.3f %8.2f ", specs[b], r->h, 100 * r->worst, r->cpu, r->iterations);
            if (l > 0) fprintf(out, "%8.2f\n", order);
            else fprintf(out, "%8s\n", "");
        }
        fprintf(out, "  %-26s observed order %.2f (fit over %d steps)\n", "", fitted_order(res[b], levels), levels);
    }
    if (!csv) return;
    fprintf(csv, "backend,h_s,cpu_s,wall_s,iterations_per_step,error_max");
    for (int c = 0; c < COMPARE_NCH; c++) fprintf(csv, ",rel_l2_%s", compare_channels[c]);
    fprintf(csv, ",order_local,order_fit\n");
    for (int b = 0; b < nb; b++) {
        double fit = fitted_order(res[b], levels);
        for (int l = 0; l < levels; l++) {
            const level_result *r = &res[b][l];
            double order = l > 0 ? log(res[b][l - 1].worst / r->worst) / log(res[b][l - 1].h / r->h) : NAN;
            fprintf(csv, "\"%s\",%.6g,%.6g,%.6g,%.4g,%.6g", specs[b], r->h, r->cpu, r->wall, r->iterations, r->worst);
            for (int c = 0; c < COMPARE_NCH; c++) fprintf(csv, ",%.6g", r->l2[c]);
            fprintf(csv, ",%.4g,%.4g\n", order, fit);
        }
    }
}
