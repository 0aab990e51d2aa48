-- A transient that diverges keeps its rows: r, err = m:transient{...}
-- (docs/lua.md), as one whose Newton iteration fails does
-- (test_failed_transient.lua).  models/jeffcott_rub.rotor with a 20 um
-- clearance and friction 0.6 at 2900 rpm: the unbalance orbit near the
-- critical speed closes the clearance, and dry friction drives backward whip, growing until
-- the orbit passes 100 x the clearance (2 mm), the Newmark core's divergence
-- bound (runtime/numerics/newmark_core.h, NMK_DIVERGE).  The rows kept are
-- one per step up to the failing one, equal bit for bit to those of a run
-- that ends before it, and the last of them is already far outside the
-- clearance (the growth is physical, not a numerical blow-up at one step).
--
--   whirl script test_diverged_transient.lua MODEL
local failures = 0
local function check(cond, what)
    if not cond then
        failures = failures + 1
        io.stderr:write("check failed: " .. what .. "\n")
    end
end

local m = whirl.load(arg[1]):set("clearance", "20 um"):set("R1.friction", 0.6)
local opts = {duration = 0.1, step = 2e-5, method = "newmark", record = {"JR.C", "R1"}, quiet = true}
local r, err = m:transient(opts)
check(r ~= nil and type(err) == "string", "a diverged transient returns its rows and the error")
local t_fail = tonumber((err or ""):match("^transient: the response diverges at t = ([%d.e-]+) s %(orbit 2 mm at element 'R1'"))
check(t_fail ~= nil, "the error says where and how far: " .. tostring(err))
t_fail = t_fail or 0.05
check(r.info.status == "failed" and r.info.error == err:gsub("^transient: ", ""), "info says failed, with the reason")
local n = math.floor(t_fail / 2e-5 + 0.5) -- rows at 0, h, ..., the step before the failing one
check(#r.t == n and math.abs(r.t[#r.t] - (n - 1) * 2e-5) < 1e-12, "the rows up to the failure: " .. #r.t)
local last = math.sqrt(r["JR.C.x"][#r.t] ^ 2 + r["JR.C.y"][#r.t] ^ 2)
check(last > 10 * 20e-6, "the last row kept is well past the clearance: " .. last)

opts.duration = (n - 1) * 2e-5
local ok = m:transient(opts)
check(ok.info.status == "completed" and #ok.t == #r.t, "the run that stops before it completes")
for _, c in ipairs({"JR.C.x", "JR.C.y", "JR.C.vx", "JR.C.vy", "R1.fn"}) do
    local same = true
    for i = 1, #r.t do same = same and r[c][i] == ok[c][i] end
    check(same, c .. ": the rows kept equal the completed run's")
end
print(string.format("test_diverged_transient.lua: %d failed", failures))
os.exit(failures == 0 and 0 or 1)
