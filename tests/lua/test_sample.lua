-- test_sample.lua — whirl.sample{...} (docs/lua.md, "Many runs at once").
--
-- The Jeffcott rotor of models/jeffcott.rotor (no damping) at 3000 rpm: its
-- 1X amplitude is A = H·me, linear in the unbalance me (H = Ω²/|k − mΩ²|).
-- With me ~ N(μ, σ), A ~ N(Hμ, Hσ): normal in, normal out.  H is taken from
-- one run at me = μ; each sample must then give A_i = H·me_i (1e-12), and the
-- sample's statistics must fall within 3 Monte Carlo standard errors of the
-- analytic distribution's: mean σ_A/√n, standard deviation σ_A/√(2(n−1)),
-- percentile p: √(p(1−p)/n)/φ(z_p)·σ_A (the sample quantile's asymptotic
-- error; z_p the normal quantile).  The fixed seed makes the test
-- deterministic; a random seed would fail one of these 3-sigma checks with
-- probability about 1 %.
--
-- The same seed on 1 and 2 workers gives identical samples and statistics,
-- and the first 20 samples of a run of 60 are a run of 20 (one stream per
-- sample).  Without a model the generator's distributions are checked
-- against theirs (uniform, lognormal).  samples.csv and sample.json are
-- written to one folder.
-- Run as: whirl script test_sample.lua MODEL OUTDIR
local model, out = assert(arg[1]), assert(arg[2], "usage: test_sample.lua MODEL OUTDIR")
local failures = 0
local function check(cond, what)
    if not cond then
        failures = failures + 1
        io.stderr:write("check failed: " .. what .. "\n")
    end
end
local function near(a, b, tol, what)
    check(math.abs(a - b) <= tol, string.format("%s: %.9g vs %.9g (tolerance %.3g)", what, a, b, tol))
end

local mu, sigma = 10e-6, 1e-6 -- kg*m: 10 g*mm, 1 g*mm
local function amplitude(m, x, i)
    local r = m:unbalance{speeds = {"3000 rpm"}, record = "R.D", quiet = true,
                          out = OUT .. "/runs/" .. i}
    return {amp = r["R.D.x_amp[R 1X]"][1], drawn = (m:get("me"))}
end
OUT = out -- a global: not seen by the workers (they get a copy of upvalues only)
local function run(n, threads, dir)
    local o = out
    return whirl.sample{model = model, n = n, seed = 2026, threads = threads, out = dir,
                        fields = {me = {normal = {"10 g*mm", "1 g*mm"}}},
                        units = {amp = "m", drawn = "kg*m"}, percentiles = {5, 50, 95},
                        run = function(m, x, i)
                            local r = m:unbalance{speeds = {"3000 rpm"}, record = "R.D",
                                                  quiet = true, out = o .. "/runs/" .. i}
                            return {amp = r["R.D.x_amp[R 1X]"][1], drawn = (m:get("me"))}
                        end}
end
local ok, err = pcall(whirl.sample, {model = model, n = 2, fields = {me = {normal = {mu, sigma}}},
                                     run = amplitude})
check(not ok and tostring(err):find("OUT", 1, true), "a global of the script is not in a worker: " ..
      tostring(err))

local m = whirl.load(model)
m:set("me", mu)
local H = m:unbalance{speeds = {"3000 rpm"}, record = "R.D", quiet = true,
                      out = out .. "/mean"}["R.D.x_amp[R 1X]"][1] / mu

local n = 60
local a = run(n, 2, out .. "/mc")
local b = run(20, 1, nil)
check(a.n == n and a.seed == 2026, "n and seed returned")
local s = a.samples
check(#s["sample"] == n, "60 samples")
local worst = 0
for i = 1, n do
    check(s["drawn"][i] == s["me"][i], "the drawn field reached the model, sample " .. i)
    worst = math.max(worst, math.abs(s["amp"][i] / (H * s["me"][i]) - 1))
end
check(worst < 1e-12, "A_i = H me_i, worst " .. worst)
local same = true
for i = 1, 20 do
    for _, c in ipairs({"me", "amp", "drawn"}) do
        if b.samples[c][i] ~= s[c][i] then same = false end
    end
end
check(same, "samples 1..20 identical on 1 worker in a run of 20 and on 2 workers in a run of 60")

-- against N(H mu, H sigma)
local st, sA = a.stats.amp, H * sigma
local z95 = 1.6448536269514722
local phi95 = math.exp(-z95 * z95 / 2) / math.sqrt(2 * math.pi)
local se_p50 = math.sqrt(0.25 / n) / (1 / math.sqrt(2 * math.pi)) * sA
local se_p95 = math.sqrt(0.05 * 0.95 / n) / phi95 * sA
near(st.mean, H * mu, 3 * sA / math.sqrt(n), "mean")
near(st.sd, sA, 3 * sA / math.sqrt(2 * (n - 1)), "standard deviation")
near(st.se, st.sd / math.sqrt(n), 1e-15 * st.sd, "standard error of the mean")
near(st.p50, H * mu, 3 * se_p50, "median")
near(st.p5, H * (mu - z95 * sigma), 3 * se_p95, "5th percentile")
near(st.p95, H * (mu + z95 * sigma), 3 * se_p95, "95th percentile")
print(string.format("amplitude: mean %.6g (analytic %.6g, MC error %.3g), sd %.6g (analytic %.6g)",
                    st.mean, H * mu, sA / math.sqrt(n), st.sd, sA))

-- the folder: samples.csv (a header and n rows) and sample.json
local csv = whirl.read(out .. "/mc/samples.csv")
check(#csv["sample"] == n and csv["amp"][7] == s["amp"][7], "samples.csv holds the samples")
local js = assert(io.open(out .. "/mc/sample.json")):read("a")
check(js:find('"samples": 60', 1, true) and js:find('"distribution": "normal"', 1, true) and
      js:find('"p95"', 1, true), "sample.json")
local head = assert(io.open(out .. "/mc/samples.csv")):read("l")
check(head == "sample [-],me [kg*m],amp [m],drawn [kg*m]", "header: " .. head)

-- the generator without a model: uniform on [2, 4) and lognormal, median 3, sigma 0.5
local N = 4000
local function generator(threads)
    return whirl.sample{n = N, seed = 1, threads = threads,
                        fields = {u = {uniform = {2, 4}}, l = {lognormal = {3, 0.5}},
                                  z = {normal = {0, 1}}},
                        run = function(_, x) return {u = x.u, ll = math.log(x.l), z = x.z} end}
end
local g, g1 = generator(2), generator(1)
for _, c in ipairs({"u", "ll", "z"}) do
    for _, k in ipairs({"mean", "sd", "se", "min", "max", "p5", "p50", "p95"}) do
        check(g.stats[c][k] == g1.stats[c][k], c .. " " .. k .. ": the same on 1 and 2 workers")
    end
end
near(g.stats.u.mean, 3, 3 * (2 / math.sqrt(12)) / math.sqrt(N), "uniform mean")
near(g.stats.u.sd, 2 / math.sqrt(12), 3 * 0.2 / math.sqrt(N), "uniform sd") -- sd of s: √((μ4/σ²−σ²)/4n)
check(g.stats.u.min >= 2 and g.stats.u.max < 4, "uniform within [2, 4)")
near(g.stats.ll.mean, math.log(3), 3 * 0.5 / math.sqrt(N), "lognormal: mean of ln x")
near(g.stats.ll.sd, 0.5, 3 * 0.5 / math.sqrt(2 * N), "lognormal: sd of ln x")
near(g.stats.z.p50, 0, 3 * 1.2533 / math.sqrt(N), "normal median")
near(g.stats.z.mean, 0, 3 / math.sqrt(N), "normal mean")
near(g.stats.z.sd, 1, 3 / math.sqrt(2 * N), "normal sd")
print(string.format("generator, %d samples: uniform mean %.5f sd %.5f; normal mean %.5f sd %.5f; ln of lognormal mean %.5f sd %.5f",
                    N, g.stats.u.mean, g.stats.u.sd, g.stats.z.mean, g.stats.z.sd, g.stats.ll.mean, g.stats.ll.sd))

-- refused
ok, err = pcall(whirl.sample, {model = model, n = 2, fields = {me = {normal = {"10 mm", "1 mm"}}},
                               run = function() return 1 end})
check(not ok and tostring(err):find("kg*m", 1, true), "a law in the wrong unit: " .. tostring(err))
ok, err = pcall(whirl.sample, {n = 2, fields = {x = {uniform = {2, 1}}}, run = function() return 1 end})
check(not ok and tostring(err):find("out of range", 1, true), "low above high: " .. tostring(err))
ok, err = pcall(whirl.sample, {n = 3, fields = {x = {normal = {0, 1}}},
                               run = function(_, x, i) if i == 2 then return {} end return {a = 1} end})
check(not ok and tostring(err):find("sample 2", 1, true), "measures differ: " .. tostring(err))

if failures > 0 then error(failures .. " failures") end
