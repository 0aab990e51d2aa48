-- test_speed_waterfall.lua — `record R.S.speed;` in a waterfall: the speed
-- probe is one signal (`P.speed`, rad/s) of waterfall.csv, tracks.csv and
-- waterfall.json, against a closed form.
--
-- The rotor's speed law is a triangle wave: a speed table through
-- 940 rpm, 1060 rpm, 940 rpm, … every 0.05 s (period T = 0.1 s, amplitude
-- a = 60 rpm = 2π rad/s about 1000 rpm).  A rigid rotor with lateral DOFs
-- only: the probe is the law's speed exactly.  Its Fourier series has only
-- odd harmonics, of amplitude 8a/(π² k²).  Sampled N = T/dt = 1000 times a
-- period, each harmonic's discrete amplitude is that times
--     (kπ/N)² / sin²(kπ/N)
-- (the aliases of a sampled triangle, summed in closed form:
-- Σ_m 1/(k + mN)² = (π/N)²/sin²(kπ/N)).  Each 0.4 s segment holds four
-- whole periods and the segment mean is removed, so the Hann window's
-- corrected amplitude at 10 Hz and 30 Hz (bins 4 and 12 at 2.5 Hz) is that
-- value to round-off, and the even harmonic's bin at 20 Hz is empty: Hann
-- leaks into the neighbouring bins only.
-- Run as: whirl script tests/lua/test_speed_waterfall.lua OUTDIR.
local out = assert(arg[1], "usage: test_speed_waterfall.lua OUTDIR")
os.execute("mkdir -p '" .. out .. "'")
local pts = {}
for j = 0, 34 do
    pts[#pts + 1] = string.format("point %.2f s, %d rpm;", 0.05 * j, j % 2 == 0 and 940 or 1060)
end
local path = out .. "/triangle.rotor"
local f = assert(io.open(path, "w"))
f:write([[
rigid JR {
    speed table { ]] .. table.concat(pts, " ") .. [[ }
    mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;
    station A at -100 mm; station B at 100 mm; station C at 0 mm;
}
bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }
bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }
analysis waterfall { duration 1.6 s; step 100 us; segment 0.4 s; hop 0.4 s; fmax 40 Hz;
                     record JR.C, JR.C.speed; }
]])
f:close()

local failures = 0
local function check(ok, what)
    if not ok then failures = failures + 1; io.stderr:write("FAILED: " .. what .. "\n") end
end
local a, N = 60 * math.pi / 30, 1000
local function harmonic(k)
    local x = k * math.pi / N
    return 8 * a / (math.pi ^ 2 * k ^ 2) * x ^ 2 / math.sin(x) ^ 2
end

local tracks = whirl.load(path):waterfall{out = out .. "/wf"}
local s = tracks.info.spectra
check(s:unit("JR.C.speed") == "rad/s", "waterfall.csv's speed column is in rad/s")
check(tracks:unit("JR.C.speed@1X_JR") == "rad/s", "tracks.csv's speed track is in rad/s")
local seen = {[10] = 0, [20] = 0, [30] = 0}
local worst = 0
for i = 1, #s.f_Hz do
    local fz, v = s.f_Hz[i], s["JR.C.speed"][i]
    if math.abs(fz - 10) < 1e-9 or math.abs(fz - 30) < 1e-9 then
        local k = math.floor(fz / 10 + 0.5)
        worst = math.max(worst, math.abs(v / harmonic(k) - 1))
        seen[k * 10] = seen[k * 10] + 1
    elseif math.abs(fz - 20) < 1e-9 then
        check(v <= 1e-9 * a, string.format("20 Hz (even harmonic) holds %.3g rad/s", v))
        seen[20] = seen[20] + 1
    end
    check(s["JR.C.x"][i] == 0 and s["JR.C.y"][i] == 0, "a balanced, centred rotor stays put")
end
print(string.format("speed lines against 8a/(pi^2 k^2) (k pi/N)^2/sin^2(k pi/N): worst %.3g " ..
                    "(k = 1: %.16g rad/s)", worst, harmonic(1)))
check(seen[10] == 4 and seen[20] == 4 and seen[30] == 4, "four segments, each with 10, 20, 30 Hz")
check(worst <= 1e-9, "the triangle's 1st and 3rd harmonics")
local j = assert(io.open(out .. "/wf/waterfall.json")):read("a")
local big = j:match('"name": "JR.C.speed",%s*"largest_amplitude_rad_s": ([%d.e+-]+)')
check(big and math.abs(tonumber(big) / harmonic(1) - 1) <= 1e-9,
      "waterfall.json names the speed signal and its largest line in rad/s")
if failures > 0 then error(failures .. " check(s) failed") end
print("speed probe waterfall: ok")
