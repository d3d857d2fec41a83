/* hoistdyn compare: one scenario on several backends against the native monolithic DAE at
 * a fine step; per channel the relative L2 and the largest error at h, h/2, h/4 with the
 * observed order, and the wall time. */
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_common.h"
#include "commands.h"
#include "hd_registry.h"
#include "hd_run.h"

static const char *channels[] = {"C1_U_dyn", "C2_U_dyn", "C1_Y", "C2_Y", "P_U_dyn", "P_theta_dyn", "T_drum_left"};
enum { NCH = sizeof channels / sizeof *channels, LEVELS = 3, MAX_BACKENDS = 8 };

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: hoistdyn compare [SCENARIO.json] [options]\n"
            "Runs the scenario on several rigid-body backends at h, h/2 and h/4 and compares each\n"
            "with the native monolithic run at a fine step.\n\n"
            "  -b, --backends LIST    comma-separated (default: every backend that loads)\n"
            "      --t-end T          compare the first T seconds only (default: the whole trip)\n"
            "      --ref-divisor K    reference step h / K (default 16)\n"
            "      --csv FILE         also write the table as CSV\n"
            "      --coupling-tol X   co-simulation interface tolerance in m (default 1e-9)\n"
            "      --staggered        co-simulate without iterating\n"
            "  -s, --set KEY=VALUE    override one scenario value (numerics.h sets h)\n"
            "  -h, --help             this text\n\n"
            "Exit status: 0 done, 1 a run failed, 2 bad input.\n");
}

typedef struct {
    double l2[NCH], max[NCH], wall, h;
} level_result;

static void errors(const hd_run_result *r, const hd_run_result *ref, level_result *out)
{
    for (int c = 0; c < NCH; c++) {
        int a = hd_observe_find(&r->ch, channels[c]), b = hd_observe_find(&ref->ch, channels[c]);
        double num = 0, den = 0, mx = 0;
        if (a < 0 || b < 0) {
            out->l2[c] = out->max[c] = NAN;
            continue;
        }
        int n = r->n_samples < ref->n_samples ? r->n_samples : ref->n_samples;
        for (int k = 0; k < n; k++) {
            double x = r->series[(size_t)k * r->ch.n + a], y = ref->series[(size_t)k * ref->ch.n + b];
            num += (x - y) * (x - y), den += y * y;
            if (fabs(x - y) > mx) mx = fabs(x - y);
        }
        out->l2[c] = sqrt(num / den), out->max[c] = mx;
    }
    out->wall = r->wall_s, out->h = r->h;
}

static int run_one(const char *name, const hd_scenario *sc, double h, double t_end, const hd_cosim_params *cp,
                   hd_run_result *res)
{
    hd_scenario s = *sc;
    s.h = h;
    hd_error err = {0};
    hd_backend_ref br;
    if (hd_backend_load(name, &br, &err) != HD_OK) {
        fprintf(stderr, "hoistdyn compare: %s\n", err.msg);
        return EXIT_USAGE;
    }
    if (isatty(STDERR_FILENO)) fprintf(stderr, "  running %s at h = %.3g s ...\n", name, h);
    hd_status st;
    if (br.api) {
        st = hd_run_trip_cosim(&s, br.api, cp, 0, t_end, NULL, NULL, res, &err);
    } else {
        hd_hoist *ho = malloc(sizeof *ho);
        st = ho ? hd_hoist_build(ho, &s, 1, &err) : HD_ESYSTEM;
        if (st == HD_OK) st = hd_run_trip_until(ho, 0, t_end, NULL, NULL, res, &err);
        if (ho) hd_hoist_free(ho);
        free(ho);
    }
    hd_backend_unload(&br);
    if (st != HD_OK) {
        fprintf(stderr, "hoistdyn compare: %s at h = %g s failed: %s\n", name, h, err.msg);
        return EXIT_FAILED;
    }
    return EXIT_OK;
}

static void collect_loadable(void *ctx, const char *name, const hd_backend_api *api, const char *path, const char *problem)
{
    char (*list)[64] = ctx;
    (void)api, (void)path;
    if (problem) return;
    for (int i = 0; i < MAX_BACKENDS; i++)
        if (!list[i][0]) {
            snprintf(list[i], 64, "%s", name);
            return;
        }
}

static void print_tables(FILE *f, char names[][64], int nb, level_result res[][LEVELS], int csv)
{
    if (csv) fprintf(f, "channel,backend,h_s,rel_l2,max_abs_error,observed_order,wall_s\n");
    for (int c = 0; c < NCH; c++) {
        if (!csv) fprintf(f, "\n%s\n  %-14s %10s %12s %14s %8s %9s\n", channels[c], "backend", "h [s]", "rel L2 [%]",
                          "max |error|", "order", "wall [s]");
        for (int b = 0; b < nb; b++)
            for (int l = 0; l < LEVELS; l++) {
                const level_result *r = &res[b][l];
                double order = l > 0 ? log2(res[b][l - 1].l2[c] / r->l2[c]) : NAN;
                if (isnan(r->l2[c])) continue;
                if (csv)
                    fprintf(f, "%s,%s,%.6g,%.6g,%.6g,%.4g,%.4g\n", channels[c], names[b], r->h, r->l2[c], r->max[c], order,
                            r->wall);
                else if (l > 0)
                    fprintf(f, "  %-14s %10.3g %12.5f %14.4g %8.2f %9.3f\n", names[b], r->h, 100 * r->l2[c], r->max[c],
                            order, r->wall);
                else
                    fprintf(f, "  %-14s %10.3g %12.5f %14.4g %8s %9.3f\n", names[b], r->h, 100 * r->l2[c], r->max[c], "",
                            r->wall);
            }
    }
}

int cmd_compare(int argc, char **argv)
{
    static const struct option opts[] = {
        {"backends", required_argument, NULL, 'b'}, {"t-end", required_argument, NULL, 'E'},
        {"ref-divisor", required_argument, NULL, 'R'}, {"csv", required_argument, NULL, 'C'},
        {"coupling-tol", required_argument, NULL, 'T'}, {"staggered", no_argument, NULL, 'G'},
        {"set", required_argument, NULL, 's'}, {"help", no_argument, NULL, 'h'}, {NULL, 0, NULL, 0}};
    scenario_args sa = {0};
    backend_args ba;
    backend_args_default(&ba);
    char names[MAX_BACKENDS][64] = {{0}}, *list = NULL, *end;
    double t_end = 0, divisor = 16;
    const char *csv = NULL;
    int c;
    while ((c = getopt_long(argc, argv, "b:s:h", opts, NULL)) != -1) {
        switch (c) {
        case 'b': list = optarg; break;
        case 'E':
            t_end = strtod(optarg, &end);
            if (end == optarg || *end || !(t_end > 0)) {
                fprintf(stderr, "hoistdyn compare: --t-end expects a time > 0 in seconds, got '%s'\n", optarg);
                return EXIT_USAGE;
            }
            break;
        case 'R':
            divisor = strtod(optarg, &end);
            if (end == optarg || *end || !(divisor >= 2 && divisor <= 256)) {
                fprintf(stderr, "hoistdyn compare: --ref-divisor expects a number from 2 to 256, got '%s'\n", optarg);
                return EXIT_USAGE;
            }
            break;
        case 'C': csv = optarg; break;
        case 'T':
        case 'G':
            if (backend_args_option(&ba, c, optarg) < 0) return EXIT_USAGE;
            break;
        case 's':
            if (scenario_args_add_set(&sa, optarg)) return EXIT_USAGE;
            break;
        case 'h': usage(stdout); return EXIT_OK;
        default: usage(stderr); return EXIT_USAGE;
        }
    }
    if (optind < argc) sa.file = argv[optind++];
    if (optind < argc) {
        fprintf(stderr, "hoistdyn compare: unexpected argument '%s'\n", argv[optind]);
        return EXIT_USAGE;
    }
    hd_scenario sc;
    int rc = scenario_args_load(&sa, &sc);
    if (rc != EXIT_OK) return rc;
    hd_scenario finest = sc;   /* the reference run has the most steps (docs/limits.md) */
    finest.h = sc.h / divisor;
    hd_error cerr = {0};
    if (hd_scenario_check_counts(&finest, t_end, &cerr) != HD_OK) {
        fprintf(stderr, "hoistdyn compare: %s (the reference runs at numerics.h / %g)\n", cerr.msg, divisor);
        return EXIT_USAGE;
    }
    int nb = 0;
    if (list) {
        for (char *save = NULL, *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
            if (nb == MAX_BACKENDS) {
                fprintf(stderr, "hoistdyn compare: at most %d backends\n", MAX_BACKENDS);
                return EXIT_USAGE;
            }
            hd_backend_ref br;
            hd_error err;
            if (hd_backend_load(tok, &br, &err) != HD_OK) {
                fprintf(stderr, "hoistdyn compare: %s\n", err.msg);
                return EXIT_USAGE;
            }
            hd_backend_unload(&br);
            snprintf(names[nb++], 64, "%s", tok);
        }
    } else {
        hd_backend_list(collect_loadable, names);
        while (nb < MAX_BACKENDS && names[nb][0]) nb++;
    }
    hd_cosim_params cp = {ba.coupling_tol, ba.coupling_iter};
    hd_run_result ref;
    if ((rc = run_one("native", &sc, sc.h / divisor, t_end, &cp, &ref)) != EXIT_OK) return rc;
    static level_result res[MAX_BACKENDS][LEVELS];
    for (int b = 0; b < nb && rc == EXIT_OK; b++)
        for (int l = 0; l < LEVELS && rc == EXIT_OK; l++) {
            hd_run_result r;
            if ((rc = run_one(names[b], &sc, sc.h / (1 << l), t_end, &cp, &r)) != EXIT_OK) break;
            errors(&r, &ref, &res[b][l]);
            hd_run_result_free(&r);
        }
    if (rc == EXIT_OK) {
        printf("hoistdyn %s compare: %s system, %.2f s simulated, reference native at h = %.3g s (%.2f s wall)\n",
               HD_VERSION, sc.variant == HD_VARIANT_TENSIONED ? "tensioned" : "traditional", ref.t_end, ref.h, ref.wall_s);
        printf("co-simulation: %s\n", cp.tol > 0 ? "iterated to the interface tolerance (IQN-ILS)" : "staggered, one pass");
        print_tables(stdout, names, nb, res, 0);
        if (csv) {
            FILE *f = fopen(csv, "w");
            if (!f) {
                fprintf(stderr, "hoistdyn compare: cannot write %s\n", csv);
                rc = EXIT_FAILED;
            } else {
                print_tables(f, names, nb, res, 1);
                if (fclose(f)) rc = EXIT_FAILED;
            }
        }
    }
    hd_run_result_free(&ref);
    return rc;
}
