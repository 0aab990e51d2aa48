# Results of every kind for tests/results (results_csv, results_csv_numpy):
# each analysis of tests/plot/plot_rotor.rotor (a spectrum with its orbits
# and a sweep), the same sweep as a bifurcation, the waterfall of
# models/jeffcott_runup.rotor, and the modes and Campbell diagram of a
# model with two rotors and pedestals (rotor codes in the CSVs); an frf, a
# critical speed map and a stability analysis.
include(${SRC}/tests/support/expect.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
expect(0 "" ${WHIRL} run ${SRC}/tests/plot/plot_rotor.rotor --out ${WORK}/all -q)
file(READ ${SRC}/tests/plot/plot_rotor.rotor text)
string(REPLACE "analysis sweep" "analysis bifurcation" text "${text}")
string(REPLACE "poincare(JR.C);" "poincare(JR.C), spectrum(JR.C);" text "${text}")
file(WRITE ${WORK}/bif.rotor "${text}")
expect(0 "" ${WHIRL} run ${WORK}/bif.rotor --analysis bifurcation --out ${WORK}/bif -q)
expect(0 "" ${WHIRL} run ${SRC}/models/jeffcott_runup.rotor --out ${WORK}/runup -q)
expect(0 "" ${WHIRL} modes ${SRC}/models/dual_rotor.rotor --out ${WORK}/dual -q)
expect(0 "" ${WHIRL} campbell ${SRC}/models/jeffcott.rotor --out ${WORK}/campbell -q)
file(READ ${SRC}/models/dual_rotor.rotor dual)
file(WRITE ${WORK}/dual_g.rotor "${dual}gravity 1 gn;\n")
expect(0 "" ${WHIRL} static ${WORK}/dual_g.rotor --out ${WORK}/static -q)
# frequency response functions, a critical speed map and a stability analysis
expect(0 "" ${WHIRL} run ${SRC}/models/gyro_frf.rotor --analysis frf --out ${WORK}/frf -q)
expect(0 "" ${WHIRL} run ${SRC}/models/compressor_level1.rotor --out ${WORK}/api617 -q)
# results_doc (docs/results.md agrees with the files) needs a file of every
# documented column: the spectrum and waterfall of forces (a rub, a
# bearing), and short transients of the models with each kind of element
# (torsion and axial DOFs, a recorded unbalance and bearing among them).
file(READ ${SRC}/tests/plot/plot_rotor.rotor text)
string(REPLACE "    record JR.C;\n}" "    record JR.C, R1, BA;\n}" text "${text}")
string(REPLACE "record JR.C, R1;" "record JR.C, R1, BA;" text "${text}")
file(WRITE ${WORK}/forces.rotor "${text}")
expect(0 "" ${WHIRL} run ${WORK}/forces.rotor --analysis spectrum --out ${WORK}/forces -q)
file(READ ${SRC}/models/jeffcott_runup.rotor text)
string(REPLACE "record JR.C;" "record JR.C, BA, JR.C.speed;" text "${text}")
file(WRITE ${WORK}/runup_forces.rotor "${text}")
expect(0 "" ${WHIRL} run ${WORK}/runup_forces.rotor --out ${WORK}/runup_forces -q)
file(READ ${SRC}/models/torsion_rub.rotor text)
string(REPLACE "record JR.C, R1;" "record JR.C, R1, JR.unbalance, BA, JR.C.speed;" text "${text}")
file(WRITE ${WORK}/torsion.rotor "${text}")
# a spectrum of a free rotor's spin speed (record R.S.speed;)
file(WRITE ${WORK}/spin_spectrum.rotor "dofs lateral + torsion;
rigid JR { speed 1000 rpm; spin free; mass 10 kg; unbalance 10 g*mm at 0 deg; Id 0.05 kg*m^2;
    Ip 0.08 kg*m^2; station A at -100 mm; station B at 100 mm; station C at 0 mm; }
bearing BA at JR.A { k 5e5 N/m; c 100 N*s/m; }
bearing BB at JR.B { k 5e5 N/m; c 100 N*s/m; }
analysis spectrum { settle 4 rev; keep 16 rev; steps_per_rev 64; record JR.C, JR.C.speed; }
")
expect(0 "" ${WHIRL} run ${WORK}/spin_spectrum.rotor --out ${WORK}/spin_spectrum -q)
foreach(m axial_rub rolling_defect jeffcott_sfd journal_rotor cracked_rotor)
  expect(0 "" ${WHIRL} run ${SRC}/models/${m}.rotor --analysis transient --duration 2ms
    --out ${WORK}/elements/${m} -q)
endforeach()
expect(0 "" ${WHIRL} run ${WORK}/torsion.rotor --duration 2ms --out ${WORK}/elements/torsion -q)
# a harmonic balance branch with its folds (models/jeffcott_rub_hbm.rotor)
expect(0 "" ${WHIRL} run ${SRC}/models/jeffcott_rub_hbm.rotor --analysis hbm --out ${WORK}/hbm -q)
foreach(f all/modes/modes.csv all/modes/mode_shapes.csv all/campbell/campbell.csv
    all/campbell/critical_speeds.csv all/unbalance/unbalance.csv all/transient/transient.csv
    all/sweep/sweep.csv all/sweep/poincare.csv all/spectrum/spectrum.csv
    all/spectrum/orbit.csv bif/bifurcation/sweep.csv bif/bifurcation/bifurcation.csv
    runup/waterfall/waterfall.csv runup/waterfall/tracks.csv dual/modes/mode_shapes.csv
    static/static/deflection.csv static/static/shaft_loads.csv static/static/reactions.csv
    frf/frf/frf.csv api617/critical_map/critical_map.csv api617/critical_map/bearings.csv
    api617/stability/stability.csv hbm/hbm/branch.csv elements/cracked_rotor/transient/transient.csv)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "the run wrote no ${f}")
  endif()
endforeach()
# categorical columns are codes: whirl -1/0/1/2/3, rotors 1.. (0: a pedestal)
file(STRINGS ${WORK}/dual/modes/mode_shapes.csv shapes)
list(GET shapes 0 head)
if(NOT head STREQUAL "mode [-],node [-],rotor [-],z_m [m],x_re [-],x_im [-],y_re [-],y_im [-],major [-],minor [-]")
  message(FATAL_ERROR "mode_shapes.csv header: ${head}")
endif()
file(READ ${WORK}/dual/modes/mode_shapes.csv shapes_text)
string(REGEX MATCHALL "\n1,[0-9]+,2," hp "${shapes_text}")
list(LENGTH hp n_hp)
string(REGEX MATCHALL "\n1,[0-9]+,1," lp "${shapes_text}")
list(LENGTH lp n_lp)
if(n_hp EQUAL 0 OR n_lp EQUAL 0)
  message(FATAL_ERROR "mode_shapes.csv of the dual rotor: ${n_lp} LP (1) and ${n_hp} HP (2) rows of mode 1")
endif()
file(READ ${WORK}/dual/modes/modes.json json)
if(NOT json MATCHES "\"rotors\": \\[\"LP\", \"HP\"\\]")
  message(FATAL_ERROR "modes.json does not list the rotor codes")
endif()
file(STRINGS ${WORK}/dual/modes/modes.csv modes)
foreach(row ${modes})
  if(NOT row MATCHES "^mode" AND NOT row MATCHES "^[0-9]+,[^,]+,[^,]+,[^,]+,[^,]+,[^,]+,(-1|0|1|2|3),")
    message(FATAL_ERROR "modes.csv: the whirl is not a code: ${row}")
  endif()
endforeach()
file(STRINGS ${WORK}/campbell/campbell/critical_speeds.csv crit)
list(GET crit 1 row)
if(NOT row MATCHES "^1,1,[0-9]+,(-1|1),")
  message(FATAL_ERROR "critical_speeds.csv: excitation, order and whirl are not codes: ${row}")
endif()
file(STRINGS ${WORK}/all/sweep/sweep.csv sweep)
list(GET sweep 0 head)
if(NOT head MATCHES "^point \\[-\\],JR.speed \\[rad/s\\],JR.speed.as_written \\[rad/s\\],rms\\(JR.C\\) \\[m\\]")
  message(FATAL_ERROR "sweep.csv header: ${head}")
endif()
