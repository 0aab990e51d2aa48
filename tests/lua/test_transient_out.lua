-- test_transient_out.lua — m:transient{out = DIR} writes its results folder
-- (transient.csv, transient.npy, transient.json), as `whirl run` does, and
-- the table it returns holds the numbers of those files; without out the
-- rows stay in memory and nothing is written.
-- Run as: whirl script tests/lua/test_transient_out.lua OUTDIR
local out = assert(arg[1], "usage: test_transient_out.lua OUTDIR")
local here = arg[0]:match("^(.*/)") or "./"
local m = whirl.load(here .. "../plot/plot_rotor.rotor")
local opts = {duration = 0.005, step = 5e-5, record = {"JR.C"}, quiet = true}
local mem = m:transient(opts) -- the reference: the same run, in memory
opts.out = out .. "/tr"
local r = m:transient(opts)
assert(r.info.dir == out .. "/tr", "info.dir is the folder: " .. tostring(r.info.dir))
for _, f in ipairs({"transient.csv", "transient.npy", "transient.json"}) do
    local h = io.open(out .. "/tr/" .. f, "rb")
    assert(h, "m:transient{out} did not write " .. f)
    h:close()
end
-- the returned table is transient.csv, and equals the in-memory run exactly
-- (the CSV keeps 17 significant digits, enough to give back each double)
local csv = whirl.read(out .. "/tr/transient.csv")
assert(#r == #mem and #csv == #mem and #mem == 101, "rows: " .. #r .. ", " .. #csv .. ", " .. #mem)
local cols = mem:columns()
assert(#r:columns() == #cols, "columns differ")
local checks = 0
for _, c in ipairs(cols) do
    for i = 1, #mem do
        assert(r[c][i] == mem[c][i] and csv[c][i] == mem[c][i],
               string.format("%s row %d: %.17g (returned), %.17g (file), %.17g (in memory)", c, i,
                             r[c][i], csv[c][i], mem[c][i]))
        checks = checks + 1
    end
    assert(r:unit(c) == mem:unit(c), c .. ": unit " .. tostring(r:unit(c)))
end
-- transient.json: the run's status, end time, row count and each column's
-- max, as the returned table has them
local h = assert(io.open(out .. "/tr/transient.json", "r"))
local json = h:read("a")
h:close()
assert(json:find('"status": *"completed"'), "transient.json: status")
assert(r.info.status == "completed", "info.status")
local t_end = tonumber(json:match('"t_end_s": *([-0-9.eE+]+)'))
assert(t_end == r.info.t_end and math.abs(t_end - 0.005) < 1e-12, "t_end_s " .. tostring(t_end))
assert(tonumber(json:match('"rows": *(%d+)')) == #r, "transient.json: rows")
local c = "JR.C.x"
local hi = -math.huge
for i = 1, #r do hi = math.max(hi, r[c][i]) end
local jmax = tonumber(json:match('"name": *"JR%.C%.x"[^}]-"max": *([-0-9.eE+]+)'))
assert(jmax == hi, string.format("transient.json max of %s: %s, table %.17g", c, tostring(jmax), hi))
-- without out: nothing written
assert(mem.info.dir == nil, "an in-memory run has no folder")
print(string.format("m:transient{out}: %d values equal, files and summary checked", checks))
