// `towsim tune`: finds PID gains for a scene's schedule (study/tuning.h) and reports them
// against the paper's: on the scene, or robustly over seeds, and on held-out seeds.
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
  /// Seed lists (study::ParseSeeds: "1:8", "1,3,5"); empty: none.
  std::string seeds, holdout;
  std::string aggregate;  ///< over the seeds: mean (default, when empty) or worst; needs seeds
  bool quiet = false;
};

/// Writes out_dir/tuned.yaml, tune_history.csv and tune_report.md, and with seeds or holdout
/// seeds tune_seeds.json; returns an exit code (cli/exit_codes.h).
int TuneCommand(const TuneOptions& options);

}  // namespace towsim::cli
