#include "hd_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double hd_wall_time(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void hd_run_integrator_params(const hd_hoist *h, hd_integrator_params *p)
{
    hd_integrator_default_params(p);
    p->rho_inf = h->sc.rho_inf;
    p->newton_tol = h->sc.newton_tol;
    p->max_iter = h->sc.newton_max_iter;
    p->reuse_jacobian = h->sc.reuse_jacobian;
    p->force_scale = hd_hoist_force_scale(h);
}

void hd_run_result_free(hd_run_result *res)
{
    free(res->series);
    free(res->field_t);
    free(res->fields);
    memset(res, 0, sizeof *res);
}

static hd_status alloc_result(const hd_hoist *h, int want_fields, int intervals, hd_run_result *res,
                              hd_error *err)
{
    const hd_scenario *sc = &h->sc;
    hd_observe_channels(h, &res->ch);
    res->n_samples = intervals + 1;
    res->series = malloc((size_t)res->n_samples * res->ch.n * sizeof(double));
    if (want_fields) {
        res->field_every = (int)lround(sc->output_rate / sc->field_rate);
        if (res->field_every < 1) res->field_every = 1;
        res->n_field_samples = intervals / res->field_every + 1;
        res->n_fields = hd_observe_field_count(h, sc->output_points);
        res->field_t = malloc((size_t)res->n_field_samples * sizeof(double));
        res->fields = malloc((size_t)res->n_field_samples * res->n_fields * sizeof(double));
    }
    if (!res->series || (want_fields && (!res->field_t || !res->fields)))
        return hd_error_set(err, HD_ESYSTEM, "out of memory for %d output samples", res->n_samples);
    return HD_OK;
}

hd_status hd_run_trip(const hd_hoist *h, int want_fields, hd_progress_fn progress, void *ctx,
                      hd_run_result *res, hd_error *err)
{
    const hd_scenario *sc = &h->sc;
    memset(res, 0, sizeof *res);
    double dt_out = 1.0 / sc->output_rate, t_end = hd_hoist_end_time(h);
    int substeps = (int)ceil(dt_out / sc->h - 1e-9);
    int intervals = (int)ceil(t_end / dt_out - 1e-9);
    res->h = dt_out / substeps;
    res->t_end = intervals * dt_out;
    hd_status st = alloc_result(h, want_fields, intervals, res, err);
    if (st != HD_OK) {
        hd_run_result_free(res);
        return st;
    }
    hd_integrator it;
    hd_integrator_params p;
    hd_run_integrator_params(h, &p);
    if ((st = hd_integrator_init(&it, &h->model, &p, err)) != HD_OK) {
        hd_run_result_free(res);
        return st;
    }
    double *work = malloc(2 * HD_BASIS_MAX * sizeof(double));
    double t0 = hd_wall_time();
    st = work ? hd_integrator_start(&it, 0.0, NULL, NULL, err)
              : hd_error_set(err, HD_ESYSTEM, "out of memory");
    for (int k = 0; st == HD_OK && k <= intervals; k++) {
        if (k > 0)
            for (int j = 0; j < substeps && st == HD_OK; j++) st = hd_integrator_advance(&it, res->h, err);
        if (st != HD_OK) break;
        it.t = k * dt_out;  /* no drift of the output grid from summed steps */
        hd_observe_sample(h, &it, &res->ch, res->series + (size_t)k * res->ch.n);
        if (want_fields && k % res->field_every == 0) {
            int f = k / res->field_every;
            res->field_t[f] = it.t;
            hd_observe_fields(h, &it, sc->output_points, res->fields + (size_t)f * res->n_fields, work);
        }
        if (progress) progress(ctx, it.t, res->t_end);
    }
    res->wall_s = hd_wall_time() - t0;
    res->stats = it.stats;
    res->factorizations = it.ls.n_factor;
    res->refactorizations = it.ls.n_refactor;
    free(work);
    hd_integrator_free(&it);
    if (st != HD_OK) hd_run_result_free(res);
    return st;
}
