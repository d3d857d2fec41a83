/* bench_backends.c - wall time of the full default trip on every backend that loads, side
 * by side: native (monolithic DAE), native-cosim and the engine plugins (co-simulation,
 * iterated to 1e-9 m). Repetitions are interleaved across the backends so that all see the
 * same machine noise; medians are quoted. A program, not a test.
 *
 *   bench_backends [--repeat R] [--step H] */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "hd_registry.h"
#include "hd_run.h"

enum { MAX_B = 8, MAX_R = 101 };

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void collect(void *ctx, const hd_backend_info *in)
{
    char (*names)[64] = ctx;
    for (int i = 0; in->loads && i < MAX_B; i++)
        if (!names[i][0]) {
            snprintf(names[i], 64, "%s", in->name);
            return;
        }
}

static void cpu_model(char *buf, size_t len)
{
    snprintf(buf, len, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[512];
    while (f && fgets(line, sizeof line, f))
        if (!strncmp(line, "model name", 10) && strchr(line, ':')) {
            snprintf(buf, len, "%s", strchr(line, ':') + 2);
            buf[strcspn(buf, "\n")] = 0;
            break;
        }
    if (f) fclose(f);
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {{"repeat", required_argument, NULL, 'r'}, {"step", required_argument, NULL, 'h'},
                                         {"help", no_argument, NULL, 'H'}, {NULL, 0, NULL, 0}};
    int R = 5, c;
    double step = 0;
    while ((c = getopt_long(argc, argv, "r:h:", opts, NULL)) != -1) {
        if (c == 'r') R = atoi(optarg);
        else if (c == 'h') step = atof(optarg);
        else {
            printf("usage: bench_backends [--repeat R] [--step H]\n");
            return c == 'H' ? 0 : 2;
        }
    }
    if (R < 1 || R > MAX_R) R = 5;
    char names[MAX_B][64] = {{0}}, cpu[256];
    hd_backend_list(collect, names);
    int nb = 0;
    while (nb < MAX_B && names[nb][0]) nb++;
    struct utsname u;
    uname(&u);
    cpu_model(cpu, sizeof cpu);
    printf("hoistdyn %s backend benchmark: full default trip, %ld CPUs (%s), %s %s\n", HD_VERSION, sysconf(_SC_NPROCESSORS_ONLN),
           cpu, u.sysname, u.release);
    hd_scenario sc;
    hd_scenario_default(&sc);
    if (step > 0) sc.h = step;
    static double wall[MAX_B][MAX_R];
    static hd_run_result last[MAX_B];
    for (int r = 0; r < R; r++)
        for (int b = 0; b < nb; b++) {
            hd_backend_ref br;
            hd_error err;
            hd_run_result res;
            if (hd_backend_load(names[b], &br, &err) != HD_OK) return 1;
            hd_status st;
            if (br.api) {
                hd_cosim_params cp = {.tol = 1e-9, .max_iter = 30};
                st = hd_run_trip_cosim(&sc, br.api, &cp, 0, 0, NULL, NULL, &res, &err);
            } else {
                hd_hoist *h = malloc(sizeof *h);
                st = hd_hoist_build(h, &sc, 1, &err);
                if (st == HD_OK) st = hd_run_trip(h, 0, NULL, NULL, &res, &err);
                hd_hoist_free(h);
                free(h);
            }
            hd_backend_unload(&br);
            if (st != HD_OK) {
                fprintf(stderr, "%s: %s\n", names[b], err.msg);
                return 1;
            }
            wall[b][r] = res.wall_s;
            if (r > 0) hd_run_result_free(&last[b]);
            last[b] = res;
        }
    printf("median of %d interleaved runs, h = %.3g s, %.2f s simulated\n\n", R, last[0].h, last[0].t_end);
    printf("  %-14s %10s %10s %12s %14s %10s\n", "backend", "wall [s]", "x real", "vs native", "iter / step", "min..max");
    double base = 0;
    for (int b = 0; b < nb; b++) {
        double s[MAX_R];
        memcpy(s, wall[b], (size_t)R * sizeof *s);
        qsort(s, (size_t)R, sizeof *s, cmp);
        double med = R % 2 ? s[R / 2] : 0.5 * (s[R / 2 - 1] + s[R / 2]);
        if (b == 0) base = med;
        double ips = last[b].cosim.steps ? (double)last[b].cosim.iterations / last[b].cosim.steps : 1.0;
        printf("  %-14s %10.3f %10.1f %11.2fx %14.2f %4.2f..%.2f\n", names[b], med, last[b].t_end / med, med / base, ips,
               s[0], s[R - 1]);
        hd_run_result_free(&last[b]);
    }
    return 0;
}
