/*
 * lw_map.h — many runs at once from a script (docs/lua.md, "Many runs at
 * once"):
 *
 *   lw_copy.c    plain values (nil, booleans, numbers, strings, tables of
 *                them, whirl.table results) copied out of one Lua state
 *                and into another
 *   lw_pool.c    the workers: threads, each with its own Lua state running
 *                a script's function on items in turn
 *   lw_map.c     whirl.map(list, fn, {threads = N})
 *   lw_sample.c  whirl.sample{...}: Monte Carlo over named fields
 *
 * A Lua state is not safe to share between threads, so nothing of the
 * script's state is touched by a worker: the function travels as its
 * bytecode (lua_dump) with copies of its upvalues, the items and results
 * as lw_val trees, copied in and out by the script's thread alone.
 */
#ifndef WHIRL_LW_MAP_H
#define WHIRL_LW_MAP_H

#include <lua.h>
#include <stddef.h>

typedef struct lw_val lw_val;

/* Copy the value at idx out of L (raw access, no metamethods run).  NULL
   with a message in err for what cannot be copied (a function, a
   userdata other than a whirl.table, a table with a metatable, nesting
   deeper than 64: a cycle), or out of memory; *err is "" for nil, which
   is a NULL lw_val too. */
lw_val *lw_val_get(lua_State *L, int idx, char *err, size_t errsize);
/* Push a copy of v (NULL: nil) onto L; raises out of memory. */
void lw_val_push(lua_State *L, const lw_val *v);
void lw_val_free(lw_val *v);

/* How a worker calls the function on item i (0-based), with the item
   pushed: map calls fn(item, i + 1); sample calls fn(m, x, i + 1), m a
   fresh copy of the worker's model with x's fields set. */
typedef enum { LW_POOL_MAP, LW_POOL_SAMPLE } lw_pool_mode;

typedef struct lw_pool {
    lw_pool_mode mode;
    int threads;
    int nitems;
    lw_val **items;   /* nitems, copied in */
    lw_val **results; /* nitems, filled: the function's first result */
    char **errors;    /* nitems, filled where the function raised */
    /* the function (from lw_pool_function) */
    char *code;
    size_t codelen;
    int nupv;
    lw_val **upv;      /* its upvalues' values, or: */
    int *upv_kind;     /* LW_UPV_VALUE, LW_UPV_GLOBALS (_ENV), LW_UPV_WHIRL */
    int sandbox;       /* the script has no os/io/package.loadlib: neither do workers */
    const char *model; /* sample: the model's path */
    int nfields;
    const char *const *fields; /* sample: field paths, set from x in this order */
} lw_pool;

enum { LW_UPV_VALUE, LW_UPV_GLOBALS, LW_UPV_WHIRL };
enum { LW_MAX_THREADS = 256 };

/* Fill p's function from the Lua function at idx of L (raises with fn's
   name when it cannot go to a worker). */
void lw_pool_function(lua_State *L, int idx, lw_pool *p, const char *fn);
/* Run every item on p->threads workers (items taken in input order), p's
   results and errors filled; 0, or −1 when a worker could not start (out
   of memory, a thread), with a message. */
int lw_pool_run(lw_pool *p, char *err, size_t errsize);
/* The pool's own memory freed (items, results, errors, function). */
void lw_pool_free(lw_pool *p);
/* The lowest item that raised, or −1. */
int lw_pool_failed(const lw_pool *p);
/* The threads option of the options table at t: default the processors
   online, [1, LW_MAX_THREADS], never more than n. */
int lw_pool_threads(lua_State *L, int t, int n, const char *fn);

/* A pool of nitems items, owned by a userdata pushed on the stack. */
lw_pool *lw_pool_push(lua_State *L, int nitems, const char *fn);
/* lw_pool_run, raising "FN: item I: message" for the first item that
   raised (in input order), or the workers' failure. */
void lw_pool_go(lua_State *L, lw_pool *p, const char *fn);

/* whirl.map and whirl.sample */
int lw_map(lua_State *L);
int lw_sample(lua_State *L);

#endif
