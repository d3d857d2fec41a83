/* lumped_state.h - the state of the lumped-mass loop, shared by its parts: the moving mesh
 * (lumped_mesh.c), the segment forces (lumped_forces.c), the static start
 * (lumped_static.c) and the time loop with the bodies (lumped_run.c).
 *
 * A section is stored from its conveyance end: node 0 is the end tied to the conveyance (a
 * material point), nodes 1..K are material points dx apart, node K + 1 is the reeling end at
 * x = 0 (the drum or the pulley's tangent point, a fixed place the material passes through).
 * Node k > 0 sits at the unstretched coordinate x_k = l(t) - k dx, so the last segment, from
 * node K to the reeling end, is d_b = l - K dx long, kept in [dx, 2 dx) by inserting and
 * removing node K. u is the dynamic axial displacement along the section's +x (from the
 * reeling end to the conveyance), y the lateral one; both are measured from the static
 * state, as in hoistdyn (docs/model.md). Velocities of material points are material
 * derivatives, so the axially moving string needs no transport terms here. */
#ifndef LUMPED_STATE_H
#define LUMPED_STATE_H

#include "hd_profile.h"
#include "lumped.h"

enum { LM_S1, LM_S2, LM_S3, LM_S4 };                          /* sections, hoistdyn's slots */
enum { LM_UC1, LM_YC1, LM_UC2, LM_YC2, LM_UP, LM_TH, LM_NB };  /* bodies, hoistdyn's slots */

typedef struct {
    int present;
    int up;          /* 1 when +x points up (compensating 2, 3), 0 down (lifting 1, 4) */
    int car;         /* 0: C1, 1: C2 */
    int drum;        /* reeling end at the drum (1, 4), else at the pulley (2, 3) */
    double dl_ds;    /* dl/ds: -1 (1, 3) or +1 (2, 4) */
    int cap, K;      /* node capacity, moving nodes 1..K */
    double *u, *y, *vu, *vy;   /* nodes 0..K+1: displacements, velocities at half steps */
    double *N, *S;             /* segments 0..K: axial dynamic force, lateral force */
    double l, v, a;            /* length, dl/dt, d2l/dt2 at the current time */
    double T0, T1;             /* static tension T(x) = T0 + T1 x / l */
    double ub, yb, wub, wyb;   /* reeling end: displacements and their time derivatives */
} lm_sec;

typedef struct {
    hd_scenario sc;
    lumped_opts o;
    hd_profile prof;
    double rho, EA, J_p, T_p, loop;
    int tensioned;
    lm_sec sec[4];
    double B[LM_NB], Bv[LM_NB];   /* body displacements (at t) and velocities (half steps) */
    double t, s, v, a;            /* time and drum motion */
    double l[4];                  /* lengths of all four sections (traditional: lumped) */
    double eu, ey, weu, wey;      /* drum runout and its rates */
    long inserted, removed;
} lm_loop;

/* lumped_mesh.c */
int lm_mesh_alloc(lm_loop *m);   /* 0, or -1 out of memory */
void lm_mesh_free(lm_loop *m);
void lm_mesh_place(lm_sec *s, double dx);            /* initial K for the current l */
void lm_mesh_update(lm_loop *m);                     /* insert / remove at the reeling ends */

/* lumped_forces.c: segment forces N, S of a section from its nodes (ends set) */
void lm_forces(const lm_loop *m, lm_sec *s);
/* lateral stiffness factor of the law at static tension T: T for MODEL, T / (1 + T / EA) */
double lm_lateral_tension(const lm_loop *m, double T);

/* lumped_static.c: the static lateral deflection from the runout at t = 0 */
int lm_static_lateral(lm_loop *m);   /* 0, or -1 out of memory */

#endif
