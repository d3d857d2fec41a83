/* hd_registry.h - finding backends by name.
 *
 * "native" is the monolithic DAE of the core (no table: the bodies are part of the DAE);
 * "native-cosim" is compiled in; every other name is a plugin module hd_backend_NAME.so,
 * searched in this order:
 *   1. each folder of the environment variable HOISTDYN_PLUGIN_PATH (colon-separated);
 *   2. for a program (or libhoistdyn) running from the build tree: that tree's plugin folder;
 *      for an installed one: LIBDIR/hoistdyn found relative to the program or the library
 *      itself, so that an installation moved or made with `cmake --install --prefix` works;
 *   3. the plugin folder configured at build time (CMAKE_INSTALL_PREFIX/LIBDIR/hoistdyn).
 * The module's entry symbol must return a table of the same interface version and name. */
#ifndef HD_REGISTRY_H
#define HD_REGISTRY_H

#include "hd_backend.h"
#include "hd_error.h"

typedef struct {
    const hd_backend_api *api;   /* NULL for "native" */
    void *handle;                /* dlopen handle, NULL when built in */
    char path[1024];             /* where it was loaded from, or "built in" */
} hd_backend_ref;

/* Loads the backend called name. On failure (HD_EINPUT) the message says why this one
 * failed and lists the backends that are available. */
hd_status hd_backend_load(const char *name, hd_backend_ref *ref, hd_error *err);
void hd_backend_unload(hd_backend_ref *ref);

/* Calls fn for every backend found (built in and plugins); a plugin that does not load is
 * reported with api == NULL and the reason. */
typedef void (*hd_backend_visit_fn)(void *ctx, const char *name, const hd_backend_api *api,
                                    const char *path, const char *problem);
void hd_backend_list(hd_backend_visit_fn fn, void *ctx);

/* "native, native-cosim, ode" : the names that load, comma-separated, into buf. */
void hd_backend_available(char *buf, int len);

#endif
