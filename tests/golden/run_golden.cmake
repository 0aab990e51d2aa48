# `whirl ir MODEL` must print exactly the golden JSON next to the model.
file(RELATIVE_PATH rel ${SRC} ${MODEL})
string(REGEX REPLACE "\\.rotor$" ".json" golden_file ${MODEL})
execute_process(COMMAND ${WHIRL} ir ${rel} WORKING_DIRECTORY ${SRC}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 20)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "whirl ir failed (${rc}):\n${err}")
endif()
file(READ ${golden_file} golden)
# the version line changes with every release; compare the rest
string(REGEX REPLACE "\"whirl_version\": \"[^\"]*\"" "" out "${out}")
string(REGEX REPLACE "\"whirl_version\": \"[^\"]*\"" "" golden "${golden}")
if(NOT out STREQUAL golden)
  message(FATAL_ERROR "IR differs from ${golden_file}:\n${out}")
endif()
