-- A script with an error of its own: the message and a traceback that
-- names the functions it went through (no tail calls, which Lua forgets).
local function inner(t)
    local v = t.missing.field
    return v
end
local function outer()
    local v = inner({})
    return v
end
outer()
