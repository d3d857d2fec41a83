/*
 * test_ref.c: self-check of the hd_ref reference library.
 *
 * Each reference is checked against published numbers (MODEL.md 11) and
 * against a second, independent route: a lumped-mass finite-element model
 * (second-order finite differences) whose eigenvalues are counted by
 * Sylvester's law of inertia on a banded LDL^T, the Bessel determinant in
 * the brief's own form, and limits (constant tension, infinite stiffness).
 * Last line: "N passed, M failed"; exit status non-zero on any failure.
 */
#define _XOPEN_SOURCE 700 /* j0, y0 for the independent determinant check */
#define _DEFAULT_SOURCE

#include "hd_ref.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "../test_util.h"

#define PI 3.14159265358979323846
#define RHO 38.24 /* 4 x 9.56 kg/m */
#define G 9.81
#define MC 61000.0
#define MP 4000.0
#define RP 2.25


static double rel(double a, double b)
{
    return fabs(a - b) / fabs(b);
}

static double section_EA(void)
{
    return 4.0 * 1.02e11 * PI * 0.048 * 0.048 / 4.0;
}

/* The loop when C1's lifting rope is l1 (MODEL.md 3): s = 853 - l1,
 * l4 = 30 + s, l2 = 883 - l1, l3 = 883 - l4. */
static hd_ref_loop loop_at(double l1, int tensioned)
{
    double s = 853.0 - l1, l4 = 30.0 + s;
    hd_ref_loop p = {{l1, 883.0 - l1, 883.0 - l4, l4}, RHO, section_EA(),
                     MC, MC, MP, MP * RP * RP / 2.0, RP, tensioned};
    return p;
}

/* ------------------------------------------------------------------------ */
/* Banded symmetric FE machinery (half bandwidth 2), independent of hd_ref. */
/* ------------------------------------------------------------------------ */

#define BW 2

typedef struct {
    int n;
    double *K, *M; /* K[i * (BW + 1) + t] = K(i, i + t) */
} band;

/* A rod/string element end: displacement = sum coef * q[dof], dof < 0 unused. */
typedef struct {
    int dof[2];
    double coef[2];
} endp;

static const endp FIXED = {{-1, -1}, {0.0, 0.0}};

static endp at(int dof)
{
    endp e = {{dof, -1}, {1.0, 0.0}};
    return e;
}

static int band_init(band *b, int n)
{
    b->n = n;
    b->K = calloc((size_t)n * (BW + 1), sizeof(double));
    b->M = calloc((size_t)n * (BW + 1), sizeof(double));
    return b->K && b->M ? 0 : -1;
}

static void band_free(band *b)
{
    free(b->K);
    free(b->M);
}

/* K += s v v^T with v = a - e; M += hm (a a^T + e e^T) (lumped ends). */
static void add_element(band *b, endp a, endp e, double s, double hm)
{
    int dof[4] = {a.dof[0], a.dof[1], e.dof[0], e.dof[1]};
    double v[4] = {a.coef[0], a.coef[1], -e.coef[0], -e.coef[1]};
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            if (dof[r] < 0 || dof[c] < 0 || dof[r] > dof[c])
                continue;
            int i = dof[r] * (BW + 1) + (dof[c] - dof[r]);
            b->K[i] += s * v[r] * v[c];
            if ((r < 2) == (c < 2)) /* same end: mass term */
                b->M[i] += hm * v[r] * v[c];
        }
}

/* Sylvester: negative pivots of LDL^T(K - lam M) = eigenvalues below lam. */
static int band_count(const band *b, double lam, double *w)
{
    int n = b->n, neg = 0;
    for (int i = 0; i < n * (BW + 1); i++)
        w[i] = b->K[i] - lam * b->M[i];
    for (int i = 0; i < n; i++) {
        double d = w[i * (BW + 1)];
        if (d == 0.0)
            d = -1e-300;
        neg += d < 0.0;
        for (int t = 1; t <= BW && i + t < n; t++) {
            double f = w[i * (BW + 1) + t] / d;
            for (int u = t; u <= BW; u++)
                w[(i + t) * (BW + 1) + (u - t)] -= f * w[i * (BW + 1) + u];
        }
    }
    return neg;
}

/* First nf frequencies (Hz) of the banded FE model by Sturm bisection. */
static int band_frequencies(const band *b, int nf, double *f_hz)
{
    double *w = malloc((size_t)b->n * (BW + 1) * sizeof(double));
    if (!w)
        return -1;
    double hi = 1e-3;
    while (band_count(b, hi, w) < nf && hi < 1e30)
        hi *= 2.0;
    for (int k = 1; k <= nf; k++) {
        double lo = 0.0, up = hi;
        while (up - lo > 1e-14 * up) {
            double mid = 0.5 * (lo + up);
            if (band_count(b, mid, w) >= k)
                up = mid;
            else
                lo = mid;
        }
        f_hz[k - 1] = sqrt(0.5 * (lo + up)) / (2.0 * PI);
    }
    free(w);
    return 0;
}

/* N uniform elements from end a to end e; interior nodes get DOFs
 * first, first + 1, ... Returns the next free DOF. */
static int add_rod_fe(band *b, endp a, endp e, int first, int N, double L,
                      double EA, double rho)
{
    double h = L / N;
    for (int i = 0; i < N; i++) {
        endp na = i == 0 ? a : at(first + i - 1);
        endp ne = i == N - 1 ? e : at(first + i);
        add_element(b, na, ne, EA / h, 0.5 * rho * h);
    }
    return first + N - 1;
}

static int elems(double L, double h)
{
    return (int)ceil(L / h);
}

/* Tensioned loop as a lumped-mass FE chain, DOFs ordered along the loop so
 * the band stays 2 wide: rod 1, U1, rod 2, Up, Theta, rod 3, U2, rod 4. */
static int loop_fe_frequencies(const hd_ref_loop *p, double h, int nf,
                               double *f_hz)
{
    int N[4], n = 4;
    for (int i = 0; i < 4; i++) {
        N[i] = elems(p->l[i], h);
        n += N[i] - 1;
    }
    band b;
    if (band_init(&b, n) != 0)
        return -1;
    int u1 = N[0] - 1, up = u1 + N[1], th = up + 1, u2 = th + N[2];
    endp left = {{up, th}, {1.0, -p->r_p}}, right = {{up, th}, {1.0, p->r_p}};
    add_rod_fe(&b, FIXED, at(u1), 0, N[0], p->l[0], p->EA, p->rho);
    add_rod_fe(&b, at(u1), left, u1 + 1, N[1], p->l[1], p->EA, p->rho);
    add_rod_fe(&b, right, at(u2), th + 1, N[2], p->l[2], p->EA, p->rho);
    add_rod_fe(&b, at(u2), FIXED, u2 + 1, N[3], p->l[3], p->EA, p->rho);
    b.M[u1 * (BW + 1)] += p->m_c1;
    b.M[u2 * (BW + 1)] += p->m_c2;
    b.M[up * (BW + 1)] += p->m_p;
    b.M[th * (BW + 1)] += p->J_p;
    int rc = band_frequencies(&b, nf, f_hz);
    band_free(&b);
    return rc;
}

/* Hanging string, x up from the tip, T = T_tip + rho g x at element
 * midpoints (second-order FD). Tip node pinned when k is infinite, else a
 * body of mass m on a spring k. */
static int string_fe_frequencies(double l, double T_tip, double m, double k,
                                 int npts, int nf, double *f_hz)
{
    int pinned = isinf(k), N = npts - 1, off = pinned ? 1 : 0;
    band b;
    if (band_init(&b, N - off) != 0)
        return -1;
    double h = l / N;
    for (int i = 0; i < N; i++) {
        endp a = i < off ? FIXED : at(i - off);
        endp e = i == N - 1 ? FIXED : at(i + 1 - off);
        add_element(&b, a, e, (T_tip + RHO * G * (i + 0.5) * h) / h,
                    0.5 * RHO * h);
    }
    if (!pinned) {
        b.K[0] += k;
        b.M[0] += m;
    }
    int rc = band_frequencies(&b, nf, f_hz);
    band_free(&b);
    return rc;
}

/* ------------------------------------------------------------------------ */
/* Checks.                                                                  */
/* ------------------------------------------------------------------------ */

static void test_tipmass(void)
{
    static const double ratio[5] = {0.1, 0.5, 1.0, 2.0, 10.0};
    static const double b1[5] = {0.311053, 0.653271, 0.860334, 1.076874,
                                 1.428870};
    static const double b2[5] = {3.173097, 3.292310, 3.425618, 3.643597,
                                 4.305801};
    for (int i = 0; i < 5; i++) {
        double b[2];
        int rc = hd_ref_tipmass_roots(ratio[i], 2, b);
        CHECK(rc == 0 && fabs(b[0] - b1[i]) < 1e-6 && fabs(b[1] - b2[i]) < 1e-6,
              "tipmass ratio %g: beta1 %.9f (%.6f), beta2 %.9f (%.6f)",
              ratio[i], b[0], b1[i], b[1], b2[i]);
    }
    double b[40];
    int ok = hd_ref_tipmass_roots(3.7, 40, b) == 0;
    for (int k = 0; ok && k < 40; k++)
        ok = b[k] > k * PI && b[k] < k * PI + PI / 2
             && fabs(b[k] * tan(b[k]) - 3.7) < 1e-9 * (1.0 + b[k] * b[k]);
    CHECK(ok, "tipmass: 40 roots in their brackets with small residual");
    CHECK(hd_ref_tipmass_roots(-1.0, 2, b) != 0
                 && hd_ref_tipmass_roots(1.0, 0, b) != 0,
          "tipmass: invalid input rejected");
}

static void test_loop_values(void)
{
    static const double model[3] = {0.54119, 1.18519, 2.70194};
    static const double proto[3] = {0.5411886, 1.1851895, 2.7019365};
    hd_ref_loop p = loop_at(853.0, 1);
    double f[3];
    int rc = hd_ref_loop_frequencies(&p, 3, f);
    for (int i = 0; i < 3; i++) {
        CHECK(rc == 0 && rel(f[i], model[i]) < 5e-6,
              "tensioned start f%d = %.10f Hz (MODEL.md %.5f)", i + 1, f[i],
              model[i]);
        CHECK(rc == 0 && fabs(f[i] - proto[i]) < 0.6e-7,
              "tensioned start f%d matches prototype %.7f", i + 1, proto[i]);
    }
    static const double trad[2] = {0.54669, 2.57519};
    hd_ref_loop q = loop_at(853.0, 0);
    rc = hd_ref_loop_frequencies(&q, 2, f);
    for (int i = 0; i < 2; i++)
        CHECK(rc == 0 && rel(f[i], trad[i]) < 5e-6,
              "traditional start f%d = %.10f Hz (MODEL.md %.5f)", i + 1, f[i],
              trad[i]);
}

/* The traditional loop is two decoupled rods with tip masses: the
 * dynamic-stiffness route and the beta tan beta route must agree. */
static void test_loop_vs_tipmass(void)
{
    hd_ref_loop q = loop_at(853.0, 0);
    double f[2], a[1], b[1];
    int rc = hd_ref_loop_frequencies(&q, 2, f);
    rc |= hd_ref_rod_tipmass_frequencies(853.0, RHO, q.EA, MC + RHO * 30.0, 1, a);
    rc |= hd_ref_rod_tipmass_frequencies(30.0, RHO, q.EA, MC + RHO * 853.0, 1, b);
    CHECK(rc == 0 && rel(f[0], a[0]) < 1e-12 && rel(f[1], b[0]) < 1e-12,
          "traditional: dynamic stiffness == tip-mass roots (%.3g, %.3g)",
          rel(f[0], a[0]), rel(f[1], b[0]));
}

/* Count just below a found frequency = how many found ones lie below it;
 * just above = how many lie at or below it (handles double roots). */
static int count_consistent(const hd_ref_loop *p, int n, const double *f,
                            int k)
{
    double lo = f[k] * (1.0 - 1e-9), hi = f[k] * (1.0 + 1e-9);
    int below = 0, upto = 0;
    for (int j = 0; j < n; j++) {
        below += f[j] < lo;
        upto += f[j] <= hi;
    }
    if (upto == n) /* a group may continue past the n found */
        return hd_ref_loop_count(p, lo) == below
               && hd_ref_loop_count(p, hi) >= upto;
    return hd_ref_loop_count(p, lo) == below
           && hd_ref_loop_count(p, hi) == upto;
}

/* Independent root verification: D nearly singular, and the pole-free
 * determinant changes sign across a simple root. */
static int root_verified(const hd_ref_loop *p, const double *f, int n, int k)
{
    int simple = (k == 0 || rel(f[k - 1], f[k]) > 1e-6)
                 && (k == n - 1 || rel(f[k + 1], f[k]) > 1e-6);
    double s = hd_ref_loop_singularity(p, f[k]);
    if (!simple)
        return s < 1e-9;
    double a = hd_ref_loop_polefree_det(p, f[k] * (1.0 - 1e-8));
    double b = hd_ref_loop_polefree_det(p, f[k] * (1.0 + 1e-8));
    return s < 1e-9 && a * b < 0.0;
}

static void test_loop_config(const char *name, hd_ref_loop p,
                             int nf)
{
    double f[12], fe[12];
    int rc = hd_ref_loop_frequencies(&p, nf, f);
    CHECK(rc == 0, "%s: %d frequencies found", name, nf);
    if (rc != 0)
        return;
    int cons = 1, ver = 1;
    for (int k = 0; k < nf; k++) {
        cons &= count_consistent(&p, nf, f, k);
        ver &= root_verified(&p, f, nf, k);
    }
    CHECK(cons, "%s: Wittrick-Williams count k-1 below, k above", name);
    CHECK(ver, "%s: D singular and pole-free det changes sign at roots",
          name);
    printf("      %s:", name);
    for (int k = 0; k < nf; k++)
        printf(" %.9f", f[k]);
    printf(" Hz\n");
    if (!p.tensioned)
        return;
    rc = loop_fe_frequencies(&p, 0.1, nf, fe);
    double worst = 0.0;
    for (int k = 0; rc == 0 && k < nf; k++)
        worst = fmax(worst, rel(fe[k], f[k]));
    CHECK(rc == 0 && worst < 1e-6,
          "%s: lumped-mass FE (h = 0.1 m) agrees, worst rel %.2e", name, worst);
}

/* Regression: evaluated exactly at a rod pole j pi c / L the count must
 * not jump (a floor(kL/pi) inconsistent with the sign of sin(kL) there
 * once produced a spurious double root at c / (2 * 443 m)). */
static void test_loop_exact_poles(void)
{
    hd_ref_loop p = loop_at(440.0, 1);
    int ok = 1;
    for (int r = 0; r < 4; r++)
        for (int j = 1; j <= 3; j++) {
            double fp = j * sqrt(p.EA / p.rho) / (2.0 * p.l[r]);
            int c = hd_ref_loop_count(&p, fp);
            ok &= c == hd_ref_loop_count(&p, fp * (1 - 1e-9))
                  || c == hd_ref_loop_count(&p, fp * (1 + 1e-9));
        }
    CHECK(ok, "loop: count at exact rod poles equals a neighbour's");
}

static void test_loop(void)
{
    test_loop_values();
    test_loop_vs_tipmass();
    test_loop_config("tensioned l1=853", loop_at(853.0, 1), 8);
    test_loop_config("tensioned l1=441.5", loop_at(441.5, 1), 8);
    test_loop_config("tensioned l1=440", loop_at(440.0, 1), 8);
    test_loop_config("tensioned l1=30", loop_at(30.0, 1), 6);
    test_loop_config("traditional l1=853", loop_at(853.0, 0), 6);
    test_loop_config("traditional l1=441.5", loop_at(441.5, 0), 6);
    test_loop_exact_poles();
    hd_ref_loop bad = loop_at(853.0, 1);
    bad.l[1] = 0.0;
    double f[1];
    CHECK(hd_ref_loop_frequencies(&bad, 1, f) != 0
                 && hd_ref_loop_count(&bad, 1.0) == -1,
          "loop: invalid input rejected");
}

/* Brief's own form: det [[J0(z_tip), Y0(z_tip)], [J0(z_top), Y0(z_top)]]. */
static double bessel_det(double l, double T_tip, double f)
{
    double w = 2.0 * PI * f, s0 = T_tip / (RHO * G);
    double a = 2.0 * w * sqrt(s0 / G), b = 2.0 * w * sqrt((s0 + l) / G);
    return j0(a) * y0(b) - j0(b) * y0(a);
}

static void test_string_fixed(double l, double m_tip)
{
    double f[3], fe[3];
    int rc = hd_ref_hanging_string_fixed_fixed(l, RHO, m_tip, G, 3, f);
    CHECK(rc == 0, "string l=%g m=%g: solved", l, m_tip);
    if (rc != 0)
        return;
    int ok = 1;
    for (int k = 0; k < 3; k++) {
        ok &= bessel_det(l, m_tip * G, f[k] * (1 - 1e-9))
                  * bessel_det(l, m_tip * G, f[k] * (1 + 1e-9)) < 0.0;
        ok &= hd_ref_hanging_string_count(l, RHO, m_tip * G, G, 0, INFINITY,
                                          f[k] * (1 - 1e-9)) == k;
        ok &= hd_ref_hanging_string_count(l, RHO, m_tip * G, G, 0, INFINITY,
                                          f[k] * (1 + 1e-9)) == k + 1;
    }
    CHECK(ok, "string l=%g m=%g: Bessel det changes sign, counts k-1/k",
          l, m_tip);
    rc = string_fe_frequencies(l, m_tip * G, 0.0, INFINITY, 2000, 3, fe);
    double worst = 0.0;
    for (int k = 0; rc == 0 && k < 3; k++)
        worst = fmax(worst, rel(fe[k], f[k]));
    CHECK(rc == 0 && worst < 1e-4,
          "string l=%g m=%g: FD (2000 points) agrees, worst rel %.2e "
          "(f = %.8f %.8f %.8f Hz)", l, m_tip, worst, f[0], f[1], f[2]);
}

/* T_tip >> rho g l: uniform string, f_n = n c / (2 l), c^2 = T_mean / rho;
 * the linear tension variation shifts f only at second order. */
static void test_string_const_limit(void)
{
    double l = 853.0, T = 1e3 * RHO * G * l, f[4];
    int rc = hd_ref_hanging_string_fixed_fixed_T(l, RHO, T, G, 4, f);
    double c = sqrt((T + 0.5 * RHO * G * l) / RHO), worst = 0.0;
    for (int k = 0; rc == 0 && k < 4; k++)
        worst = fmax(worst, rel(f[k], (k + 1) * c / (2.0 * l)));
    CHECK(rc == 0 && worst < 1e-6,
          "string constant-tension limit: worst rel %.2e", worst);
}

static void test_string_spring(void)
{
    double l = 853.0, T = MC * G, ff[5], fs[5], fe[5];
    int rc = hd_ref_hanging_string_fixed_fixed_T(l, RHO, T, G, 5, ff);
    double prev = INFINITY;
    int mono = rc == 0;
    for (double k = 1e6; k <= 1.01e12; k *= 100.0) {
        rc = hd_ref_hanging_string_spring(l, RHO, T, G, MC, k, 5, fs);
        double worst = 0.0;
        for (int i = 0; rc == 0 && i < 5; i++)
            worst = fmax(worst, rel(fs[i], ff[i]));
        mono &= rc == 0 && worst < prev;
        prev = worst;
        printf("      spring k = %.0e: worst rel to fixed-fixed %.2e\n", k,
               worst);
    }
    CHECK(mono && prev < 1e-6, "spring -> fixed-fixed as k grows (%.2e)",
          prev);
    rc = hd_ref_hanging_string_spring(l, RHO, T, G, MC, 2.1e5, 5, fs);
    rc |= string_fe_frequencies(l, T, MC, 2.1e5, 2000, 5, fe);
    double worst = 0.0;
    int cons = rc == 0;
    for (int i = 0; rc == 0 && i < 5; i++) {
        worst = fmax(worst, rel(fe[i], fs[i]));
        cons &= hd_ref_hanging_string_count(l, RHO, T, G, MC, 2.1e5,
                                            fs[i] * (1 - 1e-9)) == i;
        cons &= hd_ref_hanging_string_count(l, RHO, T, G, MC, 2.1e5,
                                            fs[i] * (1 + 1e-9)) == i + 1;
    }
    CHECK(rc == 0 && worst < 1e-4,
          "spring m=61 t k=2.1e5: FD agrees, worst rel %.2e "
          "(f = %.6f %.6f %.6f %.6f %.6f Hz)", worst, fs[0], fs[1], fs[2],
          fs[3], fs[4]);
    CHECK(cons, "spring: Wittrick-Williams counts k-1 below, k above");
    CHECK(hd_ref_hanging_string_fixed_fixed_T(l, RHO, 0.0, G, 1, fs) != 0
                 && hd_ref_hanging_string_spring(l, RHO, T, G, -1, 1, 1, fs) != 0,
          "string: invalid input rejected");
}

static void test_string(void)
{
    test_string_fixed(853.0, MC);         /* hoist at the start */
    test_string_fixed(853.0, RHO * 85.3); /* rho l / m = 10: rope-heavy */
    test_string_fixed(30.0, MC + RHO * 853.0);
    test_string_const_limit();
    test_string_spring();
}

int main(void)
{
    test_tipmass();
    test_loop();
    test_string();
    return tu_finish();
}
