# Memory that grows with the model, not its square (runtime/memory.h):
# the 20 004-DOF shaft of long_shaft.rotor (n = 20004, half-bandwidth
# k = 7, one rotor).
#   -DWHIRL=... -DMODEL=long_shaft.rotor -DLUA=memory.lua -DWORK=dir
#   -DSANITIZE=ON|OFF (ASan's shadow memory makes ulimit -v unusable)
#
# Its band matrices M, C, K, G are 4 · n · (3k + 1) · 8 bytes
# = 4 · 20004 · 22 · 8 = 14 082 816 bytes (LAPACK band storage with the LU
# fill-in rows); dense ones were 4 · n² · 8 = 12.8 GB.  The whole
# transient must stay under 200 MB, and run under `ulimit -v` of 1 GB.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(ENV{OPENBLAS_NUM_THREADS} 1)

# 1. the estimate whirl check prints, against the formula
execute_process(COMMAND ${WHIRL} check ${MODEL} RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "whirl check: exit ${rc}\n${out}${err}")
endif()
if(NOT out MATCHES "DOFs 20004 \\(lateral\\), half-bandwidth 7")
  message(FATAL_ERROR "the model is not the 20004-DOF shaft of bandwidth 7:\n${out}")
endif()
if(NOT out MATCHES "memory of transient: about [^(]*\\(([0-9]+) bytes: band matrices ([0-9]+),")
  message(FATAL_ERROR "whirl check gives no memory estimate of the transient:\n${out}")
endif()
set(total ${CMAKE_MATCH_1})
set(band ${CMAKE_MATCH_2})
if(NOT band EQUAL 14082816)
  message(FATAL_ERROR "band matrices ${band} bytes, not 4·n·(3k+1)·8 = 14082816")
endif()
if(NOT total LESS 200000000)
  message(FATAL_ERROR "the transient's estimate, ${total} bytes, is over 200 MB")
endif()

# 2. a limit below the estimate refuses it, naming the size, the estimate and the fix
execute_process(COMMAND ${WHIRL} run ${MODEL} --out ${WORK}/small --max-memory 20MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
foreach(p "20004 DOFs" "half-bandwidth 7" "needs about 36\\.6 MB" "limit of 20 MB"
    "use fewer elements" "--max-memory 37MB")
  if(NOT err MATCHES "${p}")
    message(FATAL_ERROR "--max-memory 20MB: stderr lacks /${p}/ (exit ${rc}):\n${err}")
  endif()
endforeach()
if(NOT rc EQUAL 3 OR EXISTS ${WORK}/small/transient/transient.csv)
  message(FATAL_ERROR "--max-memory 20MB: exit ${rc} (expected 3), or results written")
endif()

# 3. within the limit it runs, under ulimit -v 1 GB where the sanitizers allow,
#    and its static sag is the hand value of long_shaft.rotor: 0.0765217 m
if(SANITIZE)
  set(cmd ${WHIRL} run ${MODEL} --out ${WORK}/run --max-memory 200MB -q)
else()
  set(cmd sh -c "ulimit -v 1000000 && exec \"$0\" run \"$1\" --out \"$2\" --max-memory 200MB -q"
    ${WHIRL} ${MODEL} ${WORK}/run)
endif()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the 20004-DOF transient failed (exit ${rc}):\n${out}${err}")
endif()
file(STRINGS ${WORK}/run/transient/transient.csv rows)
list(LENGTH rows nrows)
if(NOT nrows EQUAL 7) # the header and t = 0, 0.1, ..., 0.5 ms
  message(FATAL_ERROR "transient.csv has ${nrows} lines, expected 7")
endif()
foreach(i 1 6)
  list(GET rows ${i} row)
  string(REPLACE "," ";" row "${row}")
  list(GET row 2 y)
  if(NOT (y LESS -0.0765216 AND y GREATER -0.0765218))
    message(FATAL_ERROR "midspan y = ${y} m at row ${i}, not the static sag -0.0765217 m")
  endif()
endforeach()

# 4. the Lua module's max_memory
execute_process(COMMAND ${WHIRL} script ${LUA} RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT out MATCHES "ok")
  message(FATAL_ERROR "memory.lua: exit ${rc}\n${out}${err}")
endif()
