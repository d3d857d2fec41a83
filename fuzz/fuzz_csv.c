/* Fuzz target: the CSV reader behind hoistdyn analyze (hd_csv_read_stream), then what analyze
 * does with a table that reads: the sampling check of the t column, the view of the rope
 * fields, and, for short tables, the analysis of a channel (detrend, FFT, wavelet). */
#include <stdint.h>
#include <stdio.h>

#include "fuzz_common.h"
#include "hd_analyze.h"
#include "hd_csv.h"
#include "hd_rundir.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0 || size > 1 << 20) return 0;
    FILE *f = fmemopen((void *)data, size, "r");
    if (!f) return 0;
    hd_csv t;
    hd_error err = {0};
    hd_status st = hd_csv_read_stream(f, "fuzz.csv", &t, &err);
    fclose(f);
    if (st != HD_OK) {
        fuzz_check_message(&err);
        return 0;
    }
    int tc = hd_csv_find(&t, "t");
    double t0, dt;
    hd_status sampled = tc >= 0 ? hd_uniform_sampling(t.data + tc, t.nrow, t.ncol, &t0, &dt, &err) : HD_EINPUT;
    if (tc >= 0 && sampled != HD_OK) fuzz_check_message(&err);
    if (sampled == HD_OK && t.ncol >= 2 && t.nrow <= 256) {
        hd_analysis_opts o;
        hd_analysis_default_opts(&o);
        o.cwt.nscales = 8;
        o.detrend.window_s = 3 * dt;
        hd_channel_analysis a;
        int c = tc == 0 ? 1 : 0;
        if (hd_analyze_channel(t.data + c, t.nrow, t.ncol, t0, dt, 1.0, &o, &a, &err) == HD_OK) hd_channel_analysis_free(&a);
        else fuzz_check_message(&err);
    }
    hd_field_view v;
    if (hd_field_view_from_csv(&t, &v, &err) != HD_OK) fuzz_check_message(&err);
    hd_csv_free(&t);
    return 0;
}
