/* The time step's dense kernels (hd_kernels.h) against plain loops: the max-norm with its
 * NaN and infinity semantics at every position and length (the integrator's failure tests
 * rely on them, and the kernels are compiled with reassociation, under which x * 0 must
 * still give NaN for a NaN or an infinity), and the matrix-vector products at sizes that
 * exercise the four-column blocks and their remainders. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hd_kernels.h"
#include "test_util.h"

static double naive_norm(int n, const double *x)
{
    double m = 0;
    for (int i = 0; i < n; i++) m = fabs(x[i]) > m ? fabs(x[i]) : m;
    return m;
}

int main(void)
{
    double x[16];
    int bad_max = 0, bad_nan = 0, bad_inf = 0;
    for (int n = 1; n <= 13; n++) {
        for (int i = 0; i < n; i++) x[i] = ((i * 7919) % 13 - 6) * 0.37;
        if (hd_norm_inf(n, x) != naive_norm(n, x)) bad_max++;
        for (int p = 0; p < n; p++) {
            double keep = x[p];
            x[p] = NAN;
            if (!isnan(hd_norm_inf(n, x))) bad_nan++;
            x[p] = -INFINITY;
            if (hd_norm_inf(n, x) != INFINITY) bad_inf++;
            x[p] = keep;
        }
    }
    CHECK(bad_max == 0, "hd_norm_inf equals the plain max |x_i| for n = 1..13 (%d differ)", bad_max);
    CHECK(bad_nan == 0, "a NaN anywhere gives NaN (%d positions missed)", bad_nan);
    CHECK(bad_inf == 0, "an infinity anywhere gives infinity (%d positions missed)", bad_inf);

    int bad_mv = 0;
    for (int m = 1; m <= 11; m += 3)
        for (int n = 1; n <= 11; n++) {
            double A[121], v[11], w[11], y[11], z[11];
            for (int k = 0; k < m * n; k++) A[k] = sin(1.0 + k);
            for (int j = 0; j < n; j++) v[j] = cos(2.0 * j);
            for (int i = 0; i < m; i++) w[i] = cos(3.0 * i + 1);
            for (int i = 0; i < m; i++) y[i] = 0.5;
            for (int j = 0; j < n; j++) z[j] = -0.25;
            hd_gemv_add(m, n, A, v, y);
            hd_gemtv_add(m, n, A, w, z);
            for (int i = 0; i < m; i++) {
                double s = 0.5;
                for (int j = 0; j < n; j++) s += A[(size_t)j * m + i] * v[j];
                if (fabs(s - y[i]) > 1e-14 * (1 + fabs(s))) bad_mv++;
            }
            for (int j = 0; j < n; j++) {
                double s = -0.25;
                for (int i = 0; i < m; i++) s += A[(size_t)j * m + i] * w[i];
                if (fabs(s - z[j]) > 1e-14 * (1 + fabs(s))) bad_mv++;
            }
        }
    CHECK(bad_mv == 0, "hd_gemv_add and hd_gemtv_add equal the plain sums to 1e-14 at every size (%d differ)", bad_mv);
    return tu_finish();
}
