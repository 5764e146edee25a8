# Runs `towsim render` as a user would: Figure-13 snapshots from the scene and from a run,
# frames, a video, and the errors that must come before any work (exit 2, one line).
function(expect_run expected_code)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${expected_code})
    message(FATAL_ERROR "expected exit ${expected_code}, got ${rc}: ${ARGN}\n${out}\n${err}")
  endif()
  set(LAST_ERR "${err}" PARENT_SCOPE)
endfunction()
function(expect_files)
  foreach(f ${ARGN})
    if(NOT EXISTS ${f})
      message(FATAL_ERROR "not written: ${f}")
    endif()
  endforeach()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(SCENE ${SRC}/scenes/paper_head_waves.yaml)
set(SHORT --set simulation.duration=8)
set(F13 figure13_a_trough.png figure13_b_trough_to_crest.png figure13_c_crest.png
        figure13_d_crest_to_trough.png)

# Snapshots, the scene run here (free towing: the only stage of an 8 s run).
expect_run(0 ${TOWSIM} render ${SCENE} ${SHORT} --out ${WORK}/snap --snapshots figure13 --at free
           --size 160x90 --quiet)
list(TRANSFORM F13 PREPEND ${WORK}/snap/ OUTPUT_VARIABLE snaps)
expect_files(${snaps})

# The same from a finished run: same images (the run's rows are interpolated at the same
# instants, so only near-identical, not byte-identical: just check they are written).
expect_run(0 ${TOWSIM} run ${SCENE} ${SHORT} --out ${WORK}/run --quiet)
expect_run(0 ${TOWSIM} render --from-run ${WORK}/run --out ${WORK}/snap_run --snapshots figure13
           --at free --size 160x90 --quiet)
list(TRANSFORM F13 PREPEND ${WORK}/snap_run/ OUTPUT_VARIABLE snaps)
expect_files(${snaps})

# Frames: 0, 0.1, 0.2 s; and a short video through ffmpeg.
expect_run(0 ${TOWSIM} render ${SCENE} ${SHORT} --out ${WORK}/frames --frames --fps 10 --from 0
           --to 0.2 --size 160x90 --camera follow --quiet)
expect_files(${WORK}/frames/frame_00000.png ${WORK}/frames/frame_00002.png)
if(EXISTS ${WORK}/frames/frame_00003.png)
  message(FATAL_ERROR "--to 0.2 at 10 fps wrote a fourth frame")
endif()
expect_run(0 ${TOWSIM} render --from-run ${WORK}/run --out ${WORK}/video --frames --fps 10
           --to 1 --size 160x90 --camera orbit --video ${WORK}/video/run.mp4 --quiet)
file(SIZE ${WORK}/video/run.mp4 video_bytes)
if(video_bytes LESS 1000)
  message(FATAL_ERROR "video too small: ${video_bytes} bytes")
endif()

# A hull from a mesh file in an irregular sea: drawn from that file; Figure-13 snapshots need
# one regular wave and say so.
expect_run(0 ${TOWSIM} render ${SRC}/scenes/wigley_jonswap.yaml --out ${WORK}/wigley --frames
           --fps 10 --from 0 --to 0 --size 160x90 --quiet)
expect_files(${WORK}/wigley/frame_00000.png)
expect_run(2 ${TOWSIM} render ${SRC}/scenes/wigley_jonswap.yaml --out ${WORK}/wigley13
           --snapshots figure13)
if(NOT LAST_ERR MATCHES "needs one regular wave")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()

# The lumped cable: its run writes cable_nodes.csv beside timeseries.csv (the catenary run above
# writes none), and the render draws those nodes, from the run or from the scene run here,
# without the warning a missing file gives; a malformed file is bad input naming its line.
if(EXISTS ${WORK}/run/cable_nodes.csv)
  message(FATAL_ERROR "the catenary run wrote cable_nodes.csv")
endif()
set(LUMPED --set simulation.duration=1 --set cable.model=lumped)
expect_run(0 ${TOWSIM} run ${SCENE} ${LUMPED} --out ${WORK}/lumped --quiet)
expect_files(${WORK}/lumped/timeseries.csv ${WORK}/lumped/cable_nodes.csv)
expect_run(0 ${TOWSIM} render --from-run ${WORK}/lumped --out ${WORK}/lumped_frames --frames
           --fps 10 --from 0.5 --to 0.6 --size 160x90 --camera follow --quiet)
expect_files(${WORK}/lumped_frames/frame_00000.png ${WORK}/lumped_frames/frame_00001.png)
if(LAST_ERR MATCHES "warning")
  message(FATAL_ERROR "unexpected warning: ${LAST_ERR}")
endif()
expect_run(0 ${TOWSIM} render ${SCENE} ${LUMPED} --out ${WORK}/lumped_scene --frames --fps 10
           --from 0.5 --to 0.5 --size 160x90 --camera follow --quiet)
expect_files(${WORK}/lumped_scene/frame_00000.png)
file(COPY ${WORK}/lumped/ DESTINATION ${WORK}/lumped_bad)
file(WRITE ${WORK}/lumped_bad/cable_nodes.csv "t_s,x0_m,z0_m,x1_m,z1_m\n0,1,2,3,4\n0.1,1,2,x,4\n")
expect_run(2 ${TOWSIM} render --from-run ${WORK}/lumped_bad --out ${WORK}/bad --frames)
if(NOT LAST_ERR MATCHES "lumped_bad/cable_nodes.csv:3: x1_m: not a finite number: 'x'")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
file(REMOVE ${WORK}/lumped_bad/cable_nodes.csv)
expect_run(0 ${TOWSIM} render --from-run ${WORK}/lumped_bad --out ${WORK}/lumped_old --frames
           --fps 10 --from 0 --to 0 --size 160x90 --quiet)
if(NOT LAST_ERR MATCHES "cable_nodes.csv is missing .*drawn as the catenary")
  message(FATAL_ERROR "no warning for a lumped run without cable_nodes.csv: ${LAST_ERR}")
endif()

# Six degrees of freedom: a run in bow-quartering waves drawn from its results by the top and
# cable cameras, and a scene with the lumped cable rendered from above as it runs.
set(SIXDOF --set simulation.duration=2 --set simulation.motion=6dof --set waves.heading_deg=135
           --set waves.ramp_time=1)
expect_run(0 ${TOWSIM} run ${SCENE} ${SIXDOF} --out ${WORK}/six --quiet)
foreach(camera top cable side)
  expect_run(0 ${TOWSIM} render --from-run ${WORK}/six --out ${WORK}/six_${camera} --frames
             --fps 10 --from 1.5 --to 1.6 --size 160x90 --camera ${camera} --quiet)
  expect_files(${WORK}/six_${camera}/frame_00000.png ${WORK}/six_${camera}/frame_00001.png)
endforeach()
expect_run(0 ${TOWSIM} render ${SCENE} ${SIXDOF} --set cable.model=lumped --out ${WORK}/six_live
           --frames --fps 10 --from 1 --to 1 --size 160x90 --camera top --quiet)
expect_files(${WORK}/six_live/frame_00000.png)
# A 6-DOF lumped run: cable_nodes.csv has each node's x, y and z, drawn without a warning; the
# same run's file without the y columns (an older towsim's) is drawn with one; a malformed line
# of the 6-DOF layout is bad input naming it.
expect_run(0 ${TOWSIM} run ${SCENE} ${SIXDOF} --set cable.model=lumped --out ${WORK}/six_lumped
           --quiet)
file(STRINGS ${WORK}/six_lumped/cable_nodes.csv six_header LIMIT_COUNT 1)
if(NOT six_header MATCHES "^t_s,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m,")
  message(FATAL_ERROR "6-DOF cable_nodes.csv header: ${six_header}")
endif()
expect_run(0 ${TOWSIM} render --from-run ${WORK}/six_lumped --out ${WORK}/six_lumped_top --frames
           --fps 10 --from 1.5 --to 1.5 --size 160x90 --camera top --quiet)
expect_files(${WORK}/six_lumped_top/frame_00000.png)
if(LAST_ERR MATCHES "warning")
  message(FATAL_ERROR "unexpected warning: ${LAST_ERR}")
endif()
file(COPY ${WORK}/six_lumped/ DESTINATION ${WORK}/six_lumped_old)
file(COPY ${WORK}/lumped/cable_nodes.csv DESTINATION ${WORK}/six_lumped_old)  # x and z only
expect_run(0 ${TOWSIM} render --from-run ${WORK}/six_lumped_old --out ${WORK}/six_lumped_old_top
           --frames --fps 10 --from 0.5 --to 0.5 --size 160x90 --camera top --quiet)
if(NOT LAST_ERR MATCHES "cable_nodes.csv has no y columns .*vertical plane")
  message(FATAL_ERROR "no warning for a 6-DOF run's cable_nodes.csv without y: ${LAST_ERR}")
endif()
file(WRITE ${WORK}/six_lumped_old/cable_nodes.csv
     "t_s,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m\n0,1,2,3,4,5,6\n0.1,1,2,3,4,5\n")
expect_run(2 ${TOWSIM} render --from-run ${WORK}/six_lumped_old --out ${WORK}/bad --frames)
if(NOT LAST_ERR MATCHES "six_lumped_old/cable_nodes.csv:3: 6 fields, the header has 7")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()

# Bad options: exit 2 with one line naming the problem, nothing written.
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --snapshots figure13 --size 10x10)
if(NOT LAST_ERR MATCHES "--size: width and height must be in")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad)
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --snapshots figure13 --frames)
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --snapshots figure12)
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --snapshots figure13 --at V)
if(NOT LAST_ERR MATCHES "--at V: no such stage")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --frames --camera sideways)
if(NOT LAST_ERR MATCHES "--camera: sideways not in {side,follow,orbit,top,cable}")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --frames --from 5 --to 1)
expect_run(2 ${TOWSIM} render --from-run ${WORK}/missing --out ${WORK}/bad --frames)
expect_run(2 ${TOWSIM} render ${SCENE} --out ${WORK}/bad --frames --models ${WORK}/nomodels)
if(NOT LAST_ERR MATCHES "nomodels/ship_hull.obj: cannot load mesh")
  message(FATAL_ERROR "unexpected message: ${LAST_ERR}")
endif()
if(EXISTS ${WORK}/bad)
  message(FATAL_ERROR "a rejected command created its output folder")
endif()
