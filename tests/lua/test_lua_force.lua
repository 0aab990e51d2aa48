-- Forces written in Lua (m:force, docs/lua.md): the built-in linear rub of
-- models/jeffcott_rub.rotor (its clearance set to 0.05 mm) written again in
-- Lua, on the same rotor without its rub block.  Both runs do the same floating-point operations on the
-- same doubles (the Lua law is rub.h's rub_contact term by term, tanh
-- saturating to exactly ±1 at the surface speed Ω R / v_ε ≈ 15000), so the
-- response must agree to round-off: 1e-12 of the peak amplitude (a few ulps
-- of a step's state, carried over 2500 steps; the orbit is in contact from
-- t = 0.017 s, in 1207 of the 2501 rows).  Without the Jacobian,
-- Newton's method runs on a forward-difference tangent (relative error about
-- √ε ≈ 1.5e-8): it converges to the same tolerance, so the response agrees to
-- Newton's increment tolerance summed over the steps (1e-10 of the clearance
-- per step).  Then: RK, theta, the errors a Lua force raises, the refusals.
--
--   whirl script test_lua_force.lua MODEL OUTDIR
local failures = 0
local function check(cond, what)
    if not cond then
        failures = failures + 1
        io.stderr:write("check failed: " .. what .. "\n")
    end
end

local base = whirl.load(arg[1]):set("clearance", "0.05 mm")
local text = base:text()
local without, n = text:gsub("rub R1 at JR%.C %b{}", "")
check(n == 1, "the rub block is cut out of the model")
without = without:gsub("\nanalysis .*$", "\n") -- they record the rub
os.execute("mkdir -p " .. arg[2])
local path = arg[2] .. "/jeffcott_norub.rotor"
local fh = assert(io.open(path, "w"))
fh:write(without)
fh:close()

local delta = base:get("R1.clearance")
local k, mu, R = base:get("R1.stiffness"), base:get("R1.friction"), base:get("R1.radius")
local veps = 1e-3 -- the rub's default friction_velocity
local c = 0       -- no contact damping given
local function tanh(x)
    if x > 20 then return 1 elseif x < -20 then return -1 end
    local e = math.exp(2 * x)
    return (e - 1) / (e + 1)
end

-- rub.h's rub_contact, for a ring at the origin
local function contact(q, v, omega)
    local dx, dy = q[1], q[2]
    local r = math.sqrt(dx * dx + dy * dy)
    if not (r > delta) then return nil end
    local n = {dx / r, dy / r}
    local t = {-n[2], n[1]}
    local pen, pdot = r - delta, n[1] * v[1] + n[2] * v[2]
    local Fp, Fv, Fn = k, c, k * pen + c * pdot
    local dn = {{(1 - n[1] * n[1]) / r, -n[1] * n[2] / r}, {-n[2] * n[1] / r, (1 - n[2] * n[2]) / r}}
    local dt = {{-dn[2][1], -dn[2][2]}, {dn[1][1], dn[1][2]}}
    local dFn_q, dFn_v = {}, {Fv * n[1], Fv * n[2]}
    for j = 1, 2 do dFn_q[j] = Fp * n[j] + Fv * (v[1] * dn[1][j] + v[2] * dn[2][j]) end
    if Fn < 0 then Fn = 0; dFn_q = {0, 0}; dFn_v = {0, 0} end
    local vrel = omega * R + t[1] * v[1] + t[2] * v[2]
    local s = tanh(vrel / veps)
    local ds = (1 - s * s) / veps
    local ds_q, ds_v = {}, {ds * t[1], ds * t[2]}
    for j = 1, 2 do ds_q[j] = ds * (v[1] * dt[1][j] + v[2] * dt[2][j]) end
    local f, dq, dv = {}, {}, {}
    for i = 1, 2 do
        local g = n[i] + mu * s * t[i]
        f[i] = -Fn * g
        for j = 1, 2 do
            local dg_q = dn[i][j] + mu * (ds_q[j] * t[i] + s * dt[i][j])
            dq[2 * (i - 1) + j] = -dFn_q[j] * g - Fn * dg_q
            dv[2 * (i - 1) + j] = -dFn_v[j] * g - Fn * mu * ds_v[j] * t[i]
        end
    end
    return f, dq, dv
end
local function force(t, q, v, omega)
    local f = contact(q, v, omega)
    if not f then return 0, 0 end
    return f[1], f[2]
end
local function jacobian(t, q, v, omega)
    local f, dq, dv = contact(q, v, omega)
    if not f then return 0, 0, 0, 0 end
    return dq[1], dq[2], dq[3], dq[4], dv[1], dv[2], dv[3], dv[4]
end

local opts = {duration = 0.05, step = 2e-5, method = "newmark", record = "JR.C", quiet = true}
local ref = base:transient(opts)
local function peak(r)
    local p = 0
    for i = 1, #r.t do p = math.max(p, math.sqrt(r["JR.C.x"][i] ^ 2 + r["JR.C.y"][i] ^ 2)) end
    return p
end
local function maxdiff(a, b)
    local d = 0
    for _, col in ipairs({"JR.C.x", "JR.C.y"}) do
        local x, y = a[col], b[col]
        for i = 1, #x do d = math.max(d, math.abs(x[i] - y[i])) end
    end
    return d
end
local P = peak(ref)
check(P > 1.1 * delta, "the orbit goes past the clearance (peak " .. P .. " m)")

local m = whirl.load(path)
check(m:force{at = "JR.C", f = force, jacobian = jacobian, length = delta} == m, "m:force returns m")
local lua = m:transient(opts)
check(lua.info.status == "completed", "the Lua-force run completes")
check(#lua.t == #ref.t, "as many rows")
local d = maxdiff(ref, lua)
print(string.format("analytic Jacobian: max |dx| = %.3g m (%.3g of the peak %.4g m), %d calls",
                    d, d / P, P, lua.info.lua_force_calls))
check(d <= 1e-12 * P, "the Lua rub equals the built-in rub to round-off")
check(lua.info.lua_force_calls > #lua.t, "the force is called at every step")

local fd = whirl.load(path):force{at = "JR.C", f = force, length = delta}
local rfd = fd:transient(opts)
local dfd = maxdiff(ref, rfd)
print(string.format("finite-difference tangent: max |dx| = %.3g m (%.3g of the peak), %d calls",
                    dfd, dfd / P, rfd.info.lua_force_calls))
check(rfd.info.lua_force_calls > lua.info.lua_force_calls, "the tangent by differences calls f more")
-- Newton stops once its increment is below 1e-10 of the length scale (the
-- clearance, runtime/numerics/newmark_core.h): at most that per step, over
-- the run's steps
check(rfd.info.status == "completed" and dfd <= 1e-10 * delta * rfd.info.steps,
      "without a Jacobian, to Newton's tolerance")

-- RK (dp54): the same right-hand side, so the same steps
local rk = {duration = 0.02, step = 2e-5, method = "dp54", record = "JR.C", quiet = true}
local rref, rlua = base:transient(rk), m:transient(rk)
check(#rref.t == #rlua.t and maxdiff(rref, rlua) <= 1e-12 * P,
      "RK with the Lua rub equals RK with the built-in one: " .. maxdiff(rref, rlua))

-- theta: the rotor's angle from its (constant) speed law, omega t
local worst, seen = 0, 0
whirl.load(path):force{at = "JR.C", f = function(t, q, v, omega, theta)
    worst, seen = math.max(worst, math.abs(theta - omega * t)), seen + 1
    return 0, 0
end}:transient{duration = 0.01, step = 2e-5, record = "JR.C", quiet = true}
check(seen > 500 and worst <= 1e-12 * 303.7 * 0.01, "theta = omega t: " .. worst)

-- an error inside the force: the run stops there, with the traceback, and keeps its rows
local calls = 0
local bad = whirl.load(path):force{at = "JR.C", length = delta, f = function(t, q, v, omega)
    if t > 0.01 then error("the blade is gone") end
    return force(t, q, v, omega)
end}
local rb, err = bad:transient(opts)
check(rb ~= nil and type(err) == "string", "r, err from a failing force")
check(err and err:find("the Lua force m:force at JR.C %(line %d+%) stopped the run at t = 0.01") ~= nil,
      "the error says which force and when: " .. tostring(err))
check(err and err:find("the blade is gone", 1, true) and err:find("stack traceback", 1, true)
      and err:find("test_lua_force.lua", 1, true), "with the Lua message and traceback")
check(rb.info.status == "failed" and #rb.t == 501, "the rows up to t = 0.01 s: " .. #rb.t)
local same = true
for i = 1, #rb.t do same = same and rb["JR.C.x"][i] == lua["JR.C.x"][i] end
check(same, "the rows kept are those of the run without the error")

local wrong = whirl.load(path):force{at = "JR.C", f = function(t)
    return t > 0.005 and "a lot" or 0, 0
end}
local _, e2 = wrong:transient(opts)
check(e2 and e2:find("f returned string as its value 1: it must return two numbers (fx, fy in N)", 1, true),
      "a force that returns no number: " .. tostring(e2))
-- an error at t = 0 (the initial acceleration) is before any row: it raises
local now = whirl.load(path):force{at = "JR.C", f = function() error("at once") end}
local ok, e2 = pcall(now.transient, now, opts)
check(not ok and e2:find("at once", 1, true), "an error before the first step raises: " .. tostring(e2))

-- refusals
local e3
ok, e3 = pcall(m.force, m, {at = "JR.Q", f = force})
check(not ok and e3:find("the model has no station 'JR.Q' (stations: JR.A, JR.B, JR.C)", 1, true),
      "an unknown station: " .. tostring(e3))
ok, e3 = pcall(m.force, m, {at = "JR.C", f = 3})
check(not ok and e3:find("f must be a function", 1, true), "f not a function: " .. tostring(e3))
ok, e3 = pcall(m.force, m, {at = "JR.C", f = force, stifness = 3})
check(not ok and e3:find("unknown key 'stifness'", 1, true), "an unknown key: " .. tostring(e3))
ok, e3 = pcall(m.spectrum, m, {settle = 10, keep = 4, out = arg[2] .. "/spec"})
check(not ok and e3:find("m:spectrum: the model has 1 force written in Lua (m:force), which only m:transient runs", 1, true),
      "other analyses refuse: " .. tostring(e3))
ok, e3 = pcall(m.run, m)
check(not ok and e3:find("m:run: the model has 1 force", 1, true), "m:run refuses: " .. tostring(e3))
local cp = m:copy()
local rc = cp:transient(opts)
check(maxdiff(rc, lua) == 0, "m:copy copies the forces")
m:force{}
ok, e3 = pcall(m.modes, m, {speed = 0, modes = 2})
check(ok, "m:force{} removes them: m:modes runs again " .. tostring(e3))
check(cp:transient(opts)["JR.C.x"][#lua.t] == lua["JR.C.x"][#lua.t], "the copy keeps its own")

print(string.format("test_lua_force.lua: %d failed", failures))
os.exit(failures == 0 and 0 or 1)
