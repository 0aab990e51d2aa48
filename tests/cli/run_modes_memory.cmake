# The memory of `whirl modes` and `whirl campbell` follows the path they
# take (runtime/memory.h):
# bench/models/long_shaft_2000.rotor (n = 2000 DOFs, half-bandwidth k = 7,
# one rotor at constant speed, 10 modes) takes the lowest-modes path.
#   -DWHIRL=... -DMODEL=long_shaft_2000.rotor -DDENSE=dual_rotor.rotor -DWORK=dir
#   -DSANITIZE=ON|OFF (ASan's shadow memory makes the RSS meaningless)
#
# By hand: a band matrix B = 8·(3k + 1)·n = 8·22·2000 = 352 000 bytes; the
# system M, D, K, G 4·B = 1 408 000.  Workspace: the count's and Arnoldi's
# bands 8·B + 12·n = 2 840 000; ARPACK for nev = 2·10 + 4 = 24,
# ncv = 24 + 20 = 44, 2n = 4000: 8·(4·4000 + 4000·44 + 4000·26 + 3·44² +
# 9·44) = 2 417 632; the eigenvectors 16·2000·26 = 832 000; the shapes
# 16·2000·10 = 320 000: 6 409 632, total 7 817 632 bytes (the dense solve
# was 20·8·n² = 640 000 000 more).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(ENV{OPENBLAS_NUM_THREADS} 1)

# 1. whirl check's estimate against the hand value
execute_process(COMMAND ${WHIRL} check ${MODEL} RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT out MATCHES "memory of modes: about [^(]*\\(([0-9]+) bytes: band matrices ([0-9]+), workspace ([0-9]+), dense ([0-9]+)")
  message(FATAL_ERROR "whirl check: exit ${rc}, no estimate of the modes:\n${out}${err}")
endif()
set(total ${CMAKE_MATCH_1})
if(NOT CMAKE_MATCH_2 EQUAL 1408000 OR NOT CMAKE_MATCH_3 EQUAL 6409632 OR NOT CMAKE_MATCH_4 EQUAL 0)
  message(FATAL_ERROR "the estimate is not the hand value (1408000, 6409632, 0):\n${out}")
endif()

# 2. under --max-memory 50MB (the dense solve's 641 MB is over it) it runs
execute_process(COMMAND ${WHIRL} modes ${MODEL} -o ${WORK}/fast -q --max-memory 50MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
file(STRINGS ${WORK}/fast/modes/modes.csv rows)
list(LENGTH rows nrows)
if(NOT rc EQUAL 0 OR NOT nrows EQUAL 11)
  message(FATAL_ERROR "--max-memory 50MB: exit ${rc}, ${nrows} lines of modes.csv:\n${out}${err}")
endif()

# 3. the estimate within 2x of the peak RSS growth: the peak resident set
#    of the modes run less that of `whirl check` of the same model (which
#    compiles it, solves nothing), both by /usr/bin/time's %M
if(NOT SANITIZE AND EXISTS /usr/bin/time)
  execute_process(COMMAND /usr/bin/time -f "peak %M" ${WHIRL} check ${MODEL}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE e1 TIMEOUT 60)
  execute_process(COMMAND /usr/bin/time -f "peak %M" ${WHIRL} modes ${MODEL} -o ${WORK}/rss -q
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE e2 TIMEOUT 120)
  if(e1 MATCHES "peak ([0-9]+)")
    set(base ${CMAKE_MATCH_1})
    if(e2 MATCHES "peak ([0-9]+)")
      math(EXPR growth "(${CMAKE_MATCH_1} - ${base}) * 1024")
      math(EXPR lo "${total} / 2")
      math(EXPR hi "${total} * 2")
      message(STATUS "estimate ${total} bytes, peak RSS growth ${growth} bytes")
      if(growth LESS lo OR growth GREATER hi)
        message(FATAL_ERROR "estimate ${total} bytes, peak RSS growth ${growth}: not within 2x")
      endif()
    endif()
  endif()
endif()

# 4. where it must fall back (WHIRL_EIGEN=dense: no Arnoldi) it is refused
#    then, with the limit's message: the dense estimate and the option
execute_process(COMMAND ${CMAKE_COMMAND} -E env WHIRL_EIGEN=dense
  ${WHIRL} modes ${MODEL} -o ${WORK}/dense -q --max-memory 50MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
foreach(p "2000 DOFs" "needs about 641 MB" "limit of 50 MB" "--max-memory 642MB")
  if(NOT err MATCHES "${p}")
    message(FATAL_ERROR "the fallback: stderr lacks /${p}/ (exit ${rc}):\n${err}")
  endif()
endforeach()
if(NOT rc EQUAL 3 OR EXISTS ${WORK}/dense/modes/modes.csv)
  message(FATAL_ERROR "the fallback: exit ${rc} (expected 3), or results written")
endif()

# 5. a model solved densely (200 DOFs: 20·8·n² = 6.4 MB and its bands
#    272 kB) is refused before it starts above its limit
execute_process(COMMAND ${WHIRL} modes ${DENSE} -o ${WORK}/small -q --max-memory 5MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 3 OR NOT err MATCHES "needs about 6\\.67 MB .*dense eigen-solve 6\\.4 MB.*--max-memory 7MB")
  message(FATAL_ERROR "the 200-DOF model under 5 MB: exit ${rc}:\n${err}")
endif()

# 6. a Campbell diagram takes the same lowest-modes path at each speed, for
#    cb_candidates(8) = 8 + 8 = 16 candidate modes: nev = 2·16 + 4 = 36,
#    ncv = 36 + 20 = 56.  By hand: bands 8·B + 12·n = 2 840 000; ARPACK
#    8·(4·4000 + 4000·56 + 4000·38 + 3·56² + 9·56) = 3 215 296; the
#    eigenvectors 16·2000·38 = 1 216 000; the shapes 16·2000·16 = 512 000;
#    the start vectors of the sweep and of its refinements 2·8·4000 = 64 000:
#    workspace 7 847 296 bytes beside the system's 1 408 000
file(READ ${MODEL} text)
file(WRITE ${WORK}/campbell.rotor "${text}\nanalysis campbell { speeds 0 rpm .. 3000 rpm step 1000 rpm; }\n")
execute_process(COMMAND ${WHIRL} check ${WORK}/campbell.rotor RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT out MATCHES "memory of campbell: about [^(]*\\([0-9]+ bytes: band matrices ([0-9]+), workspace ([0-9]+), dense ([0-9]+)")
  message(FATAL_ERROR "whirl check: exit ${rc}, no estimate of the campbell:\n${out}${err}")
endif()
if(NOT CMAKE_MATCH_1 EQUAL 1408000 OR NOT CMAKE_MATCH_2 EQUAL 7847296 OR NOT CMAKE_MATCH_3 EQUAL 0)
  message(FATAL_ERROR "the campbell estimate is not the hand value (1408000, 7847296, 0):\n${out}")
endif()

# 7. it runs under --max-memory 50MB, and at its first speed (0 rpm) mode 1
#    has the modes run's first frequency (the same lowest-modes solve of the
#    same matrices, with other Arnoldi sizes: 10 significant digits)
execute_process(COMMAND ${WHIRL} campbell ${WORK}/campbell.rotor -o ${WORK}/cb -q --max-memory 50MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/cb/campbell/campbell.csv)
  message(FATAL_ERROR "campbell under --max-memory 50MB: exit ${rc}:\n${out}${err}")
endif()
file(STRINGS ${WORK}/cb/campbell/campbell.csv cb_rows)
file(STRINGS ${WORK}/fast/modes/modes.csv mode_rows)
list(GET cb_rows 0 cb_head)
list(GET cb_rows 1 cb_first)
list(GET mode_rows 1 mode_first)
string(REPLACE "," ";" cb_head "${cb_head}")
string(REPLACE "," ";" cb_first "${cb_first}")
string(REPLACE "," ";" mode_first "${mode_first}")
list(FIND cb_head "mode1_hz [Hz]" at)
if(at LESS 0)
  message(FATAL_ERROR "campbell.csv has no column mode1_hz: ${cb_head}")
endif()
list(GET cb_first ${at} f_cb)
list(GET mode_first 1 f_modes)
string(SUBSTRING "${f_cb}" 0 11 a)
string(SUBSTRING "${f_modes}" 0 11 b)
if(NOT a STREQUAL b OR NOT f_modes MATCHES "^[1-9][.]")
  message(FATAL_ERROR "campbell's mode 1 at 0 rpm, ${f_cb} Hz, is not the modes run's ${f_modes} Hz")
endif()

# 8. where it must fall back it is refused then, with the limit's message
execute_process(COMMAND ${CMAKE_COMMAND} -E env WHIRL_EIGEN=dense
  ${WHIRL} campbell ${WORK}/campbell.rotor -o ${WORK}/cbdense -q --max-memory 50MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
foreach(p "need the dense eigen-solver" "2000 DOFs" "needs about 641 MB" "--max-memory 642MB")
  if(NOT err MATCHES "${p}")
    message(FATAL_ERROR "campbell's fallback: stderr lacks /${p}/ (exit ${rc}):\n${err}")
  endif()
endforeach()
if(NOT rc EQUAL 3 OR EXISTS ${WORK}/cbdense/campbell/campbell.csv)
  message(FATAL_ERROR "campbell's fallback: exit ${rc} (expected 3), or results written")
endif()

# 9. m:campbell the same way: under max_memory "50MB" it runs, and where it
#    must fall back it is refused with the limit's message
file(WRITE ${WORK}/campbell.lua [[
local m = whirl.load(arg[1])
local ok, e = pcall(function()
  return m:campbell{from = "0 rpm", to = "2000 rpm", step = "1000 rpm", max_memory = "50MB"}
end)
print(ok and ("ok " .. e:rows() .. " speeds") or e)
]])
execute_process(COMMAND ${WHIRL} script ${WORK}/campbell.lua ${MODEL}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT out MATCHES "^ok 3 speeds")
  message(FATAL_ERROR "m:campbell under max_memory 50MB: exit ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env WHIRL_EIGEN=dense
  ${WHIRL} script ${WORK}/campbell.lua ${MODEL}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT out MATCHES "need the dense eigen-solver.*needs about 641 MB.*max_memory 642MB")
  message(FATAL_ERROR "m:campbell's fallback: exit ${rc}:\n${out}${err}")
endif()

# 10. --modes and Lua's modes option size the estimate, not the model's
#     block: 16 modes, 32 candidates, nev = 2·32 + 4 = 68, ncv = 68 + 34 =
#     102: ARPACK 8·(4·4000 + 4000·102 + 4000·70 + 3·102² + 9·102) =
#     5 889 040; the eigenvectors 16·2000·70 = 2 240 000; the shapes
#     16·2000·32 = 1 024 000; with the bands' 2 840 000 and the start
#     vectors' 64 000, workspace 12 057 040 bytes, total 13 465 040: over
#     12 MB, where the block's 8 modes (9 255 296) fit
execute_process(COMMAND ${WHIRL} campbell ${WORK}/campbell.rotor --modes 16 -o ${WORK}/cb16 -q
  --max-memory 12MB RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 3 OR NOT err MATCHES "needs about 13.5 MB \\(band matrices 1.41 MB, workspace 12.1 MB\\)"
   OR EXISTS ${WORK}/cb16/campbell/campbell.csv)
  message(FATAL_ERROR "campbell --modes 16 under 12MB: exit ${rc} (expected 3 and the estimate):\n${err}")
endif()
execute_process(COMMAND ${WHIRL} campbell ${WORK}/campbell.rotor -o ${WORK}/cb8 -q --max-memory 12MB
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "campbell of 8 modes under 12MB: exit ${rc}:\n${err}")
endif()
file(WRITE ${WORK}/campbell16.lua [[
local m = whirl.load(arg[1])
local ok, e = pcall(function()
  return m:campbell{from = "0 rpm", to = "2000 rpm", step = "1000 rpm", modes = 16,
                    max_memory = "12MB"}
end)
print(ok and "ran" or e)
]])
execute_process(COMMAND ${WHIRL} script ${WORK}/campbell16.lua ${MODEL}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT out MATCHES "needs about 13.5 MB.*max_memory")
  message(FATAL_ERROR "m:campbell{modes = 16} under 12MB: exit ${rc}:\n${out}${err}")
endif()
