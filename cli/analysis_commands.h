// `towsim report` and `towsim plot`: read a finished (or stopped) run's folder and turn it into
// the reproduction table and PNG plots. Both only read the run; neither re-simulates.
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

}  // namespace towsim::cli
