#include "towsim/render/timeline.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "towsim/hydro/waves.h"
#include "towsim/sim/step_loop.h"
#include "towsim/sim/timeseries.h"

namespace towsim::render {

std::vector<Sample> ReadRunSamples(const std::string& path) {
  const Timeseries ts = ReadTimeseriesCsv(path);
  std::vector<Sample> rows(ts.rows());
  for (const SampleColumn& c : SampleColumns()) {
    if (!ts.Has(c.name)) throw std::runtime_error(path + ":1: no column '" + c.name + "'");
    const std::vector<double>& column = ts[c.name];
    for (std::size_t r = 0; r < rows.size(); ++r) rows[r].*c.field = column[r];
  }
  if (rows.empty()) throw std::runtime_error(path + ": no rows");
  return rows;
}

Sample InterpolateSample(const std::vector<Sample>& rows, double t_s) {
  if (t_s <= rows.front().t_s) return rows.front();
  if (t_s >= rows.back().t_s) return rows.back();
  std::size_t lo = 0, hi = rows.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (rows[mid].t_s <= t_s ? lo : hi) = mid;
  }
  const Sample& a = rows[lo];
  const Sample& b = rows[hi];
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  Sample s;
  for (const SampleColumn& c : SampleColumns())
    s.*c.field = a.*c.field + f * (b.*c.field - a.*c.field);
  s.t_s = t_s;
  s.target_z_m = a.target_z_m;
  return s;
}

std::vector<Sample> SimulateAt(const SceneDef& scene, const std::vector<double>& times_s) {
  Simulation sim(scene);
  StepLoopOptions loop;
  for (double t : times_s) loop.sample_steps.push_back(std::lround(t / scene.simulation.dt_s));
  if (loop.sample_steps.empty()) return {};
  loop.steps = loop.sample_steps.back();
  std::vector<Sample> out;
  out.reserve(times_s.size());
  // One sample per time, also where two times round to the same step.
  std::size_t next = 0;
  const StepLoopResult r = RunSteps(sim, loop, [&](const Sample& s) {
    const long step = std::lround(s.t_s / scene.simulation.dt_s);
    for (; next < loop.sample_steps.size() && loop.sample_steps[next] <= step; ++next) {
      out.push_back(s);
    }
  });
  if (!r.completed) throw std::runtime_error("the run stopped: " + r.message);
  return out;
}

std::vector<double> FrameTimes(double t0_s, double t1_s, double fps) {
  std::vector<double> t;
  for (long i = 0;; ++i) {
    const double ti = t0_s + static_cast<double>(i) / fps;
    if (ti > t1_s + 1e-9) break;
    t.push_back(ti);
  }
  return t;
}

std::array<double, 4> Figure13Times(const SystemView& view, const Stage& stage) {
  if (view.waves().is_irregular()) {
    throw std::invalid_argument(
        "--snapshots figure13: the snapshots are a quarter encounter period apart, which needs "
        "one regular wave (waves.type: regular, no waves.components); use --frames");
  }
  const hydro::RegularWave& w = view.waves().regular();
  if (w.amplitude_m() == 0.0) {
    throw std::invalid_argument(
        "--snapshots figure13: the scene has no waves (waves.enabled, "
        "waves.height)");
  }
  // The phase at the moving ship advances at ω − k U cos μ (ω + k U in head seas).
  const double we = w.frequency_radps() -
                    w.wave_number_radpm() * view.scene().ship.speed_mps * std::cos(w.heading_rad());
  if (!(we > 0.0)) {
    throw std::invalid_argument(
        "--snapshots figure13: the ship outruns the following waves (no encounter period)");
  }
  const double te = 2.0 * hydro::kPi / we, phi = view.scene().waves.phase_rad;
  // Last trough whose whole cycle ends by the stage's end: ω_e t + φ = π + 2π n.
  const double n = std::floor((we * (stage.t_end_s - te) + phi - hydro::kPi) / (2.0 * hydro::kPi));
  const double t0 = (hydro::kPi + 2.0 * hydro::kPi * n - phi) / we;
  if (t0 < stage.t_start_s) {
    throw std::invalid_argument("--at: stage " + stage.name +
                                " is shorter than one encounter period (" + std::to_string(te) +
                                " s)");
  }
  return {t0, t0 + te / 4.0, t0 + te / 2.0, t0 + 3.0 * te / 4.0};
}

Stage FindStage(const SceneDef& scene, const std::string& name) {
  static const std::map<std::string, std::string> aliases = {
      {"free", "free"}, {"I", "stage_1"}, {"II", "stage_2"}, {"III", "stage_3"},
      {"1", "stage_1"}, {"2", "stage_2"}, {"3", "stage_3"},  {"IV", "stage_4"}};
  const auto it = aliases.find(name);
  const std::string wanted = it == aliases.end() ? name : it->second;
  std::string known;
  for (const Stage& s : StagesOf(scene)) {
    if (s.name == wanted) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  throw std::invalid_argument("--at " + name + ": no such stage in this scene (it has " + known +
                              ")");
}

}  // namespace towsim::render
