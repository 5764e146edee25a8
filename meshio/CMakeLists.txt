# towsim::meshio — mesh files (any format assimp reads): hull meshes for the strip model and
# the pictures' models, through one loader.
towsim_pkg_config_target(towsim::assimp assimp REQUIRED)
add_library(towsim_meshio mesh_file.cc hull_mesh_io.cc)
add_library(towsim::meshio ALIAS towsim_meshio)
towsim_layer_includes(towsim_meshio)
target_link_libraries(towsim_meshio
  PUBLIC towsim::hydro
  PRIVATE towsim::assimp $<BUILD_INTERFACE:towsim_warnings>)
set_target_properties(towsim_meshio PROPERTIES EXPORT_NAME meshio)
