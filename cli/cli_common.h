/* cli_common.h - what the subcommands share: reading the scenario from a file and --set
 * overrides, atomic output files, exit codes. */
#ifndef CLI_COMMON_H
#define CLI_COMMON_H

#include <stdio.h>

#include "hd_scenario.h"

enum { EXIT_OK = 0, EXIT_FAILED = 1, EXIT_USAGE = 2 };

#define MAX_SETS 128

typedef struct {
    const char *file;          /* scenario file or NULL for the built-in base case */
    const char *sets[MAX_SETS];
    int n_sets;
} scenario_args;

/* Adds a --set assignment; returns 0 or prints an error and returns -1. */
int scenario_args_add_set(scenario_args *a, const char *assignment);

/* Defaults, then the file, then the --set overrides, then validation. Prints the error and
 * returns EXIT_USAGE on bad input, EXIT_OK otherwise. */
int scenario_args_load(const scenario_args *a, hd_scenario *sc);
/* The same without the final validation: sweep checks each run's scenario instead, since the
 * keys it varies may be what makes the base valid. */
int scenario_args_load_unchecked(const scenario_args *a, hd_scenario *sc);

/* --backend and the coupling options, shared by run and compare. */
typedef struct {
    const char *backend;      /* "native" unless given */
    double coupling_tol;      /* [m]; 0 = staggered */
    int coupling_iter;
    int isolate;              /* --isolate: the engine in a child process */
} backend_args;

void backend_args_default(backend_args *b);
/* Handles the option letters 'b' (--backend), 'T' (--coupling-tol), 'I' (--coupling-iter),
 * 'G' (--staggered), 'Z' (--isolate). Returns 1 when handled, 0 when not one of them, -1 on a bad value. */
int backend_args_option(backend_args *b, int opt, const char *arg);
#define BACKEND_OPTIONS                                                      \
    {"backend", required_argument, NULL, 'b'},                               \
        {"coupling-tol", required_argument, NULL, 'T'},                      \
        {"coupling-iter", required_argument, NULL, 'I'}, {"staggered", no_argument, NULL, 'G'}, \
        {"isolate", no_argument, NULL, 'Z'}
#define BACKEND_USAGE                                                                          \
    "  -b, --backend NAME[:key=value,...]\n"                                                     \
    "                         rigid bodies in: native (monolithic DAE, default), native-cosim,\n" \
    "                         or a plugin such as ode, with the engine's options\n"             \
    "                         (see hoistdyn backends --verbose), e.g. mujoco:integrator=rk4\n"  \
    "      --isolate          run the engine in a child process (a crashing plugin fails the run)\n" \
    "      --coupling-tol X   co-simulation interface tolerance in m (default 1e-9)\n"           \
    "      --coupling-iter N  co-simulation iterations per step at most (default 30)\n"          \
    "      --staggered        co-simulate without iterating (one pass per step)\n"

/* An output file written under a temporary name and renamed into place on commit, so that
 * readers never see a half-written file. */
typedef struct {
    FILE *f;
    char path[4096], tmp[4096];
} atomic_file;

int atomic_open(atomic_file *af, const char *dir, const char *name);
int atomic_commit(atomic_file *af);   /* 0 on success; on failure the temporary is removed */
void atomic_abort(atomic_file *af);

/* Writes a JSON document (and deletes it) atomically into dir/name; 0 on success. */
struct cJSON;
int atomic_write_json(const char *dir, const char *name, struct cJSON *doc);

/* mkdir -p; 0 on success. */
int make_dirs(const char *path);

/* Progress line on stderr, only when stderr is a terminal. */
void progress_line(void *ctx, double t, double t_end);
void progress_done(void);

#endif
