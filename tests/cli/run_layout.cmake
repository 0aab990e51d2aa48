# Where results go (docs/results.md, runtime/drive/layout.h): whirl modes
# writes the folder whirl run's modes analysis writes, and a run whose
# model or settings differ from the folder's says that it replaces them.
#   -DWHIRL=... -DMODEL=two_disk.rotor -DWORK=dir
file(REMOVE_RECURSE ${WORK})
function(run out_var err_var)
  execute_process(COMMAND ${WHIRL} ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "whirl ${ARGN}: exit ${rc}\n${err}")
  endif()
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()
set(note "held the results of another model or other settings: replaced")

run(o e modes ${MODEL} --out ${WORK})
if(NOT EXISTS ${WORK}/modes/modes.json OR NOT EXISTS ${WORK}/modes/modes.key)
  message(FATAL_ERROR "whirl modes did not write ${WORK}/modes/modes.json and modes.key")
endif()
if(EXISTS ${WORK}/modes.json)
  message(FATAL_ERROR "whirl modes wrote into the base folder, not its analysis folder")
endif()
file(READ ${WORK}/modes/modes.key k1)

# the model's own modes analysis: the same folder, the same key, no note
run(o e run ${MODEL} --analysis modes --out ${WORK} -q)
file(READ ${WORK}/modes/modes.key k2)
if(NOT k1 STREQUAL k2 OR e MATCHES "${note}")
  message(FATAL_ERROR "whirl run --analysis modes is not the run whirl modes made:\n${k1}${k2}${e}")
endif()

# another speed replaces them, and says so (even with --quiet); the same again does not
run(o e modes ${MODEL} --out ${WORK} --speed 3000rpm -q)
if(NOT e MATCHES "${note}")
  message(FATAL_ERROR "a modes run at another speed replaced the results silently:\n${e}")
endif()
run(o e modes ${MODEL} --out ${WORK} --speed 3000rpm -q)
if(e MATCHES "${note}")
  message(FATAL_ERROR "the same run again was said to replace another:\n${e}")
endif()
file(READ ${WORK}/modes/modes.key k3)
if(k3 STREQUAL k1)
  message(FATAL_ERROR "modes at 3000 rpm have the key of the declared speed")
endif()

# a value set on the model is another run too
run(o e modes ${MODEL} --out ${WORK} --set "steel.density=8000kg/m^3" -q)
if(NOT e MATCHES "${note}")
  message(FATAL_ERROR "a modes run of another model replaced the results silently:\n${e}")
endif()
