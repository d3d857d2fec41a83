/* hd_modes.h - natural frequencies and mode shapes of the linearised, undamped system at a
 * frozen configuration (lengths and tensions of one instant, v = a = 0).
 *
 * About the static state the longitudinal and the lateral motion decouple exactly (the
 * coupling terms are quadratic), so each family is solved on its own: the constraints are
 * eliminated with an orthonormal null-space basis Z of G (QR of G^T), and
 * (Z^T K Z) x = omega^2 (Z^T M Z) x is the LAPACK generalized symmetric problem (dsygv). */
#ifndef HD_MODES_H
#define HD_MODES_H

#include "hd_model.h"

typedef struct {
    int n[2];            /* modes per family: [HD_FIELD_U] longitudinal, [HD_FIELD_Y] lateral */
    double *f[2];        /* natural frequencies [Hz], ascending */
    double *shape[2];    /* optional: n[k] mode shapes as full coordinate vectors (n_q each) */
    int n_q;
} hd_modes;

/* Computes the modes at frame fr (its v and a are ignored). want_shapes: also the shapes. */
hd_status hd_modes_compute(const hd_model *m, const hd_frame *fr, int want_shapes, hd_modes *out,
                           hd_error *err);
void hd_modes_free(hd_modes *md);

/* y = M x with the symmetric mass matrix hd_modes_compute uses at frame fr (the section
 * blocks and the body masses; M does not depend on v and a). sm must hold
 * hd_assemble_linear(m, fr, sm). x and y are full coordinate vectors (n_q). */
void hd_modes_mass_times(const hd_model *m, const hd_frame *fr, const hd_step_matrices *sm,
                         const double *x, double *y);

/* Mass-weighted modal assurance criterion of two shapes, (a'Mb)^2 / ((a'Ma)(b'Mb)), in
 * [0, 1]: 1 for the same shape (any scale or sign), 0 for M-orthogonal ones; 0 when either
 * is zero. work holds 2 n_q doubles. */
double hd_modes_mac(const hd_model *m, const hd_frame *fr, const hd_step_matrices *sm,
                    const double *a, const double *b, double *work);

/* Repeated analyses of one model (along the trip): the null-space bases of the constraints,
 * which do not change with time, are computed once, the projections use BLAS and only the
 * lowest modes are extracted (MRRR, LAPACK dsyevr). The results agree with hd_modes_compute to
 * round-off. */
typedef struct hd_modes_ws hd_modes_ws;

hd_status hd_modes_ws_create(const hd_model *m, hd_modes_ws **ws, hd_error *err);
void hd_modes_ws_free(hd_modes_ws *ws);

/* The lowest n_want modes of one field (all when n_want exceeds them) with their shapes, at
 * frame fr frozen (v and a ignored), into out (out->n of the other field is 0; free with
 * hd_modes_free). If frozen is not NULL it receives the frozen frame; until the next call
 * hd_modes_ws_matrices(ws) holds that frame's matrices (for hd_modes_mass_times). */
hd_status hd_modes_ws_solve(hd_modes_ws *ws, const hd_frame *fr, hd_field field, int n_want,
                            hd_modes *out, hd_frame *frozen, hd_error *err);
const hd_step_matrices *hd_modes_ws_matrices(const hd_modes_ws *ws);

#endif
