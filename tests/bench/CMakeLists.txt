find_package(benchmark REQUIRED)
add_executable(towsim_bench bench_main.cc)
target_link_libraries(towsim_bench PRIVATE towsim::engine benchmark::benchmark towsim_warnings)
