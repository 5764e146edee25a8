// `towsim sweep`: many runs of one scene with parameters varied over a grid or a case list, in
// parallel processes on this machine or as a Slurm job array, gathered into one cases.csv.
#pragma once

#include <string>
#include <vector>

namespace towsim::cli {

struct SweepOptions {
  std::string scene_path, out_dir;
  std::vector<std::string> grids;  ///< "key=v1,v2,..." (commas inside [] or {} belong to a value)
  std::string cases_csv;           ///< or a CSV: a header of keys, one case per row
  std::vector<std::string> sets;   ///< applied to every case
  int jobs = 0;                    ///< parallel processes; 0 = hardware threads
  std::string emit;                ///< "" (run here) or "slurm"
  std::string collect_dir;         ///< `--collect DIR`: gather results only
  bool quiet = false;
};

/// Returns a process exit code: 0 every case completed; 3 some case failed or stopped
/// (cases.csv says which); 2 bad input, before any run; 4 output; 130 interrupted.
int SweepCommand(const SweepOptions& options);

}  // namespace towsim::cli
