// The reference paper's Section 5 as checkable items: each item's criterion, the
// paper's value and the value measured on a run, over the paper's windows. Used by
// `towsim report`, the `reproduction` ctest and docs/reproduction.md.
#pragma once

#include <string>
#include <vector>

#include "towsim/sim/timeseries.h"

namespace towsim::study {

/// One row of the reproduction table.
struct ReproductionItem {
  int number = 0;
  std::string what;    ///< the property, in words
  std::string paper;   ///< the paper's value and the criterion
  std::string towsim;  ///< measured on the run
  bool holds = false;
};

/// Means and oscillations of one window (the data of the paper's Figure 20 and more).
struct WindowSummary {
  std::string name;  ///< "free", "I", "II", "III"
  double t0_s = 0.0, t1_s = 0.0;
  double target_z_m = 0.0;  ///< NaN for free towing
  double depth_mean_m = 0.0;
  double depth_amplitude_m = 0.0;       ///< half the range over the window
  double depth_band_amplitude_m = 0.0;  ///< the same after removing the moving mean over T_e
  double max_deviation_pct = 0.0;       ///< max |z − z_target| / |z_target|; 0 for free towing
  double weight_mean_m = 0.0, weight_min_m = 0.0, weight_max_m = 0.0;
  double pitch_mean_deg = 0.0, lift_mean_N = 0.0, drag_mean_N = 0.0;
  double tension_top_mean_N = 0.0, tension_bottom_mean_N = 0.0;
  double tension_amplitude_N = 0.0, tension_period_s = 0.0;
};

struct Reproduction {
  std::vector<ReproductionItem> items;
  std::vector<WindowSummary> windows;  ///< free, I, II, III
  bool AllHold() const;
};

/// Half the range over [t0, t1] of `v` minus its centred moving mean over `period_s`: the
/// oscillation at (and above) the period, without slow drift. A sinusoid of that period keeps
/// its amplitude; a linear trend is removed exactly.
double BandAmplitude(const std::vector<double>& t, const std::vector<double>& v, double t0_s,
                     double t1_s, double period_s);

/// Evaluates items 1–9 on a run of the reference scenario (it must cover 0–400 s).
/// `encounter_period_s` is the regular wave's encounter period (summary.json has it).
/// Throws std::runtime_error when the series is too short or lacks a column.
Reproduction EvaluateReproduction(const Timeseries& ts, double encounter_period_s);

/// The items as a Markdown table, then the window summaries as a second table.
std::string ReproductionMarkdown(const Reproduction& r);

}  // namespace towsim::study
