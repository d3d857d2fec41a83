/* lumped_mesh.c - the moving mesh of the lumped-mass loop: nodes are material points, so as
 * the trip proceeds material leaves a section at one reeling end (section 1 onto the drum,
 * section 3 round the pulley) and enters at the other (4 off the drum, 2 off the pulley).
 * The node next to the reeling end is removed when its segment to the end becomes shorter
 * than dx, and a node is inserted when that segment reaches 2 dx. Keeping the end segment in
 * [dx, 2 dx) keeps the explicit step at the limit of the uniform chain (dx / c); removal
 * changes no surviving state; an inserted node takes the state of the material passing
 * through the reeling end, interpolated to second order (docs/benchmarks.md). */
#include <math.h>
#include <stdlib.h>

#include "lumped_state.h"

int lm_mesh_alloc(lm_loop *m)
{
    for (int k = 0; k < 4; k++) {
        lm_sec *s = &m->sec[k];
        if (!s->present) continue;
        s->cap = (int)(m->loop / m->o.dx) + 4;   /* no section is longer than the loop */
        size_t n = (size_t)s->cap;
        s->u = calloc(n, sizeof(double)), s->y = calloc(n, sizeof(double));
        s->vu = calloc(n, sizeof(double)), s->vy = calloc(n, sizeof(double));
        s->N = calloc(n, sizeof(double)), s->S = calloc(n, sizeof(double));
        if (!s->u || !s->y || !s->vu || !s->vy || !s->N || !s->S) return -1;
    }
    return 0;
}

void lm_mesh_free(lm_loop *m)
{
    for (int k = 0; k < 4; k++) {
        lm_sec *s = &m->sec[k];
        free(s->u), free(s->y), free(s->vu), free(s->vy), free(s->N), free(s->S);
        s->u = s->y = s->vu = s->vy = s->N = s->S = NULL;
    }
}

void lm_mesh_place(lm_sec *s, double dx)
{
    s->K = (int)floor(s->l / dx) - 1;
    while (s->l - s->K * dx >= 2 * dx) s->K++;
    while (s->K > 1 && s->l - s->K * dx < dx) s->K--;
}

/* Value at x of the parabola through (0, f0), (x1, f1), (x2, f2); its slope at 0 in *d0. */
static double parabola(double f0, double f1, double f2, double x1, double x2, double x, double *d0)
{
    double L0 = (x - x1) * (x - x2) / (x1 * x2);
    double L1 = x * (x - x2) / (x1 * (x1 - x2));
    double L2 = x * (x - x1) / (x2 * (x2 - x1));
    if (d0) *d0 = -f0 * (x1 + x2) / (x1 * x2) - f1 * x2 / (x1 * (x1 - x2)) - f2 * x1 / (x2 * (x2 - x1));
    return f0 * L0 + f1 * L1 + f2 * L2;
}

/* New node K + 1 between node K (at x1 = d_b) and the reeling end: the material there
 * carries the end's displacement plus the field's slope, and its velocity is the material
 * derivative of the end's motion, w = de/dt + v du/dx. */
static void insert(lm_sec *s, double dx)
{
    int K = s->K;
    double x1 = s->l - K * dx, x2 = x1 + dx, x = x1 - dx;
    double su, sy;
    double un = parabola(s->ub, s->u[K], s->u[K - 1], x1, x2, x, &su);
    double yn = parabola(s->yb, s->y[K], s->y[K - 1], x1, x2, x, &sy);
    double wu = s->wub + s->v * su, wy = s->wyb + s->v * sy;
    s->vu[K + 1] = parabola(wu, s->vu[K], s->vu[K - 1], x1, x2, x, NULL);
    s->vy[K + 1] = parabola(wy, s->vy[K], s->vy[K - 1], x1, x2, x, NULL);
    s->u[K + 1] = un, s->y[K + 1] = yn;
    s->K = K + 1;
}

void lm_mesh_update(lm_loop *m)
{
    const double dx = m->o.dx;
    for (int k = 0; k < 4; k++) {
        lm_sec *s = &m->sec[k];
        if (!s->present) continue;
        while (s->K > 2 && s->l - s->K * dx < dx) s->K--, m->removed++;
        while (s->K + 3 < s->cap && s->l - s->K * dx >= 2 * dx) insert(s, dx), m->inserted++;
    }
}
