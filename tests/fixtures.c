#include "fixtures.h"

#include <string.h>

static void hanging_kinematics(const void *ctx, double t, hd_frame *fr)
{
    const fx_hanging *fx = ctx;
    (void)t;
    memset(fr, 0, sizeof *fr);
    fr->sec[0].l = fx->l;
    fr->sec[0].T0 = fx->T_tip + fx->rho * fx->g * fx->l;
    fr->sec[0].T1 = -fx->rho * fx->g * fx->l;
    fr->body_m[fx->body_u] = fx->m;
    fr->body_m[fx->body_y] = fx->m;
}

hd_status fx_hanging_build(fx_hanging *fx, int N_u, int N_y, int with_slope, hd_error *err)
{
    hd_model *m = &fx->model;
    hd_model_init(m);
    int s = hd_model_add_section(m, "hanging", HD_BASIS_DRIVEN_FREE, HD_BASIS_DRIVEN_FREE, N_u, N_y,
                                 with_slope, fx->rho, fx->EA, 0, 0);
    fx->body_u = hd_model_add_body(m, "tip_U", 0, 0);
    fx->body_y = hd_model_add_body(m, "tip_Y", 0, fx->k);
    double one = 1, minus = -1;
    hd_model_add_constraint(m, "top_u", s, HD_FIELD_U, 0, 0, NULL, NULL);
    hd_model_add_constraint(m, "top_y", s, HD_FIELD_Y, 0, 0, NULL, NULL);
    hd_model_add_constraint(m, "tip_u", s, HD_FIELD_U, 1, 1, &fx->body_u, &one);
    hd_model_add_constraint(m, "tip_y", s, HD_FIELD_Y, 1, 1, &fx->body_y, &minus);
    hd_model_set_kinematics(m, hanging_kinematics, fx);
    return hd_model_finalize(m, err);
}

void fx_undamped_scenario(hd_scenario *sc)
{
    hd_scenario_default(sc);
    sc->runout_u = sc->runout_y = 0;
    sc->c_u = sc->c_y = sc->c_c = sc->c_p = 0;
}

double fx_time_at_l1(const hd_hoist *h, double l1)
{
    double a = 0, b = hd_hoist_trip_time(h), want = h->sc.l1_initial - l1;
    for (int it = 0; it < 200 && b - a > 1e-12; it++) {
        double m = 0.5 * (a + b), s;
        hd_profile_eval(&h->prof, m, &s, NULL, NULL);
        if (s < want) a = m;
        else b = m;
    }
    return 0.5 * (a + b);
}
