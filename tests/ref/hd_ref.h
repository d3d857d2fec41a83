/*
 * hd_ref: independent exact references for hoistdyn's tests.
 *
 * Nothing here shares code with core/: every value comes from a closed form
 * (transcendental roots, Bessel functions) or from the exact dynamic-stiffness
 * method, so that a test comparing the simulator against hd_ref compares two
 * independent derivations of the physics of docs/model.md.
 *
 * Conventions: SI units, frequencies returned in Hz, sorted ascending,
 * repeated for multiple roots. All functions return 0 on success and a
 * negative value on invalid input or failure to converge (outputs are then
 * unspecified). Count functions return the count (>= 0) or -1.
 */
#ifndef HD_REF_H
#define HD_REF_H

/*
 * Frozen-length longitudinal model of the rope loop (docs/model.md).
 * rho and EA are of the whole 4-rope section (38.24 kg/m, 7.383e8 N).
 * l[0]: drum -> C1, l[1]: C1 -> left tangent point of the pulley,
 * l[2]: right tangent point -> C2, l[3]: C2 -> drum.
 * tensioned = 0: traditional hoist, no pulley; C1 carries m_c1 + rho l[1],
 * C2 carries m_c2 + rho l[2], sections 2 and 3 add no stiffness and
 * m_p, J_p, r_p are ignored.
 */
typedef struct {
    double l[4];
    double rho, EA;
    double m_c1, m_c2, m_p, J_p, r_p;
    int tensioned;
} hd_ref_loop;

/* First n positive roots of beta tan(beta) = ratio (ratio = rho l / m > 0);
 * root k lies in ((k-1) pi, (k-1) pi + pi/2). */
int hd_ref_tipmass_roots(double ratio, int n, double *beta);

/* Rod of length l fixed at the top with tip mass m (longitudinal):
 * f_k = beta_k c / (2 pi l), c = sqrt(EA / rho). */
int hd_ref_rod_tipmass_frequencies(double l, double rho, double EA, double m,
                                   int n, double *f_hz);

/* First n longitudinal natural frequencies of the loop, by Wittrick-Williams
 * bisection on the exact dynamic stiffness (never misses close or double
 * roots; relative accuracy about 1e-13). */
int hd_ref_loop_frequencies(const hd_ref_loop *p, int n, double *f_hz);

/* Wittrick-Williams count: number of natural frequencies strictly below f_hz
 * (f_hz > 0), -1 on invalid input. Exposed so tests can check brackets. */
int hd_ref_loop_count(const hd_ref_loop *p, double f_hz);

/* Diagnostics of the dynamic stiffness D(f) of the loop (4x4 tensioned,
 * 2x2 traditional), for verifying roots independently of the count:
 * min |eig D| / (||K_dyn||_F + ||M omega^2||_F), near 0 (round-off) at a
 * natural frequency that is not a pole, O(1) elsewhere; and the pole-free function det D * prod_i sin(k l_i) scaled by
 * (EA k)^-ndof (an entire function of omega). Both return NAN on bad input. */
double hd_ref_loop_singularity(const hd_ref_loop *p, double f_hz);
double hd_ref_loop_polefree_det(const hd_ref_loop *p, double f_hz);

/*
 * Lateral vibration of a hanging string of length l fixed at its top,
 * tension T(x) = T_tip + rho g x with x measured up from the lower end.
 * Modes Y = A J0(z) + B Y0(z), z = 2 omega sqrt(s / g), s = x + T_tip/(rho g).
 */

/* Lower end pinned laterally (y = 0), tip mass m_tip > 0 (T_tip = m_tip g). */
int hd_ref_hanging_string_fixed_fixed(double l, double rho, double m_tip,
                                      double g, int n, double *f_hz);

/* Same with the tip tension given directly (T_tip > 0). */
int hd_ref_hanging_string_fixed_fixed_T(double l, double rho, double T_tip,
                                        double g, int n, double *f_hz);

/* Lower end attached to a body of lateral mass m >= 0 on a lateral spring
 * k >= 0 (conveyance on its guides). Boundary condition at the lower end:
 *   -m omega^2 Y + k Y = T_tip y_x(tip)      (y(tip) = Y)
 * i.e. the string pulls the body toward the side its slope leans to.
 * k = INFINITY gives the pinned (fixed-fixed) problem. */
int hd_ref_hanging_string_spring(double l, double rho, double T_tip, double g,
                                 double m, double k, int n, double *f_hz);

/* Wittrick-Williams count for the spring problem (k = INFINITY: pinned):
 * number of lateral natural frequencies strictly below f_hz, -1 if invalid. */
int hd_ref_hanging_string_count(double l, double rho, double T_tip, double g,
                                double m, double k, double f_hz);

#endif /* HD_REF_H */
