# Test suites (ctest): unit, validation (against independent values),
# checker corpus, golden IR, CLI.
add_library(whirl_testlib STATIC support/testlib.c)
target_link_libraries(whirl_testlib PUBLIC whirl_compiler whirl_runtime)

function(whirl_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE whirl_testlib)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

whirl_test(unit_units unit/test_units.c)
whirl_test(unit_rng unit/test_rng.c)
whirl_test(unit_shaft_element unit/test_shaft_element.c)
whirl_test(unit_shaft_sections unit/test_shaft_sections.c)
whirl_test(unit_crack_memo unit/test_crack_memo.c)
whirl_test(unit_dof_order unit/test_dof_order.c)
whirl_test(unit_results_io unit/test_results_io.c)
# A results folder holds one whole run: a full disk (an fsync shim), two runs
# at once, targets whirl did not write (docs/results.md, "One run, whole").
whirl_test(unit_results_folder unit/test_results_folder.c)
whirl_test(unit_spectrum unit/test_spectrum.c)
# Spectral lines named by combinations of rotor speeds (2N2 - N1, N2/4, ...).
whirl_test(unit_combination unit/test_combination.c)
whirl_test(unit_classify unit/test_classify.c)
whirl_test(unit_band unit/test_band.c)
whirl_test(unit_speed_laws unit/test_speed_laws.c)
whirl_test(unit_rub_laws unit/test_rub_laws.c)
whirl_test(unit_sfd unit/test_sfd.c)
whirl_test(unit_cubic unit/test_cubic.c)
whirl_test(unit_rolling unit/test_rolling.c)
# nl_eval's gathers and scatters over T's nonzero terms against the dense
# products, bit for bit, on models reaching each of its shapes.
add_executable(unit_nl_ports unit/test_nl_ports.c)
target_link_libraries(unit_nl_ports PRIVATE whirl_testlib)
add_test(NAME unit_nl_ports COMMAND unit_nl_ports
  ${CMAKE_SOURCE_DIR}/models/dual_rotor_intershaft.rotor ${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor
  ${CMAKE_SOURCE_DIR}/models/axial_rub.rotor ${CMAKE_SOURCE_DIR}/models/torsion_rub.rotor
  ${CMAKE_SOURCE_DIR}/models/cracked_rotor.rotor ${CMAKE_SOURCE_DIR}/models/dual_rotor_rub.rotor
  ${CMAKE_SOURCE_DIR}/models/rolling_rotor.rotor)
whirl_test(unit_angle unit/test_angle.c)
whirl_test(unit_axial_rub unit/test_axial_rub.c)
whirl_test(unit_journal unit/test_journal.c)
whirl_test(unit_invariant unit/test_invariant.c)
whirl_test(unit_deep_chains unit/test_deep_chains.c)
whirl_test(unit_peak unit/test_peak.c)
whirl_test(validation_probe_tilt validation/test_probe_tilt.c)
whirl_test(validation_force_waterfall validation/test_force_waterfall.c)
whirl_test(validation_force_spectrum validation/test_force_spectrum.c)
whirl_test(unit_modal_csv unit/test_modal_csv.c)
whirl_test(unit_coef_table unit/test_coef_table.c)
whirl_test(unit_journal_linear unit/test_journal_linear.c)
whirl_test(unit_numfmt unit/test_numfmt.c)
whirl_test(unit_rowpipe unit/test_rowpipe.c)
whirl_test(validation_jeffcott validation/test_jeffcott.c)
whirl_test(validation_events validation/test_events.c)
# a vibration trip: a trigger switches the speed law to a run-down (Newmark and RK4)
whirl_test(validation_events_trip validation/test_events_trip.c)
whirl_test(validation_beams validation/test_beams.c)
whirl_test(validation_shaft_sections validation/test_shaft_sections.c)
whirl_test(validation_gyroscopic validation/test_gyroscopic.c)
whirl_test(validation_campbell validation/test_campbell.c)
whirl_test(validation_intershaft validation/test_intershaft.c)
whirl_test(validation_newton_cut validation/test_newton_cut.c)
# Newton's iterations on rub contacts: one per steady contact step (quadratic convergence).
whirl_test(validation_newton_rate validation/test_newton_rate.c)
whirl_test(validation_torsion_axial validation/test_torsion_axial.c)
whirl_test(validation_supports validation/test_supports.c)
whirl_test(validation_integrators validation/test_integrators.c)
whirl_test(validation_rub validation/test_rub.c)
# Model reduction: all modes = the full model, convergence within the estimate, a rub to 1 %.
whirl_test(validation_reduce validation/test_reduce.c)
whirl_test(validation_rub_laws validation/test_rub_laws.c)
whirl_test(validation_blade_force validation/test_blade_force.c)
whirl_test(validation_sfd validation/test_sfd.c)
whirl_test(validation_journal validation/test_journal.c)
# The finite-length film against Raimondi & Boyd, grid convergence, the short limit.
whirl_test(validation_journal_finite validation/test_journal_finite.c)
# A rigid rotor on short journals: the oil-whip threshold closed form, modes and time.
whirl_test(validation_journal_whip validation/test_journal_whip.c)
# models/compressor_whip.rotor: the whip onset in a run-up against its modes' threshold.
add_executable(validation_compressor_whip validation/test_compressor_whip.c)
target_link_libraries(validation_compressor_whip PRIVATE whirl_testlib)
add_test(NAME validation_compressor_whip COMMAND validation_compressor_whip
  ${CMAKE_SOURCE_DIR}/models/compressor_whip.rotor)
whirl_test(validation_misalignment validation/test_misalignment.c)
whirl_test(validation_rolling validation/test_rolling.c)
whirl_test(validation_casing validation/test_casing.c)
whirl_test(validation_axial_torsion validation/test_axial_torsion.c)
whirl_test(validation_steady_state validation/test_steady_state.c)
whirl_test(validation_sweep validation/test_sweep.c)
# Maneuvering flight: the frame's terms against closed forms (docs/physics.md §10).
whirl_test(validation_maneuver validation/test_maneuver.c)
whirl_test(validation_maneuver_unbalance validation/test_maneuver_unbalance.c)
whirl_test(validation_bearing_tables validation/test_bearing_tables.c)
whirl_test(validation_spectra validation/test_spectra.c)
whirl_test(validation_unbalance_peaks validation/test_unbalance_peaks.c)
whirl_test(validation_unbalance_loads validation/test_unbalance_loads.c)
whirl_test(validation_static validation/test_static.c)
whirl_test(validation_nl_start validation/test_nl_start.c)
whirl_test(validation_crack validation/test_crack.c)
whirl_test(validation_crack_linear validation/test_crack_linear.c)
whirl_test(validation_static_seals validation/test_static_seals.c)
whirl_test(validation_torque validation/test_torque.c)
whirl_test(validation_torque_buckling validation/test_torque_buckling.c)
whirl_test(validation_accel_gyro validation/test_accel_gyro.c)
whirl_test(validation_modes_equilibrium validation/test_modes_equilibrium.c)
whirl_test(validation_frf validation/test_frf.c)
whirl_test(validation_api617 validation/test_api617.c)
whirl_test(validation_critical_report validation/test_critical_report.c)
whirl_test(validation_settled validation/test_settled.c)
# ROSS (petrobras/ross) published test results on its rotor3: Campbell, static, unbalance, FRFs.
whirl_test(validation_ross validation/test_ross.c)
# The Campbell tests again on the banded Arnoldi solver (forced at every size):
# the same independent values on both eigen paths (issue 14, "Done when").
foreach(t validation_campbell validation_critical_report validation_ross)
  add_test(NAME ${t}_arnoldi COMMAND ${t})
  set_tests_properties(${t}_arnoldi PROPERTIES ENVIRONMENT "WHIRL_EIGEN=arnoldi")
endforeach()
# Harmonic balance, continuation and Floquet stability against closed forms (docs/physics.md §15).
whirl_test(validation_hbm validation/test_hbm.c)
whirl_test(validation_hbm_duffing validation/test_hbm_duffing.c)
whirl_test(validation_hbm_torus validation/test_hbm_torus.c)
add_executable(validation_hbm_trap validation/test_hbm_trap.c)
target_link_libraries(validation_hbm_trap PRIVATE whirl_testlib)
add_test(NAME validation_hbm_trap COMMAND validation_hbm_trap
  ${CMAKE_SOURCE_DIR}/models/dual_rotor_rub.rotor)
add_executable(validation_divergence validation/test_divergence.c)
target_link_libraries(validation_divergence PRIVATE whirl_testlib)
add_test(NAME validation_divergence COMMAND validation_divergence ${CMAKE_SOURCE_DIR})
whirl_test(validation_ramp_order validation/test_ramp_order.c)
whirl_test(validation_damping validation/test_damping.c)
whirl_test(validation_modal_damping validation/test_modal_damping.c)
add_executable(validation_friswell validation/test_friswell.c)
target_link_libraries(validation_friswell PRIVATE whirl_testlib)
add_test(NAME validation_friswell COMMAND validation_friswell ${CMAKE_SOURCE_DIR}/models/two_disk.rotor)

# Every bad file of the checker corpus must give exactly its expected message.
file(GLOB BAD_MODELS ${CMAKE_CURRENT_SOURCE_DIR}/check/bad/*.rotor)
foreach(model ${BAD_MODELS})
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME check_bad_${stem}
    COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl> -DMODEL=${model}
            -DSRC=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check/run_bad.cmake)
endforeach()

# Every bundled model must check cleanly.
file(GLOB GOOD_MODELS ${CMAKE_SOURCE_DIR}/models/*.rotor ${CMAKE_CURRENT_SOURCE_DIR}/check/good/*.rotor)
foreach(model ${GOOD_MODELS})
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME check_good_${stem} COMMAND whirl check ${model})
endforeach()
# The papers' models (models/papers/<paper>/*.rotor), named by their paper.
file(GLOB PAPER_MODELS ${CMAKE_SOURCE_DIR}/models/papers/*/*.rotor)
foreach(model ${PAPER_MODELS})
  get_filename_component(dir ${model} DIRECTORY)
  get_filename_component(paper ${dir} NAME)
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME check_good_paper_${paper}_${stem} COMMAND whirl check ${model})
endforeach()

# Golden IR: `whirl ir` must print exactly the stored JSON.
file(GLOB GOLDEN_MODELS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.rotor)
foreach(model ${GOLDEN_MODELS})
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME golden_ir_${stem}
    COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl> -DMODEL=${model}
            -DSRC=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
endforeach()

# Out of memory at every allocation of the front end is an error, never a crash,
# for every model above (skipped, exit 77, where malloc cannot be interposed:
# sanitizer builds).
add_executable(unit_front_oom unit/test_front_oom.c)
target_link_libraries(unit_front_oom PRIVATE whirl_testlib)
add_test(NAME unit_front_oom
  COMMAND unit_front_oom ${CMAKE_SOURCE_DIR} ${GOOD_MODELS} ${GOLDEN_MODELS} ${BAD_MODELS})
set_tests_properties(unit_front_oom PROPERTIES SKIP_RETURN_CODE 77)

# The fuzz harness's seeds, fixed-seed mutants and past crashes.
add_subdirectory(fuzz)

# Lua: the module's API against known values, error reports, the example scripts.
add_test(NAME lua_api COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_api.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-api)
# A scenario's events from Lua mean the language's (docs/lua.md).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-events)
add_test(NAME lua_events COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_events.lua
  ${CMAKE_SOURCE_DIR}/models/blade_off.rotor ${CMAKE_CURRENT_BINARY_DIR}/lua-events)
# Many runs at once: whirl.map in input order, whirl.sample against the analytic
# distribution of a linear response (docs/lua.md).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-map ${CMAKE_CURRENT_BINARY_DIR}/lua-sample)
add_test(NAME lua_map COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_map.lua
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/mc_jeffcott.rotor ${CMAKE_CURRENT_BINARY_DIR}/lua-map)
# LAPACK on two workers at once: the modes and response of one worker, bit for bit.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-map-lapack)
add_test(NAME lua_map_lapack COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_map_lapack.lua
  ${CMAKE_SOURCE_DIR}/models/papers/dual-rotor-rig/rotor.rotor ${CMAKE_CURRENT_BINARY_DIR}/lua-map-lapack)
add_test(NAME lua_sample COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_sample.lua
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/mc_jeffcott.rotor ${CMAKE_CURRENT_BINARY_DIR}/lua-sample)
# A failed transient keeps its rows in Lua: r, err = m:transient{...} (docs/lua.md).
add_test(NAME lua_failed_transient COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_failed_transient.lua
  ${CMAKE_CURRENT_SOURCE_DIR}/codegen/newton_fails.rotor)
# m:force: the linear rub written in Lua equals the built-in rub (issue 13).
add_test(NAME lua_force COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_lua_force.lua
  ${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor ${CMAKE_CURRENT_BINARY_DIR}/lua-force)
# whirl script --sandbox: no io, os, package, debug, dofile, loadfile, binary load; a model runs.
add_test(NAME lua_sandbox COMMAND whirl script --sandbox ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_sandbox.lua
  ${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor)
# A diverging transient keeps its rows in Lua: r, err (dry-friction whip at a rub).
add_test(NAME lua_diverged_transient COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_diverged_transient.lua ${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor)
# m:hbm{} against the sweep of the same model, and the hysteresis loop's folds.
add_test(NAME lua_hbm COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_hbm.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-hbm)
# m:hbm{} on the 200-DOF dual rotor with a rub (speeds 15 : 11) against its sweep.
add_test(NAME lua_hbm_dual COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_hbm_dual.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-hbm-dual)
# m:hbm{bases} on the inter-shaft rolling-bearing dual rotor (a 2-D torus) against its sweep.
add_test(NAME lua_hbm_torus COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_hbm_torus.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-hbm-torus)
# Maneuvers read, set and flown from Lua (docs/lua.md).
add_test(NAME lua_maneuver COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_maneuver.lua)
add_test(NAME lua_bearing COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_bearing.lua
  ${CMAKE_SOURCE_DIR}/models/compressor_tables.rotor)
add_test(NAME lua_error_model COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/lua/error_model.lua
  "-DPATTERNS=103-spectrum-window-misspelt.rotor:13:41: error: unknown window 'flatop'@@\\^~~~~~@@stack traceback:@@in (local|upvalue|function) 'open_it'@@error_model.lua:7: in main chunk"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/lua/run_error.cmake)
add_test(NAME lua_error_script COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/lua/error_lua.lua
  "-DPATTERNS=error_lua.lua:4: attempt to index a nil value@@stack traceback:@@in (local|upvalue|function) 'inner'@@in (local|upvalue|function) 'outer'"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/lua/run_error.cmake)
# Lua: closed objects, wrong receivers, forged objects, raising callbacks.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-lifetime)
add_test(NAME lua_lifetime COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_lifetime.lua
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/fuzz.rotor
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-lifetime)
# Lua: random call sequences (fixed seed) on every object, closed or not,
# with bad arguments; run from an empty folder, where it writes its results.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-fuzz)
add_test(NAME lua_fuzz_api COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/fuzz_api.lua
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/fuzz.rotor 2500 1
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-fuzz)
file(GLOB EXAMPLE_SCRIPTS ${CMAKE_SOURCE_DIR}/models/*.lua)
foreach(script ${EXAMPLE_SCRIPTS})
  get_filename_component(stem ${script} NAME_WE)
  add_test(NAME lua_example_${stem} COMMAND whirl script ${script}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# Code generation: generated solvers against the interpreter (bit for bit
# at the model's own settings; within a stated bound where a parameter
# reaches the model through an affine map), their command line and errors.
add_executable(csv_close codegen/csv_close.c)
target_link_libraries(csv_close PRIVATE m)
set(CG ${CMAKE_CURRENT_SOURCE_DIR}/codegen)
# Under the sanitizers a generated solver builds and runs about ten times
# slower; there only these run, one for each part of the generated runtime
# (Newmark with a rub, a maneuver, bearings with tables, rolling elements
# with a defect, torsion, params set at run time, an inter-shaft bearing,
# tapered and layered shafts, events, a crack, a reduced model under a ramp). The
# normal build runs every one.
set(WHIRL_CODEGEN_SANITIZED jeffcott_rub maneuver_turn bearing_tables rolling_defect
  torsion_rub params dual_rotor_intershaft tapered_spindle events_bearing crack reduced_ramp)
function(whirl_codegen_test name model analyses)
  if(WHIRL_SANITIZE AND NOT name IN_LIST WHIRL_CODEGEN_SANITIZED)
    return()
  endif()
  add_test(NAME codegen_${name} COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
    -DMODEL=${model} "-DANALYSES=${analyses}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/codegen/${name}
    ${ARGN} -P ${CG}/run_diff.cmake)
endfunction()
# jeffcott_rub as the one self-contained file (whirl build --standalone; under
# the sanitizers the drivers' text is then instrumented in a solver too); every
# other codegen test links the solver core (docs/codegen.md)
whirl_codegen_test(jeffcott_rub ${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor "transient;sweep"
  -DSTANDALONE=1)
whirl_codegen_test(dual_rotor_rub ${CMAKE_SOURCE_DIR}/models/dual_rotor_rub.rotor "transient;sweep")
# a cubic (Duffing) support (runtime/laws/cubic.h)
whirl_codegen_test(duffing_rotor ${CMAKE_SOURCE_DIR}/models/duffing_rotor.rotor "transient")
# a sweep over listed values (tests/codegen/listed_sweep.rotor)
whirl_codegen_test(listed_sweep ${CG}/listed_sweep.rotor "sweep")
# a free spin's recorded speed (tests/codegen/spin_speed.rotor)
whirl_codegen_test(spin_speed ${CG}/spin_speed.rotor "transient")
# a sweep given its own step: samples inside the steps (tests/codegen/free_step_sweep.rotor)
whirl_codegen_test(free_step_sweep ${CG}/free_step_sweep.rotor "sweep")
whirl_codegen_test(golden_jeffcott_rub ${CMAKE_CURRENT_SOURCE_DIR}/golden/jeffcott_rub.rotor "transient")
whirl_codegen_test(runup_rub ${CG}/runup_rub.rotor "transient")
# a small model's written-out band loops in the core's step, through its step
# cuts, bit for bit with their statistics; and which models take them
whirl_codegen_test(small_cut ${CG}/small_cut.rotor "transient")
# their rows keep the products of entries that are 0 but set at run time
whirl_codegen_test(small_zero ${CG}/small_zero.rotor "transient" "-DSETS=cb=300N*s/m")
add_test(NAME codegen_small_step COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/codegen/small_step
  -P ${CG}/small_step.cmake)
# a reduced model (reduce craig_bampton 8): its matrices as data, probes recovered from T
whirl_codegen_test(reduced ${CG}/reduced.rotor "transient;sweep")
# the explicit Runge-Kutta methods (runtime/numerics/rk_core.h in both back ends):
# RK4, DP5(4) with dense output and an RK4 sweep on a rub rotor; DP5(4), RK4 and
# a DP5(4) sweep on a reduced model (reduce modes 8)
whirl_codegen_test(rk_rub ${CG}/rk_rub.rotor "transient;sweep")
whirl_codegen_test(reduced_rk ${CG}/reduced_rk.rotor "transient;sweep")
# RK4's written-out right-hand side keeps the products of entries that are 0
# but set at run time; issue 14's 20-roller dual rotor by RK4 (shared cage
# turns, a defect)
whirl_codegen_test(rk_zero ${CG}/rk_zero.rotor "transient" "-DSETS=cb=300N*s/m")
whirl_codegen_test(intershaft_rk ${CG}/intershaft_rk.rotor "transient")
# maneuvers: a rigid rotor in a profiled turn, and an FE dual rotor with
# torsion, a pedestal and a rub in a profiled turn with pitch and roll rates
whirl_codegen_test(maneuver_turn ${CMAKE_SOURCE_DIR}/models/maneuver_turn.rotor "transient")
whirl_codegen_test(maneuver_dual ${CG}/maneuver_dual.rotor "transient;sweep")
# a maneuver on axial DOFs (dofs all): the axial rows of the frame's terms, gravity turning axial
whirl_codegen_test(maneuver_axial ${CG}/maneuver_axial.rotor "transient")
# the frame's acceleration through a param, set at run time: loads = f₀ + slope·(n − n₀)
# (a sweep: a transient's summary quotes its columns' statistics to the last digit)
whirl_codegen_test(maneuver_dual_set ${CG}/maneuver_dual.rotor "sweep"
  "-DSETS=n=2gn" -DCLOSE=$<TARGET_FILE:csv_close> -DTOL=1e-9)
# bearing and seal mass coefficients: in M, not in the gravity load, in the bearing probes
whirl_codegen_test(bearing_mass ${CG}/bearing_mass.rotor "transient;sweep")
# bearings with tables against speed: the varying terms of Newmark, the static start, probes, a speed sweep
whirl_codegen_test(bearing_tables ${CG}/bearing_tables.rotor "transient;sweep")
whirl_codegen_test(compressor_tables ${CMAKE_SOURCE_DIR}/models/compressor_tables.rotor "transient")
whirl_codegen_test(jeffcott_hertz ${CMAKE_SOURCE_DIR}/models/jeffcott_hertz.rotor "transient;sweep")
whirl_codegen_test(dual_rotor_impact ${CMAKE_SOURCE_DIR}/models/dual_rotor_impact.rotor "transient")
whirl_codegen_test(jeffcott_fan ${CMAKE_SOURCE_DIR}/models/jeffcott_fan.rotor "transient" "-DSETS=FAN_F0=35N")
whirl_codegen_test(jeffcott_sfd ${CMAKE_SOURCE_DIR}/models/jeffcott_sfd.rotor "transient;sweep" "-DSETS=visc=0.03Pa*s")
whirl_codegen_test(misaligned_rub ${CMAKE_SOURCE_DIR}/models/misaligned_rub.rotor "transient;sweep" "-DSETS=alpha=4deg")
whirl_codegen_test(rolling_rotor ${CMAKE_SOURCE_DIR}/models/rolling_rotor.rotor "transient" "-DSETS=gap=5um")
whirl_codegen_test(rolling_defect ${CMAKE_SOURCE_DIR}/models/rolling_defect.rotor "transient" "-DSETS=depth=4um")
whirl_codegen_test(jeffcott_casing ${CMAKE_SOURCE_DIR}/models/jeffcott_casing.rotor "transient;sweep" "-DSETS=mount=5e6N/m")
whirl_codegen_test(dual_rotor_intershaft ${CMAKE_SOURCE_DIR}/models/dual_rotor_intershaft.rotor "transient")
whirl_codegen_test(axial_rub ${CMAKE_SOURCE_DIR}/models/axial_rub.rotor "transient" "-DSETS=mu=0.1")
whirl_codegen_test(journal_rotor ${CMAKE_SOURCE_DIR}/models/journal_rotor.rotor "transient" "-DSETS=visc=0.03Pa*s")
whirl_codegen_test(torsion_rub ${CMAKE_SOURCE_DIR}/models/torsion_rub.rotor "transient" "-DSETS=kt=5000N*m/rad")
whirl_codegen_test(damped_rotor ${CMAKE_SOURCE_DIR}/models/damped_rotor.rotor "transient;sweep")
# event timelines: an unbalance step between two steps (split there), a clearance ramp
whirl_codegen_test(blade_off ${CMAKE_SOURCE_DIR}/models/blade_off.rotor "transient")
whirl_codegen_test(clearance_closure ${CMAKE_SOURCE_DIR}/models/clearance_closure.rotor "transient")
whirl_codegen_test(events_bearing ${CG}/events_bearing.rotor "transient")
# elements disabled and enabled by events: a ring, a spring (K changes); re-armed
# triggers toggling a value (hysteresis)
whirl_codegen_test(events_switch ${CG}/events_switch.rotor "transient")
# a speed law and a maneuver changed by events (a run-up cut by a run-down, then a rise;
# a turn flown in and out): the law's table, the maneuver's profile
whirl_codegen_test(events_laws ${CG}/events_laws.rotor "transient")
# laws switched by triggers: a trip's run-down (a follower with it) and a turn started
whirl_codegen_test(events_trip ${CG}/events_trip.rotor "transient")
whirl_codegen_test(crack ${CG}/crack.rotor "transient;sweep" "-DSETS=a=4mm")
# Rayleigh damping through a param: C = C₀ + slope·(β − β₀), round-off as for params_overrides
# (the sweep: a transient's summary quotes its columns' statistics to the last digit)
whirl_codegen_test(damped_rotor_beta ${CMAKE_SOURCE_DIR}/models/damped_rotor.rotor "sweep"
  "-DSETS=beta=4e-5s" -DCLOSE=$<TARGET_FILE:csv_close> -DTOL=1e-9)
# tapered sections, layers and an axial force: the interpreter's assembly baked; the
# preload through a param: K = K₀ + slope·(P − P₀) (geometric stiffness is linear in P)
whirl_codegen_test(tapered_spindle ${CMAKE_SOURCE_DIR}/models/tapered_spindle.rotor "transient;sweep")
whirl_codegen_test(tapered_spindle_preload ${CMAKE_SOURCE_DIR}/models/tapered_spindle.rotor
  "sweep" "-DSETS=preload=-20kN" -DCLOSE=$<TARGET_FILE:csv_close> -DTOL=1e-9)
whirl_codegen_test(modal_damping ${CG}/modal_damping.rotor "transient;sweep")
whirl_codegen_test(params ${CG}/params.rotor "transient;sweep;bifurcation")
whirl_codegen_test(params_speed ${CG}/params.rotor "transient;sweep" "-DSETS=P.speed=2500rpm")
# stiffness: K = K₀ + slope·(k − k₀), round-off from the assembly's k: 1e-9 of each column's largest value
whirl_codegen_test(params_overrides ${CG}/params.rotor "transient;sweep"
  "-DSETS=kb=6.5e5N/m;c0=0.09mm" -DCLOSE=$<TARGET_FILE:csv_close> -DTOL=1e-9)
# a reduced model under a speed ramp (Newmark and RK4): the reduced Ω̇ K_st is the
# interpreter's Tᵀ K_st T, so the tables are the interpreter's bit for bit
whirl_codegen_test(reduced_ramp ${CG}/reduced_ramp.rotor "transient")
find_program(MPIRUN mpirun)
find_program(MPICC mpicc)
if(MPIRUN AND MPICC)
  add_test(NAME codegen_mpi COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
    -DMODEL=${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor -DANALYSES=sweep -DMPIRUN=${MPIRUN}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/codegen/mpi -P ${CG}/run_diff.cmake)
  set_tests_properties(codegen_mpi PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_plm_rsh_agent=false")
endif()
# a generated solver with bad input, and the emitter's refusals: a dozen solvers built,
# so in the normal build only (under the sanitizers it alone took minutes)
if(NOT WHIRL_SANITIZE)
add_test(NAME codegen_errors COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DCC=${CMAKE_C_COMPILER} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/codegen/errors
  -P ${CG}/run_errors.cmake)
endif()
# With the sanitizers on, the generated solvers are built with them too.
if(WHIRL_SANITIZE)
  get_property(all_tests DIRECTORY PROPERTY TESTS)
  foreach(t ${all_tests})
    if(t MATCHES "^codegen_")
      get_test_property(${t} ENVIRONMENT env)
      if(NOT env)
        set(env "")
      endif()
      list(APPEND env "CFLAGS=-fsanitize=address,undefined -fno-sanitize-recover=all -g -DWHIRL_CHECK_INVARIANTS")
      if(t STREQUAL "codegen_mpi")
        list(APPEND env "ASAN_OPTIONS=detect_leaks=0") # OpenMPI's own allocations at exit
      endif()
      set_tests_properties(${t} PROPERTIES ENVIRONMENT "${env}")
    endif()
  endforeach()
endif()

# Layers: every include between folders points down the table of docs/architecture.md.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/run_layering.cmake)
# Every LAPACK call through runtime/la_guard.h (thread safety with a serial OpenBLAS).
add_test(NAME lint_lapack_guard COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/run_lapack_guard.cmake)
# Where results go: whirl modes and whirl run's modes analysis share a folder,
# and results of another model or other settings are replaced with a note.
add_test(NAME cli_layout COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DMODEL=${CMAKE_SOURCE_DIR}/models/two_disk.rotor -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-layout
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_layout.cmake)
add_test(NAME cli_summaries COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-summaries
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_summaries.cmake)

# No wrong result reported as "completed": failed sweep points, run sizes,
# whole column names, ... in both back ends (docs/results.md).
# A tight rub's failed sweep points are dry-friction whirl, stopped as a
# divergence, never a Newton failure; below the friction threshold none fail.
add_test(NAME cli_friction_whirl COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-friction-whirl
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_friction_whirl.cmake)

add_test(NAME cli_verdicts COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-verdicts
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_verdicts.cmake)

# Out of memory at every allocation of the runtime's analyses (modes, campbell,
# unbalance, frf, transient, sweep, spectrum, waterfall) is an error with a message,
# never a crash or a wrong result, and leaves no result that looks complete
# (skipped, exit 77, where malloc cannot be interposed: sanitizer builds).
add_executable(unit_runtime_oom unit/test_runtime_oom.c)
target_link_libraries(unit_runtime_oom PRIVATE whirl_testlib ${CMAKE_DL_LIBS})
add_test(NAME unit_runtime_oom
  COMMAND unit_runtime_oom ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/runtime-oom)
set_tests_properties(unit_runtime_oom PROPERTIES SKIP_RETURN_CODE 77)

# Installation: the installed tree, the man page and the Lua module loaded
# by require from a Lua host that does not link whirl.
add_executable(lua_host install/lua_host.c)
target_include_directories(lua_host PRIVATE ${LUA_INCLUDE_DIR})
target_link_libraries(lua_host PRIVATE ${LUA_LIB} m)
add_test(NAME lua_module_require COMMAND lua_host $<TARGET_FILE_DIR:whirl_lua_module>
  ${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor ${PROJECT_VERSION})
add_test(NAME install_tree COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-tree -DVERSION=${PROJECT_VERSION}
  -DHOST=$<TARGET_FILE:lua_host> -DSRC=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install.cmake)

# whirl plot: figures and report.html of every analysis kind (gnuplot).
add_test(NAME plot_figures COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DMODEL=${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_rotor.rotor
  -DTWO_DISK=${CMAKE_SOURCE_DIR}/models/two_disk.rotor -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot
  -P ${CMAKE_CURRENT_SOURCE_DIR}/plot/run_plot.cmake)
set_tests_properties(plot_figures PROPERTIES FIXTURES_SETUP plot_results)
# whirl plot on a spectrum that is exactly zero: drawn with a note, not a gnuplot failure.
add_test(NAME plot_zero_spectrum COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DMODEL=${CMAKE_CURRENT_SOURCE_DIR}/plot/zero_spectrum.rotor -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot-zero
  -P ${CMAKE_CURRENT_SOURCE_DIR}/plot/run_plot_zero.cmake)
# ... and its report rendered by a browser, where Chromium is installed
find_program(CHROMIUM NAMES chromium chromium-browser)
if(CHROMIUM)
  add_test(NAME plot_report_chromium COMMAND ${CMAKE_COMMAND} -DCHROMIUM=${CHROMIUM}
    -DPAGE=${CMAKE_CURRENT_BINARY_DIR}/plot/res/report.html
    -DSHOT=${CMAKE_CURRENT_BINARY_DIR}/plot/report-shot.png
    -P ${CMAKE_CURRENT_SOURCE_DIR}/plot/run_report_shot.cmake)
  set_tests_properties(plot_report_chromium PROPERTIES FIXTURES_REQUIRED plot_results)
endif()

# `record JR.C.speed;`: a free spin's speed against omega0 + T t / J.
add_test(NAME lua_speed_probe COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_speed_probe.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-speed-probe)
# A free spin's waterfall: segments at the actual speed, 1X on the actual angle.
add_test(NAME lua_spin_waterfall COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_spin_waterfall.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-spin-waterfall)
# An unbalance response at listed speeds equals the grid's at the same speeds.
add_test(NAME lua_unbalance_speeds COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_unbalance_speeds.lua ${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_rotor.rotor
  ${CMAKE_CURRENT_BINARY_DIR}/lua-unbalance-speeds)
# A steady state given `step H` integrates with H, sampled inside the steps.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua-settle-period)
add_test(NAME lua_settle_period COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_settle_period.lua
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/settle_period.rotor ${CMAKE_CURRENT_BINARY_DIR}/lua-settle-period)
add_test(NAME lua_free_step COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_free_step.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-free-step)
# `record R.D.unbalance;`: the unbalance element's outputs with torsion DOFs.
add_test(NAME lua_unbalance_probe COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_unbalance_probe.lua ${CMAKE_CURRENT_BINARY_DIR}/lua-ubprobe)
# floor, ceil and round in model expressions.
add_test(NAME lua_expr_rounding COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_expr.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-expr)

# Memory grows with the model, not its square (runtime/memory.h): a
# 20 004-DOF shaft's estimate against the band formula, --max-memory and
# max_memory refusing it with the estimate, and a run under ulimit -v 1 GB
# (not with the sanitizers: their shadow memory) giving the hand-computed sag.
add_test(NAME cli_memory COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DMODEL=${CMAKE_CURRENT_SOURCE_DIR}/cli/long_shaft.rotor -DLUA=${CMAKE_CURRENT_SOURCE_DIR}/cli/memory.lua
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-memory -DSANITIZE=${WHIRL_SANITIZE}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_memory.cmake)

# The memory estimate of whirl modes and whirl campbell follows their path: a 2000-DOF shaft's
# lowest modes against the hand value and the peak RSS growth, run under
# a limit its dense solve exceeds; refused where it must fall back, and a
# densely solved model refused before it starts.
add_test(NAME cli_modes_memory COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DMODEL=${CMAKE_SOURCE_DIR}/bench/models/long_shaft_2000.rotor
  -DDENSE=${CMAKE_SOURCE_DIR}/models/dual_rotor.rotor
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-modes-memory -DSANITIZE=${WHIRL_SANITIZE}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_modes_memory.cmake)

# Never outside --out, never over what is not whirl's, one run per folder:
# degenerate names, links and pipes as targets, a resume through ./MODEL,
# and a real full disk where a tmpfs can be mounted (docs/results.md).
add_test(NAME cli_folders COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DMODEL=${CMAKE_SOURCE_DIR}/models/jeffcott_rub.rotor -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-folders
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_folders.cmake)

# modes about the static equilibrium: whirl modes/campbell --about, check, Lua.
add_test(NAME cli_about COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-about -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_about.cmake)

# a reduced model: the summary's reduction block, a rub's steady pp to 1 %, emit's note.
add_test(NAME cli_reduce COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-reduce -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_reduce.cmake)

# a seal left out of the static analysis: whirl run, static.json, m:static.
add_test(NAME cli_static_seals COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-static-seals
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_static_seals.cmake)

# whirl static, whirl run's static analysis, m:static (docs/analyses.md).
add_test(NAME cli_static COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-static
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_static.cmake)
# A transient held up only by nonlinear elements says it starts from zero.
add_test(NAME cli_start_at_zero COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-start-at-zero
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_start_at_zero.cmake)

# r:plot(): a Lua result's folder drawn by gnuplot.
add_test(NAME lua_plot COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_plot.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-plot)
# m:transient{out = DIR}: the results folder written, its numbers those returned.
add_test(NAME lua_transient_out COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_transient_out.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-transient-out)

# The spectrum of a bearing's force on a linear Jeffcott rotor against the
# closed forms of its 1X line.
add_test(NAME lua_force_spectrum COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_force_spectrum.lua ${CMAKE_CURRENT_BINARY_DIR}/lua-force-spectrum)
# Lua analysis methods refuse options that are not a table.
add_test(NAME lua_args COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_args.lua)

# Every CSV whirl writes is numbers under "name [unit]" headers, categorical
# columns as codes (docs/results.md, "CSV tables"): checked by a C reader on
# results of every kind, and loaded with numpy (and pandas) where the
# Debian python3-numpy is installed (skipped, exit 77, where it is not).
add_executable(csv_numbers results/csv_numbers.c)
add_test(NAME results_csv_make COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/results-csv
  -P ${CMAKE_CURRENT_SOURCE_DIR}/results/run_csv.cmake)
set_tests_properties(results_csv_make PROPERTIES FIXTURES_SETUP results_csv)
add_test(NAME results_csv COMMAND csv_numbers ${CMAKE_CURRENT_BINARY_DIR}/results-csv)
set_tests_properties(results_csv PROPERTIES FIXTURES_REQUIRED results_csv)
# docs/results.md agrees with the files: every documented file and column
# is in the results of the bundled models, with its unit, and every column
# a CSV has is documented.
add_executable(doc_columns results/doc_columns.c)
add_test(NAME results_doc COMMAND doc_columns ${CMAKE_SOURCE_DIR}/docs/results.md
  ${CMAKE_CURRENT_BINARY_DIR}/results-csv)
set_tests_properties(results_doc PROPERTIES FIXTURES_REQUIRED results_csv)
find_program(SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SYSTEM_PYTHON3)
  add_test(NAME results_csv_numpy COMMAND ${SYSTEM_PYTHON3}
    ${CMAKE_CURRENT_SOURCE_DIR}/results/csv_numpy.py ${CMAKE_CURRENT_BINARY_DIR}/results-csv)
  set_tests_properties(results_csv_numpy PROPERTIES FIXTURES_REQUIRED results_csv
    SKIP_RETURN_CODE 77)
endif()

# --set on whole-number fields of named blocks (elements, blades).
add_test(NAME cli_set_counts COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-set-counts
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_set_counts.cmake)
# --set on a rub's sector (a range) and offset (a pair): the same bytes as
# the values written in the model, from the command line and m:set.
add_test(NAME cli_set_ranges COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-set-ranges
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_set_ranges.cmake)
# --set on a table-valued field (a clearance profile), in the table syntax.
add_test(NAME cli_set_table COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-set-table
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_set_table.cmake)
# hertz_constant K (N/m^n) gives the forces of contact F at P with K = F / P^n.
add_test(NAME cli_hertz_constant COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DCLOSE=$<TARGET_FILE:csv_close> -DSRC=${CMAKE_SOURCE_DIR}
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-hertz-constant -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_hertz_constant.cmake)
# Sweeps over listed values and over one value equal the range sweep's points.
add_test(NAME cli_sweep_values COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-sweep-values
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_sweep_values.cmake)

# --set on analysis fields, --duration and --step: the edited model's results.
add_test(NAME cli_set_analysis COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-set-analysis
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_set_analysis.cmake)
# The banded Arnoldi modes against the dense solver on bundled models.
add_executable(validation_arnoldi validation/test_arnoldi.c)
target_link_libraries(validation_arnoldi PRIVATE whirl_testlib)
add_test(NAME validation_arnoldi COMMAND validation_arnoldi ${CMAKE_SOURCE_DIR}/models)
# The first 10 modes of a 2000-DOF shaft (banded Arnoldi and the inertia
# count, as whirl modes runs them) against the Timoshenko closed form.
add_executable(validation_long_shaft validation/test_long_shaft.c)
target_link_libraries(validation_long_shaft PRIVATE whirl_testlib)
add_test(NAME validation_long_shaft_modes COMMAND validation_long_shaft
  ${CMAKE_SOURCE_DIR}/bench/models/long_shaft_2000.rotor)
# models/dual_rotor_intershaft.rotor passes its step checks: its steps resolve the
# fan's order-72 harmonic, and the defect's line sits on its exact bin.
add_test(NAME cli_bundled_intershaft COMMAND ${CMAKE_COMMAND} -DWHIRL=$<TARGET_FILE:whirl>
  -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-bundled-intershaft
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_bundled_intershaft.cmake)
# A speed probe in a spectrum: the steady record keeps the spin speed as one
# signal, against a free rotor's analytic speed (constant, and a run-up).
add_test(NAME lua_speed_spectrum COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_speed_spectrum.lua ${CMAKE_CURRENT_BINARY_DIR}/lua-speed-spectrum)
# A speed probe in a waterfall: a triangle-wave speed law's odd harmonics
# against their closed form.
add_test(NAME lua_speed_waterfall COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_speed_waterfall.lua ${CMAKE_CURRENT_BINARY_DIR}/lua-speed-waterfall)

# Every benchmark of `make bench` once on its smallest models (bench/smoke.sh,
# no timing asserted): a benchmark that stops running fails here; the
# hand-written baseline's end state is compared with the interpreter's.
if(NOT WHIRL_SANITIZE)
  add_test(NAME bench_smoke COMMAND ${CMAKE_SOURCE_DIR}/bench/smoke.sh ${CMAKE_BINARY_DIR})
endif()
# Paper reproductions (docs/validation/): each paper's key numbers on its
# model in models/papers/, reduced runs; `make papers` runs the full scenarios.
add_test(NAME paper_misalignment_rub_criticals COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_misalignment_rub.lua ${CMAKE_SOURCE_DIR}/models
  ${CMAKE_CURRENT_BINARY_DIR}/paper-misalignment-rub)
add_test(NAME paper_axial_rub_friction COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_axial_rub.lua ${CMAKE_SOURCE_DIR}/models)
add_test(NAME paper_synchronous_impact_criticals COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_synchronous_impact.lua ${CMAKE_SOURCE_DIR}/models criticals
  ${CMAKE_CURRENT_BINARY_DIR}/paper-synchronous-impact-criticals)
add_test(NAME paper_synchronous_impact_fan COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_synchronous_impact.lua ${CMAKE_SOURCE_DIR}/models fan
  ${CMAKE_CURRENT_BINARY_DIR}/paper-synchronous-impact-fan)
# Paper 3, the dual-rotor rig: the fitted layout's masses and frequencies,
# and the combination lines of the intermittent rub at the rub and a support.
add_test(NAME paper_dual_rotor_rig_layout COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_dual_rotor_rig.lua ${CMAKE_SOURCE_DIR}/models
  ${CMAKE_CURRENT_BINARY_DIR}/paper-dual-rotor-rig-layout modes $<TARGET_FILE:whirl>)
# Under the sanitizers these two Lua scenarios take 14 and 20 s (ten times
# the normal build) and run C paths the sanitized spectrum, sweep and
# maneuver tests already cover: the normal build runs them.
if(NOT WHIRL_SANITIZE)
  add_test(NAME paper_dual_rotor_rig_combinations COMMAND whirl script
    ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_dual_rotor_rig.lua ${CMAKE_SOURCE_DIR}/models
    ${CMAKE_CURRENT_BINARY_DIR}/paper-dual-rotor-rig-combinations combinations)
endif()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/paper-maneuver-rub)
add_test(NAME paper_maneuver_rub_offsets COMMAND whirl script
  ${CMAKE_CURRENT_SOURCE_DIR}/papers/test_maneuver_rub.lua ${CMAKE_SOURCE_DIR}/models
  ${CMAKE_CURRENT_BINARY_DIR}/paper-maneuver-rub)
# The whole scenario takes minutes (`make papers`): its quick form, three
# speeds with short settling, ends on the scenario's own assertion.
if(NOT WHIRL_SANITIZE)
  add_test(NAME paper_maneuver_rub_quick COMMAND whirl script
    ${CMAKE_SOURCE_DIR}/models/papers/maneuver-rub/scenario.lua quick
    ${CMAKE_CURRENT_BINARY_DIR}/paper-maneuver-rub/quick)
endif()

# The compiled model that m:set changes in place (docs/lua.md): after sets
# of a law parameter, a speed, bearing coefficients and the unbalance, every
# analysis equals a fresh load bit for bit; an element count compiles again.
add_test(NAME lua_set_inplace COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_set_inplace.lua
  ${CMAKE_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/lua-set-inplace)
# m:get and m:info from the kept compilation: the answers of a fresh load, bit for bit
add_test(NAME lua_get_kept COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_get_kept.lua
  ${CMAKE_SOURCE_DIR}/models ${CMAKE_CURRENT_BINARY_DIR}/lua-get-kept)

# Speed laws changed by events (docs/language.md, events): a constant
# deceleration from t0 against w0 − a(t − t0), the rows before t0 those of
# the model without it, a ramp cut by a run-down, m:events{} as the file.
add_test(NAME lua_speed_events COMMAND whirl script ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_speed_events.lua
  ${CMAKE_CURRENT_BINARY_DIR}/lua-speed-events)
