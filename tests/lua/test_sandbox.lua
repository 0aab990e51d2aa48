-- `whirl script --sandbox` (docs/lua.md, "Scripts from elsewhere"): each
-- library and function that reaches the machine beyond whirl is absent, and
-- a model still loads and runs.  The model's translational mode is checked
-- against its closed form: a rigid 10 kg rotor on two bearings of 5e5 N/m
-- and 100 N·s/m each, its centre of gravity midway, so at rest that mode is
-- a mass on 1e6 N/m and 200 N·s/m: ω_n = √(1e6/10) = 316.228 rad/s,
-- ζ = 200 / (2 √(1e6 · 10)) = 0.0316228.
--
--   whirl script --sandbox test_sandbox.lua MODEL
local failures = 0
local function check(cond, what)
    if not cond then
        failures = failures + 1
        print("check failed: " .. what)
    end
end

for _, name in ipairs({"io", "os", "package", "debug", "dofile", "loadfile"}) do
    check(_G[name] == nil, name .. " is absent")
end
check(string and table and math and utf8 and coroutine, "the pure libraries are there")

-- require: whirl only; no C module, no Lua module from package.path
check(require("whirl") == whirl, "require 'whirl' gives the module")
local ok, err = pcall(require, "lpeg")
check(not ok and err:find("can require only 'whirl'", 1, true), "require of a C module: " .. tostring(err))

-- load: text chunks only
local f = load("return 6 * 7")
check(f and f() == 42, "load of text runs")
local env = {x = 5}
check(load("return x", "chunk", "t", env)() == 5, "load with an env")
check(load("return x", "chunk", "bt", nil) ~= nil, "an env of nil is kept as given")
local bin = string.dump(function() return 1 end)
local g, lerr = load(bin, "binary", "b")
check(g == nil and lerr:find("attempt to load a binary chunk", 1, true),
      "load of a binary chunk is refused, whatever mode is asked: " .. tostring(lerr))

-- a model run
local m = whirl.load(arg[1]):set("clearance", "1 m")
local modes = m:modes{speed = 0, modes = 4}
local tr = modes[1] -- the mode nearest the closed form (the conical one is elsewhere)
for _, md in ipairs(modes) do
    if math.abs(md.wn_rad_s - 316.228) < math.abs(tr.wn_rad_s - 316.228) then tr = md end
end
check(math.abs(tr.wn_rad_s / math.sqrt(1e5) - 1) < 1e-9, "the translational mode: " .. tr.wn_rad_s)
check(math.abs(tr.zeta / (200 / (2 * math.sqrt(1e7))) - 1) < 1e-9, "its damping ratio: " .. tr.zeta)
local r = m:transient{duration = 0.01, step = 1e-4, record = "JR.C", quiet = true}
check(#r.t == 101 and r.info.status == "completed", "a transient runs: " .. #r.t .. " rows")

print(string.format("test_sandbox.lua: %d failed", failures))
if failures > 0 then error("test_sandbox.lua failed") end
