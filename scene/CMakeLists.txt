# towsim::scene — the scene as settings structs, and scene files (YAML, yaml-cpp): reading,
# validating, writing, the key list.
add_library(towsim_scene scene.cc scene_io.cc)
add_library(towsim::scene ALIAS towsim_scene)
towsim_layer_includes(towsim_scene)
target_link_libraries(towsim_scene
  PUBLIC towsim::engine
  PRIVATE yaml-cpp $<BUILD_INTERFACE:towsim_warnings>)
set_target_properties(towsim_scene PROPERTIES EXPORT_NAME scene)
