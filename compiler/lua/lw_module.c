/*
 * lw_module.c — the `whirl` Lua module and the script runner.
 *
 *   whirl.load(path)        a model (lw_model.c), checked; errors carry the
 *                           model's file:line:col diagnostics
 *   whirl.si("3000 rpm")    a quantity in SI units, and its unit
 *   whirl.read(path)        a CSV table of numbers (a results file) as a result
 *   whirl.version           the whirl version
 *   whirl.map, whirl.sample many runs at once (lw_map.h)
 *
 * `whirl script FILE.lua ARGS...` runs FILE with the module loaded (as the
 * global `whirl`, and for require "whirl"), the arguments in `arg` as the
 * lua command gives them; an error prints its message and a traceback.
 * With --sandbox, the libraries of lw_sandbox.c only.
 */
#include "compiler/lua/lw.h"
#include "compiler/lua/lw_map.h"

#include <lualib.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

static int whirl_si(lua_State *L)
{
    lw_enter(L, 1);
    const char *q = lw_string_arg(L, 1, "whirl.si", "argument 1 (the quantity)");
    double v;
    unit_dim d;
    if (!units_quantity(q, &v, &d)) return luaL_error(L, "cannot read '%s' as a quantity", q);
    char unit[48];
    lua_pushnumber(L, v);
    lua_pushstring(L, dim_is_none(d) && d.rad == 0 ? "" : dim_format(d, unit, sizeof unit));
    return 2;
}

static int whirl_read(lua_State *L)
{
    lw_enter(L, 1);
    const char *path = lw_string_arg(L, 1, "whirl.read", "argument 1 (the path)");
    struct stat st; /* a device or a pipe would be read without end */
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return luaL_error(L, "whirl.read: %s is not a regular file", path);
    lw_table_read(L, path);
    return 1;
}

static const luaL_Reg module_functions[] = {{"load", lw_model_load}, {"si", whirl_si},
                                            {"read", whirl_read},    {"map", lw_map},
                                            {"sample", lw_sample},   {NULL, NULL}};

int luaopen_whirl(lua_State *L)
{
    lw_table_register(L);
    lw_model_register(L);
    lua_createtable(L, 0, 4);
    lw_set_named_methods(L, module_functions, "whirl.");
    lua_pushstring(L, WHIRL_VERSION);
    lua_setfield(L, -2, "version");
    return 1;
}

/* Message handler: the error and where it came from. */
static int traceback(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) msg = lua_pushfstring(L, "(an error object of type %s)", luaL_typename(L, 1));
    luaL_traceback(L, L, msg, 1);
    return 1;
}

static void set_args(lua_State *L, const char *path, int argc, char **argv)
{
    lua_createtable(L, argc, 1);
    lua_pushstring(L, path);
    lua_rawseti(L, -2, 0);
    for (int i = 0; i < argc; i++) {
        lua_pushstring(L, argv[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setglobal(L, "arg");
}

int lw_run_script(const char *path, int argc, char **argv, int sandbox)
{
    lua_State *L = luaL_newstate();
    if (!L) {
        fprintf(stderr, "whirl script: cannot start Lua (out of memory)\n");
        return 3;
    }
    if (sandbox)
        lw_sandbox_open(L); /* lw_sandbox.c */
    else
        luaL_openlibs(L);
    luaL_requiref(L, "whirl", luaopen_whirl, 1);
    lua_pop(L, 1);
    set_args(L, path, argc, argv);
    lua_pushcfunction(L, traceback);
    int rc = luaL_loadfilex(L, path, sandbox ? "t" : NULL); /* sandboxed: no binary chunk */
    if (rc == LUA_OK) rc = lua_pcall(L, 0, 0, 1);
    int status = 0;
    if (rc != LUA_OK) {
        fflush(stdout);
        fprintf(stderr, "whirl script: %s\n", lua_tostring(L, -1));
        status = rc == LUA_ERRSYNTAX || rc == LUA_ERRFILE ? 2 : 3;
    }
    lua_close(L);
    return status;
}
