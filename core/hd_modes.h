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

#endif
