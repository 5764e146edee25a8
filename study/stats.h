// Window statistics of time series, as the reports use them: mean, amplitude (half the
// peak-to-peak range) and period (mean spacing of up-crossings of the window mean).
#pragma once

#include <vector>

namespace towsim::study {

struct WindowStats {
  double mean = 0.0;
  double amplitude = 0.0;  ///< (max − min) / 2
  double min = 0.0;
  double max = 0.0;
  double period_s = 0.0;  ///< 0 when fewer than two up-crossings
  /// Standard deviation about the window mean (population form): in an irregular sea the
  /// significant amplitude is 2·std (4·std the significant height), which the range overstates.
  double std = 0.0;
  int samples = 0;
};

/// Statistics of `values` at times `t` within [t0, t1]. Up-crossings of the mean are located by
/// linear interpolation between samples.
WindowStats ComputeWindowStats(const std::vector<double>& t, const std::vector<double>& values,
                               double t0, double t1);

}  // namespace towsim::study
