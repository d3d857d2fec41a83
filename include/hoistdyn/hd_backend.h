/* hd_backend.h - the plugin interface of the rigid-body backends.
 *
 * A backend carries the conveyances and the pulley as rigid bodies in planar frames that
 * follow their nominal motion (so every number is a small displacement). The rope core
 * couples to it by co-simulation (core/hd_cosim.h): per step it hands the backend the loads
 * of each body (rope interface forces, the fictitious force -m a_nominal, guide springs and
 * dampers, the pulley's damping cylinder), constant over the step, and reads back the new
 * positions and velocities.
 *
 * An engine plugin is a shared module exporting one symbol, HD_BACKEND_ENTRY, that returns
 * its function table (declare it with HD_BACKEND_EXPORT, so that it stays visible when the
 * plugin is built with -fvisibility=hidden). Installed, this header is
 * <hoistdyn/hd_backend.h>; examples/plugin/ is a complete plugin built outside the tree.
 * The table carries the interface version it was built against and the backend's own
 * name; the loader refuses a different version. Like SQLite's sqlite3_vfs, new members are
 * only ever appended, with a new version number.
 *
 * Contract for every backend (tests/test_backend_conformance.c checks it):
 *  - gravity is off; only the loads given act;
 *  - only the degrees of freedom in a body's mask move (the others stay exactly zero);
 *  - step() that fails (non-finite load or state) returns non-zero and leaves the state
 *    exactly as before the call;
 *  - restore_state() after save_state() reproduces the following steps bit for bit. */
#ifndef HOISTDYN_HD_BACKEND_H
#define HOISTDYN_HD_BACKEND_H

#include <stddef.h>

#define HD_BACKEND_VERSION 1
#define HD_BACKEND_ENTRY "hd_backend_entry"
#if defined(__GNUC__) || defined(__clang__)
#define HD_BACKEND_EXPORT __attribute__((visibility("default")))
#else
#define HD_BACKEND_EXPORT
#endif

/* Planar degrees of freedom: lateral x, vertical z (up), rotation about the axis normal to
 * the plane (counter-clockwise). */
enum { HD_DOF_X = 1, HD_DOF_Z = 2, HD_DOF_ROT = 4 };

typedef struct {
    const char *name;   /* "C1", "C2", "pulley" */
    double mass;        /* [kg] */
    double inertia;     /* [kg m^2] about the normal axis (used when HD_DOF_ROT is free) */
    unsigned dofs;      /* mask of the free degrees of freedom */
} hd_body_desc;

typedef struct {
    double x, z, rot;      /* displacement from the nominal frame [m, m, rad] */
    double vx, vz, vrot;   /* velocity [m/s, m/s, rad/s] */
} hd_body_state;

typedef struct hd_backend_api {
    int version;                           /* HD_BACKEND_VERSION the plugin was built with */
    const char *name;                      /* backend name, as given to --backend */
    const char *(*engine_version)(void);   /* e.g. "ODE 0.16.2" */
    int (*precision)(void);                /* bits of the engine's floating type: 64 or 32 */
    /* A new engine with the bodies at rest at zero displacement; NULL with a message in
     * err on failure. */
    void *(*create)(const hd_body_desc *bodies, int n_bodies, char *err, int errlen);
    void (*destroy)(void *engine);
    /* Mass (and inertia) of body i from now on (the traditional variant's conveyances carry
     * a growing length of compensating rope). 0 on success. */
    int (*set_mass)(void *engine, int i, double mass, double inertia);
    /* One step of h seconds; loads[3 i + 0..2] = force x, force z, torque of body i.
     * 0 on success; on failure the state is unchanged and err says why. */
    int (*step)(void *engine, double h, const double *loads, char *err, int errlen);
    void (*get_state)(const void *engine, hd_body_state *states);
    size_t (*state_size)(const void *engine);
    void (*save_state)(const void *engine, void *buf);
    void (*restore_state)(void *engine, const void *buf);
    /* Puts the bodies at the given displacements and velocities (initial conditions). */
    void (*set_state)(void *engine, const hd_body_state *states);
} hd_backend_api;

typedef const hd_backend_api *(*hd_backend_entry_fn)(void);

#endif
