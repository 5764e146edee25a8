// `towsim-render`: the `render` subcommand in its own executable. It alone links OSMesa (and
// with it LLVM, ~60 MB and ~0.1 s to load), so every other `towsim` command starts without
// them; `towsim render ...` hands its arguments to this program (cli/main.cc).
#include <CLI/CLI.hpp>
#include <iostream>

#include "towsim/cli/exit_codes.h"
#include "towsim/cli/render_command.h"

int main(int argc, char** argv) {
  CLI::App app{"towsim: simulator of underwater towed systems (the render command)", "towsim"};
  app.require_subcommand(1);
  towsim::cli::AddRenderCommand(app);  // runs from its callback, exits with its code
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "towsim: " << e.what() << "\nRun 'towsim render --help' for usage.\n";
    return towsim::cli::kExitBadInput;
  }
  return towsim::cli::kExitOk;
}
