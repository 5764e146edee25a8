#include "towsim/study/reproduction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "towsim/study/stats.h"

namespace towsim::study {
namespace {

// The paper's windows: free towing 50–100 s, then the last 50 s of each 100 s stage,
// with the stage targets of Section 5.
struct PaperWindow {
  const char* name;
  double t0, t1, target;
};
constexpr double kNoTarget = std::numeric_limits<double>::quiet_NaN();
const PaperWindow kWindows[] = {{"free", 50, 100, kNoTarget},
                                {"I", 150, 200, -14.5},
                                {"II", 250, 300, -17.0},
                                {"III", 350, 400, -18.0}};
constexpr double kEnd = 400.0;
// Travel limit of the shifting weight [paper]. Held at the limit, the weight's measured L
// exceeds it by the slider constraint's residual error under load (Bullet's sequential-impulse
// solver; 0.6 um in the reference run), so "beyond" means beyond by more than 10 um. With
// single-precision Bullet the bodies' positions, ~1 km from the origin after 400 s at 5 kn,
// resolve only 1029 m * 2^-24 = 61 um, and L is their difference: there it is 1 mm.
constexpr double kTravel = 0.4;
#if TOWSIM_BULLET_DOUBLE
constexpr double kTravelSlack = 1e-5;
#else
constexpr double kTravelSlack = 1e-3;
#endif

std::string Fmt(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

bool In(double v, double lo, double hi) { return v >= lo && v <= hi; }

std::vector<double> Deviation(const std::vector<double>& z, double target) {
  std::vector<double> d(z.size());
  for (size_t i = 0; i < z.size(); ++i) d[i] = std::fabs(z[i] - target) / std::fabs(target);
  return d;
}

}  // namespace

bool Reproduction::AllHold() const {
  return std::all_of(items.begin(), items.end(), [](const ReproductionItem& i) { return i.holds; });
}

double BandAmplitude(const std::vector<double>& t, const std::vector<double>& v, double t0_s,
                     double t1_s, double period_s) {
  if (t.size() != v.size()) throw std::invalid_argument("BandAmplitude: t and v differ in size");
  if (!(period_s > 0.0)) throw std::invalid_argument("BandAmplitude: period must be > 0");
  // Centred moving mean over one period, with a sliding sum over [t_i − T/2, t_i + T/2].
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  size_t a = 0, b = 0;
  double sum = 0.0;
  for (size_t i = 0; i < t.size(); ++i) {
    while (b < t.size() && t[b] <= t[i] + 0.5 * period_s) sum += v[b++];
    while (t[a] < t[i] - 0.5 * period_s) sum -= v[a++];
    // Only where the whole averaging window lies inside the series and the point in [t0, t1].
    if (t[i] < t0_s || t[i] > t1_s) continue;
    if (t[i] - 0.5 * period_s < t.front() || t[i] + 0.5 * period_s > t.back()) continue;
    const double d = v[i] - sum / static_cast<double>(b - a);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi >= lo ? 0.5 * (hi - lo) : 0.0;
}

Reproduction EvaluateReproduction(const Timeseries& ts, double encounter_period_s) {
  if (!(encounter_period_s > 0.0)) {
    throw std::runtime_error("the reproduction needs waves: the encounter period is 0");
  }
  const std::vector<double>& t = ts["t_s"];
  if (t.empty() || t.back() < kEnd - 1e-6) {
    throw std::runtime_error(
        Fmt("the run covers %.1f s; the paper's windows need 0-400 s", t.empty() ? 0.0 : t.back()));
  }
  const auto stats = [&](const char* col, const PaperWindow& w) {
    return ComputeWindowStats(t, ts[col], w.t0, w.t1);
  };

  Reproduction r;
  for (const PaperWindow& w : kWindows) {
    WindowSummary s;
    s.name = w.name;
    s.t0_s = w.t0;
    s.t1_s = w.t1;
    s.target_z_m = w.target;
    const WindowStats z = stats("vehicle_z_m", w);
    s.depth_mean_m = z.mean;
    s.depth_amplitude_m = z.amplitude;
    s.depth_band_amplitude_m = BandAmplitude(t, ts["vehicle_z_m"], w.t0, w.t1, encounter_period_s);
    s.max_deviation_pct =
        std::isnan(w.target)
            ? 0.0
            : 100.0 * ComputeWindowStats(t, Deviation(ts["vehicle_z_m"], w.target), w.t0, w.t1).max;
    const WindowStats L = stats("weight_pos_m", w);
    s.weight_mean_m = L.mean;
    s.weight_min_m = L.min;
    s.weight_max_m = L.max;
    s.pitch_mean_deg = stats("vehicle_pitch_deg", w).mean;
    s.lift_mean_N = stats("vehicle_lift_N", w).mean;
    s.drag_mean_N = stats("vehicle_drag_N", w).mean;
    const WindowStats top = stats("tension_towpoint_N", w);
    s.tension_top_mean_N = top.mean;
    s.tension_amplitude_N = top.amplitude;
    s.tension_period_s = top.period_s;
    s.tension_bottom_mean_N = stats("tension_vehicle_N", w).mean;
    r.windows.push_back(s);
  }
  const WindowSummary &f = r.windows[0], &s1 = r.windows[1], &s2 = r.windows[2], &s3 = r.windows[3];

  // Items 1–3: the ship and the towing point, in every window (the vehicle must not change them).
  bool heave_ok = true, pitch_ok = true, towpoint_ok = true;
  for (const PaperWindow& w : kWindows) {
    const WindowStats h = stats("ship_heave_m", w), p = stats("ship_pitch_deg", w),
                      z = stats("towpoint_z_m", w);
    heave_ok = heave_ok && In(h.period_s, 3.45, 3.75) && In(h.amplitude, 0.25, 0.40);
    pitch_ok = pitch_ok && In(p.amplitude, 2.0, 4.0);
    towpoint_ok = towpoint_ok && In(z.mean, -0.3, 0.1) && In(z.amplitude, 0.25, 0.40);
  }
  const WindowStats h = stats("ship_heave_m", kWindows[0]),
                    p = stats("ship_pitch_deg", kWindows[0]),
                    zs = stats("towpoint_z_m", kWindows[0]);
  r.items.push_back(
      {1, "ship heave period and amplitude",
       "3.6 s, ~0.35 m (3.45-3.75 s, 0.25-0.40 m); T_e = " + Fmt("%.2f s", encounter_period_s),
       Fmt("%.3f s, %.3f m", h.period_s, h.amplitude), heave_ok});
  r.items.push_back(
      {2, "ship pitch amplitude", "~3.0 deg (2-4 deg)", Fmt("%.2f deg", p.amplitude), pitch_ok});
  r.items.push_back({3, "towing point P_s: mean z, amplitude",
                     "~-0.1 m, ~0.35 m (-0.3..+0.1 m, 0.25-0.40 m)",
                     Fmt("%.3f m, %.3f m", zs.mean, zs.amplitude), towpoint_ok});

  // Item 4: free-towing depth between the stage I and II targets.
  r.items.push_back({4, "free towing mean depth", "between -17.0 and -14.5 m",
                     Fmt("%.2f m", f.depth_mean_m), In(f.depth_mean_m, -17.0, -14.5)});

  // Item 5: the largest deviation of each stage.
  const double dev = std::max({s1.max_deviation_pct, s2.max_deviation_pct, s3.max_deviation_pct});
  r.items.push_back({5, "max abs(z - z_target) / abs(z_target) in stages I, II, III", "within 2.0%",
                     Fmt("%.2f%%, %.2f%%, %.2f%%", s1.max_deviation_pct, s2.max_deviation_pct,
                         s3.max_deviation_pct),
                     dev <= 2.0});

  // Item 6: the weight: stage I mean aft, means moving forward, never beyond the travel limit.
  const std::vector<double>& Lall = ts["weight_pos_m"];
  double Lmax = 0.0;
  for (double v : Lall) Lmax = std::max(Lmax, std::fabs(v));
  r.items.push_back({6, "shifting weight: stage means I, II, III; largest abs(L)",
                     "I ~0.3 m aft (0.2-0.4 m); moving forward; never beyond +/-0.4 m",
                     Fmt("%.3f, %.3f, %.3f m; %.6f m", s1.weight_mean_m, s2.weight_mean_m,
                         s3.weight_mean_m, Lmax),
                     In(s1.weight_mean_m, 0.2, 0.4) && s1.weight_mean_m > s2.weight_mean_m &&
                         s2.weight_mean_m > s3.weight_mean_m && Lmax <= kTravel + kTravelSlack});

  // Item 7: the depth oscillation at the encounter period, stage III against stage I.
  r.items.push_back({7, "depth oscillation at the encounter period, stage I -> III",
                     "grows with depth (III > I)",
                     Fmt("%.3f -> %.3f -> %.3f m", s1.depth_band_amplitude_m,
                         s2.depth_band_amplitude_m, s3.depth_band_amplitude_m) +
                         Fmt(" (window half-range %.3f -> %.3f -> %.3f m)", s1.depth_amplitude_m,
                             s2.depth_amplitude_m, s3.depth_amplitude_m),
                     s3.depth_band_amplitude_m > s1.depth_band_amplitude_m});

  // Item 8: tension order, top above bottom, oscillating at the encounter period.
  bool top_above = true, period_ok = true;
  for (const WindowSummary& w : r.windows) {
    top_above = top_above && w.tension_top_mean_N > w.tension_bottom_mean_N;
    period_ok = period_ok && In(w.tension_period_s, 3.45, 3.75);
  }
  r.items.push_back({8, "mean top tension I < free < II < III; top > bottom; period",
                     "I < free < II < III; top a little above bottom; ~3.6 s",
                     Fmt("%.0f < %.0f < %.0f < %.0f N; ", s1.tension_top_mean_N,
                         f.tension_top_mean_N, s2.tension_top_mean_N, s3.tension_top_mean_N) +
                         Fmt("top - bottom %.2f N (free); %.2f s",
                             f.tension_top_mean_N - f.tension_bottom_mean_N, f.tension_period_s),
                     s1.tension_top_mean_N < f.tension_top_mean_N &&
                         f.tension_top_mean_N < s2.tension_top_mean_N &&
                         s2.tension_top_mean_N < s3.tension_top_mean_N && top_above && period_ok});

  // Item 9: Figure 20's trends from stage I to III.
  r.items.push_back(
      {9, "vehicle mean pitch, lift, drag, stage I -> II -> III",
       "pitch more nose-down, lift more negative, drag larger",
       Fmt("%.2f/%.2f/%.2f deg; ", s1.pitch_mean_deg, s2.pitch_mean_deg, s3.pitch_mean_deg) +
           Fmt("%.0f/%.0f/%.0f N; ", s1.lift_mean_N, s2.lift_mean_N, s3.lift_mean_N) +
           Fmt("%.0f/%.0f/%.0f N", s1.drag_mean_N, s2.drag_mean_N, s3.drag_mean_N),
       s1.pitch_mean_deg > s2.pitch_mean_deg && s2.pitch_mean_deg > s3.pitch_mean_deg &&
           s1.lift_mean_N > s2.lift_mean_N && s2.lift_mean_N > s3.lift_mean_N &&
           s1.drag_mean_N < s2.drag_mean_N && s2.drag_mean_N < s3.drag_mean_N});
  return r;
}

std::string ReproductionMarkdown(const Reproduction& r) {
  std::string md = "| # | item | paper (criterion) | towsim | holds |\n|---|---|---|---|---|\n";
  for (const ReproductionItem& i : r.items) {
    md += "| " + std::to_string(i.number) + " | " + i.what + " | " + i.paper + " | " + i.towsim +
          " | " + (i.holds ? "yes" : "**no**") + " |\n";
  }
  md +=
      "\n| window | t [s] | target [m] | depth mean [m] | depth amp [m] | band amp [m] | "
      "max dev [%] | L mean [m] | L range [m] | pitch [deg] | lift [N] | drag [N] | "
      "T top [N] | T bottom [N] | T amp [N] | T period [s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const WindowSummary& w : r.windows) {
    md += "| " + w.name + " | " + Fmt("%.0f-%.0f", w.t0_s, w.t1_s) + " | " +
          (std::isnan(w.target_z_m) ? std::string("-") : Fmt("%.1f", w.target_z_m)) + " | " +
          Fmt("%.3f | %.3f | %.4f | %.2f", w.depth_mean_m, w.depth_amplitude_m,
              w.depth_band_amplitude_m, w.max_deviation_pct) +
          " | " +
          Fmt("%.3f | %.3f..%.3f | %.2f", w.weight_mean_m, w.weight_min_m, w.weight_max_m,
              w.pitch_mean_deg) +
          " | " +
          Fmt("%.1f | %.1f | %.1f | %.1f", w.lift_mean_N, w.drag_mean_N, w.tension_top_mean_N,
              w.tension_bottom_mean_N) +
          " | " + Fmt("%.1f | %.3f", w.tension_amplitude_N, w.tension_period_s) + " |\n";
  }
  return md;
}

}  // namespace towsim::study
