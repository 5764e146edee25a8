# towsim::study — what is done with runs: the run to files, the paper's reproduction, RAOs,
# PID tuning (NLopt, private here), run metrics and window statistics.
towsim_pkg_config_target(towsim::nlopt nlopt_cxx REQUIRED)
add_library(towsim_study runner.cc reproduction.cc rao.cc tuning.cc metrics.cc stats.cc)
add_library(towsim::study ALIAS towsim_study)
towsim_layer_includes(towsim_study)
target_link_libraries(towsim_study
  PUBLIC towsim::sim
  PRIVATE towsim::nlopt towsim_warnings)
