/*
 * lw_copy.c — plain values copied between Lua states (lw_map.h): what a
 * worker's item, upvalue or result may be.
 */
#include "compiler/lua/lw.h"
#include "compiler/lua/lw_map.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { LW_VAL_RESULT = 100, LW_VAL_DEPTH = 64 };

struct lw_val {
    int type; /* LUA_TBOOLEAN, LUA_TNUMBER, LUA_TSTRING, LUA_TTABLE, LW_VAL_RESULT */
    int isint, b;
    lua_Integer i;
    double d;
    char *s;
    size_t len;
    int n;       /* table: n pairs, kv[2k] the key, kv[2k + 1] its value */
    lw_val **kv; /* a result: its info table in kv[0] */
    int ncols;   /* a result (whirl.table): its columns */
    long nrows;
    char **names, **units;
    double **cols;
};

void lw_val_free(lw_val *v)
{
    if (!v) return;
    free(v->s);
    for (int k = 0; k < 2 * v->n; k++) lw_val_free(v->kv[k]);
    free(v->kv);
    for (int c = 0; c < v->ncols; c++) {
        if (v->names) free(v->names[c]);
        if (v->units) free(v->units[c]);
        if (v->cols) free(v->cols[c]);
    }
    free(v->names), free(v->units), free(v->cols);
    free(v);
}

static lw_val *fail(lw_val *v, char *err, size_t n, const char *what)
{
    lw_val_free(v);
    snprintf(err, n, "%s", what);
    return NULL;
}

static char *dup_or_null(const char *s, int *oom)
{
    if (!s) return NULL;
    char *d = strdup(s);
    if (!d) *oom = 1;
    return d;
}

static lw_val *get_result(lua_State *L, int idx, lw_val *v, char *err, size_t n, int depth);
static lw_val *get(lua_State *L, int idx, char *err, size_t n, int depth);

static lw_val *get_table(lua_State *L, int idx, lw_val *v, char *err, size_t n, int depth)
{
    if (lua_getmetatable(L, idx)) {
        lua_pop(L, 1);
        return fail(v, err, n, "a table with a metatable");
    }
    if (!lua_checkstack(L, 6)) return fail(v, err, n, "out of memory (the Lua stack)");
    int cap = 0;
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        if (v->n == cap) {
            cap = cap ? 2 * cap : 8;
            lw_val **g = realloc(v->kv, 2 * (size_t)cap * sizeof *g);
            if (!g) {
                lua_pop(L, 2);
                return fail(v, err, n, "out of memory");
            }
            v->kv = g;
        }
        v->kv[2 * v->n] = v->kv[2 * v->n + 1] = NULL;
        v->n++;
        lw_val *key = get(L, lua_absindex(L, -2), err, n, depth + 1);
        v->kv[2 * v->n - 2] = key;
        lw_val *val = key ? get(L, lua_absindex(L, -1), err, n, depth + 1) : NULL;
        v->kv[2 * v->n - 1] = val;
        lua_pop(L, 1);
        if (!key || !val) { /* neither is nil here: a failure */
            lua_pop(L, 1);
            lw_val_free(v);
            return NULL;
        }
    }
    return v;
}

static lw_val *get(lua_State *L, int idx, char *err, size_t n, int depth)
{
    int type = lua_type(L, idx);
    err[0] = '\0';
    if (type == LUA_TNIL) return NULL;
    if (depth > LW_VAL_DEPTH)
        return fail(NULL, err, n, "tables nested more than 64 deep (a cycle?)");
    lw_val *v = calloc(1, sizeof *v);
    if (!v) return fail(NULL, err, n, "out of memory");
    v->type = type;
    switch (type) {
    case LUA_TBOOLEAN: v->b = lua_toboolean(L, idx); return v;
    case LUA_TNUMBER:
        v->isint = lua_isinteger(L, idx);
        if (v->isint)
            v->i = lua_tointeger(L, idx);
        else
            v->d = lua_tonumber(L, idx);
        return v;
    case LUA_TSTRING: {
        const char *s = lua_tolstring(L, idx, &v->len);
        if (!(v->s = malloc(v->len + 1))) return fail(v, err, n, "out of memory");
        memcpy(v->s, s, v->len + 1);
        return v;
    }
    case LUA_TTABLE: return get_table(L, idx, v, err, n, depth);
    case LUA_TUSERDATA:
        if (luaL_testudata(L, idx, LW_TABLE)) return get_result(L, idx, v, err, n, depth);
        /* fall through */
    default: {
        char what[80];
        snprintf(what, sizeof what, "a %s", luaL_typename(L, idx));
        return fail(v, err, n, what);
    }
    }
}

static lw_val *get_result(lua_State *L, int idx, lw_val *v, char *err, size_t n, int depth)
{
    const lw_table *t = lua_touserdata(L, idx);
    if (lua_rawlen(L, idx) < sizeof *t || t->tag != LW_TAG_TABLE || t->closed)
        return fail(v, err, n, "a closed whirl.table");
    v->type = LW_VAL_RESULT;
    v->names = calloc((size_t)t->ncols + 1, sizeof *v->names);
    v->units = calloc((size_t)t->ncols + 1, sizeof *v->units);
    v->cols = calloc((size_t)t->ncols + 1, sizeof *v->cols);
    if (!v->names || !v->units || !v->cols) return fail(v, err, n, "out of memory");
    v->ncols = t->ncols, v->nrows = t->nrows;
    int oom = 0;
    for (int c = 0; c < t->ncols && !oom; c++) {
        v->names[c] = dup_or_null(t->names[c], &oom);
        v->units[c] = dup_or_null(t->units[c], &oom);
        v->cols[c] = malloc(((size_t)t->nrows + 1) * sizeof **v->cols);
        if (!v->cols[c]) oom = 1;
        if (!oom) memcpy(v->cols[c], t->cols[c], (size_t)t->nrows * sizeof **v->cols);
    }
    if (oom) return fail(v, err, n, "out of memory");
    lua_getiuservalue(L, idx, 1);
    if (lua_istable(L, -1)) {
        if (!(v->kv = calloc(2, sizeof *v->kv))) {
            lua_pop(L, 1);
            return fail(v, err, n, "out of memory");
        }
        v->kv[0] = get(L, lua_absindex(L, -1), err, n, depth + 1);
        v->n = v->kv[0] ? 1 : 0; /* kv[1] stays NULL */
        if (!v->kv[0] && err[0]) {
            lua_pop(L, 1);
            lw_val_free(v);
            return NULL;
        }
    }
    lua_pop(L, 1);
    return v;
}

lw_val *lw_val_get(lua_State *L, int idx, char *err, size_t errsize)
{
    return get(L, lua_absindex(L, idx), err, errsize, 0);
}

static void push_result(lua_State *L, const lw_val *v)
{
    lw_table *t = lw_table_push(L, v->ncols, v->nrows);
    for (int c = 0; c < v->ncols; c++) {
        if (v->names[c]) lw_table_name(t, c, v->names[c]);
        lw_table_unit(t, c, v->units[c]);
        memcpy(t->cols[c], v->cols[c], (size_t)v->nrows * sizeof **t->cols);
    }
    if (v->n > 0 && v->kv[0]) {
        lw_val_push(L, v->kv[0]);
        lua_setiuservalue(L, -2, 1);
    }
}

void lw_val_push(lua_State *L, const lw_val *v)
{
    luaL_checkstack(L, 4, "copying a value");
    if (!v) {
        lua_pushnil(L);
        return;
    }
    switch (v->type) {
    case LUA_TBOOLEAN: lua_pushboolean(L, v->b); return;
    case LUA_TNUMBER:
        if (v->isint)
            lua_pushinteger(L, v->i);
        else
            lua_pushnumber(L, v->d);
        return;
    case LUA_TSTRING: lua_pushlstring(L, v->s, v->len); return;
    case LW_VAL_RESULT: push_result(L, v); return;
    default:
        lua_createtable(L, 0, v->n);
        for (int k = 0; k < v->n; k++) {
            lw_val_push(L, v->kv[2 * k]);
            lw_val_push(L, v->kv[2 * k + 1]);
            lua_rawset(L, -3);
        }
    }
}
