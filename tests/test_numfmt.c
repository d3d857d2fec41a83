/* The CSV number formatter against printf: "%.10g" and "%.6f" on a million values spread
 * over every decade (random mantissas, exact powers of ten, values just below rounding
 * boundaries, zeros, signs, NaN and infinities). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "numfmt.h"
#include "test_util.h"

static uint64_t state = 88172645463325252ULL;
static uint64_t next(void)
{
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
}

int main(void)
{
    long mismatch_g = 0, mismatch_f = 0, n = 0;
    char a[64], b[64];
    char first[160] = "";
    for (long i = 0; i < 1000000; i++) {
        double x;
        switch (i % 4) {
        case 0: /* random bit patterns: every exponent */
            do {
                uint64_t u = next();
                memcpy(&x, &u, sizeof x);
            } while (!isfinite(x));
            break;
        case 1: x = ldexp((double)(next() >> 11), -53) * pow(10, (double)(next() % 40) - 20); break;
        case 2: x = pow(10, (double)(next() % 60) - 30) * (next() % 2 ? 1 : -1); break;
        default: /* on and next to decimal rounding boundaries */
            x = (double)(next() % 100000000000ULL) / pow(10, (double)(next() % 12));
            x = nextafter(x, next() % 2 ? INFINITY : 0);
        }
        numfmt_g10(a, x);
        snprintf(b, sizeof b, "%.10g", x);
        if (strcmp(a, b)) {
            if (!mismatch_g) snprintf(first, sizeof first, "%s vs printf %s", a, b);
            mismatch_g++;
        }
        if (fabs(x) < 1e12) {
            numfmt_f6(a, x);
            snprintf(b, sizeof b, "%.6f", x);
            if (strcmp(a, b)) mismatch_f++;
        }
        n++;
    }
    CHECK(mismatch_g == 0, "%%.10g: %ld of %ld values differ from printf %s", mismatch_g, n, first);
    CHECK(mismatch_f == 0, "%%.6f: %ld values differ from printf", mismatch_f);
    const double special[] = {0.0, -0.0, NAN, INFINITY, -INFINITY, 1e-300, 5e-324, 1.7976931348623157e308,
                              0.0001, 0.00001, 9999999999.5, 999999999.95, 1e10, 123456789012.0};
    int bad = 0;
    for (size_t i = 0; i < sizeof special / sizeof *special; i++) {
        numfmt_g10(a, special[i]);
        snprintf(b, sizeof b, "%.10g", special[i]);
        if (strcmp(a, b)) {
            bad++;
            printf("  %s vs %s\n", a, b);
        }
    }
    CHECK(bad == 0, "special values as printf prints them (%d differ)", bad);
    return tu_finish();
}
