# towsim::sim — the towed system: the const model built from a scene, the Bullet world built
# from the model, the one step loop, the sample and its columns, time histories.
add_library(towsim_sim model.cc simulation.cc sample.cc stages.cc step_loop.cc timeseries.cc)
add_library(towsim::sim ALIAS towsim_sim)
towsim_layer_includes(towsim_sim)
target_link_libraries(towsim_sim
  PUBLIC towsim::engine towsim::scene
  PRIVATE towsim::meshio towsim_warnings)
