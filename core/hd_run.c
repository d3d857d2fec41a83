#include "hd_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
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

/* What the loop drives: the monolithic integrator, or a co-simulation. */
typedef struct {
    const hd_hoist *h;
    hd_integrator *it;   /* the rope (and, natively, body) integrator */
    hd_cosim *cs;        /* NULL natively */
} stepper;

static hd_status step_once(stepper *sp, double h, hd_error *err)
{
    return sp->cs ? hd_cosim_advance(sp->cs, h, err) : hd_integrator_advance(sp->it, h, err);
}

static void bodies_of(const stepper *sp, hd_body_values *bv)
{
    if (sp->cs) *bv = sp->cs->bv;
    else hd_observe_bodies_native(sp->h, sp->it, bv);
}

static hd_status run_loop(stepper *sp, int want_fields, double t_stop, hd_progress_fn progress, void *ctx,
                          hd_run_result *res, hd_error *err)
{
    const hd_hoist *h = sp->h;
    const hd_scenario *sc = &h->sc;
    double dt_out = 1.0 / sc->output_rate, t_end = t_stop > 0 ? t_stop : hd_hoist_end_time(h);
    int substeps = (int)ceil(dt_out / sc->h - 1e-9);
    int intervals = (int)ceil(t_end / dt_out - 1e-9);
    res->h = dt_out / substeps;
    res->t_end = intervals * dt_out;
    hd_status st = alloc_result(h, want_fields, intervals, res, err);
    double *work = malloc(2 * HD_BASIS_MAX * sizeof(double));
    if (st == HD_OK && !work) st = hd_error_set(err, HD_ESYSTEM, "out of memory");
    for (int k = 0; st == HD_OK && k <= intervals; k++) {
        for (int j = 0; k > 0 && j < substeps && st == HD_OK; j++) st = step_once(sp, res->h, err);
        if (st != HD_OK) break;
        sp->it->t = k * dt_out; /* no drift of the output grid from summed steps */
        hd_body_values bv;
        bodies_of(sp, &bv);
        hd_observe_sample(h, sp->it, &bv, &res->ch, res->series + (size_t)k * res->ch.n);
        if (want_fields && k % res->field_every == 0) {
            int f = k / res->field_every;
            res->field_t[f] = sp->it->t;
            hd_observe_fields(h, sp->it, sc->output_points, res->fields + (size_t)f * res->n_fields, work);
        }
        if (progress) progress(ctx, sp->it->t, res->t_end);
    }
    res->stats = sp->it->stats;
    res->factorizations = sp->it->ls.n_factor;
    res->refactorizations = sp->it->ls.n_refactor;
    if (sp->cs) res->cosim = sp->cs->stats;
    free(work);
    if (st != HD_OK) hd_run_result_free(res);
    return st;
}

hd_status hd_run_trip_until(const hd_hoist *h, int want_fields, double t_end, hd_progress_fn progress,
                            void *ctx, hd_run_result *res, hd_error *err)
{
    memset(res, 0, sizeof *res);
    snprintf(res->backend, sizeof res->backend, "native");
    hd_integrator it;
    hd_integrator_params p;
    hd_run_integrator_params(h, &p);
    hd_status st = hd_integrator_init(&it, &h->model, &p, err);
    if (st != HD_OK) return st;
    double t0 = hd_wall_time();
    st = hd_integrator_start(&it, 0.0, NULL, NULL, err);
    stepper sp = {h, &it, NULL};
    if (st == HD_OK) st = run_loop(&sp, want_fields, t_end, progress, ctx, res, err);
    if (st == HD_OK) res->wall_s = hd_wall_time() - t0;
    hd_integrator_free(&it);
    return st;
}

hd_status hd_run_trip(const hd_hoist *h, int want_fields, hd_progress_fn progress, void *ctx,
                      hd_run_result *res, hd_error *err)
{
    return hd_run_trip_until(h, want_fields, 0, progress, ctx, res, err);
}

hd_status hd_run_trip_cosim(const hd_scenario *sc, const hd_backend_api *api, const hd_cosim_params *cp,
                            int want_fields, double t_end, hd_progress_fn progress, void *ctx,
                            hd_run_result *res, hd_error *err)
{
    memset(res, 0, sizeof *res);
    hd_cosim *cs = malloc(sizeof *cs);
    if (!cs) return hd_error_set(err, HD_ESYSTEM, "out of memory");
    double t0 = hd_wall_time();
    hd_status st = hd_cosim_init(cs, sc, api, cp, err);
    if (st != HD_OK) {
        free(cs);
        return st;
    }
    stepper sp = {&cs->hoist, &cs->it, cs};
    st = run_loop(&sp, want_fields, t_end, progress, ctx, res, err);
    if (st == HD_OK) {
        res->wall_s = hd_wall_time() - t0;
        snprintf(res->backend, sizeof res->backend, "%s", api->name);
    }
    hd_cosim_free(cs);
    free(cs);
    return st;
}
