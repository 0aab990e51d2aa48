# Run a failing script: exit status 3 and every regex of PATTERNS (separated
# by @@) in stderr.
string(REPLACE "@@" ";" patterns "${PATTERNS}")
execute_process(COMMAND ${WHIRL} script ${SCRIPT} RESULT_VARIABLE rc ERROR_VARIABLE err
  OUTPUT_QUIET TIMEOUT 20)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "exit status ${rc}, expected 3\n${err}")
endif()
foreach(p ${patterns})
  if(NOT err MATCHES "${p}")
    message(FATAL_ERROR "stderr lacks /${p}/:\n${err}")
  endif()
endforeach()
