/* hd_detrend.h - removing the slow, quasi-static part of a response before it is analysed, so
 * that spectra, scalograms and statistics see the vibration and not the trend.
 *
 * The "_dyn" channels and the rope fields are already relative to the gravity pre-stress, but
 * they still carry the quasi-static stretch of the ropes under the drive's acceleration (a few
 * centimetres while a != 0, gone at constant speed). That part changes on the time scale of
 * the motion phases (tens of seconds), far below the loop's first natural frequency (about
 * 0.54 Hz), so a centred moving average a few seconds wide separates the two. */
#ifndef HD_DETREND_H
#define HD_DETREND_H

#include "hd_error.h"

typedef enum {
    HD_DETREND_NONE,    /* analyse the signal as it is */
    HD_DETREND_MEAN,    /* subtract the mean */
    HD_DETREND_LINEAR,  /* subtract the least-squares straight line */
    HD_DETREND_MOVAVG   /* subtract a centred Hann-weighted moving average of width window_s */
} hd_detrend_kind;

typedef struct {
    hd_detrend_kind kind;
    double window_s;    /* HD_DETREND_MOVAVG: full width of the Hann kernel [s] */
} hd_detrend;

/* Removes the trend from x[0], x[stride], ..., x[(n - 1) stride] (sampled every dt) in place.
 *
 * HD_DETREND_MOVAVG: trend_n = sum_m w_m x_{n+m} / sum_m w_m with w_m = cos^2(pi m / (2 (H + 1))),
 * |m| <= H, H = round(window_s / (2 dt)); the sums run over the samples that exist, so the
 * kernel is truncated (and renormalised) within window_s / 2 of either end. Its transfer
 * function has its first zero at 2 / window_s and sidelobes below 3 %: subtracting it leaves
 * frequencies above 2 / window_s within about 3 % and removes those below about
 * 0.1 / window_s. */
hd_status hd_detrend_apply(const hd_detrend *d, double *x, int n, int stride, double dt, hd_error *err);

/* "none", "mean", "linear", "movavg" */
const char *hd_detrend_name(hd_detrend_kind kind);
/* Parses a name; 0 on success, -1 when unknown. */
int hd_detrend_parse(const char *name, hd_detrend_kind *kind);

#endif
