# towsim::engine — the Bullet adapters and world, one concern per file: the solver shortcut,
# the contact-free world, the host frame, the clock, the impulse buffer, the added-mass split,
# each action, the depth PID. Bullet and Eigen only: no scene files, no meshes.
add_library(towsim_engine
  joint_solver.cc
  strip_memory.cc
  contact_free_world.cc
  host_frame.cc
  impulse_buffer.cc
  gravity_action.cc
  added_mass_split.cc
  hydro_body_action.cc
  hydro_body_action_3d.cc
  track_autopilot_action.cc
  catenary_cable_action.cc
  lumped_cable_action.cc
  weight_drive_action.cc
  pid.cc
  depth_sensor.cc
)
add_library(towsim::engine ALIAS towsim_engine)
towsim_layer_includes(towsim_engine)
# Bullet is PUBLIC: the adapters' headers expose its types, and BT_USE_DOUBLE_PRECISION must
# reach every translation unit that sees them.
target_link_libraries(towsim_engine
  PUBLIC towsim::hydro towsim::bullet
  PRIVATE $<BUILD_INTERFACE:towsim_warnings>)
# The Bullet precision towsim was built with travels to every user (engine/bullet_precision.h).
target_compile_definitions(towsim_engine PUBLIC TOWSIM_BULLET_DOUBLE=${TOWSIM_BULLET_DOUBLE})
set_target_properties(towsim_engine PROPERTIES EXPORT_NAME engine)
