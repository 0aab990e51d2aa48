-- fuzz_api.lua — random call sequences on the whirl Lua API: no script may
-- crash the process (docs/lua.md, "Objects and their lifetime").
--
-- A fixed-seed generator (a 64-bit LCG, so the sequence is the same on
-- every machine; finalizers and call outcomes draw no numbers from it)
-- picks, step after step, one of:
--   * a method, metamethod or module function, called under pcall on a
--     random receiver (a model, a result, an array, a closed one, or a
--     number, string, table, function ...) with 0 to 3 random arguments:
--     numbers (NaN, ±inf, ±1e308, maxinteger), strings, option tables good
--     and bad, option tables whose __index raises or closes an object,
--     lists that hold themselves, other objects;
--   * __gc or __close called explicitly on a random object, once or twice;
--   * a finalizer planted that closes a random object and raises, when the
--     collector runs it in the middle of a later call;
--   * a field read (r.t, r["JR.C.x"], a[3], a.name) that may add an array;
--   * a collector step, or a full collection.
-- Some calls run in a coroutine. Every call must return or raise a Lua
-- error, and leave the collector running. A method called on an object
-- that was closed must raise an error that names the method and says it was
-- closed. Any crash fails the test (and under ASan/UBSan, any memory error).
--
--   whirl script tests/lua/fuzz_api.lua MODEL [STEPS] [SEED]
-- Run from an empty folder: analyses without `out` write results/ there,
-- and random paths are relative, so nothing is written outside it.

local source = assert(arg[1], "usage: fuzz_api.lua MODEL [STEPS] [SEED]")
local steps = math.tointeger(tonumber(arg[2] or "2500"))
local state = math.tointeger(tonumber(arg[3] or "1"))

-- the model is copied here twice: the copy the fuzz loads is named by no
-- random string; the other one may be written over by r:write and loaded
local function copy(to)
    local f = assert(io.open(source, "rb"))
    local text = f:read("a")
    f:close()
    f = assert(io.open(to, "wb"))
    f:write(text)
    f:close()
end
local model_path = "fuzz-model.rotor"
copy(model_path)
copy("spare.rotor")

local function rnd(n) -- 1 .. n; integer arithmetic wraps in Lua 5.4
    state = state * 6364136223846793005 + 1442695040888963407
    return (state >> 33) % n + 1
end
local function pick(list) return list[rnd(#list)] end

-- objects: everything the script holds, and what was closed
local pool, closed, result_of = {}, setmetatable({}, {__mode = "k"}), setmetatable({}, {__mode = "k"})
local slot = 0
local function add(x) -- round robin: what a call returned draws no random numbers
    if #pool < 24 then
        pool[#pool + 1] = x
    else
        slot = slot % #pool + 1
        pool[slot] = x
    end
end
local function is_closed(x)
    return closed[x] or (result_of[x] ~= nil and closed[result_of[x]])
end

local base = whirl.load(model_path)
add(base)
add(base:copy())
local r0 = base:transient{quiet = true}
add(r0)
add(r0.t)
result_of[r0.t] = r0

-- the functions to call, by the type they belong to
local mt = {model = getmetatable(base), table = getmetatable(r0), array = getmetatable(r0.t)}
local methods = {}
for name, f in pairs(mt.model.__index) do methods[#methods + 1] = {"model", "m:" .. name, f} end
for _, name in ipairs{"columns", "rows", "row", "write"} do
    methods[#methods + 1] = {"table", "r:" .. name, r0[name]}
end
for _, name in ipairs{"min", "max", "mean", "rms", "argmax", "totable", "write"} do
    methods[#methods + 1] = {"array", "a:" .. name, r0.t[name]}
end
for kind, m in pairs(mt) do
    for _, name in ipairs{"__index", "__len", "__tostring", "__newindex"} do
        if m[name] then methods[#methods + 1] = {kind .. " meta", name, m[name]} end
    end
end
methods[#methods + 1] = {"module", "whirl.load", whirl.load}
methods[#methods + 1] = {"module", "whirl.si", whirl.si}
methods[#methods + 1] = {"module", "whirl.read", whirl.read}
table.sort(methods, function(a, b) return a[2] < b[2] end) -- pairs order is not fixed

local numbers = {0, 1, -1, 2, 3, 0.5, 1e-3, 2e-3, 5e-5, 1e-4, 100, 200, 300, 1000, 0 / 0, 1 / 0,
                 -1 / 0, 1e308, -1e308, 1e300, 1e-300, math.maxinteger, math.mininteger, 2 ^ 53}
local strings = {"clearance", "R1.clearance", "JR.speed", "BA.k", "JR.C", "R1", "t", "JR.C.x",
                 "3000 rpm", "0.1 mm", "1 ms", "50 us", "", "nosuch", "x.csv", "sub/y.npy",
                 "transient", "modes", "sweep", "spectrum", "nan", "1e999 m", ("x"):rep(300),
                 "a.b.c.d.e", "JR.", ".", "..", "R1.clearance.x", "clearance = 1;", "spare.rotor"}
local keys = {"speed", "modes", "reference", "from", "to", "step", "by", "duration", "method",
              "record", "every", "out", "threads", "resume", "quiet", "settle", "keep",
              "steps_per_rev", "vary", "measure", "segment", "hop", "window", "fmax", "max_memory",
              "bogus", 1}
local values = {
    speed = {0, 300, "3000 rpm", "1 m", 0 / 0, 1e300, -300},
    modes = {1, 2, 0, 500, 2 ^ 40, 1.5, "2"},
    reference = {"JR", "nosuch", 3},
    from = {0, 200, "1000 rpm", -1, 0 / 0, 1 / 0, 1e-300},
    to = {300, 3000, "3000 rpm", 0, 0 / 0, 1e300},
    step = {5e-5, 1e-4, 100, "50 us", 0, -1, 0 / 0, 1e300},
    by = {100, 50, 0, -100, 0 / 0, 1e300, 1e-300},
    duration = {1e-3, 2e-3, "2 ms", 0, -1, 0 / 0, 1 / 0, 1e300},
    method = {"newmark", "rk4", "dp54", "bogus"},
    record = {"JR.C", {"JR.C", "R1"}, {}, "nosuch", {"JR.C", {"R1"}}},
    every = {1, 2, 0, -1, 1e300},
    out = {"o/a", "o/b", "o/c"},
    threads = {1, 2, 0, -5, 2 ^ 40, 1.5},
    resume = {true, false},
    quiet = {true, false},
    settle = {2, 0, -1, 0 / 0, 1e300},
    keep = {2, 1, 0, 1e300},
    steps_per_rev = {16, 8, 0, -3, 1e300},
    vary = {"JR.speed", "clearance", "nosuch", 3},
    measure = {{"rms(JR.C)"}, "pp(JR.C)", "bogus(JR.C)"},
    segment = {1e-3, 0, -1},
    hop = {5e-4, 0},
    window = {"hann", "flattop", "bogus"},
    fmax = {1000, 0, -1},
    max_memory = {"200MB", 1e9, 1, 0, -1, 0 / 0, 1 / 0, "bogus"},
    bogus = {1},
    [1] = {1},
}

local selfish = {} -- a list that holds itself
selfish[1] = selfish

local function close(x, gc) -- by __gc, else by __close
    local m = getmetatable(x)
    if type(m) == "table" and (m.__gc or m.__close) then
        local f = gc and m.__gc or m.__close
        if f and pcall(f, x) and (m == mt.model or m == mt.table) then closed[x] = true end
    end
end
local function close_random() close(pool[rnd(#pool)], rnd(2) == 1) end

local function options()
    local o = {}
    for _ = 1, rnd(4) - 1 do
        local k = pick(keys)
        o[k] = pick(values[k])
    end
    if rnd(4) == 1 then o.quiet = true end
    if rnd(3) == 1 then o.out = pick(values.out) end
    local kind = rnd(12)
    if kind == 1 then
        setmetatable(o, {__index = function(_, k) error("options __index raised for " .. tostring(k)) end})
    elseif kind == 2 then
        local victim, gc = pool[rnd(#pool)], rnd(2) == 1
        setmetatable(o, {__index = function() close(victim, gc) return 1e-3 end,
                         __pairs = function() error("__pairs raised") end})
    elseif kind == 3 then
        o.record = setmetatable({}, {__len = function() return math.maxinteger end,
                                     __index = function() return "JR.C" end})
    elseif kind == 4 then
        o.record = selfish
    end
    return o
end

local function argument()
    local k = rnd(10)
    if k <= 3 then return pick(numbers) end
    if k <= 5 then return pick(strings) end
    if k <= 7 then return options() end
    if k == 8 then return pool[rnd(#pool)] end
    if k == 9 then return pick{print, true, false, coroutine.create(print), io.stdout} end
    return nil
end

-- arguments that a working call takes, for half the calls of these methods
local good = {
    ["m:set"] = function() return pick{"clearance", "R1.clearance"}, pick{"0.12 mm", 2e-4} end,
    ["m:get"] = function() return pick{"clearance", "R1.clearance", "JR.speed"} end,
    ["m:modes"] = function() return pick{{modes = 2}, {speed = "1000 rpm", modes = 1}} end,
    ["m:campbell"] = function() return {from = 0, to = 300, step = 100, modes = 2} end,
    ["m:transient"] = function() return {duration = 1e-3, step = 1e-4, quiet = true} end,
    ["m:run"] = function() return pick{"modes", "transient", 1}, {quiet = true, out = "o/run"} end,
    ["r:row"] = function() return pick{1, 2} end,
    ["r:write"] = function() return pick{"w/r.csv", "w/r.npy"} end,
    ["a:write"] = function() return pick{"w/a.csv", "w/a.npy"} end,
    ["whirl.si"] = function() return pick{"3000 rpm", "0.1 mm"} end,
}

-- a receiver of the method's own type, most of the time
local function receiver(kind)
    if rnd(5) == 1 then return argument() end
    if mt[kind] then
        local own = {}
        for _, x in ipairs(pool) do
            if getmetatable(x) == mt[kind] then own[#own + 1] = x end
        end
        if #own > 0 then return own[rnd(#own)] end
    end
    return pool[rnd(#pool)]
end

-- the victim is drawn now: when the collector runs the finalizer depends on
-- the build, but the random sequence does not
local function plant_finalizer()
    local victim, gc = pool[rnd(#pool)], rnd(2) == 1
    setmetatable({}, {__gc = function()
        close(victim, gc)
        error("raised in a finalizer")
    end})
end

local stats = {calls = 0, ok = 0, closed_refused = 0, closes = 0}
local ok_by = {}

local function expect_closed_error(what, ok, msg)
    if not ok then
        if type(msg) ~= "string" or not msg:find(what, 1, true) or not msg:find("closed", 1, true) then
            error(string.format("step %d: %s on a closed object raised %q, not an error that "
                                .. "names %s and says it was closed", stats.calls, what, tostring(msg), what))
        end
        stats.closed_refused = stats.closed_refused + 1
    else
        error(string.format("step %d: %s ran on a closed object", stats.calls, what))
    end
end

local function call_method()
    local entry = pick(methods)
    local kind, name, f = entry[1], entry[2], entry[3]
    local self = kind == "module" and (good[name] and good[name]() or argument()) or receiver(kind)
    local args, n = {}, rnd(4) - 1
    for i = 1, n do args[i] = argument() end
    if good[name] and kind ~= "module" and rnd(2) == 1 then
        args = {good[name]()}
        n = #args
    end
    stats.calls = stats.calls + 1
    local was_closed = is_closed(self) -- a finalizer may close it from now on
    local ok, res
    if rnd(8) == 1 then -- in a coroutine, which an error ends
        local co = coroutine.create(function(...) return f(...) end)
        ok, res = coroutine.resume(co, self, table.unpack(args, 1, n))
    else
        ok, res = pcall(f, self, table.unpack(args, 1, n))
    end
    if ok then
        stats.ok = stats.ok + 1
        ok_by[name] = (ok_by[name] or 0) + 1
        if type(res) == "userdata" then
            add(res)
            if getmetatable(res) == mt.array and getmetatable(self) == mt.table then
                result_of[res] = self
            end
        end
    end
    local own = getmetatable(self) == mt[kind] and kind ~= "module"
    if own and was_closed then expect_closed_error(name:match("[%w_]+$"), ok, res) end
end

local function read_field()
    local x = pool[rnd(#pool)]
    local k = pick{"t", "JR.C.x", "R1.fn", "info", "name", "rows", 1, 3, 0, -1, 1e300, 0 / 0, "nosuch",
                   true}
    stats.calls = stats.calls + 1
    local was_closed = is_closed(x)
    local ok, v = pcall(function() return x[k] end)
    if ok then
        stats.ok = stats.ok + 1
        ok_by["field"] = (ok_by["field"] or 0) + 1
        if getmetatable(v) == mt.array then
            add(v)
            result_of[v] = x
        end
    end
    if was_closed and (getmetatable(x) == mt.table or getmetatable(x) == mt.array) then
        local str = type(k) == "string"
        local name = getmetatable(x) == mt.table and (str and "r." .. k or "r[...]")
                     or (str and "a." .. k or "a[i]")
        expect_closed_error(name, ok, v)
    end
    pcall(function() return #x end)
    local _ = tostring(x)
end

for _ = 1, steps do
    local a = rnd(100)
    if a <= 60 then
        call_method()
    elseif a <= 75 then
        read_field()
    elseif a <= 79 then
        stats.closes = stats.closes + 1
        close_random()
    elseif a <= 84 then
        plant_finalizer()
    elseif a <= 94 then
        local ok, m = pcall(pick{whirl.load, base.copy}, rnd(2) == 1 and model_path or base)
        if ok then add(m) end
    elseif a <= 97 then
        collectgarbage("step")
    else
        collectgarbage("collect")
    end
    -- no method leaves the collector stopped, however it ended
    if not collectgarbage("isrunning") then error("the collector was left stopped") end
end
collectgarbage("collect")

local names = {}
for k in pairs(ok_by) do names[#names + 1] = k end
table.sort(names)
local parts = {}
for _, k in ipairs(names) do parts[#parts + 1] = k .. " " .. ok_by[k] end
print(string.format("fuzz: %d calls, %d returned, %d raised; %d on closed objects refused; %d closes",
                    stats.calls, stats.ok, stats.calls - stats.ok, stats.closed_refused, stats.closes))
print("returned: " .. table.concat(parts, ", "))
-- the sequence must reach the methods' working paths, not only their errors
assert(stats.ok > stats.calls // 10, "too few calls returned: the generator tests only errors")
assert(stats.closed_refused > 20, "too few calls on closed objects")
for _, want in ipairs{"m:transient", "m:modes", "m:set", "field", "r:", "a:"} do
    local n = 0
    for k, c in pairs(ok_by) do n = n + ((k == want or k:sub(1, 2) == want) and c or 0) end
    assert(n > 0, want .. " never returned: the generator misses it")
end
