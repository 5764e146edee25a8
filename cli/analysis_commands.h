// `towsim report` and `towsim plot`: read a finished (or stopped) run's folder and turn it into
// the reproduction table and PNG plots. Both only read the run; neither re-simulates. And two
// analyses of a scene: `towsim rao` (time-domain runs of its own) and `towsim stability`
// (hydrostatics, nothing run).
#pragma once

#include <string>
#include <vector>

namespace towsim::cli {

/// Prints the reference paper's items 1-9 for the run in `run_dir` as Markdown and writes it to
/// `run_dir`/reproduction.md. Returns a process exit code (2 for an unreadable or unfit run).
int ReportCommand(const std::string& run_dir, bool check);

/// Writes the plots of the run in `run_dir` to `run_dir`/plots/ (PNG, through gnuplot), with
/// the gnuplot script and data kept beside them. Returns a process exit code.
int PlotCommand(const std::string& run_dir, const std::string& gnuplot);

/// `towsim rao`: heave and pitch RAOs of a body from time-domain runs, one per wave period
/// (`periods` "a:b:step" or "p1,p2,..."), to out_dir/rao.csv and rao.png (gnuplot). With a
/// `reference_path` (a CSV table, '#' comments, columns period_s and heave_rao / pitch_rao, with
/// _head or _beam chosen by the scene's heading), the table is interpolated into rao.csv and
/// drawn in the plot.
int RaoCommand(const std::string& scene_path, const std::vector<std::string>& sets,
               const std::string& body, const std::string& periods, const std::string& out_dir,
               const std::string& gnuplot, const std::string& reference_path = "");

/// `towsim stability`: the ship's calm-water stability at heel (hydro/hydrostatics.h): its
/// upright KB, BM_T, KG and GM_T, for a box hull the wall-sided formula's limit (the heel at
/// which the bilge emerges or the deck edge immerses), and GZ(φ) at constant displacement every
/// `heel_step_deg` from 0 to `heel_max_deg` (trim held level, or found with `free_trim`),
/// beside the wall-sided value for box hulls up to its limit. Prints a table; with an
/// `out_dir`, writes out_dir/gz.csv. Returns a process exit code.
int StabilityCommand(const std::string& scene_path, const std::vector<std::string>& sets,
                     const std::string& out_dir, double heel_max_deg, double heel_step_deg,
                     bool free_trim);

}  // namespace towsim::cli
