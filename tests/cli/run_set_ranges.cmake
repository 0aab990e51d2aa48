# --set on fields of two values: a rub's 'sector A .. B' (a range) and its
# stator 'offset DX, DY' (a pair), from the command line and from Lua's
# m:set.  The reference is the same value written in the model's text: the
# transient must be the same bytes (the set value must be the written one
# bit for bit), and must differ from the model without the change (the set
# must act).  Values of the wrong form or dimension are refused, naming
# --set and the form expected.
include(${SRC}/tests/support/expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# the base model: models/jeffcott_rub.rotor with a 10..200 deg stator sector
file(READ ${SRC}/models/jeffcott_rub.rotor text)
set(anchor "    radius 50 mm;\n")
string(FIND "${text}" "${anchor}" at)
if(at LESS 0)
  message(FATAL_ERROR "models/jeffcott_rub.rotor no longer holds '${anchor}'")
endif()
string(REPLACE "${anchor}" "${anchor}    sector 10 deg .. 200 deg;\n    offset 0 mm, 0 mm;\n"
  base "${text}")
file(WRITE ${WORK}/base.rotor "${base}")
set(run run --analysis transient --duration 0.07s -q)
expect(0 "" ${WHIRL} ${run} ${WORK}/base.rotor --out ${WORK}/base)
file(READ ${WORK}/base/transient/transient.csv orig)

function(same name field value from to)
  string(REPLACE "${from}" "${to}" edited "${base}")
  file(WRITE ${WORK}/${name}_edited.rotor "${edited}")
  expect(0 "" ${WHIRL} ${run} ${WORK}/base.rotor --out ${WORK}/${name}_set
    "--set" "${field}=${value}")
  expect(0 "" ${WHIRL} ${run} ${WORK}/${name}_edited.rotor --out ${WORK}/${name}_edited)
  file(READ ${WORK}/${name}_set/transient/transient.csv a)
  file(READ ${WORK}/${name}_edited/transient/transient.csv b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "--set ${field}=${value} differs from '${to}' written in the model")
  endif()
  if(a STREQUAL orig)
    message(FATAL_ERROR "--set ${field}=${value} changed nothing")
  endif()
endfunction()
# a range, with units on both ends and with the unit on one end only (with
# spaces: the Lua case below)
same(sector R1.sector "-30deg..60deg" "sector 10 deg .. 200 deg;" "sector -30 deg .. 60 deg;")
same(sector_one_unit R1.sector "0..1.5rad" "sector 10 deg .. 200 deg;" "sector 0 rad .. 1.5 rad;")
# a pair
same(offset R1.offset "0.03mm,-0.02mm" "offset 0 mm, 0 mm;" "offset 0.03 mm, -0.02 mm;")

# the wrong form, the wrong dimension, an empty sector: refused, naming --set
expect(1 "--set R1.sector: expects a range 'A .. B', e.g. 30deg..120deg, but got one value"
  ${WHIRL} check ${WORK}/base.rotor --set R1.sector=30deg)
expect(1 "--set R1.clearance: expects one value, e.g. 0.08mm, but got a range"
  ${WHIRL} check ${WORK}/base.rotor --set R1.clearance=1mm..2mm)
expect(1 "--set R1.offset: expects two values 'A, B', e.g. 1mm,0mm, but got a range"
  ${WHIRL} check ${WORK}/base.rotor --set R1.offset=1mm..2mm)
expect(1 "--set R1.sector: expects rad but got m"
  ${WHIRL} check ${WORK}/base.rotor --set R1.sector=1mm..2mm)
expect(1 "the sector is the one --set gave"
  ${WHIRL} check ${WORK}/base.rotor --set R1.sector=90deg..10deg)
expect(2 "cannot read '1mm..2mm..3mm'"
  ${WHIRL} check ${WORK}/base.rotor --set R1.sector=1mm..2mm..3mm)

# Lua: m:set takes the same text; its transient equals the one of the
# sector written in the text, every number of every row
file(WRITE ${WORK}/set.lua "
local opts = {duration = '0.07 s', step = '20 us', method = 'newmark', record = {'JR.C', 'R1'}}
local m = whirl.load('${WORK}/base.rotor')
m:set('R1.sector', '-30 deg .. 60 deg')
local a = m:transient(opts)
local b = whirl.load('${WORK}/sector_edited.rotor'):transient(opts)
local c = whirl.load('${WORK}/base.rotor'):transient(opts)
local cols, differs = a:columns(), false
assert(#cols > 3 and a['R1.fn']:max() > 0, 'the rub must touch')
for _, col in ipairs(cols) do
  for i = 1, #a[col] do
    assert(a[col][i] == b[col][i], col .. ' row ' .. i)
    differs = differs or a[col][i] ~= c[col][i]
  end
end
assert(differs, 'm:set changed nothing')
local ok, e = pcall(m.set, m, 'R1.sector', '5 deg')
assert(not ok and e:find('expects a range', 1, true), e)
print('m:set sector: ' .. #a.t .. ' rows equal')
")
expect(0 "rows equal" ${WHIRL} script ${WORK}/set.lua)
