/* trip_summary.c - a small program on libhoistdyn's public API: builds a hoist from the
 * paper's base case, an optional JSON file and KEY=VALUE arguments, prints its lowest
 * natural frequencies, simulates the trip while printing every tenth second as it comes,
 * then reads channels by name and prints the largest responses and the traction check.
 *
 *   trip_summary [SCENARIO.json] [KEY=VALUE ...] [backend=NAME]
 *
 * Exit status: 0 done, 1 the simulation failed, 2 bad input. */
#include <hoistdyn/hoistdyn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void every_tenth_second(void *ctx, int k, int n, const double *values)
{
    const int *col = ctx; /* index of C1_U_dyn */
    (void)n;
    if (k % 1000 == 0) printf("  t = %5.1f s   C1_U_dyn = %+.5f m\n", values[0], values[*col]);
}

/* Prints the message; the exit status for it: 2 bad input, 1 the simulation failed. */
static int report(const hd_error *err)
{
    fprintf(stderr, "trip_summary: %s (%s)\n", err->msg, hd_status_name(err->status));
    return err->status == HD_EINPUT ? 2 : 1;
}

int main(int argc, char **argv)
{
    hd_error err = {0};
    hoistdyn_scenario *sc = hoistdyn_scenario_new();
    hoistdyn_hoist *h = NULL;
    hoistdyn_modes *md = NULL;
    hoistdyn_result *r = NULL;
    double *x = NULL;
    int rc = 0;
    hoistdyn_run_opts opts;
    hoistdyn_run_default_opts(&opts);
    for (int i = 1; i < argc; i++) {
        hd_status st;
        if (!strncmp(argv[i], "backend=", 8)) opts.backend = argv[i] + 8, st = HD_OK;
        else if (strchr(argv[i], '=')) st = hoistdyn_scenario_set(sc, argv[i], &err);
        else st = hoistdyn_scenario_load_file(sc, argv[i], &err);
        if (st != HD_OK) goto failed;
    }
    if (hoistdyn_hoist_build(sc, &h, &err) != HD_OK) goto failed;
    printf("hoistdyn %s: trip of %.2f s, %d coordinates\n", hoistdyn_version(), hoistdyn_hoist_trip_time(h),
           hoistdyn_hoist_coordinates(h));

    if (hoistdyn_modes_at(h, 0, &md, &err) != HD_OK) goto failed;
    printf("longitudinal frequencies at the start: %.5f %.5f %.5f Hz\n", hoistdyn_modes_frequency(md, HOISTDYN_LONGITUDINAL, 0),
           hoistdyn_modes_frequency(md, HOISTDYN_LONGITUDINAL, 1), hoistdyn_modes_frequency(md, HOISTDYN_LONGITUDINAL, 2));

    int col = hoistdyn_hoist_channel(h, "C1_U_dyn");
    opts.on_sample = every_tenth_second, opts.ctx = &col;
    if (hoistdyn_run(h, &opts, &r, &err) != HD_OK) goto failed;

    int n = hoistdyn_result_samples(r);
    x = malloc((size_t)n * sizeof *x);
    const char *names[] = {"C1_U_dyn", "C2_U_dyn", "C1_Y"};
    for (int c = 0; c < 3; c++) {
        if (hoistdyn_result_channel(r, names[c], x, &err) != HD_OK) goto failed;
        double m = 0;
        for (int k = 0; k < n; k++) m = fmax(m, fabs(x[k]));
        printf("max |%s| = %.4f m\n", names[c], m);
    }
    hoistdyn_traction tr;
    if (hoistdyn_result_traction(r, &tr, &err) != HD_OK) goto failed;
    printf("traction: largest T_tight/T_slack %.4f, limit %.4f: %s\n", tr.ratio, tr.limit, tr.ok ? "no slip" : "SLIP");
    hoistdyn_run_info info;
    hoistdyn_result_info(r, &info);
    printf("backend %s, %ld steps of %g s, %.3f s wall\n", info.backend, info.steps, info.step, info.wall_s);
    goto done;
failed:
    rc = report(&err);
done:
    free(x);
    hoistdyn_result_free(r);
    hoistdyn_modes_free(md);
    hoistdyn_hoist_free(h);
    hoistdyn_scenario_free(sc);
    return rc;
}
