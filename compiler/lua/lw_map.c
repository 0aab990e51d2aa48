/*
 * lw_map.c — whirl.map(list, fn [, {threads = N}]): fn(item, i) on every
 * item of list on N workers (lw_pool.c), the first results in input order
 * (docs/lua.md, "Many runs at once").
 */
#include "compiler/lua/lw.h"
#include "compiler/lua/lw_map.h"

#include <stdlib.h>

static int pool_gc(lua_State *L)
{
    lw_pool *p = luaL_checkudata(L, 1, "whirl.pool");
    lw_pool_free(p);
    return 0;
}

/* A pool owned by a userdata on the stack: freed by the collector also
   when a method raises half-way. */
static lw_pool *pool_push(lua_State *L)
{
    lw_pool *p = lua_newuserdatauv(L, sizeof *p, 0);
    *p = (lw_pool){0};
    if (luaL_newmetatable(L, "whirl.pool")) {
        lua_pushcfunction(L, pool_gc);
        lua_setfield(L, -2, "__gc");
    }
    lua_setmetatable(L, -2);
    return p;
}

lw_pool *lw_pool_push(lua_State *L, int nitems, const char *fn)
{
    lw_pool *p = pool_push(L);
    p->items = calloc((size_t)nitems + 1, sizeof *p->items);
    p->results = calloc((size_t)nitems + 1, sizeof *p->results);
    p->errors = calloc((size_t)nitems + 1, sizeof *p->errors);
    if (!p->items || !p->results || !p->errors) luaL_error(L, "%s: out of memory", fn);
    p->nitems = nitems;
    return p;
}

void lw_pool_go(lua_State *L, lw_pool *p, const char *fn)
{
    char err[600];
    if (lw_pool_run(p, err, sizeof err)) luaL_error(L, "%s: %s", fn, err);
    int bad = lw_pool_failed(p);
    if (bad >= 0) luaL_error(L, "%s: item %d: %s", fn, bad + 1, p->errors[bad]);
}

int lw_map(lua_State *L)
{
    lw_enter(L, 3);
    if (!lua_istable(L, 1))
        return luaL_error(L, "whirl.map: argument 1 (the list) must be a table, not %s",
                          luaL_typename(L, 1));
    if (!lua_isnil(L, 3) && !lua_istable(L, 3))
        return luaL_error(L, "whirl.map: argument 3 (the options) must be a table, not %s",
                          luaL_typename(L, 3));
    lw_plain_options(L, 3, "whirl.map");
    lua_Unsigned n = lua_rawlen(L, 1);
    if (n > 10000000) return luaL_error(L, "whirl.map: a list of %I items is too long", n);
    lw_pool *p = lw_pool_push(L, (int)n, "whirl.map");
    p->mode = LW_POOL_MAP;
    for (int i = 0; i < (int)n; i++) {
        char why[200];
        lua_rawgeti(L, 1, i + 1);
        p->items[i] = lw_val_get(L, -1, why, sizeof why);
        if (!p->items[i] && why[0])
            return luaL_error(L, "whirl.map: item %d cannot go to a worker: %s", i + 1, why);
        lua_pop(L, 1);
    }
    lw_pool_function(L, 2, p, "whirl.map");
    p->threads = lw_pool_threads(L, 3, (int)n, "whirl.map");
    lw_pool_go(L, p, "whirl.map");
    lua_createtable(L, (int)n, 0);
    for (int i = 0; i < (int)n; i++) {
        lw_val_push(L, p->results[i]);
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}
