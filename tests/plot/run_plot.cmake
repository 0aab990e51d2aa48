# whirl plot on the results of tests/plot/plot_rotor.rotor (every analysis
# kind but the waterfall): the figures exist in each format with the size
# and header of that format; each SVG is well-formed XML (where python3 or
# xmllint can say so) and draws exactly the curves the model implies; the
# scripts read only the analysis's own result files (so a figure shows the
# numbers the run wrote); report.html holds every figure and the tables;
# and the failures are messages with their exit codes, never a failed run.
#   -DWHIRL=... -DMODEL=plot_rotor.rotor -DTWO_DISK=models/two_disk.rotor -DWORK=dir
file(REMOVE_RECURSE ${WORK})
find_program(GNUPLOT gnuplot)
if(NOT GNUPLOT)
  message("gnuplot is not installed (make deps installs gnuplot-nox): skipped")
  return()
endif()
function(whirl expect_rc out_var err_var)
  execute_process(COMMAND ${WHIRL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_rc)
    message(FATAL_ERROR "whirl ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

whirl(0 out err run ${MODEL} --out ${WORK}/res -q)
# a flexible rotor's mode shapes (a rigid rotor's single node has none to draw)
whirl(0 out err modes ${TWO_DISK} --out ${WORK}/flexible -q)
file(RENAME ${WORK}/flexible/modes ${WORK}/res/flexible-modes)
# the two-disk rotor's static deflection under gravity (its shaft figure)
file(READ ${TWO_DISK} two_disk)
file(WRITE ${WORK}/two_disk_g.rotor "${two_disk}gravity 1 gn;\n")
whirl(0 out err static ${WORK}/two_disk_g.rotor --out ${WORK}/flexible -q)
file(RENAME ${WORK}/flexible/static ${WORK}/res/static)
# an frf (three outputs), a critical speed map (four criticals, two bearings)
# and a stability analysis, from the bundled models
get_filename_component(MODELS ${TWO_DISK} DIRECTORY)
whirl(0 out err run ${MODELS}/gyro_frf.rotor --analysis frf --out ${WORK}/frf -q)
file(RENAME ${WORK}/frf/frf ${WORK}/res/frf)
whirl(0 out err run ${MODELS}/compressor_level1.rotor --out ${WORK}/api617 -q)
file(RENAME ${WORK}/api617/critical_map ${WORK}/res/critical_map)
file(RENAME ${WORK}/api617/stability ${WORK}/res/stability)
whirl(0 out err plot ${WORK}/res --format svg)
if(NOT err STREQUAL "")
  message(FATAL_ERROR "whirl plot warned:\n${err}")
endif()

# figure → curves it must draw, from the model (plot_rotor.rotor's comment):
# campbell: 4 modes × (forward, backward) + the 1X line + the markers of
# critical speeds unbalance excites, of those it does not, and of heavily
# damped crossings; modes: the two-disk rotor's 6 modes
# (models/two_disk.rotor's modes analysis), 6 panels × (x, y, semi-major axis,
# and the rotor outline: the shaft's two edges, the disks, the bearings);
# bode: JR.C's semi-major axis, the refined peak of its one resonance
# (the bounce mode) as a point and a label, and its x phase; time: JR.C.x, .y and the
# rub's fn, ft, fx, fy; amplitude: rms, pp, maxforce; spectrum: x and y;
# shaft: the two-disk rotor's deflection, shear and moment, x and y each;
# orbit-JR.C: the orbit and R1's clearance circle (it acts at JR.C);
# orbit-R1: the rub's force f_x against f_y (a recorded force's orbit);
# frf: |H| and phase of three outputs; critical_map: 4 criticals and the two
# bearings' kxx, kyy; stability: the log decrement.
set(figures
  campbell/campbell:12 flexible-modes/modes:42 unbalance/bode:4 unbalance/polar:1
  transient/time:6 transient/orbit-JR.C:2 transient/orbit-R1:1 sweep/amplitude:3 sweep/bifurcation:1
  spectrum/spectrum:2 spectrum/orbit-JR.C:1 static/shaft:6
  frf/frf:6 critical_map/critical_map:8 stability/stability:1)
find_program(PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(XMLLINT xmllint)
set(nfig 0)
foreach(entry ${figures})
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 fig)
  list(GET parts 1 want)
  string(REGEX REPLACE "/.*" "" analysis "${fig}")
  string(REGEX REPLACE ".*/" "" name "${fig}")
  set(svg ${WORK}/res/${analysis}/plots/${name}.svg)
  if(NOT EXISTS ${svg})
    message(FATAL_ERROR "whirl plot did not draw ${svg}")
  endif()
  math(EXPR nfig "${nfig} + 1")
  file(READ ${svg} text)
  if(NOT text MATCHES "<svg[^>]*width=\"1000\" height=\"640\"")
    message(FATAL_ERROR "${svg} is not a 1000×640 SVG")
  endif()
  string(REGEX MATCHALL "<g id=\"gnuplot_plot_[0-9]+[a-z]*\"" curves "${text}")
  list(LENGTH curves got)
  if(NOT got EQUAL want)
    message(FATAL_ERROR "${svg} draws ${got} curves, expected ${want}")
  endif()
  if(PYTHON3)
    execute_process(COMMAND ${PYTHON3} -c "import sys, xml.dom.minidom as m; m.parse(sys.argv[1])" ${svg}
      RESULT_VARIABLE rc ERROR_VARIABLE e)
  elseif(XMLLINT)
    execute_process(COMMAND ${XMLLINT} --noout ${svg} RESULT_VARIABLE rc ERROR_VARIABLE e)
  else()
    set(rc 0)
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${svg} is not well-formed XML:\n${e}")
  endif()
  # the script reads the analysis's own result files, nothing else
  file(READ ${WORK}/res/${analysis}/plots/${name}.svg.gp script)
  string(REGEX MATCHALL "'\\.\\./[^']+'" data "${script}")
  if(NOT data)
    message(FATAL_ERROR "${name}.svg.gp reads no result file")
  endif()
  foreach(d ${data})
    string(REGEX REPLACE "^'\\.\\./(.*)'$" "\\1" d "${d}")
    if(NOT d MATCHES "^[a-z_]+\\.csv$" OR NOT EXISTS ${WORK}/res/${analysis}/${d})
      message(FATAL_ERROR "${name}.svg.gp reads '${d}', not a result file of ${analysis}/")
    endif()
  endforeach()
endforeach()

# the rotor outline under the mode shapes is the two-disk rotor's geometry
# (models/two_disk.rotor): six 250 mm elements of 50 mm outer diameter from
# z = 0 to 1.5 m; disks at 0.5 m and 1 m drawn with sqrt(2 Ip / m), for an
# annulus sqrt(ro² + ri²): sqrt(0.14² + 0.025²) = 0.14221462653 m and
# sqrt(0.175² + 0.025²) = 0.17677669530 m; bearings at 0 and 1.5 m
file(READ ${WORK}/res/flexible-modes/rotor_outline.csv outline)
foreach(row "\n1,1,0,0\\.25,0\\.025000000000000001,0\\.025000000000000001\n"
    "\n1,1,1\\.25,1\\.5,0\\.025000000000000001,0\\.025000000000000001\n"
    "\n1,2,0\\.5,0\\.5,0\\.142214626533[0-9]*,0\\.142214626533[0-9]*\n"
    "\n1,2,1,1,0\\.176776695296[0-9]*,0\\.176776695296[0-9]*\n"
    "\n1,3,0,0,0,0\n" "\n1,3,1\\.5,1\\.5,0,0\n")
  if(NOT outline MATCHES "${row}")
    message(FATAL_ERROR "rotor_outline.csv lacks a row matching ${row}:\n${outline}")
  endif()
endforeach()
string(REGEX MATCHALL "\n1,1," elements "${outline}")
list(LENGTH elements nel)
if(NOT nel EQUAL 6)
  message(FATAL_ERROR "rotor_outline.csv has ${nel} shaft elements, expected 6")
endif()

# the force's orbit reads the rub's f_x and f_y columns of transient.csv
file(STRINGS ${WORK}/res/transient/transient.csv header LIMIT_COUNT 1)
string(REPLACE "," ";" header "${header}")
list(FIND header "R1.fx [N]" cfx)
list(FIND header "R1.fy [N]" cfy)
math(EXPR cfx "${cfx} + 1")
math(EXPR cfy "${cfy} + 1")
file(READ ${WORK}/res/transient/plots/orbit-R1.svg.gp script)
if(NOT script MATCHES "'\\.\\./transient\\.csv' skip [0-9]+ using ${cfx}:${cfy} ")
  message(FATAL_ERROR "orbit-R1 does not draw columns ${cfx}:${cfy} (R1.fx, R1.fy):\n${script}")
endif()

# the clearance circle of R1 around JR.C's orbit: centre the model's
# `offset 0.02 mm, -0.01 mm`, radius its `clearance 0.1 mm` (plot_rotor.rotor),
# to 1e-7 relative (the script prints 17 digits)
file(READ ${WORK}/res/transient/plots/orbit-JR.C.svg.gp script)
set(num "([-+0-9.eE]+)")
if(NOT script MATCHES "'\\+' using \\(${num} \\+ ${num}\\*cos\\(\\$1\\)\\):\\(${num} \\+ ${num}\\*sin")
  message(FATAL_ERROR "orbit-JR.C draws no clearance circle:\n${script}")
endif()
set(dx ${CMAKE_MATCH_1})
set(r1 ${CMAKE_MATCH_2})
set(dy ${CMAKE_MATCH_3})
set(r2 ${CMAKE_MATCH_4})
foreach(check "dx;1.9999998e-05;2.0000002e-05" "dy;-1.0000001e-05;-0.9999999e-05"
              "r1;0.99999990e-04;1.0000001e-04" "r2;0.99999990e-04;1.0000001e-04")
  list(GET check 0 v)
  list(GET check 1 lo)
  list(GET check 2 hi)
  if(NOT (${v} GREATER ${lo} AND ${v} LESS ${hi}))
    message(FATAL_ERROR "clearance circle: ${v} = ${${v}}, expected in (${lo}, ${hi}):\n${script}")
  endif()
endforeach()

# the report: every figure inside the page, the tables filled, the model's hash
file(READ ${WORK}/res/report.html page)
# (a match holds a ';', which a CMake list would split: count them one way)
string(REGEX MATCHALL "<img alt=\"[^\"]*\" src=\"data:image/svg\\+xml.base64,[A-Za-z0-9+/=]+\">" imgs "${page}")
string(REPLACE ";" "" imgs "${imgs}")
string(REGEX MATCHALL "<img alt=" imgs "${imgs}")
list(LENGTH imgs got)
if(NOT got EQUAL nfig)
  message(FATAL_ERROR "report.html holds ${got} figures, expected ${nfig}")
endif()
foreach(caption "Modes \\(modes.csv\\)" "Critical speeds \\(critical_speeds.csv\\)" "Sweep points \\(sweep.csv\\)")
  if(NOT page MATCHES "<caption>${caption}</caption>")
    message(FATAL_ERROR "report.html has no table '${caption}'")
  endif()
endforeach()
string(REGEX MATCH "<caption>Modes[^\n]*\n<tr>[^\n]*\n((<tr>[^\n]*\n)*)</table>" m "${page}")
string(REGEX MATCHALL "<tr>" rows "${CMAKE_MATCH_1}")
list(LENGTH rows got)
if(NOT got EQUAL 6)
  message(FATAL_ERROR "report.html's first modes table has ${got} rows, expected the two-disk rotor's 6")
endif()
file(READ ${WORK}/res/campbell/campbell.json summary) # the first analysis folder
string(REGEX MATCH "\"model_hash\": \"([0-9a-f]+)\"" h "${summary}")
if(NOT page MATCHES "<code class=\"hash\">${CMAKE_MATCH_1}</code>")
  message(FATAL_ERROR "report.html does not carry the model's hash ${CMAKE_MATCH_1}")
endif()
if(EXISTS ${WORK}/res/modes/plots/modes.svg)
  message(FATAL_ERROR "a mode-shape figure of a rigid rotor's single node")
endif()

# PNG (the default) and PDF: the format's signature, and the PNG's size
whirl(0 out err plot ${WORK}/res/campbell --no-report -q)
file(READ ${WORK}/res/campbell/plots/campbell.png head LIMIT 24 HEX)
if(NOT head MATCHES "^89504e470d0a1a0a0000000d49484452000003e800000280$")
  message(FATAL_ERROR "campbell.png is not a 1000×640 PNG: ${head}")
endif()
if(out OR EXISTS ${WORK}/res/campbell/report.html)
  message(FATAL_ERROR "--quiet --no-report printed '${out}' or wrote a report")
endif()
whirl(0 out err plot ${WORK}/res --what bode,polar --format pdf --no-report)
file(READ ${WORK}/res/unbalance/plots/bode.pdf head LIMIT 5 HEX)
if(NOT head STREQUAL "255044462d" OR EXISTS ${WORK}/res/modes/plots/modes.pdf)
  message(FATAL_ERROR "--what bode,polar --format pdf: '${head}', or it drew other figures")
endif()

# failures: messages and exit codes; a run with --plot keeps its status
whirl(1 out err plot ${WORK}/res --what bodé)
if(NOT err MATCHES "unknown figure 'bodé'; the figures are campbell modes bode")
  message(FATAL_ERROR "an unknown figure kind: ${err}")
endif()
whirl(1 out err plot ${WORK}/nothing-here)
if(NOT err MATCHES "holds no results whirl can draw")
  message(FATAL_ERROR "a folder without results: ${err}")
endif()
whirl(2 out err plot ${WORK}/res --format gif)
set(ENV{WHIRL_GNUPLOT} ${WORK}/no-gnuplot)
whirl(4 out err plot ${WORK}/res)
if(NOT err MATCHES "gnuplot is not installed \\(Debian: apt-get install gnuplot-nox\\)")
  message(FATAL_ERROR "without gnuplot: ${err}")
endif()
whirl(0 out err run ${MODEL} --analysis campbell --out ${WORK}/res2 --plot -q)
if(NOT err MATCHES "whirl run --plot: no figures: .*gnuplot is not installed.*the results are complete"
   OR NOT EXISTS ${WORK}/res2/campbell/campbell.csv)
  message(FATAL_ERROR "whirl run --plot without gnuplot: ${err}")
endif()
unset(ENV{WHIRL_GNUPLOT})
whirl(0 out err run ${MODEL} --analysis campbell --out ${WORK}/res3 --plot -q)
if(NOT EXISTS ${WORK}/res3/campbell/plots/campbell.png OR NOT EXISTS ${WORK}/res3/report.html)
  message(FATAL_ERROR "whirl run --plot drew no figures or no report")
endif()
