/* Statistics of a sampled campaign (cli/campaign_stats.c, docs/campaigns.md).
 * Without arguments: the functions on data with known answers (quantiles of 1..101, ties in
 * the ranks, an exact linear model whose standardised regression coefficients follow from
 * its coefficients). With DIR: the sweep.json of that campaign against a computation made
 * here from its sweep.csv by other means: long double sums, ranks by counting (O(n^2)),
 * the regression by LAPACK's QR least squares (dgels) on the unscaled keys; and the draws
 * of each key against its distribution (mean and sd within 4 standard errors). */
#include <cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign_stats.h"
#include "test_util.h"

void dgels_(const char *trans, const int *m, const int *n, const int *nrhs, double *a, const int *lda, double *b,
            const int *ldb, double *work, const int *lwork, int *info);

/* ---- known answers ---------------------------------------------------------------------- */

static void known_answers(void)
{
    double v[101];
    for (int i = 0; i < 101; i++) v[i] = i + 1;
    CHECK(stats_quantile(v, 101, 0.05) == 6 && stats_quantile(v, 101, 0.5) == 51 && stats_quantile(v, 101, 0.95) == 96,
          "quantiles of 1..101: 6, 51, 96");
    double two[2] = {1, 2};
    CHECK(stats_quantile(two, 2, 0.5) == 1.5 && stats_quantile(two, 2, 0.95) == 1.95, "quantiles of {1, 2}: 1.5, 1.95");

    double x[3] = {1, 1, 2}, y[3] = {1, 2, 3};
    metric_stats s;
    stats_metric(3, 1, x, y, &s);
    CHECK(fabs(s.rank_corr[0] - 1.5 / sqrt(3.0)) < 1e-15, "tied ranks averaged: rho = 0.866025 (got %.6f)", s.rank_corr[0]);

    /* y = 3 x1 - 2 x2 + 5 exactly, x1 and x2 correlated: SRC_j = b_j sd(x_j) / sd(y), R^2 = 1 */
    enum { N = 50 };
    double X[2 * N], Y[N], m[2] = {0, 0}, q[2] = {0, 0}, my = 0, qy = 0;
    for (int i = 0; i < N; i++) {
        X[2 * i] = sin(1.3 * i), X[2 * i + 1] = 0.5 * sin(1.3 * i) + cos(0.7 * i);
        Y[i] = 3 * X[2 * i] - 2 * X[2 * i + 1] + 5;
    }
    for (int i = 0; i < N; i++) m[0] += X[2 * i] / N, m[1] += X[2 * i + 1] / N, my += Y[i] / N;
    for (int i = 0; i < N; i++) {
        q[0] += pow(X[2 * i] - m[0], 2), q[1] += pow(X[2 * i + 1] - m[1], 2), qy += pow(Y[i] - my, 2);
    }
    stats_metric(N, 2, X, Y, &s);
    double src0 = 3 * sqrt(q[0] / qy), src1 = -2 * sqrt(q[1] / qy);
    CHECK(fabs(s.src[0] - src0) < 1e-12 && fabs(s.src[1] - src1) < 1e-12 && fabs(s.r2 - 1) < 1e-12,
          "exact linear model: SRC %.6f %.6f (want %.6f %.6f), R^2 1 - %.1e", s.src[0], s.src[1], src0, src1, 1 - s.r2);
    CHECK(fabs(s.mean - my) < 1e-13 && fabs(s.sd - sqrt(qy / (N - 1))) < 1e-13, "mean and sd (n - 1)");
    double Z[N];
    for (int i = 0; i < N; i++) Z[i] = pow(X[2 * i], 3);   /* monotone in x1 alone */
    stats_metric(N, 2, X, Z, &s);
    CHECK(fabs(s.rank_corr[0] - 1) < 1e-15, "a monotone function of x1: rho = 1 (got %.17g)", s.rank_corr[0]);
}

/* ---- a campaign's sweep.csv ------------------------------------------------------------- */

enum { MAX_COLS = 64, MAX_ROWS = 100000 };

typedef struct {
    int n_cols, n_rows;
    char name[MAX_COLS][64];
    char **cell;   /* n_rows x n_cols, strings */
} table;

static int read_table(const char *path, table *t)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    static char line[1 << 16];
    t->n_rows = 0;
    t->cell = calloc((size_t)MAX_ROWS * MAX_COLS, sizeof *t->cell);
    for (int r = -1; fgets(line, sizeof line, f) && r < MAX_ROWS; r++) {
        line[strcspn(line, "\n")] = 0;
        int c = 0;
        char *p = line;
        while (c < MAX_COLS) {
            char *comma = *p == '"' ? NULL : strchr(p, ',');   /* the quoted error is the last cell */
            if (comma) *comma = 0;
            if (r < 0) {
                size_t l = strlen(p) < sizeof t->name[c] ? strlen(p) : sizeof t->name[c] - 1;
                memcpy(t->name[c], p, l);
                t->name[c][l] = 0;
            }
            if (r >= 0) t->cell[(size_t)r * MAX_COLS + c] = strdup(p);
            c++;
            if (!comma) break;
            p = comma + 1;
        }
        if (r < 0) t->n_cols = c;
        else t->n_rows = r + 1;
    }
    fclose(f);
    return 0;
}

static void free_table(table *t)
{
    for (int r = 0; r < t->n_rows; r++)
        for (int c = 0; c < MAX_COLS; c++) free(t->cell[(size_t)r * MAX_COLS + c]);
    free(t->cell);
}

static int column(const table *t, const char *name)
{
    for (int c = 0; c < t->n_cols; c++)
        if (!strcmp(t->name[c], name)) return c;
    return -1;
}

static double num(const table *t, int r, int c)
{
    const char *s = t->cell[(size_t)r * MAX_COLS + c];
    return s && *s ? strtod(s, NULL) : NAN;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double direct_quantile(double *v, int n, double p)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    double h = (n - 1) * p;
    int i = (int)h;
    return i + 1 < n ? v[i] * (1 - (h - i)) + v[i + 1] * (h - i) : v[n - 1];
}

static void direct_mean_sd(const double *v, int n, double *mean, double *sd)
{
    long double s = 0, q = 0;
    for (int i = 0; i < n; i++) s += v[i];
    for (int i = 0; i < n; i++) q += ((long double)v[i] - s / n) * ((long double)v[i] - s / n);
    *mean = (double)(s / n), *sd = (double)sqrtl(q / (n - 1));
}

/* Spearman by counting: rank_i = 1 + #{v_j < v_i} + (#{v_j == v_i} - 1) / 2. */
static double direct_spearman(const double *a, const double *b, int n)
{
    double *ra = malloc((size_t)n * sizeof *ra), *rb = malloc((size_t)n * sizeof *rb);
    for (int i = 0; i < n; i++) {
        int la = 0, ea = 0, lb = 0, eb = 0;
        for (int j = 0; j < n; j++) {
            la += a[j] < a[i], ea += a[j] == a[i];
            lb += b[j] < b[i], eb += b[j] == b[i];
        }
        ra[i] = 1 + la + (ea - 1) / 2.0, rb[i] = 1 + lb + (eb - 1) / 2.0;
    }
    double ma, sa, mb, sb;
    direct_mean_sd(ra, n, &ma, &sa);
    direct_mean_sd(rb, n, &mb, &sb);
    long double s = 0;
    for (int i = 0; i < n; i++) s += (ra[i] - ma) * (rb[i] - mb);
    free(ra);
    free(rb);
    return (double)(s / (n - 1)) / (sa * sb);
}

static double json_num(const cJSON *o, const char *a, const char *b)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(o, a);
    if (b) x = cJSON_GetObjectItemCaseSensitive(x, b);
    return cJSON_IsNumber(x) ? x->valuedouble : NAN;
}


/* The draws of key column c against the distribution text of sweep.json. */
static void check_draws(const table *t, int c, const char *key, const char *dist)
{
    int n = t->n_rows;
    double *v = malloc((size_t)n * sizeof *v), p1, p2, mean, sd;
    char kind[16] = "";
    if (sscanf(dist, "%15[a-z](%lf,%lf)", kind, &p1, &p2) != 3) {
        CHECK(0, "%s: distribution '%s' not understood", key, dist);
        free(v);
        return;
    }
    int inside = 1;
    for (int i = 0; i < n; i++) {
        v[i] = num(t, i, c);
        if (!strcmp(kind, "lognormal")) v[i] = log(v[i]);
        if (!strcmp(kind, "uniform")) inside &= v[i] > p1 && v[i] < p2;
    }
    direct_mean_sd(v, n, &mean, &sd);
    double want_m = p1, want_sd = p2;   /* normal; lognormal: of ln x */
    if (!strcmp(kind, "uniform")) want_m = 0.5 * (p1 + p2), want_sd = (p2 - p1) / sqrt(12.0);
    double se_m = 4 * want_sd / sqrt(n), se_sd = 4 * want_sd / sqrt(2.0 * n);
    CHECK(inside && fabs(mean - want_m) < se_m && fabs(sd - want_sd) < se_sd,
          "%s ~ %s: %s mean %.6g (want %.6g +- %.2g), sd %.6g (want %.6g +- %.2g)%s", key, dist,
          strcmp(kind, "lognormal") ? "" : "ln:", mean, want_m, se_m, sd, want_sd, se_sd, inside ? "" : ", OUTSIDE (a,b)");
    free(v);
}

static void check_metric(const table *t, const cJSON *st, int c, int k, const int *kc, char names[][64])
{
    int n = 0, failed = column(t, "failed");
    double *y = malloc((size_t)t->n_rows * sizeof *y), *x = malloc((size_t)t->n_rows * (size_t)k * sizeof *x);
    for (int i = 0; i < t->n_rows; i++) {
        double v = num(t, i, c);
        if (num(t, i, failed) != 0 || !isfinite(v)) continue;
        for (int j = 0; j < k; j++) x[(size_t)n * k + j] = num(t, i, kc[j]);
        y[n++] = v;
    }
    const cJSON *m = cJSON_GetObjectItemCaseSensitive(st, t->name[c]);
    double mean, sd;
    direct_mean_sd(y, n, &mean, &sd);
    double *sorted = malloc((size_t)n * sizeof *sorted);
    memcpy(sorted, y, (size_t)n * sizeof *y);
    double q05 = direct_quantile(sorted, n, 0.05), q50 = direct_quantile(sorted, n, 0.5),
           q95 = direct_quantile(sorted, n, 0.95);
    /* sweep.csv holds 10 significant digits, so every number computed here from it may be
     * off by the effect of perturbing each value by up to eps |y|max */
    double eps = 6e-10, ymax = 0;
    for (int i = 0; i < n; i++) ymax = fmax(ymax, fabs(y[i]));
    double tol = eps * ymax;
    int good = json_num(m, "n", NULL) == n && fabs(json_num(m, "mean", NULL) - mean) <= tol &&
               fabs(json_num(m, "sd", NULL) - sd) <= tol && fabs(json_num(m, "q05", NULL) - q05) <= tol &&
               fabs(json_num(m, "q50", NULL) - q50) <= tol && fabs(json_num(m, "q95", NULL) - q95) <= tol;
    /* regression: least squares of y on [1, x] by QR, then b_j sd(x_j) / sd(y) */
    int rows = n, cols = k + 1, one = 1, info, lwork = 64 * (k + 1) + n;
    double *A = malloc((size_t)n * (size_t)cols * sizeof *A), *b = malloc((size_t)n * sizeof *b),
           *work = malloc((size_t)lwork * sizeof *work);
    for (int i = 0; i < n; i++) {
        A[i] = 1;
        for (int j = 0; j < k; j++) A[(size_t)(j + 1) * n + i] = x[(size_t)i * k + j];
        b[i] = y[i];
    }
    dgels_("N", &rows, &cols, &one, A, &rows, b, &rows, work, &lwork, &info);
    double worst_rho = 0, worst_src = 0, ssres = 0;
    for (int i = k + 1; i < n; i++) ssres += b[i] * b[i];
    double r2 = 1 - ssres / (sd * sd * (n - 1));
    for (int j = 0; j < k; j++) {
        double *xj = malloc((size_t)n * sizeof *xj), mx, sx;
        for (int i = 0; i < n; i++) xj[i] = x[(size_t)i * k + j];
        direct_mean_sd(xj, n, &mx, &sx);
        double rho = direct_spearman(xj, y, n), src = b[j + 1] * sx / sd;
        worst_rho = fmax(worst_rho, fabs(json_num(cJSON_GetObjectItemCaseSensitive(m, "rank_correlation"), names[j], NULL) - rho));
        worst_src = fmax(worst_src, fabs(json_num(cJSON_GetObjectItemCaseSensitive(m, "src"), names[j], NULL) - src));
        free(xj);
    }
    double dr2 = fabs(json_num(m, "src_r2", NULL) - r2);
    /* rho: exact ranks unless the 10 printed digits tie two values; SRC and R^2: the
     * perturbation relative to the spread of the metric */
    double tol_src = 3 * tol / sd + 1e-12;
    CHECK(info == 0 && good && worst_rho < 1e-12 && worst_src < tol_src && dr2 < tol_src,
          "%-24s n %3d mean %.6g sd %.4g q05/50/95 %.4g %.4g %.4g (within %.1e); rho, SRC, R^2 off by %.1e, %.1e, %.1e "
          "(SRC within %.1e)", t->name[c], n, mean, sd, q05, q50, q95, tol, worst_rho, worst_src, dr2, tol_src);
    free(A), free(b), free(work), free(sorted), free(x), free(y);
}

static void campaign(const char *dir)
{
    char path[4096];
    table t;
    snprintf(path, sizeof path, "%s/sweep.csv", dir);
    if (read_table(path, &t)) {
        CHECK(0, "cannot read %s", path);
        return;
    }
    snprintf(path, sizeof path, "%s/sweep.json", dir);
    FILE *f = fopen(path, "r");
    static char text[1 << 22];
    size_t len = f ? fread(text, 1, sizeof text - 1, f) : 0;
    if (f) fclose(f);
    text[len] = 0;
    cJSON *doc = cJSON_Parse(text);
    const cJSON *st = cJSON_GetObjectItemCaseSensitive(doc, "statistics"), *keys = cJSON_GetObjectItemCaseSensitive(doc, "keys");
    CHECK(st && keys && t.n_rows > 0, "%s: %d rows, statistics and keys in sweep.json", dir, t.n_rows);
    if (!st || !keys) {
        cJSON_Delete(doc);
        free_table(&t);
        return;
    }
    int k = 0, kc[16];
    char names[16][64];
    const cJSON *key;
    cJSON_ArrayForEach(key, keys) {
        const char *name = cJSON_GetObjectItemCaseSensitive(key, "key")->valuestring;
        snprintf(names[k], sizeof names[k], "%s", name);
        kc[k] = column(&t, name);
        check_draws(&t, kc[k], name, cJSON_GetObjectItemCaseSensitive(key, "distribution")->valuestring);
        k++;
    }
    int checked = 0;
    for (int c = column(&t, "failed") + 1; c < column(&t, "t_reached"); c++) {
        if (!strcmp(t.name[c], "wall_s") || !strcmp(t.name[c], "steps")) continue;
        if (!cJSON_GetObjectItemCaseSensitive(st, t.name[c])) continue;   /* no finite value */
        check_metric(&t, st, c, k, kc, names);
        checked++;
    }
    CHECK(checked >= 10, "%d metrics checked", checked);
    cJSON_Delete(doc);
    free_table(&t);
}

int main(int argc, char **argv)
{
    known_answers();
    if (argc > 1) campaign(argv[1]);
    return tu_finish();
}
