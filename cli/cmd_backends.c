/* hoistdyn backends: every rigid-body backend found, with its engine and where it came from. */
#include <stdio.h>
#include <string.h>

#include "cli_common.h"
#include "commands.h"
#include "hd_registry.h"

static void show(void *ctx, const char *name, const hd_backend_api *api, const char *path, const char *problem)
{
    int *bad = ctx;
    if (problem) {
        printf("%-14s %-40s %-9s %s\n", name, "(does not load)", "-", path);
        printf("%-14s   %s\n", "", problem);
        (*bad)++;
    } else if (!api) {
        printf("%-14s %-40s %-9s %s\n", name, "hoistdyn generalized-alpha, bodies in the DAE", "double", path);
    } else {
        int bits = api->precision();
        printf("%-14s %-40s %-9s %s\n", name, api->engine_version(), bits == 64 ? "double" : bits == 32 ? "single" : "?",
               path);
    }
}

int cmd_backends(int argc, char **argv)
{
    if (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("Usage: hoistdyn backends\nLists the rigid-body backends: built in, and the plugins found in\n"
               "$HOISTDYN_PLUGIN_PATH, the build tree and the installed plugin folder.\n");
        return EXIT_OK;
    }
    if (argc > 1) {
        fprintf(stderr, "hoistdyn backends: unexpected argument '%s'\n", argv[1]);
        return EXIT_USAGE;
    }
    int bad = 0;
    printf("%-14s %-40s %-9s %s\n", "backend", "engine", "precision", "loaded from");
    hd_backend_list(show, &bad);
    return EXIT_OK;
}
