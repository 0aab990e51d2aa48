/*
 * lw.h — the `whirl` Lua module, shared between its files:
 *
 *   lw_module.c    whirl.load, whirl.version, and running a script
 *   lw_model.c     a model object: set, get, info, text, run
 *   lw_analysis.c  analyses run into Lua values: modes, campbell, transient,
 *                  spectrum, waterfall, sweep, bifurcation, unbalance
 *   lw_table.c     results: tables of named columns, columns as arrays
 *
 * A script's model is its source text plus the values the script set on it;
 * every analysis compiles that text again through the same front end and
 * runtime the command line uses (docs/lua.md).
 */
#ifndef WHIRL_LW_H
#define WHIRL_LW_H

#include "compiler/front.h"
#include "compiler/names.h"

#include <lauxlib.h>
#include <lua.h>

enum { LW_MAX_SETS = 64 }; /* values set on one model */

#define LW_MODEL "whirl.model"
#define LW_TABLE "whirl.table"
#define LW_ARRAY "whirl.array"

typedef struct lw_model {
    char *path;
    char *text;
    size_t len;
    param_override *sets; /* names owned */
    int nsets;
} lw_model;

/* --- lw_module.c --- */
int luaopen_whirl(lua_State *L);
/* Run a script file with arguments (the global `arg`, as lua(1) does).
   Errors print with a traceback.  Returns an exit status. */
int lw_run_script(const char *path, int argc, char **argv);

/* --- lw_model.c --- */
void lw_model_register(lua_State *L);
/* whirl.load(path): read and check a model; raises its diagnostics. */
int lw_model_load(lua_State *L);
lw_model *lw_check_model(lua_State *L, int idx);
/* Compile the model with `extra` (analysis text, or NULL) appended.  On
   errors raises a Lua error holding the diagnostics.  Free with ir_free. */
ir_model *lw_compile(lua_State *L, const lw_model *m, const char *extra);
/* The model's text with `extra` appended (malloc'ed, *len), or NULL. */
char *lw_model_text(const lw_model *m, const char *extra, size_t *len);

/* The option max_memory of the options table at t (bytes, or a string with
   a unit: "200MB"); 0 (the default limit) when absent.  Raises on a bad one. */
double lw_opt_memory(lua_State *L, int t);
/* Raise "KIND: the model has N DOFs ... needs about ..." unless an analysis
   of this kind on ir fits max_memory of the options table at t
   (runtime/memory.h), with threads from the same table. */
void lw_memory_fits(lua_State *L, const ir_model *ir, ir_analysis_kind kind, int t);

/* --- lw_analysis.c --- */
void lw_analysis_register(lua_State *L); /* methods into the table on top */

/* --- lw_table.c --- */
typedef struct lw_table {
    int ncols;
    long nrows, cap;
    char **names;
    double **cols; /* ncols columns of cap values */
} lw_table;

void lw_table_register(lua_State *L);
/* Push a new table of ncols columns with room for nrows rows (nrows rows
   are counted as present; set t->nrows to grow from fewer).  Names are
   copied in with lw_table_name.  A Lua table for info is its uservalue. */
lw_table *lw_table_push(lua_State *L, int ncols, long nrows);
void lw_table_name(lw_table *t, int col, const char *name);
/* Set field `key` of the info table of the result at idx to the value on
   top of the stack (popped). */
void lw_table_set_info(lua_State *L, int idx, const char *key);
/* Push a table read from a CSV file; raises a Lua error on failure. */
lw_table *lw_table_read(lua_State *L, const char *path);

#endif
