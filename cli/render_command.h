// `towsim render`: pictures of a scene or of a finished run — the paper's Figure-13 snapshots,
// PNG image sequences, and videos piped to ffmpeg (docs/rendering.md).
#pragma once

namespace CLI {
class App;
}

namespace towsim::cli {

/// Adds the `render` subcommand to `app`. The command runs from its own callback inside
/// app.parse(); when its exit code is not 0 it ends the process with that code (0 success, 2 bad
/// options or input, 3 the simulation stopped on numerical trouble, 4 output cannot be written,
/// 5 ffmpeg missing or failed, 130 SIGINT or SIGTERM: frames written so far kept, a video
/// finished by ffmpeg or removed); otherwise parse() returns normally and no other subcommand is
/// selected. It installs its own SIGINT and SIGTERM handlers.
void AddRenderCommand(CLI::App& app);

}  // namespace towsim::cli
