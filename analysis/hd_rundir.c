#include "hd_rundir.h"

#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "hd_scenario.h"

hd_status hd_uniform_sampling(const double *t, int n, int stride, double *t0, double *dt, hd_error *err)
{
    if (n < 2) return hd_error_set(err, HD_EINPUT, "need at least 2 time samples, got %d", n);
    *t0 = t[0];
    *dt = (t[(long)(n - 1) * stride] - t[0]) / (n - 1);
    if (!(*dt > 0)) return hd_error_set(err, HD_EINPUT, "time does not increase (t = %g .. %g)", t[0], t[(long)(n - 1) * stride]);
    for (int k = 1; k < n; k++) {
        double step = t[(long)k * stride] - t[(long)(k - 1) * stride];
        if (fabs(step - *dt) > 1e-6 * *dt + 2e-6)
            return hd_error_set(err, HD_EINPUT, "not uniformly sampled: step %g s at t = %g s, mean step %g s", step,
                                t[(long)k * stride], *dt);
    }
    return HD_OK;
}

static double json_number(const cJSON *o, const char *group, const char *key, double fallback)
{
    const cJSON *g = cJSON_GetObjectItemCaseSensitive(o, group);
    const cJSON *v = g ? cJSON_GetObjectItemCaseSensitive(g, key) : NULL;
    return cJSON_IsNumber(v) ? v->valuedouble : fallback;
}

static hd_status read_record(const char *path, hd_rundir *r, hd_error *err)
{
    FILE *f = fopen(path, "r");
    if (!f) return errno == ENOENT ? HD_OK : hd_error_set(err, HD_EINPUT, "cannot read %s: %s", path, strerror(errno));
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    rewind(f);
    char *text = len >= 0 ? malloc((size_t)len + 1) : NULL;
    size_t got = text ? fread(text, 1, (size_t)len, f) : 0;
    fclose(f);
    if (!text) return hd_error_set(err, HD_ESYSTEM, "%s: out of memory", path);
    text[got] = 0;
    cJSON *o = cJSON_Parse(text);
    free(text);
    const cJSON *sc = o ? cJSON_GetObjectItemCaseSensitive(o, "scenario") : NULL;
    if (!cJSON_IsObject(sc)) {
        cJSON_Delete(o);
        return hd_error_set(err, HD_EINPUT, "%s: not a run record (no \"scenario\" object)", path);
    }
    r->v_max = json_number(sc, "motion", "v_max", r->v_max);
    r->R_d = json_number(sc, "drum", "R_d", r->R_d);
    const cJSON *sys = cJSON_GetObjectItemCaseSensitive(sc, "system");
    const cJSON *var = sys ? cJSON_GetObjectItemCaseSensitive(sys, "variant") : NULL;
    if (cJSON_IsString(var)) r->tensioned = strcmp(var->valuestring, "traditional") != 0;
    r->has_record = 1;
    cJSON_Delete(o);
    return HD_OK;
}

hd_status hd_rundir_load(const char *dir, hd_rundir *r, hd_error *err)
{
    memset(r, 0, sizeof *r);
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return hd_error_set(err, HD_EINPUT, "%s: not a run folder (no such directory)", dir);
    char path[4200];
    snprintf(path, sizeof path, "%s/timeseries.csv", dir);
    if (stat(path, &st) != 0)
        return hd_error_set(err, HD_EINPUT, "%s: not a run folder (no timeseries.csv; make one with hoistdyn run --out %s)",
                            dir, dir);
    hd_status s = hd_csv_read(path, &r->series, err);
    if (s != HD_OK) return s;
    int tc = hd_csv_find(&r->series, "t");
    if (tc < 0) {
        hd_rundir_free(r);
        return hd_error_set(err, HD_EINPUT, "%s: no \"t\" column", path);
    }
    if ((s = hd_uniform_sampling(r->series.data + tc, r->series.nrow, r->series.ncol, &r->t0, &r->dt, err)) != HD_OK) {
        char m[sizeof err->msg];
        snprintf(m, sizeof m, "%s", err ? err->msg : "");
        hd_rundir_free(r);
        return hd_error_set(err, s, "%s: %s", path, m);
    }
    hd_scenario def;
    hd_scenario_default(&def);
    r->v_max = def.v_max, r->R_d = def.R_d;
    r->tensioned = hd_csv_find(&r->series, "P_U_dyn") >= 0;
    snprintf(path, sizeof path, "%s/run.json", dir);
    if ((s = read_record(path, r, err)) != HD_OK) {
        hd_rundir_free(r);
        return s;
    }
    snprintf(path, sizeof path, "%s/fields.csv", dir);
    if (stat(path, &st) == 0) {
        if ((s = hd_csv_read(path, &r->fields, err)) != HD_OK) {
            hd_rundir_free(r);
            return s;
        }
        r->has_fields = r->fields.nrow > 0;
    }
    return HD_OK;
}

void hd_rundir_free(hd_rundir *r)
{
    hd_csv_free(&r->series);
    hd_csv_free(&r->fields);
    memset(r, 0, sizeof *r);
}

double hd_rundir_excitation_freq(const hd_rundir *r)
{
    int c = hd_csv_find(&r->series, "v");
    double v = 0;
    for (int k = 0; c >= 0 && k < r->series.nrow; k++)
        if (fabs(hd_csv_at(&r->series, k, c)) > v) v = fabs(hd_csv_at(&r->series, k, c));
    if (c < 0) v = r->v_max;
    return v / (2 * M_PI * r->R_d);
}

hd_status hd_field_view_from_csv(const hd_csv *t, hd_field_view *v, hd_error *err)
{
    memset(v, 0, sizeof *v);
    int tc = hd_csv_find(t, "t");
    if (tc < 0) return hd_error_set(err, HD_EINPUT, "fields: no \"t\" column");
    /* points per section: the run of S1_u_ columns (section 1 exists in both variants) */
    int c0 = hd_csv_find(t, "S1_u_0.000"), points = 0;
    if (c0 < 0) return hd_error_set(err, HD_EINPUT, "fields: no column S1_u_0.000");
    while (c0 + points < t->ncol && strncmp(t->name[c0 + points], "S1_u_", 5) == 0) points++;
    if (points < 2) return hd_error_set(err, HD_EINPUT, "fields: need at least 2 grid points per section, found %d", points);
    for (int s = 0; s < 4; s++) {
        char name[32], prefix[16];
        snprintf(name, sizeof name, "S%d_u_0.000", s + 1);
        snprintf(prefix, sizeof prefix, "S%d_u_", s + 1);
        int c = hd_csv_find(t, name);
        if (c < 0) continue;
        /* hd_observe writes each section's grid points next to each other, in order of xi */
        for (int j = 0; j < points; j++) {
            double xi = c + j < t->ncol && strncmp(t->name[c + j], prefix, strlen(prefix)) == 0
                            ? atof(t->name[c + j] + strlen(prefix)) : -1;
            if (fabs(xi - (double)j / (points - 1)) > 1e-3)
                return hd_error_set(err, HD_EINPUT, "fields: expected %s%.3f in column %d, found %s", prefix,
                                    (double)j / (points - 1), c + j + 1, c + j < t->ncol ? t->name[c + j] : "end of row");
        }
        v->u[s] = t->data + c;
    }
    v->n_t = t->nrow, v->points = points, v->stride = t->ncol;
    v->t = t->data + tc, v->t_stride = t->ncol;
    return HD_OK;
}
