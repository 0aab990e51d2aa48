-- test_lifetime.lua — objects closed by __gc or __close, wrong receivers,
-- forged objects and callbacks that raise: each is a Lua error that names
-- the function, never a crash (docs/lua.md, "Objects and their lifetime").
--
--   whirl script tests/lua/test_lifetime.lua MODEL

local path = assert(arg[1], "usage: test_lifetime.lua MODEL")
local failures, checks = 0, 0

local function check(cond, what)
    checks = checks + 1
    if not cond then
        failures = failures + 1
        io.stderr:write("check failed: " .. what .. "\n")
    end
end

-- f(...) must raise an error whose message holds every one of `parts`
local function raises(parts, f, ...)
    local ok, msg = pcall(f, ...)
    local good = not ok and type(msg) == "string"
    for _, p in ipairs(parts) do good = good and msg:find(p, 1, true) ~= nil end
    check(good, table.concat(parts, " + ") .. ": got " .. tostring(ok) .. ", " .. tostring(msg))
end

-- a model closed by an explicit __gc: every method refuses, naming itself
local m = whirl.load(path)
local gc = getmetatable(m).__gc
gc(m)
gc(m) -- twice: nothing more happens
for _, name in ipairs{"set", "get", "info", "copy", "text", "run", "modes", "campbell",
                      "transient", "spectrum", "waterfall", "sweep", "bifurcation", "unbalance"} do
    raises({"m:" .. name .. ":", "closed"}, m[name], m, "clearance", "0.1 mm")
end
check(tostring(m) == "whirl model (closed)", "tostring of a closed model: " .. tostring(m))
getmetatable(m).__close(m) -- __close after __gc: nothing

-- __close, through a to-be-closed variable; the result outlives the model
local r
do
    local c <close> = whirl.load(path)
    r = c:transient{quiet = true}
    check(#r == 41, "transient of 2 ms / 50 us: 41 rows, got " .. #r)
end
local t, x, rows = r.t, r["JR.C.x"], r.rows
check(t[41] == t:max(), "an array before its result is closed")
getmetatable(r).__close(r)
getmetatable(r).__gc(r)
raises({"r:rows:", "closed"}, rows, r) -- a method taken before
raises({"r.t:", "closed"}, function() return r.t end)
raises({"#r:", "closed"}, function() return #r end)
raises({"a[i]:", "closed"}, function() return t[1] end)
raises({"a.max:", "closed"}, function() return x:max() end)
raises({"#a:", "closed"}, function() return #x end)
check(tostring(r) == "whirl result (closed)", "tostring of a closed result")
check(tostring(t) == "whirl array (its result was closed)", "tostring of an array of one")

-- an array keeps its result alive: collecting everything else is harmless
local m2 = whirl.load(path)
local a = m2:transient{quiet = true}.t
m2 = nil
collectgarbage("collect")
check(#a == 41 and a[41] > 0.00199, "an array alone keeps its result")

-- methods called on the wrong thing
local m3 = whirl.load(path)
local r3 = m3:campbell()
raises({"m:run:", "self (argument 1) must be a whirl.model, not number"}, m3.run, 42)
raises({"m:info:", "must be a whirl.model, not whirl.table"}, m3.info, r3)
raises({"r:rows:", "must be a whirl.table, not whirl.model"}, r3.rows, m3)
raises({"a:min:", "must be a whirl.array, not whirl.table"}, r3.speed_rpm.min, r3)
raises({"model __gc/__close:", "must be a whirl.model, not no value"}, getmetatable(m3).__gc)
raises({"result __gc/__close:", "must be a whirl.table, not whirl.model"}, getmetatable(r3).__gc, m3)
-- a block given the metatable of another type
local forged = debug.setmetatable(io.stdout, nil) and io.stdout -- any full userdata
local file_mt = getmetatable(io.stderr)
debug.setmetatable(forged, getmetatable(m3))
raises({"m:info:", "not a whirl.model (it only has the metatable of one)"}, m3.info, forged)
raises({"model __gc/__close:", "only has the metatable"}, getmetatable(m3).__gc, forged)
debug.setmetatable(forged, file_mt)
-- an array whose result was taken away
local a3 = r3.speed_rpm
local amax = a3.max
local saved = debug.getuservalue(a3, 1)
debug.setuservalue(a3, 42, 1)
raises({"a:max:", "lost its result"}, amax, a3)
debug.setuservalue(a3, saved, 1)
check(math.abs(a3:max() - 3000) < 1e-9, "the array back with its result")

-- arguments: missing ones are nil, and each error names its method
raises({"m:set: argument 3 (the value) must be a string, not nil"}, m3.set, m3, "clearance")
raises({"m:get: argument 2 (the path) must be a string, not table"}, m3.get, m3, {})
raises({"r:row: argument 2 (the row) must be a whole number, not 1.5"}, r3.row, r3, 1.5)
raises({"r:row: row out of range (9; the rows are 1 .. 4)"}, r3.row, r3, 9)
raises({"whirl.load: argument 1 (the path) must be a string, not nil"}, whirl.load)

-- numbers out of range are errors, not undefined conversions
raises({"modes: between 1 and 200, not 1099511627776"}, m3.modes, m3, {modes = 2 ^ 40})
raises({"speed:", "not a finite speed"}, m3.modes, m3, {speed = 0 / 0})
raises({"campbell:", "at most 10001"}, m3.campbell, m3, {from = 0, to = 1e300, step = 1e-300, modes = 1})
raises({"to:", "not a finite speed"}, m3.campbell, m3, {from = 0, to = 1 / 0, step = 1, modes = 1})
raises({"m:run:", "threads must be between"}, m3.run, m3, "modes", {threads = 2 ^ 40})
raises({"m:run:", "the analysis number must be between"}, m3.run, m3, 2 ^ 62)
raises({"option 'duration':", "not a finite number"}, m3.transient, m3, {duration = 0 / 0})
raises({"items are numbers or strings, not lists"}, m3.transient, m3, {record = {{"JR.C"}}})
local selfish = {}
selfish[1] = selfish
raises({"items are numbers or strings, not lists"}, m3.transient, m3, {record = selfish})

-- resources: refused with the numbers, before anything is allocated or read
-- 1000 s / 1 us + 1 rows of t, JR.C (4) and R1 (2): 7 columns of 8 bytes
raises({"1000000002 rows and 7 columns would take 56.0 GB", "more than the 4 GB"}, m3.transient, m3,
       {duration = 1e3, step = 1e-6, quiet = true})
raises({"whirl.read: /dev/zero is not a regular file"}, whirl.read, "/dev/zero")

-- callbacks: an options table's metamethods never run inside a method
local ran = false
local opts = setmetatable({duration = 1e-3, step = 1e-4, quiet = true},
                          {__index = function() ran = true; error("raised in __index") end})
check(#m3:transient(opts) == 11 and not ran, "an options table is read raw: __index never runs")
local list = setmetatable({}, {__len = function() ran = true; return math.maxinteger end})
raises({"'record' needs a value"}, m3.spectrum, m3, {record = list, settle = 2, keep = 2, steps_per_rev = 16,
                                             out = "o/list"})
check(not ran, "a list is read raw: __len never runs")
-- a finalizer that closes the model while a method runs: the collector is
-- held until the method returns, so the model is closed after it
for _ = 1, 50 do
    setmetatable({}, {__gc = function() gc(m3); error("raised in a finalizer") end})
end
pcall(function()
    for _ = 1, 20 do m3:set("clearance", "0.1 mm"):info() end
end)
collectgarbage("collect")
raises({"m:info:", "closed"}, m3.info, m3)

-- an error that ends a coroutine leaves the collector running
local co = coroutine.create(function() return whirl.load(path):set("nosuch", 1) end)
check(not coroutine.resume(co) and collectgarbage("isrunning"),
      "the collector runs again after a method raised inside a coroutine")

print(string.format("%d checks, %d failed", checks, failures))
if failures > 0 then os.exit(1) end
