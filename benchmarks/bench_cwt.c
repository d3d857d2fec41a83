/* Speed of the Morlet CWT (analysis/hd_cwt.h) and of the FFT spectrum: the case, an
 * 80 s channel at 200 Hz on 100 scales, and a few neighbours. Prints a table (best of 5 runs
 * each); not a test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_json.h"
#include "hd_cwt.h"
#include "hd_fft.h"
#include "hd_run.h"

static double best_cwt(const double *x, int n, double dt, const hd_cwt_params *p, int *npad, double *ridge)
{
    double best = INFINITY;
    for (int rep = 0; rep < 5; rep++) {
        hd_cwt w;
        hd_error err;
        double t0 = hd_wall_time();
        if (hd_cwt_compute(x, n, 1, dt, p, &w, &err) != HD_OK) {
            fprintf(stderr, "bench_cwt: %s\n", err.msg);
            return NAN;
        }
        double t1 = hd_wall_time();
        if (t1 - t0 < best) best = t1 - t0;
        *npad = w.npad;
        *ridge = hd_cwt_ridge(&w, n / 2);
        hd_cwt_free(&w);
    }
    return best;
}

static double best_spectrum(const double *x, int n, double dt)
{
    double best = INFINITY;
    for (int rep = 0; rep < 5; rep++) {
        hd_spectrum s;
        hd_error err;
        double t0 = hd_wall_time();
        hd_spectrum_compute(x, n, 1, dt, HD_WINDOW_HANN, &s, &err);
        double t1 = hd_wall_time();
        if (t1 - t0 < best) best = t1 - t0;
        hd_spectrum_free(&s);
    }
    return best;
}

int main(void)
{
    static const struct {
        double T, fs, fmin, fmax;
        int nscales;
        const char *note;
    } cases[] = {
        {80, 200, 0.2, 4, 100, "the issue's case"},
        {80, 100, 0.2, 4, 100, "a default run (output.rate 100 Hz)"},
        {80, 200, 0.2, 4, 200, "twice the scales"},
        {80, 200, 0.05, 4, 100, "band down to 0.05 Hz (more zero padding)"},
        {160, 200, 0.2, 4, 100, "twice as long"},
        {80, 1000, 0.2, 20, 100, "1 kHz sampling"},
    };
    printf("Morlet CWT (omega0 = 6, FFT-based, FFTW_ESTIMATE plans), best of 5\n\n");
    cJSON *doc = bench_json_new("bench_cwt", "Morlet CWT and FFT spectrum speed, best of 5 runs");
    cJSON *rows = bench_json_table(doc, "cwt", "wall time of one CWT and one FFT spectrum per case");
    printf("%-6s %-6s %-8s %-12s %-7s %-8s %-10s %-12s %-12s %s\n", "T [s]", "fs", "samples", "band [Hz]", "scales",
           "FFT n", "CWT [ms]", "per scale", "FFT spec.", "note");
    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        int n = (int)lround(cases[c].T * cases[c].fs);
        double dt = 1 / cases[c].fs;
        double *x = malloc((size_t)n * sizeof *x);
        for (int k = 0; k < n; k++) {
            double t = k * dt;
            x[k] = 0.05 * sin(2 * M_PI * (0.5 * t + 0.5 * 0.02 * t * t)) + 0.01 * sin(2 * M_PI * 0.966 * t);
        }
        hd_cwt_params p = {6.0, cases[c].fmin, cases[c].fmax, cases[c].nscales};
        int npad = 0;
        double ridge = 0, tc = best_cwt(x, n, dt, &p, &npad, &ridge), ts = best_spectrum(x, n, dt);
        char band[32];
        snprintf(band, sizeof band, "%g-%g", cases[c].fmin, cases[c].fmax);
        printf("%-6.0f %-6.0f %-8d %-12s %-7d %-8d %-10.1f %-12.3f %-12.3f %s\n", cases[c].T, cases[c].fs, n, band,
               cases[c].nscales, npad, 1e3 * tc, 1e3 * tc / cases[c].nscales, 1e3 * ts, cases[c].note);
        cJSON *r = bench_json_row(rows);
        cJSON_AddNumberToObject(r, "T_s", cases[c].T);
        cJSON_AddNumberToObject(r, "fs_hz", cases[c].fs);
        cJSON_AddNumberToObject(r, "samples", n);
        cJSON_AddNumberToObject(r, "fmin_hz", cases[c].fmin);
        cJSON_AddNumberToObject(r, "fmax_hz", cases[c].fmax);
        cJSON_AddNumberToObject(r, "scales", cases[c].nscales);
        cJSON_AddNumberToObject(r, "fft_n", npad);
        cJSON_AddNumberToObject(r, "cwt_ms", 1e3 * tc);
        cJSON_AddNumberToObject(r, "cwt_per_scale_ms", 1e3 * tc / cases[c].nscales);
        cJSON_AddNumberToObject(r, "spectrum_ms", 1e3 * ts);
        cJSON_AddStringToObject(r, "note", cases[c].note);
        (void)ridge;
        free(x);
    }
    printf("\n(times in ms; 'per scale' is one inverse FFT plus the product and |W|^2 of one scale)\n");
    int bad = bench_json_write(doc, NULL);
    cJSON_Delete(doc);
    return bad ? 1 : 0;
}
