-- test_args.lua — an analysis method given something other than an options
-- table refuses it, naming the method and what it got: m:modes(3000) used
-- to return the modes at the design speed, m:transient("abc") to run the
-- declared transient, both as if they had been asked for.
local here = arg[0]:match("^(.*/)") or "./"
local m = whirl.load(here .. "../../models/jeffcott_rub.rotor")
local cases = {
    {"modes", 3000, "m:modes: argument 2 (the options) must be a table, e.g. m:modes{speed = \"3000 rpm\"}, not number"},
    {"transient", "abc", "m:transient: argument 2 (the options) must be a table, e.g. m:transient{duration = \"0.5 s\", step = \"20 us\"}, not string \"abc\""},
    {"campbell", true, "m:campbell: argument 2 (the options) must be a table"},
    {"unbalance", "3000 rpm", "m:unbalance: argument 2 (the options) must be a table"},
    {"sweep", 1, "m:sweep: argument 2 (the options) must be a table"},
    {"spectrum", "x", "m:spectrum: argument 2 (the options) must be a table"},
}
local n = 0
for _, c in ipairs(cases) do
    local ok, msg = pcall(m[c[1]], m, c[2])
    assert(not ok and msg:find(c[3], 1, true), c[1] .. ": " .. tostring(msg))
    n = n + 1
end
-- an option of the wrong type or unit is refused naming the method, the
-- option and what it expects
local named = {
    {"campbell", {from = 0, to = "6000 rpm", step = "3000 N"}, "m:campbell: step: '3000 N' is not a speed (rpm, rad/s, Hz)"},
    {"modes", {speed = {}}, "m:modes: speed: give a number (rad/s) or a string with a unit"},
    {"modes", {modes = 0}, "m:modes: between 1 and 200, not 0"},
    {"transient", {duration = "0.01 kg", step = "20 us"}, "'duration' expects s but got kg"},
    {"transient", {duration = "0.01 s", step = "20 us", record = 5}, "'record' expects a place on a rotor"},
    {"sweep", {settle = "1 s"}, "m:sweep: sweep needs vary = PATH"},
    {"unbalance", {speeds = {"1000 N"}}, "m:unbalance: "},
}
for _, c in ipairs(named) do
    local ok, msg = pcall(m[c[1]], m, c[2])
    assert(not ok and msg:find(c[3], 1, true) and msg:find("m:" .. c[1] .. ": ", 1, true) == 1,
           c[1] .. ": " .. tostring(msg))
    n = n + 1
end
local ok, msg = pcall(whirl.load, 5)
assert(not ok and msg:find("whirl.load: ", 1, true) == 1, tostring(msg))
-- units as strings, as the docs give them: 0.01 s at 20 us is 501 rows
local r = m:transient{duration = "0.01 s", step = "20 us", record = {"JR.C"}}
assert(#r.t == 501 and math.abs(r.t[#r.t] - 0.01) < 1e-12, "transient with string units")
-- nothing, or a table, is still an answer: the modes at a speed given as a string with its unit
local modes = m:modes{speed = "0 rpm", modes = 2}
assert(math.abs(modes[1].freq_rad_s - 316.228 * math.sqrt(1 - 0.0316228 ^ 2)) < 1e-5 * 316.07)
-- a speed set as a plain number is SI (rad/s), like every plain number: the
-- model's own `vary JR.speed over 200 rad/s .. 500 rad/s` still checks, and
-- the modes equal those of the same speed written with its unit (a bare
-- number used to make the speed dimensionless, refusing the vary)
local plain = whirl.load(here .. "../../models/jeffcott_rub.rotor"):set("JR.speed", 300)
local unit = whirl.load(here .. "../../models/jeffcott_rub.rotor"):set("JR.speed", "300 rad/s")
local mp, mu = plain:modes{}, unit:modes{}
assert(#mp == #mu and #mp > 0, "modes after a plain-number speed")
for i = 1, #mp do assert(mp[i].freq_rad_s == mu[i].freq_rad_s, "mode " .. i) end
assert(plain:get("JR.speed") == 300, "JR.speed reads back 300 rad/s")
-- m:get names itself, like every method
local okg, msgg = pcall(plain.get, plain, "JR.nothing")
assert(not okg and msgg:find("m:get JR.nothing: ", 1, true) == 1, tostring(msgg))
print(string.format("argument checks: %d refusals and a table accepted", n))
