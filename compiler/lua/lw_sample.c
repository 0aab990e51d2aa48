/*
 * lw_sample.c — whirl.sample{...}: Monte Carlo over distributions of named
 * fields (docs/lua.md, "Many runs at once").  The fields of every sample
 * are drawn here, in the script's thread, from the sample's own stream
 * (runtime/base/rng.h); the workers (lw_pool.c) run the script's function
 * on each; the measures it returns are gathered into a table of samples
 * and their statistics (mean, standard deviation, its standard error,
 * extremes, percentiles), and written, all or nothing, to one results
 * folder (samples.csv, sample.json; docs/results.md).
 */
#include "compiler/lua/lw.h"
#include "compiler/lua/lw_map.h"

#include "runtime/base/hash.h"
#include "runtime/base/json.h"
#include "runtime/base/rng.h"
#include "runtime/drive/layout.h"
#include "runtime/io/outfile.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FN "whirl.sample"
enum { SM_MAX_FIELDS = 64, SM_MAX_MEASURES = 64, SM_MAX_PCT = 32 };

typedef enum { SM_NORMAL, SM_UNIFORM, SM_LOGNORMAL } sm_law;
static const char *const sm_law_name[] = {"normal", "uniform", "lognormal"};

typedef struct sm_field {
    const char *path; /* in the options table, which stays on the stack */
    char unit[48];
    sm_law law;
    double a, b; /* normal: mean, sd; uniform: low, high; lognormal: median, sigma of ln */
} sm_field;

typedef struct sm_measure {
    char name[64], unit[48];
    double mean, sd, se, min, max;
    double pct[SM_MAX_PCT];
} sm_measure;

typedef struct sm_run {
    int n, nf, nm, npct;
    unsigned long long seed;
    sm_field f[SM_MAX_FIELDS];
    sm_measure m[SM_MAX_MEASURES];
    double p[SM_MAX_PCT];
    double *x; /* n × nf drawn values */
    double *y; /* n × nm measures */
} sm_run;

/* A unit as lw_path_unit writes it. */
static void unit_text(unit_dim d, char *unit, size_t n)
{
    if (dim_same(d, dim_of("rad/s")))
        snprintf(unit, n, "rad/s");
    else if (dim_is_none(d) && d.rad == 0)
        unit[0] = '\0';
    else
        dim_format(d, unit, n);
}

/* The quantity at idx in f's unit (a number: SI; a string: with its unit). */
static double quantity(lua_State *L, int idx, sm_field *f, int plain)
{
    if (lua_type(L, idx) == LUA_TNUMBER) return lua_tonumber(L, idx);
    if (lua_type(L, idx) != LUA_TSTRING)
        luaL_error(L, FN ": field %s: a parameter must be a number or a string, not %s", f->path,
                   luaL_typename(L, idx));
    const char *q = lua_tostring(L, idx);
    double v;
    unit_dim d;
    if (!units_quantity(q, &v, &d))
        luaL_error(L, FN ": field %s: cannot read '%s' as a number and a unit", f->path, q);
    char u[48];
    unit_text(d, u, sizeof u);
    if (plain && u[0]) luaL_error(L, FN ": field %s: sigma is of ln x, a plain number", f->path);
    if (!plain && strcmp(u, f->unit))
        luaL_error(L, FN ": field %s is in %s, not in %s ('%s')", f->path,
                   f->unit[0] ? f->unit : "no unit", u[0] ? u : "no unit", q);
    return v;
}

/* The distribution of field f from the table on top. */
static void read_law(lua_State *L, sm_field *f)
{
    int t = lua_gettop(L), found = 0;
    if (!lua_istable(L, t))
        luaL_error(L,
                   FN ": field %s: give {normal = {mean, sd}}, {uniform = {low, high}} or "
                      "{lognormal = {median, sigma}}",
                   f->path);
    for (int k = 0; k < 3; k++) {
        lua_getfield(L, t, sm_law_name[k]);
        if (lua_isnil(L, -1)) {
            lua_pop(L, 1);
            continue;
        }
        if (found++) luaL_error(L, FN ": field %s: one distribution only", f->path);
        if (!lua_istable(L, -1) || lua_rawlen(L, -1) != 2)
            luaL_error(L, FN ": field %s: %s takes a list of two parameters", f->path,
                       sm_law_name[k]);
        f->law = (sm_law)k;
        lua_rawgeti(L, -1, 1);
        f->a = quantity(L, -1, f, 0);
        lua_rawgeti(L, -2, 2);
        f->b = quantity(L, -1, f, k == SM_LOGNORMAL);
        lua_pop(L, 3);
    }
    if (!found)
        luaL_error(L, FN ": field %s: no distribution (normal, uniform, lognormal)", f->path);
    if (!isfinite(f->a) || !isfinite(f->b) || (f->law != SM_UNIFORM && f->b < 0) ||
        (f->law == SM_UNIFORM && f->b < f->a) || (f->law == SM_LOGNORMAL && !(f->a > 0)))
        luaL_error(L,
                   FN ": field %s: %s parameters out of range (sd, sigma >= 0, low <= high, "
                      "median > 0)",
                   f->path, sm_law_name[f->law]);
}

static int by_path(const void *a, const void *b)
{
    return strcmp(((const sm_field *)a)->path, ((const sm_field *)b)->path);
}

/* The fields of option `fields` (at t), in the byte order of their paths,
   with units from the model at mi (0: none). */
static void read_fields(lua_State *L, int t, int mi, sm_run *r)
{
    lua_getfield(L, t, "fields");
    int ft = lua_gettop(L);
    if (!lua_istable(L, ft)) luaL_error(L, FN ": option fields must be a table of field = law");
    lua_pushnil(L);
    while (lua_next(L, ft)) {
        if (lua_type(L, -2) != LUA_TSTRING)
            luaL_error(L, FN ": option fields: keys are field paths (strings)");
        if (r->nf == SM_MAX_FIELDS) luaL_error(L, FN ": more than %d fields", SM_MAX_FIELDS);
        lua_pop(L, 1);
        r->f[r->nf++].path = lua_tostring(L, -1);
    }
    if (r->nf == 0) luaL_error(L, FN ": option fields names no field");
    qsort(r->f, (size_t)r->nf, sizeof *r->f, by_path);
    for (int k = 0; k < r->nf; k++) {
        sm_field *f = &r->f[k];
        if (mi) {
            lw_path_unit(L, lua_touserdata(L, mi), f->path, f->unit, sizeof f->unit);
        } else { /* no model: the unit of the first parameter written with one */
            lua_getfield(L, ft, f->path);
            for (int j = 0; j < 3; j++) {
                lua_getfield(L, -1, sm_law_name[j]);
                if (lua_istable(L, -1)) {
                    lua_rawgeti(L, -1, 1);
                    double v;
                    unit_dim d;
                    if (lua_type(L, -1) == LUA_TSTRING &&
                        units_quantity(lua_tostring(L, -1), &v, &d))
                        unit_text(d, f->unit, sizeof f->unit);
                    lua_pop(L, 1);
                }
                lua_pop(L, 1);
            }
            lua_pop(L, 1);
        }
        lua_getfield(L, ft, f->path);
        read_law(L, f);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
}

static double draw(const sm_field *f, rng *g)
{
    switch (f->law) {
    case SM_NORMAL: return f->a + f->b * rng_normal(g);
    case SM_UNIFORM: return f->a + (f->b - f->a) * rng_uniform(g);
    default: return f->a * exp(f->b * rng_normal(g));
    }
}

/* Every sample's fields, and the items the workers take: {path = value}. */
static void draw_all(lua_State *L, sm_run *r, lw_pool *p)
{
    r->x = lua_newuserdatauv(L, (size_t)r->n * r->nf * sizeof *r->x + 1, 0);
    for (int i = 0; i < r->n; i++) {
        rng g = rng_stream(r->seed, (unsigned long long)i);
        lua_createtable(L, 0, r->nf);
        for (int k = 0; k < r->nf; k++) {
            double v = draw(&r->f[k], &g);
            r->x[(size_t)i * r->nf + k] = v;
            lua_pushnumber(L, v);
            lua_setfield(L, -2, r->f[k].path);
        }
        char why[200];
        p->items[i] = lw_val_get(L, -1, why, sizeof why);
        if (!p->items[i]) luaL_error(L, FN ": %s", why);
        lua_pop(L, 1);
    }
}

static int by_name(const void *a, const void *b)
{
    return strcmp(((const sm_measure *)a)->name, ((const sm_measure *)b)->name);
}

/* The measures' names from sample 1's result, on top: a number (one
   measure, named `single`) or a table of named numbers. */
static void measure_names(lua_State *L, sm_run *r, const char *single)
{
    if (lua_type(L, -1) == LUA_TNUMBER) {
        snprintf(r->m[0].name, sizeof r->m[0].name, "%s", single);
        r->nm = 1;
        return;
    }
    if (!lua_istable(L, -1))
        luaL_error(L,
                   FN ": sample 1: run must return a number or a table of named numbers, "
                      "not %s",
                   luaL_typename(L, -1));
    lua_pushnil(L);
    while (lua_next(L, -2)) {
        if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TNUMBER)
            luaL_error(L, FN ": sample 1: the measures must be named numbers");
        if (r->nm == SM_MAX_MEASURES) luaL_error(L, FN ": more than %d measures", SM_MAX_MEASURES);
        snprintf(r->m[r->nm++].name, sizeof r->m[0].name, "%s", lua_tostring(L, -2));
        lua_pop(L, 1);
    }
    if (r->nm == 0) luaL_error(L, FN ": sample 1: run returned no measure");
    qsort(r->m, (size_t)r->nm, sizeof *r->m, by_name);
}

/* Sample i's measures from its result, on top. */
static void measures_of(lua_State *L, sm_run *r, int i)
{
    double *y = r->y + (size_t)i * r->nm;
    if (lua_type(L, -1) == LUA_TNUMBER && r->nm == 1 && !lua_istable(L, -1)) {
        y[0] = lua_tonumber(L, -1);
    } else {
        if (!lua_istable(L, -1))
            luaL_error(L, FN ": sample %d: run returned %s, sample 1 a table", i + 1,
                       luaL_typename(L, -1));
        int count = 0;
        lua_pushnil(L);
        while (lua_next(L, -2)) count++, lua_pop(L, 1);
        if (count != r->nm)
            luaL_error(L, FN ": sample %d: %d measures, sample 1 %d", i + 1, count, r->nm);
        for (int k = 0; k < r->nm; k++) {
            lua_getfield(L, -1, r->m[k].name);
            if (lua_type(L, -1) != LUA_TNUMBER)
                luaL_error(L, FN ": sample %d: measure %s missing or not a number", i + 1,
                           r->m[k].name);
            y[k] = lua_tonumber(L, -1);
            lua_pop(L, 1);
        }
    }
    for (int k = 0; k < r->nm; k++)
        if (!isfinite(y[k]))
            luaL_error(L, FN ": sample %d: measure %s is %f: no statistics of it", i + 1,
                       r->m[k].name, y[k]);
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Mean, standard deviation (n − 1), its standard error σ/√n, extremes,
   and percentiles between order statistics (Hyndman & Fan's type 7, as
   numpy's default: h = (n − 1) p/100, x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋)). */
static void statistics(sm_run *r, int k, double *sorted)
{
    sm_measure *m = &r->m[k];
    double sum = 0, ss = 0;
    for (int i = 0; i < r->n; i++) sorted[i] = r->y[(size_t)i * r->nm + k], sum += sorted[i];
    m->mean = sum / r->n;
    for (int i = 0; i < r->n; i++) ss += (sorted[i] - m->mean) * (sorted[i] - m->mean);
    m->sd = r->n > 1 ? sqrt(ss / (r->n - 1)) : 0;
    m->se = m->sd / sqrt(r->n);
    qsort(sorted, (size_t)r->n, sizeof *sorted, by_value);
    m->min = sorted[0], m->max = sorted[r->n - 1];
    for (int j = 0; j < r->npct; j++) {
        double h = (r->n - 1) * r->p[j] / 100;
        int lo = (int)floor(h);
        m->pct[j] = lo + 1 < r->n ? sorted[lo] + (h - lo) * (sorted[lo + 1] - sorted[lo])
                                  : sorted[r->n - 1];
    }
}

static void pct_key(double p, char *buf, size_t n)
{
    snprintf(buf, n, "p%g", p);
}

static void write_csv(FILE *f, const void *ctx)
{
    const sm_run *r = ctx;
    fprintf(f, "sample [-]");
    for (int k = 0; k < r->nf; k++)
        fprintf(f, ",%s [%s]", r->f[k].path, r->f[k].unit[0] ? r->f[k].unit : "-");
    for (int k = 0; k < r->nm; k++)
        fprintf(f, ",%s [%s]", r->m[k].name, r->m[k].unit[0] ? r->m[k].unit : "-");
    fputc('\n', f);
    for (int i = 0; i < r->n; i++) {
        fprintf(f, "%d", i + 1);
        for (int k = 0; k < r->nf; k++) fprintf(f, ",%.17g", r->x[(size_t)i * r->nf + k]);
        for (int k = 0; k < r->nm; k++) fprintf(f, ",%.17g", r->y[(size_t)i * r->nm + k]);
        fputc('\n', f);
    }
}

static void write_json(FILE *f, const void *ctx)
{
    const sm_run *r = ctx;
    jw w;
    jw_init(&w, f);
    jw_object(&w, NULL);
    jw_int(&w, "samples", r->n);
    jw_number(&w, "seed", (double)r->seed);
    jw_string(&w, "generator", "splitmix64, one stream per sample (docs/lua.md)");
    jw_array(&w, "fields");
    for (int k = 0; k < r->nf; k++) {
        jw_object(&w, NULL);
        jw_string(&w, "path", r->f[k].path);
        jw_string(&w, "unit", r->f[k].unit);
        jw_string(&w, "distribution", sm_law_name[r->f[k].law]);
        jw_array_inline(&w, "parameters");
        jw_number(&w, NULL, r->f[k].a), jw_number(&w, NULL, r->f[k].b);
        jw_end(&w);
        jw_end(&w);
    }
    jw_end(&w);
    jw_array(&w, "measures");
    for (int k = 0; k < r->nm; k++) {
        const sm_measure *m = &r->m[k];
        jw_object(&w, NULL);
        jw_string(&w, "name", m->name);
        jw_string(&w, "unit", m->unit);
        jw_number(&w, "mean", m->mean), jw_number(&w, "sd", m->sd);
        jw_number(&w, "se_mean", m->se);
        jw_number(&w, "min", m->min), jw_number(&w, "max", m->max);
        jw_object(&w, "percentiles");
        for (int j = 0; j < r->npct; j++) {
            char key[40];
            pct_key(r->p[j], key, sizeof key);
            jw_number(&w, key, m->pct[j]);
        }
        jw_end(&w);
        jw_end(&w);
    }
    jw_end(&w);
    jw_end(&w);
    jw_finish(&w);
}

/* The fingerprint of a run: model, seed, samples, fields and their laws. */
static void run_key(const sm_run *r, const char *model, char *key, size_t n)
{
    uint64_t h = hash_fnv1a(HASH_FNV_OFFSET, model ? model : "", model ? strlen(model) : 0);
    h = hash_fnv1a(h, &r->seed, sizeof r->seed);
    h = hash_fnv1a(h, &r->n, sizeof r->n);
    for (int k = 0; k < r->nf; k++) {
        h = hash_fnv1a(h, r->f[k].path, strlen(r->f[k].path));
        h = hash_fnv1a(h, &r->f[k].law, sizeof r->f[k].law);
        h = hash_fnv1a(h, &r->f[k].a, sizeof r->f[k].a);
        h = hash_fnv1a(h, &r->f[k].b, sizeof r->f[k].b);
    }
    snprintf(key, n, "sample %016llx", (unsigned long long)h);
}

/* samples.csv and sample.json into dir, all or nothing (layout.h). */
static void write_folder(lua_State *L, const sm_run *r, const char *model, const char *dir)
{
    char key[64], err[600];
    run_key(r, model, key, sizeof key);
    dv_run run;
    if (dv_run_begin(&run, dir, "sample", key, 0, err, sizeof err)) luaL_error(L, FN ": %s", err);
    const outfile_part parts[] = {{"samples.csv", write_csv}, {"sample.json", write_json}};
    int rc = outfile_write_parts(run.stage, parts, 2, r, err, sizeof err);
    if (rc == 0) rc = dv_run_commit(&run, err, sizeof err);
    dv_run_release(&run);
    if (rc) luaL_error(L, FN ": %s", err);
}

/* The result: {n, seed, samples = whirl.table, stats = {M = {...}}, dir}. */
static void push_result(lua_State *L, const sm_run *r, const char *dir)
{
    lua_createtable(L, 0, 5);
    lua_pushinteger(L, r->n), lua_setfield(L, -2, "n");
    lua_pushinteger(L, (lua_Integer)r->seed), lua_setfield(L, -2, "seed");
    lw_table *t = lw_table_push(L, 1 + r->nf + r->nm, r->n);
    lw_table_name(t, 0, "sample");
    for (int k = 0; k < r->nf; k++) {
        lw_table_name(t, 1 + k, r->f[k].path);
        lw_table_unit(t, 1 + k, r->f[k].unit[0] ? r->f[k].unit : NULL);
    }
    for (int k = 0; k < r->nm; k++) {
        lw_table_name(t, 1 + r->nf + k, r->m[k].name);
        lw_table_unit(t, 1 + r->nf + k, r->m[k].unit[0] ? r->m[k].unit : NULL);
    }
    for (int i = 0; i < r->n; i++) {
        t->cols[0][i] = i + 1;
        for (int k = 0; k < r->nf; k++) t->cols[1 + k][i] = r->x[(size_t)i * r->nf + k];
        for (int k = 0; k < r->nm; k++) t->cols[1 + r->nf + k][i] = r->y[(size_t)i * r->nm + k];
    }
    lua_setfield(L, -2, "samples");
    lua_createtable(L, 0, r->nm);
    for (int k = 0; k < r->nm; k++) {
        const sm_measure *m = &r->m[k];
        lua_createtable(L, 0, 6 + r->npct);
        const char *keys[] = {"mean", "sd", "se", "min", "max"};
        double vals[] = {m->mean, m->sd, m->se, m->min, m->max};
        for (int j = 0; j < 5; j++) lua_pushnumber(L, vals[j]), lua_setfield(L, -2, keys[j]);
        for (int j = 0; j < r->npct; j++) {
            char key[40];
            pct_key(r->p[j], key, sizeof key);
            lua_pushnumber(L, m->pct[j]), lua_setfield(L, -2, key);
        }
        lua_setfield(L, -2, m->name);
    }
    lua_setfield(L, -2, "stats");
    if (dir) lua_pushstring(L, dir), lua_setfield(L, -2, "dir");
}

static void read_percentiles(lua_State *L, int t, sm_run *r)
{
    lua_getfield(L, t, "percentiles");
    if (lua_isnil(L, -1)) {
        r->p[0] = 5, r->p[1] = 50, r->p[2] = 95, r->npct = 3;
    } else {
        if (!lua_istable(L, -1) || lua_rawlen(L, -1) > SM_MAX_PCT)
            luaL_error(L, FN ": option percentiles must be a list of at most %d numbers",
                       SM_MAX_PCT);
        r->npct = (int)lua_rawlen(L, -1);
        for (int j = 0; j < r->npct; j++) {
            lua_rawgeti(L, -1, j + 1);
            r->p[j] = lua_tonumber(L, -1);
            if (lua_type(L, -1) != LUA_TNUMBER || !(r->p[j] >= 0 && r->p[j] <= 100))
                luaL_error(L, FN ": option percentiles: %d is not a number in 0 .. 100", j + 1);
            lua_pop(L, 1);
        }
    }
    lua_pop(L, 1);
}

static lua_Integer opt_integer(lua_State *L, int t, const char *key, lua_Integer dflt,
                               lua_Integer lo, lua_Integer hi)
{
    lua_getfield(L, t, key);
    lua_Integer v = lua_isnil(L, -1) ? dflt : lw_integer_arg(L, -1, FN, key);
    lua_pop(L, 1);
    if (v < lo || v > hi)
        luaL_error(L, FN ": option %s must be between %I and %I, not %I", key, lo, hi, v);
    return v;
}

static const char *opt_str(lua_State *L, int t, const char *key)
{
    lua_getfield(L, t, key);
    const char *s = lua_isnil(L, -1) ? NULL : lw_string_arg(L, -1, FN, key);
    lua_pop(L, 1); /* the options table holds it */
    return s;
}

/* The measures' units (option units = {name = "m"}): each as written. */
static void read_units(lua_State *L, int t, sm_run *r)
{
    lua_getfield(L, t, "units");
    for (int k = 0; lua_istable(L, -1) && k < r->nm; k++) {
        lua_getfield(L, -1, r->m[k].name);
        if (lua_type(L, -1) == LUA_TSTRING)
            snprintf(r->m[k].unit, sizeof r->m[k].unit, "%s", lua_tostring(L, -1));
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
}

int lw_sample(lua_State *L)
{
    lw_enter(L, 1);
    if (!lua_istable(L, 1))
        return luaL_error(L, FN ": argument 1 (the options) must be a table, not %s",
                          luaL_typename(L, 1));
    lua_getfield(L, 1, "fields"); /* tables by name: kept whole, not as lists */
    lua_getfield(L, 1, "run");
    lua_getfield(L, 1, "units");
    lw_plain_options(L, 1, FN);
    lua_setfield(L, 1, "units");
    sm_run *r = lua_newuserdatauv(L, sizeof *r, 0);
    memset(r, 0, sizeof *r);
    r->n = (int)opt_integer(L, 1, "n", 0, 1, 1000000);
    r->seed = (unsigned long long)opt_integer(L, 1, "seed", 1, 0, LUA_MAXINTEGER);
    const char *model = opt_str(L, 1, "model"), *dir = opt_str(L, 1, "out");
    const char *single = opt_str(L, 1, "measure");
    int mi = 0;
    if (model) {
        lua_pushcfunction(L, lw_model_load);
        lua_pushstring(L, model);
        lua_call(L, 1, 1);
        mi = lua_gettop(L);
    }
    lua_pushvalue(L, 2), lua_setfield(L, 1, "fields");
    read_fields(L, 1, mi, r);
    read_percentiles(L, 1, r);
    lw_pool *p = lw_pool_push(L, r->n, FN);
    p->mode = LW_POOL_SAMPLE;
    p->model = model;
    p->nfields = r->nf;
    const char **paths = lua_newuserdatauv(L, (size_t)r->nf * sizeof *paths, 0);
    for (int k = 0; k < r->nf; k++) paths[k] = r->f[k].path;
    p->fields = paths;
    draw_all(L, r, p);
    if (lua_type(L, 3) != LUA_TFUNCTION) return luaL_error(L, FN ": option run must be a function");
    lw_pool_function(L, 3, p, FN);
    p->threads = lw_pool_threads(L, 1, r->n, FN);
    lw_pool_go(L, p, FN);
    for (int i = 0; i < r->n; i++) {
        lw_val_push(L, p->results[i]);
        if (i == 0) {
            measure_names(L, r, single ? single : "value");
            r->y = lua_newuserdatauv(L, (size_t)r->n * r->nm * sizeof *r->y + 1, 0);
            lua_insert(L, -2);
        }
        measures_of(L, r, i);
        lua_pop(L, 1);
    }
    read_units(L, 1, r);
    double *sorted = lua_newuserdatauv(L, (size_t)r->n * sizeof *sorted, 0);
    for (int k = 0; k < r->nm; k++) statistics(r, k, sorted);
    if (dir) write_folder(L, r, model, dir);
    push_result(L, r, dir);
    return 1;
}
