-- Run-ups of the Jeffcott rotor through its first critical speed.
--
--   whirl script models/runup.lua
--
-- For three run-up rates, without contact (clearance opened to 10 mm) and
-- with the 0.1 mm rub, find where the 1X response peaks and compare it with
-- the critical speed of the Campbell diagram.  Theory (Lewis 1932; Genta,
-- Dynamics of Rotating Systems, sec. 4.9): an accelerating rotor peaks
-- above the critical speed, the more the faster it accelerates, with a
-- lower peak; a rub clips the orbit at about the clearance.

local here = arg[0]:match("^(.*/)") or "./" -- the models lie beside this script
local m = whirl.load(here .. "jeffcott_runup.rotor")

-- the critical speed: forward whirl mode crossing the 1X line
local cb = m:campbell{from = "1000 rpm", to = "4500 rpm", step = "50 rpm", modes = 4}
local critical
for _, c in ipairs(cb.info.critical) do
    if c.whirl == "forward" and not critical then critical = c.speed_rpm end
end
print(string.format("Campbell: first forward critical speed %.0f rpm", critical))
print()
print("   run-up        contact   peak 1X (um)   at (rpm)   above critical")

local function peak(track, rpm)
    local i = track:argmax()
    return track[i], rpm[i]
end

for _, seconds in ipairs({6, 3, 1.5}) do
    for _, case in ipairs({{"none", 10e-3}, {"rub", 0.1e-3}}) do
        local s = m:copy()
        s:set("runup", seconds)
        s:set("clearance", case[2])
        local w = s:waterfall{duration = seconds, step = 2e-5, every = 10, record = "JR.C",
                              segment = 0.2, hop = 0.05, quiet = true,
                              out = string.format("results/runup/%s-%gs", case[1], seconds)}
        local amp, at = peak(w["JR.C.x@1X_JR"], w["JR_rpm"])
        print(string.format("  %4.1f s to 4500   %-5s     %8.1f     %7.0f      %+5.1f %%",
                            seconds, case[1], amp * 1e6, at, 100 * (at / critical - 1)))
    end
end
print()
print("waterfalls and order tracks: results/runup/*/ (tracks.csv, waterfall.csv)")
