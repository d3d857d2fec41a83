/* hd_cwt.h - continuous wavelet transform with the Morlet wavelet, computed through FFTs as in
 * Torrence and Compo, "A practical guide to wavelet analysis", Bull. Amer. Meteor. Soc. 79
 * (1998) 61-78 (T&C below).
 *
 *   psi_0(eta)  = pi^-1/4 e^{i omega0 eta} e^{-eta^2 / 2}                         (omega0 = 6)
 *   W_n(s)      = sum_k xhat_k psihat*(s omega_k) e^{i omega_k n dt}, xhat = DFT(x) / N
 *   psihat(s w) = sqrt(2 pi s / dt) pi^-1/4 H(w) e^{-(s w - omega0)^2 / 2}   (T&C eq. 6, unit energy)
 *
 * Fourier period of scale s: lambda = 4 pi s / (omega0 + sqrt(2 + omega0^2)) = 1.033 s, so
 * f = 1 / lambda. This factor is exactly where |W|^2 of a pure sinusoid peaks over s, so the
 * power ridge of a sinusoid sits at its frequency.
 *
 * Cone of influence (T&C section 3g): the e-folding time of the wavelet power at scale s is
 * sqrt(2) s; a point (t, f) is inside the cone, i.e. within one e-folding time of either end
 * and so affected by the zero padding, when f < coi_freq(t) = sqrt(2) / (lambda / s * d(t)),
 * d(t) the distance to the nearer end (at least half a sample, so that coi_freq stays finite).
 *
 * Scales: nscales frequencies spaced logarithmically from fmin to fmax (T&C's s_j = s_0 2^{j dj}
 * with dj = log2(fmax / fmin) / (nscales - 1)), stored in ascending frequency. */
#ifndef HD_CWT_H
#define HD_CWT_H

#include "hd_error.h"

typedef struct {
    double omega0;     /* Morlet centre frequency (6) */
    double fmin, fmax; /* band [Hz], 0 < fmin < fmax <= Nyquist */
    int nscales;       /* >= 2 */
} hd_cwt_params;

typedef struct {
    int n, nscales;    /* samples and scales */
    int npad;          /* FFT length: the signal plus zeros, at least 4 e-folding times of the largest scale */
    double dt, omega0;
    double mean, variance;  /* of the signal (the mean is removed before the transform) */
    double fourier_factor;  /* lambda / s */
    double *scale;     /* nscales [s], descending */
    double *freq;      /* nscales [Hz], ascending: 1 / (fourier_factor scale) */
    double *power;     /* nscales x n: |W_n(s_j)|^2 (T&C normalisation; divide by variance for T&C's plots) */
    double *coi_freq;  /* n [Hz] */
} hd_cwt;

void hd_cwt_default_params(hd_cwt_params *p);   /* omega0 6, 0.2 .. 4 Hz, 100 scales */

/* Transforms x[0], x[stride], ... (n >= 2 samples every dt). Any n works: the signal is zero-
 * padded to an FFT size with small prime factors. */
hd_status hd_cwt_compute(const double *x, int n, int stride, double dt, const hd_cwt_params *p, hd_cwt *w,
                         hd_error *err);
void hd_cwt_free(hd_cwt *w);

static inline double hd_cwt_power(const hd_cwt *w, int j, int k) { return w->power[(long)j * w->n + k]; }
static inline int hd_cwt_in_coi(const hd_cwt *w, int j, int k) { return w->freq[j] < w->coi_freq[k]; }

/* Scale-rectified amplitude 2 |W| / (sqrt(2 pi s / dt) pi^-1/4): a sinusoid of amplitude A reads
 * A e^{-(s omega - omega0)^2 / 2}, i.e. 0.997 A on its power ridge. In the signal's unit. */
double hd_cwt_amplitude(const hd_cwt *w, int j, int k);

/* Frequency of largest power at time index k, refined by a parabola through the logarithm of the
 * power at the three scales around the maximum (in log frequency). */
double hd_cwt_ridge(const hd_cwt *w, int k);

/* Largest power outside the cone of influence over time indices [k0, k1); returns 1 and the
 * position (time index, scale index) when any point qualifies, else 0. */
int hd_cwt_max(const hd_cwt *w, int k0, int k1, int *k_at, int *j_at);

#endif
