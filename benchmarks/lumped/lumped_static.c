/* lumped_static.c - the static start: at t = 0 the drum's lateral runout e_y(0) = A_y
 * deflects each side of the loop (lifting rope, conveyance on its guide, compensating rope
 * down to the pulley, where y = 0), as hoistdyn's initial state does (static, frozen lengths,
 * prescribed ends). The axial dynamic displacement starts at zero (e_u(0) = 0; the static
 * stretch is the reference). One tridiagonal solve per side with the law's lateral
 * stiffness; the coupling to the axial strain is of order y_x^2 (1e-11) and left out. */
#include <stdlib.h>

#include "lumped_state.h"

/* Lateral stiffness of segment k of a section: lateral tension at its midpoint / length. */
static double seg_stiffness(const lm_loop *m, const lm_sec *s, int k)
{
    double dx = m->o.dx, d = k < s->K ? dx : s->l - s->K * dx;
    double x = k < s->K ? s->l - (k + 0.5) * dx : 0.5 * d;
    return lm_lateral_tension(m, s->T0 + s->T1 * x / s->l) / d;
}

/* One side: lifting section a (drum end prescribed), the conveyance, then compensating
 * section b (pulley end prescribed) when present. Chain order from the drum. */
static int solve_side(lm_loop *m, lm_sec *a, lm_sec *b, double *car_y)
{
    int na = a->K + 2, nb = b ? b->K + 2 : 0, n = na + (nb ? nb - 1 : 0);
    double *ks = calloc((size_t)n, sizeof(double)), *y = calloc((size_t)n, sizeof(double));
    double *c = calloc((size_t)n, sizeof(double)), *d = calloc((size_t)n, sizeof(double));
    if (!ks || !y || !c || !d) return free(ks), free(y), free(c), free(d), -1;
    /* chain node j: a's node K+1-j for j < na (j = na - 1 is the conveyance), then b's
     * node j - na + 1; ks[j] joins chain nodes j and j + 1 */
    for (int j = 0; j < na - 1; j++) ks[j] = seg_stiffness(m, a, a->K - j);
    for (int j = na - 1; j < n - 1; j++) ks[j] = seg_stiffness(m, b, j - (na - 1));
    int last = b ? n - 2 : n - 1;   /* last unknown: b's end is prescribed (y = 0) */
    /* Thomas algorithm on -ks[j-1] y[j-1] + (ks[j-1] + ks[j] + k_node) y[j] - ks[j] y[j+1] = 0 */
    double prev_c = 0, prev_d = 0;
    for (int j = 1; j <= last; j++) {
        double diag = ks[j - 1] + (j < n - 1 ? ks[j] : 0) + (j == na - 1 ? m->sc.k_c : 0);
        double rhs = j == 1 ? ks[0] * a->yb : 0;
        double lo = j == 1 ? 0 : -ks[j - 1], up = j < last ? -ks[j] : 0;
        double den = diag - lo * prev_c;
        c[j] = up / den;
        d[j] = (rhs - lo * prev_d) / den;
        prev_c = c[j], prev_d = d[j];
    }
    y[last] = d[last];
    for (int j = last - 1; j >= 1; j--) y[j] = d[j] - c[j] * y[j + 1];
    for (int j = 1; j < na; j++) a->y[a->K + 1 - j] = y[j];
    if (b)
        for (int j = na; j <= last; j++) b->y[j - na + 1] = y[j];
    *car_y = y[na - 1];
    if (b) b->y[0] = *car_y;
    free(ks), free(y), free(c), free(d);
    return 0;
}

int lm_static_lateral(lm_loop *m)
{
    lm_sec *s = m->sec;
    if (solve_side(m, &s[LM_S1], m->tensioned ? &s[LM_S2] : NULL, &m->B[LM_YC1])) return -1;
    if (solve_side(m, &s[LM_S4], m->tensioned ? &s[LM_S3] : NULL, &m->B[LM_YC2])) return -1;
    return 0;
}
