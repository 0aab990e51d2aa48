-- test_speed_spectrum.lua — `record R.S.speed;` in a spectrum: the steady
-- record keeps a station's spin speed as one signal (docs/results.md,
-- spectrum.csv), against a freely spinning rigid rotor's analytic speed:
--   * no torque: omega(t) = omega0 = 1000 rpm = 104.71975511965977 rad/s
--     at every kept sample, so its mean is omega0, its range 0 and its
--     fluctuation spectrum (mean removed) holds no line above round-off;
--   * a constant torque T = 0.04 N*m on Ip = J = 0.08 kg*m^2: the run-up
--     omega(t) = omega0 + T t / J at every kept sample's time t (0.5 rad/s
--     per second; test_speed_probe checks the transient's), so its range
--     over the kept record is T / J (t_last - t_first).
-- A balanced, centred rotor: no lateral motion couples into the spin.
-- Run as: whirl script tests/lua/test_speed_spectrum.lua OUTDIR.
local out = assert(arg[1], "usage: test_speed_spectrum.lua OUTDIR")
os.execute("mkdir -p '" .. out .. "'")
local function model(torque)
    local path = out .. "/spin" .. (torque and "_torque" or "") .. ".rotor"
    local f = assert(io.open(path, "w"))
    f:write([[
dofs lateral + torsion;
rigid JR {
    speed 1000 rpm;
    spin free;
    mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;
    station A at -100 mm; station B at 100 mm; station C at 0 mm;
}
bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }
bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }
]] .. (torque and ("force MOTOR at JR.C { torque " .. torque .. " N*m; }\n") or "") .. [[
analysis spectrum { settle 4 rev; keep 16 rev; steps_per_rev 64; record JR.C, JR.C.speed; }
]])
    f:close()
    return whirl.load(path)
end
local w0, J = 1000 * math.pi / 30, 0.08
local failures = 0
local function check(ok, what)
    if not ok then failures = failures + 1; io.stderr:write("FAILED: " .. what .. "\n") end
end

-- constant speed
local s = model(nil):spectrum{out = out .. "/const"}
check(s:unit("JR.C.speed") == "rad/s", "spectrum.csv's speed column is in rad/s")
local o = s.info.orbit
check(#o == 16 * 64, "the kept record: 16 x 64 samples")
local worst, top = 0, 0
for i = 1, #o do worst = math.max(worst, math.abs(o["JR.C.speed"][i] - w0)) end
for i = 1, #s.f_Hz do top = math.max(top, s["JR.C.speed"][i]) end
print(string.format("constant: speed %.17g rad/s (omega0 %.17g), worst |d| %.3g, largest line %.3g rad/s",
                    o["JR.C.speed"][1], w0, worst, top))
check(worst <= 1e-12 * w0, "a free rotor without torque keeps omega0")
check(top <= 1e-9 * w0, "its speed spectrum has a line above round-off")

-- constant torque: the run-up sampled at the record's times
local T = 0.04
s = model(T):spectrum{out = out .. "/torque"}
o = s.info.orbit
worst = 0
for i = 1, #o do
    local t = o.t[i]
    worst = math.max(worst, math.abs(o["JR.C.speed"][i] - (w0 + T * t / J)) / w0)
end
local range = o["JR.C.speed"][#o] - o["JR.C.speed"][1]
local hand = T / J * (o.t[#o] - o.t[1])
print(string.format("torque: speed %.10g rad/s at t = %.6g s (analytic %.10g); worst relative %.3g; range %.10g (hand %.10g)",
                    o["JR.C.speed"][#o], o.t[#o], w0 + T * o.t[#o] / J, worst, range, hand))
check(worst < 1e-8, "the kept speed is omega0 + T t / J")
check(math.abs(range / hand - 1) < 1e-6, "the range over the record is T / J times its span")
if failures > 0 then error(failures .. " failures") end
