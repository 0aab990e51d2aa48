-- test_expr.lua — floor, ceil and round in model expressions, by value
-- (C's floor/ceil; round halves away from zero), and as an element count,
-- the use the papers' models need: a 520 mm shaft cut into elements of at
-- most 50 mm has ceil(520 / 50) = ceil(10.4) = 11 elements, 12 nodes of 4
-- lateral DOFs: 48 DOFs.
-- Run as: whirl script tests/lua/test_expr.lua OUTDIR.
local out = assert(arg[1], "usage: test_expr.lua OUTDIR")
os.execute("mkdir -p '" .. out .. "'")
local path = out .. "/expr.rotor"
local f = assert(io.open(path, "w"))
f:write([[
material steel { density 7810 kg/m^3; E 211 GPa; G 81.2 GPa; }
param L = 520 mm;
param a = floor(2.7);
param b = ceil(2.1);
param c = round(2.5);
param d = round(-2.5);
param e = floor(-2.1);
param h = ceil(L / 50 mm) * 1 mm;
rotor R {
    speed 1000 rpm;
    shaft steel { section L od 50 mm elements ceil(L / 50 mm); }
}
bearing B1 at R:0 mm { k 1e7 N/m; }
bearing B2 at R:520 mm { k 1e7 N/m; }
]])
f:close()
local m = whirl.load(path)
local want = {a = 2, b = 3, c = 3, d = -3, e = -3, h = 11e-3}
local failures = 0
for name, v in pairs(want) do
    local got = m:get(name)
    if got ~= v then
        failures = failures + 1
        io.stderr:write(string.format("%s = %.17g, expected %.17g\n", name, got, v))
    end
end
local dofs = m:info().dofs
if dofs ~= 48 then
    failures = failures + 1
    io.stderr:write(string.format("a shaft of ceil(L / 50 mm) elements has %d DOFs, expected 48\n", dofs))
end
if failures > 0 then error(failures .. " checks failed") end
print("expressions: 7 checks passed")
