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
