-- test_plot.lua — r:plot(): a result's folder drawn as `whirl plot` draws it.
-- Run as: whirl script tests/lua/test_plot.lua OUTDIR (skips without gnuplot).
local out = assert(arg[1], "usage: test_plot.lua OUTDIR")
if not os.execute("command -v gnuplot >/dev/null 2>&1") then
    print("gnuplot is not installed: skipped")
    return
end
local here = arg[0]:match("^(.*/)") or "./"
local m = whirl.load(here .. "../plot/plot_rotor.rotor")
local r = m:unbalance{out = out .. "/ub", quiet = true}
local page = r:plot{what = "bode,polar", format = "svg"}
assert(page == out .. "/ub/report.html", "r:plot returns the report's path, not " .. tostring(page))
for _, f in ipairs({"/ub/plots/bode.svg", "/ub/plots/polar.svg", "/ub/report.html"}) do
    local h = io.open(out .. f, "r")
    assert(h, "r:plot did not write " .. f)
    h:close()
end
assert(r:plot{report = false} == out .. "/ub", "without the report r:plot returns the folder")
local ok, msg = pcall(r.plot, r, {format = "gif"})
assert(not ok and msg:find("r:plot: format must be \"png\", \"svg\" or \"pdf\"", 1, true), msg)
ok, msg = pcall(r.plot, r, {what = "nyquist"})
assert(not ok and msg:find("unknown figure 'nyquist'", 1, true), msg)
local tr = m:transient{duration = 0.005, step = 5e-5, record = {"JR.C"}, quiet = true}
ok, msg = pcall(tr.plot, tr)
assert(not ok and msg:find("r:plot: this result has no results folder", 1, true), msg)
print("r:plot: 8 checks passed")
