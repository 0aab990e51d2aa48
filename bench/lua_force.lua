-- The cost of a force written in Lua (docs/performance.md, "Forces written
-- in Lua"): models/jeffcott_rub.rotor's rub (linear, no friction, clearance
-- 0.05 mm) run as the built-in kernel and as m:force with and without its
-- Jacobian, over the same 0.5 s Newmark transient; the extra time per call
-- of f is (wall − wall of the built-in) / calls.  Best of 3 runs each.
--
--   build/whirl script bench/lua_force.lua [models/jeffcott_rub.rotor]
local model = arg[1] or "models/jeffcott_rub.rotor"
local base = whirl.load(model):set("clearance", "0.05 mm"):set("R1.friction", 0)
local delta, k = base:get("R1.clearance"), base:get("R1.stiffness")
local text = base:text():gsub("rub R1 at JR%.C %b{}", ""):gsub("\nanalysis .*$", "\n")
local path = os.tmpname() .. ".rotor"
local fh = assert(io.open(path, "w"))
fh:write(text)
fh:close()

local function f(t, q, v, omega)
    local x, y = q[1], q[2]
    local r = math.sqrt(x * x + y * y)
    if not (r > delta) then return 0, 0 end
    local F = k * (r - delta)
    return -F * x / r, -F * y / r
end
local function J(t, q, v, omega)
    local x, y = q[1], q[2]
    local r = math.sqrt(x * x + y * y)
    if not (r > delta) then return 0, 0, 0, 0 end
    local nx, ny, F = x / r, y / r, k * (r - delta)
    local a = F / r -- d(F n)/dq = k n nᵀ + (F/r)(I − n nᵀ)
    return -(k * nx * nx + a * (1 - nx * nx)), -(k - a) * nx * ny,
           -(k - a) * nx * ny, -(k * ny * ny + a * (1 - ny * ny))
end

local opts = {duration = 0.5, step = 2e-5, method = "newmark", record = "JR.C", quiet = true}
local function best(m)
    local w, r = math.huge
    for _ = 1, 3 do
        r = m:transient(opts)
        w = math.min(w, r.info.wall_s)
    end
    return w, r
end
local w0, r0 = best(base)
local w1, r1 = best(whirl.load(path):force{at = "JR.C", f = f, jacobian = J, length = delta})
local w2, r2 = best(whirl.load(path):force{at = "JR.C", f = f, length = delta})
print("Newton iterations:", r0.info.newton_iterations, r1.info.newton_iterations, r2.info.newton_iterations)
os.remove(path)
print(string.format("%-28s %8s %10s %12s %14s", "force", "wall s", "steps/s", "calls of f", "extra us/call"))
print(string.format("%-28s %8.3f %10.0f %12s %14s", "built-in rub (C)", w0, r0.info.steps / w0, "-", "-"))
print(string.format("%-28s %8.3f %10.0f %12d %14.2f", "m:force with jacobian", w1, r1.info.steps / w1,
                    r1.info.lua_force_calls, (w1 - w0) / r1.info.lua_force_calls * 1e6))
print(string.format("%-28s %8.3f %10.0f %12d %14.2f", "m:force, difference tangent", w2, r2.info.steps / w2,
                    r2.info.lua_force_calls, (w2 - w0) / r2.info.lua_force_calls * 1e6))
