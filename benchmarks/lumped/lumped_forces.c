/* lumped_forces.c - the force of every rope segment from its two nodes, for the two string
 * laws (lumped.h). Segment k joins node k (conveyance side) and node k + 1; N[k] is its
 * dynamic axial force (pulls node k + 1 towards +x and node k towards -x), S[k] its lateral
 * force on node k + 1 (minus that on node k). The static tension T of the segment is taken
 * at its midpoint; with gravity, T's gradient balances the weight of every node exactly, so
 * both leave the dynamic equations, as in hoistdyn (docs/model.md). */
#include <math.h>

#include "lumped_state.h"

double lm_lateral_tension(const lm_loop *m, double T)
{
    return m->o.law == LUMPED_LAW_EXACT ? T / (1 + T / m->EA) : T;
}

/* Moderate rotations, hoistdyn's strain: eps = du/d + (dy/d)^2 / 2, forces from the energy
 * d (EA eps^2 / 2 + T (dy/d)^2 / 2). */
static inline void seg_model(double EA, double T, double du, double dy, double id, double *N, double *S)
{
    double g = dy * id, e = du * id + 0.5 * g * g, n = EA * e;
    *N = n;
    *S = (T + n) * g;
}

/* Geometrically exact: the segment's deformed length from its static stretch 1 + T / EA and
 * the dynamic displacements; tension EA (stretch - 1) along it. */
static inline void seg_exact(double EA, double T, double du, double dy, double id, double *N, double *S)
{
    double z = 1 + T / EA + du * id, g = dy * id, L = sqrt(z * z + g * g), n = EA * (L - 1);
    *N = n * z / L - T;
    *S = n * g / L;
}

void lm_forces(const lm_loop *m, lm_sec *s)
{
    const double EA = m->EA, dx = m->o.dx, id = 1 / dx;
    const int K = s->K;
    const double *u = s->u, *y = s->y;
    double *N = s->N, *S = s->S;
    /* T at the midpoint of segment k, x = l - (k + 1/2) dx, is Ta + Tb k */
    const double Ta = s->T0 + s->T1 * (s->l - 0.5 * dx) / s->l, Tb = -s->T1 * dx / s->l;
    if (m->o.law == LUMPED_LAW_EXACT)
        for (int k = 0; k < K; k++) seg_exact(EA, Ta + Tb * k, u[k] - u[k + 1], y[k] - y[k + 1], id, &N[k], &S[k]);
    else
        for (int k = 0; k < K; k++) seg_model(EA, Ta + Tb * k, u[k] - u[k + 1], y[k] - y[k + 1], id, &N[k], &S[k]);
    double db = s->l - K * dx, Tm = s->T0 + s->T1 * 0.5 * db / s->l;
    if (m->o.law == LUMPED_LAW_EXACT) seg_exact(EA, Tm, u[K] - u[K + 1], y[K] - y[K + 1], 1 / db, &N[K], &S[K]);
    else seg_model(EA, Tm, u[K] - u[K + 1], y[K] - y[K + 1], 1 / db, &N[K], &S[K]);
}
