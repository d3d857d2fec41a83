/* hd_fft.h - one-sided amplitude spectrum of a sampled signal (FFTW3), with a window, the
 * window's amplitude correction and peak finding with sub-bin interpolation.
 *
 * Amplitude convention: A_k = c_k |X_k| / sum_n w_n with X_k = sum_n w_n x_n e^{-2 pi i k n / N},
 * c_k = 2 except for the DC bin and (N even) the Nyquist bin where c_k = 1. Dividing by the sum
 * of the window (the coherent gain) makes a sinusoid of amplitude A whose frequency falls on a
 * bin read A with any window; between bins the Hann window reads up to 15 % low (scalloping),
 * which hd_spectrum_peaks corrects by interpolating from the two largest bins. */
#ifndef HD_FFT_H
#define HD_FFT_H

#include "hd_error.h"

typedef enum { HD_WINDOW_NONE, HD_WINDOW_HANN } hd_window;

typedef struct {
    int n;            /* samples transformed */
    int nfreq;        /* n / 2 + 1 bins, f_k = k df */
    double df;        /* 1 / (n dt) */
    double wsum;      /* sum of the window (n for HD_WINDOW_NONE) */
    hd_window window;
    double *amp;      /* nfreq amplitudes, in the signal's unit */
} hd_spectrum;

typedef struct {
    int bin;          /* the bin of the local maximum */
    double freq;      /* interpolated frequency [Hz] */
    double amp;       /* interpolated amplitude (scalloping corrected) */
} hd_peak;

/* Spectrum of x[0], x[stride], ..., sampled every dt. The signal is used as given: detrend it
 * first (hd_detrend.h). n >= 2. */
hd_status hd_spectrum_compute(const double *x, int n, int stride, double dt, hd_window window,
                              hd_spectrum *s, hd_error *err);
void hd_spectrum_free(hd_spectrum *s);

/* The largest local maxima with bin frequency in [fmin, fmax], largest first, no two closer
 * than min_sep Hz; at most max_peaks; returns how many were found. The frequency offset from
 * the peak bin and the amplitude correction come from the ratio r of the larger neighbour to
 * the peak bin, exact for one tone far from others: rectangular window delta = r / (1 + r),
 * A = A_k pi delta / sin(pi delta); Hann delta = (2 r - 1) / (r + 1),
 * A = A_k (1 - delta^2) pi delta / sin(pi delta). */
int hd_spectrum_peaks(const hd_spectrum *s, double fmin, double fmax, double min_sep, int max_peaks,
                      hd_peak *out);

/* Amplitude at frequency f, linearly interpolated between bins (0 outside the spectrum). */
double hd_spectrum_at(const hd_spectrum *s, double f);

/* Parseval: (1/n) sum_n (w_n x_n)^2 recomputed from the spectrum, i.e. (1/n^2) sum over all n
 * bins of |X_k|^2. Without a window it is the mean square of the signal. */
double hd_spectrum_mean_square(const hd_spectrum *s);

/* The name of a window ("none", "hann") and the inverse; parse returns -1 when unknown. */
const char *hd_window_name(hd_window w);
int hd_window_parse(const char *name, hd_window *w);

/* The smallest n' >= n whose prime factors are 2, 3, 5 and 7 (FFTW's fast sizes). */
int hd_fft_fast_size(int n);

#endif
