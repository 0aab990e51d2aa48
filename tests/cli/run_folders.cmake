# Never outside --out, never over what is not whirl's, one run per folder
# (docs/results.md, "One run, whole"):
#   -DWHIRL=... -DMODEL=jeffcott_rub.rotor -DWORK=dir
# 1. An empty --out, and a model whose name leaves no folder name
#    ("...rotor"), are errors that write nothing (before: /transient/ at
#    the root, and ./transient/).
# 2. `whirl ir -o` over a symbolic link or a pipe is refused; both stay.
# 3. A sweep whose stage an interrupted run left resumes the same through
#    ./d.rotor and d.rotor (one model, by canonical path) to the files of
#    an uninterrupted run.
# 4. Where a small tmpfs can be mounted (root), a transient that runs out
#    of space fails with "ENOSPC: No space left on device" and leaves the
#    previous run's files as they were.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(failures "")
function(expect rc_want pattern)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc
    OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL ${rc_want} OR NOT "${out}${err}" MATCHES "${pattern}")
    set(failures "${failures}\n${ARGN}: exit ${rc} (expected ${rc_want}), /${pattern}/:\n${out}${err}"
      PARENT_SCOPE)
  endif()
endfunction()

# a short transient and a short sweep of the rubbing Jeffcott rotor
file(READ ${MODEL} text)
string(REPLACE "duration 0.5 s" "duration 5 ms" short "${text}")
string(REPLACE "200 rad/s .. 500 rad/s step 10 rad/s" "200 rad/s .. 500 rad/s step 50 rad/s" short "${short}")
string(REPLACE "settle 100 rev" "settle 10 rev" short "${short}")
file(WRITE ${WORK}/d.rotor "${short}")
file(WRITE ${WORK}/...rotor "${short}")

# 1. names
expect(2 "--out needs a folder name" sh -c "'${WHIRL}' run d.rotor --analysis transient --out '' -q")
expect(2 "cannot name a results folder after the model '...rotor'" ${WHIRL} run ...rotor --analysis transient -q)
if(EXISTS ${WORK}/transient OR EXISTS ${WORK}/results)
  set(failures "${failures}\na refused name wrote a results folder")
endif()

# 2. single files over what is not a regular file
file(WRITE ${WORK}/precious.txt "mine\n")
file(CREATE_LINK ${WORK}/precious.txt ${WORK}/link.json SYMBOLIC)
expect(3 "cannot write .*link.json: it is a symbolic link" ${WHIRL} ir d.rotor -o link.json)
file(READ ${WORK}/precious.txt kept)
if(NOT IS_SYMLINK ${WORK}/link.json OR NOT kept STREQUAL "mine\n")
  set(failures "${failures}\nwhirl ir -o wrote through a link")
endif()
find_program(MKFIFO mkfifo)
if(MKFIFO)
  execute_process(COMMAND ${MKFIFO} ${WORK}/pipe)
  expect(3 "cannot write .*pipe: it is not a regular file" ${WHIRL} ir d.rotor -o pipe)
  expect(0 "" test -p ${WORK}/pipe)
endif()

# 3. resume through another spelling of the model's path
expect(0 "" ${WHIRL} run d.rotor --analysis sweep --out full -q --threads 1)
file(STRINGS ${WORK}/full/sweep/sweep.csv rows)
file(STRINGS ${WORK}/full/sweep/poincare.csv prows)
list(LENGTH rows nrows)
file(MAKE_DIRECTORY ${WORK}/cut/sweep.partial)
file(COPY ${WORK}/full/sweep/sweep.key DESTINATION ${WORK}/cut/sweep.partial)
list(SUBLIST rows 0 4 keep) # the header and points 0–2
list(JOIN keep "\n" keep)
file(WRITE ${WORK}/cut/sweep.partial/sweep.csv "${keep}\n")
set(pkeep "")
foreach(line ${prows})
  if(line MATCHES "^[012]," OR line MATCHES "^point")
    string(APPEND pkeep "${line}\n")
  endif()
endforeach()
file(WRITE ${WORK}/cut/sweep.partial/poincare.csv "${pkeep}")
expect(0 "[0-9]+ points \\([0-9]+ computed, 3 resumed\\)" ${WHIRL} run ./d.rotor --analysis sweep --out cut --resume --threads 1)
foreach(f sweep.csv poincare.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/full/sweep/${f} ${WORK}/cut/sweep/${f}
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    set(failures "${failures}\nthe resumed ${f} differs from the uninterrupted run's")
  endif()
endforeach()

# 4. a real full disk, where a tmpfs can be mounted
file(MAKE_DIRECTORY ${WORK}/small)
execute_process(COMMAND mount -t tmpfs -o size=256k tmpfs ${WORK}/small RESULT_VARIABLE mrc
  OUTPUT_QUIET ERROR_QUIET)
if(mrc EQUAL 0)
  expect(0 "" ${WHIRL} run d.rotor --analysis transient --out small -q)
  file(SHA256 ${WORK}/small/transient/transient.csv h_csv)
  file(SHA256 ${WORK}/small/transient/transient.npy h_npy)
  file(SHA256 ${WORK}/small/transient/transient.json h_json)
  string(REPLACE "duration 5 ms" "duration 100 ms" long "${short}")
  file(WRITE ${WORK}/long.rotor "${long}")
  expect(3 "ENOSPC: No space left on device.*previous results in small/transient are kept"
    ${WHIRL} run long.rotor --analysis transient --out small -q)
  file(SHA256 ${WORK}/small/transient/transient.csv a_csv)
  file(SHA256 ${WORK}/small/transient/transient.npy a_npy)
  file(SHA256 ${WORK}/small/transient/transient.json a_json)
  if(NOT "${h_csv}${h_npy}${h_json}" STREQUAL "${a_csv}${a_npy}${a_json}")
    set(failures "${failures}\na run out of disk space changed the previous results")
  endif()
  execute_process(COMMAND umount ${WORK}/small)
  message(STATUS "tmpfs of 256 KiB: a full disk keeps the previous results")
else()
  message(STATUS "no tmpfs can be mounted here: the full disk is tested by unit_results_folder")
endif()

if(failures)
  message(FATAL_ERROR "${failures}")
endif()
