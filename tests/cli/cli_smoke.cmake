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
# A wave beyond the breaking limit is refused, a steep one runs with a warning.
expect_run(2 ${TOWSIM} validate ${SCENE} --set waves.height=3 --set waves.length=20)
if(NOT LAST_ERR MATCHES "--set waves.height: H/λ = 0.15 at λ = 20 m exceeds the breaking limit 1/7")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
expect_run(0 ${TOWSIM} validate ${SCENE} --set waves.height=2.5)
if(NOT LAST_ERR MATCHES "warning: waves: a steep wave, H/λ = 0.06944")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
# Bad scene file: exit 2 with file:line:col.
file(WRITE ${WORK}/bad.yaml "waves:\n  height: 0.5\n  lenght: 36\n")
expect_run(2 ${TOWSIM} validate ${WORK}/bad.yaml)
if(NOT LAST_ERR MATCHES "bad.yaml:3:3: waves.lenght: unknown key; did you mean 'length'")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
# Sea states and hulls from files: a JONSWAP run and a mesh hull run; a missing mesh
# file is bad input for validate and run alike, named with its key and path.
expect_run(0 ${TOWSIM} run ${SCENE} --out ${WORK}/jonswap --set simulation.duration=5 --quiet
           --set waves.type=jonswap --set waves.hs=0.5 --set waves.tp=4.8 --set waves.seed=3)
if(NOT EXISTS ${WORK}/jonswap/timeseries.csv)
  message(FATAL_ERROR "the JONSWAP run did not write timeseries.csv")
endif()
file(READ ${WORK}/jonswap/scene.yaml jonswap_scene)
if(NOT jonswap_scene MATCHES "type: jonswap" OR NOT jonswap_scene MATCHES "seed: 3")
  message(FATAL_ERROR "scene.yaml lacks the sea state: ${jonswap_scene}")
endif()
expect_run(0 ${TOWSIM} run ${SCENE} --out ${WORK}/mesh --set simulation.duration=2 --quiet
           --set ship.hull.shape=mesh --set ship.hull.mesh=${SRC}/models/ship_hull.obj)
# A scene file naming its hull file relative to itself, run from another directory.
expect_run(0 ${TOWSIM} run ${SRC}/scenes/wigley_jonswap.yaml --out ${WORK}/wigley --quiet
           --set simulation.duration=2)
foreach(out_option "" "--out;${WORK}/nomesh")
  if(out_option)
    set(cmd run)
  else()
    set(cmd validate)
  endif()
  expect_run(2 ${TOWSIM} ${cmd} ${SCENE} ${out_option} --set ship.hull.shape=mesh
             --set ship.hull.mesh=${WORK}/no_such_hull.obj)
  if(NOT LAST_ERR MATCHES "ship.hull.mesh: [^ ]*no_such_hull.obj: cannot load mesh")
    message(FATAL_ERROR "${cmd}: unexpected message: ${LAST_ERR}")
  endif()
endforeach()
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
# --shape N: the shape as CSV, a header and N points from the bottom end (0,0) to the top end.
expect_run(0 ${TOWSIM} catenary --span-x 21 --span-z 15.5 --length 26.5 --stiffness 10000
           --mass-per-length 0.02 --shape 5)
string(REGEX MATCHALL "\n" rows "${LAST_OUT}")
list(LENGTH rows row_count)
if(NOT row_count EQUAL 6 OR NOT LAST_OUT MATCHES "^s_m,x_m,z_m,tension_N\n0,0,0,[0-9.]+\n"
   OR NOT LAST_OUT MATCHES "\n26.5,21,15.5,[0-9.]+\n$")
  message(FATAL_ERROR "catenary --shape 5: unexpected CSV: ${LAST_OUT}")
endif()
expect_run(2 ${TOWSIM} catenary --span-x 21 --span-z 15.5 --length 26.5 --stiffness 10000
           --mass-per-length 0.02 --shape 1)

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

# Sweeps on a 20 s scene with one target at 5 s.
set(SHORT --set simulation.duration=20 --set "controller.schedule=[{t: 5, z: -15.8}]")
expect_run(0 ${TOWSIM} sweep ${SCENE} --out ${WORK}/sweep --grid controller.kp=-0.03,-0.06
           --grid "vehicle.attach=[0.2,0.4],[0.25,0.4]" ${SHORT} --jobs 2 --quiet)
file(STRINGS ${WORK}/sweep/cases.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "cases.csv: expected a header and 4 cases, got ${n} lines")
endif()
list(GET rows 0 header)
list(GET rows 2 second)
if(NOT header MATCHES "^case,status,controller.kp,vehicle.attach,iae_ms,itae_ms2,max_dev_pct,stage_1_max_dev_pct,stage_1_settling_s")
  message(FATAL_ERROR "cases.csv header: ${header}")
endif()
# Grids nest in the order given: the second case keeps kp and takes the second attach point.
if(NOT second MATCHES "^case_0001,ok,-0.03,\"\\[0.25,0.4\\]\",")
  message(FATAL_ERROR "cases.csv second row: ${second}")
endif()
# Run again: everything is done, nothing runs, the same cases.csv comes out.
file(READ ${WORK}/sweep/cases.csv first_csv)
expect_run(0 ${TOWSIM} sweep ${SCENE} --out ${WORK}/sweep --grid controller.kp=-0.03,-0.06
           --grid "vehicle.attach=[0.2,0.4],[0.25,0.4]" ${SHORT} --jobs 2)
if(NOT LAST_ERR MATCHES "4 of 4 cases already done, running 0")
  message(FATAL_ERROR "resume: ${LAST_ERR}")
endif()
file(READ ${WORK}/sweep/cases.csv again_csv)
if(NOT first_csv STREQUAL again_csv)
  message(FATAL_ERROR "cases.csv changed on an idle resume")
endif()
# A different sweep into the same folder is refused before anything runs.
expect_run(2 ${TOWSIM} sweep ${SCENE} --out ${WORK}/sweep --grid controller.kp=-0.01 ${SHORT})
if(NOT LAST_ERR MATCHES "holds a different sweep")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
# A case that fails (a ship too heavy to float) is reported; the other goes on; exit 3.
expect_run(3 ${TOWSIM} sweep ${SCENE} --out ${WORK}/sweep_fail --grid ship.mass=3867.97,1e6
           ${SHORT} --quiet)
file(STRINGS ${WORK}/sweep_fail/cases.csv rows)
list(GET rows 1 ok_row)
list(GET rows 2 failed_row)
if(NOT ok_row MATCHES "^case_0000,ok," OR NOT failed_row MATCHES "^case_0001,failed \\(exit 2\\),.*float")
  message(FATAL_ERROR "cases.csv of a failing sweep:\n${ok_row}\n${failed_row}")
endif()
# Bad input is refused before any case runs: the key is named.
expect_run(2 ${TOWSIM} sweep ${SCENE} --out ${WORK}/sweep_bad --grid waves.heigth=0.5,1)
if(NOT LAST_ERR MATCHES "waves.heigth: unknown key; did you mean 'height'" OR EXISTS ${WORK}/sweep_bad)
  message(FATAL_ERROR "unexpected: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} sweep ${SCENE} --out ${WORK}/sweep_bad)

# Slurm: the emitted array script runs one task as sbatch would (SLURM_ARRAY_TASK_ID set);
# --collect then reports that case done and the other not run (exit 3).
expect_run(0 ${TOWSIM} sweep ${SCENE} --out ${WORK}/slurm --grid controller.kd=-8.5,-4 ${SHORT}
           --emit slurm --quiet)
file(READ ${WORK}/slurm/sweep.sbatch sbatch)
if(NOT sbatch MATCHES "#SBATCH --array=0-1\n")
  message(FATAL_ERROR "sweep.sbatch: ${sbatch}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env SLURM_ARRAY_TASK_ID=0 bash ${WORK}/slurm/sweep.sbatch
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sweep.sbatch task 0 failed: ${rc}")
endif()
expect_run(3 ${TOWSIM} sweep --collect ${WORK}/slurm --quiet)
file(STRINGS ${WORK}/slurm/cases.csv rows)
list(GET rows 1 r0)
list(GET rows 2 r1)
if(NOT r0 MATCHES "^case_0000,ok,-8.5," OR NOT r1 MATCHES "^case_0001,not run,-4,")
  message(FATAL_ERROR "collect:\n${r0}\n${r1}")
endif()

# Tuning, two simulations of the short scene: the files appear.
expect_run(0 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune --budget 2 ${SHORT} --quiet)
foreach(f tuned.yaml tune_history.csv tune_report.md)
  if(NOT EXISTS ${WORK}/tune/${f})
    message(FATAL_ERROR "tune did not write ${f}")
  endif()
endforeach()
expect_run(0 ${TOWSIM} validate ${WORK}/tune/tuned.yaml)
expect_run(2 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune --objective ise)

# Robust tuning: the worst of two seeds of a JONSWAP sea with a noisy sensor, one seed held out.
# The report says by how much the tuned gains change the held-out mean; tune_seeds.json holds
# every seed's value.
set(IRREGULAR --set waves.type=jonswap --set waves.spectrum_components=4
    --set sensor.depth.noise_std=0.015)
expect_run(0 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune_seeds --budget 2 ${SHORT} ${IRREGULAR}
           --seeds 1:2 --holdout 9 --aggregate worst --quiet)
if(NOT LAST_OUT MATCHES "the worst over 2 seeds \\(1:2;"
   OR NOT LAST_OUT MATCHES "the tuned gains (lower|raise) the held-out mean iae by [0-9.]+ %")
  message(FATAL_ERROR "tune --seeds report:\n${LAST_OUT}")
endif()
file(READ ${WORK}/tune_seeds/tune_seeds.json json)
string(JSON n_tuning LENGTH "${json}" gains tuned tuning per_seed)
string(JSON held_seed GET "${json}" gains start holdout per_seed 0 seed)
string(JSON pct GET "${json}" holdout_improvement_pct against_start mean)
if(NOT n_tuning EQUAL 2 OR NOT held_seed EQUAL 9 OR NOT pct MATCHES "^-?[0-9]")
  message(FATAL_ERROR "tune_seeds.json: ${json}")
endif()
file(STRINGS ${WORK}/tune_seeds/tune_history.csv rows)
list(LENGTH rows n)
list(GET rows 0 header)
if(NOT n EQUAL 5 OR NOT header MATCHES "^evaluation,seed,kp,ki,kd,objective,aggregate,ok,")
  message(FATAL_ERROR "tune_history.csv with seeds: ${rows}")
endif()
# Bad seed lists, an unknown aggregate, and seeds of a scene they do not change: exit 2, the
# option or the keys to set named.
expect_run(2 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune_bad --seeds 8:1)
if(NOT LAST_ERR MATCHES "--seeds: '8:1': a range A:B needs A <= B")
  message(FATAL_ERROR "tune --seeds 8:1: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune_bad --holdout 101,x)
if(NOT LAST_ERR MATCHES "--holdout: 'x': a seed is a whole number")
  message(FATAL_ERROR "tune --holdout 101,x: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune_bad --seeds 1:2 --aggregate median)
expect_run(2 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune_bad --aggregate worst)
if(NOT LAST_ERR MATCHES "--aggregate: needs --seeds")
  message(FATAL_ERROR "tune --aggregate without --seeds: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} tune ${SCENE} --out ${WORK}/tune_bad --seeds 1:2 ${SHORT})
if(NOT LAST_ERR MATCHES "waves.type" OR NOT LAST_ERR MATCHES "sensor.depth.noise_std")
  message(FATAL_ERROR "tune --seeds in a regular sea: ${LAST_ERR}")
endif()

# RAOs: two periods, a CSV with the closed form beside the time domain.
expect_run(0 ${TOWSIM} rao ${SCENE} --out ${WORK}/rao --periods 5,8)
file(STRINGS ${WORK}/rao/rao.csv rows)
list(LENGTH rows n)
list(GET rows 0 header)
if(NOT n EQUAL 3 OR NOT header MATCHES "^period_s,wavelength_m,encounter_period_s,.*heave_rao_closed_form")
  message(FATAL_ERROR "rao.csv: ${rows}")
endif()
# Against a reference table ('#' comments, the head-seas columns for this heading): its values
# interpolated into rao.csv; a table without the columns is bad input, named.
file(WRITE ${WORK}/ref.csv "# a reference\nperiod_s,heave_rao_head,pitch_rao_head\n4,0.8,0.9\n9,1.0,1.0\n")
expect_run(0 ${TOWSIM} rao ${SCENE} --out ${WORK}/rao_ref --periods 5 --reference ${WORK}/ref.csv)
file(STRINGS ${WORK}/rao_ref/rao.csv rows)
list(GET rows 1 row)
if(NOT row MATCHES "^5,.*,0\\.84,0\\.92,1,")
  message(FATAL_ERROR "rao.csv with a reference: ${rows}")
endif()
file(STRINGS ${WORK}/rao_ref/coefficients.csv rows)
list(GET rows 0 header)
if(NOT header MATCHES "^period_s,encounter_frequency_radps,A33_kg,B33_Nspm,A55_kgm2,B55_Nms")
  message(FATAL_ERROR "coefficients.csv: ${rows}")
endif()
file(WRITE ${WORK}/noref.csv "period_s,surge\n4,1\n")
expect_run(2 ${TOWSIM} rao ${SCENE} --out ${WORK}/rao_ref --periods 5 --reference ${WORK}/noref.csv)
if(NOT LAST_ERR MATCHES "noref.csv: no column heave_rao_head or heave_rao")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} rao ${SCENE} --out ${WORK}/rao --periods 5:2:1)
expect_run(2 ${TOWSIM} rao ${SCENE} --out ${WORK}/rao --body tug)

# Stability: the reference box's GM_T, its wall-sided limit (the bilge emerges at 11.84 deg) and
# GZ(heel) beside the wall-sided value up to that limit, in gz.csv; a mesh and an ellipsoid
# hull run too; a missing scene and a bad step are bad input, named.
expect_run(0 ${TOWSIM} stability ${SCENE} --out ${WORK}/stability --heel-max 30 --heel-step 10)
if(NOT LAST_OUT MATCHES "GM_T 0\\.8948 m" OR NOT LAST_OUT MATCHES "wall-sided limit: 11\\.84 deg, where the bilge emerges")
  message(FATAL_ERROR "stability: ${LAST_OUT}")
endif()
file(STRINGS ${WORK}/stability/gz.csv rows)
list(LENGTH rows n)
list(GET rows 0 header)
list(GET rows 2 row10)
list(GET rows 3 row20)
if(NOT n EQUAL 5 OR NOT header MATCHES "^heel_deg,gz_m,gz_wall_sided_m,heave_m,trim_deg,"
   OR NOT row10 MATCHES "^10,0\\.159673,0\\.159673," OR NOT row20 MATCHES "^20,0\\.25[0-9]*,nan,")
  message(FATAL_ERROR "gz.csv: ${rows}")
endif()
expect_run(0 ${TOWSIM} stability ${SCENE} --heel-max 20 --set ship.hull.shape=mesh
           --set ship.hull.mesh=${SRC}/models/ship_hull.obj)
if(NOT LAST_OUT MATCHES "GM_T 0\\.8948 m" OR NOT LAST_OUT MATCHES "10\\.00 +0\\.1597 +-")
  message(FATAL_ERROR "stability, mesh hull: ${LAST_OUT}")
endif()
expect_run(0 ${TOWSIM} stability ${SCENE} --heel-max 20 --free-trim --set ship.hull.shape=ellipsoid)
if(NOT LAST_OUT MATCHES "trim free" OR NOT LAST_OUT MATCHES "wall-sided limit: none")
  message(FATAL_ERROR "stability, ellipsoid hull: ${LAST_OUT}")
endif()
expect_run(2 ${TOWSIM} stability ${WORK}/missing.yaml)
if(NOT LAST_ERR MATCHES "towsim stability: [^ ]*missing.yaml: cannot open scene file")
  message(FATAL_ERROR "stability, missing scene: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} stability ${SCENE} --heel-step 0)
if(NOT LAST_ERR MATCHES "--heel-step: must be > 0")
  message(FATAL_ERROR "stability --heel-step 0: ${LAST_ERR}")
endif()

# A time step too large for the cable: the run stops (exit 3), naming the body, the time and
# the likely cause with the step to use; the rows up to then stay, marked incomplete.
expect_run(3 ${TOWSIM} run ${SCENE} --out ${WORK}/blowup --quiet --set simulation.dt=0.1
           --set simulation.output_interval=0.1 --set controller.period=0.1)
if(NOT LAST_ERR MATCHES "vehicle state .* at t = [0-9.]+ s: the cable's axial spring .* try simulation.dt <= 0.04")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
file(READ ${WORK}/blowup/summary.json summary)
if(NOT summary MATCHES "\"complete\": false")
  message(FATAL_ERROR "summary.json of a stopped run: ${summary}")
endif()
