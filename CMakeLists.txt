# whirl — rotor-dynamics language and toolchain.
cmake_minimum_required(VERSION 3.18)
project(whirl VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# Position-independent code everywhere: the Lua module (whirl.so) is made of
# the same libraries as the whirl command.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Warnings fail the build in CI and `make test` (WHIRL_WERROR=ON), never in a
# user's own build: a newer compiler's new warning must not stop it.
option(WHIRL_WERROR "Treat warnings as errors (CI and make test)" OFF)
option(WHIRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WHIRL_FUZZ "Build the libFuzzer target (clang only)" OFF)

add_compile_definitions(_XOPEN_SOURCE=700 WHIRL_VERSION="${PROJECT_VERSION}")
add_compile_options(-Wall -Wextra)
if(WHIRL_WERROR)
  add_compile_options(-Werror)
endif()
# Internal invariants (runtime/base/invariant.h) are checked in the sanitizer
# and Debug builds.
if(WHIRL_SANITIZE OR CMAKE_BUILD_TYPE STREQUAL "Debug")
  add_compile_definitions(WHIRL_CHECK_INVARIANTS)
endif()
# The sanitizer build is optimised at -O1, as AddressSanitizer's documentation
# advises for usable speed: every access the compiled code makes is checked
# (only a load the optimiser removes as unused is not), and the suite's
# tests run 1.5-4x faster under the sanitizers than at -O0.
if(WHIRL_SANITIZE)
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(FLEX 2.6 REQUIRED)
find_package(BISON 3.6 REQUIRED)
find_path(LAPACKE_INCLUDE_DIR lapacke.h PATH_SUFFIXES lapacke)
find_library(LAPACKE_LIB lapacke)
find_library(LAPACK_LIB lapack)
find_library(BLAS_LIB blas)
if(NOT LAPACKE_INCLUDE_DIR OR NOT LAPACKE_LIB OR NOT LAPACK_LIB)
  message(FATAL_ERROR "LAPACKE/LAPACK not found: run 'make deps' (liblapacke-dev liblapack-dev)")
endif()

find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_path(ARPACK_INCLUDE_DIR arpack.h PATH_SUFFIXES arpack)
find_library(ARPACK_LIB arpack)
if(NOT ARPACK_INCLUDE_DIR OR NOT ARPACK_LIB)
  message(FATAL_ERROR "ARPACK-ng not found: run 'make deps' (libarpack2-dev)")
endif()
find_library(FFTW3_LIB fftw3)
if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIB)
  message(FATAL_ERROR "FFTW3 not found: run 'make deps' (libfftw3-dev)")
endif()
find_package(Threads REQUIRED)

# The whirl command links FFTW3, ARPACK-ng and LAPACKE from their
# static libraries where those are installed (libfftw3-dev, libarpack2-dev and
# liblapacke-dev ship them): every command starts 2-4 ms sooner, without
# loading three shared libraries and resolving the symbol tables that
# LAPACKE's and FFTW's BIND_NOW ask for at start (docs/performance.md,
# "whirl modes start-up"). The same code either way; LAPACK and BLAS stay
# shared (the system's choice of BLAS). The Lua module whirl.so and the
# tests (one replaces fftw_malloc) link the shared ones.
option(WHIRL_STATIC_DEPS "Link FFTW3, ARPACK-ng and LAPACKE statically into whirl where installed" ON)
find_library(FFTW3_STATIC_LIB libfftw3.a)
find_library(ARPACK_STATIC_LIB libarpack.a)
find_library(LAPACKE_STATIC_LIB liblapacke.a)
find_path(LUA_INCLUDE_DIR lua.h PATH_SUFFIXES lua5.4 NO_DEFAULT_PATH PATHS /usr/include /usr/local/include)
find_library(LUA_LIB NAMES lua5.4 lua54)
if(NOT LUA_INCLUDE_DIR OR NOT LUA_LIB)
  message(FATAL_ERROR "Lua 5.4 not found: run 'make deps' (liblua5.4-dev)")
endif()

# Every source includes by its path from the repository root
# (#include "runtime/laws/rub.h"); generated sources (the parser, the
# lexer, the embedded solver sources) mirror that layout in the build tree.
# One library per layer (docs/architecture.md); a layer links only the
# layers below it.
include_directories(${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
include(GNUInstallDirs)

# --- base: source places, diagnostics, units, JSON ----------------------------
add_library(whirl_base STATIC runtime/base/diag.c runtime/base/units.c runtime/base/numfmt.c runtime/base/json.c)
target_link_libraries(whirl_base PUBLIC m)

# --- laws and numerics: header-only, shared with generated solvers ------------
add_library(whirl_laws STATIC runtime/laws/kinds.c)
target_link_libraries(whirl_laws PUBLIC whirl_base)
add_library(whirl_numerics INTERFACE)
target_link_libraries(whirl_numerics INTERFACE whirl_base)

# --- io: result files ---------------------------------------------------------
add_library(whirl_io STATIC runtime/io/outfile.c runtime/io/npy.c runtime/io/rowpipe.c runtime/io/table.c
  runtime/io/progress.c runtime/io/runinfo.c runtime/io/runstats.c runtime/io/runwarn.c)
target_link_libraries(whirl_io PUBLIC whirl_base Threads::Threads)

# --- drive: what both back ends run the same way ------------------------------
add_library(whirl_drive STATIC runtime/drive/classify.c runtime/drive/analysis.c
  runtime/drive/summary.c runtime/drive/layout.c runtime/drive/transient.c runtime/drive/steady.c
  runtime/drive/resume.c runtime/drive/sweep.c runtime/drive/memlimit.c
  runtime/drive/static_newton.c)
target_link_libraries(whirl_drive PUBLIC whirl_io whirl_laws whirl_numerics Threads::Threads)

# --- ir: the intermediate representation ---------------------------------------
add_library(whirl_ir STATIC compiler/ir/ir.c compiler/ir/ir_json.c compiler/ir/ir_numbers.c)
target_link_libraries(whirl_ir PUBLIC whirl_laws whirl_base)

# --- grammar: the parser --------------------------------------------------------
set(GEN ${CMAKE_CURRENT_BINARY_DIR}/grammar)
file(MAKE_DIRECTORY ${GEN})
bison_target(whirl_parser grammar/parser.y ${GEN}/parser.c
  DEFINES_FILE ${GEN}/parser.h COMPILE_FLAGS "-Wall -Wno-yacc")
flex_target(whirl_lexer grammar/lexer.l ${GEN}/lexer.c DEFINES_FILE ${GEN}/lexer.h)
add_flex_bison_dependency(whirl_lexer whirl_parser)
# flex's skeleton compares signed and unsigned sizes; that code is not ours.
set_source_files_properties(${FLEX_whirl_lexer_OUTPUTS} PROPERTIES
  COMPILE_OPTIONS "-Wno-sign-compare;-Wno-unused-function;-Wno-unused-parameter")
add_library(whirl_grammar STATIC grammar/ast.c grammar/parse.c grammar/lex_unit.c
  ${BISON_whirl_parser_OUTPUTS} ${FLEX_whirl_lexer_OUTPUTS})
target_include_directories(whirl_grammar PRIVATE ${GEN}) # the generated files' own includes
target_link_libraries(whirl_grammar PUBLIC whirl_base)

# --- compiler: the checker and lowering (text to IR) ---------------------------
add_library(whirl_compiler STATIC
  compiler/eval.c compiler/fields.c compiler/names.c compiler/override.c
  compiler/check.c compiler/check_rotor.c compiler/check_speed.c compiler/check_bearing.c
  compiler/check_coef_table.c compiler/coef_range.c compiler/check_journal.c
  compiler/check_analysis.c compiler/check_element.c compiler/check_crack.c compiler/check_axial.c compiler/check_sim.c
  compiler/check_law.c compiler/magnitude.c compiler/check_damping.c compiler/check_section.c
  compiler/check_modal.c compiler/check_maneuver.c compiler/check_events.c
  compiler/lower.c compiler/dof_order.c compiler/front.c compiler/check_frf.c compiler/check_hbm.c
  compiler/check_api617.c)
target_link_libraries(whirl_compiler PUBLIC whirl_grammar whirl_ir)

# --- runtime: the interpreter (assembly, solvers, analyses) --------------------
add_library(whirl_runtime STATIC
  runtime/assemble.c runtime/eigen.c runtime/arnoldi.c runtime/sturm.c runtime/modal.c runtime/campbell.c runtime/modal_io.c
  runtime/stability.c runtime/spectrum.c runtime/combination.c
  runtime/band.c runtime/nlel.c runtime/tsys.c runtime/events.c runtime/maneuver.c runtime/newmark.c runtime/rk.c runtime/integ.c
  runtime/probe.c runtime/simulation.c runtime/reduce.c runtime/transient.c runtime/unbalance.c
  runtime/dynamic.c runtime/frf.c runtime/api617.c runtime/ucs.c runtime/level1.c
  runtime/peak.c runtime/api684.c runtime/tr_report.c runtime/sweep.c
  runtime/steady.c runtime/steady_spectrum.c runtime/waterfall.c runtime/analysis.c
  runtime/memory.c runtime/buckling.c runtime/modal_damping.c
  runtime/journal_finite.c runtime/statics.c runtime/statics_io.c runtime/statics_nl.c runtime/linearise.c
  runtime/hbm.c runtime/hbm_floquet.c runtime/hbm_trap.c runtime/hbm_cont.c runtime/hbm_run.c
  runtime/hbm_newton.c runtime/hbm_files.c runtime/hbm_torus.c runtime/hbm_torus_run.c runtime/la_guard.c)
target_include_directories(whirl_runtime PUBLIC ${LAPACKE_INCLUDE_DIR} ${FFTW3_INCLUDE_DIR}
  ${ARPACK_INCLUDE_DIR})
# the target whose property WHIRL_STATIC_DEPS is ON (the whirl command) takes the static ones
set(WHIRL_DEP_LIBS ${ARPACK_LIB} ${LAPACKE_LIB} ${FFTW3_LIB})
if(WHIRL_STATIC_DEPS AND FFTW3_STATIC_LIB AND ARPACK_STATIC_LIB AND LAPACKE_STATIC_LIB)
  set(WHIRL_STATIC "$<BOOL:$<TARGET_PROPERTY:WHIRL_STATIC_DEPS>>")
  set(WHIRL_DEP_LIBS "$<IF:${WHIRL_STATIC},${ARPACK_STATIC_LIB};${LAPACKE_STATIC_LIB};${FFTW3_STATIC_LIB};gfortran,${ARPACK_LIB};${LAPACKE_LIB};${FFTW3_LIB}>")
endif()
target_link_libraries(whirl_runtime PUBLIC whirl_ir whirl_drive whirl_io whirl_numerics
  whirl_laws whirl_base "${WHIRL_DEP_LIBS}" ${LAPACK_LIB} ${BLAS_LIB} m
  Threads::Threads ${CMAKE_DL_LIBS})

# --- plot: the figures of results folders, drawn by gnuplot --------------------
add_library(whirl_plot STATIC compiler/plot/plot.c compiler/plot/plot_csv.c compiler/plot/plot_fig.c
  compiler/plot/plot_modal.c compiler/plot/plot_time.c compiler/plot/plot_report.c
  compiler/plot/plot_static.c compiler/plot/plot_api617.c compiler/plot/plot_hbm.c)
target_link_libraries(whirl_plot PUBLIC whirl_io m)

# --- session, the Lua module, the command line -----------------------------------
add_library(whirl_session STATIC compiler/session/session.c compiler/session/session_modal.c
  compiler/session/session_sweep.c)
target_link_libraries(whirl_session PUBLIC whirl_compiler whirl_runtime)

# The Lua API does not link Lua itself: the whirl command links it, and the
# module whirl.so takes it from the interpreter that loads it (one Lua).
add_library(whirl_lua OBJECT compiler/lua/lw_module.c compiler/lua/lw_model.c
  compiler/lua/lw_force.c compiler/lua/lw_sandbox.c
  compiler/lua/lw_analysis.c compiler/lua/lw_table.c compiler/lua/lw_object.c compiler/lua/lw_events.c
  compiler/lua/lw_copy.c compiler/lua/lw_pool.c compiler/lua/lw_map.c compiler/lua/lw_sample.c
  compiler/lua/lw_inplace.c)
target_include_directories(whirl_lua PUBLIC ${LUA_INCLUDE_DIR})
target_link_libraries(whirl_lua PUBLIC whirl_session whirl_plot)
add_library(whirl_lua_module MODULE)
target_link_libraries(whirl_lua_module PRIVATE whirl_lua)
set_target_properties(whirl_lua_module PROPERTIES OUTPUT_NAME whirl PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua)

# --- code generation: the sources a generated solver is made of -------------------
# Pasted in this order, a layer before the layers that use it; within a
# layer, a header is pasted at its first #include (compiler/emit/emit.c), so
# a new law or driver needs no line here.
file(GLOB EMBED_IO RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS runtime/io/*.[ch])
file(GLOB EMBED_NUMERICS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS runtime/numerics/*.h)
file(GLOB EMBED_LAWS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS runtime/laws/*.h)
file(GLOB EMBED_DRIVE RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS runtime/drive/*.[ch])
set(WHIRL_EMBEDDED
  runtime/base/invariant.h runtime/base/dim.h runtime/base/units.h runtime/base/units.c runtime/base/hash.h
  runtime/base/numfmt.h runtime/base/numfmt.c runtime/base/json.h runtime/base/json.c
  ${EMBED_IO} ${EMBED_NUMERICS} ${EMBED_LAWS} ${EMBED_DRIVE}
  compiler/emit/gen/solver_types.h compiler/emit/gen/solver_main.h compiler/emit/gen/solver_step.h
  compiler/emit/gen/solver_main.c compiler/emit/gen/solver_rt.c)
add_executable(embed_tool compiler/emit/embed_tool.c)
set(EMBED_ARGS)
set(EMBED_DEPS)
foreach(f ${WHIRL_EMBEDDED})
  list(APPEND EMBED_ARGS "${f}=${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND EMBED_DEPS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
endforeach()
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/emit_sources.c ${CMAKE_CURRENT_BINARY_DIR}/core_stamp.c
  COMMAND embed_tool ${CMAKE_CURRENT_BINARY_DIR}/emit_sources.c --stamp ${CMAKE_CURRENT_BINARY_DIR}/core_stamp.c ${EMBED_ARGS}
  DEPENDS embed_tool ${EMBED_DEPS} COMMENT "Embedding the generated-solver sources")

# The solver core: the embedded sources a generated solver links rather
# than compiles (every embedded .c but the solver runtime: units, JSON, the
# result writers, the drivers), compiled once here, so `whirl build` emits
# and compiles only the model, its specialised step and the solver runtime
# (docs/codegen.md). Plain -O2 (no sanitizer, no warnings-as-errors: it is
# the same text the libraries above compile) and position-independent, so
# any compiler's solver links it. Found next to the whirl binary in the
# build tree and in LIBDIR/whirl once installed.
set(WHIRL_CORE_SOURCES ${WHIRL_EMBEDDED})
list(FILTER WHIRL_CORE_SOURCES INCLUDE REGEX "\\.c$")
list(REMOVE_ITEM WHIRL_CORE_SOURCES compiler/emit/gen/solver_rt.c)
# newmark_core.h's once-per-run functions, which a linked solver only declares,
# and the Newmark step for any system, which a linked solver of a large model
# calls (compiler/emit/gen/solver_step.h); neither is pasted into a solver
list(APPEND WHIRL_CORE_SOURCES runtime/numerics/newmark_cold.c compiler/emit/gen/solver_step.c)
add_library(whirl_solver_core STATIC ${WHIRL_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/core_stamp.c)
set_target_properties(whirl_solver_core PROPERTIES COMPILE_OPTIONS "-O2" POSITION_INDEPENDENT_CODE ON
  ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_library(whirl_emit STATIC compiler/emit/emit.c compiler/emit/emit_model.c compiler/emit/emit_rk.c
  compiler/emit/emit_analysis.c compiler/emit/emit_params.c compiler/emit/emit_small.c ${CMAKE_CURRENT_BINARY_DIR}/emit_sources.c)
target_link_libraries(whirl_emit PUBLIC whirl_compiler whirl_runtime)

# The commit whirl is built from (whirl --version), refreshed at every build.
add_custom_target(whirl_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compiler/cli/whirl_commit.h -P ${CMAKE_CURRENT_SOURCE_DIR}/compiler/cli/commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/compiler/cli/whirl_commit.h)

add_executable(whirl compiler/cli/main.c compiler/cli/cli.c compiler/cli/cmd_check.c
  compiler/cli/cmd_modal.c compiler/cli/cmd_run.c compiler/cli/cmd_script.c compiler/cli/cmd_emit.c
  compiler/cli/cmd_plot.c
  compiler/cli/cmd_static.c)
target_link_libraries(whirl PRIVATE whirl_lua whirl_emit whirl_session whirl_plot ${LUA_LIB})
set_target_properties(whirl PROPERTIES WHIRL_STATIC_DEPS ON) # FFTW3, ARPACK-ng, LAPACKE (above)
add_dependencies(whirl whirl_commit whirl_solver_core)
# where an installed whirl finds its solver core, from its own folder
file(RELATIVE_PATH WHIRL_CORE_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/whirl)
target_compile_definitions(whirl PRIVATE WHIRL_CORE_FROM_BIN="${WHIRL_CORE_FROM_BIN}")

# The man page, from the commands' --help texts.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/whirl.1
  COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl> -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/whirl.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/compiler/cli/man.cmake
  DEPENDS whirl ${CMAKE_CURRENT_SOURCE_DIR}/compiler/cli/man.cmake COMMENT "Writing the man page whirl.1")
add_custom_target(whirl_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/whirl.1)

# make install / cmake --install: the command, the Lua module where a
# standalone Lua 5.4 looks for it (PREFIX/lib/lua/5.4, as Lua's default
# package.cpath has it), the man page, the models and the documentation.
include(GNUInstallDirs)
set(WHIRL_LUA_CMOD_DIR "lib/lua/5.4" CACHE STRING "Where the Lua module whirl.so is installed")
install(TARGETS whirl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS whirl_lua_module LIBRARY DESTINATION ${WHIRL_LUA_CMOD_DIR})
install(TARGETS whirl_solver_core ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/whirl)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/whirl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/whirl/models)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md LICENSE CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

enable_testing()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()
