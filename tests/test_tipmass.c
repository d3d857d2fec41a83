/* A single rod fixed at the top with a tip mass (a test-only model through the library API)
 * against the roots of beta tan(beta) = rho l / m (tests/ref). The tolerance is the README's
 * "first two within 0.0001 %" with a small margin: a 0.01 % change of the density or of EA
 * (5e-5 in frequency) fails it. */
#include <stdio.h>

#include "fixtures.h"
#include "hd_modes.h"
#include "hd_ref.h"
#include "test_util.h"

#define TOL 1.5e-6

int main(void)
{
    const double ratios[] = {0.1, 1.0, 10.0};
    for (size_t i = 0; i < 3; i++) {
        fx_hanging fx = {.l = 500, .rho = 38.24, .EA = 7.383e8, .k = 1e5, .g = 9.81};
        fx.m = fx.rho * fx.l / ratios[i];
        fx.T_tip = fx.m * fx.g;
        hd_error err;
        REQUIRE_OK(fx_hanging_build(&fx, 8, 8, 1, &err), err);
        hd_frame fr;
        fx.model.kinematics(fx.model.kin_ctx, 0, &fr);
        hd_modes md;
        REQUIRE_OK(hd_modes_compute(&fx.model, &fr, 0, &md, &err), err);
        double beta[2], c = sqrt(fx.EA / fx.rho);
        hd_ref_tipmass_roots(ratios[i], 2, beta);
        for (int k = 0; k < 2; k++) {
            double exact = beta[k] * c / (2 * M_PI * fx.l), f = md.f[HD_FIELD_U][k];
            CHECK(tu_rel(f, exact) < TOL, "rho l / m = %4.1f: f%d = %.7f Hz, exact %.7f (beta = %.6f), error %.5f %%",
                  ratios[i], k + 1, f, exact, beta[k], 100 * tu_rel(f, exact));
        }
        hd_modes_free(&md);
        hd_model_free(&fx.model);
    }
    return tu_finish();
}
