# towsim::hydro — waves, strip hydrodynamics, lifting surfaces, cable kernels. Eigen only.
add_library(towsim_hydro
  require.cc
  waves.cc
  added_mass.cc
  irregular_waves.cc
  directional_sea.cc
  attitude.cc
  sections.cc
  section_radiation.cc
  hull_mesh.cc
  section_clip.cc
  strip_body.cc
  strip_body_3d.cc
  hydrostatics.cc
  lifting_surface.cc
  catenary.cc
  lumped_cable.cc
  radiation_memory.cc
)
add_library(towsim::hydro ALIAS towsim_hydro)
towsim_layer_includes(towsim_hydro)
target_link_libraries(towsim_hydro PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:towsim_warnings>)
set_target_properties(towsim_hydro PROPERTIES EXPORT_NAME hydro)
