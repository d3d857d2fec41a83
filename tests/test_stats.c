/* Vibration statistics (analysis/hd_stats.h) and the run-folder reader (hd_csv.h,
 * hd_rundir.h): the loop-axis mapping of the four sections, the envelope and dangerous-section
 * histogram on a synthetic field whose maximum is put at known places, Q_total and S_total
 * against a direct computation, the traditional variant (sections 1 and 4 only), and fields.csv
 * read back into the same view. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "hd_analyze.h"
#include "hd_manifest.h"
#include "hd_rundir.h"
#include "test_util.h"

#define PTS 21
#define NT 60
#define NB 200

static double noise(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / (double)(1u << 23) - 1.0;
}

/* Row layout of hd_observe: per section [u(PTS) y(PTS) P(PTS)], sections 1..4. */
static double field[NT][4 * 3 * PTS], times[NT];

/* the loudest point of the left side at sample k: (slot, j) */
static void left_peak(int k, int *slot, int *j)
{
    if (k < 30) *slot = 1, *j = 0;        /* pulley end of the compensating rope: position 1 */
    else if (k < 50) *slot = 0, *j = 5;   /* lifting rope at xi = 0.25: position 0.125 */
    else *slot = 0, *j = PTS - 1;         /* the conveyance: position 0.5 */
}

static void make_field(void)
{
    unsigned seed = 5;
    for (int k = 0; k < NT; k++) {
        times[k] = 0.1 * k;
        for (int c = 0; c < 4 * 3 * PTS; c++) field[k][c] = 0.01 * noise(&seed);
        int s, j;
        left_peak(k, &s, &j);
        field[k][s * 3 * PTS + j] = k % 2 ? 0.3 : -0.3;        /* sign must not matter */
        field[k][2 * 3 * PTS + 10] = 0.2;                        /* right side: S3 at xi = 0.5 -> 0.75 */
        field[k][2 * 3 * PTS + PTS + 3] = 5.0;                   /* a lateral value: must be ignored */
    }
}

static hd_field_view view(int traditional)
{
    hd_field_view v = {NT, PTS, 4 * 3 * PTS, times, 1, {NULL, NULL, NULL, NULL}};
    for (int s = 0; s < 4; s++)
        if (!traditional || s == 0 || s == 3) v.u[s] = &field[0][s * 3 * PTS];
    return v;
}

static void positions(void)
{
    CHECK(hd_loop_position(0, 0, PTS) == 0 && hd_loop_position(0, PTS - 1, PTS) == 0.5 &&
              hd_loop_position(1, PTS - 1, PTS) == 0.5 && hd_loop_position(1, 0, PTS) == 1.0 &&
              hd_loop_position(3, 0, PTS) == 0 && hd_loop_position(2, 0, PTS) == 1.0 &&
              fabs(hd_loop_position(1, 5, PTS) - 0.875) < 1e-15,
          "loop axis: drum end 0, conveyance 0.5 from both ropes, pulley end 1; S2 xi = 0.25 at 0.875");
    CHECK(hd_loop_side(0) == HD_SIDE_LEFT && hd_loop_side(1) == HD_SIDE_LEFT && hd_loop_side(2) == HD_SIDE_RIGHT &&
              hd_loop_side(3) == HD_SIDE_RIGHT,
          "sections 1, 2 on the left (C1), 3, 4 on the right (C2)");
    CHECK(hd_loop_bin(0, NB) == 0 && hd_loop_bin(0.125, NB) == 25 && hd_loop_bin(0.5, NB) == 100 &&
              hd_loop_bin(1.0, NB) == NB - 1 && hd_loop_bin(0.4999, NB) == 99,
          "bins: 0 -> 0, 0.125 -> 25, 0.5 -> 100, 1 -> %d (last bin closed)", NB - 1);
}

static void envelope_and_histogram(void)
{
    hd_field_view v = view(0);
    int bad = 0;
    for (int k = 0; k < NT; k++) {
        hd_side_max m[2];
        hd_envelope_at(&v, k, m);
        int s, j;
        left_peak(k, &s, &j);
        if (m[0].slot != s || m[0].j != j || m[0].amp != 0.3 || m[1].slot != 2 || m[1].j != 10 || m[1].amp != 0.2) bad++;
    }
    CHECK(bad == 0, "envelope: the largest |u| of each side found at every sample, lateral values ignored (%d wrong)", bad);
    long left[NB], right[NB];
    hd_error err;
    hd_dangerous_sections(&v, NB, left, right, &err);
    long tl = 0, tr = 0;
    for (int b = 0; b < NB; b++) tl += left[b], tr += right[b];
    CHECK(left[NB - 1] == 30 && left[25] == 20 && left[100] == 10 && tl == NT,
          "left histogram: 30 at the pulley end (bin %d), 20 at 0.125 (bin 25), 10 at the conveyance (bin 100), %ld in all",
          NB - 1, tl);
    CHECK(right[150] == NT && tr == NT, "right histogram: all %d samples at 0.75 (bin 150)", NT);
    CHECK(hd_dangerous_sections(&v, 0, left, right, &err) == HD_EINPUT, "zero bins refused: %s", err.msg);
}

static void q_and_s(void)
{
    hd_field_view v = view(0);
    double body[2][NT];
    for (int k = 0; k < NT; k++) body[0][k] = 0.05 * sin(k), body[1][k] = 0.02 + 0.01 * cos(3 * k);
    const double *bp[2] = {body[0], body[1]};
    hd_qs q;
    hd_qs_compute(&v, 2, bp, &q);
    /* direct: collect every value, then the textbook formulas */
    double vals[NT * (4 * PTS + 2)], sum = 0, sq = 0;
    long n = 0;
    for (int k = 0; k < NT; k++) {
        for (int s = 0; s < 4; s++)
            for (int j = 0; j < PTS; j++) vals[n++] = field[k][s * 3 * PTS + j];
        vals[n++] = body[0][k], vals[n++] = body[1][k];
    }
    for (long i = 0; i < n; i++) sum += vals[i], sq += vals[i] * vals[i];
    double mean = sum / n, var = 0;
    for (long i = 0; i < n; i++) var += (vals[i] - mean) * (vals[i] - mean);
    double S = sqrt(var / (n - 1));
    CHECK(q.n_values == n && q.n_points == 4 * PTS + 2, "Q/S: %ld values from %d observation points", q.n_values, q.n_points);
    CHECK(tu_rel(q.Q_total, sq) < 1e-13, "Q_total = %.12g, direct %.12g", q.Q_total, sq);
    CHECK(tu_rel(q.S_total, S) < 1e-13, "S_total = %.12g, direct %.12g", q.S_total, S);

    /* through hd_analyze_fields without detrending, with the bodies given at the field times */
    hd_analysis_opts o;
    hd_analysis_default_opts(&o);
    o.detrend.kind = HD_DETREND_NONE;
    hd_body_channel bc[2] = {{"b0", body[0], NT, 1, 0, 0.1}, {"b1", body[1], NT, 1, 0, 0.1}};
    hd_field_analysis fa;
    hd_error err;
    hd_status st = hd_analyze_fields(&v, 2, bc, &o, &fa, &err);
    CHECK(st == HD_OK && tu_rel(fa.qs.Q_total, sq) < 1e-13 && tu_rel(fa.qs_raw.S_total, S) < 1e-13 &&
              fa.count[0][NB - 1] == 30 && fa.amp[1][7] == 0.2 && fabs(fa.pos[1][7] - 0.75) < 1e-15,
          "hd_analyze_fields (no detrending) gives the same Q, S, histogram and envelope");
    hd_field_analysis_free(&fa);
    o.detrend.kind = HD_DETREND_MEAN;
    st = hd_analyze_fields(&v, 2, bc, &o, &fa, &err);
    CHECK(st == HD_OK && fabs(fa.qs.mean) < 1e-15 && tu_rel(fa.qs_raw.Q_total, sq) < 1e-13 && fa.qs.Q_total < sq,
          "with the mean removed per point: mean %.1e, Q_total %.6g below the raw %.6g", fa.qs.mean, fa.qs.Q_total, sq);
    CHECK(field[3][0] != field[3][0] + 1 && fabs(field[0][2 * 3 * PTS + 10] - 0.2) < 1e-15, "the input field is not changed");
    hd_field_analysis_free(&fa);
}

static void traditional(void)
{
    hd_field_view v = view(1);
    long left[NB], right[NB], tl = 0, beyond = 0;
    hd_error err;
    hd_dangerous_sections(&v, NB, left, right, &err);
    for (int b = 0; b < NB; b++) {
        tl += left[b];
        if (b > NB / 2) beyond += left[b] + right[b];
    }
    /* without S2 the left maximum is the S1 point at 0.125 or the car, or (while the spike sat
     * on S2) the largest noise value somewhere on S1 */
    CHECK(tl == NT && left[25] >= 20 && left[100] >= 10 && beyond == 0,
          "traditional variant: every sample counted on the lifting rope (%ld), the spikes at 0.125 (%ld) and the car (%ld), none beyond 0.5",
          tl, left[25], left[100]);
    hd_qs q;
    hd_qs_compute(&v, 0, NULL, &q);
    CHECK(q.n_points == 2 * PTS && q.n_values == 2L * PTS * NT, "traditional Q/S over %d points (sections 1 and 4)", q.n_points);
}

/* Writes a fields.csv as `hoistdyn run` does, for the given sections. */
static int write_fields(const char *path, int traditional)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    const char *kind[3] = {"u", "y", "P"};
    fputs("t", f);
    for (int s = 0; s < 4; s++) {
        if (traditional && (s == 1 || s == 2)) continue;
        for (int q = 0; q < 3; q++)
            for (int j = 0; j < PTS; j++) fprintf(f, ",S%d_%s_%.3f", s + 1, kind[q], (double)j / (PTS - 1));
    }
    fputc('\n', f);
    for (int k = 0; k < NT; k++) {
        fprintf(f, "%.6f", times[k]);
        for (int s = 0; s < 4; s++) {
            if (traditional && (s == 1 || s == 2)) continue;
            for (int c = 0; c < 3 * PTS; c++) fprintf(f, ",%.17g", field[k][s * 3 * PTS + c]);
        }
        fputc('\n', f);
        if (k == 10) fputs("\n", f);   /* a blank line is skipped */
    }
    return fclose(f);
}

static void csv_round_trip(void)
{
    char dir[] = "/tmp/hd_test_stats_XXXXXX", path[256];
    if (!mkdtemp(dir)) {
        CHECK(0, "mkdtemp");
        return;
    }
    snprintf(path, sizeof path, "%s/fields.csv", dir);
    for (int trad = 0; trad < 2; trad++) {
        write_fields(path, trad);
        hd_csv t;
        hd_error err;
        hd_field_view v;
        if (hd_csv_read(path, &t, &err) != HD_OK || hd_field_view_from_csv(&t, &v, &err) != HD_OK) {
            CHECK(0, "reading %s: %s", path, err.msg);
            continue;
        }
        int bad = 0;
        for (int s = 0; s < 4; s++) {
            int present = !trad || s == 0 || s == 3;
            if (!present != !v.u[s]) bad++;
            for (int k = 0; present && v.u[s] && k < NT; k++)
                for (int j = 0; j < PTS; j++)
                    if (hd_field_u(&v, s, k, j) != field[k][s * 3 * PTS + j]) bad++;
        }
        CHECK(t.nrow == NT && v.points == PTS && v.n_t == NT && bad == 0,
              "%s fields.csv read back: %d rows, %d points, every u value in its section (%d wrong)",
              trad ? "traditional" : "tensioned", t.nrow, v.points, bad);
        long left[NB], right[NB], ml[NB], mr[NB];
        hd_field_view mem = view(trad);
        hd_dangerous_sections(&v, NB, left, right, &err);
        hd_dangerous_sections(&mem, NB, ml, mr, &err);
        CHECK(!memcmp(left, ml, sizeof ml) && !memcmp(right, mr, sizeof mr), "and its histogram is the one computed in memory");
        hd_csv_free(&t);
    }
    FILE *f = fopen(path, "w");
    fputs("t,a,b\n0,1,2\n0.1,1,x\n", f);
    fclose(f);
    hd_csv t;
    hd_error err;
    CHECK(hd_csv_read(path, &t, &err) == HD_EINPUT && strstr(err.msg, ":3:"), "a bad field is refused with its line: %s", err.msg);
    f = fopen(path, "w");
    fputs("t,a,b\n0,1\n", f);
    fclose(f);
    CHECK(hd_csv_read(path, &t, &err) == HD_EINPUT, "a short row is refused: %s", err.msg);
    remove(path);
    hd_rundir r;
    CHECK(hd_rundir_load(dir, &r, &err) == HD_EINPUT && strstr(err.msg, "incomplete"),
          "a folder without manifest.json is not a (complete) run folder: %s", err.msg);
    CHECK(hd_rundir_load("/nonexistent/run", &r, &err) == HD_EINPUT, "nor a missing folder: %s", err.msg);
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    f = fopen(path, "w");
    fputs("t,v,C1_U_dyn\n0,0,0\n0.01,1,0\n0.03,2,0\n", f);
    fclose(f);
    char rec[300];
    snprintf(rec, sizeof rec, "%s/run.json", dir);
    f = fopen(rec, "w");
    fputs("{\"scenario\": {\"system\": {\"variant\": \"traditional\"}}}\n", f);
    fclose(f);
    hd_manifest *m = calloc(1, sizeof *m);
    snprintf(m->kind, sizeof m->kind, "run");
    m->n = 2;
    hd_manifest_entry_of(dir, "timeseries.csv", "run", &m->e[0], &err);
    hd_manifest_entry_of(dir, "run.json", "run", &m->e[1], &err);
    hd_manifest_write(dir, m, &err);
    CHECK(hd_rundir_load(dir, &r, &err) == HD_EINPUT && strstr(err.msg, "uniformly"), "an uneven time column is refused: %s", err.msg);
    f = fopen(path, "w");
    fputs("t,v,C1_U_dyn\n0,0,0\n0.01,13.66,0\n0.02,13.66,0\n", f);
    fclose(f);
    CHECK(hd_rundir_load(dir, &r, &err) == HD_EINPUT && strstr(err.msg, "does not match"),
          "a time series changed after its manifest was written is refused: %s", err.msg);
    hd_manifest_entry_of(dir, "timeseries.csv", "run", &m->e[0], &err);
    hd_manifest_write(dir, m, &err);
    CHECK(hd_rundir_load(dir, &r, &err) == HD_OK && r.has_record && !r.has_fields && !r.tensioned &&
              fabs(hd_rundir_excitation_freq(&r) - 13.66 / (2 * M_PI * 2.25)) < 1e-12,
          "a time series with a minimal run.json loads: default R_d, no fields, f_e = %.4f Hz", hd_rundir_excitation_freq(&r));
    free(m);
    remove(rec);
    snprintf(rec, sizeof rec, "%s/manifest.json", dir);
    remove(rec);
    hd_rundir_free(&r);
    remove(path);
    rmdir(dir);
}

int main(void)
{
    make_field();
    positions();
    envelope_and_histogram();
    q_and_s();
    traditional();
    csv_round_trip();
    return tu_finish();
}
