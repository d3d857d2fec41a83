/* hd_linsolve.h - the sparse LU of the Newton matrix, with SuiteSparse KLU.
 *
 * The pattern is fixed by the model, so the symbolic analysis runs once; every new matrix
 * is refactorised in place with the old pivot order (klu_refactor), and factorised afresh
 * (klu_factor) only when the reciprocal pivot growth estimate klu_rcond drops far below the
 * value of the last fresh factorisation, the sign that the old pivots went bad. */
#ifndef HD_LINSOLVE_H
#define HD_LINSOLVE_H

#include <klu.h>

#include "hd_error.h"

typedef struct {
    int n;
    const int *Ap, *Ai;
    klu_common common;
    klu_symbolic *sym;
    klu_numeric *num;
    double rcond_fresh;     /* klu_rcond after the last fresh factorisation */
    long n_factor, n_refactor;
} hd_linsolve;

hd_status hd_linsolve_init(hd_linsolve *ls, int n, const int *Ap, const int *Ai, hd_error *err);
/* Factorises the values Ax (refactor when possible). */
hd_status hd_linsolve_factor(hd_linsolve *ls, double *Ax, hd_error *err);
/* Solves in place. */
hd_status hd_linsolve_solve(hd_linsolve *ls, double *b, hd_error *err);
void hd_linsolve_free(hd_linsolve *ls);

#endif
