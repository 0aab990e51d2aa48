/*
 * lw_analysis.c — analyses run from a script, with results as Lua values:
 *
 *   m:modes{speed=, modes=, reference=}               a list of modes (and
 *                      rk4_step_s, the largest stable RK4 step; unstable)
 *   m:campbell{from=, to=, step=, modes=, reference=}  a table; info.critical
 *   m:transient{...}   the probes' time histories, in memory (with out = DIR:
 *                      transient.csv read back from the folder written)
 *   m:spectrum{...}    spectrum.csv as a table; info.orbit, info.lines
 *   m:waterfall{...}   tracks.csv as a table; info.spectra (waterfall.csv)
 *   m:sweep{...}, m:bifurcation{...}
 *                      sweep.csv as a table; info.poincare, info.summary
 *   m:unbalance{...}   unbalance.csv as a table
 *   m:static{...}      deflection.csv as a table; info.shaft (shaft_loads.csv),
 *                      info.reactions (by bearing: fx, fy, fz, in N)
 *   m:frf{...}         frf.csv as a table; info.peaks (the refined peaks of |H|)
 *   m:hbm{...}         branch.csv as a table; info.events (folds, bifurcations), counts
 *   m:critical_map{...} critical_map.csv as a table; info.actual (rad/s)
 *   m:stability{...}   stability.csv as a table; info.q0, info.qa, info.logdec_at_qa, ...
 *
 * Without options, the model's own first analysis of that kind runs.  With
 * options, an analysis block is written from them and compiled with the
 * model, so it is checked exactly as a file is: keys are the block's fields
 * (docs/language.md), numbers are SI (the field's unit is added: duration,
 * step, sample, segment, hop in s, fmax in Hz, atol in m, settle and keep in
 * revolutions), strings are written as in a .rotor file ("0.5 s"), lists
 * give record and measure.  Sweeps take vary = PATH, from, to, by (numbers
 * in the SI unit of what PATH names); unbalance takes from, to, by (rad/s).
 * Analyses that write files (all but modes, campbell, transient) write the
 * results folder `whirl run` would (results/<model>/<kind>), or out = DIR;
 * a transient writes one only when given out = DIR.
 * Run options: out, threads, resume, quiet.
 */
#include "compiler/lua/lw.h"

#include "compiler/session/session.h"
#include "runtime/drive/layout.h"

#include "runtime/assemble.h"
#include "runtime/campbell.h"
#include "runtime/frf.h"
#include "runtime/hbm_run.h"
#include "runtime/level1.h"
#include "runtime/linearise.h"
#include "runtime/memory.h"
#include "runtime/ucs.h"
#include "runtime/io/outfile.h"
#include "runtime/modal.h"
#include "runtime/statics_io.h"
#include "runtime/steady_spectrum.h"
#include "runtime/transient.h"
#include "runtime/unbalance.h"
#include "runtime/waterfall.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* --- C data freed by Lua's collector, so that errors cannot leak it --------- */

typedef struct box {
    unsigned tag;
    int live;
    void (*fin)(void *);
    double payload[]; /* aligned storage */
} box;

static int box_gc(lua_State *L)
{
    box *b = lw_check_object(L, 1, "whirl.box", LW_TAG_BOX, sizeof *b, "box __gc");
    if (b->live && b->fin) b->fin(b->payload);
    b->live = 0;
    return 0;
}

/* Zeroed storage of `size` bytes; fin(payload) runs when it is collected
   (once set live).  The box stays on the stack. */
static void *box_new(lua_State *L, size_t size, void (*fin)(void *))
{
    box *b = lua_newuserdatauv(L, sizeof *b + size, 0);
    memset(b, 0, sizeof *b + size);
    b->tag = LW_TAG_BOX;
    b->fin = fin;
    if (luaL_newmetatable(L, "whirl.box")) {
        lua_pushcfunction(L, box_gc);
        lua_setfield(L, -2, "__gc");
    }
    lua_setmetatable(L, -2);
    return b->payload;
}

static void box_live(void *payload)
{
    box *b = (box *)((char *)payload - offsetof(box, payload));
    b->live = 1;
}

static void fin_asm(void *p)
{
    asm_free(p);
}
static void fin_modal(void *p)
{
    modal_free(p);
}
static void fin_cb(void *p)
{
    cb_free(p);
}
static void fin_ssp(void *p)
{
    ssp_result_free(p);
}
static void fin_frf(void *p)
{
    frf_report_free(p);
}

static void fin_ucs(void *p)
{
    ucs_report_free(p);
}

static void fin_wf(void *p)
{
    wf_result_free(p);
}
static void fin_sta(void *p)
{
    sta_result_free(p);
}
static void fin_run(void *p)
{
    dv_run_release(p);
}
static void fin_mem(void *p)
{
    free(*(void **)p);
}

static void fin_use(void *p)
{
    lw_inplace_release(p);
}

/* The model compiled with extra analysis text: the model's kept
   compilation (lw_inplace.c), held by a box on the stack until it is
   collected, unchanged until the method returns (held_call). */
static ir_model *compile_boxed(lua_State *L, const lw_model *m, const char *extra)
{
    lw_use *u = box_new(L, sizeof *u, fin_use);
    lw_inplace_acquire(L, (lw_model *)m, extra, u);
    box_live(u);
    return u->ir;
}

/* --- options ------------------------------------------------------------------ */

/* The model an analysis method was called on, its options (argument 2)
   replaced by a plain copy. */
static lw_model *analysis_self(lua_State *L, const char *fn)
{
    lw_model *m = lw_model_self(L, fn, 2);
    /* m:modes(3000) or m:transient("abc") would run with the declared
       settings and look like an answer: only a table (or nothing) is one */
    if (!lua_isnoneornil(L, 2) && !lua_istable(L, 2)) {
        static const struct {
            const char *fn, *example;
        } examples[] = {
            {"m:modes", "{speed = \"3000 rpm\"}"},
            {"m:campbell", "{from = \"0 rpm\", to = \"6000 rpm\", step = \"100 rpm\"}"},
            {"m:transient", "{duration = \"0.5 s\", step = \"20 us\"}"},
            {"m:unbalance", "{from = \"500 rpm\", to = \"6000 rpm\", by = \"50 rpm\"}"}};
        const char *ex = "{out = \"results/run\"}";
        for (size_t i = 0; i < sizeof examples / sizeof examples[0]; i++)
            if (!strcmp(fn, examples[i].fn)) ex = examples[i].example;
        const char *v = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : NULL;
        luaL_error(L, "%s: argument 2 (the options) must be a table, e.g. %s%s, not %s%s%s%s", fn,
                   fn, ex, luaL_typename(L, 2), v ? " \"" : "", v ? v : "", v ? "\"" : "");
    }
    lw_plain_options(L, 2, fn);
    if (strcmp(fn, "m:transient") != 0) lw_force_refuse(L, 1, fn);
    return m;
}

static const struct {
    const char *key, *unit;
} si_units[] = {{"duration", "s"}, {"step", "s"},      {"sample", "s"},    {"segment", "s"},
                {"hop", "s"},      {"fmax", "Hz"},     {"atol", "m"},      {"settle", "rev"},
                {"keep", "rev"},   {"speed", "rad/s"}, {"qa", "N/m"},      {"power", "W"},
                {"diameter", "m"}, {"width", "m"},     {"speeds", "rad/s"}};

static const char *const run_options[] = {"out", "threads", "resume", "quiet", "max_memory"};

static const char *unit_of(const char *key)
{
    for (size_t i = 0; i < sizeof si_units / sizeof si_units[0]; i++)
        if (!strcmp(si_units[i].key, key)) return si_units[i].unit;
    return NULL;
}

static int is_run_option(const char *key)
{
    for (size_t i = 0; i < sizeof run_options / sizeof run_options[0]; i++)
        if (!strcmp(run_options[i], key)) return 1;
    return 0;
}

/* Push the text of the value at idx: a number (with unit), a string as
   written, or a list joined by commas. */
void lw_value_text(lua_State *L, int idx, const char *unit, const char *key)
{
    idx = lua_absindex(L, idx);
    switch (lua_type(L, idx)) {
    case LUA_TNUMBER: {
        /* the shortest of %.15g, %.17g that reads back exactly */
        char buf[96];
        double v = lua_tonumber(L, idx);
        if (!isfinite(v)) luaL_error(L, "option '%s': %f is not a finite number", key, v);
        snprintf(buf, sizeof buf, "%.15g", v);
        if (strtod(buf, NULL) != v) snprintf(buf, sizeof buf, "%.17g", v);
        lua_pushfstring(L, "%s%s%s", buf, unit ? " " : "", unit ? unit : "");
        break;
    }
    case LUA_TSTRING: lua_pushvalue(L, idx); break;
    case LUA_TBOOLEAN: lua_pushliteral(L, ""); break;
    case LUA_TTABLE: {
        int n = (int)luaL_len(L, idx), parts = 0;
        for (int i = 1; i <= n; i++) {
            luaL_checkstack(L, 4, "option list too long");
            if (i > 1) lua_pushliteral(L, ", "), parts++;
            lua_geti(L, idx, i);
            lw_value_text(L, -1, unit, key);
            lua_remove(L, -2);
            parts++;
            if (parts > 32) lua_concat(L, parts), parts = 1;
        }
        lua_concat(L, parts);
        break;
    }
    default: luaL_error(L, "option '%s': give a number, a string or a list", key);
    }
}

/* The unit of what a path names now, as text ("" for a plain number). */
void lw_path_unit(lua_State *L, const lw_model *m, const char *path, char *unit, size_t n)
{
    front_unit u;
    ir_model *ir = front_compile(&u, m->path, m->text, m->len, m->sets, m->nsets);
    ir_free(ir);
    diag_ctx d;
    diag_init(&d, m->path, m->text, m->len);
    double v;
    unit_dim dim = dim_none();
    int rc = u.ast ? check_eval_path(u.ast, &d, m->sets, m->nsets, path, &v, &dim) : 1;
    char msg[400];
    snprintf(msg, sizeof msg, "%s", d.n > 0 ? d.entries[0].msg : "the model has errors");
    diag_free(&d);
    front_unit_free(&u);
    if (rc) luaL_error(L, "%s: %s", path, msg);
    if (dim_same(dim, dim_of("rad/s")))
        snprintf(unit, n, "rad/s");
    else if (dim_is_none(dim) && dim.rad == 0)
        unit[0] = '\0';
    else
        dim_format(dim, unit, n);
}

static const char *opt_string(lua_State *L, int t, const char *key)
{
    lua_getfield(L, t, key);
    const char *s = NULL;
    if (!lua_isnil(L, -1)) {
        if (lua_type(L, -1) != LUA_TSTRING)
            luaL_error(L, "option '%s' must be a string, not %s", key, luaL_typename(L, -1));
        s = lua_tostring(L, -1);
    }
    lua_pop(L, 1); /* still referenced by the options table */
    return s;
}

/* `KEY FROM .. TO step BY;` from the options from, to, by. */
static int push_range(lua_State *L, int t, const char *key, const char *unit)
{
    const char *names[3] = {"from", "to", "by"};
    lua_pushfstring(L, " %s ", key);
    for (int i = 0; i < 3; i++) {
        lua_getfield(L, t, names[i]);
        if (lua_isnil(L, -1))
            return luaL_error(L, "%s needs from, to and by (the range's step)", key);
        lw_value_text(L, -1, *unit ? unit : NULL, names[i]);
        lua_remove(L, -2);
        lua_pushstring(L, i == 0 ? " .. " : i == 1 ? " step " : ";");
    }
    lua_concat(L, 7);
    return 1;
}

/* `over A, B, C;` from the option values, a list (sweeps). */
static int push_values(lua_State *L, int t, const char *unit)
{
    lua_getfield(L, t, "values");
    if (lua_type(L, -1) != LUA_TTABLE || luaL_len(L, -1) < 1)
        return luaL_error(L, "values: a list of at least one value (numbers in SI, or strings "
                             "with units)");
    int list = lua_gettop(L), n = (int)luaL_len(L, list);
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    luaL_addstring(&b, " over ");
    for (int i = 1; i <= n; i++) {
        lua_geti(L, list, i);
        lw_value_text(L, -1, *unit ? unit : NULL, "values");
        lua_remove(L, -2);
        if (i > 1) luaL_addstring(&b, ", ");
        luaL_addvalue(&b);
    }
    luaL_addstring(&b, ";");
    luaL_pushresult(&b);
    lua_remove(L, list);
    return 1;
}

/* Whether an options table holds analysis fields (not only run options). */
static int has_fields(lua_State *L, int t)
{
    int any = 0;
    lua_pushnil(L);
    while (lua_next(L, t)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING || !is_run_option(lua_tostring(L, -1))) any = 1;
    }
    return any;
}

static int compare_keys(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* Push `analysis KIND { ... }` written from the options table t. */
static void push_block(lua_State *L, const lw_model *m, const char *kind, int t)
{
    int sweep = !strcmp(kind, "sweep") || !strcmp(kind, "bifurcation") || !strcmp(kind, "hbm");
    int unbalance = !strcmp(kind, "unbalance");
    const char *keys[64];
    int nk = 0;
    lua_pushnil(L);
    while (lua_next(L, t)) {
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING) luaL_error(L, "%s: option names are strings", kind);
        const char *k = lua_tostring(L, -1);
        int range = !strcmp(k, "from") || !strcmp(k, "to") || !strcmp(k, "by");
        if (is_run_option(k) || ((sweep || unbalance) && range) ||
            (sweep && (!strcmp(k, "vary") || !strcmp(k, "values"))))
            continue;
        lua_pushvalue(L, -1);
        lua_gettable(L, t);
        int off = lua_type(L, -1) == LUA_TBOOLEAN && !lua_toboolean(L, -1); /* false: left out */
        lua_pop(L, 1);
        if (off) continue;
        if (nk == 64) luaL_error(L, "%s: too many options", kind);
        keys[nk++] = k; /* referenced by the table */
    }
    qsort(keys, (size_t)nk, sizeof *keys, compare_keys);
    luaL_checkstack(L, 3 * nk + 8, "too many options");
    int parts = 0;
    lua_pushfstring(L, "analysis %s {", kind), parts++;
    if (sweep) {
        const char *path = opt_string(L, t, "vary");
        if (!path) luaL_error(L, "%s needs vary = PATH (a param or field)", kind);
        char unit[64];
        lw_path_unit(L, m, path, unit, sizeof unit);
        lua_pushfstring(L, " vary %s", path), parts++;
        lua_getfield(L, t, "values");
        int listed = !lua_isnil(L, -1);
        lua_pop(L, 1);
        if (listed) {
            lua_getfield(L, t, "from");
            if (!lua_isnil(L, -1))
                luaL_error(L, "%s: give values or from, to and by, not both", kind);
            lua_pop(L, 1);
            push_values(L, t, unit), parts++;
        } else {
            push_range(L, t, "over", unit), parts++;
        }
        /* " over A .. B step C;" reads as the vary statement's pairs */
    } else if (unbalance) {
        lua_getfield(L, t, "speeds"); /* a list: written with the other options */
        int listed = !lua_isnil(L, -1);
        lua_pop(L, 1);
        lua_getfield(L, t, "from");
        int ranged = !lua_isnil(L, -1);
        lua_pop(L, 1);
        if (listed && ranged) luaL_error(L, "unbalance: give speeds or from, to and by, not both");
        if (listed) {
            lua_getfield(L, t, "speeds");
            if (lua_type(L, -1) != LUA_TTABLE || luaL_len(L, -1) < 1)
                luaL_error(L, "unbalance: speeds is a list of at least one speed (numbers in "
                              "rad/s, or strings with units: {1000, \"3000 rpm\"})");
            lua_pop(L, 1);
        } else {
            push_range(L, t, "speeds", "rad/s"), parts++;
        }
    }
    for (int i = 0; i < nk; i++) {
        lua_getfield(L, t, keys[i]);
        lua_pushfstring(L, " %s ", keys[i]);
        lw_value_text(L, -2, unit_of(keys[i]), keys[i]);
        lua_pushliteral(L, ";");
        lua_concat(L, 3);
        lua_remove(L, -2);
        parts++;
    }
    lua_pushliteral(L, " }\n"), parts++;
    lua_concat(L, parts);
}

/* Compile the model for an analysis of `kind`: with options (table at 2)
   a block written from them (the last analysis; its text in *extra), else
   (no options, or only run options) the model's first of that kind.  Leaves the text and the IR's
   box on the stack; *index is the analysis. */
static ir_model *compile_for(lua_State *L, const lw_model *m, const char *kind, ir_analysis_kind k,
                             int *index, const char **extra)
{
    ir_model *ir;
    if (extra) *extra = NULL;
    if (lua_type(L, 2) == LUA_TTABLE && has_fields(L, 2)) {
        push_block(L, m, kind, 2); /* stays on the stack below the box */
        const char *text = lua_tostring(L, -1);
        if (extra) *extra = text;
        ir = compile_boxed(L, m, text);
        *index = ir->nanalyses - 1;
        lw_memory_fits(L, ir, k, 2);
        return ir;
    }
    ir = compile_boxed(L, m, NULL);
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == k) {
            lw_memory_fits(L, ir, k, 2);
            return *index = i, ir;
        }
    luaL_error(L, "the model declares no %s analysis: give its settings, m:%s{ ... }", kind, kind);
    return NULL;
}

static an_context run_context(lua_State *L, const lw_model *m, const char *kind, char **dir)
{
    an_context cx;
    memset(&cx, 0, sizeof cx);
    const char *out = lua_type(L, 2) == LUA_TTABLE ? opt_string(L, 2, "out") : NULL;
    char **slot = box_new(L, sizeof *slot, fin_mem);
    if (out) { /* the analysis's folder itself */
        *slot = strdup(out);
    } else { /* as `whirl run` would write it (runtime/drive/layout.h) */
        char err[512];
        char *base = dv_layout_base(NULL, m->path, err, sizeof err);
        if (!base) luaL_error(L, "%s: %s", kind, err);
        *slot = path_join(base, kind);
        free(base);
    }
    if (!*slot) luaL_error(L, "out of memory");
    box_live(slot);
    *dir = *slot;
    cx.dir = *slot;
    cx.model_path = m->path;
    int t = lua_type(L, 2) == LUA_TTABLE;
    if (t) {
        lua_getfield(L, 2, "threads");
        lua_Integer n = lua_isnil(L, -1) ? 0 : lw_integer_arg(L, -1, kind, "option 'threads'");
        cx.threads = lw_int_in(L, n, 0, 1024, kind, "threads");
        lua_getfield(L, 2, "resume");
        cx.resume = lua_toboolean(L, -1);
        lua_getfield(L, 2, "quiet");
        cx.progress = !lua_toboolean(L, -1) && isatty(STDERR_FILENO);
        lua_pop(L, 3);
    } else {
        cx.progress = isatty(STDERR_FILENO);
    }
    return cx;
}

/* Read dir/file as a table (pushed). */
static void push_file_table(lua_State *L, const char *dir, const char *file)
{
    char *path = path_join(dir, file);
    if (!path) luaL_error(L, "out of memory");
    lua_pushstring(L, path);
    free(path);
    lw_table_read(L, lua_tostring(L, -1));
    lua_remove(L, -2);
}

static void set_info_number(lua_State *L, int idx, const char *key, double v)
{
    idx = lua_absindex(L, idx);
    lua_pushnumber(L, v);
    lw_table_set_info(L, idx, key);
}

static void set_info_int(lua_State *L, int idx, const char *key, long v)
{
    idx = lua_absindex(L, idx);
    lua_pushinteger(L, v);
    lw_table_set_info(L, idx, key);
}

static void set_info_string(lua_State *L, int idx, const char *key, const char *v)
{
    idx = lua_absindex(L, idx);
    lua_pushstring(L, v);
    lw_table_set_info(L, idx, key);
}

/* --- modes and campbell ------------------------------------------------------ */

/* A speed option: a number in rad/s or a string with a unit of speed. */
static double opt_speed(lua_State *L, int t, const char *key, double dflt, int *given)
{
    if (given) *given = 0;
    if (lua_type(L, t) != LUA_TTABLE) return dflt;
    lua_getfield(L, t, key);
    double v = dflt;
    if (lua_type(L, -1) == LUA_TNUMBER) {
        v = lua_tonumber(L, -1);
        if (!isfinite(v)) luaL_error(L, "%s: %f rad/s is not a finite speed", key, v);
        if (given) *given = 1;
    } else if (lua_type(L, -1) == LUA_TSTRING) {
        unit_dim d;
        const char *q = lua_tostring(L, -1);
        if (!units_quantity(q, &v, &d))
            luaL_error(L, "%s: cannot read '%s' as a number and a unit", key, q);
        if (!dim_same(d, dim_of("rad/s")) && !(dim_is_none(d) && d.rad == 0))
            luaL_error(L, "%s: '%s' is not a speed (rpm, rad/s, Hz)", key, q);
        if (!isfinite(v)) luaL_error(L, "%s: '%s' is not a finite speed", key, q);
        if (given) *given = 1;
    } else if (!lua_isnil(L, -1)) {
        luaL_error(L, "%s: give a number (rad/s) or a string with a unit", key);
    }
    lua_pop(L, 1);
    return v;
}

/* Refuse option names outside `known` (a NULL-terminated list). */
static void check_option_names(lua_State *L, int t, const char *what, const char *const *known)
{
    if (lua_type(L, t) != LUA_TTABLE) return;
    lua_pushnil(L);
    while (lua_next(L, t)) {
        lua_pop(L, 1);
        const char *k = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "?";
        int ok = 0;
        for (int i = 0; known[i] && !ok; i++) ok = !strcmp(known[i], k);
        if (!ok) {
            const char *near = NULL;
            int n = 0;
            while (known[n]) n++;
            near = suggest(k, known, n);
            luaL_error(L, "%s: unknown option '%s'%s%s%s", what, k, near ? "; did you mean '" : "",
                       near ? near : "", near ? "'?" : "");
        }
    }
}

static int opt_modes(lua_State *L, int t, int dflt)
{
    int n = dflt;
    if (lua_type(L, t) == LUA_TTABLE) {
        lua_getfield(L, t, "modes");
        lua_Integer v = lua_isnil(L, -1) ? dflt : lw_integer_arg(L, -1, "modes", "option 'modes'");
        n = v < 1 || v > 200 ? 0 : (int)v;
        lua_pop(L, 1);
        if (!n) luaL_error(L, "modes: between 1 and 200, not %I", v);
    }
    if (n < 1 || n > 200) luaL_error(L, "modes: between 1 and 200, not %d", n);
    return n;
}

static const ir_analysis *declared(const ir_model *ir, ir_analysis_kind k)
{
    for (int i = 0; i < ir->nanalyses; i++)
        if (ir->analyses[i].kind == k) return &ir->analyses[i];
    return NULL;
}

static int opt_reference(lua_State *L, const ir_model *ir, int t, int dflt)
{
    const char *name = lua_type(L, t) == LUA_TTABLE ? opt_string(L, t, "reference") : NULL;
    if (!name) return dflt;
    for (int r = 0; r < ir->nrotors; r++)
        if (!strcmp(ir->rotors[r].name, name)) {
            if (ir->rotors[r].speed_of >= 0)
                luaL_error(L, "reference: rotor '%s' follows '%s'; use that one", name,
                           ir->rotors[ir->rotors[r].speed_of].name);
            return r;
        }
    return luaL_error(L, "reference: the model has no rotor '%s'", name);
}

/* `maneuver = "M"` of m:modes and m:campbell, else the declared analysis's. */
static const ir_maneuver *opt_maneuver(lua_State *L, const ir_model *ir, int t,
                                       const ir_analysis *decl)
{
    if (lua_type(L, t) == LUA_TTABLE) { /* maneuver = false: on the ground */
        int none = lua_getfield(L, t, "maneuver") == LUA_TBOOLEAN && !lua_toboolean(L, -1);
        lua_pop(L, 1);
        if (none) return NULL;
    }
    const char *name = lua_type(L, t) == LUA_TTABLE ? opt_string(L, t, "maneuver") : NULL;
    if (!name) return ir_maneuver_of(ir, decl);
    for (int i = 0; i < ir->nmaneuvers; i++)
        if (!strcmp(ir->maneuvers[i].name, name)) return &ir->maneuvers[i];
    luaL_error(L, "maneuver: the model has no maneuver '%s'", name);
    return NULL;
}

static asm_system *assemble_boxed(lua_State *L, const ir_model *ir, const ir_maneuver *man)
{
    asm_system *sys = box_new(L, sizeof *sys, fin_asm);
    int rc = asm_build(ir, sys);
    if (rc) luaL_error(L, "%s assembling %d DOFs", asm_strerror(rc), ir->ndof);
    box_live(sys);
    char err[256];
    if (asm_set_maneuver(sys, ir, man, err, sizeof err)) luaL_error(L, "%s", err);
    return sys;
}

/* `about = "equilibrium"` (or "rest") of m:modes and m:campbell, else the
   declared analysis's `about`: sys linearised about the static
   equilibrium with the nonlinear elements, rotor ref at w. */
static void opt_about(lua_State *L, const ir_model *ir, int t, const ir_analysis *decl,
                      asm_system *sys, int ref, double w)
{
    const char *about = lua_type(L, t) == LUA_TTABLE ? opt_string(L, t, "about") : NULL;
    if (about && strcmp(about, "rest") && strcmp(about, "equilibrium"))
        luaL_error(L, "about: \"rest\" or \"equilibrium\", not \"%s\"", about);
    if (about ? strcmp(about, "equilibrium") : !(decl && decl->about_equilibrium)) return;
    double *speeds = lua_newuserdatauv(L, (size_t)ir->nrotors * sizeof *speeds + 1, 0);
    ir_rotor_speeds(ir, ref, w, speeds);
    char err[512];
    if (lin_about_equilibrium(ir, sys, speeds, err, sizeof err))
        luaL_error(L, "about the equilibrium: %s", err);
    lua_pop(L, 1);
}

static void push_mode(lua_State *L, const modal_mode *md, int i)
{
    lua_createtable(L, 0, 8);
    lua_pushinteger(L, i + 1);
    lua_setfield(L, -2, "index");
    lua_pushnumber(L, md->freq / (2 * M_PI));
    lua_setfield(L, -2, "freq_hz");
    lua_pushnumber(L, md->freq);
    lua_setfield(L, -2, "freq_rad_s");
    lua_pushnumber(L, md->wn);
    lua_setfield(L, -2, "wn_rad_s");
    lua_pushnumber(L, md->zeta);
    lua_setfield(L, -2, "zeta");
    lua_pushnumber(L, md->logdec);
    lua_setfield(L, -2, "logdec");
    lua_pushstring(L, modal_whirl_name(md->whirl));
    lua_setfield(L, -2, "whirl");
    lua_pushnumber(L, md->forward_fraction);
    lua_setfield(L, -2, "forward_fraction");
}

static int lw_modes(lua_State *L)
{
    static const char *const known[] = {"speed",    "modes", "reference", "max_memory",
                                        "maneuver", "about", NULL};
    lw_model *m = analysis_self(L, "m:modes");
    check_option_names(L, 2, "modes", known);
    ir_model *ir = compile_boxed(L, m, NULL);
    const ir_analysis *decl = declared(ir, IR_ANALYSIS_MODES);
    int ref = opt_reference(L, ir, 2, decl ? decl->reference : ir->reference), given;
    double w = opt_speed(L, 2, "speed", ir->rotors[ref].speed, &given);
    if (!given && decl && ref == decl->reference) w = decl->speed;
    int n = opt_modes(L, 2, decl ? decl->nmodes : 10);
    lw_memory_fits_dense(L, ir, 2); /* modal_solve below, at any size */
    asm_system *sys = assemble_boxed(L, ir, opt_maneuver(L, ir, 2, decl));
    opt_about(L, ir, 2, decl, sys, ref, w);
    double *speeds = lua_newuserdatauv(L, (size_t)ir->nrotors * sizeof *speeds, 0);
    ir_rotor_speeds(ir, ref, w, speeds);
    modal_result *mr = box_new(L, sizeof *mr, fin_modal);
    char err[512];
    if (modal_solve(ir, sys, speeds, w < 0 ? -1 : 1, n, mr, err, sizeof err))
        return luaL_error(L, "modes: %s", err);
    box_live(mr);
    lua_createtable(L, mr->nmodes, 4);
    for (int i = 0; i < mr->nmodes; i++) {
        push_mode(L, &mr->modes[i], i);
        lua_rawseti(L, -2, i + 1);
    }
    lua_pushnumber(L, mr->rk4_step);
    lua_setfield(L, -2, "rk4_step_s"); /* the largest stable RK4 step, 0 if none */
    lua_pushinteger(L, mr->nunstable);
    lua_setfield(L, -2, "unstable");
    return 1;
}

static void push_criticals(lua_State *L, const ir_model *ir, const cb_result *cb)
{
    lua_createtable(L, cb->ncrit, 0);
    for (int i = 0; i < cb->ncrit; i++) {
        const cb_critical *c = &cb->crit[i];
        lua_createtable(L, 0, 6);
        lua_pushstring(L, ir->rotors[c->rotor].name);
        lua_setfield(L, -2, "rotor");
        lua_pushinteger(L, c->curve + 1);
        lua_setfield(L, -2, "mode");
        lua_pushnumber(L, c->ref_speed * 30 / M_PI);
        lua_setfield(L, -2, "speed_rpm");
        lua_pushnumber(L, c->freq / (2 * M_PI));
        lua_setfield(L, -2, "freq_hz");
        lua_pushnumber(L, c->zeta);
        lua_setfield(L, -2, "zeta");
        lua_pushstring(L, modal_whirl_name(c->whirl));
        lua_setfield(L, -2, "whirl");
        lua_rawseti(L, -2, i + 1);
    }
}

static int lw_campbell(lua_State *L)
{
    static const char *const known[] = {"from",       "to",       "step",  "modes", "reference",
                                        "max_memory", "maneuver", "about", NULL};
    lw_model *m = analysis_self(L, "m:campbell");
    check_option_names(L, 2, "campbell", known);
    ir_model *ir = compile_boxed(L, m, NULL);
    const ir_analysis *decl = declared(ir, IR_ANALYSIS_CAMPBELL);
    int ref = opt_reference(L, ir, 2, decl ? decl->reference : ir->reference), g1, g2, g3;
    double from = opt_speed(L, 2, "from", decl ? decl->speed_from : 0, &g1);
    double to = opt_speed(L, 2, "to", decl ? decl->speed_to : 0, &g2);
    double step = opt_speed(L, 2, "step", decl ? decl->speed_step : 0, &g3);
    if (!decl && !(g1 && g2 && g3))
        return luaL_error(L, "campbell: give from, to and step (rad/s, or strings with units)");
    int n = opt_modes(L, 2, decl ? decl->nmodes : 8);
    if (!(step > 0) || !(to > from))
        return luaL_error(L, "campbell: the speeds must increase by a positive step");
    if (!isfinite(from) || !isfinite(to) || !((to - from) / step < 10001))
        return luaL_error(L, "campbell: %f speeds; at most 10001", floor((to - from) / step) + 1);
    lw_memory_fits(L, ir, IR_ANALYSIS_CAMPBELL, 2);
    asm_system *sys = assemble_boxed(L, ir, opt_maneuver(L, ir, 2, decl));
    opt_about(L, ir, 2, decl, sys, ref, decl && ref == decl->reference ? decl->speed : 0.0);
    cb_result *cb = box_new(L, sizeof *cb, fin_cb);
    /* the dense eigen-solve only where it fits max_memory (as whirl campbell) */
    double limit = lw_opt_memory(L, 2);
    mem_estimate dense;
    mem_modes_dense(ir, &dense);
    char err[512], why[768];
    cb_request rq = {.reference = ref,
                     .from = from,
                     .to = to,
                     .step = step,
                     .nmodes = n,
                     .banded_only = mem_check(ir, "the campbell analysis", &dense, limit,
                                              "max_memory", why, sizeof why)};
    int rc = cb_run_request(ir, sys, &rq, cb, err, sizeof err);
    if (rc == MODAL_NEEDS_DENSE) return luaL_error(L, "campbell: %s: %s", err, why);
    if (rc) return luaL_error(L, "campbell: %s", err);
    box_live(cb);
    /* the columns of campbell.csv (docs/results.md): per mode its
       frequency, damping ratio and whirl code */
    lw_table *t = lw_table_push(L, 2 + 3 * cb->ncurves, cb->nspeeds);
    lw_table_name(t, 0, "speed_rpm"), lw_table_unit(t, 0, "rpm");
    lw_table_name(t, 1, "speed_rad_s"), lw_table_unit(t, 1, "rad/s");
    static const char *const what[3][2] = {{"hz", "Hz"}, {"zeta", "-"}, {"whirl", "-"}};
    for (int c = 0; c < cb->ncurves; c++)
        for (int j = 0; j < 3; j++) {
            char name[40];
            snprintf(name, sizeof name, "mode%d_%s", c + 1, what[j][0]);
            lw_table_name(t, 2 + 3 * c + j, name);
            lw_table_unit(t, 2 + 3 * c + j, what[j][1]);
        }
    for (int k = 0; k < cb->nspeeds; k++) {
        t->cols[0][k] = cb->speeds[k] * 30 / M_PI;
        t->cols[1][k] = cb->speeds[k];
        for (int c = 0; c < cb->ncurves; c++) {
            size_t at = (size_t)c * cb->nspeeds + k;
            t->cols[2 + 3 * c][k] = cb->freq[at] / (2 * M_PI);
            t->cols[3 + 3 * c][k] = cb->zeta[at] + 0.0;
            t->cols[4 + 3 * c][k] = cb->whirl[at];
        }
    }
    push_criticals(L, ir, cb);
    lw_table_set_info(L, -2, "critical");
    return 1;
}

/* --- transient: the rows kept in memory ------------------------------------------ */

static int keep_row(void *ctx, const double *row, int ncols)
{
    lw_table *t = ctx;
    if (t->nrows >= t->cap) return 1;
    for (int c = 0; c < ncols; c++) t->cols[c][t->nrows] = row[c];
    t->nrows++;
    return 0;
}

static void fin_names(void *p)
{
    struct {
        char **v;
        int n;
    } *nm = p;
    tr_columns_free(nm->v, nm->n);
}

/* The run's info on the result table at the top: r, or r, err when the
   integration failed (it keeps its rows, docs/lua.md). */
static int transient_info(lua_State *L, const void *forces, const ir_analysis *a,
                          const tr_summary *s, int rc, const char *err)
{
    set_info_string(L, -1, "status", rc ? "failed" : "completed");
    if (rc) set_info_string(L, -1, "error", err);
    set_info_int(L, -1, "steps", s->steps);
    set_info_int(L, -1, "rejected_steps", s->rejected);
    set_info_int(L, -1, "newton_iterations", s->newton_iterations);
    set_info_int(L, -1, "factorisations", s->factorisations);
    set_info_number(L, -1, "steps_per_s", s->steps_per_s);
    set_info_number(L, -1, "wall_s", s->wall_s);
    set_info_number(L, -1, "t_end", s->t_end);
    set_info_string(L, -1, "method", ir_method_name(a->method));
    if (forces) set_info_int(L, -1, "lua_force_calls", lw_force_calls(forces));
    if (s->reduce_method[0]) { /* info.reduction: the reduced model (docs/lua.md) */
        lua_newtable(L);
        lua_pushstring(L, s->reduce_method), lua_setfield(L, -2, "method");
        lua_pushinteger(L, s->reduced_dofs), lua_setfield(L, -2, "reduced_dofs");
        lua_pushnumber(L, s->reduce_kept_hz), lua_setfield(L, -2, "highest_kept_hz");
        lua_pushnumber(L, s->reduce_next_hz), lua_setfield(L, -2, "first_neglected_hz");
        lua_pushnumber(L, s->reduce_static_residual), lua_setfield(L, -2, "static_residual");
        lua_pushnumber(L, s->reduce_steady_error), lua_setfield(L, -2, "linear_steady_error");
        lw_table_set_info(L, lua_absindex(L, -2), "reduction");
    }
    if (!rc) return 1;
    lua_pushfstring(L, "transient: %s", err);
    return 2;
}

/* With out = DIR: the run writes DIR as `whirl run` does (transient.csv,
   transient.npy, transient.json, all or nothing; a failed integration's
   rows too), and the table is read back from transient.csv. */
static int transient_out(lua_State *L, const lw_model *m, const ir_model *ir, const void *forces,
                         const ir_analysis *a)
{
    char *dir;
    an_context cx = run_context(L, m, "transient", &dir);
    tr_summary s;
    char err[4096]; /* room for a Lua force's traceback */
    int rc = tr_run(ir, a, &cx, &s, err, sizeof err);
    if (s.replaced) /* even when quiet: results were lost */
        fprintf(stderr,
                "m:transient: %s held the results of another model or other settings: replaced "
                "(a different out = DIR keeps both)\n",
                dir);
    if (rc) lw_force_failure(forces, err, sizeof err); /* a Lua error, with its traceback */
    if (rc && !s.failed) return luaL_error(L, "transient: %s", err); /* the previous stay */
    push_file_table(L, dir, "transient.csv");
    set_info_string(L, -1, "dir", dir);
    return transient_info(L, forces, a, &s, rc, err);
}

static int lw_transient(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:transient");
    int k;
    ir_model *ir = compile_for(L, m, "transient", IR_ANALYSIS_TRANSIENT, &k, NULL);
    const void *forces = lw_force_attach(L, 1, ir); /* m:force's, on the stack */
    const ir_analysis *a = &ir->analyses[k];
    if (lua_type(L, 2) == LUA_TTABLE && opt_string(L, 2, "out"))
        return transient_out(L, m, ir, forces, a);
    struct {
        char **v;
        int n;
    } *nm = box_new(L, sizeof *nm, fin_names);
    if (tr_columns(ir, a, &nm->v, &nm->n)) return luaL_error(L, "out of memory");
    box_live(nm);
    lw_table *t = lw_table_push(L, nm->n, tr_output_rows(a) + 1);
    const char **units = tr_column_units(ir, a);
    if (!units) return luaL_error(L, "out of memory");
    for (int c = 0; c < nm->n; c++) lw_table_name(t, c, nm->v[c]), lw_table_unit(t, c, units[c]);
    free((void *)units);
    t->nrows = 0;
    int quiet = 0;
    if (lua_type(L, 2) == LUA_TTABLE) {
        lua_getfield(L, 2, "quiet");
        quiet = lua_toboolean(L, -1);
        lua_pop(L, 1);
    }
    tr_summary s;
    char err[4096]; /* room for a Lua force's traceback */
    int rc = tr_simulate(ir, a, !quiet && isatty(STDERR_FILENO), keep_row, t, &s, err, sizeof err);
    if (rc) lw_force_failure(forces, err, sizeof err); /* a Lua error, with its traceback */
    if (rc && !s.failed) return luaL_error(L, "transient: %s", err);
    return transient_info(L, forces, a, &s, rc, err);
}

/* --- analyses that write their folder -------------------------------------------------- */

/* Begin a run of this model's analysis into dir, as `whirl run` does (a
   note on stderr when it held another model's results): locked, written
   in the stage returned, swapped in by commit_dir.  Boxed on the stack;
   a failure releases it before raising, keeping the previous results. */
static dv_run *begin_dir(lua_State *L, const lw_model *m, const ir_model *ir, const char *kind,
                         const char *dir)
{
    dv_run *run = box_new(L, sizeof *run, fin_run);
    run->fd = -1;
    session ses = {.who = kind, .path = m->path};
    char err[512];
    if (session_begin(&ses, ir, kind, "", dir, run, err, sizeof err))
        luaL_error(L, "%s: %s", kind, err);
    box_live(run);
    return run;
}

static void commit_dir(lua_State *L, dv_run *run, const char *kind)
{
    char err[512];
    if (session_end(run, 1, err, sizeof err)) luaL_error(L, "%s: %s", kind, err);
}

/* The analysis failed: release its folder (the previous results stay),
   then raise. */
static int fail_dir(lua_State *L, dv_run *run, const char *kind, const char *err)
{
    dv_run_release(run);
    return luaL_error(L, "%s: %s", kind, err);
}

static int lw_spectrum(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:spectrum");
    int k;
    ir_model *ir = compile_for(L, m, "spectrum", IR_ANALYSIS_SPECTRUM, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "spectrum", &dir);
    dv_run *run = begin_dir(L, m, ir, "spectrum", dir);
    ssp_result *r = box_new(L, sizeof *r, fin_ssp);
    box_live(r);
    char err[512];
    cx.dir = run->stage;
    if (ssp_run(ir, &ir->analyses[k], &cx, r, err, sizeof err))
        return fail_dir(L, run, "spectrum", err);
    commit_dir(L, run, "spectrum");
    push_file_table(L, dir, "spectrum.csv");
    int res = lua_gettop(L);
    push_file_table(L, dir, "orbit.csv");
    lw_table_set_info(L, res, "orbit");
    lua_createtable(L, 0, r->nsig);
    for (int s = 0; s < r->nsig; s++) {
        lua_createtable(L, r->npeaks[s], 0);
        for (int i = 0; i < r->npeaks[s]; i++) {
            lua_createtable(L, 0, 4);
            lua_pushnumber(L, r->peaks[s][i].freq_hz);
            lua_setfield(L, -2, "freq_hz");
            lua_pushnumber(L, r->peaks[s][i].amplitude);
            lua_setfield(L, -2, "amplitude");
            if (r->peaks[s][i].combination[0]) { /* runtime/combination.h */
                lua_pushstring(L, r->peaks[s][i].combination);
                lua_setfield(L, -2, "combination");
                lua_pushnumber(L, r->peaks[s][i].combination_hz);
                lua_setfield(L, -2, "combination_hz");
            }
            lua_rawseti(L, -2, i + 1);
        }
        const ir_probe *pr = &ir->analyses[k].probes[r->sig_probe[s]];
        if (pr->kind == IR_PROBE_SPEED)
            lua_pushfstring(L, "%s.speed", pr->name);
        else
            lua_pushfstring(L, "%s.%c", pr->name, r->sig_comp[s] ? 'y' : 'x');
        lua_insert(L, -2);
        lua_settable(L, -3);
    }
    lw_table_set_info(L, res, "lines");
    set_info_number(L, res, "resolution_hz", r->df);
    set_info_string(L, res, "dir", dir);
    lua_settop(L, res);
    return 1;
}

static int lw_waterfall(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:waterfall");
    int k;
    ir_model *ir = compile_for(L, m, "waterfall", IR_ANALYSIS_WATERFALL, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "waterfall", &dir);
    dv_run *run = begin_dir(L, m, ir, "waterfall", dir);
    wf_result *r = box_new(L, sizeof *r, fin_wf);
    box_live(r);
    char err[512];
    cx.dir = run->stage;
    if (wf_run(ir, &ir->analyses[k], &cx, r, err, sizeof err))
        return fail_dir(L, run, "waterfall", err);
    commit_dir(L, run, "waterfall");
    push_file_table(L, dir, "tracks.csv");
    int res = lua_gettop(L);
    push_file_table(L, dir, "waterfall.csv");
    lw_table_set_info(L, res, "spectra");
    set_info_number(L, res, "resolution_hz", r->df);
    set_info_int(L, res, "segments", r->nseg);
    set_info_string(L, res, "dir", dir);
    return 1;
}

static int run_sweep(lua_State *L, const char *kind, ir_analysis_kind kk)
{
    lw_model *m = analysis_self(L, kk == IR_ANALYSIS_SWEEP ? "m:sweep" : "m:bifurcation");
    int k;
    const char *extra; /* compiled again for every point */
    ir_model *ir = compile_for(L, m, kind, kk, &k, &extra);
    char *dir;
    an_context cx = run_context(L, m, kind, &dir);
    size_t len = 0;
    char **text = box_new(L, sizeof *text, fin_mem);
    if (!(*text = lw_model_text(m, extra, &len))) return luaL_error(L, "out of memory");
    box_live(text);
    sw_summary s;
    char err[512];
    session ses = {.who = kind,
                   .path = m->path,
                   .text = *text,
                   .len = len,
                   .sets = m->sets,
                   .nsets = m->nsets};
    int rc = session_sweep(&ses, ir, &ir->analyses[k], &cx, &s, err, sizeof err);
    session_replaced(&ses, s.replaced, dir);
    if (rc) return luaL_error(L, "%s: %s", kind, err);
    if (s.failed == s.points)
        return luaL_error(L, "%s: every point failed; the first: %s", kind, s.first_error);
    if (s.failed)
        fprintf(stderr,
                "whirl: %s: %d of %d points failed (NaN in the table); the first, point %d: %s\n",
                kind, s.failed, s.points, s.first_failed, s.first_error);
    push_file_table(L, dir, "sweep.csv");
    int res = lua_gettop(L);
    push_file_table(L, dir, kk == IR_ANALYSIS_BIFURCATION ? "bifurcation.csv" : "poincare.csv");
    lw_table_set_info(L, res, "poincare");
    const char *cls[5] = {"periodic", "quasi_periodic", "chaotic", "undetermined", "not_settled"};
    lua_createtable(L, 0, 5);
    for (int i = 0; i < 5; i++) {
        lua_pushinteger(L, s.classes[i]);
        lua_setfield(L, -2, cls[i]);
    }
    lw_table_set_info(L, res, "classes");
    set_info_int(L, res, "points", s.points);
    set_info_int(L, res, "failed", s.failed);
    set_info_int(L, res, "threads", s.threads);
    set_info_number(L, res, "wall_s", s.wall_s);
    set_info_string(L, res, "dir", dir);
    if (s.failed) set_info_string(L, res, "first_error", s.first_error);
    lua_settop(L, res);
    return 1;
}

static int lw_sweep(lua_State *L)
{
    return run_sweep(L, "sweep", IR_ANALYSIS_SWEEP);
}
static int lw_bifurcation(lua_State *L)
{
    return run_sweep(L, "bifurcation", IR_ANALYSIS_BIFURCATION);
}

static int lw_unbalance(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:unbalance");
    int k;
    ir_model *ir = compile_for(L, m, "unbalance", IR_ANALYSIS_UNBALANCE, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "unbalance", &dir);
    dv_run *run = begin_dir(L, m, ir, "unbalance", dir);
    char err[512];
    cx.dir = run->stage;
    if (ub_run(ir, &ir->analyses[k], &cx, err, sizeof err))
        return fail_dir(L, run, "unbalance", err);
    commit_dir(L, run, "unbalance");
    push_file_table(L, dir, "unbalance.csv");
    set_info_string(L, -1, "dir", dir);
    return 1;
}

/* The model for m:static: with options a block written from them, else the
   model's own static analysis, else one with the defaults (a static
   analysis needs no settings).  *index is the analysis. */
static ir_model *compile_static(lua_State *L, const lw_model *m, int *index)
{
    if (lua_type(L, 2) == LUA_TTABLE && has_fields(L, 2))
        return compile_for(L, m, "static", IR_ANALYSIS_STATIC, index, NULL);
    ir_model *ir = compile_boxed(L, m, NULL);
    for (*index = 0; *index < ir->nanalyses; ++*index)
        if (ir->analyses[*index].kind == IR_ANALYSIS_STATIC) break;
    if (*index == ir->nanalyses) {
        ir = compile_boxed(L, m, "analysis static { }\n");
        *index = ir->nanalyses - 1;
    }
    lw_memory_fits(L, ir, IR_ANALYSIS_STATIC, 2);
    return ir;
}

static int lw_static(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:static");
    int k;
    ir_model *ir = compile_static(L, m, &k);
    char *dir;
    an_context cx = run_context(L, m, "static", &dir);
    dv_run *run = begin_dir(L, m, ir, "static", dir);
    sta_result *r = box_new(L, sizeof *r, fin_sta);
    box_live(r);
    char err[512];
    cx.dir = run->stage;
    if (sta_run(ir, &ir->analyses[k], &cx, r, err, sizeof err))
        return fail_dir(L, run, "static", err);
    commit_dir(L, run, "static");
    push_file_table(L, dir, "deflection.csv");
    int res = lua_gettop(L);
    push_file_table(L, dir, "shaft_loads.csv");
    lw_table_set_info(L, res, "shaft");
    lua_createtable(L, 0, ir->nbearings);
    for (int b = 0; b < ir->nbearings; b++) {
        lua_createtable(L, 0, 3);
        const char *axis[3] = {"fx", "fy", "fz"};
        for (int d = 0; d < 3; d++) {
            lua_pushnumber(L, r->reaction[b][d] + 0.0);
            lua_setfield(L, -2, axis[d]);
        }
        lua_setfield(L, -2, ir->bearings[b].name);
    }
    lw_table_set_info(L, res, "reactions");
    set_info_string(L, res, "dir", dir);
    lua_settop(L, res);
    return 1;
}

/* The refined peaks as a list of tables. */
static void push_frf_peaks(lua_State *L, const ir_analysis *a, const frf_report *r)
{
    lua_createtable(L, r->npeaks, 0);
    for (int i = 0; i < r->npeaks; i++) {
        const frf_peak *p = &r->peaks[i];
        const ir_frf_end *o = &a->frf_outputs[p->output];
        lua_createtable(L, 0, 8);
        lua_pushfstring(L, "%s.%s", a->probes[o->probe].name, ir_frf_dir_name(o->dir));
        lua_setfield(L, -2, "output");
        lua_pushnumber(L, p->speed);
        lua_setfield(L, -2, "speed");
        lua_pushnumber(L, p->freq);
        lua_setfield(L, -2, "frequency");
        lua_pushnumber(L, p->pk.a);
        lua_setfield(L, -2, "receptance");
        lua_pushnumber(L, carg(p->h) * 180 / M_PI);
        lua_setfield(L, -2, "phase_deg");
        lua_pushnumber(L, p->pk.n1);
        lua_setfield(L, -2, "n1");
        lua_pushnumber(L, p->pk.n2);
        lua_setfield(L, -2, "n2");
        lua_pushboolean(L, p->pk.band == PK_BAND_UNDAMPED);
        lua_setfield(L, -2, "undamped");
        lua_rawseti(L, -2, i + 1);
    }
}

static int lw_frf(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:frf");
    int k;
    ir_model *ir = compile_for(L, m, "frf", IR_ANALYSIS_FRF, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "frf", &dir);
    dv_run *run = begin_dir(L, m, ir, "frf", dir);
    frf_report *r = box_new(L, sizeof *r, fin_frf);
    memset(r, 0, sizeof *r);
    box_live(r);
    char err[512];
    cx.dir = run->stage;
    if (frf_run(ir, &ir->analyses[k], &cx, r, err, sizeof err)) return fail_dir(L, run, "frf", err);
    commit_dir(L, run, "frf");
    push_file_table(L, dir, "frf.csv");
    int res = lua_gettop(L);
    push_frf_peaks(L, &ir->analyses[k], r);
    lw_table_set_info(L, res, "peaks");
    set_info_string(L, res, "dir", dir);
    lua_settop(L, res);
    return 1;
}

static int lw_critical_map(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:critical_map");
    int k;
    ir_model *ir = compile_for(L, m, "critical_map", IR_ANALYSIS_CRITICAL_MAP, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "critical_map", &dir);
    dv_run *run = begin_dir(L, m, ir, "critical_map", dir);
    ucs_report *r = box_new(L, sizeof *r, fin_ucs);
    memset(r, 0, sizeof *r);
    box_live(r);
    char err[512];
    cx.dir = run->stage;
    if (ucs_run(ir, &ir->analyses[k], &cx, r, err, sizeof err))
        return fail_dir(L, run, "critical_map", err);
    commit_dir(L, run, "critical_map");
    push_file_table(L, dir, "critical_map.csv");
    int res = lua_gettop(L);
    lua_createtable(L, r->nactual, 0);
    for (int i = 0; i < r->nactual; i++) lua_pushnumber(L, r->actual[i]), lua_rawseti(L, -2, i + 1);
    lw_table_set_info(L, res, "actual");
    set_info_string(L, res, "dir", dir);
    lua_settop(L, res);
    return 1;
}

static int lw_stability(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:stability");
    int k;
    ir_model *ir = compile_for(L, m, "stability", IR_ANALYSIS_STABILITY, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "stability", &dir);
    dv_run *run = begin_dir(L, m, ir, "stability", dir);
    l1_report r;
    char err[512];
    cx.dir = run->stage;
    if (l1_run(ir, &ir->analyses[k], &cx, &r, err, sizeof err))
        return fail_dir(L, run, "stability", err);
    commit_dir(L, run, "stability");
    push_file_table(L, dir, "stability.csv");
    set_info_number(L, -1, "q0", r.q0);
    set_info_number(L, -1, "qa", r.qa);
    set_info_number(L, -1, "logdec_at_zero", r.logdec0);
    set_info_number(L, -1, "logdec_at_qa", r.logdec_a);
    set_info_number(L, -1, "margin", r.ratio);
    set_info_string(L, -1, "level_2_required",
                    r.level2 < 0 ? "undecided"
                    : r.level2   ? "yes"
                                 : "no");
    set_info_string(L, -1, "dir", dir);
    return 1;
}

/* The branch's folds and crossings: {kind =, speed = (rad/s), from = (the point before)}. */
static void push_hbm_events(lua_State *L, const hbr_report *r)
{
    lua_createtable(L, r->nevents, 0);
    for (int e = 0; e < r->nevents; e++) {
        lua_createtable(L, 0, 3);
        lua_pushstring(L, hbc_event_name(r->events[e].kind));
        lua_setfield(L, -2, "kind");
        lua_pushnumber(L, r->events[e].speed);
        lua_setfield(L, -2, "speed");
        lua_pushnumber(L, r->events[e].speed_prev);
        lua_setfield(L, -2, "from");
        lua_rawseti(L, -2, e + 1);
    }
}

static int lw_hbm(lua_State *L)
{
    lw_model *m = analysis_self(L, "m:hbm");
    int k;
    ir_model *ir = compile_for(L, m, "hbm", IR_ANALYSIS_HBM, &k, NULL);
    char *dir;
    an_context cx = run_context(L, m, "hbm", &dir);
    dv_run *run = begin_dir(L, m, ir, "hbm", dir);
    hbr_report r;
    char err[512];
    cx.dir = run->stage;
    if (hbr_run(ir, &ir->analyses[k], &cx, &r, err, sizeof err))
        return fail_dir(L, run, "hbm", err);
    commit_dir(L, run, "hbm");
    push_file_table(L, dir, "branch.csv");
    int res = lua_gettop(L);
    push_hbm_events(L, &r);
    lw_table_set_info(L, res, "events");
    set_info_int(L, res, "points", r.points);
    set_info_int(L, res, "stable", r.stable);
    set_info_int(L, res, "unstable", r.unstable);
    set_info_string(L, res, "end", r.end ? r.end : "");
    set_info_string(L, res, "dir", dir);
    lua_settop(L, res);
    return 1;
}

static const luaL_Reg analysis_methods[] = {{"modes", lw_modes},
                                            {"campbell", lw_campbell},
                                            {"transient", lw_transient},
                                            {"spectrum", lw_spectrum},
                                            {"waterfall", lw_waterfall},
                                            {"sweep", lw_sweep},
                                            {"bifurcation", lw_bifurcation},
                                            {"unbalance", lw_unbalance},
                                            {"static", lw_static},
                                            {"frf", lw_frf},
                                            {"critical_map", lw_critical_map},
                                            {"stability", lw_stability},
                                            {"hbm", lw_hbm},
                                            {NULL, NULL}};

/* Every analysis method (upvalue 1) runs through this: the compilations
   it uses stay as they are while it runs, and may change once it returned
   or raised (lw_inplace_mark). */
static int held_call(lua_State *L)
{
    int n = lua_gettop(L);
    lw_model *m = n >= 1 ? luaL_testudata(L, 1, LW_MODEL) : NULL;
    if (m && (lua_rawlen(L, 1) < sizeof *m || m->tag != LW_TAG_MODEL || m->closed)) m = NULL;
    int mark = m ? lw_inplace_mark(m) : 0;
    lua_pushvalue(L, 1); /* the model stays referenced below the call */
    lua_insert(L, 1);
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 2);
    int rc = lua_pcall(L, n, LUA_MULTRET, 0);
    if (m && !m->closed) lw_inplace_unmark(m, mark);
    lua_remove(L, 1);
    if (rc != LUA_OK) return lua_error(L);
    return lua_gettop(L);
}

void lw_analysis_register(lua_State *L)
{
    lw_set_named_wrapped(L, analysis_methods, "m:", held_call);
}
