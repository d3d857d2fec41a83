/* One conformance suite for every rigid-body backend that loads (native-cosim always, the
 * engine plugins where they were built): a body on a spring against the analytic solution,
 * a constant force, save/restore reproducing steps bit for bit, a rejected step changing
 * nothing, locked degrees of freedom staying still, a changed mass. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hd_registry.h"
#include "test_util.h"

static const hd_body_desc bodies[3] = {
    {"C1", 61000, 1, HD_DOF_X | HD_DOF_Z}, {"C2", 40000, 1, HD_DOF_X | HD_DOF_Z}, {"pulley", 4000, 10125, HD_DOF_Z | HD_DOF_ROT}};

static void *make(const hd_backend_api *api)
{
    char err[256];
    void *e = api->create(bodies, 3, err, sizeof err);
    if (!e) printf("FAIL: create: %s\n", err);
    return e;
}

/* x'' = -w^2 x from x = 1 (z of body 0), spring force from the state at the step start */
static double spring_error(const hd_backend_api *api, double h)
{
    void *e = make(api);
    hd_body_state s[3] = {{0}};
    s[0].z = 1;
    api->set_state(e, s);
    double w = 2 * M_PI, m = bodies[0].mass, err = 0, loads[9] = {0};
    char msg[256];
    int n = (int)lround(3.0 / h);
    for (int k = 1; k <= n; k++) {
        api->get_state(e, s);
        loads[1] = -m * w * w * s[0].z;
        api->step(e, h, loads, msg, sizeof msg);
        api->get_state(e, s);
        double d = fabs(s[0].z - cos(w * k * h));
        if (d > err) err = d;
    }
    api->destroy(e);
    return err;
}

static void suite(const char *name, const hd_backend_api *api)
{
    char msg[256];
    printf("-- backend %s (%s, %d-bit)\n", name, api->engine_version(), api->precision());
    /* a backend named "...-float" is an engine's single-precision build, shown for comparison */
    size_t len = strlen(name);
    int single = len > 6 && strcmp(name + len - 6, "-float") == 0;
    if (single)
        CHECK(api->precision() == 32, "%s: single precision (a \"-float\" backend)", name);
    else
        CHECK(api->precision() == 64, "%s: double precision", name);
    /* velocities summed over many steps: exact to round-off, i.e. 1e-9 in double, 1e-5 in float */
    double vtol = single ? 1e-5 : 1e-9;
    double e1 = spring_error(api, 1e-3), e2 = spring_error(api, 2.5e-4);
    CHECK(e1 < 0.05 && e2 < e1 / 3, "%s: spring, 1 Hz, 3 s: max error %.2e at h = 1 ms, %.2e at 0.25 ms (ratio %.1f)",
          name, e1, e2, e1 / e2);

    /* constant force on every free degree of freedom */
    void *e = make(api);
    if (!e) return;
    double loads[9] = {100, 2000, 0, -50, 300, 0, 7, 400, 90}, h = 1e-3;
    int n = 1000;
    for (int k = 0; k < n; k++) api->step(e, h, loads, msg, sizeof msg);
    hd_body_state s[3];
    api->get_state(e, s);
    double T = n * h;
    double vz = loads[1] / bodies[0].mass * T, z = 0.5 * loads[1] / bodies[0].mass * T * T;
    double vr = loads[8] / bodies[2].inertia * T;
    CHECK(tu_rel(s[0].vz, vz) < vtol && tu_rel(s[2].vrot, vr) < vtol,
          "%s: constant force and torque: velocities exact to %.0e (%.3e, %.3e)", name, vtol, tu_rel(s[0].vz, vz),
          tu_rel(s[2].vrot, vr));
    CHECK(tu_rel(s[0].z, z) < 2 * h / T, "%s: constant force: position within %.1e of F t^2 / 2m (%.2e)", name, 2 * h / T,
          tu_rel(s[0].z, z));
    CHECK(fabs(s[0].rot) < 1e-12 && fabs(s[1].rot) < 1e-12 && fabs(s[2].x) < 1e-12 && fabs(s[2].vx) < 1e-12,
          "%s: locked degrees of freedom stay still under load (%.1e %.1e %.1e)", name, s[0].rot, s[1].rot, s[2].x);

    /* save / restore */
    size_t size = api->state_size(e);
    unsigned char *saved = malloc(size), *a = malloc(size), *b = malloc(size);
    api->save_state(e, saved);
    for (int k = 0; k < 10; k++) api->step(e, h, loads, msg, sizeof msg);
    api->save_state(e, a);
    api->restore_state(e, saved);
    for (int k = 0; k < 10; k++) api->step(e, h, loads, msg, sizeof msg);
    api->save_state(e, b);
    CHECK(memcmp(a, b, size) == 0, "%s: save, 10 steps, restore, 10 steps: identical bit for bit", name);

    /* a rejected step */
    double bad[9] = {0, NAN, 0, 0, 0, 0, 0, 0, 0};
    int rc = api->step(e, h, bad, msg, sizeof msg);
    api->save_state(e, a);
    CHECK(rc != 0 && memcmp(a, b, size) == 0, "%s: a step with a NaN load fails (\"%s\") and changes nothing", name, msg);

    /* a changed mass */
    api->restore_state(e, saved);
    api->get_state(e, s);
    double v0 = s[0].vz;
    CHECK(api->set_mass(e, 0, bodies[0].mass / 2, 0) == 0, "%s: set_mass accepted", name);
    api->step(e, h, loads, msg, sizeof msg);
    api->get_state(e, s);
    CHECK(tu_rel(s[0].vz - v0, 2 * loads[1] / bodies[0].mass * h) < vtol,
          "%s: half the mass, twice the acceleration (to %.0e: %.3e)", name, vtol,
          tu_rel(s[0].vz - v0, 2 * loads[1] / bodies[0].mass * h));
    free(saved), free(a), free(b);
    api->destroy(e);
}

/* Without arguments the backends of this tree; with names, those (tests/test_install.sh runs
 * it on the installed example plugin), which must then load. */
int main(int argc, char **argv)
{
    const char *all[] = {"native-cosim", "ode", "bullet", "bullet-float"};
    const char *const *names = argc > 1 ? (const char *const *)argv + 1 : all;
    size_t count = argc > 1 ? (size_t)argc - 1 : sizeof all / sizeof *all;
    for (size_t i = 0; i < count; i++) {
        hd_backend_ref ref;
        hd_error err;
        if (hd_backend_load(names[i], &ref, &err) != HD_OK) {
            if (argc > 1) CHECK(0, "backend %s loads: %.200s", names[i], err.msg);
            else printf("-- backend %s not available, skipped: %.200s\n", names[i], err.msg);
            continue;
        }
        suite(names[i], ref.api);
        hd_backend_unload(&ref);
    }
    return tu_finish();
}
