-- The Lua module holds its analyses to max_memory as whirl run holds them
-- to --max-memory: the 20 004-DOF shaft's transient (about 36 MB) is
-- refused under 20 MB with the estimate, before anything is allocated.
local here = arg[0]:match("^(.*/)") or "./"
local m = whirl.load(here .. "long_shaft.rotor")
local ok, err = pcall(function() return m:transient{max_memory = "20MB"} end)
assert(not ok, "m:transient ran under a 20 MB limit")
assert(err:match("20004 DOFs") and err:match("needs about 36%.6 MB") and err:match("max_memory"),
       err)
ok, err = pcall(function() return m:modes{max_memory = 1e9} end)
assert(not ok and err:match("dense eigen%-solve"), tostring(err))
ok, err = pcall(function() return m:transient{max_memory = "lots"} end)
assert(not ok and err:match("max_memory: give a size"), tostring(err))
print("ok")
