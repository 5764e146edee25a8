# The `towsim` command.
add_executable(towsim main.cc analysis_commands.cc tune_command.cc sweep_command.cc)
target_link_libraries(towsim PRIVATE towsim::engine CLI11::CLI11 towsim_warnings)
# towsim render (cli/render_command.h): pictures through towsim::render.
target_sources(towsim PRIVATE render_command.cc)
target_link_libraries(towsim PRIVATE towsim::render)
