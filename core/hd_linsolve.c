#include "hd_linsolve.h"

#include <string.h>

hd_status hd_linsolve_init(hd_linsolve *ls, int n, const int *Ap, const int *Ai, hd_error *err)
{
    memset(ls, 0, sizeof *ls);
    ls->n = n;
    ls->Ap = Ap;
    ls->Ai = Ai;
    klu_defaults(&ls->common);
    ls->sym = klu_analyze(n, (int *)Ap, (int *)Ai, &ls->common);
    if (!ls->sym)
        return hd_error_set(err, HD_ESYSTEM, "KLU analysis failed (status %d)", ls->common.status);
    return HD_OK;
}

static hd_status fresh_factor(hd_linsolve *ls, double *Ax, hd_error *err)
{
    if (ls->num) klu_free_numeric(&ls->num, &ls->common);
    ls->num = klu_factor((int *)ls->Ap, (int *)ls->Ai, Ax, ls->sym, &ls->common);
    if (!ls->num)
        return hd_error_set(err, HD_ENUMERIC, "Newton matrix is singular (KLU status %d)",
                            ls->common.status);
    ls->n_factor++;
    klu_rcond(ls->sym, ls->num, &ls->common);
    ls->rcond_fresh = ls->common.rcond;
    return HD_OK;
}

hd_status hd_linsolve_factor(hd_linsolve *ls, double *Ax, hd_error *err)
{
    if (!ls->num) return fresh_factor(ls, Ax, err);
    if (!klu_refactor((int *)ls->Ap, (int *)ls->Ai, Ax, ls->sym, ls->num, &ls->common))
        return fresh_factor(ls, Ax, err);
    ls->n_refactor++;
    klu_rcond(ls->sym, ls->num, &ls->common);
    /* a thousandfold loss against the fresh pivots: pivot again */
    if (!(ls->common.rcond > 1e-3 * ls->rcond_fresh)) return fresh_factor(ls, Ax, err);
    return HD_OK;
}

hd_status hd_linsolve_solve(hd_linsolve *ls, double *b, hd_error *err)
{
    if (!klu_solve(ls->sym, ls->num, ls->n, 1, b, &ls->common))
        return hd_error_set(err, HD_ENUMERIC, "KLU solve failed (status %d)", ls->common.status);
    return HD_OK;
}

void hd_linsolve_free(hd_linsolve *ls)
{
    if (ls->num) klu_free_numeric(&ls->num, &ls->common);
    if (ls->sym) klu_free_symbolic(&ls->sym, &ls->common);
    memset(ls, 0, sizeof *ls);
}
