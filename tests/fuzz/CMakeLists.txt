# The front-end fuzz harness as ordinary tests (no libFuzzer needed).
# The libFuzzer build is tests/fuzz/build.sh (clang, outside the main build).
add_executable(fuzz_front_standalone fuzz_front.c)
target_compile_definitions(fuzz_front_standalone PRIVATE FUZZ_STANDALONE)
target_link_libraries(fuzz_front_standalone PRIVATE whirl_compiler)

file(GLOB FUZZ_SEEDS ${CMAKE_SOURCE_DIR}/models/*.rotor ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.rotor)
add_test(NAME fuzz_front_seeds COMMAND fuzz_front_standalone ${FUZZ_SEEDS})
add_test(NAME fuzz_front_mutate COMMAND fuzz_front_standalone --mutate 1 300 ${FUZZ_SEEDS})
# Reproducers of the problems fuzzing found (see README.md): each must give
# a clean diagnostic, with no crash or sanitizer report.
file(GLOB FUZZ_CRASHES ${CMAKE_CURRENT_SOURCE_DIR}/crashes/*.rotor)
if(FUZZ_CRASHES)
  add_test(NAME fuzz_front_crashes COMMAND fuzz_front_standalone ${FUZZ_CRASHES})
endif()
