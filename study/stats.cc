#include "towsim/study/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace towsim::study {

WindowStats ComputeWindowStats(const std::vector<double>& t, const std::vector<double>& v,
                               double t0, double t1) {
  WindowStats s;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 - 1e-9 || t[i] > t1 + 1e-9) continue;
    sum += v[i];
    s.min = std::min(s.min, v[i]);
    s.max = std::max(s.max, v[i]);
    ++s.samples;
  }
  if (s.samples == 0) return WindowStats{};
  s.mean = sum / s.samples;
  s.amplitude = 0.5 * (s.max - s.min);
  double sq = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 - 1e-9 || t[i] > t1 + 1e-9) continue;
    sq += (v[i] - s.mean) * (v[i] - s.mean);
  }
  s.std = std::sqrt(sq / s.samples);
  // Up-crossings of the mean, interpolated.
  double first = 0.0, last = 0.0;
  int crossings = 0;
  for (size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t0 - 1e-9 || t[i] > t1 + 1e-9) continue;
    const double a = v[i - 1] - s.mean, b = v[i] - s.mean;
    if (a < 0.0 && b >= 0.0) {
      const double tc = t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a);
      if (crossings == 0) first = tc;
      last = tc;
      ++crossings;
    }
  }
  if (crossings >= 2) s.period_s = (last - first) / (crossings - 1);
  return s;
}

}  // namespace towsim::study
