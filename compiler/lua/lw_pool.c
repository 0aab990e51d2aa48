/*
 * lw_pool.c — the workers of whirl.map and whirl.sample (lw_map.h).
 *
 * Each worker is a thread with a Lua state of its own (the standard
 * libraries and the whirl module, no other global of the script), the
 * function loaded from its bytecode and its upvalues set from copies.
 * Items are taken in input order from one atomic counter; a result goes to
 * its item's slot, so results come back in input order whatever thread
 * ran them.  Once a function raises, no worker takes a new item; every
 * item before the first that raised was taken before it, so the lowest
 * failing item is the same on any number of threads.  The calling thread
 * is worker 0; a thread that cannot start leaves its share to the others.
 */
#include "compiler/lua/lw.h"
#include "compiler/lua/lw_map.h"

#include <lualib.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct worker {
    lw_pool *p;
    atomic_int *next, *stop;
    char err[512]; /* the worker could not start its state */
} worker;

static int writer(lua_State *L, const void *b, size_t n, void *ud)
{
    (void)L;
    luaL_Buffer *B = ud;
    luaL_addlstring(B, b, n);
    return 0;
}

static int is_whirl_module(lua_State *L, int idx)
{
    idx = lua_absindex(L, idx);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    lua_getfield(L, -1, "whirl");
    int same = lua_rawequal(L, -1, idx) && lua_istable(L, idx);
    lua_pop(L, 2);
    return same;
}

static void pool_upvalues(lua_State *L, int idx, lw_pool *p, const char *fn)
{
    int n = 0;
    while (lua_getupvalue(L, idx, n + 1)) lua_pop(L, 1), n++;
    p->upv = calloc((size_t)n + 1, sizeof *p->upv);
    p->upv_kind = calloc((size_t)n + 1, sizeof *p->upv_kind);
    if (!p->upv || !p->upv_kind) luaL_error(L, "%s: out of memory", fn);
    for (int k = 0; k < n; k++) {
        const char *name = lua_getupvalue(L, idx, k + 1);
        lua_pushglobaltable(L);
        int globals = lua_rawequal(L, -1, -2);
        lua_pop(L, 1);
        p->nupv = k + 1;
        if (globals) {
            p->upv_kind[k] = LW_UPV_GLOBALS;
        } else if (is_whirl_module(L, -1)) {
            p->upv_kind[k] = LW_UPV_WHIRL;
        } else {
            char why[200];
            p->upv[k] = lw_val_get(L, -1, why, sizeof why);
            if (!p->upv[k] && why[0])
                luaL_error(L,
                           "%s: the function's upvalue '%s' (%s) cannot go to a worker: each "
                           "worker runs in a Lua state of its own, and takes copies of plain "
                           "values only (define functions inside the function)",
                           fn, name && name[0] ? name : "?", why);
        }
        lua_pop(L, 1);
    }
}

void lw_pool_function(lua_State *L, int idx, lw_pool *p, const char *fn)
{
    idx = lua_absindex(L, idx);
    if (lua_type(L, idx) != LUA_TFUNCTION || lua_iscfunction(L, idx))
        luaL_error(L, "%s: the function must be a Lua function, not %s", fn,
                   lua_iscfunction(L, idx) ? "a C function" : luaL_typename(L, idx));
    luaL_Buffer B;
    lua_pushvalue(L, idx);
    luaL_buffinit(L, &B);
    lua_insert(L, -2); /* the buffer's slot below the function */
    lua_dump(L, writer, &B, 0);
    lua_pop(L, 1);
    luaL_pushresult(&B);
    size_t len;
    const char *code = lua_tolstring(L, -1, &len);
    if (!(p->code = malloc(len))) luaL_error(L, "%s: out of memory", fn);
    memcpy(p->code, code, len);
    p->codelen = len;
    lua_pop(L, 1);
    pool_upvalues(L, idx, p, fn);
    lua_getglobal(L, "os");
    p->sandbox = lua_isnil(L, -1);
    lua_pop(L, 1);
}

static int traceback(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) msg = lua_pushfstring(L, "(an error object of type %s)", luaL_typename(L, 1));
    luaL_traceback(L, L, msg, 1);
    return 1;
}

/* In the worker's state, from the pool: the function and the model (sample)
   in the registry; returns the message handler. */
static int setup(lua_State *L)
{
    lw_pool *p = lua_touserdata(L, 1);
    lua_settop(L, 0);
    luaL_openlibs(L);
    luaL_requiref(L, "whirl", luaopen_whirl, 1);
    lua_pop(L, 1);
    if (p->sandbox) { /* as the script's own state: no os, io or package.loadlib */
        lua_pushnil(L), lua_setglobal(L, "os");
        lua_pushnil(L), lua_setglobal(L, "io");
        lua_getglobal(L, "package");
        if (lua_istable(L, -1)) lua_pushnil(L), lua_setfield(L, -2, "loadlib");
        lua_pop(L, 1);
    }
    lua_pushcfunction(L, traceback);
    if (luaL_loadbufferx(L, p->code, p->codelen, "=worker", "b") != LUA_OK) return lua_error(L);
    for (int k = 0; k < p->nupv; k++) {
        if (p->upv_kind[k] == LW_UPV_GLOBALS) {
            lua_pushglobaltable(L);
        } else if (p->upv_kind[k] == LW_UPV_WHIRL) {
            luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
            lua_getfield(L, -1, "whirl");
            lua_remove(L, -2);
        } else {
            lw_val_push(L, p->upv[k]);
        }
        if (!lua_setupvalue(L, 2, k + 1)) lua_pop(L, 1);
    }
    if (p->mode == LW_POOL_SAMPLE && p->model) {
        lua_getglobal(L, "whirl");
        lua_getfield(L, -1, "load");
        lua_remove(L, -2);
        lua_pushstring(L, p->model);
        lua_call(L, 1, 1);
        lua_setfield(L, LUA_REGISTRYINDEX, "whirl.worker.model");
    }
    lua_setfield(L, LUA_REGISTRYINDEX, "whirl.worker.fn");
    return 1; /* the message handler */
}

/* In the worker's state, under pcall: fn on item i, its first result. */
static int run_item(lua_State *L)
{
    lw_pool *p = lua_touserdata(L, -2);
    int i = (int)lua_tointeger(L, -1);
    lua_pop(L, 2);
    lua_getfield(L, LUA_REGISTRYINDEX, "whirl.worker.fn");
    int nargs = 2;
    if (p->mode == LW_POOL_SAMPLE) {
        nargs = 3;
        if (p->model) {
            lua_getfield(L, LUA_REGISTRYINDEX, "whirl.worker.model");
            lua_getfield(L, -1, "copy");
            lua_insert(L, -2);
            lua_call(L, 1, 1); /* a fresh copy: nothing one sample set stays for the next */
            lw_val_push(L, p->items[i]);
            for (int f = 0; f < p->nfields; f++) {
                lua_getfield(L, -2, "set");
                lua_pushvalue(L, -3);
                lua_pushstring(L, p->fields[f]);
                lua_getfield(L, -4, p->fields[f]);
                lua_call(L, 3, 0);
            }
            lua_pop(L, 1);
        } else {
            lua_pushnil(L);
        }
    }
    lw_val_push(L, p->items[i]);
    lua_pushinteger(L, i + 1);
    lua_call(L, nargs, 1);
    return 1;
}

static void *work(void *arg)
{
    worker *w = arg;
    lw_pool *p = w->p;
    lua_State *L = luaL_newstate();
    if (!L) {
        snprintf(w->err, sizeof w->err, "cannot start a Lua state (out of memory)");
        atomic_store(w->stop, 1);
        return NULL;
    }
    lua_pushcfunction(L, setup);
    lua_pushlightuserdata(L, p);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) {
        snprintf(w->err, sizeof w->err, "%s", lua_tostring(L, -1) ? lua_tostring(L, -1) : "?");
        atomic_store(w->stop, 1);
        lua_close(L);
        return NULL;
    }
    for (;;) {
        if (atomic_load(w->stop)) break;
        int i = atomic_fetch_add(w->next, 1);
        if (i >= p->nitems) break;
        int top = lua_gettop(L);
        lua_pushcfunction(L, run_item);
        lua_pushlightuserdata(L, p);
        lua_pushinteger(L, i);
        if (lua_pcall(L, 2, 1, 1) == LUA_OK) {
            char why[300];
            p->results[i] = lw_val_get(L, -1, why, sizeof why);
            if (!p->results[i] && why[0]) {
                char msg[400];
                snprintf(msg, sizeof msg,
                         "its result cannot go back to the script: %s (return plain values, "
                         "tables of them or whirl tables)",
                         why);
                p->errors[i] = strdup(msg);
            }
        } else {
            const char *m = lua_tostring(L, -1);
            p->errors[i] = strdup(m ? m : "(an error that is not a string)");
        }
        if (p->errors[i]) atomic_store(w->stop, 1);
        lua_settop(L, top);
        lua_gc(L, LUA_GCCOLLECT); /* a sample's models and results go now, not in bulk */
    }
    lua_close(L);
    return NULL;
}

int lw_pool_run(lw_pool *p, char *err, size_t errsize)
{
    atomic_int next = 0, stop = 0;
    int nw = p->threads < 1 ? 1 : p->threads;
    worker *w = calloc((size_t)nw, sizeof *w);
    pthread_t *th = calloc((size_t)nw, sizeof *th);
    unsigned char *started = calloc((size_t)nw, 1);
    if (!w || !th || !started) {
        free(w), free(th), free(started);
        snprintf(err, errsize, "out of memory for %d workers", nw);
        return -1;
    }
    for (int k = 0; k < nw; k++) w[k] = (worker){.p = p, .next = &next, .stop = &stop};
    for (int k = 1; k < nw; k++) started[k] = pthread_create(&th[k], NULL, work, &w[k]) == 0;
    work(&w[0]);
    for (int k = 1; k < nw; k++)
        if (started[k]) pthread_join(th[k], NULL);
    int rc = 0;
    for (int k = 0; k < nw && rc == 0; k++)
        if (w[k].err[0]) {
            snprintf(err, errsize, "a worker could not start: %s", w[k].err);
            rc = -1;
        }
    free(w), free(th), free(started);
    return rc;
}

int lw_pool_failed(const lw_pool *p)
{
    for (int i = 0; i < p->nitems; i++)
        if (p->errors[i]) return i;
    return -1;
}

void lw_pool_free(lw_pool *p)
{
    for (int i = 0; p->items && i < p->nitems; i++) lw_val_free(p->items[i]);
    for (int i = 0; p->results && i < p->nitems; i++) lw_val_free(p->results[i]);
    for (int i = 0; p->errors && i < p->nitems; i++) free(p->errors[i]);
    for (int k = 0; p->upv && k < p->nupv; k++) lw_val_free(p->upv[k]);
    free(p->items), free(p->results), free(p->errors), free(p->upv), free(p->upv_kind);
    free(p->code);
    memset(p, 0, sizeof *p);
}

int lw_pool_threads(lua_State *L, int t, int n, const char *fn)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    int threads = cores > 0 ? (int)(cores < LW_MAX_THREADS ? cores : LW_MAX_THREADS) : 1;
    if (lua_istable(L, t)) {
        lua_getfield(L, t, "threads");
        if (!lua_isnil(L, -1)) {
            lua_Integer v = lw_integer_arg(L, -1, fn, "option threads");
            threads = lw_int_in(L, v, 1, LW_MAX_THREADS, fn, "option threads");
        }
        lua_pop(L, 1);
    }
    return threads < n ? threads : (n > 0 ? n : 1);
}
