#include "hd_modes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* LAPACK (Fortran interface) */
void dgeqrf_(const int *m, const int *n, double *a, const int *lda, double *tau, double *work,
             const int *lwork, int *info);
void dorgqr_(const int *m, const int *n, const int *k, double *a, const int *lda,
             const double *tau, double *work, const int *lwork, int *info);
void dsygv_(const int *itype, const char *jobz, const char *uplo, const int *n, double *a,
            const int *lda, double *b, const int *ldb, double *w, double *work, const int *lwork,
            int *info);

/* The family of every coordinate: rope blocks by position, bodies by the constraints they
 * appear in. */
static void classify(const hd_model *m, int *fam)
{
    for (int s = 0; s < m->n_sec; s++) {
        const hd_section *sc = &m->sec[s];
        for (int i = 0; i < sc->nu; i++) fam[sc->off + i] = HD_FIELD_U;
        for (int i = 0; i < sc->ny; i++) fam[sc->off + sc->nu + i] = HD_FIELD_Y;
    }
    for (int b = 0; b < m->n_body; b++) fam[hd_model_body_dof(m, b)] = HD_FIELD_U;
    for (int c = 0; c < m->n_con; c++)
        for (int t = m->con_start[c]; t < m->con_start[c + 1]; t++)
            if (m->con[c].field == HD_FIELD_Y) fam[m->con_dof[t]] = HD_FIELD_Y;
}

/* Dense M and K of the whole model at the frozen frame (column-major n_q x n_q). */
static void dense_mk(const hd_model *m, const hd_frame *fr, const hd_step_matrices *sm, double *M,
                     double *K)
{
    int nq = m->n_q;
    memset(M, 0, (size_t)nq * nq * sizeof(double));
    memset(K, 0, (size_t)nq * nq * sizeof(double));
    for (int s = 0; s < m->n_sec; s++) {
        const hd_section *sc = &m->sec[s];
        for (int pass = 0; pass < 2; pass++) {
            int n = pass ? sc->ny : sc->nu, o = sc->off + (pass ? sc->nu : 0);
            const double *Ms = pass ? sm->My[s] : sm->Mu[s], *Ks = pass ? sm->Ky[s] : sm->Ku[s];
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) {
                    M[(size_t)(o + j) * nq + o + i] = 0.5 * (Ms[i * n + j] + Ms[j * n + i]);
                    K[(size_t)(o + j) * nq + o + i] = 0.5 * (Ks[i * n + j] + Ks[j * n + i]);
                }
        }
    }
    for (int b = 0; b < m->n_body; b++) {
        int d = hd_model_body_dof(m, b);
        M[(size_t)d * nq + d] = fr->body_m[b];
        K[(size_t)d * nq + d] = m->body[b].k;
    }
}

/* Z^T A Z for column-major A (n x n) and Z (n x k) into R (k x k); tmp holds n x k. */
static void project(const double *A, const double *Z, int n, int k, double *tmp, double *R)
{
    for (int j = 0; j < k; j++)
        for (int i = 0; i < n; i++) {
            double s = 0;
            for (int l = 0; l < n; l++) s += A[(size_t)l * n + i] * Z[(size_t)j * n + l];
            tmp[(size_t)j * n + i] = s;
        }
    for (int j = 0; j < k; j++)
        for (int i = 0; i < k; i++) {
            double s = 0;
            for (int l = 0; l < n; l++) s += Z[(size_t)i * n + l] * tmp[(size_t)j * n + l];
            R[(size_t)j * k + i] = s;
        }
}

static hd_status solve_family(const hd_model *m, const int *fam, int family, const double *M,
                              const double *K, int want_shapes, hd_modes *out, hd_error *err)
{
    int nq = m->n_q, nf = 0, mf = 0;
    int *idx = malloc((size_t)nq * sizeof(int)), *cons = malloc((size_t)m->n_con * sizeof(int));
    for (int i = 0; i < nq; i++)
        if (fam[i] == family) idx[nf++] = i;
    for (int c = 0; c < m->n_con; c++)
        if ((int)m->con[c].field == family) cons[mf++] = c;
    int k = nf - mf, info = 0, lwork = -1;
    size_t nn = (size_t)nf * nf;
    double *Mf = calloc(nn, sizeof(double)), *Kf = calloc(nn, sizeof(double));
    double *Q = calloc(nn, sizeof(double)), *tau = calloc((size_t)nf + 1, sizeof(double));
    double *tmp = calloc((size_t)nf * (k > 0 ? k : 1), sizeof(double));
    double *Mr = calloc((size_t)k * k + 1, sizeof(double)), *Kr = calloc((size_t)k * k + 1, sizeof(double));
    double *w = calloc((size_t)k + 1, sizeof(double)), wq;
    hd_status st = HD_OK;
    if (!idx || !cons || !Mf || !Kf || !Q || !tau || !tmp || !Mr || !Kr || !w) {
        st = hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
        goto done;
    }
    for (int j = 0; j < nf; j++)
        for (int i = 0; i < nf; i++) {
            Mf[(size_t)j * nf + i] = M[(size_t)idx[j] * nq + idx[i]];
            Kf[(size_t)j * nf + i] = K[(size_t)idx[j] * nq + idx[i]];
        }
    /* G^T of the family into the first mf columns of Q, then the full orthogonal Q */
    int *pos = malloc((size_t)nq * sizeof(int));
    for (int i = 0; i < nq; i++) pos[i] = -1;
    for (int i = 0; i < nf; i++) pos[idx[i]] = i;
    for (int c = 0; c < mf; c++)
        for (int t = m->con_start[cons[c]]; t < m->con_start[cons[c] + 1]; t++)
            Q[(size_t)c * nf + pos[m->con_dof[t]]] = m->con_coef[t];
    free(pos);
    dgeqrf_(&nf, &mf, Q, &nf, tau, &wq, &lwork, &info);
    lwork = (int)wq + nf * 64;
    double *work = malloc((size_t)lwork * sizeof(double));
    dgeqrf_(&nf, &mf, Q, &nf, tau, work, &lwork, &info);
    if (info == 0) dorgqr_(&nf, &nf, &mf, Q, &nf, tau, work, &lwork, &info);
    if (info != 0) {
        free(work);
        st = hd_error_set(err, HD_ENUMERIC, "QR of the constraint matrix failed (info %d)", info);
        goto done;
    }
    const double *Z = Q + (size_t)mf * nf; /* null space of G: the last nf - mf columns */
    project(Kf, Z, nf, k, tmp, Kr);
    project(Mf, Z, nf, k, tmp, Mr);
    int itype = 1;
    free(work);
    lwork = -1;
    dsygv_(&itype, want_shapes ? "V" : "N", "U", &k, Kr, &k, Mr, &k, w, &wq, &lwork, &info);
    lwork = (int)wq + 1;
    work = malloc((size_t)lwork * sizeof(double));
    dsygv_(&itype, want_shapes ? "V" : "N", "U", &k, Kr, &k, Mr, &k, w, work, &lwork, &info);
    free(work);
    if (info != 0) {
        st = hd_error_set(err, HD_ENUMERIC, "generalized eigenproblem failed (dsygv info %d)", info);
        goto done;
    }
    out->n[family] = k;
    out->f[family] = malloc((size_t)k * sizeof(double));
    for (int i = 0; i < k; i++) out->f[family][i] = sqrt(fabs(w[i])) / (2 * M_PI);
    if (want_shapes) {
        out->shape[family] = calloc((size_t)k * nq, sizeof(double));
        for (int j = 0; j < k; j++)
            for (int i = 0; i < nf; i++) {
                double s = 0;
                for (int l = 0; l < k; l++) s += Z[(size_t)l * nf + i] * Kr[(size_t)j * k + l];
                out->shape[family][(size_t)j * nq + idx[i]] = s;
            }
    }
done:
    free(idx), free(cons), free(Mf), free(Kf), free(Q), free(tau), free(tmp), free(Mr), free(Kr), free(w);
    return st;
}

hd_status hd_modes_compute(const hd_model *m, const hd_frame *fr, int want_shapes, hd_modes *out,
                           hd_error *err)
{
    memset(out, 0, sizeof *out);
    out->n_q = m->n_q;
    hd_frame frozen = *fr;
    for (int s = 0; s < m->n_sec; s++) frozen.sec[s].v = frozen.sec[s].a = 0;
    hd_step_matrices sm;
    size_t nn = (size_t)m->n_q * m->n_q;
    double *M = malloc(nn * sizeof(double)), *K = malloc(nn * sizeof(double));
    int *fam = malloc((size_t)m->n_q * sizeof(int));
    if (hd_step_matrices_alloc(&sm, m) != HD_OK || !M || !K || !fam) {
        free(M), free(K), free(fam);
        hd_step_matrices_free(&sm, m);
        return hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    }
    hd_assemble_linear(m, &frozen, &sm);
    dense_mk(m, &frozen, &sm, M, K);
    classify(m, fam);
    hd_status st = solve_family(m, fam, HD_FIELD_U, M, K, want_shapes, out, err);
    if (st == HD_OK) st = solve_family(m, fam, HD_FIELD_Y, M, K, want_shapes, out, err);
    free(M), free(K), free(fam);
    hd_step_matrices_free(&sm, m);
    if (st != HD_OK) hd_modes_free(out);
    return st;
}

void hd_modes_free(hd_modes *md)
{
    for (int k = 0; k < 2; k++) {
        free(md->f[k]);
        free(md->shape[k]);
    }
    memset(md, 0, sizeof *md);
}
