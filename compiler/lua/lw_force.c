/*
 * lw_force.c — forces written in Lua (docs/lua.md, "Forces written in Lua"):
 *
 *   m:force{at = "R.S", f = F [, jacobian = J] [, length = L]}
 *
 * adds to the model a force acting on station R.S:
 *
 *   F(t, q, v, omega, theta)  → fx, fy            N, on the rotor at the station
 *   J(t, q, v, omega, theta)  → dfx/dx, dfx/dy, dfy/dx, dfy/dy   (N/m)
 *                        [, dfx/dvx, dfx/dvy, dfy/dvx, dfy/dvy]   (N·s/m; none: 0)
 *
 * with q = {x, y} (m) and v = {vx, vy} (m/s) the station's displacement
 * and velocity (on a rigid rotor x + a θy, y − a θx, as every element
 * sees them), t the time (s), omega and theta its rotor's speed (rad/s)
 * and angle (rad) from its speed law.  Without J, Newton's method gets a forward-difference tangent
 * of F.  m:transient runs each such force as a nonlinear element of its
 * own kind (compiler/ir/ir.h: ir_extern) through the same element set
 * (runtime/nlel.c) and the same Newmark and RK loops as the built-in laws;
 * a call allocates nothing of its own.  An error raised inside F or J (or
 * a value that is not a number) stops the integration there: the run keeps
 * its rows and gives the error with its Lua traceback (r, err).
 *
 * The forces are kept per model in a registry table with weak keys;
 * m:copy copies the list.  Other analyses refuse a model that has them.
 */
#include "compiler/lua/lw.h"

#include "runtime/laws/kinds.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define LW_FORCES "whirl.forces" /* registry: model userdata → list of force specs */

enum { LW_MAX_FORCES = 32, LW_GC_EVERY = 1024 };

/* One force while a transient runs: where its Lua values sit on the stack. */
typedef struct lw_force_ctx {
    lua_State *L;
    int fidx, jidx, qidx, vidx, hidx; /* F, J (0: none), the tables q, v, the message handler */
    double length;                    /* m: the finite differences' scale */
    long calls;                       /* of F */
    int failed;
    double t_fail;
    char name[96];
    char msg[3072];
} lw_force_ctx;

/* --- the list of a model's forces ------------------------------------------------ */

/* Push the model at idx's list of forces (created empty when create). */
static void push_list(lua_State *L, int idx, int create)
{
    idx = lua_absindex(L, idx);
    if (luaL_getsubtable(L, LUA_REGISTRYINDEX, LW_FORCES) == 0) { /* new: weak keys */
        lua_createtable(L, 0, 1);
        lua_pushliteral(L, "k");
        lua_setfield(L, -2, "__mode");
        lua_setmetatable(L, -2);
    }
    lua_pushvalue(L, idx);
    if (lua_rawget(L, -2) == LUA_TNIL && create) {
        lua_pop(L, 1);
        lua_newtable(L);
        lua_pushvalue(L, idx);
        lua_pushvalue(L, -2);
        lua_rawset(L, -4);
    }
    lua_remove(L, -2);
}

int lw_force_count(lua_State *L, int idx)
{
    push_list(L, idx, 0);
    int n = lua_istable(L, -1) ? (int)lua_rawlen(L, -1) : 0;
    lua_pop(L, 1);
    return n;
}

void lw_force_refuse(lua_State *L, int idx, const char *fn)
{
    int n = lw_force_count(L, idx);
    if (n > 0)
        luaL_error(L,
                   "%s: the model has %d force%s written in Lua (m:force), which only m:transient "
                   "runs; remove them with m:force{} or run a copy taken before",
                   fn, n, n == 1 ? "" : "s");
}

void lw_force_copy(lua_State *L, int from, int to)
{
    to = lua_absindex(L, to);
    push_list(L, from, 0);
    if (lua_istable(L, -1)) {
        push_list(L, to, 1);
        for (lua_Integer i = 1, n = (lua_Integer)lua_rawlen(L, -2); i <= n; i++) {
            lua_rawgeti(L, -2, i);
            lua_rawseti(L, -2, i);
        }
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
}

/* The point of station "ROTOR.NAME" in ir, or 0 with the stations listed. */
static int find_station(lua_State *L, const ir_model *ir, const char *at, ir_point *p)
{
    const char *dot = strrchr(at, '.');
    for (int i = 0; dot && i < ir->nstations; i++) {
        const ir_station *s = &ir->stations[i];
        const char *rn = ir->rotors[s->rotor].name;
        if (strlen(rn) == (size_t)(dot - at) && !strncmp(rn, at, (size_t)(dot - at)) &&
            !strcmp(s->name, dot + 1)) {
            *p = (ir_point){.rotor = s->rotor, .node = s->node, .offset = s->offset};
            return 1;
        }
    }
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 0; i < ir->nstations && i < 12; i++) {
        const ir_station *s = &ir->stations[i];
        lua_pushfstring(L, "%s%s.%s", i ? ", " : "", ir->rotors[s->rotor].name, s->name);
        luaL_addvalue(&b);
    }
    if (ir->nstations > 12) luaL_addstring(&b, ", …");
    luaL_pushresult(&b);
    return 0;
}

/* m:force{at, f, jacobian, length}: add a force; m:force{} removes them all. */
int lw_model_force(lua_State *L)
{
    lw_model *m = lw_model_self(L, "m:force", 2);
    if (!lua_istable(L, 2))
        return luaL_error(L,
                          "m:force: argument 2 must be a table, e.g. m:force{at = \"R.S\", f = "
                          "function(t, q, v, omega) return fx, fy end}, not %s",
                          luaL_typename(L, 2));
    static const char *const keys[] = {"at", "f", "jacobian", "length", NULL};
    lua_pushnil(L);
    while (lua_next(L, 2)) { /* raw: no metamethod runs */
        lua_pop(L, 1);
        int known = 0;
        for (int i = 0; keys[i]; i++)
            known |= lua_type(L, -1) == LUA_TSTRING && !strcmp(lua_tostring(L, -1), keys[i]);
        if (!known)
            return luaL_error(L, "m:force: unknown key '%s' (at, f, jacobian, length)",
                              lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1)
                                                             : luaL_typename(L, -1));
    }
    lua_pushliteral(L, "at");
    int tat = lua_rawget(L, 2);
    lua_pushliteral(L, "f");
    int tf = lua_rawget(L, 2);
    lua_pushliteral(L, "jacobian");
    int tj = lua_rawget(L, 2);
    lua_pushliteral(L, "length");
    int tl = lua_rawget(L, 2); /* stack: 3 at, 4 f, 5 jacobian, 6 length */
    if (tat == LUA_TNIL && tf == LUA_TNIL && tj == LUA_TNIL && tl == LUA_TNIL) {
        push_list(L, 1, 1); /* m:force{}: none */
        for (lua_Integer i = (lua_Integer)lua_rawlen(L, -1); i >= 1; i--) {
            lua_pushnil(L);
            lua_rawseti(L, -2, i);
        }
        lua_settop(L, 1);
        return 1;
    }
    if (tat != LUA_TSTRING)
        return luaL_error(L, "m:force: at must be a station, \"ROTOR.STATION\", not %s",
                          lua_typename(L, tat));
    if (tf != LUA_TFUNCTION)
        return luaL_error(L,
                          "m:force: f must be a function(t, q, v, omega) returning fx, fy (N), "
                          "not %s",
                          lua_typename(L, tf));
    if (tj != LUA_TNIL && tj != LUA_TFUNCTION)
        return luaL_error(L, "m:force: jacobian must be a function or nil, not %s",
                          lua_typename(L, tj));
    double length = 0;
    if (tl != LUA_TNIL) {
        int ok;
        length = lua_tonumberx(L, 6, &ok);
        if (tl != LUA_TNUMBER || !ok || !(length > 0) || !isfinite(length))
            return luaL_error(L, "m:force: length must be a positive number of metres");
    }
    if (lw_force_count(L, 1) >= LW_MAX_FORCES)
        return luaL_error(L, "m:force: at most %d forces on one model", LW_MAX_FORCES);
    const char *at = lua_tostring(L, 3);
    ir_model *ir = lw_compile(L, m, NULL);
    ir_point p;
    int found = find_station(L, ir, at, &p);
    ir_free(ir);
    if (!found)
        return luaL_error(L, "m:force: the model has no station '%s' (stations: %s)", at,
                          lua_tostring(L, -1));
    lua_Debug ar;
    int line = 0; /* the script's line that called m:force (past the method's C frames) */
    for (int level = 1; line <= 0 && level < 8 && lua_getstack(L, level, &ar); level++)
        if (lua_getinfo(L, "l", &ar)) line = ar.currentline;
    lua_createtable(L, 0, 5);
    lua_pushvalue(L, 3), lua_setfield(L, -2, "at");
    lua_pushvalue(L, 4), lua_setfield(L, -2, "f");
    lua_pushvalue(L, 5), lua_setfield(L, -2, "jacobian");
    lua_pushnumber(L, length), lua_setfield(L, -2, "length");
    lua_pushinteger(L, line), lua_setfield(L, -2, "line");
    push_list(L, 1, 1);
    lua_insert(L, -2);
    lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
    lua_settop(L, 1);
    return 1;
}

/* --- the kernel --------------------------------------------------------------------- */

static int traceback(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) msg = luaL_tolstring(L, 1, NULL);
    luaL_traceback(L, L, msg, 1);
    return 1;
}

/* Call F (fn = fidx) or J at (t, q, v, omega, theta) for nres results into res:
   the first need must be numbers, the rest numbers or all nil (0).  0, or
   −1 with the message in c->msg. */
static int call(lw_force_ctx *c, int fn, const law_motion *mo, const double *q, const double *v,
                int nres, int need, double *res)
{
    lua_State *L = c->L;
    lua_pushnumber(L, q[0]), lua_rawseti(L, c->qidx, 1);
    lua_pushnumber(L, q[1]), lua_rawseti(L, c->qidx, 2);
    lua_pushnumber(L, v[0]), lua_rawseti(L, c->vidx, 1);
    lua_pushnumber(L, v[1]), lua_rawseti(L, c->vidx, 2);
    lua_pushvalue(L, fn);
    lua_pushnumber(L, mo->t);
    lua_pushvalue(L, c->qidx);
    lua_pushvalue(L, c->vidx);
    lua_pushnumber(L, mo->omega);
    lua_pushnumber(L, mo->theta);
    const char *what = fn == c->fidx ? "f" : "jacobian";
    if (fn == c->fidx && ++c->calls % LW_GC_EVERY == 0) lua_gc(L, LUA_GCSTEP, 0); /* F's garbage */
    if (lua_pcall(L, 5, nres, c->hidx) != LUA_OK) {
        const char *m = lua_tostring(L, -1); /* the handler's traceback, or Lua's own message */
        snprintf(c->msg, sizeof c->msg, "%s raised an error: %s", what, m ? m : "(no message)");
        lua_pop(L, 1);
        return -1;
    }
    int rc = 0, nils = need < nres && lua_isnil(L, -nres + need);
    for (int i = 0; i < nres && rc == 0; i++) {
        int ok = 0, idx = -nres + i;
        res[i] = i >= need && nils && lua_isnil(L, idx) ? 0.0 : lua_tonumberx(L, idx, &ok);
        if (!ok && !(i >= need && nils && lua_isnil(L, idx))) {
            snprintf(c->msg, sizeof c->msg, "%s returned %s as its value %d: it must return %s",
                     what, luaL_typename(L, idx), i + 1,
                     fn == c->fidx ? "two numbers (fx, fy in N)"
                                   : "4 numbers (df/dq) or 8 (df/dq, df/dv)");
            rc = -1;
        }
    }
    lua_pop(L, nres);
    return rc;
}

/* The forward-difference tangent of F at (q, v): h = √ε max(|x|, scale),
   scale = length (default 1 mm) for q and length · max(|Ω|, 1 rad/s) for
   v, taken as the difference of the perturbed and the original value. */
static int fd_tangent(lw_force_ctx *c, const law_motion *mo, const double f[2], double *dfdq,
                      double *dfdv)
{
    const double eps = 1.4901161193847656e-8; /* √(2⁻⁵²) */
    double Lq = c->length > 0 ? c->length : 1e-3, Lv = Lq * fmax(fabs(mo->omega), 1.0);
    for (int w = 0; w < 2; w++) { /* 0: q, 1: v */
        double x[2] = {mo->q[0], mo->q[1]}, y[2] = {mo->v[0], mo->v[1]};
        double *z = w ? y : x, *J = w ? dfdv : dfdq;
        for (int j = 0; j < 2; j++) {
            volatile double z1 = z[j] + eps * fmax(fabs(z[j]), w ? Lv : Lq);
            double z0 = z[j], h = z1 - z0, g[2];
            z[j] = z1;
            if (call(c, c->fidx, mo, x, y, 2, 2, g)) return -1;
            z[j] = z0;
            J[j] = (g[0] - f[0]) / h;
            J[2 + j] = (g[1] - f[1]) / h;
        }
    }
    return 0;
}

static int lua_force_kernel(const double *p, const law_motion *mo, double *f, double *dfdq,
                            double *dfdv, double *dfda, double *out)
{
    (void)p, (void)dfda, (void)out;
    lw_force_ctx *c = mo->ctx;
    for (int i = 0; i < 4; i++) dfdq[i] = dfdv[i] = 0.0;
    int rc = c->failed ? -1 : call(c, c->fidx, mo, mo->q, mo->v, 2, 2, f);
    if (rc == 0 && mo->jacobian) {
        double jv[8];
        if (c->jidx) {
            rc = call(c, c->jidx, mo, mo->q, mo->v, 8, 4, jv);
            memcpy(dfdq, jv, 4 * sizeof *jv), memcpy(dfdv, jv + 4, 4 * sizeof *jv);
        } else {
            rc = fd_tangent(c, mo, f, dfdq, dfdv);
        }
    }
    if (rc) {
        if (!c->failed) c->failed = 1, c->t_fail = mo->t;
        f[0] = f[1] = NAN; /* the integrator stops here, keeping its rows */
        return 1;
    }
    int acts = f[0] != 0.0 || f[1] != 0.0;
    for (int i = 0; i < 4; i++) acts |= dfdq[i] != 0.0 || dfdv[i] != 0.0;
    return acts;
}

static const law_kind lua_force_kind = {.ident = "LAW_LUA_FORCE",
                                        .label = "Lua force",
                                        .json = "lua_force",
                                        .kernel = lua_force_kernel,
                                        .kernel_name = NULL,
                                        .coords = LAW_XY,
                                        .length = LAW_P(0)}; /* param[0]: length */

/* --- a transient's forces ------------------------------------------------------------ */

typedef struct lw_force_run {
    int n;
    lw_force_ctx ctx[LW_MAX_FORCES];
    ir_extern ext[LW_MAX_FORCES];
} lw_force_run;

void *lw_force_attach(lua_State *L, int model, ir_model *ir)
{
    model = lua_absindex(L, model);
    int n = lw_force_count(L, model);
    if (n == 0) return NULL;
    luaL_checkstack(L, 8 + 4 * n, "the Lua forces");
    lw_force_run *run = lua_newuserdatauv(L, sizeof *run, 0); /* all here: nothing to free */
    memset(run, 0, sizeof *run);
    run->n = n;
    lua_pushcfunction(L, traceback);
    int hidx = lua_gettop(L);
    push_list(L, model, 0);
    int list = lua_gettop(L);
    for (int i = 0; i < n; i++) {
        lw_force_ctx *c = &run->ctx[i];
        lua_rawgeti(L, list, i + 1);
        int spec = lua_gettop(L);
        lua_getfield(L, spec, "at");
        const char *at = lua_tostring(L, -1);
        ir_point p;
        if (!find_station(L, ir, at, &p))
            luaL_error(L, "m:transient: the Lua force at '%s': the model has no such station", at);
        lua_getfield(L, spec, "line");
        int line = (int)lua_tointeger(L, -1);
        lua_getfield(L, spec, "length");
        c->length = lua_tonumber(L, -1);
        snprintf(c->name, sizeof c->name, "m:force at %s", at);
        lua_pop(L, 3);
        c->L = L, c->hidx = hidx;
        lua_getfield(L, spec, "f");
        c->fidx = lua_gettop(L);
        lua_getfield(L, spec, "jacobian");
        c->jidx = lua_isnil(L, -1) ? 0 : lua_gettop(L);
        lua_createtable(L, 2, 0);
        c->qidx = lua_gettop(L);
        lua_createtable(L, 2, 0);
        c->vidx = lua_gettop(L);
        lua_remove(L, spec); /* the indices above shift down by one */
        c->fidx--, c->jidx -= c->jidx ? 1 : 0, c->qidx--, c->vidx--;
        ir_extern *x = &run->ext[i];
        x->kind = &lua_force_kind;
        x->ctx = c;
        x->el.name = c->name;
        x->el.src.line = line;
        x->el.at = x->el.at2 = p;
        x->el.param[0] = c->length;
    }
    lua_remove(L, list); /* the run's userdata, handler and values stay below the top */
    for (int i = 0; i < n; i++) {
        lw_force_ctx *c = &run->ctx[i];
        c->fidx--, c->jidx -= c->jidx ? 1 : 0, c->qidx--, c->vidx--;
    }
    ir->ext = run->ext, ir->next = n;
    return run;
}

int lw_force_failure(const void *forces, char *err, size_t errsize)
{
    const lw_force_run *run = forces;
    for (int i = 0; run && i < run->n; i++) {
        const lw_force_ctx *c = &run->ctx[i];
        if (c->failed) {
            snprintf(err, errsize, "the Lua force %s (line %d) stopped the run at t = %.9g s: %s",
                     c->name, run->ext[i].el.src.line, c->t_fail, c->msg);
            return 1;
        }
    }
    return 0;
}

long lw_force_calls(const void *forces)
{
    const lw_force_run *run = forces;
    long n = 0;
    for (int i = 0; run && i < run->n; i++) n += run->ctx[i].calls;
    return n;
}

void lw_force_register(lua_State *L)
{
    lw_push_method(L, lw_model_force);
    lua_setfield(L, -2, "force");
}
