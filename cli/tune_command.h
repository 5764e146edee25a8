// `towsim tune`: finds PID gains for a scene's schedule (study/tuning.h) and reports them
// against the paper's.
#pragma once

#include <string>
#include <vector>

namespace towsim::cli {

struct TuneOptions {
  std::string scene_path, out_dir;
  std::vector<std::string> sets;
  int budget = 60;
  std::string objective = "iae";
  std::string algorithm = "bobyqa";
  bool quiet = false;
};

/// Writes out_dir/tuned.yaml, tune_history.csv and tune_report.md; returns an exit code.
int TuneCommand(const TuneOptions& options);

}  // namespace towsim::cli
