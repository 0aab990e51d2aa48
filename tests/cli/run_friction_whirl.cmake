# Newton on the misaligned rotor with a tight rub (issue 14, item 6): the
# sweep points that fail are a physical divergence, stopped with their own
# message, never Newton giving up.
#
#   -DWHIRL=whirl -DSRC=repository -DWORK=dir
#
# models/misaligned_rub.rotor with the clearance at 0.02 mm (the rotor in
# full-annular contact) and three speeds. In full contact the friction
# couples the two directions by a cross-coupled stiffness q = mu k_c; the
# Jeffcott rotor with cross-coupled stiffness whirls when q > c w_n (Vance,
# Zeidan & Murphy, Machinery Vibration and Rotordynamics, 2010). Here
# c = 2 x 200 N s/m and w_n = sqrt((2 x 8e5 + 2e7) N/m / 12 kg) = 1342 rad/s,
# so c w_n = 5.4e5 N/m:
#   mu = 0.1:  q = 2e6 N/m, above: every point diverges, at 128 and at
#              1024 steps a revolution alike (it is not the step);
#   mu = 0.01: q = 2e5 N/m, below: every point completes.
# Before the globalised Newton, such points stopped with "Newton's method
# did not converge" (the issue counted 111 of 141 at 0.02 mm).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SRC}/models/misaligned_rub.rotor model)
string(REPLACE "clearance 0.08 mm" "clearance 0.02 mm" model "${model}")
string(REPLACE "over 400 rad/s .. 700 rad/s step 50 rad/s" "over 400 rad/s .. 600 rad/s step 100 rad/s"
  model "${model}")
if(NOT model MATCHES "clearance 0.02 mm" OR NOT model MATCHES "step 100 rad/s")
  message(FATAL_ERROR "models/misaligned_rub.rotor changed: the test's edits no longer apply")
endif()

function(sweep name text want_rc want_failed)
  file(WRITE ${WORK}/${name}.rotor "${text}")
  execute_process(COMMAND ${WHIRL} run ${WORK}/${name}.rotor --analysis sweep --out ${WORK}/${name}
    -q RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL want_rc)
    message(FATAL_ERROR "${name}: whirl run exited ${rc}, expected ${want_rc}:\n${err}")
  endif()
  file(READ ${WORK}/${name}/sweep/sweep.json json)
  string(JSON failed GET "${json}" failed_points)
  if(NOT failed EQUAL want_failed)
    message(FATAL_ERROR "${name}: ${failed} failed points, expected ${want_failed}")
  endif()
  math(EXPR last "${failed} - 1")
  foreach(i RANGE ${last})
    if(failed EQUAL 0)
      break()
    endif()
    string(JSON e GET "${json}" failures ${i} error)
    if(NOT e MATCHES "^the response diverges at t = .*dry-friction whip" OR e MATCHES "Newton")
      message(FATAL_ERROR "${name}: point ${i} failed otherwise than by divergence: ${e}")
    endif()
  endforeach()
  message(STATUS "${name}: ${failed} of 3 points diverged, as the threshold predicts")
endfunction()

sweep(mu_0.1 "${model}" 4 3)
string(REPLACE "steps_per_rev 128;" "steps_per_rev 1024;" fine "${model}")
sweep(mu_0.1_fine "${fine}" 4 3)
string(REPLACE "friction 0.1;" "friction 0.01;" low "${model}")
if(NOT low MATCHES "friction 0.01;")
  message(FATAL_ERROR "models/misaligned_rub.rotor changed: its rub's friction is not 0.1")
endif()
sweep(mu_0.01 "${low}" 0 0)
