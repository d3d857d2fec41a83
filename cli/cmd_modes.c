/* hoistdyn modes: natural frequencies of the frozen configuration at one time of the trip. */
#include <getopt.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "commands.h"
#include "hd_hoist.h"
#include "hd_modes.h"

static void usage(FILE *f)
{
    fprintf(f,
            "Usage: hoistdyn modes [SCENARIO.json] [options]\n"
            "Natural frequencies of the linearised, undamped hoist with the rope lengths and\n"
            "tensions frozen at one instant of the trip (constraints eliminated).\n\n"
            "  -t, --at T             time into the trip in seconds (default 0)\n"
            "  -n, --count N          modes per family to print (default 6)\n"
            "  -s, --set KEY=VALUE    override one scenario value\n"
            "      --csv FILE         also write the table as CSV\n"
            "  -h, --help             this text\n\n"
            "Exit status: 0 done, 1 the computation failed, 2 bad input.\n");
}

static int parse_double(const char *opt, const char *text, double *v)
{
    char *end;
    *v = strtod(text, &end);
    if (end == text || *end) {
        fprintf(stderr, "hoistdyn modes: %s expects a number, got '%s'\n", opt, text);
        return -1;
    }
    return 0;
}

int cmd_modes(int argc, char **argv)
{
    static const struct option opts[] = {{"at", required_argument, NULL, 't'},
                                         {"count", required_argument, NULL, 'n'},
                                         {"set", required_argument, NULL, 's'},
                                         {"csv", required_argument, NULL, 'C'},
                                         {"help", no_argument, NULL, 'h'},
                                         {NULL, 0, NULL, 0}};
    scenario_args sa = {0};
    double at = 0, count_d = 6;
    const char *csv = NULL;
    int c;
    while ((c = getopt_long(argc, argv, "t:n:s:h", opts, NULL)) != -1) {
        switch (c) {
        case 't':
            if (parse_double("--at", optarg, &at)) return EXIT_USAGE;
            break;
        case 'n':
            if (parse_double("--count", optarg, &count_d) || count_d < 1 || count_d != (int)count_d) {
                fprintf(stderr, "hoistdyn modes: --count expects a whole number >= 1, got '%s'\n", optarg);
                return EXIT_USAGE;
            }
            break;
        case 's':
            if (scenario_args_add_set(&sa, optarg)) return EXIT_USAGE;
            break;
        case 'C': csv = optarg; break;
        case 'h': usage(stdout); return EXIT_OK;
        default: usage(stderr); return EXIT_USAGE;
        }
    }
    if (optind < argc) sa.file = argv[optind++];
    if (optind < argc) {
        fprintf(stderr, "hoistdyn modes: unexpected argument '%s'\n", argv[optind]);
        return EXIT_USAGE;
    }
    hd_scenario sc;
    int rc = scenario_args_load(&sa, &sc);
    if (rc != EXIT_OK) return rc;
    hd_hoist *h = malloc(sizeof *h);
    hd_error err = {0};
    if (!h || hd_hoist_build(h, &sc, 1, &err) != HD_OK) {
        fprintf(stderr, "hoistdyn: %s\n", h ? err.msg : "out of memory");
        free(h);
        return EXIT_USAGE;
    }
    double T = hd_hoist_trip_time(h);
    if (!(at >= 0 && at <= T)) { /* also refuses NaN */
        fprintf(stderr, "hoistdyn modes: --at expects a time within the trip, 0 to %.3f s, got %g\n", T, at);
        hd_hoist_free(h);
        free(h);
        return EXIT_USAGE;
    }
    hd_frame fr;
    h->model.kinematics(h->model.kin_ctx, at, &fr);
    hd_modes md;
    if (hd_modes_compute(&h->model, &fr, 0, &md, &err) != HD_OK) {
        fprintf(stderr, "hoistdyn modes: %s\n", err.msg);
        hd_hoist_free(h);
        free(h);
        return EXIT_FAILED;
    }
    double l[4];
    hd_hoist_lengths(h, at, l);
    int n = (int)count_d;
    printf("# %s system frozen at t = %.3f s: l1 = %.2f, l2 = %.2f, l3 = %.2f, l4 = %.2f m\n",
           h->tensioned ? "tensioned" : "traditional", at, l[0], l[1], l[2], l[3]);
    printf("# N_u = %d, N_y = %d\n%-6s %14s %14s\n", sc.N_u, sc.N_y, "mode", "longitudinal_Hz", "lateral_Hz");
    for (int k = 0; k < n; k++) {
        printf("%-6d", k + 1);
        for (int fam = 0; fam < 2; fam++)
            if (k < md.n[fam]) printf(" %14.6f", md.f[fam][k]);
            else printf(" %14s", "-");
        printf("\n");
    }
    rc = EXIT_OK;
    if (csv) {
        FILE *f = fopen(csv, "w");
        if (!f) {
            fprintf(stderr, "hoistdyn modes: cannot write %s\n", csv);
            rc = EXIT_FAILED;
        } else {
            fprintf(f, "mode,longitudinal_Hz,lateral_Hz\n");
            for (int k = 0; k < n; k++)
                fprintf(f, "%d,%.9g,%.9g\n", k + 1, k < md.n[0] ? md.f[0][k] : 0.0 / 0.0,
                        k < md.n[1] ? md.f[1][k] : 0.0 / 0.0);
            if (fclose(f) != 0) rc = EXIT_FAILED;
        }
    }
    hd_modes_free(&md);
    hd_hoist_free(h);
    free(h);
    return rc;
}
