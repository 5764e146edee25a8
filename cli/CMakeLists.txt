# The `towsim` command.
add_executable(towsim main.cc analysis_commands.cc tune_command.cc sweep_command.cc)
target_link_libraries(towsim PRIVATE towsim::study CLI11::CLI11 towsim_warnings)
# towsim render (cli/render_command.h): pictures through towsim::render, in their own program
# beside `towsim` so that only rendering loads OSMesa and LLVM; `towsim render` runs it.
add_executable(towsim-render render_main.cc render_command.cc)
target_link_libraries(towsim-render PRIVATE towsim::render CLI11::CLI11 towsim_warnings)
add_dependencies(towsim towsim-render)
