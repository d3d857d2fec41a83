/* A step that cannot converge is retried with smaller steps, and when that fails too the
 * integrator reports the time, the reason and the state, and leaves its state unchanged. */
#include <stdio.h>
#include <string.h>

#include "hd_hoist.h"
#include "hd_integrator.h"
#include "hd_run.h"
#include "test_util.h"

int main(void)
{
    hd_scenario sc;
    hd_scenario_default(&sc);
    hd_hoist h;
    hd_error err = {0};
    REQUIRE_OK(hd_hoist_build(&h, &sc, 1, &err), err);
    hd_integrator it;
    hd_integrator_params p;
    hd_run_integrator_params(&h, &p);
    REQUIRE_OK(hd_integrator_init(&it, &h.model, &p, &err), err);
    REQUIRE_OK(hd_integrator_start(&it, 0, NULL, NULL, &err), err);
    for (int k = 0; k < 100; k++) REQUIRE_OK(hd_integrator_advance(&it, 2e-3, &err), err);
    /* an impossible tolerance: no step can be accepted */
    it.p.newton_tol = 1e-30;
    double t_before = it.t, q_before = it.q[0];
    hd_status st = hd_integrator_advance(&it, 2e-3, &err);
    CHECK(st == HD_ENUMERIC, "unreachable tolerance: the step fails (status %d)", st);
    CHECK(strstr(err.msg, "t = 0.200000 s") != NULL, "the message gives the time: %.120s...", err.msg);
    CHECK(strstr(err.msg, "Newton did not converge") != NULL, "and the reason");
    CHECK(strstr(err.msg, "lift_left max|q_u|") != NULL && strstr(err.msg, "C1_U =") != NULL, "and the state");
    CHECK(it.stats.retries == 3, "it was retried with h/2, h/4, h/8 first (%ld retries)", it.stats.retries);
    CHECK(it.t == t_before && it.q[0] == q_before, "the failed step left the state unchanged");
    /* back to a sane tolerance, the run goes on */
    it.p.newton_tol = sc.newton_tol;
    CHECK(hd_integrator_advance(&it, 2e-3, &err) == HD_OK, "with the tolerance restored the run continues");
    hd_integrator_free(&it);
    hd_hoist_free(&h);
    return tu_finish();
}
