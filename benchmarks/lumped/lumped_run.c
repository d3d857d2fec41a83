/* lumped_run.c - the time loop of the lumped-mass loop: kinematics of the drum, the bodies
 * (conveyances on their guides, the pulley with its damping cylinder and the rope mass next
 * to its tangent points) and central differences (leapfrog: velocities at half steps, the
 * damping forces from them) at the stability limit of the chain. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lumped_state.h"

void lumped_default_opts(lumped_opts *o)
{
    memset(o, 0, sizeof *o);
    o->dx = 1;
    o->cfl = 0.99;
    o->law = LUMPED_LAW_MODEL;
}

lumped_law lumped_law_of(const hd_scenario *sc)
{
    return sc->lateral_tension == HD_LATERAL_STRETCHED ? LUMPED_LAW_EXACT : LUMPED_LAW_MODEL;
}

static double clock_of(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Drum motion, section lengths and static tensions (hoistdyn's formulas, docs/model.md),
 * the runout and the reeling-end values at time t. */
static void set_time(lm_loop *m, double t)
{
    const hd_scenario *sc = &m->sc;
    m->t = t;
    if (m->o.frozen) m->s = m->v = m->a = 0;
    else hd_profile_eval(&m->prof, t, &m->s, &m->v, &m->a);
    double *l = m->l, rg = m->rho * sc->g;
    l[LM_S1] = sc->l1_initial - m->s;
    l[LM_S4] = sc->l2_initial + m->s;
    l[LM_S2] = m->loop - l[LM_S1];
    l[LM_S3] = m->loop - l[LM_S4];
    double phi = m->s / sc->R_d, w = m->v / sc->R_d;
    int runout = !m->o.frozen;
    m->eu = runout ? sc->runout_u * sin(phi) : 0, m->weu = runout ? sc->runout_u * cos(phi) * w : 0;
    m->ey = runout ? sc->runout_y * cos(phi) : 0, m->wey = runout ? -sc->runout_y * sin(phi) * w : 0;
    for (int k = 0; k < 4; k++) {
        lm_sec *s = &m->sec[k];
        if (!s->present) continue;
        s->l = l[k], s->v = s->dl_ds * m->v, s->a = s->dl_ds * m->a;
        if (s->drum) {
            double top = (k == LM_S1 ? sc->m_c1 : sc->m_c2) * sc->g + rg * (l[k] + l[k == LM_S1 ? 1 : 2]) + m->T_p;
            s->T0 = top, s->T1 = -rg * l[k];
            s->ub = m->eu, s->wub = m->weu, s->yb = m->ey, s->wyb = m->wey;
        } else {
            double sign = k == LM_S2 ? -1 : 1, r = sc->r_p;
            s->T0 = m->T_p, s->T1 = rg * l[k];
            s->ub = m->B[LM_UP] + sign * r * m->B[LM_TH], s->wub = m->Bv[LM_UP] + sign * r * m->Bv[LM_TH];
            s->yb = s->wyb = 0;
        }
    }
}

/* Conveyance ends from the bodies (+x down in 1 and 4, up in 2 and 3), reeling ends. */
static void set_ends(lm_loop *m)
{
    for (int k = 0; k < 4; k++) {
        lm_sec *s = &m->sec[k];
        if (!s->present) continue;
        double U = m->B[s->car ? LM_UC2 : LM_UC1];
        s->u[0] = s->up ? U : -U;
        s->y[0] = m->B[s->car ? LM_YC2 : LM_YC1];
        s->u[s->K + 1] = s->ub, s->y[s->K + 1] = s->yb;
    }
}

/* Uniform nodes 1..K-1 of one family: v += kick (force / m - a0 - damp v), x += h v. The
 * restrict parameters (GCC honours them on parameters) let the loop vectorise. */
static void kick_drift(int K, double *restrict x, double *restrict v, const double *restrict F, double im, double a0,
                       double damp, double kick, double h)
{
    for (int k = 1; k < K; k++) {
        v[k] += kick * ((F[k - 1] - F[k]) * im - a0 - damp * v[k]);
        x[k] += h * v[k];
    }
}

/* Moving nodes of one section: accelerations, kick, drift. Per node the mass is rho times
 * its share of length, so the damping per unit length enters as c / rho. */
static void advance_nodes(const lm_loop *m, lm_sec *s, double h, double kick)
{
    const double rho = m->rho, dx = m->o.dx, im = 1 / (rho * dx), a = s->a;
    const double du = m->sc.c_u / rho, dy = m->sc.c_y / rho;
    const int K = s->K;
    double *u = s->u, *y = s->y, *vu = s->vu, *vy = s->vy;
    const double *N = s->N, *S = s->S;
    kick_drift(K, u, vu, N, im, a, du, kick, h);
    kick_drift(K, y, vy, S, im, 0, dy, kick, h);
    /* Node K stands for the material from the middle of its end segment on; that middle
     * moves at v / 2, so material crosses it at rate rho v / 2 carrying the velocity there
     * (the mean of the end's material velocity w and node K's): a thrust rho v (w - v_K) / 4
     * on node K. Without it the lateral response converges only to first order in dx. */
    double db = s->l - K * dx, len = 0.5 * (dx + db), mK = 1 / (rho * len), q = 0.25 * s->v / len;
    double wu = s->wub + s->v * (u[K] - u[K + 1]) / db, wy = s->wyb + s->v * (y[K] - y[K + 1]) / db;
    vu[K] += kick * ((N[K - 1] - N[K]) * mK - a - du * vu[K] + q * (wu - vu[K]));
    vy[K] += kick * ((S[K - 1] - S[K]) * mK - dy * vy[K] + q * (wy - vy[K]));
    u[K] += h * vu[K];
    y[K] += h * vy[K];
}

/* Conveyance c (0: C1, 1: C2) with the rope mass of the half segments next to it. */
static void car_accel(const lm_loop *m, int c, double *au, double *ay)
{
    const hd_scenario *sc = &m->sc;
    const lm_sec *lift = &m->sec[c ? LM_S4 : LM_S1], *comp = &m->sec[c ? LM_S3 : LM_S2];
    int iu = c ? LM_UC2 : LM_UC1, iy = c ? LM_YC2 : LM_YC1;
    double half = 0.5 * m->o.dx * (comp->present ? 2 : 1);   /* rope length lumped here */
    double M = (c ? sc->m_c2 : sc->m_c1) + m->rho * half;
    if (!m->tensioned) M += m->rho * m->l[c ? LM_S3 : LM_S2];   /* traditional: lumped */
    double Fu = lift->N[0] - (comp->present ? comp->N[0] : 0);       /* upwards */
    double Fy = -lift->S[0] - (comp->present ? comp->S[0] : 0);
    Fu -= sc->c_u * half * m->Bv[iu];
    Fy -= sc->c_y * half * m->Bv[iy] + sc->k_c * m->B[iy] + sc->c_c * m->Bv[iy];
    if (c == 0) Fu += m->o.f_u_c1, Fy += m->o.f_y_c1;
    double nominal = c ? -m->a : m->a;   /* C1 rises with s, C2 sinks */
    *au = Fu / M - nominal;
    *ay = Fy / M;
}

/* Pulley translation and rotation; its tangent points (U_p -/+ r_p Theta_p) carry the rope
 * mass of half the end segments of 2 and 3, which couples the two coordinates. */
static void pulley_accel(const lm_loop *m, double *aU, double *aT)
{
    const hd_scenario *sc = &m->sc;
    const lm_sec *L = &m->sec[LM_S2], *R = &m->sec[LM_S3];
    const double r = sc->r_p, dx = m->o.dx;
    double hL = 0.5 * (L->l - L->K * dx), hR = 0.5 * (R->l - R->K * dx);
    double mL = m->rho * hL, mR = m->rho * hR;
    double FL = L->N[L->K] - sc->c_u * hL * L->wub - mL * L->a;
    double FR = R->N[R->K] - sc->c_u * hR * R->wub - mR * R->a;
    double QU = FL + FR - sc->c_p * m->Bv[LM_UP];
    double QT = r * (FR - FL) + m->J_p * m->a / r;   /* the loop spins the pulley up */
    double Muu = sc->m_p + mL + mR, Mut = r * (mR - mL), Mtt = m->J_p + r * r * (mL + mR);
    double det = Muu * Mtt - Mut * Mut;
    *aU = (Mtt * QU - Mut * QT) / det;
    *aT = (Muu * QT - Mut * QU) / det;
}

static void step(lm_loop *m, double t, double h, double kick)
{
    set_time(m, t);
    lm_mesh_update(m);
    set_ends(m);
    for (int k = 0; k < 4; k++)
        if (m->sec[k].present) lm_forces(m, &m->sec[k]);
    double acc[LM_NB] = {0};
    car_accel(m, 0, &acc[LM_UC1], &acc[LM_YC1]);
    car_accel(m, 1, &acc[LM_UC2], &acc[LM_YC2]);
    if (m->tensioned) pulley_accel(m, &acc[LM_UP], &acc[LM_TH]);
    for (int k = 0; k < 4; k++)
        if (m->sec[k].present) advance_nodes(m, &m->sec[k], h, kick);
    for (int b = 0; b < LM_NB; b++) {
        m->Bv[b] += kick * acc[b];
        m->B[b] += h * m->Bv[b];
    }
}

static hd_status check_opts(const hd_scenario *sc, const lumped_opts *o, hd_error *err)
{
    double shortest = fmin(sc->l1_final, sc->l2_initial);
    if (!(o->dx > 0 && o->dx <= 10 && 3 * o->dx <= shortest))
        return hd_error_set(err, HD_EINPUT, "--dx: expected a spacing in (0, %g] m (10 m at most, a third of the "
                            "shortest section), got %g", fmin(10, shortest / 3), o->dx);
    if (!(o->cfl > 0 && o->cfl <= 2))
        return hd_error_set(err, HD_EINPUT, "--cfl: expected a number in (0, 2], got %g", o->cfl);
    if (!(o->t_end >= 0 && isfinite(o->t_end)))
        return hd_error_set(err, HD_EINPUT, "--t-end: expected a time >= 0 s, got %g", o->t_end);
    return HD_OK;
}

static hd_status setup(lm_loop *m, const hd_scenario *sc, const lumped_opts *o, hd_error *err)
{
    memset(m, 0, sizeof *m);
    hd_status st = hd_scenario_validate(sc, err);
    if (st == HD_OK) st = check_opts(sc, o, err);
    if (st != HD_OK) return st;
    m->sc = *sc, m->o = *o;
    m->rho = hd_scenario_rho_section(sc), m->EA = hd_scenario_EA_section(sc), m->J_p = hd_scenario_J_p(sc);
    m->loop = hd_scenario_loop_length(sc);
    m->tensioned = sc->variant == HD_VARIANT_TENSIONED;
    m->T_p = m->tensioned ? 0.5 * (sc->m_p * sc->g + sc->F_T) : 0;
    st = hd_profile_init(&m->prof, sc->l1_initial - sc->l1_final, sc->v_max, sc->a_max, sc->j_max, err);
    if (st != HD_OK) return st;
    static const int up[4] = {0, 1, 1, 0}, car[4] = {0, 0, 1, 1}, drum[4] = {1, 0, 0, 1};
    static const double dl[4] = {-1, 1, -1, 1};
    for (int k = 0; k < 4; k++) {
        lm_sec *s = &m->sec[k];
        s->present = drum[k] || m->tensioned;
        s->up = up[k], s->car = car[k], s->drum = drum[k], s->dl_ds = dl[k];
    }
    if (lm_mesh_alloc(m)) return hd_error_set(err, HD_ESYSTEM, "out of memory for the lumped masses");
    set_time(m, 0);
    for (int k = 0; k < 4; k++)
        if (m->sec[k].present) lm_mesh_place(&m->sec[k], o->dx);
    set_ends(m);
    if (lm_static_lateral(m)) return hd_error_set(err, HD_ESYSTEM, "out of memory for the static state");
    return HD_OK;
}

static const char *const ch_names[] = {"t", "C1_U_dyn", "C1_Y", "C2_U_dyn", "C2_Y", "P_U_dyn", "P_theta_dyn"};
static const int ch_body[] = {-1, LM_UC1, LM_YC1, LM_UC2, LM_YC2, LM_UP, LM_TH};

static int nodes_of(const lm_loop *m)
{
    int n = 0;
    for (int k = 0; k < 4; k++)
        if (m->sec[k].present) n += m->sec[k].K;
    return n;
}

hd_status lumped_run(const hd_scenario *sc, const lumped_opts *o, lumped_result *res, hd_error *err)
{
    memset(res, 0, sizeof *res);
    lm_loop *m = malloc(sizeof *m);
    if (!m) return hd_error_set(err, HD_ESYSTEM, "out of memory");
    hd_status st = setup(m, sc, o, err);
    if (st != HD_OK) return lm_mesh_free(m), free(m), st;
    double dt_out = 1 / sc->output_rate;
    double t_end = o->t_end > 0 ? o->t_end : m->prof.t_trip + sc->t_after;
    double c = sqrt(m->EA / m->rho), h_lim = o->cfl * o->dx / c;
    int sub = (int)ceil(dt_out / h_lim - 1e-9), intervals = (int)ceil(t_end / dt_out - 1e-9);
    res->h = dt_out / sub;
    res->n_ch = m->tensioned ? 7 : 5;
    for (int k = 0; k < res->n_ch; k++) res->name[k] = ch_names[k];
    res->n_samples = intervals + 1;
    res->series = malloc((size_t)res->n_samples * res->n_ch * sizeof(double));
    if (!res->series) return lm_mesh_free(m), free(m), hd_error_set(err, HD_ESYSTEM, "out of memory");
    double c0 = clock_of(CLOCK_PROCESS_CPUTIME_ID), w0 = clock_of(CLOCK_MONOTONIC);
    long n = 0;
    res->max_nodes = nodes_of(m);
    for (int k = 0; k <= intervals && st == HD_OK; k++) {
        for (int j = 0; k > 0 && j < sub; j++, n++) step(m, n * res->h, res->h, n == 0 ? 0.5 * res->h : res->h);
        double *row = res->series + (size_t)k * res->n_ch;
        row[0] = k * dt_out;
        int finite = 1;
        for (int i = 1; i < res->n_ch; i++) row[i] = m->B[ch_body[i]], finite &= isfinite(row[i]);
        int nn = nodes_of(m);
        if (nn > res->max_nodes) res->max_nodes = nn;
        if (!finite)
            st = hd_error_set(err, HD_ENUMERIC,
                              "lumped masses: the state is not finite at t = %.4f s (C1_U %g m, C1_Y %g m, C2_U %g m, "
                              "C2_Y %g m, P_U %g m; step %.3g s, cfl %.3g)",
                              row[0], row[1], row[2], row[3], row[4], m->B[LM_UP], res->h, o->cfl);
    }
    res->cpu_s = clock_of(CLOCK_PROCESS_CPUTIME_ID) - c0, res->wall_s = clock_of(CLOCK_MONOTONIC) - w0;
    res->steps = n, res->inserted = m->inserted, res->removed = m->removed;
    lm_mesh_free(m);
    free(m);
    if (st != HD_OK) lumped_result_free(res);
    return st;
}

void lumped_result_free(lumped_result *res)
{
    free(res->series);
    res->series = NULL;
}

int lumped_find(const lumped_result *res, const char *name)
{
    for (int k = 0; k < res->n_ch; k++)
        if (strcmp(res->name[k], name) == 0) return k;
    return -1;
}
