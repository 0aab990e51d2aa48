/*
 * lua_host.c — a plain Lua 5.4 host (no whirl linked in) that loads the
 * whirl module with require, as a standalone `lua5.4` would:
 *
 *   lua_host CPATH_DIR MODEL VERSION
 *
 * The rigid Jeffcott rotor of models/jeffcott_rub.rotor (m = 10 kg on two
 * bearings of k = 5e5 N/m, c = 100 N·s/m) has, at rest,
 *   ω_n = sqrt(2k/m) = 316.228 rad/s, ζ = 2c / (2 sqrt(2k m)) = 0.0316228,
 *   damped frequency ω_n sqrt(1 − ζ²) = 316.070 rad/s;
 * the module must give it, and report the version the build was made with.
 */
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
#include <stdio.h>

static const char chunk[] =
    "local dir, model, version = ...\n"
    "package.path = ''\n"
    "package.cpath = dir .. '/?.so'\n"
    "local whirl = require 'whirl'\n"
    "assert(whirl.version == version, 'whirl.version is ' .. tostring(whirl.version))\n"
    "assert(package.searchpath('whirl', package.cpath), 'whirl.so not found in ' .. dir)\n"
    "local m = whirl.load(model)\n"
    "local modes = m:modes{speed = 0, modes = 2}\n"
    "local want = 316.228 * math.sqrt(1 - 0.0316228 ^ 2)\n"
    "local got = modes[1].freq_rad_s\n"
    "assert(math.abs(got - want) <= 1e-5 * want,\n"
    "       string.format('first damped frequency %.9g rad/s, expected %.9g', got, want))\n"
    "assert(math.abs(modes[1].zeta - 0.0316228) <= 1e-5 * 0.0316228, 'damping ratio')\n"
    "print(string.format('require \"whirl\" from %s: %.6f rad/s', dir, got))\n";

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: lua_host CPATH_DIR MODEL VERSION\n");
        return 2;
    }
    lua_State *L = luaL_newstate();
    if (!L) return 1;
    luaL_openlibs(L);
    int rc = luaL_loadstring(L, chunk);
    if (rc == LUA_OK) {
        for (int i = 1; i <= 3; i++) lua_pushstring(L, argv[i]);
        rc = lua_pcall(L, 3, 0, 0);
    }
    if (rc != LUA_OK) fprintf(stderr, "lua_host: %s\n", lua_tostring(L, -1));
    lua_close(L);
    return rc == LUA_OK ? 0 : 1;
}
