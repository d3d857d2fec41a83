/* campaign_stats.h - statistics of a sampled campaign, per metric: mean, standard deviation
 * (n - 1), quantiles, and the sensitivity of the metric to each sampled key as Spearman's
 * rank correlation and as the standardised regression coefficient of a linear least-squares
 * fit (docs/campaigns.md gives the definitions). */
#ifndef CAMPAIGN_STATS_H
#define CAMPAIGN_STATS_H

#define STATS_MAX_KEYS 16

typedef struct {
    int n;                             /* rows used */
    double mean, sd, q05, q50, q95;
    double rank_corr[STATS_MAX_KEYS];  /* Spearman's rho, average ranks for ties */
    double src[STATS_MAX_KEYS];        /* standardised regression coefficients */
    double r2;                         /* coefficient of determination of that regression */
} metric_stats;

/* The p-quantile of sorted[0..n) by linear interpolation between order statistics
 * (Hyndman and Fan's definition 7: h = (n - 1) p). */
double stats_quantile(const double *sorted, int n, double p);

/* y[0..n) against the k keys x (row i: x[i k .. i k + k)). Entries that cannot be computed
 * (n < 2, a constant key or metric, k >= n for the regression) are NaN. 0, or -1 out of
 * memory. */
int stats_metric(int n, int k, const double *x, const double *y, metric_stats *s);

#endif
