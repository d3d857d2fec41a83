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
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
void dsygst_(const int *itype, const char *uplo, const int *n, double *a, const int *lda, const double *b,
             const int *ldb, int *info);
void dsyevr_(const char *jobz, const char *range, const char *uplo, const int *n, double *a, const int *lda,
             const double *vl, const double *vu, const int *il, const int *iu, const double *abstol, int *m,
             double *w, double *z, const int *ldz, int *isuppz, double *work, const int *lwork, int *iwork,
             const int *liwork, int *info);
void dtrsm_(const char *side, const char *uplo, const char *transa, const char *diag, const int *m, const int *n,
            const double *alpha, const double *a, const int *lda, double *b, const int *ldb);
void dgemm_(const char *ta, const char *tb, const int *m, const int *n, const int *k,
            const double *alpha, const double *a, const int *lda, const double *b, const int *ldb,
            const double *beta, double *c, const int *ldc);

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

void hd_modes_mass_times(const hd_model *m, const hd_frame *fr, const hd_step_matrices *sm,
                         const double *x, double *y)
{
    memset(y, 0, (size_t)m->n_q * sizeof(double));
    for (int s = 0; s < m->n_sec; s++) {
        const hd_section *sc = &m->sec[s];
        for (int pass = 0; pass < 2; pass++) {
            int n = pass ? sc->ny : sc->nu, o = sc->off + (pass ? sc->nu : 0);
            const double *Ms = pass ? sm->My[s] : sm->Mu[s];
            for (int i = 0; i < n; i++) {
                double acc = 0;
                for (int j = 0; j < n; j++) acc += 0.5 * (Ms[i * n + j] + Ms[j * n + i]) * x[o + j];
                y[o + i] = acc;
            }
        }
    }
    for (int b = 0; b < m->n_body; b++) {
        int d = hd_model_body_dof(m, b);
        y[d] = fr->body_m[b] * x[d];
    }
}

double hd_modes_mac(const hd_model *m, const hd_frame *fr, const hd_step_matrices *sm,
                    const double *a, const double *b, double *work)
{
    double *Ma = work, *Mb = work + m->n_q, ab = 0, aa = 0, bb = 0;
    hd_modes_mass_times(m, fr, sm, a, Ma);
    hd_modes_mass_times(m, fr, sm, b, Mb);
    for (int i = 0; i < m->n_q; i++) {
        ab += a[i] * Mb[i];
        aa += a[i] * Ma[i];
        bb += b[i] * Mb[i];
    }
    return aa > 0 && bb > 0 ? ab * ab / (aa * bb) : 0.0;
}

/* ---- repeated analyses ---------------------------------------------------------------- */

struct hd_modes_ws {
    const hd_model *m;
    hd_step_matrices sm;
    int nf[2], k[2];
    int *fam;           /* field of every coordinate */
    int *idx[2];        /* the family's coordinates */
    int *pos;           /* coordinate -> position in its family */
    double *Z[2];       /* nf x k null-space basis (column-major) */
    double *Mf, *Kf, *T, *Mr, *Kr, *w, *X, *S, *work;
    int *iwork, *isuppz, lwork, liwork;
};

void hd_modes_ws_free(hd_modes_ws *ws)
{
    if (!ws) return;
    hd_step_matrices_free(&ws->sm, ws->m);
    for (int F = 0; F < 2; F++) free(ws->idx[F]), free(ws->Z[F]);
    free(ws->fam), free(ws->pos), free(ws->Mf), free(ws->Kf), free(ws->T), free(ws->Mr), free(ws->Kr);
    free(ws->w), free(ws->X), free(ws->S), free(ws->work), free(ws->iwork), free(ws->isuppz);
    free(ws);
}

/* Z: the last nf - mf columns of the orthogonal factor of G^T (as solve_family). */
static hd_status ws_basis(hd_modes_ws *ws, const int *fam, int F, hd_error *err)
{
    const hd_model *m = ws->m;
    int nf = 0, mf = 0, nq = m->n_q, info = 0, lwork = -1;
    ws->idx[F] = malloc((size_t)nq * sizeof(int));
    if (!ws->idx[F]) return hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    for (int i = 0; i < nq; i++)
        if (fam[i] == F) ws->pos[i] = nf, ws->idx[F][nf++] = i;
    double *Q = calloc((size_t)nf * nf + 1, sizeof(double)), *tau = calloc((size_t)nf + 1, sizeof(double)), wq;
    if (!Q || !tau) {
        free(Q), free(tau);
        return hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    }
    for (int c = 0; c < m->n_con; c++) {
        if ((int)m->con[c].field != F) continue;
        for (int t = m->con_start[c]; t < m->con_start[c + 1]; t++)
            Q[(size_t)mf * nf + ws->pos[m->con_dof[t]]] = m->con_coef[t];
        mf++;
    }
    dgeqrf_(&nf, &mf, Q, &nf, tau, &wq, &lwork, &info);
    lwork = (int)wq + nf * 64;
    double *work = malloc((size_t)lwork * sizeof(double));
    if (work) dgeqrf_(&nf, &mf, Q, &nf, tau, work, &lwork, &info);
    if (work && info == 0) dorgqr_(&nf, &nf, &mf, Q, &nf, tau, work, &lwork, &info);
    hd_status st = HD_OK;
    if (!work) st = hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    else if (info != 0) st = hd_error_set(err, HD_ENUMERIC, "QR of the constraint matrix failed (info %d)", info);
    ws->nf[F] = nf, ws->k[F] = nf - mf;
    ws->Z[F] = malloc((size_t)nf * (nf - mf) * sizeof(double) + 1);
    if (st == HD_OK && !ws->Z[F]) st = hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    if (st == HD_OK) memcpy(ws->Z[F], Q + (size_t)mf * nf, (size_t)nf * (nf - mf) * sizeof(double));
    free(Q), free(tau), free(work);
    return st;
}

hd_status hd_modes_ws_create(const hd_model *m, hd_modes_ws **out, hd_error *err)
{
    hd_modes_ws *ws = calloc(1, sizeof *ws);
    int nq = m->n_q, *fam = malloc((size_t)nq * sizeof(int));
    *out = NULL;
    if (!ws || !fam) {
        free(ws), free(fam);
        return hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    }
    ws->m = m;
    ws->fam = fam;
    ws->pos = malloc((size_t)nq * sizeof(int));
    hd_status st = ws->pos && hd_step_matrices_alloc(&ws->sm, m) == HD_OK
                       ? HD_OK : hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    classify(m, fam);
    for (int F = 0; F < 2 && st == HD_OK; F++) st = ws_basis(ws, fam, F, err);
    if (st == HD_OK) {
        size_t nn = (size_t)nq * nq + 1;
        ws->lwork = 64 * nq + 64, ws->liwork = 16 * nq + 16;
        ws->Mf = malloc(nn * sizeof(double)), ws->Kf = malloc(nn * sizeof(double));
        ws->T = malloc(nn * sizeof(double)), ws->Mr = malloc(nn * sizeof(double));
        ws->Kr = malloc(nn * sizeof(double)), ws->X = malloc(nn * sizeof(double));
        ws->S = malloc(nn * sizeof(double)), ws->w = malloc((size_t)(nq + 1) * sizeof(double));
        ws->work = malloc((size_t)ws->lwork * sizeof(double));
        ws->iwork = malloc((size_t)ws->liwork * sizeof(int)), ws->isuppz = malloc((size_t)(2 * nq + 2) * sizeof(int));
        if (!ws->Mf || !ws->Kf || !ws->T || !ws->Mr || !ws->Kr || !ws->X || !ws->S || !ws->w || !ws->work ||
            !ws->iwork || !ws->isuppz)
            st = hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    }
    if (st != HD_OK) {
        hd_modes_ws_free(ws);
        return st;
    }
    *out = ws;
    return HD_OK;
}

const hd_step_matrices *hd_modes_ws_matrices(const hd_modes_ws *ws) { return &ws->sm; }

/* R = Z^T A Z (k x k) for the family's A (nf x nf), through T = A Z. */
static void ws_project(hd_modes_ws *ws, int F, const double *A, double *R)
{
    int nf = ws->nf[F], k = ws->k[F];
    const double one = 1, zero = 0;
    dgemm_("N", "N", &nf, &k, &nf, &one, A, &nf, ws->Z[F], &nf, &zero, ws->T, &nf);
    dgemm_("T", "N", &k, &k, &nf, &one, ws->Z[F], &nf, ws->T, &nf, &zero, R, &k);
}

hd_status hd_modes_ws_solve(hd_modes_ws *ws, const hd_frame *fr, hd_field field, int n_want,
                            hd_modes *out, hd_frame *frozen_out, hd_error *err)
{
    const hd_model *m = ws->m;
    int F = (int)field, nf = ws->nf[F], k = ws->k[F], nq = m->n_q;
    memset(out, 0, sizeof *out);
    out->n_q = nq;
    if (k < 1) return HD_OK;
    hd_frame frozen = *fr;
    for (int s = 0; s < m->n_sec; s++) frozen.sec[s].v = frozen.sec[s].a = 0;
    if (frozen_out) *frozen_out = frozen;
    hd_assemble_linear(m, &frozen, &ws->sm);
    /* the family's M and K (symmetric parts of the section blocks, the bodies) */
    memset(ws->Mf, 0, (size_t)nf * nf * sizeof(double));
    memset(ws->Kf, 0, (size_t)nf * nf * sizeof(double));
    for (int s = 0; s < m->n_sec; s++) {
        const hd_section *sc = &m->sec[s];
        int n = F ? sc->ny : sc->nu, o = ws->pos[sc->off + (F ? sc->nu : 0)];
        const double *Ms = F ? ws->sm.My[s] : ws->sm.Mu[s], *Ks = F ? ws->sm.Ky[s] : ws->sm.Ku[s];
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                ws->Mf[(size_t)(o + j) * nf + o + i] = 0.5 * (Ms[i * n + j] + Ms[j * n + i]);
                ws->Kf[(size_t)(o + j) * nf + o + i] = 0.5 * (Ks[i * n + j] + Ks[j * n + i]);
            }
    }
    for (int b = 0; b < m->n_body; b++) {
        int d = hd_model_body_dof(m, b);
        if (ws->fam[d] != F) continue;
        int p = ws->pos[d];
        ws->Mf[(size_t)p * nf + p] = frozen.body_m[b];
        ws->Kf[(size_t)p * nf + p] = m->body[b].k;
    }
    ws_project(ws, F, ws->Kf, ws->Kr);
    ws_project(ws, F, ws->Mf, ws->Mr);
    /* K x = w M x as in dsygv, with the MRRR solver (all pairs: LAPACK's subset path would
     * bisect, which is slower at these sizes): M = U^T U, C = U^-T K U^-1, C y = w y,
     * x = U^-1 y, and the lowest n_want are kept */
    int itype = 1, il = 1, iu = k, found = 0, info = 0;
    double vl = 0, vu = 0, abstol = 0, one = 1;
    dpotrf_("U", &k, ws->Mr, &k, &info);
    if (info != 0) return hd_error_set(err, HD_ENUMERIC, "mass matrix not positive definite (dpotrf info %d)", info);
    dsygst_(&itype, "U", &k, ws->Kr, &k, ws->Mr, &k, &info);
    if (info == 0)
        dsyevr_("V", "A", "U", &k, ws->Kr, &k, &vl, &vu, &il, &iu, &abstol, &found, ws->w, ws->X, &k, ws->isuppz,
                ws->work, &ws->lwork, ws->iwork, &ws->liwork, &info);
    if (info != 0) return hd_error_set(err, HD_ENUMERIC, "symmetric eigenproblem failed (dsyevr info %d)", info);
    if (found > n_want) found = n_want > 0 ? n_want : 1;
    dtrsm_("L", "U", "N", "N", &k, &found, &one, ws->Mr, &k, ws->X, &k);
    const double zero = 0;
    dgemm_("N", "N", &nf, &found, &k, &one, ws->Z[F], &nf, ws->X, &k, &zero, ws->S, &nf);
    out->n[F] = found;
    out->f[F] = malloc((size_t)found * sizeof(double) + 1);
    out->shape[F] = calloc((size_t)found * nq + 1, sizeof(double));
    if (!out->f[F] || !out->shape[F]) {
        hd_modes_free(out);
        return hd_error_set(err, HD_ESYSTEM, "out of memory in the modal analysis");
    }
    for (int j = 0; j < found; j++) {
        out->f[F][j] = sqrt(fabs(ws->w[j])) / (2 * M_PI);
        for (int i = 0; i < nf; i++) out->shape[F][(size_t)j * nq + ws->idx[F][i]] = ws->S[(size_t)j * nf + i];
    }
    return HD_OK;
}
