# What the console summaries print first (docs/results.md, "whirl run"):
# the Campbell table says how many of its speeds it shows, the critical
# speeds are an API 684 report (rad/s beside rpm, AF, unbalance, heavily
# damped apart, separation margins), no damping ratio reads -0.0000, and an
# unbalance response prints its refined peaks with AF (and an frf its peaks, a
# critical speed map its actual critical speeds, a stability analysis its
# level I verdict).  Each pattern fails
# on the summaries before these rules.
#   -DWHIRL=... -DSRC=repo -DWORK=dir
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(expect patterns)
  execute_process(COMMAND ${WHIRL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
    ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "whirl ${ARGN}: exit ${rc}\n${out}${err}")
  endif()
  foreach(pattern ${patterns})
    if(NOT out MATCHES "${pattern}")
      message(FATAL_ERROR "whirl ${ARGN}: output lacks /${pattern}/:\n${out}")
    endif()
  endforeach()
  if(out MATCHES "-0\\.0000")
    message(FATAL_ERROR "whirl ${ARGN}: a damping ratio printed as -0.0000:\n${out}")
  endif()
endfunction()

expect("\\(12 of 41 speeds shown; all of them are in campbell.csv\\);rotor speed \\[rpm, rad/s\\].*R +1X +2 +forward +829.87 +86.90 +13.831[^\n]* yes\n"
  campbell ${SRC}/models/two_disk.rotor --out ${WORK}/tdc)
expect("modes at" modes ${SRC}/models/two_disk.rotor --out ${WORK}/td)
expect("modes at" modes ${SRC}/models/jeffcott.rotor --out ${WORK}/j)
# whirl check's list of the first modes: the undamped Jeffcott rotor's pair
# at sqrt(k/m)/(2 pi) = 31.7264 Hz has damping ratio 0 (it read -0.0000)
expect("31.7264 Hz  backward  damping ratio 0.0000\n[^\n]*31.7264 Hz  forward   damping ratio 0.0000" check ${SRC}/models/jeffcott.rotor)
set(A ${SRC}/tests/cli/api684.rotor)
expect("R +1X +4 +forward +4931.20 +516.39[^\n]* yes\nheavily damped crossings \\(zeta >= 0.2, AF < 2.5: critically damped, not critical speeds\\):;mode 4 at 4931.20 rpm, operating 6000 .. 7000 rpm: margin 17.8 %, required 16.0 %  ok"
  campbell ${A} --out ${WORK}/api)
expect("\\(heavily damped\\)" modes ${A} --speed 3000rpm --out ${WORK}/apim)

# the refined peaks of a lightly damped Jeffcott rotor (zeta = 1e-4, AF = 1/(2 zeta) = 5000)
file(WRITE ${WORK}/light.rotor
  "material steel { density 0 kg/m^3; E 211 GPa; poisson 0.3; }\n"
  "rotor R { speed 1000 rpm;\n"
  "  shaft steel { section 250 mm od 10 mm elements 2; section 250 mm od 10 mm elements 2; }\n"
  "  disk D at 250 mm { mass 1 kg; unbalance 10 g*mm at 0 deg; } }\n"
  "bearing A at R:0 mm { k 1e12 N/m; }\nbearing B at R:500 mm { k 1e12 N/m; }\n"
  "bearing C at R:250 mm { k 0 N/m; c 0.039868580673139709 N*s/m; }\n"
  "analysis unbalance { speeds 1000 rpm .. 3000 rpm step 50 rpm; record R.D; }\n")
expect("1 resonance peak .*R.D +\\[R 1X\\] +1903.58 rpm +major 0.05 +m +x +-90.0 deg +N1..N2 1903.39..1903.77 rpm +AF 5000"
  run ${WORK}/light.rotor --out ${WORK}/light)

# the frf's refined peaks at the four modes of models/gyro_frf.rotor at 8000 rpm,
# the critical speed map's ends and actual criticals, and the level I verdict
expect("frf: 1597 points, 13 peaks.*R.D.x +8000.00 rpm +31.8881 Hz .*R.D.x +8000.00 rpm +48.6032 Hz"
  run ${SRC}/models/gyro_frf.rotor --analysis frf --out ${WORK}/frf)
expect("actual bearings \\(kxx, kyy\\): 829.87 2756.09"
  run ${SRC}/models/compressor_level1.rotor --analysis critical_map --out ${WORK}/ucs)
expect("Q0 = 35882.7 N/m .*QA = 13262.9 N/m: log decrement 0.1076, Q0/QA = 2.71: passes level I"
  run ${SRC}/models/compressor_level1.rotor --analysis stability --out ${WORK}/l1)
