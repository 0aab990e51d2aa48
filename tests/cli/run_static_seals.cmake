# A seal left out of the static analysis on request, from `whirl run` and
# Lua (docs/analyses.md, "Static deflection"): the shaft of
# tests/validation/test_static_seals.c (rigid ends, 1000 N at mid-span,
# a 2 MN/m seal there).  Included the seal carries 624.582 N (k_s F/(k_b +
# k_s), the validation test's hand value); excluded it carries none and
# static.json says so.  Each fails on a whirl without `seals exclude`.
#   -DWHIRL=... -DWORK=dir
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/../support/expect.cmake)
set(rotor "material steel { density 0 kg/m^3; E 200 GPa; poisson 0.3; }
rotor R { speed 3000 rpm; shaft steel { section 1 m od 40 mm elements 8; } station M at 500 mm; }
bearing A at R:0 mm { rigid; } bearing B at R:1 m { rigid; }
seal S at R:500 mm { k 2 MN/m; }
force P at R.M { amplitude 1000 N; frequency 0 rad/s; direction -y; }
")
file(WRITE ${WORK}/seal.rotor "${rotor}analysis static { seals exclude; }\n")
expect(0 "S +reaction fx 0 +fy 0 .*results: " ${WHIRL} run ${WORK}/seal.rotor --out ${WORK}/a)
file(READ ${WORK}/a/static/static.json json)
if(NOT json MATCHES "\"seals\": \"exclude\"")
  message(FATAL_ERROR "static.json does not say the seals are left out:\n${json}")
endif()
file(WRITE ${WORK}/plain.rotor "${rotor}")
file(WRITE ${WORK}/seal.lua "local m = whirl.load('${WORK}/plain.rotor')
local a = m:static{seals = 'exclude', out = '${WORK}/lua-a'}
local b = m:static{out = '${WORK}/lua-b'}
print(string.format('excluded %.6g included %.6g', a.info.reactions.S.fy, b.info.reactions.S.fy))
")
expect(0 "excluded -?0 included 624\\.582" ${WHIRL} script ${WORK}/seal.lua)
