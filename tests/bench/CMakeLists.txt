find_package(benchmark REQUIRED)
add_executable(towsim_bench bench_main.cc render_bench.cc cable_bench.cc)
target_link_libraries(towsim_bench PRIVATE towsim::study towsim::render benchmark::benchmark
                      towsim_warnings)
# The simulation benchmarks read scenes/paper_head_waves.yaml.
target_compile_definitions(towsim_bench PRIVATE TOWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(towsim_sea_bench sea_bench.cc)  # the 3-D sea vs the planar one: hydro only
target_link_libraries(towsim_sea_bench PRIVATE towsim::hydro benchmark::benchmark_main
                      towsim_warnings)
