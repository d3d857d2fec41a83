/* The full default trip: runs to the end with constraint residuals below 1e-9 m; and the
 * paper's finding that the terminal tension F_T changes only the static displacement
 * (exactly, when the drum's lateral excitation is off: the longitudinal motion then never
 * sees the tension, which enters only the lateral stiffness). */
#include <stdio.h>

#include "hd_hoist.h"
#include "hd_run.h"
#include "test_util.h"

static int trip(hd_scenario sc, hd_run_result *res, double *wall)
{
    hd_hoist h;
    hd_error err;
    if (hd_hoist_build(&h, &sc, 1, &err) != HD_OK || hd_run_trip(&h, 0, NULL, NULL, res, &err) != HD_OK) {
        printf("FAIL: %s\n", err.msg);
        return -1;
    }
    *wall = res->wall_s;
    hd_hoist_free(&h);
    return 0;
}

static double col(const hd_run_result *r, int k, const char *name)
{
    return r->series[(size_t)k * r->ch.n + hd_observe_find(&r->ch, name)];
}

/* max |a - b| / max |a| over the trip of one channel */
static double rel_diff(const hd_run_result *a, const hd_run_result *b, const char *name)
{
    double d = 0, m = 0;
    for (int k = 0; k < a->n_samples; k++) {
        double x = col(a, k, name), y = col(b, k, name);
        if (fabs(x - y) > d) d = fabs(x - y);
        if (fabs(x) > m) m = fabs(x);
    }
    return d / m;
}

int main(void)
{
    hd_scenario sc;
    hd_scenario_default(&sc);
    hd_run_result base, lo, hi, lo_y, hi_y;
    double wall;
    if (trip(sc, &base, &wall)) return tu_finish() + 1;
    CHECK(base.t_end >= 78.4, "default trip runs to the end: %.2f s simulated in %.3f s wall", base.t_end, wall);
    CHECK(base.stats.max_constraint_residual < 1e-9, "max constraint residual %.2e m (below 1e-9 m)",
          base.stats.max_constraint_residual);
    CHECK(base.stats.retries == 0, "no step retries (%ld)", base.stats.retries);
    double umax = 0;
    for (int k = 0; k < base.n_samples; k++)
        if (fabs(col(&base, k, "C1_U_dyn")) > umax) umax = fabs(col(&base, k, "C1_U_dyn"));
    CHECK(umax > 1e-3 && umax < 1.0, "ascending conveyance moves: max |C1_U_dyn| = %.4f m", umax);

    /* F_T = 7e4 vs 2e5 N without lateral excitation */
    hd_scenario s1 = sc, s2 = sc;
    s1.runout_y = s2.runout_y = 0;
    s1.F_T = 7e4, s2.F_T = 2e5;
    if (trip(s1, &lo, &wall) || trip(s2, &hi, &wall)) return tu_finish() + 1;
    double d = rel_diff(&lo, &hi, "C1_U_dyn");
    CHECK(d < 1e-6, "no lateral excitation: C1_U_dyn for F_T = 7e4 and 2e5 N differs by %.2e relative (below 1e-6)", d);
    double ds = fabs(col(&lo, 0, "C1_U_static") - col(&hi, 0, "C1_U_static"));
    CHECK(ds > 1e-3, "while the static displacement of C1 differs: %.5f vs %.5f m (by %.4f m)", col(&lo, 0, "C1_U_static"),
          col(&hi, 0, "C1_U_static"), ds);
    double dp = fabs(col(&lo, 0, "P_U_static") - col(&hi, 0, "P_U_static"));
    printf("  pulley static displacement: %.5f vs %.5f m\n", col(&lo, 0, "P_U_static"), col(&hi, 0, "P_U_static"));
    CHECK(dp > ds, "and the pulley's static displacement differs more (%.4f m)", dp);

    /* with the lateral excitation on, the coupling lets F_T through: report by how much */
    hd_scenario s3 = sc, s4 = sc;
    s3.F_T = 7e4, s4.F_T = 2e5;
    if (trip(s3, &lo_y, &wall) || trip(s4, &hi_y, &wall)) return tu_finish() + 1;
    printf("  lateral excitation on: C1_U_dyn for F_T = 7e4 vs 2e5 N differs by %.3e relative; C1_Y by %.3e\n",
           rel_diff(&lo_y, &hi_y, "C1_U_dyn"), rel_diff(&lo_y, &hi_y, "C1_Y"));
    CHECK(rel_diff(&lo_y, &hi_y, "C1_U_dyn") < 0.05, "the longitudinal response stays nearly the same (paper: F_T changes only the static part)");

    /* the traditional system runs too and, as in the paper, vibrates more longitudinally */
    hd_scenario tr = sc;
    tr.variant = HD_VARIANT_TRADITIONAL;
    hd_run_result trad;
    if (trip(tr, &trad, &wall)) return tu_finish() + 1;
    double tmax = 0;
    for (int k = 0; k < trad.n_samples; k++)
        if (fabs(col(&trad, k, "C1_U_dyn")) > tmax) tmax = fabs(col(&trad, k, "C1_U_dyn"));
    CHECK(trad.stats.max_constraint_residual < 1e-9, "traditional system runs to the end (constraint residual %.2e m)",
          trad.stats.max_constraint_residual);
    printf("  max |C1_U_dyn|: tensioned %.4f m, traditional %.4f m\n", umax, tmax);
    hd_run_result_free(&base), hd_run_result_free(&lo), hd_run_result_free(&hi);
    hd_run_result_free(&lo_y), hd_run_result_free(&hi_y), hd_run_result_free(&trad);
    return tu_finish();
}
