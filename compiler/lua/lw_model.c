/*
 * lw_model.c — a model in a script (userdata whirl.model):
 *
 *   m:set(path, value)   a param or field, by path ("c0", "R1.clearance"):
 *                        a number in SI units, or a string with its unit
 *                        ("0.08 mm"); checked at once
 *   m:get(path)          its value in SI units, and the unit
 *   m:info()             DOFs, rotors and their speeds, declared analyses
 *   m:bearing(name [, speed])
 *                        a bearing's or seal's coefficients (SI) at a speed
 *                        (rad/s; default its rotor's design speed) and its
 *                        tables against speed
 *   m:copy()             an independent copy with the same values set
 *   m:text()             the model's source
 *   m:run([kind|n], {out=, threads=, resume=, quiet=})
 *                        the declared analyses into results folders, as
 *                        `whirl run` does; returns the folder
 */
#include "compiler/lua/lw.h"

#include "compiler/session/session.h"
#include "grammar/parse.h"
#include "runtime/buckling.h"
#include "runtime/assemble.h"
#include "runtime/memory.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lw_model *check_model(lua_State *L, const char *fn)
{
    lw_model *m = lw_check_object(L, 1, LW_MODEL, LW_TAG_MODEL, sizeof *m, fn);
    return m;
}

lw_model *lw_model_self(lua_State *L, const char *fn, int nargs)
{
    lw_enter(L, nargs);
    lw_model *m = check_model(L, fn);
    if (m->closed)
        luaL_error(L, "%s: the model was closed (by __gc or __close); load it again", fn);
    return m;
}

char *lw_model_text(const lw_model *m, const char *extra, size_t *len)
{
    size_t ne = extra ? strlen(extra) : 0, nv = m->events ? strlen(m->events) : 0;
    char *t = malloc(m->len + nv + ne + 3);
    if (!t) return NULL;
    memcpy(t, m->text, m->len);
    *len = m->len;
    if (m->events) {
        t[(*len)++] = '\n';
        memcpy(t + *len, m->events, nv);
        *len += nv;
    }
    if (extra) {
        t[(*len)++] = '\n';
        memcpy(t + *len, extra, ne);
        *len += ne;
    }
    t[*len] = '\0';
    return t;
}

/* The diagnostics as one string (pushed). */
static void push_diagnostics(lua_State *L, const front_unit *u)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    if (f) {
        diag_print(&u->diag, f);
        fprintf(f, "%d error%s in %s", u->diag.nerrors, u->diag.nerrors == 1 ? "" : "s",
                u->path ? u->path : "the model");
        fclose(f);
    }
    lua_pushstring(L, buf ? buf : u->diag.oom ? "out of memory" : "the model has errors");
    free(buf);
}

ir_model *lw_compile(lua_State *L, const lw_model *m, const char *extra)
{
    size_t len = 0;
    char *text = lw_model_text(m, extra, &len);
    if (!text) luaL_error(L, "out of memory");
    front_unit u;
    ir_model *ir = front_compile(&u, m->path, text, len, m->sets, m->nsets);
    char err[256] = "";
    if (ir && bk_check(ir, &u.diag, err, sizeof err) != 0) { /* axial forces */
        ir_free(ir), ir = NULL;
        if (err[0]) diag_error(&u.diag, (src_loc){0, 0, 0, 0}, "%s", err);
    }
    if (!ir) push_diagnostics(L, &u);
    front_unit_free(&u);
    free(text);
    if (!ir) lua_error(L);
    return ir;
}

/* --- methods ---------------------------------------------------------------- */

/* __gc and __close: free it all once; later calls do nothing. */
static int model_close(lua_State *L)
{
    lw_model *m = check_model(L, "model __gc/__close");
    if (m->closed) return 0;
    lw_inplace_drop(m);
    for (int i = 0; i < m->nsets; i++) free((char *)m->sets[i].name);
    free(m->sets), free(m->text), free(m->path), free(m->events);
    if (m->ast) ast_file_free(m->ast);
    memset(m, 0, sizeof *m);
    m->tag = LW_TAG_MODEL;
    m->closed = 1;
    return 0;
}

static lw_model *push_model(lua_State *L)
{
    lw_model *m = lua_newuserdatauv(L, sizeof *m, 0);
    memset(m, 0, sizeof *m);
    m->tag = LW_TAG_MODEL;
    luaL_setmetatable(L, LW_MODEL);
    return m;
}

/* Put (or replace) a value set on the model; the name is copied. */
static int put_set(lw_model *m, const char *name, param_override v)
{
    for (int i = 0; i < m->nsets; i++)
        if (!strcmp(m->sets[i].name, name)) {
            v.name = m->sets[i].name;
            m->sets[i] = v;
            return i;
        }
    if (m->nsets == LW_MAX_SETS) return -1;
    param_override *s = realloc(m->sets, (size_t)(m->nsets + 1) * sizeof *s);
    if (!s) return -1;
    m->sets = s;
    if (!(v.name = strdup(name))) return -1;
    m->sets[m->nsets] = v;
    return m->nsets++;
}

static int model_set(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:set", 3);
    const char *path = lw_string_arg(L, 2, "m:set", "argument 2 (the path)");
    param_override v = {.name = NULL, .dim = dim_none()};
    if (lua_type(L, 3) == LUA_TNUMBER) {
        v.value = lua_tonumber(L, 3);
        v.si = 1;
    } else {
        const char *q = lw_string_arg(L, 3, "m:set", "argument 3 (the value)");
        if (!override_parse(q, &v))
            return luaL_error(L,
                              "m:set %s: cannot read '%s' as a number and a unit (or a range "
                              "'A .. B', or a pair 'A, B', of them)",
                              path, q);
        if (v.form == OVR_TABLE)
            return luaL_error(L, "m:set %s: a table is set with whirl run --set, not m:set", path);
    }
    /* keep the old value, to put back if the new one is refused */
    param_override old = {.name = NULL, .dim = dim_none()};
    int had = -1;
    for (int i = 0; i < m->nsets; i++)
        if (!strcmp(m->sets[i].name, path)) had = i, old = m->sets[i];
    int at = put_set(m, path, v);
    if (at < 0)
        return luaL_error(L, "m:set %s: too many values set (at most %d)", path, LW_MAX_SETS);
    if (lw_inplace_set(m, path, &v)) { /* written into the kept compilations */
        lua_settop(L, 1);
        return 1;
    }
    size_t len = 0;
    char *text = lw_model_text(m, NULL, &len);
    if (!text) return luaL_error(L, "out of memory");
    front_unit u;
    ir_model *ir = front_compile(&u, m->path, text, len, m->sets, m->nsets);
    free(text);
    if (ir) {
        lw_inplace_compiled(m, m->sets[at].name, ir); /* kept, and learnt from */
        front_unit_free(&u);
        lua_settop(L, 1);
        return 1; /* the model, so calls chain */
    }
    push_diagnostics(L, &u);
    front_unit_free(&u);
    if (had >= 0) {
        m->sets[at] = old;
    } else {
        free((char *)m->sets[at].name);
        m->nsets--;
    }
    return lua_error(L);
}

/* m's text parsed (once: the text of a model does not change; the sets
   are applied as each path is evaluated), or NULL. */
static ast_file *parsed(lw_model *m)
{
    if (m->ast) return m->ast;
    diag_ctx d;
    diag_init(&d, m->path, m->text, m->len);
    m->ast = parse_source(m->path, m->text, m->len, &d);
    if (m->ast && (m->ast->syntax_errors || d.nerrors > 0)) ast_file_free(m->ast), m->ast = NULL;
    diag_free(&d);
    return m->ast;
}

/* m:get from the kept compilation: the model with its sets is valid (it is
   compiled, up to date), so only the path is evaluated, on the text parsed
   once; 0, or 1 when it cannot be (the caller compiles). */
static int get_kept(lua_State *L, lw_model *m, const char *path)
{
    ast_file *ast = lw_inplace_fresh(m) ? parsed(m) : NULL;
    if (!ast) return 1;
    diag_ctx d;
    diag_init(&d, m->path, m->text, m->len);
    double v = 0;
    unit_dim dim = dim_none();
    int rc = check_eval_path(ast, &d, m->sets, m->nsets, path, &v, &dim);
    char msg[512] = "";
    if (rc) snprintf(msg, sizeof msg, "m:get %s: %s", path, d.n > 0 ? d.entries[0].msg : "?");
    diag_free(&d);
    if (rc) return luaL_error(L, "%s", msg);
    char unit[48];
    lua_pushnumber(L, v);
    lua_pushstring(L, dim_is_none(dim) && dim.rad == 0 ? "" : dim_format(dim, unit, sizeof unit));
    return 0;
}

static int model_get(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:get", 2);
    const char *path = lw_string_arg(L, 2, "m:get", "argument 2 (the path)");
    if (get_kept(L, m, path) == 0) return 2;
    front_unit u;
    ir_model *ir = front_compile(&u, m->path, m->text, m->len, m->sets, m->nsets);
    ir_free(ir);
    diag_ctx d;
    diag_init(&d, m->path, m->text, m->len);
    double v = 0;
    unit_dim dim = dim_none();
    int rc = u.ast ? check_eval_path(u.ast, &d, m->sets, m->nsets, path, &v, &dim) : 1;
    char msg[512] = "";
    if (rc)
        snprintf(msg, sizeof msg, "m:get %s: %s", path,
                 d.n > 0 ? d.entries[0].msg : "the model has errors");
    diag_free(&d);
    front_unit_free(&u);
    if (rc) return luaL_error(L, "%s", msg);
    char unit[48];
    lua_pushnumber(L, v);
    lua_pushstring(L, dim_is_none(dim) && dim.rad == 0 ? "" : dim_format(dim, unit, sizeof unit));
    return 2;
}

static void push_vec3(lua_State *L, const double v[3], const char *key)
{
    lua_createtable(L, 3, 0);
    for (int i = 0; i < 3; i++) {
        lua_pushnumber(L, v[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, key);
}

/* The maneuvers in their general form (SI, engine axes), as whirl ir. */
static void push_maneuvers(lua_State *L, const ir_model *ir)
{
    lua_createtable(L, ir->nmaneuvers, 0);
    for (int i = 0; i < ir->nmaneuvers; i++) {
        const ir_maneuver *v = &ir->maneuvers[i];
        lua_createtable(L, 0, 5);
        lua_pushstring(L, v->name);
        lua_setfield(L, -2, "name");
        push_vec3(L, v->accel, "acceleration");
        push_vec3(L, v->omega, "angular_velocity");
        push_vec3(L, v->at, "at");
        lua_pushinteger(L, v->nprofile);
        lua_setfield(L, -2, "profile_points");
        lua_rawseti(L, -2, i + 1);
    }
}

static int model_info(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:info", 1);
    const ir_model *kept = lw_inplace_peek(L, m); /* no compilation when up to date */
    ir_model *own = kept ? NULL : lw_compile(L, m, NULL);
    const ir_model *ir = kept ? kept : own;
    lua_createtable(L, 0, 8);
    lua_pushstring(L, m->path);
    lua_setfield(L, -2, "path");
    lua_pushinteger(L, ir->ndof);
    lua_setfield(L, -2, "dofs");
    lua_pushstring(L, ir_dofset_name(ir->dofset));
    lua_setfield(L, -2, "dof_set");
    lua_createtable(L, ir->nrotors, 0);
    for (int r = 0; r < ir->nrotors; r++) {
        lua_createtable(L, 0, 3);
        lua_pushstring(L, ir->rotors[r].name);
        lua_setfield(L, -2, "name");
        lua_pushnumber(L, ir->rotors[r].speed);
        lua_setfield(L, -2, "speed");
        lua_pushnumber(L, ir->rotors[r].speed * 30 / 3.14159265358979323846);
        lua_setfield(L, -2, "rpm");
        lua_rawseti(L, -2, r + 1);
    }
    lua_setfield(L, -2, "rotors");
    lua_createtable(L, ir->nanalyses, 0);
    for (int a = 0; a < ir->nanalyses; a++) {
        lua_pushstring(L, ir_analysis_name(ir->analyses[a].kind));
        lua_rawseti(L, -2, a + 1);
    }
    lua_setfield(L, -2, "analyses");
    push_maneuvers(L, ir);
    lua_setfield(L, -2, "maneuvers");
    const struct {
        const char *key;
        int n;
    } counts[] = {{"disks", ir->ndisks},           {"bearings", ir->nbearings},
                  {"nonlinear_elements", ir->nnl}, {"shaft_elements", ir->nelements},
                  {"forces", ir->nforces},         {"nodes", ir->nnodes}};
    for (size_t i = 0; i < sizeof counts / sizeof counts[0]; i++) {
        lua_pushinteger(L, counts[i].n);
        lua_setfield(L, -2, counts[i].key);
    }
    lua_pushboolean(L, ir->modal_damping.on);
    lua_setfield(L, -2, "modal_damping");
    lua_pushinteger(L, m->sets_in_place); /* sets written in place (lw_inplace.c) */
    lua_setfield(L, -2, "sets_in_place");
    lua_pushinteger(L, m->sets_compiled); /* and sets that compiled the model */
    lua_setfield(L, -2, "sets_compiled");
    bk_result b; /* docs/physics.md §2d, §2f: with compressive axial forces or torques */
    char err[256];
    if (bk_solve(ir, &b, err, sizeof err) == 0 && b.loaded && b.solved && !isnan(b.factor)) {
        lua_pushnumber(L, b.factor); /* math.huge: no positive factor */
        lua_setfield(L, -2, "buckling_factor");
    }
    ir_free(own);
    return 1;
}

/* t[name] = {speed = {...}, value = {...}} for each tabulated coefficient. */
static void push_tables(lua_State *L, const ir_bearing *b)
{
    lua_createtable(L, 0, 4);
    for (int i = 0; i < BEARING_NCOEF; i++) {
        const ir_coef_table *t = &b->tab[i];
        if (t->n == 0) continue;
        lua_createtable(L, 0, 2);
        const double *cols[2] = {t->speed, t->value};
        const char *keys[2] = {"speed", "value"};
        for (int c = 0; c < 2; c++) {
            lua_createtable(L, t->n, 0);
            for (int k = 0; k < t->n; k++) {
                lua_pushnumber(L, cols[c][k]);
                lua_rawseti(L, -2, k + 1);
            }
            lua_setfield(L, -2, keys[c]);
        }
        lua_setfield(L, -2, bearing_coef_name(i));
    }
}

static int model_bearing(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:bearing", 3);
    const char *name = lw_string_arg(L, 2, "m:bearing", "argument 2 (the bearing's name)");
    int has_speed = !lua_isnoneornil(L, 3);
    double speed = has_speed ? luaL_checknumber(L, 3) : 0;
    ir_model *ir = lw_compile(L, m, NULL);
    int b = 0;
    while (b < ir->nbearings && strcmp(ir->bearings[b].name, name) != 0) b++;
    if (b == ir->nbearings) {
        ir_free(ir);
        return luaL_error(L, "m:bearing: the model has no bearing or seal named '%s'", name);
    }
    const ir_bearing *br = &ir->bearings[b];
    double speeds[IR_MAX_ROTORS], coef[BEARING_NCOEF];
    for (int r = 0; r < ir->nrotors; r++) speeds[r] = ir->rotors[r].speed;
    if (has_speed && br->speed_rotor >= 0) speeds[br->speed_rotor] = speed;
    asm_bearing_coefs(br, speeds, coef);
    lua_createtable(L, 0, 6);
    lua_pushstring(L, br->name);
    lua_setfield(L, -2, "name");
    lua_pushboolean(L, br->seal);
    lua_setfield(L, -2, "seal");
    if (br->speed_rotor >= 0) {
        lua_pushstring(L, ir->rotors[br->speed_rotor].name);
        lua_setfield(L, -2, "speed_of");
        lua_pushnumber(L, fabs(speeds[br->speed_rotor]));
        lua_setfield(L, -2, "speed");
    }
    lua_createtable(L, 0, BEARING_NCOEF);
    for (int i = 0; i < BEARING_NCOEF; i++) {
        lua_pushnumber(L, coef[i]);
        lua_setfield(L, -2, bearing_coef_name(i));
    }
    lua_setfield(L, -2, "coefficients");
    push_tables(L, br);
    lua_setfield(L, -2, "tables");
    ir_free(ir);
    return 1;
}

static int model_copy(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:copy", 1);
    lw_model *c = push_model(L);
    c->path = strdup(m->path);
    c->text = malloc(m->len + 1);
    if (!c->path || !c->text) return luaL_error(L, "out of memory");
    memcpy(c->text, m->text, m->len + 1);
    c->len = m->len;
    if (m->events && !(c->events = strdup(m->events))) return luaL_error(L, "out of memory");
    for (int i = 0; i < m->nsets; i++)
        if (put_set(c, m->sets[i].name, m->sets[i]) < 0) return luaL_error(L, "out of memory");
    lw_force_copy(L, 1, -1);
    return 1;
}

static int model_text(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:text", 1);
    lua_pushlstring(L, m->text, m->len);
    return 1;
}

static int opt_int(lua_State *L, int t, const char *key, int dflt)
{
    if (lua_type(L, t) != LUA_TTABLE) return dflt;
    lua_getfield(L, t, key);
    int v = lua_isnil(L, -1)
                ? dflt
                : lw_int_in(L, lw_integer_arg(L, -1, "m:run", key), 0, 1024, "m:run", key);
    lua_pop(L, 1);
    return v;
}

static int opt_bool(lua_State *L, int t, const char *key)
{
    if (lua_type(L, t) != LUA_TTABLE) return 0;
    lua_getfield(L, t, key);
    int v = lua_toboolean(L, -1);
    lua_pop(L, 1);
    return v;
}

double lw_opt_memory(lua_State *L, int t)
{
    if (lua_type(L, t) != LUA_TTABLE) return 0;
    lua_getfield(L, t, "max_memory");
    double v = 0;
    int type = lua_type(L, -1);
    if ((type == LUA_TNUMBER && !((v = lua_tonumber(L, -1)) > 0)) ||
        (type == LUA_TSTRING && dv_mem_parse(lua_tostring(L, -1), &v)) ||
        (type != LUA_TNUMBER && type != LUA_TSTRING && type != LUA_TNIL))
        luaL_error(L, "max_memory: give a size in bytes, or a string such as \"200MB\"");
    lua_pop(L, 1);
    return v;
}

/* The modes option of a modal method, for its estimate (0: none, or not
   a count the method takes, which it then refuses with its own message). */
static int modes_asked(lua_State *L, int t)
{
    if (lua_type(L, t) != LUA_TTABLE) return 0;
    lua_getfield(L, t, "modes");
    lua_Integer v = lua_isinteger(L, -1) ? lua_tointeger(L, -1) : 0;
    lua_pop(L, 1);
    return v >= 1 && v <= 200 ? (int)v : 0;
}

static void memory_fits(lua_State *L, const ir_model *ir, ir_analysis_kind kind, int t, int dense)
{
    double limit = lw_opt_memory(L, t);
    mem_estimate e;
    if (dense)
        mem_modes_dense(ir, &e);
    else
        mem_analysis_modes(ir, kind, opt_int(L, t, "threads", 0), modes_asked(L, t), &e);
    char err[768], what[64];
    snprintf(what, sizeof what, "the %s analysis", ir_analysis_name(kind));
    if (mem_check(ir, what, &e, limit, "max_memory", err, sizeof err))
        luaL_error(L, "%s: %s", ir_analysis_name(kind), err);
}

void lw_memory_fits(lua_State *L, const ir_model *ir, ir_analysis_kind kind, int t)
{
    memory_fits(L, ir, kind, t, 0);
}

void lw_memory_fits_dense(lua_State *L, const ir_model *ir, int t)
{
    memory_fits(L, ir, IR_ANALYSIS_MODES, t, 1);
}

static int model_run(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:run", 3);
    lw_force_refuse(L, 1, "m:run");
    int t = lua_type(L, 2) == LUA_TTABLE ? 2 : 3;
    lw_plain_options(L, t, "m:run");
    char which[32];
    const char *sel = NULL;
    if (lua_type(L, 2) == LUA_TNUMBER) {
        snprintf(which, sizeof which, "%d",
                 lw_int_in(L, lw_integer_arg(L, 2, "m:run", "the analysis number"), 1, 1 << 20,
                           "m:run", "the analysis number"));
        sel = which;
    } else if (lua_type(L, 2) == LUA_TSTRING) {
        sel = lua_tostring(L, 2);
    }
    char *argv[] = {"script", m->path, NULL};
    session s = {.who = "m:run",
                 .path = m->path,
                 .text = m->text,
                 .len = m->len,
                 .sets = m->sets,
                 .nsets = m->nsets,
                 .argc = 2,
                 .argv = argv};
    if (lua_type(L, t) == LUA_TTABLE) {
        lua_getfield(L, t, "out");
        s.out = lua_isnil(L, -1) ? NULL : lw_string_arg(L, -1, "m:run", "option 'out'");
        lua_pop(L, 1); /* the string stays referenced by the options table */
    }
    s.threads = opt_int(L, t, "threads", 0);
    s.resume = opt_bool(L, t, "resume");
    s.quiet = opt_bool(L, t, "quiet");
    s.max_memory = lw_opt_memory(L, t);
    s.memory_flag = "max_memory";
    size_t len = 0;
    char *text = lw_model_text(m, NULL, &len); /* with the script's events */
    if (!text) return luaL_error(L, "out of memory");
    s.text = text, s.len = len;
    int rc = session_run(&s, sel); /* raises nothing */
    free(text);
    if (rc) return luaL_error(L, "run %s: failed (see the messages above)", m->path);
    char err[512];
    char *dir = session_base(&s, err, sizeof err);
    lua_pushstring(L, dir ? dir : "");
    free(dir);
    return 1;
}

static int model_tostring(lua_State *L)
{
    lw_enter(L, 1);
    lw_model *m = check_model(L, "model __tostring");
    if (m->closed) return lua_pushliteral(L, "whirl model (closed)"), 1;
    lua_pushfstring(L, "whirl model %s (%d values set)", m->path, m->nsets);
    return 1;
}

static const luaL_Reg model_methods[] = {
    {"set", model_set},         {"get", model_get},          {"info", model_info},
    {"copy", model_copy},       {"text", model_text},        {"run", model_run},
    {"bearing", model_bearing}, {"events", lw_model_events}, {NULL, NULL}};

int lw_model_load(lua_State *L)
{
    lw_enter(L, 1);
    const char *path = lw_string_arg(L, 1, "whirl.load", "argument 1 (the path)");
    lw_model *m = push_model(L);
    if (!(m->path = strdup(path))) return luaL_error(L, "out of memory");
    if (!(m->text = front_read_file(path, &m->len))) {
        if (errno == ENOMEM) return luaL_error(L, "out of memory");
        return luaL_error(L, "cannot read the model %s", path);
    }
    /* check it now, and show its warnings once */
    size_t len = 0;
    char *text = lw_model_text(m, NULL, &len);
    if (!text) return luaL_error(L, "out of memory");
    front_unit u;
    ir_model *ir = front_compile(&u, m->path, text, len, NULL, 0);
    free(text);
    if (!ir) {
        push_diagnostics(L, &u);
        front_unit_free(&u);
        return lua_error(L);
    }
    diag_print(&u.diag, stderr);
    lw_inplace_keep(m, ir); /* the compiled model, which sets update */
    front_unit_free(&u);
    return 1;
}

void lw_model_register(lua_State *L)
{
    luaL_newmetatable(L, LW_MODEL);
    lua_newtable(L);
    lw_set_methods(L, model_methods);
    lw_analysis_register(L);
    lw_force_register(L); /* m:force */
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, model_close);
    lua_setfield(L, -2, "__gc");
    lua_pushcfunction(L, model_close);
    lua_setfield(L, -2, "__close");
    lw_push_method(L, model_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pop(L, 1);
}
