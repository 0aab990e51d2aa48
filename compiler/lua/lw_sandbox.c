/*
 * lw_sandbox.c — the libraries of `whirl script --sandbox` (docs/lua.md,
 * "Scripts from elsewhere"): Lua's base, string, table, math, utf8 and
 * coroutine libraries, without what reaches the machine beyond whirl:
 *
 *   no io, os, package (so no package.loadlib, no C modules), debug;
 *   no dofile, loadfile; load reads text chunks only (a binary chunk can
 *   break the VM's invariants); require gives the whirl module alone.
 *
 * The whirl module itself keeps its files: models read, results written.
 */
#include "compiler/lua/lw.h"

#include <lualib.h>
#include <string.h>

/* load(chunk [, name [, mode [, env]]]) with mode forced to text. */
static int text_load(lua_State *L)
{
    int n = lua_gettop(L);
    lua_settop(L, 4); /* name, mode, env: nil when absent */
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_pushvalue(L, 1);
    lua_pushvalue(L, 2);
    lua_pushliteral(L, "t");
    if (n >= 4) lua_pushvalue(L, 4); /* an env given (even nil) is the chunk's _ENV */
    lua_call(L, n >= 4 ? 4 : 3, LUA_MULTRET);
    return lua_gettop(L) - 4;
}

static int whirl_only_require(lua_State *L)
{
    const char *name = luaL_checkstring(L, 1);
    if (strcmp(name, "whirl") != 0)
        return luaL_error(L,
                          "require '%s': a script run with --sandbox can require only 'whirl' "
                          "(no package library, no C modules)",
                          name);
    lua_getfield(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    lua_getfield(L, -1, "whirl");
    return 1;
}

void lw_sandbox_open(lua_State *L)
{
    static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},
                                    {LUA_TABLIBNAME, luaopen_table},
                                    {LUA_STRLIBNAME, luaopen_string},
                                    {LUA_MATHLIBNAME, luaopen_math},
                                    {LUA_UTF8LIBNAME, luaopen_utf8},
                                    {LUA_COLIBNAME, luaopen_coroutine},
                                    {NULL, NULL}};
    for (const luaL_Reg *l = libs; l->func; l++) {
        luaL_requiref(L, l->name, l->func, 1);
        lua_pop(L, 1);
    }
    lua_pushnil(L);
    lua_setglobal(L, "dofile");
    lua_pushnil(L);
    lua_setglobal(L, "loadfile");
    lua_getglobal(L, "load");
    lua_pushcclosure(L, text_load, 1);
    lua_setglobal(L, "load");
    lua_pushcfunction(L, whirl_only_require);
    lua_setglobal(L, "require");
}
