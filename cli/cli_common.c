#include "cli_common.h"

#include <cJSON.h>

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hd_run.h"

int scenario_args_add_set(scenario_args *a, const char *assignment)
{
    if (a->n_sets >= MAX_SETS) {
        fprintf(stderr, "hoistdyn: too many --set options (at most %d)\n", MAX_SETS);
        return -1;
    }
    a->sets[a->n_sets++] = assignment;
    return 0;
}

int scenario_args_load_unchecked(const scenario_args *a, hd_scenario *sc)
{
    hd_error err = {0};
    hd_scenario_default(sc);
    if (a->file && hd_scenario_load_file(sc, a->file, &err) != HD_OK) {
        fprintf(stderr, "hoistdyn: %s\n", err.msg);
        return EXIT_USAGE;
    }
    for (int k = 0; k < a->n_sets; k++)
        if (hd_scenario_set(sc, a->sets[k], &err) != HD_OK) {
            fprintf(stderr, "hoistdyn: %s\n", err.msg);
            return EXIT_USAGE;
        }
    return EXIT_OK;
}

int scenario_args_load(const scenario_args *a, hd_scenario *sc)
{
    hd_error err = {0};
    int rc = scenario_args_load_unchecked(a, sc);
    if (rc != EXIT_OK) return rc;
    if (hd_scenario_validate(sc, &err) != HD_OK) {
        fprintf(stderr, "hoistdyn: %s%s%s\n", a->file ? a->file : "", a->file ? ": " : "", err.msg);
        return EXIT_USAGE;
    }
    return EXIT_OK;
}

void backend_args_default(backend_args *b)
{
    b->backend = "native";
    b->coupling_tol = 1e-9;
    b->coupling_iter = 30;
    b->isolate = 0;
}

int backend_args_option(backend_args *b, int opt, const char *arg)
{
    char *end;
    switch (opt) {
    case 'b': b->backend = arg; return 1;
    case 'G': b->coupling_tol = 0; return 1;
    case 'Z': b->isolate = 1; return 1;
    case 'T':
        b->coupling_tol = strtod(arg, &end);
        if (end == arg || *end || !(b->coupling_tol > 0 && b->coupling_tol < 1e-2)) {
            fprintf(stderr, "hoistdyn: --coupling-tol expects a number in (0, 0.01) m, got '%s'\n", arg);
            return -1;
        }
        return 1;
    case 'I': {
        long v = strtol(arg, &end, 10);
        if (end == arg || *end || v < 1 || v > 1000) {
            fprintf(stderr, "hoistdyn: --coupling-iter expects a whole number from 1 to 1000, got '%s'\n", arg);
            return -1;
        }
        b->coupling_iter = (int)v;
        return 1;
    }
    default: return 0;
    }
}

int atomic_open(atomic_file *af, const char *dir, const char *name)
{
    snprintf(af->path, sizeof af->path, "%s/%s", dir, name);
    snprintf(af->tmp, sizeof af->tmp, "%s/.%s.tmp.%ld", dir, name, (long)getpid());
    af->f = fopen(af->tmp, "w");
    if (!af->f) {
        fprintf(stderr, "hoistdyn: cannot write %s: %s\n", af->tmp, strerror(errno));
        return -1;
    }
    return 0;
}

int atomic_commit(atomic_file *af)
{
    int bad = ferror(af->f);
    if (fclose(af->f) != 0) bad = 1;
    af->f = NULL;
    if (bad || rename(af->tmp, af->path) != 0) {
        fprintf(stderr, "hoistdyn: cannot write %s: %s\n", af->path, strerror(errno));
        remove(af->tmp);
        return -1;
    }
    return 0;
}

void atomic_abort(atomic_file *af)
{
    if (af->f) fclose(af->f);
    af->f = NULL;
    remove(af->tmp);
}

int atomic_write_json(const char *dir, const char *name, cJSON *doc)
{
    char *text = cJSON_Print(doc);
    cJSON_Delete(doc);
    atomic_file af;
    if (!text || atomic_open(&af, dir, name)) {
        free(text);
        return -1;
    }
    fputs(text, af.f);
    fputc('\n', af.f);
    free(text);
    return atomic_commit(&af);
}

int make_dirs(const char *path)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
        *p = '/';
    }
    if (mkdir(buf, 0777) != 0 && errno != EEXIST) return -1;
    struct stat st;
    return stat(buf, &st) == 0 && S_ISDIR(st.st_mode) ? 0 : -1;
}

static double last_progress;

void progress_line(void *ctx, double t, double t_end)
{
    (void)ctx;
    if (!isatty(STDERR_FILENO)) return;
    double now = hd_wall_time();
    if (now - last_progress < 0.2 && t < t_end) return;
    last_progress = now;
    fprintf(stderr, "\r  t = %7.2f of %.2f s (%3.0f %%)", t, t_end, 100.0 * t / t_end);
}

void progress_done(void)
{
    if (isatty(STDERR_FILENO)) fprintf(stderr, "\r%60s\r", "");
}
