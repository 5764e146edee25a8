#include "towsim/study/runner.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/step_loop.h"
#include "towsim/study/stats.h"

namespace towsim::study {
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

std::vector<std::string> CableNodeColumnNames(int nodes, bool with_y) {
  std::vector<std::string> names = {"t_s"};
  for (int i = 0; i < nodes; ++i) {
    for (const char* axis = with_y ? "xyz" : "xz"; *axis != '\0'; ++axis) {
      // appended: GCC 12 warns on "x" + to_string (-Wrestrict)
      std::string& name = names.emplace_back(1, *axis);
      name += std::to_string(i);
      name += "_m";
    }
  }
  return names;
}

namespace {

// The nodes with the top one's horizontal position taken off: x (and in 3-D y) relative to it,
// z as it is. The top node is the towing point itself (the lumped cable's ends are prescribed to
// the attachment points, engine/lumped_cable_action.h), exactly where CurrentSample takes it.
template <typename Point>
void RelativeToTopNode(std::span<const Point> nodes, std::vector<Point>* out) {
  out->resize(nodes.size());
  if (nodes.empty()) return;
  const Point top = nodes.back();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Point& q = (*out)[i] = nodes[i];
    q.x() -= top.x();
    if constexpr (Point::RowsAtCompileTime == 3) q.y() -= top.y();
  }
}

}  // namespace

void CableNodesRelativeToTowpoint(const Simulation& sim, std::vector<Eigen::Vector2d>* out) {
  RelativeToTopNode(sim.LumpedCableNodes_W(), out);
}

void CableNodesRelativeToTowpoint(const Simulation& sim, std::vector<Eigen::Vector3d>* out) {
  RelativeToTopNode(sim.LumpedCableNodes3_W(), out);
}

std::string SummaryJson(const SystemModel& model, const std::vector<Sample>& samples, bool complete,
                        const std::string& message) {
  const SceneDef& scene = model.scene;
  const std::vector<double> t = Column(samples, &Sample::t_s);
  const double t_end = samples.empty() ? 0.0 : samples.back().t_s;
  const double enc = model.encounter_frequency_radps;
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
  j += "  \"encounter_period_s\": " + JsonNum(enc > 0 ? 2 * hydro::kPi / enc : 0.0) + ",\n";
  j += "  \"ship_equilibrium_z_m\": " + JsonNum(model.ship_equilibrium_z_m) + ",\n";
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
    j += "     \"ship_pitch_deg\": " + StatsJson(stats(&Sample::ship_pitch_deg), true) + ",\n";
    // The 6-DOF columns (in the planar model ship_x_m is U t and the rest are 0).
    j += "     \"ship_x_m\": " + StatsJson(stats(&Sample::ship_x_m), false) + ",\n";
    j += "     \"ship_y_m\": " + StatsJson(stats(&Sample::ship_y_m), false) + ",\n";
    j += "     \"ship_roll_deg\": " + StatsJson(stats(&Sample::ship_roll_deg), true) + ",\n";
    j += "     \"ship_yaw_deg\": " + StatsJson(stats(&Sample::ship_yaw_deg), true) + ",\n";
    j += "     \"vehicle_y_m\": " + StatsJson(stats(&Sample::vehicle_y_m), true) + ",\n";
    j += "     \"vehicle_roll_deg\": " + StatsJson(stats(&Sample::vehicle_roll_deg), true) + ",\n";
    j += "     \"vehicle_yaw_deg\": " + StatsJson(stats(&Sample::vehicle_yaw_deg), true) + "}";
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
  for (const SampleColumn& c : SampleColumns()) {
    if (!header.empty()) header += ',';
    header += c.name;
  }
  std::fprintf(csv.get(), "%s\n", header.c_str());

  // The lumped cable's nodes beside it, written and flushed the same way; none for the catenary
  // (and none left over from an earlier lumped run into the same folder).
  const fs::path nodes_path = dir / "cable_nodes.csv";
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> nodes_csv(nullptr, &std::fclose);
  // In 6-DOF each node's y as well (relative to the towing point, as vehicle_y_m); the planar
  // file keeps x and z only (its y is 0), the same bytes as before the 3-D nodes.
  const bool with_y = scene.simulation.motion == Motion::kSixDof;
  std::vector<Eigen::Vector3d> nodes;
  std::string nodes_row;
  CableNodesRelativeToTowpoint(sim, &nodes);
  if (nodes.empty()) {
    fs::remove(nodes_path, ec);
    if (ec) throw std::runtime_error(nodes_path.string() + ": cannot remove a stale file");
  } else {
    nodes_csv.reset(std::fopen(nodes_path.c_str(), "wb"));
    if (!nodes_csv) throw std::runtime_error(nodes_path.string() + ": cannot write");
    std::string nodes_header;
    for (const std::string& name : CableNodeColumnNames(static_cast<int>(nodes.size()), with_y)) {
      if (!nodes_header.empty()) nodes_header += ',';
      nodes_header += name;
    }
    std::fprintf(nodes_csv.get(), "%s\n", nodes_header.c_str());
    // once: no allocation per row
    nodes_row.resize(((with_y ? 3 : 2) * nodes.size() + 1) * (kNumChars + 1) + 1);
  }
  const auto write_nodes_row = [&](double t_s) {
    CableNodesRelativeToTowpoint(sim, &nodes);
    char* const row = nodes_row.data();
    char* end = AppendNum(row, t_s);
    for (const Eigen::Vector3d& p : nodes) {
      for (int axis = 0; axis < 3; ++axis) {
        if (axis == 1 && !with_y) continue;
        *end++ = ',';
        end = AppendNum(end, p[axis]);
      }
    }
    *end++ = '\n';
    std::fwrite(row, 1, static_cast<size_t>(end - row), nodes_csv.get());
    std::fflush(nodes_csv.get());
  };

  StepLoopOptions loop = SceneStepLoop(scene);
  std::vector<Sample> samples;
  samples.reserve(static_cast<size_t>(loop.steps / loop.sample_every + 2));
  const std::vector<SampleColumn>& columns = SampleColumns();
  const auto write_row = [&](const Sample& s) {
    // One whole row into a buffer on the stack, then one write: no allocation per row. Every
    // column is a double member of Sample, so there are at most sizeof(Sample)/sizeof(double).
    char row[sizeof(Sample) / sizeof(double) * (kNumChars + 1) + 1];
    char* end = row;
    for (const SampleColumn& c : columns) {
      if (end != row) *end++ = ',';
      end = AppendNum(end, s.*c.field);
    }
    *end++ = '\n';
    std::fwrite(row, 1, static_cast<size_t>(end - row), csv.get());
    std::fflush(csv.get());
    if (nodes_csv) write_nodes_row(s.t_s);  // the sample is the world's current state
    samples.push_back(s);
  };
  const long progress_every = std::max(1L, loop.steps / 200);
  long step = 0;
  loop.should_stop = [&](const Simulation& s) {
    ++step;
    if (opt.progress && (step % progress_every == 0 || step == loop.steps)) {
      opt.progress(s.time_s(), scene.simulation.duration_s);
    }
    return opt.should_stop && opt.should_stop();
  };
  const StepLoopResult r = RunSteps(sim, loop, write_row);
  RunResult result;
  result.completed = r.completed;
  result.message = r.message;
  std::fflush(csv.get());
  result.rows = static_cast<long>(samples.size());
  WriteFileAtomically(dir / "summary.json",
                      SummaryJson(sim.model(), samples, result.completed, result.message));
  return result;
}

}  // namespace towsim::study
