-- test_misalignment_rub.lua — the key numbers of paper 1 (misalignment +
-- rub-impact of a power-turbine rotor; docs/validation/misalignment-rub.md)
-- on the reconstructed rotor models/papers/misalignment-rub/rotor.rotor.
--   whirl script tests/papers/test_misalignment_rub.lua MODELS_DIR OUTDIR
-- Checks, against the paper's published values (sec. 3.1):
--  * the free first critical speed is the paper's 499 rad/s within 0.5 %:
--    the reconstruction fixed md from it with the undamped one-mass
--    estimate and tuned it once at 1 % damping (499.2 rad/s); the damping
--    the paper's stable rub needs moves the damped crossing by < 0.2 %.
--  * with the rub spring engaged all round (a 2e7 N/m spring at the disk)
--    the critical is the paper's 770 rad/s within 0.5 %: a prediction of
--    the full model (disk tilt, support masses, offset disk) from the
--    one-mass relation (770/499)^2 = (k + K)/k used to size it.
--  * the nonlinear sweep's peak with rub (a reduced sweep, 700..760 rad/s
--    by 10, the scenario's settling) lies between +40 % of the free
--    critical and the engaged critical: a hardening contact's backbone
--    never passes sqrt((k + K)/m), and the paper's rise is +54 %; whirl's
--    full sweep finds +45 % (the scenario prints it).
local dir, out = assert(arg[1], "usage: MODELS_DIR OUTDIR"), assert(arg[2])
local m = whirl.load(dir .. "/papers/misalignment-rub/rotor.rotor")
local function critical(mm)
    local cb = mm:campbell{from = 0, to = 1000, step = 100, modes = 4}
    for _, c in ipairs(cb.info.critical) do
        if c.whirl == "forward" then return c.speed_rpm * math.pi / 30 end
    end
end
local fails = 0
local function check(what, v, lo, hi)
    local ok = v >= lo and v <= hi
    print(string.format("%-40s %10.3f in [%g, %g]  %s", what, v, lo, hi, ok and "ok" or "FAIL"))
    if not ok then fails = fails + 1 end
end
local w0 = critical(m)
check("free critical [rad/s]", w0, 499 * 0.995, 499 * 1.005)
local we = critical(whirl.load(dir .. "/papers/misalignment-rub/rotor.rotor"):set("CD.k", "2e7 N/m"))
check("engaged critical [rad/s]", we, 770 * 0.995, 770 * 1.005)
local r = m:sweep{vary = "PT.speed", from = 700, to = 760, by = 10, settle = 150, keep = 64,
                  steps_per_rev = 128, measure = {"rms(PT.DISK)", "maxforce(R)"},
                  out = out, threads = 1, quiet = true}
local best = 1
for i = 1, #r do
    if r["rms(PT.DISK)"][i] > r["rms(PT.DISK)"][best] then best = i end
end
check("peak with rub [rad/s]", r["PT.speed"][best], 1.40 * w0, we)
check("contact force at the peak [N]", r["maxforce(R)"][best], 1, 1e9)
if fails > 0 then error(fails .. " checks failed") end
