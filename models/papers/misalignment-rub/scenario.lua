-- Paper 1 reproduced: misalignment + rub-impact of a power-turbine rotor
-- (../shared/papers/misalignment-rub-impact-power-turbine-rotor.txt; the
-- model and its reconstruction: rotor.rotor beside this script; the
-- report: docs/validation/misalignment-rub.md).
--
--   whirl script models/papers/misalignment-rub/scenario.lua [OUT] [THREADS]
--
-- OUT (default results/papers/misalignment-rub) receives one folder per
-- step; THREADS (default 2) the sweeps' threads.  It prints, beside the
-- paper's numbers:
--   1. the first critical speed, free and with the rub spring engaged all
--      round (the paper's 499 and 770 rad/s, sec. 3.1);
--   2. the amplitude-speed curves with and without rub, their peaks;
--   3. the motion classes over 100..2000 rad/s against the paper's Table 2
--      story (period-1, quasi-periodic windows, 1726..1832 rad/s);
--   4. the spectra at the paper's speeds (400, 640, 1100, 1650, 1785
--      rad/s, Figs. 6-10): 1X, 2X (the misalignment's), strongest line;
--   5. the bifurcation over the misalignment angle at 600 rad/s (Fig. 14);
--   6. the critical speed against the rub stiffness (1.3, 1.5, 1.8, 2e7
--      N/m, Figs. 20-22) and against the clearance (0.09, 0.10, 0.12 mm,
--      Figs. 28-30).
-- `whirl plot OUT/<step>` draws each folder's figures.

local here = arg[0]:match("^(.*/)") or "./"
local out = arg[1] or "results/papers/misalignment-rub"
local threads = tonumber(arg[2] or "2")
local m = whirl.load(here .. "rotor.rotor")

local function sweep(mm, dir, from, to, by)
    return mm:sweep{
        vary = "PT.speed", from = from, to = to, by = by,
        settle = 150, keep = 64, steps_per_rev = 128,
        measure = {"rms(PT.DISK)", "pp(PT.DISK)", "maxforce(R)", "poincare(PT.DISK)"},
        out = out .. "/" .. dir, threads = threads, quiet = true,
    }
end

local function peak(r)
    local w, a = r["PT.speed"], r["rms(PT.DISK)"]
    local best = 1
    for i = 1, #r do
        if a[i] == a[i] and a[i] > a[best] then best = i end
    end
    return w[best], a[best]
end

local names = {[0] = "quasi-periodic", [-1] = "chaotic", [-2] = "undetermined"}
local function class(p)
    if p ~= p or p < -2 then return "failed" end
    return p > 0 and string.format("period-%d", p) or names[p]
end

-- 1. critical speeds: free, and with the rub's stiffness as a linear spring
local function critical(mm)
    local cb = mm:campbell{from = 0, to = 1000, step = 100, modes = 4}
    for _, c in ipairs(cb.info.critical) do
        if c.whirl == "forward" then return c.speed_rpm * math.pi / 30 end
    end
end
local w_free = critical(m)
local engaged = whirl.load(here .. "rotor.rotor"):set("CD.k", "2e7 N/m")
local w_engaged = critical(engaged)
print("1. first critical speed (forward, 1X)")
print(string.format("   free rotor            %7.1f rad/s   paper 499 rad/s", w_free))
print(string.format("   rub spring engaged    %7.1f rad/s   paper 770 rad/s (with rub)", w_engaged))

-- 2. amplitude-speed curves with and without rub
local t0 = os.clock()
local rub = sweep(m, "sweep_rub", 100, 2000, 10)
local free = sweep(m:copy():set("clearance", "10 mm"), "sweep_free", 100, 1000, 10)
local fine = sweep(m, "sweep_rub_peak", 700, 760, 2)
local wf, af = peak(free)
local wr, ar = peak(fine)
print("2. amplitude-speed curves (RMS orbit of the disk)")
print(string.format("   without rub: peak %6.1f um at %5.0f rad/s", af * 1e6, wf))
print(string.format("   with rub:    peak %6.1f um at %5.0f rad/s  (%+.0f %%; paper 499 -> 770, +54 %%)",
                    ar * 1e6, wr, (wr / wf - 1) * 100))

-- 3. motion classes over speed: contiguous ranges
print("3. motion classes with rub (whirl's Poincare classification)")
local w, per, force = rub["PT.speed"], rub["poincare(PT.DISK).period"], rub["maxforce(R)"]
local i = 1
while i <= #rub do
    local j = i
    while j < #rub and class(per[j + 1]) == class(per[i]) and
          (force[j + 1] > 0) == (force[i] > 0) do j = j + 1 end
    print(string.format("   %5.0f .. %5.0f rad/s  %-15s %s", w[i], w[j], class(per[i]),
                        force[i] > 0 and "rubbing" or "no contact"))
    i = j + 1
end

-- 4. spectra at the paper's speeds
print("4. spectra of the disk's x (amplitudes in um; paper Figs. 6-10)")
print("   speed   1X        2X        strongest line")
for _, speed in ipairs({400, 640, 1100, 1650, 1785}) do
    local s = m:copy():set("PT.speed", speed .. " rad/s"):spectrum{
        settle = 300, keep = 64, steps_per_rev = 128, record = "PT.DISK",
        out = string.format("%s/spectrum_%d", out, speed), quiet = true}
    local function at(order)
        local o, a, best = s["order_PT"], s["PT.DISK.x"], 1
        for k = 1, #s do
            if math.abs(o[k] - order) < math.abs(o[best] - order) then best = k end
        end
        return a[best]
    end
    local top = s.info.lines["PT.DISK.x"][1]
    print(string.format("   %5d   %8.3f  %8.4f  %.3fX %8.3f", speed, at(1) * 1e6, at(2) * 1e6,
                        (top.freq_hz or top[1]) * 2 * math.pi / speed, (top.amplitude or top[2]) * 1e6))
end

-- 5. bifurcation over the misalignment angle at 600 rad/s
local b = m:copy():set("PT.speed", "600 rad/s"):bifurcation{
    vary = "alpha", from = "1 deg", to = "16 deg", by = "1 deg",
    settle = 300, keep = 64, steps_per_rev = 128,
    measure = {"rms(PT.DISK)", "maxforce(R)", "poincare(PT.DISK)"},
    out = out .. "/bifurcation_alpha", threads = threads, quiet = true}
print("5. motion against the misalignment angle at 600 rad/s (paper Fig. 14)")
local line = {}
for k = 1, #b do
    line[#line + 1] = string.format("%.0f:%s", b["alpha"][k] * 180 / math.pi,
                                    class(b["poincare(PT.DISK).period"][k]))
end
print("   " .. table.concat(line, " "))

-- 6. critical speed against rub stiffness and clearance
print("6. speed of the largest orbit with rub (paper Figs. 20-22, 28-30)")
for _, k in ipairs({1.3e7, 1.5e7, 1.8e7, 2e7}) do
    local r = sweep(m:copy():set("kr", k), string.format("sweep_k%.1fe7", k / 1e7), 500, 900, 5)
    local wk, ak = peak(r)
    print(string.format("   K = %.1fe7 N/m: %5.0f rad/s, %6.1f um", k / 1e7, wk, ak * 1e6))
end
for _, c in ipairs({0.09, 0.10, 0.12}) do
    local r = sweep(m:copy():set("clearance", c .. " mm"), string.format("sweep_c%.2f", c), 500, 900, 5)
    local wc, ac = peak(r)
    print(string.format("   clearance %.2f mm: %5.0f rad/s, %6.1f um", c, wc, ac * 1e6))
end
print(string.format("results: %s (CPU %.1f s in this script)", out, os.clock() - t0))
