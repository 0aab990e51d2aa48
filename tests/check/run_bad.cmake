# Run `whirl check` on one bad model; its stderr must equal MODEL's .expected
# file exactly and the exit status must be 1.
file(RELATIVE_PATH rel ${SRC} ${MODEL})
string(REGEX REPLACE "\\.rotor$" ".expected" expected_file ${MODEL})
execute_process(COMMAND ${WHIRL} check ${rel} WORKING_DIRECTORY ${SRC}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 20)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "exit status ${rc}, expected 1\n${err}")
endif()
file(READ ${expected_file} expected)
if(NOT err STREQUAL expected)
  message(FATAL_ERROR "diagnostics differ.\n--- expected\n${expected}--- got\n${err}")
endif()
