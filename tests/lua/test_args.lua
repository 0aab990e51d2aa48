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
-- nothing, or a table, is still an answer: the modes at a speed given as a string with its unit
local modes = m:modes{speed = "0 rpm", modes = 2}
assert(math.abs(modes[1].freq_rad_s - 316.228 * math.sqrt(1 - 0.0316228 ^ 2)) < 1e-5 * 316.07)
print(string.format("argument checks: %d refusals and a table accepted", n))
