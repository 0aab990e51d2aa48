-- bench/interpreter.lua — speed of the interpreter's time integration.
--
--   make bench            (or: build/whirl script bench/interpreter.lua [REPEATS])
--
-- Steps per second of Newmark and RK4 on the Jeffcott rotor with a rub
-- (4 DOFs) and on the dual-rotor rig with a rub (200 DOFs), and the speed-up
-- of a sweep on 2 threads over 1, all in one run so the ratios compare
-- like with like.  Each case runs REPEATS times (default 3); the fastest
-- counts.  Steps are sized for each method: RK4 needs a step below its
-- stability limit (from the modal analysis), Newmark does not.

--
-- `whirl script bench/interpreter.lua 1 smoke DIR` (bench/smoke.sh, the test
-- bench_smoke): every case once, a tenth of the steps, two-point sweeps,
-- results under DIR; the numbers mean nothing, but a case that no longer
-- runs fails.

local repeats = tonumber(arg[1] or "3")
local smoke = arg[2] == "smoke"
local out = smoke and arg[3] or "results/bench"
local scale = smoke and 0.1 or 1
local here = arg[0]:match("^(.*/)") or "./"
local models = here .. "../models/"

local function best(fn)
    local top
    for _ = 1, repeats do
        local r = fn()
        if not top or r.wall < top.wall then top = r end
    end
    return top
end

print(string.format("whirl %s, best of %d\n", whirl.version, repeats))
print("transient                      method    step      steps   steps/s    Newton it./step")

local function report(name, method, step, r)
    print(string.format("%-30s %-8s %6.1f us %8d %9.0f    %.2f", name, method, step * 1e6,
                        r.steps, r.rate, r.newton / r.steps))
end

local jr = whirl.load(models .. "jeffcott_rub.rotor")
local cases = {
    {"jeffcott_rub (4 DOFs, rub)", jr, "newmark", 20e-6, 0.5 * scale},
    {"jeffcott_rub (4 DOFs, rub)", jr, "rk4", 20e-6, 0.5 * scale},
}
local dr = whirl.load(models .. "dual_rotor_rub.rotor")
local rk4_limit = dr:modes{modes = 2}.rk4_step_s
local dual = {
    {"dual_rotor_rub (200 DOFs, rub)", dr, "newmark", 10e-6, 0.1 * scale},
    {"dual_rotor_rub (200 DOFs, rub)", dr, "rk4", math.floor(0.6 * rk4_limit * 1e7) / 1e7,
     0.1 * scale},
}
for _, c in ipairs(dual) do table.insert(cases, c) end
local rates = {}
for _, c in ipairs(cases) do
    local m = c[2]
    local record = m == jr and "JR.C" or "HP.HPT"
    local r = best(function()
        local t = m:transient{duration = c[5], step = c[4], method = c[3], record = record,
                              quiet = true}
        return {wall = t.info.wall_s, steps = t.info.steps, rate = t.info.steps_per_s,
                newton = t.info.newton_iterations}
    end)
    report(c[1], c[3], c[4], r)
    rates[#rates + 1] = r
end
print(string.format("\nRK4 stability limit of the dual rotor (linear part): %.2f us",
                    rk4_limit * 1e6))
print(string.format("ratios: jeffcott newmark/rk4 steps/s %.2f; dual newmark/rk4 %.2f; "
                    .. "jeffcott/dual (newmark) %.1f",
                    rates[1].rate / rates[2].rate, rates[3].rate / rates[4].rate,
                    rates[1].rate / rates[3].rate))

print("\nsweep                                      points   1 thread   2 threads   speed-up")
local function sweep(name, m, opts)
    local walls = {}
    for _, threads in ipairs({1, 2}) do
        opts.threads, opts.quiet, opts.out = threads, true, out .. "/sweep"
        walls[threads] = best(function()
            local r = m:sweep(opts)
            return {wall = r.info.wall_s, points = r.info.points}
        end)
    end
    print(string.format("%-42s %6d   %7.2f s   %7.2f s    %.2f", name, walls[1].points,
                        walls[1].wall, walls[2].wall, walls[1].wall / walls[2].wall))
end
sweep("jeffcott_rub, JR.speed 200..500 rad/s", jr,
      {vary = "JR.speed", from = 200, to = smoke and 210 or 500, by = 10,
       settle = smoke and 20 or 100, keep = smoke and 8 or 32,
       steps_per_rev = 128, measure = {"rms(JR.C)", "maxforce(R1)", "poincare(JR.C)"}})
sweep("dual_rotor_rub, LP.speed 7000..9000 rpm", dr,
      {vary = "LP.speed", from = "7000 rpm", to = smoke and "7500 rpm" or "9000 rpm",
       by = "500 rpm", settle = smoke and 4 or 60, keep = smoke and 4 or 16, steps_per_rev = 256,
       revolutions = "LP",
       measure = {"rms(HP.HPT)", "maxforce(R1)", "poincare(HP.HPT)"}})
