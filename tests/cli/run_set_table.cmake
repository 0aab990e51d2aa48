# --set on a table-valued field: an axial rub's clearance profile
# `clearance table { point T, G; ... }`, given on the command line in the
# language's own table syntax.  The reference is the same table written in
# the model's text: the transient must be the same bytes (the set points are
# the written ones bit for bit), and must differ from the unchanged model
# (the set must act).  A malformed table, or one of the wrong dimension, is
# refused with a message naming --set and pointing into the given text.
include(${SRC}/tests/support/expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SRC}/models/axial_rub.rotor text)
set(written "clearance table { point 0.06 s, 1 um; point 0.2 s, -0.11 um; }")
string(FIND "${text}" "${written}" at)
if(at LESS 0)
  message(FATAL_ERROR "models/axial_rub.rotor no longer holds '${written}'")
endif()
set(table "table { point 0.05 s, 2 um; point 0.1 s, -0.2 um; }")
# a ';' inside a list item passed on to expect() is escaped
string(REPLACE ";" "\\;" table_arg "${table}")
string(REPLACE "${written}" "clearance ${table}" edited "${text}")
file(WRITE ${WORK}/edited.rotor "${edited}")
set(run run --analysis transient --duration 0.1s -q)
expect(0 "" ${WHIRL} ${run} ${SRC}/models/axial_rub.rotor --out ${WORK}/orig)
expect(0 "" ${WHIRL} ${run} ${SRC}/models/axial_rub.rotor --out ${WORK}/set
  "--set" "B2.clearance=${table_arg}")
expect(0 "" ${WHIRL} ${run} ${WORK}/edited.rotor --out ${WORK}/edited)
file(READ ${WORK}/orig/transient/transient.csv orig)
file(READ ${WORK}/set/transient/transient.csv a)
file(READ ${WORK}/edited/transient/transient.csv b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "--set B2.clearance=${table} differs from the table written in the model")
endif()
if(a STREQUAL orig)
  message(FATAL_ERROR "--set B2.clearance=${table} changed nothing")
endif()

# refused: a point without its comma (a syntax error, caret in the --set
# text), a clearance in kg, times that do not increase, not a table's words
expect(1 "--set B2.clearance:1:51: error: unexpected number"
  ${WHIRL} check ${SRC}/models/axial_rub.rotor
  "--set" "B2.clearance=table { point 0.05 s, 2 um\; point 0.1 s 3 um\; }")
expect(1 "--set B2.clearance:1:33: error: 'clearance' expects m but got kg"
  ${WHIRL} check ${SRC}/models/axial_rub.rotor "--set" "B2.clearance=table { point 0.05 s, 2 kg\; }")
expect(1 "the times of a clearance table must increase"
  ${WHIRL} check ${SRC}/models/axial_rub.rotor
  "--set" "B2.clearance=table { point 0.1 s, 2 um\; point 0.05 s, 1 um\; }")
expect(1 "a clearance table holds points"
  ${WHIRL} check ${SRC}/models/axial_rub.rotor "--set" "B2.clearance=table { speed 1 s\; }")
expect(1 "--set B2.clearance: the table given is refused"
  ${WHIRL} check ${SRC}/models/axial_rub.rotor "--set" "B2.clearance=table { }")
# a field that takes one value refuses a table, naming the form
expect(1 "--set B2.stiffness: expects one value, e.g. 0.08mm, but got a table"
  ${WHIRL} check ${SRC}/models/axial_rub.rotor "--set" "B2.stiffness=table { point 0 s, 1 um\; }")

# Lua's m:set does not take a table (yet): refused, saying so
file(WRITE ${WORK}/set.lua "
local m = whirl.load('${SRC}/models/axial_rub.rotor')
local ok, e = pcall(m.set, m, 'B2.clearance', 'table { }')
assert(not ok and e:find('a table is set with whirl run --set', 1, true), e)
print('m:set table refused')
")
expect(0 "m:set table refused" ${WHIRL} script ${WORK}/set.lua)
