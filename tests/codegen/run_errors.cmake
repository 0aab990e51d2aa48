# What a generated solver does with bad input, and what whirl emit/build do
# when they cannot help (docs/codegen.md):
#   -DWHIRL=... -DSRC=repo -DWORK=dir -DCC=compiler
include(${CMAKE_CURRENT_LIST_DIR}/../support/expect.cmake)

# The solver at WORK/NAME and `whirl run MODEL` with the same --set write
# the same transient.csv, byte for byte.
function(same_as_interpreter name model set what)
  expect(0 "" ${WORK}/${name} --set ${set} --out ${WORK}/${name}-g -q)
  expect(0 "" ${WHIRL} run ${model} --set ${set} --out ${WORK}/${name}-i -q)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${name}-g/transient/transient.csv
    ${WORK}/${name}-i/transient/transient.csv RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} set at run time differs from the interpreter")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(J ${SRC}/models/jeffcott_rub.rotor)
set(P ${SRC}/tests/codegen/params.rotor)

# a model with nothing to run in a solver
expect(1 "declares no analysis a generated solver runs" ${WHIRL} emit ${SRC}/models/jeffcott.rotor -o ${WORK}/x.c)
# the C compiler failing is an internal error that keeps the file and the log
expect(3 "internal error: the generated solver did not compile" ${CMAKE_COMMAND} -E env CC=false ${WHIRL} build ${J} -o ${WORK}/broken -q)
if(NOT EXISTS ${WORK}/broken.c OR NOT EXISTS ${WORK}/broken.build.log)
  message(FATAL_ERROR "whirl build did not keep broken.c and broken.build.log")
endif()

# a model path with quotes, a trigraph, a comment end (the folder's '*' and
# the '/') and a newline (CMake cannot make a file name with a backslash)
set(weird "${WORK}/we\"i'rd ??= */na\nme.rotor")
configure_file(${J} ${weird} COPYONLY)
expect(0 "" ${WHIRL} build ${weird} -o ${WORK}/weird -q)
expect(0 "Parameters" ${WORK}/weird --help)

# the solver's own command line
expect(0 "" ${WHIRL} build ${P} -o ${WORK}/params -q)
# its help says what it was built with: whirl build links LAPACK (the help
# is the solver core's, compiled once without the model's flags: it said
# "without" before)
expect(0 "Built with LAPACK" ${WORK}/params --help)
expect(0 "kb +default 400000 N/m.*c0 +default 0.00012 m.*P.speed.*Fixed in this build.*d +changes"
  ${WORK}/params --help)
expect(2 "--set d: changes the mass matrix nonlinearly \\(as geometry does\\); rebuild: whirl build MODEL --set d=30mm" ${WORK}/params --set d=30mm)
expect(2 "--set kb: '3mm' is m, but kb is N/m" ${WORK}/params --set kb=3mm)

# a linked solver's band matrices are the bytes of OUT.bands, which its file
# includes (docs/codegen.md): compiled with another build's bytes (the same
# sizes, another kb in K), the solver refuses to run, naming the file
expect(0 "" ${WHIRL} build ${P} --set kb=500000N/m -o ${WORK}/params_kb -q)
get_filename_component(bindir ${WHIRL} DIRECTORY)
configure_file(${WORK}/params.bands ${WORK}/params.bands.kept COPYONLY)
configure_file(${WORK}/params_kb.bands ${WORK}/params.bands COPYONLY)
execute_process(COMMAND ${CC} -O2 -std=c11 -DWHIRL_LAPACK -o ${WORK}/params_other ${WORK}/params.c
  ${bindir}/libwhirl_solver_core.a -lm -lpthread -ldl RESULT_VARIABLE rc ERROR_VARIABLE err)
configure_file(${WORK}/params.bands.kept ${WORK}/params.bands COPYONLY)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "params.c with another .bands does not compile:\n${err}")
endif()
expect(1 "the band matrices compiled in from .*/params.bands do not belong to this solver \\(its contents are not this solver's\\): build it again"
  ${WORK}/params_other --duration 1ms --out ${WORK}/other -q)
# without its .bands file, params.c does not compile, and the compiler says
# which file is missing and what to do (not the assembler's "file not found")
file(RENAME ${WORK}/params.bands ${WORK}/params.bands.away)
execute_process(COMMAND ${CC} -O2 -std=c11 -DWHIRL_LAPACK -o ${WORK}/params_none ${WORK}/params.c
  ${bindir}/libwhirl_solver_core.a -lm -lpthread -ldl RESULT_VARIABLE rc ERROR_VARIABLE err
  OUTPUT_VARIABLE out)
file(RENAME ${WORK}/params.bands.away ${WORK}/params.bands)
if(rc EQUAL 0 OR NOT "${err}${out}" MATCHES "band matrices of this solver: ${WORK}/params.bands"
   OR NOT "${err}${out}" MATCHES "\\.bands file is not at the path above: put it back there, or run whirl build")
  message(FATAL_ERROR "params.c without its .bands: exit ${rc}, not the message expected:\n${err}${out}")
endif()
# a solver's path that the assembler's string cannot hold keeps them as C text
set(odd "${WORK}/o\"ut")
expect(0 "" ${WHIRL} build ${J} -o ${odd} -q)
file(READ "${odd}.c" odd_text)
string(FIND "${odd_text}" "#define GEN_BANDS 0" at)
if(at LESS 0 OR EXISTS "${odd}.bands")
  message(FATAL_ERROR "whirl build -o with a quote wrote a .bands file")
endif()
expect(0 "" ${odd} --duration 1ms --out ${WORK}/odd -q)
expect(2 "--set zz: not a parameter of this solver" ${WORK}/params --set zz=1)
expect(2 "--duration: cannot read 'soon'" ${WORK}/params --duration soon)
expect(2 "--analysis modes: not one of this solver's analyses" ${WORK}/params --analysis modes)
expect(2 "unknown option --frobnicate" ${WORK}/params --frobnicate 1)
expect(2 "--sweep expects NAME=FROM:TO:STEP" ${WORK}/params --sweep c0=1mm)
# memory estimated before anything is allocated, refused above --max-memory
expect(1 "has [0-9]+ DOFs \\(half-bandwidth [0-9]+\\): its analyses need about .* a run\\), more than the memory limit of 1 kB \\(--max-memory\\)"
  ${WORK}/params --analysis transient --max-memory 1kB --out ${WORK}/mm -q)
expect(2 "--max-memory expects a size" ${WORK}/params --max-memory lots)
expect(1 "emitting the solver needs about .*more than the memory limit of 1 kB \\(--max-memory\\)"
  ${WHIRL} emit ${P} -o ${WORK}/mm.c --max-memory 1kB)

# a numerical failure names the element and its line, as in the interpreter
set(N ${SRC}/tests/codegen/newton_fails.rotor)
expect(0 "" ${WHIRL} build ${N} -o ${WORK}/newton -q)
set(msg "Newton's method did not converge at t = 0.01 s on element 'R1' \\(line 24\\) \\(residual [^)]*\\): reduce the step \\(now 0.005 s\\); halving the step 10 times did not help")
expect(3 "${msg}" ${WHIRL} run ${N} --analysis transient --out ${WORK}/ni -q)
expect(1 "${msg}" ${WORK}/newton --analysis transient --out ${WORK}/ng -q)
if(NOT EXISTS ${WORK}/ng/transient/transient.csv)
  message(FATAL_ERROR "the failed run did not keep what it computed")
endif()

# a response growing without bound (dry-friction whip) is named, in both
# back ends, with the hint of the element; not Newton's step advice
set(D ${SRC}/tests/codegen/rub_whip.rotor)
set(msg "the response diverges at t = 0.03974 s \\(orbit 5 mm at element 'R1' \\(line 26\\), 100 x its clearance 0.05 mm, contact force 4.95e\\+04 N\\): the motion is unstable at this speed; a rub in full-annular contact with friction drives dry-friction whip")
expect(3 "${msg}" ${WHIRL} run ${D} --analysis transient --out ${WORK}/di -q)
expect(0 "" ${WHIRL} build ${D} -o ${WORK}/whip -q)
expect(1 "${msg}" ${WORK}/whip --analysis transient --out ${WORK}/dg -q)

# a law's state outside its range (a damper's journal at its housing) stops
# every integrator, and a generated solver, at the same place with the reason
set(B ${SRC}/tests/codegen/sfd_beyond.rotor)
set(msg "element 'SA' \\(line 20\\) leaves the range of its law at t = 0.03[0-9]* s: the journal touches its housing \\(eccentricity 0.99\\), where the film model ends: stiffen the centring spring")
foreach(a 1 2 3)
  expect(3 "${msg}" ${WHIRL} run ${B} --analysis ${a} --out ${WORK}/bi${a} -q)
endforeach()
expect(0 "" ${WHIRL} build ${B} -o ${WORK}/beyond -q)
expect(1 "t = 0.03678 s: the journal touches" ${WORK}/beyond --analysis 1 --out ${WORK}/bg -q)
expect(3 "t = 0.03678 s: the journal touches" ${WHIRL} run ${B} --analysis 1 --out ${WORK}/bi -q)

# without LAPACK: the declared transient runs and matches; new settings are refused
execute_process(COMMAND ${WHIRL} emit ${J} -o ${WORK}/plain.c -q RESULT_VARIABLE rc)
execute_process(COMMAND ${CC} -O2 -std=c11 -o ${WORK}/plain ${WORK}/plain.c -lm -lpthread
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cc -O2 solver.c -lm does not build:\n${err}")
endif()
expect(0 "" ${WORK}/plain --analysis transient --out ${WORK}/pg -q)
expect(0 "" ${WHIRL} run ${J} --analysis transient --out ${WORK}/pi -q)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/pg/transient/transient.csv
  ${WORK}/pi/transient/transient.csv RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the solver built without LAPACK differs from the interpreter")
endif()
expect(0 "Built without LAPACK" ${WORK}/plain --help)
expect(1 "this solver has no LAPACK" ${WORK}/plain --analysis transient --set JR.speed=3000rpm --out ${WORK}/pg2 -q)

# --sweep on the command line: the same points as the model's own sweep
expect(0 "" ${WHIRL} build ${J} -o ${WORK}/jr -q)
# LAPACK is loaded at the first factorisation the solver did not bake: at
# the model's settings none, so a library that cannot be loaded is not
# noticed; at new settings the run stops, saying why and what to do
expect(0 "" ${CMAKE_COMMAND} -E env WHIRL_LAPACK_LIBRARY=${WORK}/no-such-lapack.so
  ${WORK}/jr --analysis transient --out ${WORK}/nl0 -q)
expect(1 "cannot load LAPACK's dgbtrf_ from .*no-such-lapack.so.*LAPACK could not be loaded"
  ${CMAKE_COMMAND} -E env WHIRL_LAPACK_LIBRARY=${WORK}/no-such-lapack.so
  ${WORK}/jr --analysis transient --set JR.speed=3000rpm --out ${WORK}/nl1 -q)
# a model on bearings alone has K = 0, so its static start's first
# factorisation is singular: that one is baked too (with its info), and
# neither its Newmark nor its RK4 solver loads LAPACK at the model's
# settings (both did before)
file(READ ${SRC}/models/dual_rotor_intershaft.rotor dri)
string(REPLACE "method newmark" "method rk4" dri_rk "${dri}")
file(WRITE ${WORK}/dri_rk.rotor "${dri_rk}")
foreach(m ${SRC}/models/dual_rotor_intershaft.rotor ${WORK}/dri_rk.rotor)
  get_filename_component(name ${m} NAME_WE)
  expect(0 "" ${WHIRL} build ${m} -o ${WORK}/${name} -q)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env WHIRL_LAPACK_LIBRARY=${WORK}/no-such-lapack.so
    ${WORK}/${name} --analysis transient --duration 0.001s --out ${WORK}/${name}-nl -q
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR "${out}${err}" MATCHES "LAPACK|static start")
    message(FATAL_ERROR "${name}'s solver at its settings wanted LAPACK (rc ${rc}):\n${out}${err}")
  endif()
endforeach()
expect(0 "" ${WORK}/jr --analysis sweep --sweep "JR.speed=200rad/s:220rad/s:10rad/s" --out ${WORK}/sw -q)
expect(0 "" ${WORK}/jr --analysis sweep --out ${WORK}/sw2 -q)
file(STRINGS ${WORK}/sw/sweep/sweep.csv a)
file(STRINGS ${WORK}/sw2/sweep/sweep.csv b)
list(LENGTH a na)
if(NOT na EQUAL 4)
  message(FATAL_ERROR "--sweep of 3 points wrote ${na} lines")
endif()
list(SUBLIST b 0 4 b4)
if(NOT "${a}" STREQUAL "${b4}")
  message(FATAL_ERROR "--sweep points differ from the declared sweep's:\n${a}\n${b4}")
endif()

# parameters that are not straight lines, alone or together, are fixed;
# gravity, whose load entries carry round-off, is not
set(I ${SRC}/tests/codegen/interact.rotor)
expect(0 "set at run time \\(--set\\): gg \\[m/s\\^2\\], Q.speed.*kb: enters a function.*kmin: enters a function.*f: acts together with ks.*ks: acts together with f"
  ${WHIRL} build ${I} -o ${WORK}/interact)
same_as_interpreter(interact ${I} gg=2gn "gravity")

# a speed written with a param: the param is set at run time, exactly as the
# interpreter sets it; the speed path, which would replace the expression, is fixed
set(S ${SRC}/tests/codegen/param_speed.rotor)
expect(0 "set at run time \\(--set\\): n \\[rad/s\\], kb.*fixed in this build: P.speed: is written with n: set n instead"
  ${WHIRL} build ${S} -o ${WORK}/param_speed)
same_as_interpreter(param_speed ${S} n=3500rpm "a param speed")

# a reduced model whose speeds change holds its Ω̇ K_st (Tᵀ K_st T) fixed: a param
# that moves G (a disk's Ip) is fixed in the build, one that does not (the rub's
# clearance) is set at run time, exactly as the interpreter sets it
set(R ${SRC}/tests/codegen/reduced_ramp.rotor)
expect(0 "set at run time \\(--set\\): gap \\[m\\].*fixed in this build: ip: moves a gyroscopic matrix of the reduced model"
  ${WHIRL} build ${R} -o ${WORK}/reduced_ramp)
expect(2 "--set ip: moves a gyroscopic matrix of the reduced model.*rebuild: whirl build MODEL --set ip=0.04kg\\*m\\^2"
  ${WORK}/reduced_ramp --set ip=0.04kg*m^2)
same_as_interpreter(reduced_ramp ${R} gap=25um "a reduced model's rub clearance")

# values the model's checker refuses are refused at run time too; units are required
expect(2 "bearing 'BA': 'kxx' must not be negative" ${WORK}/params --set kb=-5e5N/m)
expect(2 "rub 'R': 'clearance' must be positive" ${WORK}/params --set c0=-0.1mm)
expect(2 "'5e5' is a plain number, but kb is N/m" ${WORK}/params --set kb=5e5)
# the last --set of a name wins, in both
expect(0 "" ${WORK}/params --analysis 1 --set kb=6e5N/m --set kb=5e5N/m --out ${WORK}/lg -q)
expect(0 "" ${WHIRL} run ${P} --analysis 1 --set kb=6e5N/m --set kb=5e5N/m --out ${WORK}/li -q)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/lg/transient/transient.csv
  ${WORK}/li/transient/transient.csv RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "repeated --set: the solver and the interpreter differ")
endif()
# --analysis N counts the model's analyses; --sweep labels its own unit
expect(0 "  2  sweep  +line 30" ${WORK}/params --help)
expect(0 "" ${WORK}/params --analysis sweep --sweep P.speed=2000rpm:3000rpm:1000rpm --out ${WORK}/su -q)
file(STRINGS ${WORK}/su/sweep/sweep.csv su)
list(GET su 0 head)
list(GET su 1 row)
if(NOT head MATCHES "^point \\[-\\],P.speed \\[rad/s\\],P.speed.as_written \\[rpm\\],rms" OR NOT row MATCHES "^0,209.439[0-9]*,2000,")
  message(FATAL_ERROR "--sweep table columns: ${head} / ${row}")
endif()

# a C compiler's message about a generated solver names whirl's own source
# and line (#line directives): here a macro breaks the definition of a
# function of runtime/numerics/nl_port.h, so the error must point there
execute_process(COMMAND ${CC} -std=c11 -fsyntax-only "-Dnl_port_gather1=(" ${WORK}/plain.c
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "runtime/numerics/nl_port\\.h:[0-9]+")
  message(FATAL_ERROR "the compiler's message does not name runtime/numerics/nl_port.h:\n${out}${err}")
endif()

# results folders (docs/results.md, "One run, whole"): an empty --out is an
# error, and a folder that is a link, or holds files whirl did not write, is
# refused, saying why, and left as it was
expect(2 "--out needs a folder name" sh -c "'${WORK}/params' --out '' --duration 1ms")
file(MAKE_DIRECTORY ${WORK}/mine ${WORK}/lnk)
file(WRITE ${WORK}/mine/notes.txt "mine\n")
file(CREATE_LINK ${WORK}/mine ${WORK}/lnk/transient SYMBOLIC)
expect(1 "will not replace .*lnk/transient: it is a symbolic link" ${WORK}/params --analysis transient --duration 1ms --out ${WORK}/lnk)
file(RENAME ${WORK}/mine ${WORK}/lnk2)
file(REMOVE ${WORK}/lnk/transient)
file(RENAME ${WORK}/lnk2 ${WORK}/lnk/transient)
expect(1 "will not replace .*lnk/transient: it holds files whirl did not write" ${WORK}/params --analysis transient --duration 1ms --out ${WORK}/lnk)
file(GLOB left RELATIVE ${WORK}/lnk/transient ${WORK}/lnk/transient/*)
if(NOT left STREQUAL "notes.txt")
  message(FATAL_ERROR "a refused run changed the folder: ${left}")
endif()
expect(0 "" ${WORK}/params --analysis transient --duration 1ms --out ${WORK}/ok)
if(NOT EXISTS ${WORK}/ok/transient/transient.csv OR EXISTS ${WORK}/ok/transient.partial)
  message(FATAL_ERROR "the generated solver's run was not swapped into place")
endif()

# a solver flies one maneuver (or none): an analysis flying another is left out, by name
file(READ ${SRC}/models/maneuver_turn.rotor turn_text)
file(WRITE ${WORK}/two_maneuvers.rotor "${turn_text}
analysis transient { maneuver STEADY; duration 2 ms; step 0.2 ms; record R.A; }
analysis transient { duration 2 ms; step 0.2 ms; record R.A; }
")
expect(0 "two_maneuvers.rotor:45: analysis transient flies another maneuver than the solver's first analysis \\(a solver flies one, or none\\); not in the solver.*two_maneuvers.rotor:46: analysis transient flies another maneuver"
  ${WHIRL} emit ${WORK}/two_maneuvers.rotor -o ${WORK}/two_maneuvers.c)
