-- How the rub clearance shapes the steady motion of the Jeffcott rotor at
-- 2900 rpm, just below its critical speed (3020 rpm).
--
--   whirl script models/clearance_sweep.lua [SPEED_RPM]
--
-- For clearances from 40 um to 200 um: the RMS orbit (eq. 18 of the
-- synchronous-impact paper), the largest contact force and the motion's
-- class from the once-per-revolution Poincaré points.  Wide clearances do
-- not engage (the free orbit is 187 um RMS here); narrower ones stiffen
-- the rotor and turn the motion quasi-periodic.  Results: results/clearance/.

local here = arg[0]:match("^(.*/)") or "./" -- the models lie beside this script
local rpm = tonumber(arg[1] or "2900")
local m = whirl.load(here .. "jeffcott_rub.rotor")
m:set("JR.speed", rpm .. " rpm")

local r = m:sweep{
    vary = "R1.clearance", from = 40e-6, to = 200e-6, by = 10e-6,
    settle = 200, keep = 64, steps_per_rev = 128,
    measure = {"rms(JR.C)", "maxforce(R1)", "poincare(JR.C)"},
    out = "results/clearance",
}

local names = {[0] = "quasi-periodic", [-1] = "chaotic", [-2] = "undetermined"}
print(string.format("JR at %g rpm, %d clearances on %d threads in %.2f s", rpm,
                    r.info.points, r.info.threads, r.info.wall_s))
print("  clearance (um)   rms (um)   max contact force (N)   motion")
local c, rms, force, period = r["R1.clearance"], r["rms(JR.C)"], r["maxforce(R1)"],
                              r["poincare(JR.C).period"]
for i = 1, #r do
    local p = period[i]
    local motion = p > 0 and string.format("period-%d", p) or names[p]
    print(string.format("  %10.0f     %9.2f   %14.1f          %s", c[i] * 1e6, rms[i] * 1e6,
                        force[i], motion))
end
print(string.format("motion: %d periodic, %d quasi-periodic, %d chaotic", r.info.classes.periodic,
                    r.info.classes.quasi_periodic, r.info.classes.chaotic))
print("tables: " .. r.info.dir .. "/sweep.csv, poincare.csv")
