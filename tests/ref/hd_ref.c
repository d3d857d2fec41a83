/*
 * hd_ref.c: independent exact references for hoistdyn's tests (see hd_ref.h).
 *
 * j0, y0, j1, y1 are XSI functions, not C11: request them before any include.
 */
#define _XOPEN_SOURCE 700
#define _DEFAULT_SOURCE

#include "hd_ref.h"

#include <float.h>
#include <math.h>
#include <stddef.h>

#define REF_PI 3.14159265358979323846

/* Bisection on a count stops at this relative bracket width: well below the
 * 1e-12 the tests need, well above the ~1e-16 where the count gets noisy. */
#define REF_REL_TOL 1e-13

/* Doublings allowed when searching an upper bracket (2^200 is far beyond any
 * physical frequency; the cap only stops runaway on nonsense input). */
#define REF_MAX_DOUBLINGS 200

/* ------------------------------------------------------------------------ */
/* Count-based root finding, shared by every Wittrick-Williams problem.     */
/* ------------------------------------------------------------------------ */

/* Number of natural frequencies (rad/s) strictly below omega; -1 on error. */
typedef int (*ref_count_fn)(const void *ctx, double omega);

/* Find hi with count(hi) >= n by doubling from a positive guess. */
static int ref_bracket(ref_count_fn count, const void *ctx, int n,
                       double guess, double *hi)
{
    double w = guess;
    for (int it = 0; it < REF_MAX_DOUBLINGS; it++) {
        int c = count(ctx, w);
        if (c < 0)
            return -1;
        if (c >= n) {
            *hi = w;
            return 0;
        }
        w *= 2.0;
    }
    return -1;
}

/* k-th frequency = inf { omega : count(omega) >= k }. count(0+) = 0 for a
 * restrained structure, so [0, hi] brackets it; the step function count is
 * monotone, hence bisection cannot miss a root, even a double one. */
static double ref_nth_by_count(ref_count_fn count, const void *ctx, int k,
                               double hi)
{
    double lo = 0.0;
    for (int it = 0; it < 400 && hi - lo > REF_REL_TOL * hi; it++) {
        double mid = 0.5 * (lo + hi);
        if (count(ctx, mid) >= k)
            hi = mid;
        else
            lo = mid;
    }
    return 0.5 * (lo + hi);
}

/* First n frequencies in Hz of a count-described problem. */
static int ref_all_by_count(ref_count_fn count, const void *ctx, int n,
                            double guess, double *f_hz)
{
    double hi;
    if (ref_bracket(count, ctx, n, guess, &hi) != 0)
        return -1;
    for (int k = 1; k <= n; k++)
        f_hz[k - 1] = ref_nth_by_count(count, ctx, k, hi) / (2.0 * REF_PI);
    return 0;
}

/* ------------------------------------------------------------------------ */
/* 1. Rod with tip mass: beta tan beta = ratio.                              */
/* ------------------------------------------------------------------------ */

/* beta sin - ratio cos has the same roots as beta tan - ratio but no poles. */
static double tipmass_f(double beta, double ratio)
{
    return beta * sin(beta) - ratio * cos(beta);
}

static double tipmass_df(double beta, double ratio)
{
    return (1.0 + ratio) * sin(beta) + beta * cos(beta);
}

/* Safeguarded Newton (Newton step kept inside a shrinking sign bracket,
 * bisection otherwise) on ((k-1) pi, (k-1) pi + pi/2), where beta tan beta
 * rises monotonically from 0 to +inf: exactly one root. */
static int tipmass_root(double ratio, int k, double *beta)
{
    double lo = (k - 1) * REF_PI, hi = lo + 0.5 * REF_PI;
    double flo = tipmass_f(lo, ratio);
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        double fx = tipmass_f(x, ratio);
        if (fx == 0.0)
            break;
        if ((fx < 0.0) == (flo < 0.0))
            lo = x;
        else
            hi = x;
        double xn = x - fx / tipmass_df(x, ratio);
        if (!(xn > lo && xn < hi))
            xn = 0.5 * (lo + hi);
        double step = fabs(xn - x);
        x = xn;
        if (step <= 1e-16 * fmax(1.0, x) || hi - lo <= 4.0 * DBL_EPSILON * hi)
            break;
    }
    *beta = x;
    /* Accept only a verified root: residual at round-off level. */
    return fabs(tipmass_f(x, ratio)) <= 1e-12 * (fabs(x) + ratio) ? 0 : -1;
}

int hd_ref_tipmass_roots(double ratio, int n, double *beta)
{
    if (!(ratio > 0.0) || !isfinite(ratio) || n < 1 || beta == NULL)
        return -1;
    for (int k = 1; k <= n; k++)
        if (tipmass_root(ratio, k, &beta[k - 1]) != 0)
            return -1;
    return 0;
}

int hd_ref_rod_tipmass_frequencies(double l, double rho, double EA, double m,
                                   int n, double *f_hz)
{
    if (!(l > 0.0) || !(rho > 0.0) || !(EA > 0.0) || !(m > 0.0) || n < 1
        || f_hz == NULL)
        return -1;
    if (hd_ref_tipmass_roots(rho * l / m, n, f_hz) != 0)
        return -1;
    double c = sqrt(EA / rho);
    for (int k = 0; k < n; k++)
        f_hz[k] = f_hz[k] * c / (2.0 * REF_PI * l);
    return 0;
}

/* ------------------------------------------------------------------------ */
/* 2. The rope loop by exact dynamic stiffness.                              */
/* ------------------------------------------------------------------------ */

/* A chain of uniform rods between rigid bodies. Each rod end displacement is
 * a linear combination t . q of the body DOFs q (t = 0: fixed to the drum),
 * which covers the pulley's tangent points U_p -/+ r_p Theta. */
typedef struct {
    int ndof, nrod;
    double L[4];
    double ta[4][4], tb[4][4]; /* end a and end b of each rod */
    double inertia[4];         /* diagonal mass / rotary inertia per DOF */
    double EA, c;
} ref_chain;

static void chain_clear(ref_chain *ch)
{
    *ch = (ref_chain){0};
}

static void chain_tensioned(const hd_ref_loop *p, ref_chain *ch)
{
    /* DOFs: 0 U_c1, 1 U_c2, 2 U_p, 3 Theta; all vertical DOFs positive
     * down, so both ends of every rod use the same axial sign. */
    ch->ndof = 4;
    ch->nrod = 4;
    for (int i = 0; i < 4; i++)
        ch->L[i] = p->l[i];
    ch->tb[0][0] = 1.0;                                 /* drum -> C1 */
    ch->ta[1][0] = 1.0;                                 /* C1 -> left */
    ch->tb[1][2] = 1.0, ch->tb[1][3] = -p->r_p;
    ch->ta[2][2] = 1.0, ch->ta[2][3] = p->r_p;          /* right -> C2 */
    ch->tb[2][1] = 1.0;
    ch->ta[3][1] = 1.0;                                 /* C2 -> drum */
    ch->inertia[0] = p->m_c1;
    ch->inertia[1] = p->m_c2;
    ch->inertia[2] = p->m_p;
    ch->inertia[3] = p->J_p;
}

static void chain_traditional(const hd_ref_loop *p, ref_chain *ch)
{
    /* DOFs: 0 U_c1, 1 U_c2; the free compensating rope only adds mass. */
    ch->ndof = 2;
    ch->nrod = 2;
    ch->L[0] = p->l[0];
    ch->L[1] = p->l[3];
    ch->tb[0][0] = 1.0;
    ch->ta[1][1] = 1.0;
    ch->inertia[0] = p->m_c1 + p->rho * p->l[1];
    ch->inertia[1] = p->m_c2 + p->rho * p->l[2];
}

static int loop_valid(const hd_ref_loop *p)
{
    if (p == NULL || !(p->rho > 0.0) || !(p->EA > 0.0) || !(p->m_c1 > 0.0)
        || !(p->m_c2 > 0.0) || !(p->l[0] > 0.0) || !(p->l[3] > 0.0))
        return 0;
    if (!p->tensioned)
        return p->l[1] >= 0.0 && p->l[2] >= 0.0;
    return p->l[1] > 0.0 && p->l[2] > 0.0 && p->m_p > 0.0 && p->J_p > 0.0
           && p->r_p > 0.0;
}

static int chain_from_loop(const hd_ref_loop *p, ref_chain *ch)
{
    if (!loop_valid(p))
        return -1;
    chain_clear(ch);
    if (p->tensioned)
        chain_tensioned(p, ch);
    else
        chain_traditional(p, ch);
    ch->EA = p->EA;
    ch->c = sqrt(p->EA / p->rho);
    return 0;
}

/* D += d (a a^T + b b^T) + o (a b^T + b a^T): the rod's 2x2 dynamic
 * stiffness [[d, o], [o, d]] mapped onto the DOFs through its end vectors. */
static void add_rod(int n, double D[4][4], const double *a, const double *b,
                    double d, double o)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            D[i][j] += d * (a[i] * a[j] + b[i] * b[j])
                       + o * (a[i] * b[j] + b[i] * a[j]);
}

/* Reduce an angle a >= 0 to a = j pi + x with x in [delta, pi - delta].
 * The pole count j and the sign of sin(a) = (-1)^j sin(x) then come from
 * the same arithmetic: a floor(a / pi) taken separately from sin(a) can
 * disagree for a within an ulp of j pi (sin of the double nearest pi is
 * +1.2e-16), and the Wittrick-Williams count then jumps spuriously there
 * (by one per rod with that pole): a false root, which bisection on dyadic
 * points did hit at l = {853, 30, 853, 30} and {440, 443, 440, 443}. The clamp
 * delta keeps 1/sin finite at an exact hit, so the other eigenvalues of D
 * keep their sign; it moves D only within 1e-14 of a pole. */
static int reduce_angle(double a, double *x)
{
    const double delta = 1e-14;
    int j = (int)floor(a / REF_PI);
    double r = a - j * REF_PI;
    if (r < 0.0) {
        j--;
        r += REF_PI;
    } else if (r >= REF_PI) {
        j++;
        r -= REF_PI;
    }
    *x = fmin(fmax(r, delta), REF_PI - delta);
    return j;
}

/* D(omega) / (EA k): scaled so entries stay O(cot) instead of O(EA k).
 * Returns the Wittrick-Williams J0: fixed-fixed rod frequencies below. */
static int chain_dynstiff(const ref_chain *ch, double omega, double D[4][4])
{
    double k = omega / ch->c;
    int j0sum = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            D[i][j] = 0.0;
    for (int r = 0; r < ch->nrod; r++) {
        double x;
        int j = reduce_angle(k * ch->L[r], &x);
        double sgn = (j % 2) ? -1.0 : 1.0; /* sin(kL) = sgn sin(x) */
        j0sum += j;
        add_rod(ch->ndof, D, ch->ta[r], ch->tb[r], cos(x) / sin(x),
                -sgn / sin(x));
    }
    for (int i = 0; i < ch->ndof; i++)
        D[i][i] -= ch->inertia[i] * omega * omega / (ch->EA * k);
    return j0sum;
}

/* One Jacobi rotation zeroing a[p][q] (n <= 4). */
static void jacobi_rotate(int n, double a[4][4], int p, int q)
{
    if (a[p][q] == 0.0)
        return;
    double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
    double t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + hypot(theta, 1.0));
    double cs = 1.0 / sqrt(t * t + 1.0), sn = t * cs;
    for (int k = 0; k < n; k++) {
        double akp = a[k][p], akq = a[k][q];
        a[k][p] = cs * akp - sn * akq;
        a[k][q] = sn * akp + cs * akq;
    }
    for (int k = 0; k < n; k++) {
        double apk = a[p][k], aqk = a[q][k];
        a[p][k] = cs * apk - sn * aqk;
        a[q][k] = sn * apk + cs * aqk;
    }
    a[p][q] = a[q][p] = 0.0;
}

static double offdiag_ratio(int n, double a[4][4])
{
    double off = 0.0, tot = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            tot += a[i][j] * a[i][j];
            if (i != j)
                off += a[i][j] * a[i][j];
        }
    return tot > 0.0 ? off / tot : 0.0;
}

/* Eigenvalues of a small symmetric matrix by cyclic Jacobi. Chosen over an
 * unpivoted LDL^T for the inertia count because it is backward stable
 * whatever the leading minors do (near poles one rod's terms dominate). */
static void sym_eig(int n, double a[4][4], double *ev)
{
    for (int sweep = 0; sweep < 60 && offdiag_ratio(n, a) > 1e-32; sweep++)
        for (int p = 0; p < n - 1; p++)
            for (int q = p + 1; q < n; q++)
                jacobi_rotate(n, a, p, q);
    for (int i = 0; i < n; i++)
        ev[i] = a[i][i];
}

/* Wittrick-Williams: J = sum_rods J0 + s{D}; J0 counts the fixed-fixed rod
 * frequencies j pi c / L below omega, s{D} the negative eigenvalues. The
 * scaling by 1/(EA k) > 0 does not change s{D}. */
static int chain_count(const void *ctx, double omega)
{
    const ref_chain *ch = ctx;
    if (!(omega > 0.0) || !isfinite(omega))
        return -1;
    double D[4][4], ev[4];
    int j = chain_dynstiff(ch, omega, D);
    sym_eig(ch->ndof, D, ev);
    for (int i = 0; i < ch->ndof; i++)
        j += ev[i] < 0.0;
    return j;
}

int hd_ref_loop_count(const hd_ref_loop *p, double f_hz)
{
    ref_chain ch;
    if (chain_from_loop(p, &ch) != 0)
        return -1;
    return chain_count(&ch, 2.0 * REF_PI * f_hz);
}

int hd_ref_loop_frequencies(const hd_ref_loop *p, int n, double *f_hz)
{
    ref_chain ch;
    if (n < 1 || f_hz == NULL || chain_from_loop(p, &ch) != 0)
        return -1;
    double lmax = 0.0;
    for (int r = 0; r < ch.nrod; r++)
        lmax = fmax(lmax, ch.L[r]);
    /* Guess: a fraction of the longest rod's first fixed-fixed frequency,
     * deliberately not a dyadic one, so bisection midpoints do not land
     * exactly on rod poles j pi c / L. */
    return ref_all_by_count(chain_count, &ch, n, 0.3183 * REF_PI * ch.c / lmax,
                            f_hz);
}

/* Frobenius norms of the stiffness and inertia parts of D = K - M w^2: the
 * yardstick for "near zero" (the eigenvalues of D themselves will not do:
 * at a double root of a 2x2 D all of them vanish together). */
static double dynstiff_scale(const ref_chain *ch, double omega,
                             double D[4][4])
{
    double kk = 0.0, mm = 0.0;
    for (int i = 0; i < ch->ndof; i++) {
        double mi = ch->inertia[i] * omega * omega / (ch->EA * omega / ch->c);
        mm += mi * mi;
        for (int j = 0; j < ch->ndof; j++) {
            double kij = D[i][j] + (i == j ? mi : 0.0);
            kk += kij * kij;
        }
    }
    return sqrt(kk) + sqrt(mm);
}

static int loop_eigs(const hd_ref_loop *p, double f_hz, ref_chain *ch,
                     double *ev, double *scale)
{
    if (chain_from_loop(p, ch) != 0 || !(f_hz > 0.0))
        return -1;
    double D[4][4], omega = 2.0 * REF_PI * f_hz;
    chain_dynstiff(ch, omega, D);
    *scale = dynstiff_scale(ch, omega, D);
    sym_eig(ch->ndof, D, ev);
    return 0;
}

double hd_ref_loop_singularity(const hd_ref_loop *p, double f_hz)
{
    ref_chain ch;
    double ev[4], lo = INFINITY, scale;
    if (loop_eigs(p, f_hz, &ch, ev, &scale) != 0)
        return NAN;
    for (int i = 0; i < ch.ndof; i++)
        lo = fmin(lo, fabs(ev[i]));
    return scale > 0.0 ? lo / scale : NAN;
}

double hd_ref_loop_polefree_det(const hd_ref_loop *p, double f_hz)
{
    ref_chain ch;
    double ev[4], det = 1.0, scale;
    if (loop_eigs(p, f_hz, &ch, ev, &scale) != 0)
        return NAN;
    double k = 2.0 * REF_PI * f_hz / ch.c;
    for (int i = 0; i < ch.ndof; i++)
        det *= ev[i];
    /* Each rod enters det D at most once as 1/sin (its 2x2 block's own
     * minor (cos^2 - 1)/sin^2 = -1 is finite), so this product is entire. */
    for (int r = 0; r < ch.nrod; r++) {
        double x; /* same reduction as in D, so the 1/sin cancel exactly */
        int j = reduce_angle(k * ch.L[r], &x);
        det *= (j % 2) ? -sin(x) : sin(x);
    }
    return det;
}

/* ------------------------------------------------------------------------ */
/* 4. Hanging string with linearly varying tension (Bessel solution).        */
/* ------------------------------------------------------------------------ */

typedef struct {
    double s0, s1; /* s = T / (rho g) at the tip and at the top */
    double rho, g, T_tip, m, k;
} ref_string;

/* Continuous Bessel phase theta(z): J0 = M cos theta, Y0 = M sin theta.
 * theta' = 2 / (pi z M^2) > 1 for order 0, theta(0+) = -pi/2 and
 * theta ~ z - pi/4 - 1/(8z), so theta - (z - pi/4) lies in (-pi/4, 0):
 * rounding recovers the 2 pi branch of atan2 exactly. */
static double bessel_phase(double z)
{
    double a = atan2(y0(z), j0(z));
    double w = floor((z - 0.25 * REF_PI - a) / (2.0 * REF_PI) + 0.5);
    return a + 2.0 * REF_PI * w;
}

static double string_z(const ref_string *h, double s, double omega)
{
    return 2.0 * omega * sqrt(s / h->g);
}

/* The pinned-pinned mode condition J0(z0) Y0(z1) - J0(z1) Y0(z0) = 0 is
 * M0 M1 sin(theta(z1) - theta(z0)) = 0, and by Sturm oscillation the mode
 * with n - 1 interior nodes has theta(z1) - theta(z0) = n pi. So the number
 * of pinned-pinned frequencies below omega is floor(dtheta / pi); it is
 * taken from the same reduction as the sign of sin(dtheta) used below. */
static double string_dtheta(const ref_string *h, double omega)
{
    return bessel_phase(string_z(h, h->s1, omega))
           - bessel_phase(string_z(h, h->s0, omega));
}

/* Dynamic stiffness of the string at its lower end (top fixed): the lateral
 * force to hold the tip at unit amplitude, K_s = -T_tip y_s(s0) / y(s0)
 * with y(z) = J0(z1) Y0(z) - Y0(z1) J0(z), which vanishes at the top;
 * y(z0) = -M0 M1 sin(dtheta) with sin(dtheta) = sin_dth passed in.
 * Static limit: rho g / ln(s1 / s0) > 0, as it must be. */
static double string_tip_stiffness(const ref_string *h, double omega,
                                   double sin_dth)
{
    double z0 = string_z(h, h->s0, omega), z1 = string_z(h, h->s1, omega);
    double a = j0(z1), b = y0(z1);
    double y_tip = -hypot(j0(z0), y0(z0)) * hypot(a, b) * sin_dth;
    double dy_dz = -a * y1(z0) + b * j1(z0);
    double dz_ds = omega / sqrt(h->g * h->s0);
    return -h->T_tip * dz_ds * dy_dz / y_tip;
}

/* Wittrick-Williams for one member (the string) plus one DOF (the body):
 * J = pinned-pinned count + [k - m omega^2 + K_s < 0]. */
static int string_count(const void *ctx, double omega)
{
    const ref_string *h = ctx;
    if (!(omega > 0.0) || !isfinite(omega))
        return -1;
    double x; /* dtheta > 0 in exact arithmetic; keep round-off from -1 */
    int j = reduce_angle(fmax(string_dtheta(h, omega), 0.0), &x);
    if (isinf(h->k))
        return j;
    double sin_dth = (j % 2) ? -sin(x) : sin(x);
    double d = h->k - h->m * omega * omega
               + string_tip_stiffness(h, omega, sin_dth);
    return j + (d < 0.0);
}

static int string_setup(double l, double rho, double T_tip, double g,
                        double m, double k, ref_string *h)
{
    if (!(l > 0.0) || !(rho > 0.0) || !(T_tip > 0.0) || !(g > 0.0)
        || !(m >= 0.0) || !(k >= 0.0) || !isfinite(l) || !isfinite(T_tip))
        return -1;
    h->rho = rho;
    h->g = g;
    h->T_tip = T_tip;
    h->m = m;
    h->k = k;
    h->s0 = T_tip / (rho * g);
    h->s1 = h->s0 + l;
    return 0;
}

int hd_ref_hanging_string_count(double l, double rho, double T_tip, double g,
                                double m, double k, double f_hz)
{
    ref_string h;
    if (string_setup(l, rho, T_tip, g, m, k, &h) != 0)
        return -1;
    return string_count(&h, 2.0 * REF_PI * f_hz);
}

int hd_ref_hanging_string_spring(double l, double rho, double T_tip, double g,
                                 double m, double k, int n, double *f_hz)
{
    ref_string h;
    if (n < 1 || f_hz == NULL
        || string_setup(l, rho, T_tip, g, m, k, &h) != 0)
        return -1;
    /* Guess: half the first WKB frequency pi / travel time, where the
     * travel time is int dx / c(x) = 2 (sqrt(s1) - sqrt(s0)) / sqrt(g). */
    double tau = 2.0 * (sqrt(h.s1) - sqrt(h.s0)) / sqrt(g);
    return ref_all_by_count(string_count, &h, n, 0.5 * REF_PI / tau, f_hz);
}

int hd_ref_hanging_string_fixed_fixed_T(double l, double rho, double T_tip,
                                        double g, int n, double *f_hz)
{
    return hd_ref_hanging_string_spring(l, rho, T_tip, g, 0.0, INFINITY, n,
                                        f_hz);
}

int hd_ref_hanging_string_fixed_fixed(double l, double rho, double m_tip,
                                      double g, int n, double *f_hz)
{
    if (!(m_tip > 0.0))
        return -1;
    return hd_ref_hanging_string_fixed_fixed_T(l, rho, m_tip * g, g, n, f_hz);
}
