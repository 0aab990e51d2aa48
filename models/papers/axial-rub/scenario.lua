-- Paper 4 reproduced: full-annular axial rub of a gas-bearing flexible
-- rotor (Hao et al. 2021; ../shared/papers/axial-rub-gas-bearing-flexible-
-- rotor.txt; the model: rotor.rotor beside this script; the report:
-- docs/validation/axial-rub.md).
--
--   whirl script models/papers/axial-rub/scenario.lua [OUT]
--
-- It prints, beside the paper's description and hand values:
--   1. the transient after onset (the paper's model: pitch off, mu = 0.3):
--      the face force, the friction torque, the speed lost in free spin,
--      the axial shift and the lateral offsets at 0.2 s;
--   2. the 0 Hz lines of z, x and y (spectra of 0.1 .. 0.2 s);
--   3. why mu = 0.3 diverges when the pitch is kept (whirl's default): the
--      onset of the growing whirl at two steps and with a dissipative
--      Newmark, its whirl direction, and the friction where it starts;
--   4. the trends with the rub stiffness K and the final h2.
-- OUT (default results/papers/axial-rub) gets the transient of step 1
-- (transient/) and its spectrum (spectrum/), for `whirl plot`.

local here = arg[0]:match("^(.*/)") or "./"
local out = arg[1] or "results/papers/axial-rub"
local text = io.open(here .. "rotor.rotor"):read("a")
local m = whirl.load(here .. "rotor.rotor")

local function last(r, col) return r[col][#r] end
local function mean(r, col, t0, t1)
    local s, n, t = 0, 0, r["t"]
    for i = 1, #r do
        if t[i] >= t0 and t[i] < t1 then s, n = s + r[col][i], n + 1 end
    end
    return s / n
end

-- 1. the transient of the paper's model
local rec = {"R.TD", "B2"}
local r = m:transient{duration = 0.2, step = 1e-5, method = "newmark", record = rec, quiet = true}
local R1, R2, mu, K, kb = 0.025, 0.045, 0.3, 5e9, 1e11
local rm = 2 * (R2 ^ 3 - R1 ^ 3) / (3 * (R2 ^ 2 - R1 ^ 2))
local fz, torque = last(r, "B2.fz"), last(r, "B2.torque")
local dw = last(r, "R.TD.twist_rate")
-- the speed lost: the integral of the recorded torque over the polar inertia
-- the rotor's polar inertia by hand: the 48 mm shaft (698 mm), the thrust
-- disk (90/48 mm, 8 mm) and the turbine (Table 2)
local rho = 7850
local ip = rho * math.pi / 32 * (0.698 * 0.048 ^ 4 + 0.008 * (0.09 ^ 4 - 0.048 ^ 4)) + 4.65e-5
local int, t, tq = 0, r["t"], r["B2.torque"]
for i = 2, #r do int = int + 0.5 * (tq[i] + tq[i - 1]) * (t[i] - t[i - 1]) end
print("1. after onset (0.06 s), at 0.2 s: the paper's model (pitch off, mu = 0.3)")
print(string.format("   face force        %8.2f N    K kB/(K + kB) x 0.11 um = %.2f N (paper: K x 0.11 um = 550 N)",
                    fz, K * kb / (K + kb) * 0.11e-6))
print(string.format("   friction torque   %8.4f N m  mu r_m F = %.4f N m (r_m = %.2f mm)", -torque,
                    mu * rm * fz, rm * 1e3))
print(string.format("   speed lost        %8.2f rad/s (%.0f rpm) in free spin; -integral(T dt)/Ip = %.2f rad/s (Ip = %.4g kg m^2)",
                    -dw, -dw * 30 / math.pi, -int / ip, ip))
print(string.format("   rate at 0.2 s     %8.0f rpm/s (the experiment's serious rub: 6804 rpm/s)",
                    (r["R.TD.twist_rate"][#r] - r["R.TD.twist_rate"][#r - 100]) /
                    (t[#r] - t[#r - 100]) * 30 / math.pi))
print(string.format("   z                 %+8.2f nm (paper: z increases almost linearly)", last(r, "R.TD.z") * 1e9))
print(string.format("   x, y offsets      %+8.3f, %+8.3f um over 0.19-0.2 s against 0.04-0.05 s",
                    (mean(r, "R.TD.x", 0.19, 0.2) - mean(r, "R.TD.x", 0.04, 0.05)) * 1e6,
                    (mean(r, "R.TD.y", 0.19, 0.2) - mean(r, "R.TD.y", 0.04, 0.05)) * 1e6))

-- the model with its text changed (a word the paths cannot set)
local function variant(from, to)
    local name = os.tmpname()
    local f = io.open(name, "w")
    f:write((text:gsub(from, to)))
    f:close()
    local v = whirl.load(name)
    os.remove(name)
    return v
end

-- 2. the 0 Hz lines: the mean shift (the 0 Hz line of a spectrum over whole
--    revolutions) of 0.15-0.2 s against 0.04-0.05 s
local function shifts(rr, label)
    local d = {}
    for _, c in ipairs({"R.TD.x", "R.TD.y", "R.TD.z"}) do
        d[#d + 1] = string.format("%s %+8.3f um", c:sub(-1),
                                  (mean(rr, c, 0.15, 0.2) - mean(rr, c, 0.04, 0.05)) * 1e6)
    end
    print("   " .. label .. table.concat(d, "  "))
end
print("2. 0 Hz shifts after onset (paper: x to +, y to -, z up; 0 Hz in all three)")
shifts(r, "pitch off, mu 0.3:  ")
local on = variant("pitch off;", "pitch on;")
local r05 = on:copy():set("mu", 0.05):transient{duration = 0.2, step = 1e-5, method = "newmark",
                                                record = rec, quiet = true}
shifts(r05, "pitch on,  mu 0.05: ")

-- 3. mu = 0.3 with the pitch kept: when the whirl takes off, and how
local function onset(rr)
    local x, y, t = rr["R.TD.x"], rr["R.TD.y"], rr["t"]
    for i = 1, #rr do
        if t[i] > 0.06 and math.abs(x[i]) > 1e-5 then return t[i], i end
    end
end
local function whirl_hz(rr, i1)
    -- the mean rate of the orbit's angle over the 2 ms before it leaves 10 um
    local x, y, t = rr["R.TD.x"], rr["R.TD.y"], rr["t"]
    local i0 = i1
    while i0 > 1 and t[i0] > t[i1] - 2e-3 do i0 = i0 - 1 end
    local mx, my = 0, 0
    for i = i0, i1 do mx, my = mx + x[i], my + y[i] end
    mx, my = mx / (i1 - i0 + 1), my / (i1 - i0 + 1)
    local turn, prev = 0, nil
    for i = i0, i1 do
        local a = math.atan(y[i] - my, x[i] - mx)
        if prev then
            local d = a - prev
            if d > math.pi then d = d - 2 * math.pi elseif d < -math.pi then d = d + 2 * math.pi end
            turn = turn + d
        end
        prev = a
    end
    return turn / (2 * math.pi) / (t[i1] - t[i0])
end
print("3. pitch on, mu = 0.3: onset of the growing whirl (|x| > 10 um)")
local runs = {
    {"Newmark 1/4, 1/2, step 10 us", {step = 1e-5}},
    {"Newmark 1/4, 1/2, step 5 us ", {step = 5e-6}},
    {"Newmark 0.3025, 0.6 (damped), 10 us", {step = 1e-5, beta = 0.3025, gamma = 0.6}},
}
for _, run in ipairs(runs) do
    local o = {duration = 0.2, method = "newmark", record = rec, quiet = true}
    for k, v in pairs(run[2]) do o[k] = v end
    local rr = on:transient(o)
    local t1, i1 = onset(rr)
    if t1 then
        print(string.format("   %-38s %.4f s, whirling at %+.0f Hz (spin %+.0f Hz)", run[1], t1,
                            whirl_hz(rr, i1), (57000 / 60)))
    else
        print(string.format("   %-38s no onset up to 0.2 s", run[1]))
    end
end
for _, f in ipairs({0.05, 0.1, 0.2}) do
    local rr = on:copy():set("mu", f):transient{duration = 0.2, step = 1e-5, method = "newmark",
                                                 record = rec, quiet = true}
    local t1 = onset(rr)
    print(string.format("   mu = %.2f: %s", f, t1 and string.format("onset at %.4f s", t1) or "stable to 0.2 s"))
end

-- 4. trends: the rub stiffness and the final h2 (pitch off, mu = 0.3)
print("4. at 0.2 s against K and the final h2 (paper: the shift and the 0 Hz grow with the rub)")
print("   K [N/m]   h2(0.2 s) [um]   F [N]    torque [N m]   speed lost [rpm]   z [nm]")
local function row(mm, k, h)
    local rr = mm:transient{duration = 0.2, step = 1e-5, method = "newmark", record = rec, quiet = true}
    print(string.format("   %7.0e   %8.2f        %7.1f   %7.3f        %7.1f          %6.2f", k, h,
                        last(rr, "B2.fz"), -last(rr, "B2.torque"),
                        -last(rr, "R.TD.twist_rate") * 30 / math.pi, last(rr, "R.TD.z") * 1e9))
end
for _, k in ipairs({1e9, 5e9, 1e10}) do row(m:copy():set("B2.stiffness", k), k, -0.11) end
for _, h in ipairs({-0.05, -0.2}) do
    row(variant("point 0%.2 s, %-0%.11 um;", string.format("point 0.2 s, %g um;", h)), 5e9, h)
end

-- the figures' data: the paper model's transient and its spectrum
m:spectrum{settle = 50, keep = 64, record = "R.TD", out = out .. "/spectrum", quiet = true}
m:run("transient", {out = out, quiet = true})
print("results: " .. out)
