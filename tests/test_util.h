/* test_util.h - the few macros every test program uses: each check prints one line, the
 * program ends with "N passed, M failed" and a non-zero status when anything failed. */
#ifndef TEST_UTIL_H
#define TEST_UTIL_H

#include <math.h>
#include <stdio.h>

static int tu_passed, tu_failed;

#define CHECK(cond, ...)                                   \
    do {                                                   \
        int tu_ok_ = (cond);                               \
        printf("%s: ", tu_ok_ ? "ok  " : "FAIL");          \
        printf(__VA_ARGS__);                               \
        printf("\n");                                      \
        if (tu_ok_) tu_passed++;                           \
        else tu_failed++;                                  \
    } while (0)

#define REQUIRE_OK(expr, err)                                                       \
    do {                                                                            \
        if ((expr) != HD_OK) {                                                      \
            printf("FAIL: %s: %s\n", #expr, (err).msg);                             \
            printf("%d passed, %d failed\n", tu_passed, tu_failed + 1);             \
            return 1;                                                               \
        }                                                                           \
    } while (0)

static inline int tu_finish(void)
{
    printf("%d passed, %d failed\n", tu_passed, tu_failed);
    return tu_failed ? 1 : 0;
}

static inline double tu_rel(double a, double b) { return fabs(a - b) / fabs(b); }

/* ||a - b||_2 / ||b||_2 over n samples */
static inline double tu_rel_l2(const double *a, const double *b, int n)
{
    double e = 0, s = 0;
    for (int i = 0; i < n; i++) e += (a[i] - b[i]) * (a[i] - b[i]), s += b[i] * b[i];
    return sqrt(e / s);
}

#endif
