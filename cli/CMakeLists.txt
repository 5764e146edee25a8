# The `towsim` command.
add_executable(towsim main.cc)
target_link_libraries(towsim PRIVATE towsim::engine CLI11::CLI11 towsim_warnings)
