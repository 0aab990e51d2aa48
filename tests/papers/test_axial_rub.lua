-- test_axial_rub.lua — the key numbers of paper 4 (axial rub of a
-- gas-bearing flexible rotor; docs/validation/axial-rub.md) on
-- models/papers/axial-rub/rotor.rotor (the paper's model: pitch off,
-- mu = 0.3), with a 20 us step (the scenario's 10 us halves the cost of
-- this check; the quantities below are quasi-static).
--   whirl script tests/papers/test_axial_rub.lua MODELS_DIR
-- Against hand values:
--  * the face force at 0.2 s is the preload 0.11 um on K = 5e9 N/m in
--    series with B1's axial film 1e11 N/m: 523.81 N, within 1e-5 (the
--    axial mode, about 1.5 kHz, follows the 0.14 s ramp quasi-statically:
--    its lag, ramp rate x czz / stiffness, is about 1e-7 of the force);
--  * the friction torque is mu r_m F with r_m = 2(R2^3-R1^3)/(3(R2^2-R1^2))
--    (eq. 1 with the pitch set to zero), within 1e-9;
--  * the speed lost in free spin is the torque's integral over the polar
--    inertia computed by hand from the geometry (shaft, thrust disk,
--    turbine), within 1e-4 (the trapezoidal integral of 20 us samples
--    and the twist's elastic part, measured 2e-5);
--  * the twist rate falls, z rises (the paper's description) and the
--    lateral offsets stay below 0.2 um (no pitch: no lateral friction).
-- And the diagnosis of mu = 0.3 with the pitch kept (`pitch on`): the
-- whirl takes off at the same time, within 1 ms, at steps 20 and 10 us.
local dir = assert(arg[1], "usage: MODELS_DIR")
local path = dir .. "/papers/axial-rub/rotor.rotor"
local m = whirl.load(path)
local fails = 0
local function close(what, v, ref, tol)
    local e = math.abs(v - ref) / math.abs(ref)
    local ok = e <= tol
    print(string.format("%-34s %.10g against %.10g (rel %.2g, tol %g) %s", what, v, ref, e, tol,
                        ok and "ok" or "FAIL"))
    if not ok then fails = fails + 1 end
end
local function yes(what, ok)
    print(string.format("%-34s %s", what, ok and "ok" or "FAIL"))
    if not ok then fails = fails + 1 end
end
local rec = {"R.TD", "B2"}
local r = m:transient{duration = 0.2, step = 2e-5, method = "newmark", record = rec, quiet = true}
local n, t = #r, r["t"]
local K, kb, R1, R2, mu = 5e9, 1e11, 0.025, 0.045, 0.3
local rm = 2 * (R2 ^ 3 - R1 ^ 3) / (3 * (R2 ^ 2 - R1 ^ 2))
local F = r["B2.fz"][n]
close("face force at 0.2 s [N]", F, K * kb / (K + kb) * 0.11e-6, 1e-5)
close("friction torque [N m]", -r["B2.torque"][n], mu * rm * F, 1e-9)
local ip = 7850 * math.pi / 32 * (0.698 * 0.048 ^ 4 + 0.008 * (0.09 ^ 4 - 0.048 ^ 4)) + 4.65e-5
local int = 0
for i = 2, n do int = int + 0.5 * (r["B2.torque"][i] + r["B2.torque"][i - 1]) * (t[i] - t[i - 1]) end
close("speed lost [rad/s]", -r["R.TD.twist_rate"][n], -int / ip, 1e-4)
yes("z rises after onset", r["R.TD.z"][n] > 0)
local function mean(col, t0, t1)
    local s, k = 0, 0
    for i = 1, n do if t[i] >= t0 and t[i] < t1 then s, k = s + r[col][i], k + 1 end end
    return s / k
end
yes("no lateral offset without pitch", math.abs(mean("R.TD.x", 0.19, 0.2) - mean("R.TD.x", 0.04, 0.05)) < 2e-7)
-- mu = 0.3 with the pitch: the take-off time at two steps
local text = io.open(path):read("a"):gsub("pitch off;", "pitch on;")
local tmp = os.tmpname()
local f = io.open(tmp, "w"); f:write(text); f:close()
local on = whirl.load(tmp)
os.remove(tmp)
local function onset(step)
    local rr = on:transient{duration = 0.07, step = step, method = "newmark", record = rec, quiet = true}
    for i = 1, #rr do
        if rr["t"][i] > 0.06 and math.abs(rr["R.TD.x"][i]) > 1e-5 then return rr["t"][i] end
    end
    return math.huge
end
local a, b = onset(2e-5), onset(1e-5)
print(string.format("pitch on, mu 0.3: onset %.5f s (20 us), %.5f s (10 us)", a, b))
yes("onset before 0.07 s, step-independent", a < 0.07 and math.abs(a - b) < 1e-3)
if fails > 0 then error(fails .. " checks failed") end
