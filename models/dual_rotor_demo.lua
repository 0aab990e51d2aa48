-- The demo of `make demo`: the dual-rotor rig with a rub of the HP turbine
-- disk on its casing (dual_rotor_rub.rotor), a transient at the design
-- speeds and a short sweep of the LP speed, summarised.
--
--   whirl script models/dual_rotor_demo.lua
--
-- Results (CSV, NumPy, JSON): results/dual_rotor_rub/.

local here = arg[0]:match("^(.*/)") or "./"
local m = whirl.load(here .. "dual_rotor_rub.rotor")
local info = m:info()
print(string.format("model: %s, %d DOFs; LP at %.0f rpm, HP at %.0f rpm", info.path, info.dofs,
                    info.rotors[1].rpm, info.rotors[2].rpm))

-- the transient the model declares: 0.2 s from the static deflection
local tr = m:transient()
local function radius(name)
    local x, y, r = tr[name .. ".x"], tr[name .. ".y"], 0
    for i = 1, #x do r = math.max(r, math.sqrt(x[i] ^ 2 + y[i] ^ 2)) end
    return r
end
local fn, contact = tr["R1.fn"], 0
for i = 1, #fn do if fn[i] > 0 then contact = contact + 1 end end
print(string.format("\ntransient: %.2f s in %d %s steps (%.0f steps/s, %d Newton iterations)",
                    tr.info.t_end, tr.info.steps, tr.info.method, tr.info.steps_per_s,
                    tr.info.newton_iterations))
for _, d in ipairs({"LP.LPC", "LP.LPT", "HP.HPC", "HP.HPT"}) do
    print(string.format("  %-7s largest orbit radius %7.1f um", d, radius(d) * 1e6))
end
print(string.format("  rub R1: in contact %.0f %% of the time, largest normal force %.1f N",
                    100 * contact / #fn, fn:max()))
tr:write("results/dual_rotor_rub/demo-transient.csv")

-- the sweep the model declares: LP speed 7000 .. 9000 rpm, HP following
local sw = m:sweep{vary = "LP.speed", from = "7000 rpm", to = "9000 rpm", by = "500 rpm",
                   settle = 60, keep = 16, steps_per_rev = 256, revolutions = "LP",
                   measure = {"rms(LP.LPT)", "rms(HP.HPT)", "maxforce(R1)", "poincare(HP.HPT)"},
                   quiet = true}
local kinds = {[0] = "quasi-periodic", [-1] = "chaotic", [-2] = "undetermined"}
print(string.format("\nsweep of LP.speed: %d points on %d threads in %.1f s", sw.info.points,
                    sw.info.threads, sw.info.wall_s))
print("   LP rpm   rms LPT (um)   rms HPT (um)   max rub force (N)   HPT motion")
local v = sw["LP.speed"]
for i = 1, #sw do
    local p = sw["poincare(HP.HPT).period"][i]
    print(string.format("  %7.0f     %8.1f       %8.1f          %8.1f        %s", v[i] * 30 / math.pi,
                        sw["rms(LP.LPT)"][i] * 1e6, sw["rms(HP.HPT)"][i] * 1e6,
                        sw["maxforce(R1)"][i], p > 0 and ("period-" .. p) or kinds[p]))
end
print("\nresults: results/dual_rotor_rub/ (transient in demo-transient.csv, sweep/)")
