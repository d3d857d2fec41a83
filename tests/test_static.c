/* Static state: with no motion and no excitation the hoist stays at rest, and the static
 * elongation of each section matches the closed form (m g l + rho g l^2 / 2) / EA of a
 * hanging rope with tip mass m (MODEL.md 11). */
#include <stdio.h>

#include "hd_hoist.h"
#include "hd_integrator.h"
#include "hd_run.h"
#include "test_util.h"

static double max_abs(const double *x, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        if (fabs(x[i]) > m) m = fabs(x[i]);
    return m;
}

int main(void)
{
    hd_scenario sc;
    hd_scenario_default(&sc);
    sc.runout_u = sc.runout_y = 0;
    hd_hoist h;
    hd_error err;
    REQUIRE_OK(hd_hoist_build(&h, &sc, 1, &err), err);
    const double g = sc.g, rho = h.rho, EA = h.EA, Tp = 0.5 * (sc.m_p * g + sc.F_T);

    /* the pre-stress balances every body */
    double l[4];
    hd_hoist_lengths(&h, 0, l);
    CHECK(tu_rel(hd_hoist_static_tension(&h, HD_S1, 0, 1) - hd_hoist_static_tension(&h, HD_S2, 0, 1), sc.m_c1 * g) < 1e-12,
          "C1: lifting minus compensating tension = m_c1 g");
    CHECK(tu_rel(hd_hoist_static_tension(&h, HD_S2, 0, 0) + hd_hoist_static_tension(&h, HD_S3, 0, 0), sc.m_p * g + sc.F_T) < 1e-12,
          "pulley: both branches carry m_p g + F_T");

    /* closed form per section, at three times of the trip: each is a rope hanging from its
     * upper end with the load below it lumped into a tip mass */
    const double times[3] = {0, 30, 70};
    for (int i = 0; i < 3; i++) {
        double e[4];
        hd_hoist_lengths(&h, times[i], l);
        hd_hoist_static_elongation(&h, times[i], e);
        double m_tip[4] = {sc.m_c1 + rho * l[1] + Tp / g, Tp / g, Tp / g, sc.m_c2 + rho * l[2] + Tp / g};
        for (int k = 0; k < 4; k++) {
            double closed = (m_tip[k] * g * l[k] + rho * g * l[k] * l[k] / 2) / EA;
            CHECK(tu_rel(e[k], closed) < 1e-12, "t = %2.0f s, section %d (l = %6.1f m): elongation %.6f m, closed form %.6f m",
                  times[i], k + 1, l[k], e[k], closed);
        }
        double ub[HD_B_COUNT];
        hd_hoist_static_bodies(&h, times[i], ub);
        CHECK(fabs(ub[HD_B_UC1] + e[0]) < 1e-15 && fabs(hd_hoist_static_u(&h, HD_S1, times[i], 1) - e[0]) < 1e-12,
              "t = %2.0f s: C1 sinks by the elongation of its lifting rope (%.6f m)", times[i], e[0]);
    }

    /* frozen configuration, no excitation: 10 s of integration leave everything at rest */
    h.frozen = 1;
    h.t_frozen = 0;
    hd_integrator it;
    hd_integrator_params p;
    hd_run_integrator_params(&h, &p);
    REQUIRE_OK(hd_integrator_init(&it, &h.model, &p, &err), err);
    REQUIRE_OK(hd_integrator_start(&it, 0, NULL, NULL, &err), err);
    double worst = 0, worst_lambda = 0;
    for (int k = 0; k < 5000; k++) {
        REQUIRE_OK(hd_integrator_advance(&it, 2e-3, &err), err);
        double a = max_abs(it.q, h.model.n_q), b = max_abs(it.lambda, h.model.n_con);
        if (a > worst) worst = a;
        if (b > worst_lambda) worst_lambda = b;
    }
    CHECK(worst < 1e-12, "at rest for 10 s: max |q| = %.3g m (below 1e-12 m)", worst);
    CHECK(worst_lambda < 1e-6, "no dynamic end forces: max |lambda| = %.3g N", worst_lambda);
    hd_integrator_free(&it);
    hd_hoist_free(&h);
    return tu_finish();
}
