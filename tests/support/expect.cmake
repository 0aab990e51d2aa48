# expect(RC PATTERN COMMAND...): run COMMAND; its exit status must be RC and
# its stdout + stderr must match the regex PATTERN. Included by the
# command-line test scripts (tests/cli, tests/codegen).
function(expect rc_want pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 120)
  if(NOT rc EQUAL ${rc_want})
    message(FATAL_ERROR "${ARGN}: exit ${rc}, expected ${rc_want}\n${out}${err}")
  endif()
  if(NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "${ARGN}: output lacks /${pattern}/:\n${out}${err}")
  endif()
endfunction()
