/* Statistics with plain two-pass sums: campaigns have thousands of rows, not millions. */
#include "campaign_stats.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double stats_quantile(const double *sorted, int n, double p)
{
    if (n < 1) return NAN;
    double h = (n - 1) * p;
    int lo = (int)floor(h);
    if (lo >= n - 1) return sorted[n - 1];
    return sorted[lo] + (h - lo) * (sorted[lo + 1] - sorted[lo]);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

typedef struct {
    double v;
    int i;
} indexed;

static int cmp_indexed(const void *a, const void *b)
{
    return cmp_double(&((const indexed *)a)->v, &((const indexed *)b)->v);
}

/* Ranks 1..n of v (stride apart), ties sharing the average of their ranks. */
static int ranks(int n, const double *v, int stride, double *rank)
{
    indexed *t = malloc((size_t)n * sizeof *t);
    if (!t) return -1;
    for (int i = 0; i < n; i++) t[i] = (indexed){v[(size_t)i * stride], i};
    qsort(t, (size_t)n, sizeof *t, cmp_indexed);
    for (int a = 0; a < n;) {
        int b = a;
        while (b + 1 < n && t[b + 1].v == t[a].v) b++;
        for (int c = a; c <= b; c++) rank[t[c].i] = 0.5 * (a + b) + 1;
        a = b + 1;
    }
    free(t);
    return 0;
}

static void mean_sd(int n, const double *v, int stride, double *mean, double *sd)
{
    double s = 0, q = 0;
    for (int i = 0; i < n; i++) s += v[(size_t)i * stride];
    *mean = s / n;
    for (int i = 0; i < n; i++) {
        double d = v[(size_t)i * stride] - *mean;
        q += d * d;
    }
    *sd = n > 1 ? sqrt(q / (n - 1)) : NAN;
}

static double pearson(int n, const double *a, const double *b)
{
    double ma, sa, mb, sb, s = 0;
    mean_sd(n, a, 1, &ma, &sa);
    mean_sd(n, b, 1, &mb, &sb);
    if (!(sa > 0 && sb > 0)) return NAN;
    for (int i = 0; i < n; i++) s += (a[i] - ma) * (b[i] - mb);
    return s / ((n - 1) * sa * sb);
}

/* Solves A z = r (k x k, overwritten) by Gaussian elimination with partial pivoting; -1 when
 * A is singular to working precision. */
static int solve(int k, double *A, double *r)
{
    for (int c = 0; c < k; c++) {
        int p = c;
        for (int i = c + 1; i < k; i++)
            if (fabs(A[i * k + c]) > fabs(A[p * k + c])) p = i;
        if (!(fabs(A[p * k + c]) > 1e-12)) return -1;
        for (int j = 0; j < k; j++) {
            double t = A[c * k + j];
            A[c * k + j] = A[p * k + j], A[p * k + j] = t;
        }
        double t = r[c];
        r[c] = r[p], r[p] = t;
        for (int i = c + 1; i < k; i++) {
            double f = A[i * k + c] / A[c * k + c];
            for (int j = c; j < k; j++) A[i * k + j] -= f * A[c * k + j];
            r[i] -= f * r[c];
        }
    }
    for (int c = k - 1; c >= 0; c--) {
        for (int j = c + 1; j < k; j++) r[c] -= A[c * k + j] * r[j];
        r[c] /= A[c * k + c];
    }
    return 0;
}

/* Standardised regression coefficients: the least-squares fit of the standardised metric on
 * the standardised keys, from the normal equations in correlation form R_xx b = r_xy. */
static void regression(int n, int k, const double *x, const double *y, metric_stats *s)
{
    double A[STATS_MAX_KEYS * STATS_MAX_KEYS], r[STATS_MAX_KEYS], mx[STATS_MAX_KEYS], sx[STATS_MAX_KEYS], my, sy;
    s->r2 = NAN;
    for (int j = 0; j < k; j++) s->src[j] = NAN;
    if (n <= k + 1) return;
    mean_sd(n, y, 1, &my, &sy);
    for (int j = 0; j < k; j++) {
        mean_sd(n, x + j, k, &mx[j], &sx[j]);
        if (!(sx[j] > 0)) return;
    }
    if (!(sy > 0)) return;
    for (int a = 0; a < k; a++) {
        double sr = 0;
        for (int i = 0; i < n; i++) sr += (x[(size_t)i * k + a] - mx[a]) * (y[i] - my);
        r[a] = sr / ((n - 1) * sx[a] * sy);
        for (int b = 0; b < k; b++) {
            double sab = 0;
            for (int i = 0; i < n; i++) sab += (x[(size_t)i * k + a] - mx[a]) * (x[(size_t)i * k + b] - mx[b]);
            A[a * k + b] = sab / ((n - 1) * sx[a] * sx[b]);
        }
    }
    double rxy[STATS_MAX_KEYS];
    memcpy(rxy, r, (size_t)k * sizeof *r);
    if (solve(k, A, r)) return;
    s->r2 = 0;
    for (int j = 0; j < k; j++) s->src[j] = r[j], s->r2 += r[j] * rxy[j];
}

int stats_metric(int n, int k, const double *x, const double *y, metric_stats *s)
{
    memset(s, 0, sizeof *s);
    s->n = n;
    double *buf = malloc((size_t)(n > 0 ? n : 1) * 3 * sizeof *buf);
    if (!buf) return -1;
    double *sorted = buf, *ry = buf + n, *rx = buf + 2 * n;
    if (n > 0) mean_sd(n, y, 1, &s->mean, &s->sd);
    else s->mean = s->sd = NAN;
    memcpy(sorted, y, (size_t)n * sizeof *y);
    qsort(sorted, (size_t)n, sizeof *sorted, cmp_double);
    s->q05 = stats_quantile(sorted, n, 0.05);
    s->q50 = stats_quantile(sorted, n, 0.50);
    s->q95 = stats_quantile(sorted, n, 0.95);
    int bad = n > 0 && ranks(n, y, 1, ry);
    for (int j = 0; j < k; j++) {
        s->rank_corr[j] = NAN;
        if (n > 1 && !bad && !ranks(n, x + j, k, rx)) s->rank_corr[j] = pearson(n, rx, ry);
    }
    regression(n, k, x, y, s);
    free(buf);
    return bad ? -1 : 0;
}
