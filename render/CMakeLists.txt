# towsim::render — pictures of the towed system.
#   towsim_render_scene: the backend-neutral part (visual scene, models, builder, timeline,
#     PNG); no GL anywhere in it.
#   towsim_render: the OSMesa backend on top of it; the only code that includes GL.
# OSMesa is linked alone: with libGL linked as well, drawing silently does nothing.
towsim_pkg_config_target(towsim::osmesa osmesa REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)

add_library(towsim_render_scene
  visual_scene.cc
  image.cc
  mesh_io.cc
  models.cc
  scene_builder.cc
  timeline.cc
)
add_library(towsim::render_scene ALIAS towsim_render_scene)
towsim_layer_includes(towsim_render_scene)
target_include_directories(towsim_render_scene SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(towsim_render_scene PRIVATE
  TOWSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
# study: the run's files (study/runner.h: cable_nodes.csv's columns and node convention).
target_link_libraries(towsim_render_scene
  PUBLIC towsim::study towsim::sim towsim::meshio
  PRIVATE towsim_warnings)

add_library(towsim_render osmesa_renderer.cc)
add_library(towsim::render ALIAS towsim_render)
target_link_libraries(towsim_render
  PUBLIC towsim::render_scene
  PRIVATE towsim::osmesa towsim_warnings)

# Writes models/*.obj from a scene: towsim_make_models scenes/paper_head_waves.yaml models
add_executable(towsim_make_models make_models.cc)
target_link_libraries(towsim_make_models PRIVATE towsim::render_scene towsim_warnings)
