# Runs the towsim command as a user would and checks exit codes and messages.
function(expect_run expected_code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expected_code})
    message(FATAL_ERROR "expected exit ${expected_code}, got ${rc}: ${ARGN}\n${out}\n${err}")
  endif()
  set(LAST_OUT "${out}" PARENT_SCOPE)
  set(LAST_ERR "${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(SCENE ${SRC}/scenes/paper_head_waves.yaml)

expect_run(0 ${TOWSIM} validate ${SCENE})
expect_run(0 ${TOWSIM} run ${SCENE} --out ${WORK}/run --set simulation.duration=5 --quiet)
foreach(f timeseries.csv summary.json scene.yaml)
  if(NOT EXISTS ${WORK}/run/${f})
    message(FATAL_ERROR "run did not write ${f}")
  endif()
endforeach()

# Bad --set: exit 2, the key named.
expect_run(2 ${TOWSIM} run ${SCENE} --out ${WORK}/bad --set waves.height=-1)
if(NOT LAST_ERR MATCHES "--set waves.height: must be >= 0")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
# Bad scene file: exit 2 with file:line:col.
file(WRITE ${WORK}/bad.yaml "waves:\n  height: 0.5\n  lenght: 36\n")
expect_run(2 ${TOWSIM} validate ${WORK}/bad.yaml)
if(NOT LAST_ERR MATCHES "bad.yaml:3:3: waves.lenght: unknown key; did you mean 'length'")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
# Missing scene and unknown option: exit 2.
expect_run(2 ${TOWSIM} run ${WORK}/missing.yaml --out ${WORK}/m)
expect_run(2 ${TOWSIM} run ${SCENE})
expect_run(2 ${TOWSIM} frobnicate)

# The cable alone: JSON with the documented keys.
expect_run(0 ${TOWSIM} catenary --span-x 21 --span-z 15.5 --length 26.5 --stiffness 10000
           --mass-per-length 0.02 --json)
foreach(key force_top_N force_bottom_N tension_top_N tension_bottom_N)
  if(NOT LAST_OUT MATCHES "\"${key}\"")
    message(FATAL_ERROR "catenary --json lacks ${key}: ${LAST_OUT}")
  endif()
endforeach()
expect_run(2 ${TOWSIM} catenary --span-x 21 --span-z 15.5 --length -1 --stiffness 10000
           --mass-per-length 0.02)

# docs/scene-keys.md is `towsim keys` with a title: the two must not drift apart.
expect_run(0 ${TOWSIM} keys)
file(READ ${SRC}/docs/scene-keys.md doc)
string(FIND "${doc}" "${LAST_OUT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "docs/scene-keys.md is out of date: run towsim keys > docs/scene-keys.md (keep the title)")
endif()

# Plots of a run: PNG files (checked by their 8-byte signature), and a clear exit 5 without
# gnuplot. Skipped, loudly, where gnuplot is not installed (scripts/setup-debian.sh installs it).
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  expect_run(0 ${TOWSIM} plot ${WORK}/run)
  foreach(f fig09_depth fig10_ship_heave fig18_tension_towpoint fig20_stage_means)
    file(READ ${WORK}/run/plots/${f}.png sig LIMIT 8 HEX)
    if(NOT sig STREQUAL "89504e470d0a1a0a")
      message(FATAL_ERROR "${f}.png is not a PNG (signature ${sig})")
    endif()
  endforeach()
else()
  message(WARNING "gnuplot not found: towsim plot not tested")
endif()
expect_run(5 ${TOWSIM} plot ${WORK}/run --gnuplot ${WORK}/no-such-gnuplot)
if(NOT LAST_ERR MATCHES "cannot run .*no-such-gnuplot.*gnuplot-nox")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} plot ${WORK}/missing-run)

# The reproduction report needs the paper's 400 s: a 5 s run is refused, naming why.
expect_run(2 ${TOWSIM} report ${WORK}/run)
if(NOT LAST_ERR MATCHES "the run covers 5.0 s; the paper's windows need 0-400 s")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
