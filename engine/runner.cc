#include "engine/runner.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "engine/scene_io.h"
#include "engine/stats.h"

namespace towsim {
namespace {

// Fixed formatting so the same run gives the same bytes: printf's "%.9g", which std::to_chars
// with chars_format::general and precision 9 reproduces character for character (it is
// specified as printf's conversion) several times faster, and without allocating. `out` needs
// kNumChars free characters.
constexpr int kNumChars = 32;  // "-1.23456789e-308" is the longest: 16
char* AppendNum(char* out, double v) {
  if (std::isnan(v)) {
    std::memcpy(out, "nan", 3);
    return out + 3;
  }
  return std::to_chars(out, out + kNumChars, v, std::chars_format::general, 9).ptr;
}

std::string Num(double v) {
  char buf[kNumChars];
  return std::string(buf, AppendNum(buf, v));
}

std::string JsonNum(double v) { return std::isfinite(v) ? Num(v) : "null"; }

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

std::vector<double> Column(const std::vector<Sample>& s, double Sample::*field) {
  std::vector<double> out;
  out.reserve(s.size());
  for (const Sample& x : s) out.push_back(x.*field);
  return out;
}

std::string StatsJson(const WindowStats& w, bool with_period) {
  std::string s = "{\"mean\": " + JsonNum(w.mean) + ", \"amplitude\": " + JsonNum(w.amplitude) +
                  ", \"min\": " + JsonNum(w.min) + ", \"max\": " + JsonNum(w.max) +
                  ", \"std\": " + JsonNum(w.std);
  if (with_period) s += ", \"period_s\": " + JsonNum(w.period_s);
  return s + "}";
}

}  // namespace

const std::vector<std::string>& TimeseriesColumns() {
  static const std::vector<std::string> cols = {"t_s",
                                                "ship_heave_m",
                                                "ship_pitch_deg",
                                                "wave_at_ship_m",
                                                "towpoint_z_m",
                                                "vehicle_x_m",
                                                "vehicle_z_m",
                                                "vehicle_pitch_deg",
                                                "weight_pos_m",
                                                "weight_moment_Nm",
                                                "vehicle_lift_N",
                                                "vehicle_drag_N",
                                                "tension_towpoint_N",
                                                "tension_vehicle_N",
                                                "target_z_m",
                                                "weight_command_mps"};
  return cols;
}

const std::vector<double Sample::*>& TimeseriesFields() {
  static const std::vector<double Sample::*> fields = {&Sample::t_s,
                                                       &Sample::ship_heave_m,
                                                       &Sample::ship_pitch_deg,
                                                       &Sample::wave_at_ship_m,
                                                       &Sample::towpoint_z_m,
                                                       &Sample::vehicle_x_m,
                                                       &Sample::vehicle_z_m,
                                                       &Sample::vehicle_pitch_deg,
                                                       &Sample::weight_pos_m,
                                                       &Sample::weight_moment_Nm,
                                                       &Sample::vehicle_lift_N,
                                                       &Sample::vehicle_drag_N,
                                                       &Sample::tension_towpoint_N,
                                                       &Sample::tension_vehicle_N,
                                                       &Sample::target_z_m,
                                                       &Sample::weight_command_mps};
  return fields;
}

std::vector<Stage> StagesOf(const SceneDef& scene) {
  const double T = scene.simulation.duration_s;
  const double W = scene.simulation.summary_window_s;
  std::vector<Stage> stages;
  const auto add = [&](std::string name, double t0, double t1, bool has, double z) {
    if (t1 <= t0) return;
    Stage s{std::move(name), t0, t1, std::max(t0, t1 - W), has, z};
    stages.push_back(s);
  };
  const auto& sched = scene.controller.schedule;
  if (!scene.controller.enabled || sched.empty()) {
    add("free", 0.0, T, false, 0.0);
    return stages;
  }
  add("free", 0.0, std::min(T, sched.front().t_s), false, 0.0);
  for (size_t i = 0; i < sched.size(); ++i) {
    const double t1 = i + 1 < sched.size() ? sched[i + 1].t_s : T;
    add("stage_" + std::to_string(i + 1), sched[i].t_s, std::min(t1, T), true, sched[i].z_m);
  }
  return stages;
}

std::string SummaryJson(const SceneDef& scene, const Simulation& sim,
                        const std::vector<Sample>& samples, bool complete,
                        const std::string& message) {
  const std::vector<double> t = Column(samples, &Sample::t_s);
  const double t_end = samples.empty() ? 0.0 : samples.back().t_s;
  const double enc = sim.encounter_frequency_radps();
  std::string j = "{\n";
  j += "  \"scene\": " + JsonString(scene.name) + ",\n";
  j += "  \"complete\": " + std::string(complete ? "true" : "false") + ",\n";
  j += "  \"message\": " + JsonString(message) + ",\n";
  j += "  \"warnings\": [";
  const std::vector<std::string> warnings = SceneWarnings(scene);
  for (size_t i = 0; i < warnings.size(); ++i) j += (i ? ", " : "") + JsonString(warnings[i]);
  j += "],\n";
  j += "  \"simulated_s\": " + JsonNum(t_end) + ",\n";
  j += "  \"duration_s\": " + JsonNum(scene.simulation.duration_s) + ",\n";
  j += "  \"encounter_period_s\": " + JsonNum(enc > 0 ? 2 * 3.14159265358979323846 / enc : 0.0) +
       ",\n";
  j += "  \"ship_equilibrium_z_m\": " + JsonNum(sim.ship_equilibrium_z_m()) + ",\n";
  j += "  \"stages\": [";
  bool first = true;
  for (const Stage& st : StagesOf(scene)) {
    if (st.window_start_s > t_end) break;
    const double t1 = std::min(st.t_end_s, t_end);
    const auto stats = [&](double Sample::*f) {
      return ComputeWindowStats(t, Column(samples, f), st.window_start_s, t1);
    };
    j += first ? "\n" : ",\n";
    first = false;
    j += "    {\"name\": " + JsonString(st.name) + ", \"t_start_s\": " + JsonNum(st.t_start_s) +
         ", \"t_end_s\": " + JsonNum(st.t_end_s) + ", \"window\": [" + JsonNum(st.window_start_s) +
         ", " + JsonNum(t1) + "],\n";
    j += "     \"target_z_m\": " + (st.has_target ? JsonNum(st.target_z_m) : "null") + ",\n";
    const WindowStats z = stats(&Sample::vehicle_z_m);
    j += "     \"vehicle_z_m\": " + StatsJson(z, true) + ",\n";
    if (st.has_target) {
      // Deviation |z − target| / |target| in percent over the window.
      double max_dev = 0.0, sum_dev = 0.0;
      int n = 0;
      for (const Sample& s : samples) {
        if (s.t_s < st.window_start_s - 1e-9 || s.t_s > t1 + 1e-9) continue;
        const double d = std::abs(s.vehicle_z_m - st.target_z_m) / std::abs(st.target_z_m) * 100;
        max_dev = std::max(max_dev, d);
        sum_dev += d;
        ++n;
      }
      j += "     \"deviation_max_pct\": " + JsonNum(max_dev) +
           ", \"deviation_mean_pct\": " + JsonNum(n ? sum_dev / n : 0.0) + ",\n";
    }
    j +=
        "     \"vehicle_pitch_deg\": " + StatsJson(stats(&Sample::vehicle_pitch_deg), true) + ",\n";
    j += "     \"weight_pos_m\": " + StatsJson(stats(&Sample::weight_pos_m), false) + ",\n";
    j += "     \"vehicle_lift_N\": " + StatsJson(stats(&Sample::vehicle_lift_N), false) + ",\n";
    j += "     \"vehicle_drag_N\": " + StatsJson(stats(&Sample::vehicle_drag_N), false) + ",\n";
    j += "     \"tension_towpoint_N\": " + StatsJson(stats(&Sample::tension_towpoint_N), true) +
         ",\n";
    j +=
        "     \"tension_vehicle_N\": " + StatsJson(stats(&Sample::tension_vehicle_N), true) + ",\n";
    j += "     \"towpoint_z_m\": " + StatsJson(stats(&Sample::towpoint_z_m), true) + ",\n";
    j += "     \"ship_heave_m\": " + StatsJson(stats(&Sample::ship_heave_m), true) + ",\n";
    j += "     \"ship_pitch_deg\": " + StatsJson(stats(&Sample::ship_pitch_deg), true) + "}";
  }
  j += "\n  ]\n}\n";
  return j;
}

RunResult RunScene(const SceneDef& scene, const RunOptions& opt) {
  namespace fs = std::filesystem;
  const fs::path dir(opt.out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw std::runtime_error(opt.out_dir + ": cannot create output folder");
  }
  WriteFileAtomically(dir / "scene.yaml", SceneToYaml(scene));
  Simulation sim(scene);

  // The CSV is written row by row and flushed, so an interrupted run keeps whole rows.
  const fs::path csv_path = dir / "timeseries.csv";
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv(std::fopen(csv_path.c_str(), "wb"),
                                                      &std::fclose);
  if (!csv) throw std::runtime_error(csv_path.string() + ": cannot write");
  std::string header;
  for (const std::string& c : TimeseriesColumns()) {
    if (!header.empty()) header += ',';
    header += c;
  }
  std::fprintf(csv.get(), "%s\n", header.c_str());

  std::vector<Sample> samples;
  const double dt = scene.simulation.dt_s;
  const long steps = std::lround(scene.simulation.duration_s / dt);
  const long every = std::max(1L, std::lround(scene.simulation.output_interval_s / dt));
  samples.reserve(static_cast<size_t>(steps / every + 2));
  static_assert(sizeof(Sample) % sizeof(double) == 0, "Sample holds doubles only");
  const std::vector<double Sample::*>& fields = TimeseriesFields();
  const auto write_row = [&](const Sample& s) {
    // One whole row into a buffer on the stack, then one write: no allocation per row. Every
    // column is a double member of Sample, so there are at most sizeof(Sample)/sizeof(double).
    char row[sizeof(Sample) / sizeof(double) * (kNumChars + 1) + 1];
    char* end = row;
    for (double Sample::*field : fields) {
      if (end != row) *end++ = ',';
      end = AppendNum(end, s.*field);
    }
    *end++ = '\n';
    std::fwrite(row, 1, static_cast<size_t>(end - row), csv.get());
    samples.push_back(s);
  };
  write_row(sim.CurrentSample());

  RunResult result;
  result.completed = true;
  const long progress_every = std::max(1L, steps / 200);
  for (long i = 1; i <= steps; ++i) {
    const StepStatus st = sim.Step();
    if (!st.ok) {
      result.completed = false;
      result.message = st.message;
      break;
    }
    if (i % every == 0) {
      write_row(sim.CurrentSample());
      std::fflush(csv.get());
    }
    if (opt.progress && (i % progress_every == 0 || i == steps)) {
      opt.progress(sim.time_s(), scene.simulation.duration_s);
    }
    if (opt.should_stop && opt.should_stop()) {
      result.completed = false;
      result.message = "interrupted at t = " + Num(sim.time_s()) + " s";
      break;
    }
  }
  std::fflush(csv.get());
  result.rows = static_cast<long>(samples.size());
  WriteFileAtomically(dir / "summary.json",
                      SummaryJson(scene, sim, samples, result.completed, result.message));
  return result;
}

}  // namespace towsim
