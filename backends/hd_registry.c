#define _GNU_SOURCE /* dladdr */
#include "hd_registry.h"

#include <dirent.h>
#include <limits.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hd_backend_builtin.h"

#ifndef HD_BUILD_PLUGIN_DIR
#define HD_BUILD_PLUGIN_DIR ""
#endif
#ifndef HD_INSTALL_PLUGIN_DIR
#define HD_INSTALL_PLUGIN_DIR ""
#endif
#ifndef HD_BUILD_TREE
#define HD_BUILD_TREE ""
#endif
#ifndef HD_PLUGIN_FROM_BIN
#define HD_PLUGIN_FROM_BIN "../lib/hoistdyn"
#endif
#ifndef HD_PLUGIN_FROM_LIB
#define HD_PLUGIN_FROM_LIB "hoistdyn"
#endif

static const char prefix[] = "hd_backend_", suffix[] = ".so";

/* out = a b c d, cut to len (paths longer than PATH_MAX are not found anyway) */
static void concat(char *out, size_t len, const char *a, const char *b, const char *c, const char *d)
{
    const char *parts[4] = {a, b, c, d};
    size_t n = 0;
    for (int i = 0; i < 4; i++)
        for (const char *p = parts[i]; p && *p && n + 1 < len; p++) out[n++] = *p;
    out[n] = 0;
}

/* The folder of the file this code runs from: libhoistdyn.so, or else the program; *is_lib
 * says which. 0 on success. */
static int own_dir(char *dir, size_t len, int *is_lib)
{
    Dl_info info;
    char path[PATH_MAX];
    *is_lib = dladdr(prefix, &info) && info.dli_fname && strstr(info.dli_fname, ".so") &&
              realpath(info.dli_fname, path);
    if (!*is_lib && !realpath("/proc/self/exe", path)) return -1;
    char *slash = strrchr(path, '/');
    if (!slash) return -1;
    *slash = 0;
    snprintf(dir, len, "%s", path);
    return 0;
}

/* The search folders in order; returns their count. A program or library in the build tree
 * uses the build tree's plugins; an installed one those installed beside it (found relative
 * to itself, so that an installation can be moved), then the configured folder. */
static int search_dirs(char dirs[][1024], int max)
{
    int n = 0;
    const char *env = getenv("HOISTDYN_PLUGIN_PATH");
    if (env) {
        char buf[4096];
        snprintf(buf, sizeof buf, "%s", env);
        for (char *save = NULL, *tok = strtok_r(buf, ":", &save); tok && n < max; tok = strtok_r(NULL, ":", &save))
            snprintf(dirs[n++], 1024, "%s", tok);
    }
    char self[PATH_MAX], tree[PATH_MAX];
    int is_lib, in_tree = 0, found = !own_dir(self, sizeof self, &is_lib);
    if (found && HD_BUILD_TREE[0] && realpath(HD_BUILD_TREE, tree)) {
        size_t lt = strlen(tree);
        in_tree = !strncmp(self, tree, lt) && (self[lt] == '/' || !self[lt]);
    }
    if (in_tree || !found) {
        if (n < max && HD_BUILD_PLUGIN_DIR[0]) snprintf(dirs[n++], 1024, "%s", HD_BUILD_PLUGIN_DIR);
    } else if (n < max) {
        char rel[PATH_MAX], real[PATH_MAX];
        concat(rel, sizeof rel, self, "/", is_lib ? HD_PLUGIN_FROM_LIB : HD_PLUGIN_FROM_BIN, NULL);
        /* shown without "bin/.." when it exists */
        snprintf(dirs[n++], 1024, "%.1023s", realpath(rel, real) ? real : rel);
    }
    if (n < max && HD_INSTALL_PLUGIN_DIR[0]) snprintf(dirs[n++], 1024, "%s", HD_INSTALL_PLUGIN_DIR);
    return n;
}

/* dlopen + entry + checks of one module file; problem says why it failed. */
static const hd_backend_api *open_module(const char *path, const char *expect_name, void **handle,
                                         char *problem, int plen)
{
    *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!*handle) {
        snprintf(problem, (size_t)plen, "cannot load %s: %s", path, dlerror());
        return NULL;
    }
    hd_backend_entry_fn entry;
    *(void **)&entry = dlsym(*handle, HD_BACKEND_ENTRY);
    const hd_backend_api *api = entry ? entry() : NULL;
    if (!entry || !api) {
        snprintf(problem, (size_t)plen, "%s has no %s entry", path, HD_BACKEND_ENTRY);
    } else if (api->version != HD_BACKEND_VERSION) {
        snprintf(problem, (size_t)plen, "%s was built for backend interface version %d, this program has %d", path,
                 api->version, HD_BACKEND_VERSION);
    } else if (!api->name || (expect_name && strcmp(api->name, expect_name) != 0)) {
        snprintf(problem, (size_t)plen, "%s calls itself \"%s\", not \"%s\"", path, api->name ? api->name : "",
                 expect_name ? expect_name : "");
    } else if (!api->create || !api->destroy || !api->step || !api->get_state || !api->state_size ||
               !api->save_state || !api->restore_state || !api->engine_version || !api->precision ||
               !api->set_state) {
        snprintf(problem, (size_t)plen, "%s lacks required functions", path);
    } else {
        return api;
    }
    dlclose(*handle);
    *handle = NULL;
    return NULL;
}

static int is_module(const char *file, char *name, int len)
{
    size_t n = strlen(file), lp = sizeof prefix - 1, ls = sizeof suffix - 1;
    if (n <= lp + ls || strncmp(file, prefix, lp) != 0 || strcmp(file + n - ls, suffix) != 0) return 0;
    snprintf(name, (size_t)len, "%.*s", (int)(n - lp - ls), file + lp);
    return 1;
}

void hd_backend_list(hd_backend_visit_fn fn, void *ctx)
{
    fn(ctx, "native", NULL, "built in (monolithic DAE)", NULL);
    fn(ctx, "native-cosim", hd_backend_native_cosim(), "built in", NULL);
    char dirs[8][1024], seen[32][64];
    int nd = search_dirs(dirs, 8), ns = 0;
    for (int d = 0; d < nd; d++) {
        DIR *dir = opendir(dirs[d]);
        if (!dir) continue;
        for (struct dirent *e; (e = readdir(dir));) {
            char name[64], path[2200], problem[1400];
            if (!is_module(e->d_name, name, sizeof name)) continue;
            int dup = 0;
            for (int k = 0; k < ns; k++) dup |= !strcmp(seen[k], name);
            if (dup || ns >= 32) continue; /* an earlier folder wins */
            snprintf(seen[ns++], 64, "%s", name);
            concat(path, sizeof path, dirs[d], "/", e->d_name, NULL);
            void *handle;
            const hd_backend_api *api = open_module(path, name, &handle, problem, sizeof problem);
            fn(ctx, name, api, path, api ? NULL : problem);
            if (handle) dlclose(handle);
        }
        closedir(dir);
    }
}

typedef struct {
    char *buf;
    int len;
} avail_ctx;

static void add_available(void *p, const char *name, const hd_backend_api *api, const char *path, const char *problem)
{
    avail_ctx *a = p;
    (void)path;
    if (problem || (!api && strcmp(name, "native"))) return;
    size_t used = strlen(a->buf);
    snprintf(a->buf + used, (size_t)a->len - used, "%s%s", used ? ", " : "", name);
}

void hd_backend_available(char *buf, int len)
{
    avail_ctx a = {buf, len};
    buf[0] = 0;
    hd_backend_list(add_available, &a);
}

hd_status hd_backend_load(const char *name, hd_backend_ref *ref, hd_error *err)
{
    memset(ref, 0, sizeof *ref);
    if (!strcmp(name, "native")) {
        snprintf(ref->path, sizeof ref->path, "built in (monolithic DAE)");
        return HD_OK;
    }
    if (!strcmp(name, "native-cosim")) {
        ref->api = hd_backend_native_cosim();
        snprintf(ref->path, sizeof ref->path, "built in");
        return HD_OK;
    }
    char dirs[8][1024], problem[1400] = "", tried[2048] = "";
    int nd = search_dirs(dirs, 8);
    for (int d = 0; d < nd; d++) {
        char path[2200];
        char file[256];
        concat(file, sizeof file, prefix, name, suffix, NULL);
        concat(path, sizeof path, dirs[d], "/", file, NULL);
        size_t used = strlen(tried);
        concat(tried + used, sizeof tried - used, used ? ", " : "", dirs[d], NULL, NULL);
        FILE *f = fopen(path, "r");
        if (!f) continue;
        fclose(f);
        ref->api = open_module(path, name, &ref->handle, problem, sizeof problem);
        if (ref->api) {
            concat(ref->path, sizeof ref->path, path, NULL, NULL, NULL);
            return HD_OK;
        }
        break;
    }
    char avail[512];
    hd_backend_available(avail, sizeof avail);
    if (problem[0])
        return hd_error_set(err, HD_EINPUT, "backend \"%s\" failed to load: %s. Available backends: %s", name, problem,
                            avail);
    return hd_error_set(err, HD_EINPUT,
                        "unable to find backend \"%s\" (looked for %s%s%s in %s). Available backends: %s", name,
                        prefix, name, suffix, tried[0] ? tried : "no plugin folder", avail);
}

void hd_backend_unload(hd_backend_ref *ref)
{
    if (ref->handle) dlclose(ref->handle);
    memset(ref, 0, sizeof *ref);
}
