# towsim::engine — scenes, the Bullet adapters and world, the controller and the runner.
add_library(towsim_engine
  scene.cc
  scene_io.cc
  hull_mesh_io.cc
  pid.cc
  stats.cc
  bullet_adapters.cc
  lumped_cable_action.cc
  simulation.cc
  runner.cc
  timeseries.cc
  reproduction.cc
  metrics.cc
  tuning.cc
  rao.cc
)
add_library(towsim::engine ALIAS towsim_engine)
# assimp reads hull meshes (hull_mesh_io.cc); render/ finds it too, for the pictures' models.
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
target_link_libraries(towsim_engine PRIVATE PkgConfig::ASSIMP)
target_include_directories(towsim_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/towsim>)
# Bullet is PUBLIC: bullet_adapters.h exposes its types, and BT_USE_DOUBLE_PRECISION must reach
# every translation unit that sees them.
target_link_libraries(towsim_engine
  PUBLIC towsim::hydro PkgConfig::BULLET
  PRIVATE yaml-cpp PkgConfig::NLOPT towsim_warnings)
# The Bullet precision towsim was built with travels to every user (engine/bullet_precision.h).
target_compile_definitions(towsim_engine PUBLIC TOWSIM_BULLET_DOUBLE=${TOWSIM_BULLET_DOUBLE})
set_target_properties(towsim_engine PROPERTIES EXPORT_NAME engine)
