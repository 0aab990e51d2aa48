# The small model's written-out Newmark step (compiler/emit/emit_small.c,
# nmk_sys.band_rows and band_solve, docs/codegen.md): a 4-DOF model's
# solver takes it, a 200-DOF one's does not, and the model of
# codegen_small_cut does cut steps (so that test takes the cut halves
# through the written-out loops).
#   -DWHIRL=... -DSRC=repo -DWORK=dir
include(${CMAKE_CURRENT_LIST_DIR}/../support/expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
expect(0 "" ${WHIRL} emit ${SRC}/models/jeffcott_rub.rotor -o ${WORK}/small.c -q)
file(READ ${WORK}/small.c text)
if(NOT text MATCHES "#define GEN_SMALL_STEP 1" OR NOT text MATCHES "static void gen_small_solve")
  message(FATAL_ERROR "the 4-DOF jeffcott_rub's solver does not take the written-out step")
endif()
expect(0 "" ${WHIRL} emit ${SRC}/models/dual_rotor_rub.rotor -o ${WORK}/large.c -q)
file(READ ${WORK}/large.c text)
if(NOT text MATCHES "#define GEN_SMALL_STEP 0")
  message(FATAL_ERROR "the 200-DOF dual_rotor_rub's solver takes the small model's step")
endif()
expect(0 "" ${WHIRL} run ${SRC}/tests/codegen/small_cut.rotor --out ${WORK}/cut -q)
file(READ ${WORK}/cut/transient/transient.json json)
if(NOT json MATCHES "\"rejected_steps\": [1-9][0-9]*")
  message(FATAL_ERROR "small_cut.rotor cuts no step: codegen_small_cut does not test the hand-back")
endif()
