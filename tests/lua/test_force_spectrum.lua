-- test_force_spectrum.lua — the spectrum of a recorded force, not only of a
-- station: a bearing's f_x on a linear Jeffcott rotor.
--
-- models/jeffcott_rub.rotor with its rub opened to 1 mm (never touched: the
-- orbit is about 0.1 mm) is a rigid 10 kg rotor translating on two bearings
-- k = 5e5 N/m, c = 100 N s/m (unbalance at the centre of mass, symmetric
-- bearings: no tilt, x_A = x_C).  At Ω = 2900 rpm = 303.687 rad/s, by hand:
--   |X| = U Ω² / |2k − mΩ² + i 2cΩ|, U = 2e-4 kg m
--       = 18.4451 / |77740.6 + 60737.4 i| = 18.4451 / 98653.4 = 186.97 um
--   (the model's comment calls the mode sqrt(2k/m) = 316 rad/s, 3 %),
--   |F_BA| = |k + i cΩ| |X| = 500921.1 N/m × |X| = 93.66 N.
-- The flat-top window reads a line within 0.11 %; Newmark's period error,
-- (ω h)²/12 = 2.2e-4 at 128 steps a revolution, moves a response this near
-- the mode (|1 − r²| = 0.078 against 2ζr = 0.058) by 0.34 %, at 512 steps
-- by 0.02 %: the test asks 0.2 % of the closed forms at 512 steps, and the
-- ratio of the force's and the displacement's 1X lines (window, settling
-- and period error cancel) within 1e-4 of |k + i cΩ|.
local here = arg[0]:match("^(.*/)") or "./"
local out = arg[1] or "force-spectrum"
local m = whirl.load(here .. "../../models/jeffcott_rub.rotor")
m:set("clearance", "1 mm")
local s = m:spectrum{settle = 300, keep = 64, steps_per_rev = 512, record = {"JR.C", "BA", "R1"},
                     out = out}
local k, c, mass, U = 5e5, 100, 10, 2e-4
local W = 2900 * math.pi / 30
local X = U * W ^ 2 / math.sqrt((2 * k - mass * W ^ 2) ^ 2 + (2 * c * W) ^ 2)
local kc = math.sqrt(k ^ 2 + (c * W) ^ 2)
-- the 1X bin: order 1 of JR
local at
for i = 1, #s.order_JR do
    if math.abs(s.order_JR[i] - 1) < 1e-9 then at = i end
end
assert(at, "no bin at order 1")
local x1, f1 = s["JR.C.x"][at], s["BA.fx"][at]
print(string.format("1X: |X| %.6g um (hand %.6g), |F_BA| %.6g N (hand %.6g), ratio %.7g (|k+icW| %.7g)",
                    x1 * 1e6, X * 1e6, f1, kc * X, f1 / x1, kc))
assert(math.abs(x1 / X - 1) < 2e-3, "displacement line")
assert(math.abs(f1 / (kc * X) - 1) < 2e-3, "bearing force line")
assert(math.abs((f1 / x1) / kc - 1) < 1e-4, "force / displacement")
-- the rub never touches: its force spectrum is zero
assert(s["R1.fx"]:max() == 0, "the open rub has a force")
-- the units of the columns: forces in N
assert(s:unit("BA.fx") == "N" and s:unit("JR.C.x") == "m")
print("bearing force spectrum: the 1X line is |k + i c W| times the orbit's")
