/* hoistdyn sweep: one scenario key over a list or range of values, each trip simulated and
 * analysed in memory, one row of sweep.csv per value (benchmark campaigns, the paper's
 * damping sweep of Fig. 20). The runs are independent; they are spread over forked worker
 * processes (separate address spaces: FFTW's planner and the CLI's progress state need no
 * locking), which leave their rows in shared memory. Nothing is written unless every run
 * succeeded. docs/studies.md describes the outputs. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <cJSON.h>
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli_common.h"
#include "commands.h"
#include "hd_analyze.h"
#include "hd_run.h"

/* As in cmd_modes.c: OpenBLAS threads would compete with the worker processes for the cores. */
extern void openblas_set_num_threads(int n) __attribute__((weak));

#define MAX_VALUES 100000
#define MAX_JOBS 64

/* ---- the columns of sweep.csv ------------------------------------------------------------ */

enum {
    COL_VALUE, COL_C1U, COL_C2U, COL_PU, COL_C1Y, COL_C2Y, COL_Q, COL_S, COL_Q_RAW, COL_S_RAW,
    COL_VIB_L, COL_VIB_R, COL_C1U_VIB, COL_FDOM, COL_TMIN, COL_TMAX, COL_RATIO, COL_WALL, COL_STEPS,
    N_COLS
};

static const struct {
    const char *name, *unit;
} columns[N_COLS] = {
    {"value", "unit of the key"},      {"max_abs_C1_U_dyn", "m"}, {"max_abs_C2_U_dyn", "m"},
    {"max_abs_P_U_dyn", "m"},          {"max_abs_C1_Y", "m"},     {"max_abs_C2_Y", "m"},
    {"Q_total", "m^2"},                {"S_total", "m"},          {"Q_total_raw", "m^2"},
    {"S_total_raw", "m"},              {"max_vib_left", "m"},     {"max_vib_right", "m"},
    {"max_abs_C1_U_vib", "m"},         {"f_dom_C1_U_dyn", "Hz"},  {"min_drum_tension", "N"},
    {"max_drum_tension", "N"},         {"max_drum_tension_ratio", "-"},
    {"wall_s", "s"},                   {"steps", "-"},
};

enum { ROW_PENDING = 0, ROW_DONE, ROW_FAILED };

typedef struct {
    int state;
    double col[N_COLS];
    double t_reached;         /* last output time of the run: where a failed run stopped */
    char msg[1024];
} sweep_row;

/* Shared between the worker processes (an anonymous shared mapping). */
typedef struct {
    atomic_int next;          /* next value index to take */
    atomic_int stop;          /* a run failed: take no more */
    sweep_row row[];
} sweep_shared;

/* ---- arguments --------------------------------------------------------------------------- */

typedef struct {
    scenario_args sa;
    const char *key, *values_text, *out;
    int jobs, quiet;
    double *values;
    int n_values;
} sweep_args;

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: hoistdyn sweep [SCENARIO.json] --param KEY --values LIST [options]\n"
            "Runs the trip once per value of one scenario key, analyses each run in memory and\n"
            "writes one row per value into DIR/sweep.csv (largest responses, Q_total and S_total,\n"
            "dominant frequency, drum tensions, timings) and DIR/sweep.json (base scenario, key,\n"
            "values, timings). Every value is checked before anything runs.\n\n"
            "  -p, --param KEY        the scenario key to vary, e.g. pulley.c_p\n"
            "  -v, --values LIST      comma-separated numbers (7e4,1e5,1.5e5) or a range\n"
            "                         start:stop:step, stop included (0:8e5:1e4 is 81 values)\n"
            "  -s, --set KEY=VALUE    override one scenario value for every run\n"
            "  -o, --out DIR          output folder (default: out/sweep)\n"
            "      --fields-points N  rope grid points per section for Q_total (output.points)\n"
            "  -j, --jobs N           worker processes (default: the online cores, at most one\n"
            "                         per value; 1 runs in this process)\n"
            "  -q, --quiet            no table on stdout\n"
            "  -h, --help             this text\n\n"
            "Exit status: 0 done, 1 a run failed (nothing written), 2 bad input (nothing written).\n");
}

/* One number of the list, the whole token; trailing blanks allowed. */
static int parse_number(const char *p, const char *stop, double *v)
{
    char *end;
    *v = strtod(p, &end);
    while (end < stop && (*end == ' ' || *end == '\t')) end++;
    return end != p && end == stop && isfinite(*v) ? 0 : -1;
}

static int values_error(const char *text, const char *why)
{
    fprintf(stderr,
            "hoistdyn sweep: --values expects numbers separated by commas (7e4,1e5) or a range "
            "start:stop:step with step != 0 towards stop and at most %d values; got '%s' (%s)\n",
            MAX_VALUES, text, why);
    return EXIT_USAGE;
}

static int parse_range(const char *text, sweep_args *a)
{
    double r[3];
    const char *p = text;
    for (int k = 0; k < 3; k++) {
        const char *sep = strchr(p, k < 2 ? ':' : '\0');
        if (!sep || parse_number(p, sep, &r[k])) return values_error(text, "not three numbers");
        p = sep + 1;
    }
    if (r[2] == 0) return values_error(text, "step 0");
    double steps = (r[1] - r[0]) / r[2];
    /* a relative slack so that 0:8e5:1e4 includes 8e5 whatever the rounding of the quotient */
    if (steps < -1e-9) return values_error(text, "the step leads away from stop");
    if (!(steps < MAX_VALUES - 1)) return values_error(text, "too many values");
    a->n_values = (int)floor(steps + 1e-9) + 1;
    a->values = malloc((size_t)a->n_values * sizeof *a->values);
    if (!a->values) return values_error(text, "out of memory");
    for (int k = 0; k < a->n_values; k++) a->values[k] = r[0] + k * r[2];
    double last = a->values[a->n_values - 1];
    if (fabs(last - r[1]) <= 1e-9 * fabs(r[2])) a->values[a->n_values - 1] = r[1];
    return EXIT_OK;
}

static int parse_list(const char *text, sweep_args *a)
{
    int n = 1;
    for (const char *p = text; *p; p++) n += *p == ',';
    if (n > MAX_VALUES) return values_error(text, "too many values");
    a->values = malloc((size_t)n * sizeof *a->values);
    if (!a->values) return values_error(text, "out of memory");
    const char *p = text;
    for (int k = 0; k < n; k++) {
        const char *sep = strchr(p, ',');
        if (!sep) sep = p + strlen(p);
        if (parse_number(p, sep, &a->values[k])) {
            char why[96];
            snprintf(why, sizeof why, "item %d of %d is not a number", k + 1, n);
            return values_error(text, why);
        }
        p = sep + 1;
    }
    a->n_values = n;
    return EXIT_OK;
}

static int parse_values(const char *text, sweep_args *a)
{
    return strchr(text, ':') ? parse_range(text, a) : parse_list(text, a);
}

static int parse_jobs(const char *text, int *jobs)
{
    char *end;
    long v = strtol(text, &end, 10);
    if (end == text || *end || v < 1 || v > MAX_JOBS) {
        fprintf(stderr, "hoistdyn sweep: --jobs expects a whole number from 1 to %d, got '%s'\n", MAX_JOBS, text);
        return -1;
    }
    *jobs = (int)v;
    return 0;
}

/* --fields-points N becomes the override output.points=N, checked like any other key. */
static int add_points(scenario_args *sa, const char *text)
{
    static char assignment[96];
    snprintf(assignment, sizeof assignment, "output.points=%s", text);
    return scenario_args_add_set(sa, assignment);
}

static int parse_options(int argc, char **argv, sweep_args *a)
{
    enum { O_POINTS = 256 };
    static const struct option opts[] = {
        {"param", required_argument, NULL, 'p'}, {"values", required_argument, NULL, 'v'},
        {"set", required_argument, NULL, 's'},   {"out", required_argument, NULL, 'o'},
        {"fields-points", required_argument, NULL, O_POINTS},
        {"jobs", required_argument, NULL, 'j'},  {"quiet", no_argument, NULL, 'q'},
        {"help", no_argument, NULL, 'h'},        {NULL, 0, NULL, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "p:v:s:o:j:qh", opts, NULL)) != -1) {
        switch (c) {
        case 'p': a->key = optarg; break;
        case 'v': a->values_text = optarg; break;
        case 's':
            if (scenario_args_add_set(&a->sa, optarg)) return EXIT_USAGE;
            break;
        case 'o': a->out = optarg; break;
        case O_POINTS:
            if (add_points(&a->sa, optarg)) return EXIT_USAGE;
            break;
        case 'j':
            if (parse_jobs(optarg, &a->jobs)) return EXIT_USAGE;
            break;
        case 'q': a->quiet = 1; break;
        case 'h': usage(stdout); return -1;
        default: usage(stderr); return EXIT_USAGE;
        }
    }
    return EXIT_OK;
}

static int parse_args(int argc, char **argv, sweep_args *a)
{
    memset(a, 0, sizeof *a);
    a->out = "out/sweep";
    int rc = parse_options(argc, argv, a);
    if (rc != EXIT_OK) return rc;
    if (optind < argc) a->sa.file = argv[optind++];
    if (optind < argc) {
        fprintf(stderr, "hoistdyn sweep: unexpected argument '%s' (one scenario file at most)\n", argv[optind]);
        return EXIT_USAGE;
    }
    if (!a->key || !a->values_text) {
        fprintf(stderr, "hoistdyn sweep: --param KEY and --values LIST are required (see hoistdyn sweep --help)\n");
        return EXIT_USAGE;
    }
    if (check_out_dir("--out", a->out) != EXIT_OK) return EXIT_USAGE;
    return parse_values(a->values_text, a);
}

/* ---- the scenarios, all checked before anything runs ------------------------------------ */

/* hd_scenario_set's messages start with the option they came from; here that is --values. */
static const char *without_origin(const char *msg)
{
    return strncmp(msg, "--set: ", 7) ? msg : msg + 7;
}

static int scenario_of_value(const hd_scenario *base, const sweep_args *a, int k, hd_scenario *sc)
{
    char num[64], assignment[512];
    hd_scenario_format_number(num, sizeof num, a->values[k]);
    snprintf(assignment, sizeof assignment, "%s=%s", a->key, num);
    hd_error err = {0};
    *sc = *base;
    if (hd_scenario_set(sc, assignment, &err) != HD_OK) {
        const char *m = without_origin(err.msg);
        if (strstr(m, "unknown key") || strstr(m, "unknown group") || strstr(m, "group.name"))
            fprintf(stderr, "hoistdyn sweep: --param: %s\n", m);
        else fprintf(stderr, "hoistdyn sweep: --values: value %d of %d: %s\n", k + 1, a->n_values, m);
        return EXIT_USAGE;
    }
    if (hd_scenario_validate(sc, &err) != HD_OK) {
        fprintf(stderr, "hoistdyn sweep: --values: value %d of %d (%s = %s): %s\n", k + 1, a->n_values, a->key, num,
                err.msg);
        return EXIT_USAGE;
    }
    return EXIT_OK;
}

static int build_scenarios(const hd_scenario *base, const sweep_args *a, hd_scenario **out)
{
    hd_scenario *sc = malloc((size_t)a->n_values * sizeof *sc);
    if (!sc) {
        fprintf(stderr, "hoistdyn sweep: out of memory\n");
        return EXIT_FAILED;
    }
    for (int k = 0; k < a->n_values; k++)
        if (scenario_of_value(base, a, k, &sc[k]) != EXIT_OK) {
            free(sc);
            return EXIT_USAGE;
        }
    *out = sc;
    return EXIT_OK;
}

/* ---- one value: run, analyse, fill the row ----------------------------------------------- */

static void note_time(void *ctx, double t, double t_end)
{
    (void)t_end;
    ((sweep_row *)ctx)->t_reached = t;
}

static double channel_max_abs(const hd_run_result *r, const char *name)
{
    int c = hd_observe_find(&r->ch, name);
    if (c < 0) return NAN;
    double m = 0;
    for (int k = 0; k < r->n_samples; k++) m = fmax(m, fabs(r->series[(size_t)k * r->ch.n + c]));
    return m;
}

static void drum_tensions(const hd_run_result *r, sweep_row *row)
{
    int a = hd_observe_find(&r->ch, "T_drum_left"), b = hd_observe_find(&r->ch, "T_drum_right");
    double lo = INFINITY, hi = -INFINITY, ratio = 0;
    for (int k = 0; a >= 0 && b >= 0 && k < r->n_samples; k++) {
        double x = r->series[(size_t)k * r->ch.n + a], y = r->series[(size_t)k * r->ch.n + b];
        lo = fmin(lo, fmin(x, y));
        hi = fmax(hi, fmax(x, y));
        ratio = fmax(ratio, x > y ? x / y : y / x);
    }
    row->col[COL_TMIN] = lo, row->col[COL_TMAX] = hi, row->col[COL_RATIO] = ratio;
}

static void fill_responses(const hd_run_result *r, sweep_row *row)
{
    row->col[COL_C1U] = channel_max_abs(r, "C1_U_dyn");
    row->col[COL_C2U] = channel_max_abs(r, "C2_U_dyn");
    row->col[COL_PU] = channel_max_abs(r, "P_U_dyn");   /* NAN without a pulley */
    row->col[COL_C1Y] = channel_max_abs(r, "C1_Y");
    row->col[COL_C2Y] = channel_max_abs(r, "C2_Y");
    drum_tensions(r, row);
    row->col[COL_WALL] = r->wall_s;
    row->col[COL_STEPS] = (double)r->stats.steps;
}

/* Q_total / S_total over the rope grid and the bodies, as `hoistdyn analyze` computes them
 * from the files (same view, same defaults; cf. tests/test_analysis_trip.c). */
static hd_status analyse_fields(const hd_hoist *h, const hd_run_result *r, const hd_analysis_opts *o,
                                sweep_row *row, hd_error *err)
{
    int P = h->sc.output_points;
    hd_field_view v = {r->n_field_samples, P, r->n_fields, r->field_t, 1, {NULL, NULL, NULL, NULL}};
    for (int s = 0; s < 4; s++)
        if (h->sec[s] >= 0) v.u[s] = r->fields + (size_t)h->sec[s] * 3 * P;
    static const char *names[3] = {"C1_U_dyn", "C2_U_dyn", "P_U_dyn"};
    hd_body_channel b[3];
    int nb = 0;
    for (int k = 0; k < 3; k++) {
        int c = hd_observe_find(&r->ch, names[k]);
        if (c >= 0) b[nb++] = (hd_body_channel){names[k], r->series + c, r->n_samples, r->ch.n, 0.0, 1.0 / h->sc.output_rate};
    }
    hd_field_analysis fa;
    hd_status st = hd_analyze_fields(&v, nb, b, o, &fa, err);
    if (st != HD_OK) return st;
    row->col[COL_Q] = fa.qs.Q_total, row->col[COL_S] = fa.qs.S_total;
    row->col[COL_Q_RAW] = fa.qs_raw.Q_total, row->col[COL_S_RAW] = fa.qs_raw.S_total;
    /* the largest vibration (detrended) anywhere along each side: the envelope's peak */
    for (int side = 0; side < 2; side++) {
        double m = 0;
        for (int k = 0; k < fa.n_t; k++) m = fmax(m, fa.amp[side][k]);
        row->col[side ? COL_VIB_R : COL_VIB_L] = m;
    }
    hd_field_analysis_free(&fa);
    return HD_OK;
}

/* The largest spectrum peak of C1_U_dyn in the analysis band (analyze's f_peak) and the largest
 * |C1_U_dyn| after detrending: without the quasi-static lag under the drive's acceleration,
 * which max_abs_C1_U_dyn is mostly made of. */
static hd_status analyse_c1(const hd_hoist *h, const hd_run_result *r, const hd_analysis_opts *o, sweep_row *row,
                            hd_error *err)
{
    int c = hd_observe_find(&r->ch, "C1_U_dyn");
    double f_exc = h->sc.v_max / (2 * M_PI * h->sc.R_d);
    hd_channel_analysis ca;
    hd_status st = hd_analyze_channel(r->series + c, r->n_samples, r->ch.n, 0.0, 1.0 / h->sc.output_rate, f_exc, o,
                                      &ca, err);
    if (st != HD_OK) return st;
    row->col[COL_FDOM] = ca.n_peaks ? ca.peak[0].freq : NAN;
    double m = 0;
    for (int k = 0; k < ca.n; k++) m = fmax(m, fabs(ca.x[k]));
    row->col[COL_C1U_VIB] = m;
    hd_channel_analysis_free(&ca);
    return HD_OK;
}

static void run_value(const hd_scenario *sc, double value, sweep_row *row)
{
    hd_error err = {0};
    hd_run_result res;
    hd_analysis_opts o;
    hd_analysis_default_opts(&o);
    row->col[COL_VALUE] = value;
    hd_hoist *h = malloc(sizeof *h);
    hd_status st = h ? hd_hoist_build(h, sc, 1, &err) : hd_error_set(&err, HD_ESYSTEM, "out of memory");
    if (st == HD_OK) {
        st = hd_run_trip(h, 1, note_time, row, &res, &err);
        if (st == HD_OK) {
            fill_responses(&res, row);
            st = analyse_fields(h, &res, &o, row, &err);
            if (st == HD_OK) st = analyse_c1(h, &res, &o, row, &err);
            if (st != HD_OK) hd_strappend(row->msg, sizeof row->msg, "analysis: %s", err.msg);
            hd_run_result_free(&res);
        } else {
            hd_strappend(row->msg, sizeof row->msg, "%s", err.msg);
        }
        hd_hoist_free(h);
    } else {
        hd_strappend(row->msg, sizeof row->msg, "%s", err.msg);
    }
    free(h);
    row->state = st == HD_OK ? ROW_DONE : ROW_FAILED;
}

/* ---- the pool of workers ----------------------------------------------------------------- */

typedef struct {
    const sweep_args *a;
    const hd_scenario *sc;
    sweep_shared *sh;
    int done;
    double t0;
} pool;

static void progress_value(pool *p, int k)
{
    p->done++;
    if (!isatty(STDERR_FILENO)) return;
    char num[64];
    hd_scenario_format_number(num, sizeof num, p->a->values[k]);
    fprintf(stderr, "\r  value %d/%d (%s = %s) %.2f s, %.0f s elapsed   ", p->done, p->a->n_values, p->a->key, num,
            p->sh->row[k].col[COL_WALL], hd_wall_time() - p->t0);
    if (p->done == p->a->n_values) fprintf(stderr, "\r%78s\r", "");
}

/* Takes values until none is left or a run failed; reports each finished index on fd (-1:
 * in this process, then the progress is printed directly). */
static void worker(pool *p, int fd)
{
    for (;;) {
        if (atomic_load(&p->sh->stop)) return;
        int k = atomic_fetch_add(&p->sh->next, 1);
        if (k >= p->a->n_values) return;
        run_value(&p->sc[k], p->a->values[k], &p->sh->row[k]);
        if (p->sh->row[k].state == ROW_FAILED) atomic_store(&p->sh->stop, 1);
        if (fd < 0) progress_value(p, k);
        else if (write(fd, &k, sizeof k) != (ssize_t)sizeof k) return;   /* the parent is gone */
    }
}

/* Reads the finished indices from the workers until every one has closed its end. */
static void collect(pool *p, int fd)
{
    int k;
    for (;;) {
        ssize_t got = read(fd, &k, sizeof k);
        if (got == (ssize_t)sizeof k && k >= 0 && k < p->a->n_values) progress_value(p, k);
        else if (got < 0 && errno == EINTR) continue;
        else if (got <= 0) return;
    }
}

/* Forks up to jobs workers; returns how many run (0: fork failed, run in this process). */
static int spawn(pool *p, int jobs, int fd_write, pid_t *pid)
{
    int n = 0;
    fflush(NULL);   /* else the children would flush the parent's buffered output again */
    for (int w = 0; w < jobs; w++) {
        pid[n] = fork();
        if (pid[n] < 0) break;
        if (pid[n] == 0) {
            worker(p, fd_write);
            _exit(0);   /* no atexit handlers or stdio flushes of the parent's state */
        }
        n++;
    }
    return n;
}

/* Waits for the workers; -1 when one did not end normally (a crash is not a value's failure). */
static int reap(const pid_t *pid, int n)
{
    int bad = 0;
    for (int w = 0; w < n; w++) {
        int status = 0;
        pid_t got;
        while ((got = waitpid(pid[w], &status, 0)) < 0 && errno == EINTR) {}
        if (got < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            fprintf(stderr, "hoistdyn sweep: worker %d ended abnormally (%s %d)\n", w + 1,
                    WIFSIGNALED(status) ? "signal" : "status", WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
            bad = -1;
        }
    }
    return bad;
}

static int run_parallel(pool *p, int jobs)
{
    int fd[2];
    pid_t pid[MAX_JOBS];
    if (pipe(fd) != 0) return 0;
    int n = spawn(p, jobs, fd[1], pid);
    close(fd[1]);
    if (n > 0) collect(p, fd[0]);
    close(fd[0]);
    return n == 0 ? 0 : reap(pid, n) ? -1 : n;
}

static int default_jobs(int n_values)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int j = cores < 1 ? 1 : cores > MAX_JOBS ? MAX_JOBS : (int)cores;
    return j < n_values ? j : n_values;
}

/* Runs every value; returns the number of workers used, -1 when a worker crashed. */
static int run_all(pool *p)
{
    int jobs = p->a->jobs ? p->a->jobs : default_jobs(p->a->n_values);
    if (jobs > p->a->n_values) jobs = p->a->n_values;
    if (openblas_set_num_threads) openblas_set_num_threads(1);
    int used = jobs > 1 ? run_parallel(p, jobs) : 0;
    if (used == 0) {   /* --jobs 1, or no fork: here */
        worker(p, -1);
        used = 1;
    }
    return used;
}

/* ---- outputs ----------------------------------------------------------------------------- */

static void put_cell(FILE *f, int c, double v)
{
    if (isnan(v)) return;   /* an empty cell: no pulley (traditional), no peak in band */
    if (c == COL_STEPS) fprintf(f, "%.0f", v);
    else fprintf(f, "%.10g", v);
}

static int write_csv(result_folder *rf, const sweep_shared *sh, int n)
{
    atomic_file af;
    if (result_open(rf, &af, "sweep.csv")) return -1;
    for (int c = 0; c < N_COLS; c++) fprintf(af.f, "%s%c", columns[c].name, c + 1 < N_COLS ? ',' : '\n');
    for (int k = 0; k < n; k++)
        for (int c = 0; c < N_COLS; c++) {
            put_cell(af.f, c, sh->row[k].col[c]);
            fputc(c + 1 < N_COLS ? ',' : '\n', af.f);
        }
    return result_commit(rf, &af, "sweep");
}

static cJSON *columns_json(void)
{
    cJSON *a = cJSON_CreateArray();
    for (int c = 0; c < N_COLS; c++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddStringToObject(o, "name", columns[c].name);
        cJSON_AddStringToObject(o, "unit", columns[c].unit);
        cJSON_AddItemToArray(a, o);
    }
    return a;
}

static int write_json(result_folder *rf, const sweep_args *a, const hd_scenario *base, const sweep_shared *sh, int workers,
                      double wall)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "hoistdyn_version", HD_VERSION);
    cJSON_AddStringToObject(o, "param", a->key);
    cJSON_AddItemToObject(o, "values", cJSON_CreateDoubleArray(a->values, a->n_values));
    char *sj = hd_scenario_to_json(base);
    cJSON_AddItemToObject(o, "scenario", sj ? cJSON_Parse(sj) : cJSON_CreateNull());
    free(sj);
    double sum = 0;
    for (int k = 0; k < a->n_values; k++) sum += sh->row[k].col[COL_WALL];
    cJSON_AddNumberToObject(o, "workers", workers);
    cJSON_AddNumberToObject(o, "wall_time_s", wall);
    cJSON_AddNumberToObject(o, "runs_wall_time_sum_s", sum);
    cJSON_AddItemToObject(o, "columns", columns_json());
    cJSON *files = cJSON_AddArrayToObject(o, "files");
    cJSON_AddItemToArray(files, cJSON_CreateString("sweep.csv"));
    return result_write_json(rf, "sweep.json", o, "sweep");
}

static void print_table(const sweep_args *a, const sweep_shared *sh, int workers, double wall)
{
    printf("hoistdyn sweep %s: %d values, %d worker%s, %.2f s wall\n", a->key, a->n_values, workers,
           workers > 1 ? "s" : "", wall);
    printf("  %12s %9s %9s %9s %9s %9s %11s %10s %8s %8s %6s\n", "value", "|C1 U|mm", "vib C1 mm", "|C2 U|mm",
           "|P U|mm", "|C1 Y|mm", "Q_total m2", "S_total m", "f_dom Hz", "T ratio", "wall s");
    for (int k = 0; k < a->n_values; k++) {
        const double *c = sh->row[k].col;
        printf("  %12.6g %9.4g %9.4g %9.4g %9.4g %9.4g %11.5g %10.5g %8.3f %8.4f %6.2f\n", c[COL_VALUE], 1e3 * c[COL_C1U],
               1e3 * c[COL_C1U_VIB], 1e3 * c[COL_C2U], 1e3 * c[COL_PU], 1e3 * c[COL_C1Y], c[COL_Q], c[COL_S], c[COL_FDOM],
               c[COL_RATIO], c[COL_WALL]);
    }
    printf("  results in %s/sweep.csv, %s/sweep.json\n", a->out, a->out);
}

/* The first failed value (by index), reported with where its run stopped; else the first
 * value left unfinished (by a crashed worker). 0 when every value is done. */
static int report_failure(const sweep_args *a, const sweep_shared *sh)
{
    int first[2] = {-1, -1};   /* failed, unfinished */
    for (int k = a->n_values - 1; k >= 0; k--)
        if (sh->row[k].state != ROW_DONE) first[sh->row[k].state == ROW_FAILED ? 0 : 1] = k;
    int k = first[0] >= 0 ? first[0] : first[1];
    if (k < 0) return 0;
    char num[64];
    hd_scenario_format_number(num, sizeof num, a->values[k]);
    if (first[0] >= 0)
        fprintf(stderr, "hoistdyn sweep: value %d of %d (%s = %s) failed after reaching t = %.2f s: %s\n", k + 1,
                a->n_values, a->key, num, sh->row[k].t_reached, sh->row[k].msg);
    else
        fprintf(stderr, "hoistdyn sweep: value %d of %d (%s = %s) did not finish (after t = %.2f s)\n", k + 1, a->n_values,
                a->key, num, sh->row[k].t_reached);
    fprintf(stderr, "hoistdyn sweep: nothing written\n");
    return 1;
}

static int run_and_write(const sweep_args *a, const hd_scenario *base, const hd_scenario *sc)
{
    size_t bytes = sizeof(sweep_shared) + (size_t)a->n_values * sizeof(sweep_row);
    sweep_shared *sh = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (sh == MAP_FAILED) {
        fprintf(stderr, "hoistdyn sweep: cannot map %zu bytes for the results: %s\n", bytes, strerror(errno));
        return EXIT_FAILED;
    }
    atomic_init(&sh->next, 0);
    atomic_init(&sh->stop, 0);
    pool p = {a, sc, sh, 0, hd_wall_time()};
    int workers = run_all(&p), rc = EXIT_OK;
    double wall = hd_wall_time() - p.t0;
    result_folder rf;   /* sweep.csv and sweep.json, manifest.json last (docs/limits.md) */
    if (report_failure(a, sh) || workers < 0) rc = EXIT_FAILED;
    else if (result_begin(&rf, a->out, "sweep") != EXIT_OK) {
        rc = EXIT_FAILED;
    } else if (write_csv(&rf, sh, a->n_values) || write_json(&rf, a, base, sh, workers, wall)) {
        result_fail(&rf);
        rc = EXIT_FAILED;
    } else if (result_finish(&rf)) {
        rc = EXIT_FAILED;
    } else if (!a->quiet) {
        print_table(a, sh, workers, wall);
    }
    munmap(sh, bytes);
    return rc;
}

int cmd_sweep(int argc, char **argv)
{
    sweep_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc != EXIT_OK) {
        free(a.values);
        return rc < 0 ? EXIT_OK : rc;
    }
    hd_scenario base, *sc = NULL;
    rc = scenario_args_load(&a.sa, &base);
    if (rc == EXIT_OK) rc = build_scenarios(&base, &a, &sc);
    if (rc == EXIT_OK) rc = run_and_write(&a, &base, sc);
    free(sc);
    free(a.values);
    return rc;
}
