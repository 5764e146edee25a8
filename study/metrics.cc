#include "towsim/study/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "towsim/study/stats.h"

namespace towsim::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kAtStop = 1e-3;  // within 1 mm of a stop counts as resting on it

}  // namespace

bool ParseObjective(const std::string& s, Objective* out) {
  if (s == "iae")
    *out = Objective::kIae;
  else if (s == "itae")
    *out = Objective::kItae;
  else if (s == "max-dev")
    *out = Objective::kMaxDev;
  else
    return false;
  return true;
}

std::string ToString(Objective o) {
  switch (o) {
    case Objective::kIae:
      return "iae";
    case Objective::kItae:
      return "itae";
    case Objective::kMaxDev:
      return "max-dev";
  }
  return "?";
}

double RunMetrics::Value(Objective o) const {
  switch (o) {
    case Objective::kIae:
      return iae;
    case Objective::kItae:
      return itae;
    case Objective::kMaxDev:
      return max_deviation_pct;
  }
  return kNaN;
}

RunMetrics ComputeRunMetrics(const SceneDef& scene, const Timeseries& ts,
                             const MetricsSettings& settings) {
  const std::vector<double>& t = ts["t_s"];
  const std::vector<double>& z = ts["vehicle_z_m"];
  const std::vector<double>& L = ts["weight_pos_m"];
  const std::vector<double>& T = ts["tension_towpoint_N"];
  const double stop = scene.vehicle.weight.travel_limit_m - kAtStop;
  RunMetrics m;
  for (const Stage& st : StagesOf(scene)) {
    if (!st.has_target) continue;
    if (t.empty() || t.back() < st.t_start_s) break;
    StageMetrics s;
    s.name = st.name;
    s.target_z_m = st.target_z_m;
    const double zt = st.target_z_m, band = settings.settling_band * std::fabs(zt);
    // Samples of the stage: t in [t_start, t_end], its end sample shared with the next stage.
    size_t i0 = 0;
    while (i0 < t.size() && t[i0] < st.t_start_s - 1e-9) ++i0;
    size_t i1 = i0;
    while (i1 < t.size() && t[i1] <= st.t_end_s + 1e-9) ++i1;
    if (i1 <= i0) continue;
    const double dir = zt - z[i0] >= 0.0 ? 1.0 : -1.0;
    double lmin = L[i0], lmax = L[i0];
    size_t last_out = i0;  // last sample outside the band
    bool ever_out = false;
    for (size_t i = i0; i < i1; ++i) {
      const double e = z[i] - zt;
      if (std::fabs(e) > band) {
        last_out = i;
        ever_out = true;
      }
      s.overshoot_m = std::max(s.overshoot_m, dir * e);
      lmin = std::min(lmin, L[i]);
      lmax = std::max(lmax, L[i]);
      s.weight_max_abs_m = std::max(s.weight_max_abs_m, std::fabs(L[i]));
      s.tension_max_N = std::max(s.tension_max_N, T[i]);
      if (i + 1 < i1) {  // trapezoid over [t_i, t_i+1]
        const double dt = t[i + 1] - t[i];
        const double e0 = std::fabs(e), e1 = std::fabs(z[i + 1] - zt);
        m.iae += 0.5 * (e0 + e1) * dt;
        m.itae += 0.5 * ((t[i] - st.t_start_s) * e0 + (t[i + 1] - st.t_start_s) * e1) * dt;
        if (std::fabs(L[i]) >= stop) s.weight_at_stop_s += dt;
      }
    }
    if (!ever_out) {
      s.settling_s = 0.0;
    } else if (last_out + 1 < i1) {
      s.settling_s = t[last_out + 1] - st.t_start_s;
    } else {
      s.settling_s = kNaN;
    }
    s.weight_travel_m = lmax - lmin;
    std::vector<double> dev(z.size());
    for (size_t i = 0; i < z.size(); ++i) dev[i] = 100.0 * std::fabs(z[i] - zt) / std::fabs(zt);
    s.max_deviation_pct = ComputeWindowStats(t, dev, st.window_start_s, st.t_end_s).max;
    s.tension_mean_N = ComputeWindowStats(t, T, st.window_start_s, st.t_end_s).mean;
    m.max_deviation_pct = std::max(m.max_deviation_pct, s.max_deviation_pct);
    m.stages.push_back(s);
  }
  return m;
}

std::vector<std::string> MetricColumns(const SceneDef& scene) {
  std::vector<std::string> c = {"iae_ms", "itae_ms2", "max_dev_pct"};
  for (const Stage& st : StagesOf(scene)) {
    if (!st.has_target) continue;
    for (const char* f :
         {"max_dev_pct", "settling_s", "overshoot_m", "weight_travel_m", "weight_max_abs_m",
          "weight_at_stop_s", "tension_mean_N", "tension_max_N"}) {
      c.push_back(st.name + "_" + f);
    }
  }
  return c;
}

std::vector<double> MetricValues(const RunMetrics& m, size_t n_stages) {
  std::vector<double> v = {m.iae, m.itae, m.max_deviation_pct};
  for (size_t i = 0; i < n_stages; ++i) {
    if (i < m.stages.size()) {
      const StageMetrics& s = m.stages[i];
      v.insert(v.end(),
               {s.max_deviation_pct, s.settling_s, s.overshoot_m, s.weight_travel_m,
                s.weight_max_abs_m, s.weight_at_stop_s, s.tension_mean_N, s.tension_max_N});
    } else {
      v.insert(v.end(), 8, kNaN);  // stage not reached (run stopped early)
    }
  }
  return v;
}

}  // namespace towsim::study
