# The installed tree (make install / cmake --install): every file where
# CMakeLists.txt says, an installed whirl that runs an installed model and
# prints its version and commit, a man page made of the --help texts, and
# the Lua module loaded by require from a plain Lua host.
#   -DBUILD=build dir -DWORK=dir -DVERSION=x.y.z -DHOST=lua_host -DSRC=repository
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}):\n${err}")
endif()
foreach(f bin/whirl lib/lua/5.4/whirl.so share/man/man1/whirl.1
          share/whirl/models/jeffcott_rub.rotor share/whirl/models/dual_rotor_demo.lua
          share/doc/whirl/README.md share/doc/whirl/LICENSE share/doc/whirl/CHANGELOG.md
          share/doc/whirl/language.md share/doc/whirl/results.md)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()

set(whirl ${WORK}/bin/whirl)
execute_process(COMMAND ${whirl} --version OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^whirl ${VERSION} \\(commit ([0-9a-f]+(-dirty)?|unknown)\\)\n$")
  message(FATAL_ERROR "whirl --version printed '${out}' (exit ${rc})")
endif()
# the commit is the checkout's when there is one
find_program(GIT git)
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SRC} rev-parse --short=12 HEAD OUTPUT_VARIABLE head
    RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND NOT out MATCHES "commit ${head}")
    message(FATAL_ERROR "whirl --version printed '${out}', the checkout is at ${head}")
  endif()
endif()
execute_process(COMMAND ${whirl} check ${WORK}/share/whirl/models/jeffcott_rub.rotor
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed whirl cannot check an installed model (${rc}):\n${err}")
endif()

# the man page: one section per help text, each holding that command's usage line
file(READ ${WORK}/share/man/man1/whirl.1 man)
if(NOT man MATCHES "\n\\.TH WHIRL 1 \"[0-9-]+\" \"whirl ${VERSION}\"")
  message(FATAL_ERROR "whirl.1 has no .TH line for whirl ${VERSION}")
endif()
foreach(c check ir modes campbell run script emit)
  execute_process(COMMAND ${whirl} ${c} --help OUTPUT_VARIABLE help)
  string(REGEX MATCH "^usage: whirl [a-z]+ [^\n]*" first "${help}")
  string(REPLACE "\\" "\\e" first "${first}")
  string(REPLACE "-" "\\-" first "${first}")
  string(FIND "${man}" "${first}" at)
  if(at LESS 0)
    message(FATAL_ERROR "whirl.1 lacks '${c} --help''s usage line:\n${first}")
  endif()
endforeach()
if(NOT man MATCHES "\n\\.SS emit, build\n")
  message(FATAL_ERROR "whirl.1: emit and build share one help text and should share one section")
endif()
# no line of the help texts may read as a roff request
string(REGEX MATCHALL "\n\\.[A-Za-z]+" requests "${man}")
foreach(r ${requests})
  if(NOT r MATCHES "^\n\\.(TH|SH|SS|TP|B|I|BR|nf|fi|br)$")
    message(FATAL_ERROR "whirl.1 has an unexpected roff request '${r}'")
  endif()
endforeach()

# whirl build of the installed whirl links the installed solver core
file(GLOB core ${WORK}/lib*/whirl/libwhirl_solver_core.a ${WORK}/lib*/*/whirl/libwhirl_solver_core.a)
if(NOT core)
  message(FATAL_ERROR "cmake --install did not install the solver core libwhirl_solver_core.a")
endif()
file(WRITE ${WORK}/lin.rotor "rigid R { speed 1000 rpm; mass 10 kg; Id 0.05 kg*m^2; Ip 0.08 kg*m^2;
  cg 0 mm; unbalance 100 g*mm at 0 deg; station A at 0 mm; }
bearing B at R.A { k 1e6 N/m; c 100 N*s/m; }
analysis transient { duration 0.01 s; step 100 us; method newmark; record R.A; }\n")
execute_process(COMMAND ${whirl} build ${WORK}/lin.rotor -o ${WORK}/lin -q
  RESULT_VARIABLE rc ERROR_VARIABLE err)
file(STRINGS ${WORK}/lin.c linked REGEX "compiled in the solver core library")
if(NOT rc EQUAL 0 OR NOT linked)
  message(FATAL_ERROR "the installed whirl build did not link the installed solver core (${rc}):\n${err}")
endif()
execute_process(COMMAND ${WORK}/lin --out ${WORK}/lin-out -q RESULT_VARIABLE rc ERROR_VARIABLE err)
execute_process(COMMAND ${whirl} run ${WORK}/lin.rotor --out ${WORK}/lin-int -q)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/lin-out/transient/transient.csv
  ${WORK}/lin-int/transient/transient.csv RESULT_VARIABLE same)
if(NOT rc EQUAL 0 OR NOT same EQUAL 0)
  message(FATAL_ERROR "the installed solver failed (${rc}) or differs from whirl run (${same}):\n${err}")
endif()

execute_process(COMMAND ${HOST} ${WORK}/lib/lua/5.4 ${WORK}/share/whirl/models/jeffcott_rub.rotor
  ${VERSION} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "require 'whirl' from the installed module failed (${rc}):\n${out}${err}")
endif()
