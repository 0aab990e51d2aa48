-- test_map.lua — whirl.map(list, fn, {threads = N}) (docs/lua.md, "Many runs
-- at once"): results in input order on 1 and 3 workers, plain upvalues and
-- the whirl module carried to the workers, whirl tables carried back, the
-- first failing item (in input order) named, what cannot go to a worker
-- refused.  Run as: whirl script test_map.lua MODEL OUTDIR (models/jeffcott.rotor).
local model, out = assert(arg[1]), assert(arg[2], "usage: test_map.lua MODEL OUTDIR")
local failures = 0
local function check(cond, what)
    if not cond then
        failures = failures + 1
        io.stderr:write("check failed: " .. what .. "\n")
    end
end

-- 1. squares of 1..40, each item's own index and a copied upvalue
local list = {}
for i = 1, 40 do list[i] = {n = i, tag = "item" .. i} end
local offset = 1000
local function square(item, i)
    local s = 0
    for _ = 1, 2000 * (item.n % 7) do s = s + 1 end -- uneven work: workers finish out of order
    return {sq = item.n * item.n + offset, i = i, tag = item.tag, s = s, pi = math.pi}
end
for _, threads in ipairs({1, 3}) do
    local r = whirl.map(list, square, {threads = threads})
    check(#r == 40, threads .. " threads: 40 results, got " .. #r)
    local ok = true
    for i = 1, 40 do
        local v = r[i]
        if not (v.sq == i * i + 1000 and v.i == i and v.tag == "item" .. i and
                v.s == 2000 * (i % 7) and v.pi == math.pi) then ok = false end
    end
    check(ok, threads .. " threads: every result in input order")
end
check(math.type(whirl.map({5}, function(x) return x * 2 end)[1]) == "integer",
      "integers stay integers")

-- 2. the first item that raises, in input order, on any number of workers
for _, threads in ipairs({1, 2}) do
    local ok, err = pcall(whirl.map, list, function(item)
        if item.n == 9 or item.n == 23 then error("bad item " .. item.n) end
        return item.n
    end, {threads = threads})
    check(not ok and tostring(err):find("item 9: ", 1, true) and
          tostring(err):find("bad item 9", 1, true), threads .. " threads: item 9 named: " ..
          tostring(err))
end

-- 3. models in workers: the unbalance response of the Jeffcott rotor at three
-- unbalances, each its own out folder; the amplitudes are the script's own runs'
local speeds = {"3000 rpm"}
local masses = {"5 g*mm", "10 g*mm", "20 g*mm"}
local function amp(me, i)
    local m = whirl.load(model)
    m:set("me", me)
    return m:unbalance{speeds = speeds, record = "R.D", quiet = true,
                       out = out .. "/map-" .. i}
end
local par = whirl.map(masses, amp, {threads = 2})
for i, me in ipairs(masses) do
    local m = whirl.load(model)
    m:set("me", me)
    local own = m:unbalance{speeds = speeds, record = "R.D", quiet = true, out = out .. "/own-" .. i}
    check(par[i]["R.D.x_amp[R 1X]"][1] == own["R.D.x_amp[R 1X]"][1],
          "a worker's result table equals the script's own run, item " .. i)
    check(par[i].info.dir == out .. "/map-" .. i, "info copied: " ..
          tostring(par[i].info.dir))
end
-- 10 g*mm is twice 5: the response is linear in the unbalance
local a1, a2 = par[1]["R.D.x_amp[R 1X]"][1], par[2]["R.D.x_amp[R 1X]"][1]
check(math.abs(a2 / a1 - 2) < 1e-12, "linear in the unbalance: " .. a2 / a1)

-- 4. refused: a function upvalue, a function item, a C function, a bad thread count
local helper = function(x) return x end
local ok, err = pcall(whirl.map, {1}, function(x) return helper(x) end)
check(not ok and tostring(err):find("upvalue 'helper'", 1, true), "function upvalue: " .. tostring(err))
ok, err = pcall(whirl.map, {print}, function(x) return 1 end)
check(not ok and tostring(err):find("item 1 cannot go to a worker", 1, true), "function item: " .. tostring(err))
ok, err = pcall(whirl.map, {1}, print)
check(not ok and tostring(err):find("C function", 1, true), "C function: " .. tostring(err))
ok, err = pcall(whirl.map, {1}, function(x) return x end, {threads = 0})
check(not ok and tostring(err):find("threads", 1, true), "threads 0: " .. tostring(err))
ok, err = pcall(whirl.map, {1}, function(x) return function() end end)
check(not ok and tostring(err):find("cannot go back", 1, true), "function result: " .. tostring(err))
local cyc = {}
cyc.self = cyc
ok, err = pcall(whirl.map, {cyc}, function(x) return 1 end)
check(not ok and tostring(err):find("cycle", 1, true), "a cycle: " .. tostring(err))
check(#whirl.map({}, function(x) return x end) == 0, "an empty list")

if failures > 0 then error(failures .. " failures") end
print("whirl.map: order, errors, models and refusals checked")
