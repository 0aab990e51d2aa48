-- Blade-off with a fault law written in Lua: models/blade_off.rotor (a
-- blade leaves at t = 0.30001 s, its `events` block) with an unbalanced
-- magnetic pull at the disk, a force the language does not have:
--
--     f = k_m (x, y),  k_m = 1e5 N/m    (it pulls the rotor off centre)
--
-- written as m:force with its Jacobian.  The pull softens the supports
-- (2k − k_m = 9e5 N/m: the translational mode falls from 316 to 300 rad/s,
-- nearer the 209 rad/s running speed), so the orbit after the blade-off
-- grows (133 to 136 um) and the rotor meets the ring 0.1 ms sooner.
--
--   whirl script models/blade_off_pull.lua
local here = arg[0]:match("^(.*/)") or "./"
local function first_contact(r)
    for i = 1, #r.t do
        if r["R1.fn"][i] > 0 then return r.t[i] end
    end
end

local plain = whirl.load(here .. "blade_off.rotor")
local pulled = plain:copy()
local km = 1e5 -- N/m
pulled:force{
    at = "JR.C",
    f = function(t, q, v, omega) return km * q[1], km * q[2] end,
    jacobian = function() return km, 0, 0, km end,
}
local opts = {duration = 0.4, step = 2e-5, record = {"JR.C", "R1"}, quiet = true}
for _, case in ipairs({{"without the pull", plain}, {"with the pull", pulled}}) do
    local r, err = case[2]:transient(opts)
    local x, y, peak = r["JR.C.x"], r["JR.C.y"], 0
    for i = 1, #r.t do peak = math.max(peak, math.sqrt(x[i] ^ 2 + y[i] ^ 2)) end
    print(string.format("%-17s first contact at %.4f s, largest orbit %.1f um, %s", case[1],
                        first_contact(r) or 0 / 0, peak * 1e6, err or "completed"))
end
