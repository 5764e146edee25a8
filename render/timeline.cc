#include "towsim/render/timeline.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

#include "towsim/hydro/waves.h"
#include "towsim/sim/step_loop.h"
#include "towsim/sim/timeseries.h"

namespace towsim::render {

namespace {

// The two rows around t (rows ascending in t_s, t strictly inside their range): the earlier
// one's index and how far t is from it to the next, in [0, 1).
struct Bracket {
  std::size_t lo = 0;
  double fraction = 0.0;
};
template <typename Row>
Bracket BracketOf(const std::vector<Row>& rows, double t_s) {
  std::size_t lo = 0, hi = rows.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (rows[mid].t_s <= t_s ? lo : hi) = mid;
  }
  return {lo, (t_s - rows[lo].t_s) / (rows[hi].t_s - rows[lo].t_s)};
}

}  // namespace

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
  const Bracket k = BracketOf(rows, t_s);
  const Sample& a = rows[k.lo];
  const Sample& b = rows[k.lo + 1];
  const double f = k.fraction;
  Sample s;
  for (const SampleColumn& c : SampleColumns())
    s.*c.field = a.*c.field + f * (b.*c.field - a.*c.field);
  s.t_s = t_s;
  s.target_z_m = a.target_z_m;
  return s;
}

std::vector<CableNodesRow> ReadCableNodes(const std::string& path, bool* with_y) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  const auto fail = [&path](long line_no, const std::string& what) {
    return std::runtime_error(path + ":" + std::to_string(line_no) + ": " + what);
  };
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells(1);
    for (char c : line) {
      if (c == ',') {
        cells.emplace_back();
      } else if (c != '\r') {
        cells.back() += c;
      }
    }
    return cells;
  };
  std::string line;
  if (!std::getline(in, line)) throw fail(1, "no header (empty file)");
  const std::vector<std::string> header = split(line);
  // The layout: three columns per node (x, y, z; a 6-DOF run) or two (x, z), at least two nodes.
  const int axes = header.size() >= 7 && header[2] == "y0_m" ? 3 : 2;
  const int nodes = static_cast<int>(header.size() - 1) / axes;
  if (nodes < 2 || header != study::CableNodeColumnNames(nodes, axes == 3)) {
    throw fail(1,
               "the header is neither t_s,x0_m,z0_m,x1_m,z1_m,... nor "
               "t_s,x0_m,y0_m,z0_m,x1_m,y1_m,z1_m,...: '" +
                   line + "'");
  }
  if (with_y != nullptr) *with_y = axes == 3;
  std::vector<CableNodesRow> rows;
  long line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size()) {
      throw fail(line_no, std::to_string(cells.size()) + " fields, the header has " +
                              std::to_string(header.size()));
    }
    std::vector<double> v(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const char* begin = cells[i].c_str();
      char* end = nullptr;
      errno = 0;
      v[i] = std::strtod(begin, &end);
      if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v[i])) {
        throw fail(line_no, header[i] + ": not a finite number: '" + cells[i] + "'");
      }
    }
    if (!rows.empty() && !(v[0] > rows.back().t_s)) {
      throw fail(line_no, "t_s = " + cells[0] + " does not come after the previous row's");
    }
    CableNodesRow& row = rows.emplace_back();
    row.t_s = v[0];
    row.nodes.resize(static_cast<std::size_t>(nodes));
    for (std::size_t i = 0; i < row.nodes.size(); ++i) {
      const double* q = &v[1 + axes * i];
      row.nodes[i] =
          axes == 3 ? Eigen::Vector3d(q[0], q[1], q[2]) : Eigen::Vector3d(q[0], 0.0, q[1]);
    }
  }
  if (rows.empty()) throw fail(line_no + 1, "no rows");
  return rows;
}

std::vector<Eigen::Vector3d> InterpolateCableNodes(const std::vector<CableNodesRow>& rows,
                                                   double t_s) {
  if (t_s <= rows.front().t_s) return rows.front().nodes;
  if (t_s >= rows.back().t_s) return rows.back().nodes;
  const Bracket k = BracketOf(rows, t_s);
  const CableNodesRow& a = rows[k.lo];
  const CableNodesRow& b = rows[k.lo + 1];
  const double f = k.fraction;
  std::vector<Eigen::Vector3d> out(a.nodes.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = a.nodes[i] + f * (b.nodes[i] - a.nodes[i]);
  return out;
}

std::vector<FrameState> SimulateStatesAt(const SceneDef& scene, const std::vector<double>& times_s,
                                         const std::function<bool()>& should_stop) {
  Simulation sim(scene);
  StepLoopOptions loop;
  for (double t : times_s) loop.sample_steps.push_back(std::lround(t / scene.simulation.dt_s));
  if (loop.sample_steps.empty()) return {};
  loop.steps = loop.sample_steps.back();
  if (should_stop) loop.should_stop = [&should_stop](const Simulation&) { return should_stop(); };
  std::vector<FrameState> out;
  out.reserve(times_s.size());
  // One state per time, also where two times round to the same step.
  std::size_t next = 0;
  std::vector<Eigen::Vector3d> nodes;
  const StepLoopResult r = RunSteps(sim, loop, [&](const Sample& s) {
    const long step = std::lround(s.t_s / scene.simulation.dt_s);
    if (next < loop.sample_steps.size() && loop.sample_steps[next] <= step) {
      study::CableNodesRelativeToTowpoint(sim, &nodes);
    }
    for (; next < loop.sample_steps.size() && loop.sample_steps[next] <= step; ++next) {
      out.push_back({s, nodes, true});
    }
  });
  if (!r.completed) throw std::runtime_error("the run stopped: " + r.message);
  return out;
}

std::vector<Sample> SimulateAt(const SceneDef& scene, const std::vector<double>& times_s) {
  std::vector<Sample> out;
  for (FrameState& f : SimulateStatesAt(scene, times_s)) out.push_back(f.sample);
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
