// The `towsim` command's exit codes, one list for every subcommand (README, docs/errors.md).
#pragma once

namespace towsim::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;   ///< scene, --set, mesh or command line; nothing ran
inline constexpr int kExitNumerical = 3;  ///< a run (or a sweep's case) stopped; results kept
inline constexpr int kExitOutput = 4;     ///< an output file or folder cannot be written
inline constexpr int kExitTool = 5;       ///< an external tool (gnuplot, ffmpeg) missing or failed
inline constexpr int kExitInterrupted = 130;  ///< SIGINT/SIGTERM; results kept, marked

}  // namespace towsim::cli
