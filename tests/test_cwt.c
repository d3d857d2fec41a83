/* Morlet CWT (analysis/hd_cwt.h): the FFT-computed transform equals the direct convolution of
 * Torrence and Compo's eq. 2; a pure sinusoid's power ridge is at its frequency within 1 % and
 * its rectified amplitude is its amplitude; a linear chirp's ridge follows the instantaneous
 * frequency within 2 % outside the cone of influence; lengths that are not powers of two
 * (prime, odd) work; white noise has normalised power 1 on average (the normalisation);
 * bad parameters are refused. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "hd_cwt.h"
#include "test_util.h"

/* xorshift64*: uniform in [-1, 1), white enough for the normalisation test (a 32-bit LCG's
 * successive values are not) */
static double noise(unsigned long long *s)
{
    *s ^= *s >> 12, *s ^= *s << 25, *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) / 4503599627370496.0 - 1.0;
}

/* T&C eq. 2 by brute force: W_n(s) = sum_m x_m sqrt(dt / s) psi0*((m - n) dt / s) */
static double direct_power(const double *x, int n, double dt, double omega0, double s, int at, double mean)
{
    double complex w = 0;
    for (int m = 0; m < n; m++) {
        double eta = (m - at) * dt / s;
        if (fabs(eta) > 12) continue;
        w += (x[m] - mean) * sqrt(dt / s) * pow(M_PI, -0.25) * cexp(-I * omega0 * eta) * exp(-0.5 * eta * eta);
    }
    return creal(w) * creal(w) + cimag(w) * cimag(w);
}

/* Worst relative error of the ridge against f_true(t) over the times where f_true lies outside
 * the cone of influence by a factor margin (1: the COI itself; 2: twice as far from the ends). */
static double ridge_error(const hd_cwt *w, double (*f_true)(double), double margin, int *checked)
{
    double worst = 0;
    *checked = 0;
    for (int k = 0; k < w->n; k++) {
        double fr = hd_cwt_ridge(w, k), ft = f_true(k * w->dt);
        if (ft < margin * w->coi_freq[k] || ft < w->freq[0] || ft > w->freq[w->nscales - 1]) continue;
        double e = fabs(fr - ft) / ft;
        if (e > worst) worst = e;
        (*checked)++;
    }
    return worst;
}

static double f_sine(double t) { (void)t; return 1.3; }

static void sinusoid(int n, const char *what)
{
    const double dt = 0.01, A = 0.04;
    double *x = malloc(n * sizeof *x);
    for (int k = 0; k < n; k++) x[k] = 0.5 + A * cos(2 * M_PI * 1.3 * k * dt + 0.7);
    hd_cwt_params p;
    hd_cwt_default_params(&p);   /* 0.2 .. 4 Hz, 100 scales: 3 % between scales */
    hd_cwt w;
    hd_error err;
    if (hd_cwt_compute(x, n, 1, dt, &p, &w, &err) != HD_OK) {
        CHECK(0, "%s: %s", what, err.msg);
        free(x);
        return;
    }
    int checked;
    double e = ridge_error(&w, f_sine, 1, &checked);
    CHECK(checked > n / 2 && e < 0.01, "%s (n = %d, FFT size %d): 1.3 Hz ridge within 1 %% at %d times outside the COI (worst %.3f %%)",
          what, n, w.npad, checked, 100 * e);
    /* amplitude on the ridge, mid-record */
    int mid = n / 2, jm = 0;
    for (int j = 0; j < w.nscales; j++)
        if (hd_cwt_power(&w, j, mid) > hd_cwt_power(&w, jm, mid)) jm = j;
    double a = hd_cwt_amplitude(&w, jm, mid);
    CHECK(fabs(a - A) / A < 0.02, "%s: rectified amplitude on the ridge %.5f vs %.5f (within 2 %%; 3 %% scale steps)", what, a, A);
    int km, jx;
    hd_cwt_max(&w, 0, n, &km, &jx);
    CHECK(!hd_cwt_in_coi(&w, jx, km) && fabs(w.freq[jx] - 1.3) / 1.3 < 0.02,
          "%s: largest power outside the COI at %.3f Hz, t = %.2f s", what, w.freq[jx], km * dt);
    hd_cwt_free(&w);
    free(x);
}

static double chirp_f0, chirp_rate;
static double f_chirp(double t) { return chirp_f0 + chirp_rate * t; }

/* Near the ends the wavelet sees only the part of a chirp on one side, so its ridge leans
 * towards the frequencies inside the record: the bias grows with rate * scale / f and is
 * largest just outside the COI at the low-frequency end. 1 -> 3 Hz in 60 s stays within 1 %
 * right up to the COI; 0.5 -> 2.5 Hz in 60 s reaches about 3 % there and is within 0.5 % from
 * twice the COI's distance on. */
static void chirp(double f0, double f1, double T)
{
    const double dt = 0.01;
    const int n = (int)lround(T / dt);
    chirp_f0 = f0, chirp_rate = (f1 - f0) / T;
    double *x = malloc(n * sizeof *x);
    for (int k = 0; k < n; k++) {
        double t = k * dt;
        x[k] = 0.03 * sin(2 * M_PI * (chirp_f0 * t + 0.5 * chirp_rate * t * t));
    }
    hd_cwt_params p = {6.0, 0.2, 4.0, 100};
    hd_cwt w;
    hd_error err;
    hd_cwt_compute(x, n, 1, dt, &p, &w, &err);
    int checked, checked2;
    double e = ridge_error(&w, f_chirp, 1, &checked), e2 = ridge_error(&w, f_chirp, 2, &checked2);
    if (f0 >= 1)
        CHECK(checked > n / 2 && e < 0.02, "linear chirp %.1f -> %.1f Hz in %.0f s: ridge within 2 %% of the instantaneous frequency at %d times outside the COI (worst %.3f %%)",
              f0, f1, T, checked, 100 * e);
    else
        CHECK(checked2 > n / 2 && e2 < 0.005, "linear chirp %.1f -> %.1f Hz in %.0f s: ridge within 0.5 %% at %d times beyond twice the COI (worst %.3f %%; %.2f %% just outside the COI)",
              f0, f1, T, checked2, 100 * e2, 100 * e);
    printf("  chirp ridge at t = %.0f, %.0f, %.0f s: %.4f, %.4f, %.4f Hz (instantaneous %.4f, %.4f, %.4f Hz)\n", T / 6, T / 2,
           5 * T / 6, hd_cwt_ridge(&w, n / 6), hd_cwt_ridge(&w, n / 2), hd_cwt_ridge(&w, 5 * n / 6), f_chirp(n / 6 * dt),
           f_chirp(n / 2 * dt), f_chirp(5 * n / 6 * dt));
    hd_cwt_free(&w);
    free(x);
}

static void against_direct(void)
{
    const double dt = 0.02;
    const int n = 1501;   /* odd, 3 x 3 x 167 */
    double *x = malloc(n * sizeof *x);
    unsigned long long seed = 3;
    for (int k = 0; k < n; k++) x[k] = 0.2 + sin(2 * M_PI * 0.8 * k * dt) + 0.5 * noise(&seed);
    hd_cwt_params p = {6.0, 0.3, 5.0, 12};
    hd_cwt w;
    hd_error err;
    hd_cwt_compute(x, n, 1, dt, &p, &w, &err);
    double worst = 0;
    int js[] = {0, 5, 11}, ks[] = {40, 700, 1460};
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            double d = direct_power(x, n, dt, 6.0, w.scale[js[a]], ks[b], w.mean), f = hd_cwt_power(&w, js[a], ks[b]);
            double e = fabs(f - d) / (d + 1e-300);
            if (e > worst) worst = e;
        }
    CHECK(worst < 1e-6, "FFT transform equals the direct convolution (T&C eq. 2) at 9 points, edges included (worst rel %.1e)", worst);
    double lam = 4 * M_PI / (6 + sqrt(38.0));
    CHECK(fabs(w.fourier_factor - lam) < 1e-14 && fabs(lam - 1.0330) < 1e-4, "Fourier factor %.6f (T&C: 1.033)", w.fourier_factor);
    int mid = 700;
    double coi = sqrt(2.0) / (lam * mid * dt);
    CHECK(fabs(w.coi_freq[mid] - coi) < 1e-12 * coi, "cone of influence at t = %.0f s: %.5f Hz = sqrt(2) / (1.033 t)", mid * dt, w.coi_freq[mid]);
    hd_cwt_free(&w);
    free(x);
}

static void white_noise(void)
{
    const double dt = 0.01;
    const int n = 100000;   /* 1000 s: enough independent samples at 1 Hz for a 10 % test */
    double *x = malloc(n * sizeof *x);
    unsigned long long seed = 99;
    for (int k = 0; k < n; k++) x[k] = noise(&seed);
    hd_cwt_params p = {6.0, 1.0, 20.0, 5};
    hd_cwt w;
    hd_error err;
    hd_cwt_compute(x, n, 1, dt, &p, &w, &err);
    double worst = 0;
    for (int j = 0; j < w.nscales; j++) {
        double m = 0;
        int c = 0;
        for (int k = 0; k < n; k++)
            if (!hd_cwt_in_coi(&w, j, k)) m += hd_cwt_power(&w, j, k), c++;
        m /= c * w.variance;
        printf("  white noise, %.2f Hz: mean normalised power %.3f\n", w.freq[j], m);
        if (fabs(m - 1) > worst) worst = fabs(m - 1);
    }
    CHECK(worst < 0.1, "white noise: mean |W|^2 / variance = 1 within 10 %% at every scale (worst %.3f)", worst);
    hd_cwt_free(&w);
    free(x);
}

static void refusals(void)
{
    double x[64] = {0};
    hd_cwt w;
    hd_error err;
    hd_cwt_params p = {6.0, 0.2, 80.0, 10};
    CHECK(hd_cwt_compute(x, 64, 1, 0.01, &p, &w, &err) == HD_EINPUT, "fmax above Nyquist refused: %s", err.msg);
    p.fmax = 4, p.fmin = 5;
    CHECK(hd_cwt_compute(x, 64, 1, 0.01, &p, &w, &err) == HD_EINPUT, "fmin >= fmax refused: %s", err.msg);
    p.fmin = 1, p.nscales = 1;
    CHECK(hd_cwt_compute(x, 64, 1, 0.01, &p, &w, &err) == HD_EINPUT, "a single scale refused: %s", err.msg);
}

int main(void)
{
    sinusoid(8192, "power of two");
    sinusoid(6007, "prime length");
    sinusoid(7847, "length of a default trip");
    chirp(1.0, 3.0, 60);
    chirp(0.5, 2.5, 60);
    against_direct();
    white_noise();
    refusals();
    return tu_finish();
}
