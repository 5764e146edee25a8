#include "towsim/scene/scene_io.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "towsim/hydro/frames.h"
#include "towsim/scene/scene_describe.h"

namespace towsim {
namespace {

constexpr double kMaxSteps = 1e9;  // simulation.duration / simulation.dt
constexpr double kMaxRows = 1e7;   // simulation.duration / simulation.output_interval

using scene_keys::Check;
constexpr double kDegToRad = hydro::kPi / 180.0;

// An override's error: "--set path: [key: ]message"; no line or column.
[[noreturn]] void FailOverride(const std::string& override_path, const std::string& key,
                               const std::string& message) {
  throw SceneError("--set " + override_path + ": " +
                       (key.empty() || key == override_path ? "" : key + ": ") + message,
                   "--set", 0, 0, key.empty() ? override_path : key, message);
}

// A file's error: "file[:line:col]: key: message" ("(root)" for the whole file).
[[noreturn]] void FailInFile(const std::string& file, int line, int column, const std::string& key,
                             const std::string& message) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line) + ":" + std::to_string(column);
  throw SceneError(where + ": " + (key.empty() ? "(root)" : key) + ": " + message, file, line,
                   column, key, message);
}

bool IsDegrees(const char* unit) { return std::string(unit) == "deg"; }

// Shortest text that reads back to the same double.
std::string FormatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return "auto";  // kAuto: only keys with Check::kNonNegativeOrAuto hold it
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Optimal-string-alignment distance: edits plus adjacent transpositions ("lenght" → "length"
// is one edit), for suggesting the nearest known key.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

// Where a scene came from: the file name and the overrides applied on top of it.
struct Source {
  std::string name;
  std::vector<std::string> override_paths;
};

// Reads one YAML map into a settings struct, checking every key.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string path, const Source& src)
      : node_(node), path_(std::move(path)), src_(src) {}

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key_path,
                         const std::string& msg) const {
    // Overridden values have no position in the file: name the override instead.
    for (const std::string& o : src_.override_paths) {
      if (key_path == o || key_path.rfind(o + ".", 0) == 0 || key_path.rfind(o + "[", 0) == 0) {
        FailOverride(o, key_path, msg);
      }
    }
    const bool marked = at.IsDefined() && at.Mark().line >= 0;
    FailInFile(src_.name, marked ? at.Mark().line + 1 : 0, marked ? at.Mark().column + 1 : 0,
               key_path, msg);
  }

  std::string Path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

  // The node of `key`, or an undefined node when absent (the default then stands).
  YAML::Node Get(const char* key) {
    seen_.insert(key);
    return node_[key];
  }

  // `what` names what the key takes, for the message.
  double ReadDouble(const YAML::Node& n, const std::string& p,
                    const std::string& what = "a number") const {
    if (!n.IsScalar()) Fail(n, p, "must be " + what);
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(n, p, "must be " + what + ", got '" + n.Scalar() + "'");
    }
    return v;
  }

  void Number(const char* key, double& x, const char* unit, const char*, Check check) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) {
      // An absent key keeps its default, which must itself pass the check: a list item's
      // defaults (a new wing has no area or span) do not, so such keys are required.
      const bool positive = check == Check::kPositive || check == Check::kPositiveOrInf;
      if ((positive && !(x > 0)) || (check == Check::kNonNegative && x < 0)) {
        Fail(node_, Path(key),
             std::string("missing; must be given (") + (positive ? "> 0" : ">= 0") + ")");
      }
      return;
    }
    const std::string p = Path(key);
    if (check == Check::kNonNegativeOrAuto && n.IsScalar() && n.Scalar() == "auto") {
      x = kAuto;
      return;
    }
    const double v =
        ReadDouble(n, p, check == Check::kNonNegativeOrAuto ? "a number >= 0 or auto" : "a number");
    if (std::isnan(v)) Fail(n, p, "must be a number, got NaN");
    if (std::isinf(v) && !(check == Check::kPositiveOrInf && v > 0)) {
      Fail(n, p, "must be finite, got " + n.Scalar());
    }
    if ((check == Check::kPositive || check == Check::kPositiveOrInf) && !(v > 0)) {
      Fail(n, p, "must be > 0, got " + n.Scalar());
    }
    if ((check == Check::kNonNegative || check == Check::kNonNegativeOrAuto) && v < 0) {
      Fail(n, p, "must be >= 0, got " + n.Scalar());
    }
    x = IsDegrees(unit) ? v * kDegToRad : v;
  }

  void Integer(const char* key, int& x, const char*, int lo, int hi) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    const std::string p = Path(key);
    long long v = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(n, p, "must be an integer, got '" + (n.IsScalar() ? n.Scalar() : "?") + "'");
    }
    if (v < lo || v > hi) {
      Fail(n, p,
           "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
               std::to_string(v));
    }
    x = static_cast<int>(v);
  }

  void Boolean(const char* key, bool& x, const char*) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
      x = n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(n, Path(key), "must be true or false");
    }
  }

  void Text(const char* key, std::string& x, const char*) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    if (!n.IsScalar()) Fail(n, Path(key), "must be a string");
    x = n.Scalar();
  }

  template <class E, size_t N>
  void Choice(const char* key, E& x, const char*, const std::pair<const char*, E> (&options)[N]) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    std::string names;
    for (const auto& [name, value] : options) {
      if (n.IsScalar() && n.Scalar() == name) {
        x = value;
        return;
      }
      if (!names.empty()) names += ", ";
      names += name;
    }
    Fail(n, Path(key),
         "must be one of " + names + ", got '" + (n.IsScalar() ? n.Scalar() : "?") + "'");
  }

  // A body point: [x, z] (y = 0, on the centre plane) or [x, y, z]. Without `y` the point must
  // lie on the centre plane (a hull's centre: its strips are symmetric about y_B = 0).
  void Point(const char* key, Eigen::Vector2d& x, double* y, const char*, const char*) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    const bool triple = n.IsSequence() && n.size() == 3;
    double v[3] = {x[0], y ? *y : 0.0, x[1]};
    if (triple) {
      FixedList(key, v, 3, "");
    } else {
      FixedList(key, x.data(), 2, "must be a pair [x, z] or a triple [x, y, z]");
      v[0] = x[0], v[1] = 0.0, v[2] = x[1];
    }
    if (!y && v[1] != 0.0) {
      Fail(n[1], Path(key),
           "must lie on the centre plane (y = 0): the hull's strips are symmetric about y_B = 0; "
           "move the body's origin (its CG) instead, got y = " +
               n[1].Scalar());
    }
    x = {v[0], v[2]};
    if (y) *y = v[1];
  }

  void Vector(const char* key, Eigen::Vector3d& x, const char*, const char*) {
    FixedList(key, x.data(), 3, "must be a triple [x, y, z]");
  }

  // A list of exactly `count` finite numbers into out[0 .. count-1]; absent: unchanged.
  void FixedList(const char* key, double* out, int count, const char* shape) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    const std::string p = Path(key);
    if (!n.IsSequence() || static_cast<int>(n.size()) != count) Fail(n, p, shape);
    for (int i = 0; i < count; ++i) {
      const double v = ReadDouble(n[i], p + "[" + std::to_string(i) + "]");
      if (!std::isfinite(v)) Fail(n[i], p, "must be finite");
      out[i] = v;
    }
  }

  template <class T>
  void Section(const char* key, T& sub, const char*) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    if (!n.IsMap()) Fail(n, Path(key), "must be a map of keys");
    Reader r(n, Path(key), src_);
    scene_keys::Describe(r, sub);
    r.Finish();
  }

  template <class T>
  void List(const char* key, std::vector<T>& items, const char*) {
    const YAML::Node n = Get(key);
    if (!n.IsDefined() || n.IsNull()) return;
    const std::string p = Path(key);
    if (!n.IsSequence()) Fail(n, p, "must be a list");
    items.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string ip = p + "[" + std::to_string(i) + "]";
      if (!n[i].IsMap()) Fail(n[i], ip, "must be a map of keys");
      T item{};
      Reader r(n[i], ip, src_);
      scene_keys::Describe(r, item);
      r.Finish();
      items.push_back(item);
    }
  }

  // Rejects keys that no Describe() asked for, suggesting the nearest known one.
  void Finish() const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (seen_.count(key)) continue;
      std::string best;
      size_t best_d = 1000;
      for (const std::string& k : seen_) {
        const size_t d = EditDistance(key, k);
        if (d < best_d) best_d = d, best = k;
      }
      std::string msg = "unknown key";
      if (!best.empty() && best_d <= std::max<size_t>(2, key.size() / 3)) {
        msg += "; did you mean '" + best + "'?";
      }
      Fail(it->first, Path(key.c_str()), msg);
    }
  }

 private:
  const YAML::Node node_;
  std::string path_;
  const Source& src_;
  std::set<std::string> seen_;
};

// Writes a settings struct as a YAML map.
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}
  void Number(const char* key, double& x, const char* unit, const char*, Check) {
    out_ << YAML::Key << key << YAML::Value << FormatNumber(IsDegrees(unit) ? x / kDegToRad : x);
  }
  void Integer(const char* key, int& x, const char*, int, int) {
    out_ << YAML::Key << key << YAML::Value << x;
  }
  void Boolean(const char* key, bool& x, const char*) {
    out_ << YAML::Key << key << YAML::Value << (x ? "true" : "false");
  }
  void Text(const char* key, std::string& x, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << x;
  }
  template <class E, size_t N>
  void Choice(const char* key, E& x, const char*, const std::pair<const char*, E> (&options)[N]) {
    for (const auto& [name, value] : options) {
      if (value == x) out_ << YAML::Key << key << YAML::Value << name;
    }
  }
  // [x, z] on the centre plane (as scenes wrote before points had a y), else [x, y, z].
  void Point(const char* key, Eigen::Vector2d& x, double* y, const char*, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << FormatNumber(x[0]);
    if (y && *y != 0.0) out_ << FormatNumber(*y);
    out_ << FormatNumber(x[1]) << YAML::EndSeq;
  }
  void Vector(const char* key, Eigen::Vector3d& x, const char*, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << FormatNumber(x[0])
         << FormatNumber(x[1]) << FormatNumber(x[2]) << YAML::EndSeq;
  }
  template <class T>
  void Section(const char* key, T& sub, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    scene_keys::Describe(*this, sub);
    out_ << YAML::EndMap;
  }
  template <class T>
  void List(const char* key, std::vector<T>& items, const char*) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (T& item : items) {
      out_ << YAML::BeginMap;
      scene_keys::Describe(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  YAML::Emitter& out_;
};

// Collects one Markdown row per key.
class DocWriter {
 public:
  std::string rows;
  std::string prefix;
  void Row(const char* key, const std::string& unit, const std::string& def, const char* doc) {
    rows += "| `" + prefix + key + "` | " + unit + " | " + def + " | " + doc + " |\n";
  }
  void Number(const char* key, double& x, const char* unit, const char* doc, Check) {
    Row(key, unit, FormatNumber(IsDegrees(unit) ? x / kDegToRad : x), doc);
  }
  void Integer(const char* key, int& x, const char* doc, int, int) {
    Row(key, "-", std::to_string(x), doc);
  }
  void Boolean(const char* key, bool& x, const char* doc) {
    Row(key, "-", x ? "true" : "false", doc);
  }
  void Text(const char* key, std::string& x, const char* doc) { Row(key, "-", x, doc); }
  template <class E, size_t N>
  void Choice(const char* key, E& x, const char* doc,
              const std::pair<const char*, E> (&options)[N]) {
    std::string def;
    for (const auto& [name, value] : options) {
      if (value == x) def = name;
    }
    Row(key, "-", def, doc);
  }
  void Point(const char* key, Eigen::Vector2d& x, double* y, const char* unit, const char* doc) {
    const std::string mid = y && *y != 0.0 ? FormatNumber(*y) + ", " : "";
    Row(key, unit, "[" + FormatNumber(x[0]) + ", " + mid + FormatNumber(x[1]) + "]", doc);
  }
  void Vector(const char* key, Eigen::Vector3d& x, const char* unit, const char* doc) {
    Row(key, unit,
        "[" + FormatNumber(x[0]) + ", " + FormatNumber(x[1]) + ", " + FormatNumber(x[2]) + "]",
        doc);
  }
  template <class T>
  void Section(const char* key, T& sub, const char*) {
    const std::string saved = prefix;
    prefix += std::string(key) + ".";
    scene_keys::Describe(*this, sub);
    prefix = saved;
  }
  template <class T>
  void List(const char* key, std::vector<T>& items, const char* doc) {
    Row(key, "list", std::to_string(items.size()) + " entries", doc);
    const std::string saved = prefix;
    prefix += std::string(key) + "[].";
    T item = items.empty() ? T{} : items.front();
    scene_keys::Describe(*this, item);
    prefix = saved;
  }
};

// Puts an override's value into the YAML tree at its dotted path.
void ApplyOverride(YAML::Node root, const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    FailOverride(o.path, "", "value is not valid YAML: " + e.msg);
  }
  // Components are map keys, each optionally followed by list indices: a.b[0].c
  struct Part {
    std::string key;
    std::vector<size_t> indices;
  };
  std::vector<Part> parts;
  std::stringstream ss(o.path);
  for (std::string text; std::getline(ss, text, '.');) {
    Part part;
    const size_t br = text.find('[');
    part.key = text.substr(0, br);
    if (part.key.empty()) FailOverride(o.path, "", "empty component in key path");
    for (size_t pos = br; pos != std::string::npos; pos = text.find('[', pos + 1)) {
      const size_t close = text.find(']', pos);
      const std::string idx =
          close == std::string::npos ? "" : text.substr(pos + 1, close - pos - 1);
      if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos) {
        FailOverride(o.path, "", "bad list index in '" + text + "'");
      }
      part.indices.push_back(std::stoul(idx));
    }
    parts.push_back(part);
  }
  // yaml-cpp's Node::operator= writes through to the referenced node; reset() rebinds.
  YAML::Node node;
  node.reset(root);
  for (size_t i = 0; i < parts.size(); ++i) {
    const Part& part = parts[i];
    const bool last = i + 1 == parts.size();
    if (!node.IsMap()) FailOverride(o.path, "", "'" + part.key + "' is not in a section");
    if (last && part.indices.empty()) {
      node[part.key] = value;
      return;
    }
    YAML::Node child;
    child.reset(node[part.key]);
    if (!child.IsDefined() || child.IsNull()) {
      if (!part.indices.empty()) {
        FailOverride(o.path, "", "'" + part.key + "' has no list to index");
      }
      node[part.key] = YAML::Node(YAML::NodeType::Map);
      child.reset(node[part.key]);
    }
    for (size_t j = 0; j < part.indices.size(); ++j) {
      if (!child.IsSequence() || part.indices[j] >= child.size()) {
        FailOverride(
            o.path, "",
            "index " + std::to_string(part.indices[j]) + " is out of range for '" + part.key + "'");
      }
      if (last && j + 1 == part.indices.size()) {
        child[part.indices[j]] = value;
        return;
      }
      child.reset(child[part.indices[j]]);
    }
    node.reset(child);
  }
}

SceneDef ParseScene(YAML::Node root, const Source& src) {
  if (!root.IsMap()) {
    throw SceneError(src.name + ": the scene must be a YAML map of sections", src.name, 0, 0, "",
                     "the scene must be a YAML map of sections");
  }
  SceneDef scene = DefaultScene();
  Reader r(root, "", src);
  scene_keys::Describe(r, scene);
  r.Finish();
  // Cross-field checks.
  const auto fail = [&](const char* key, const std::string& msg) {
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    YAML::Node n;
    n.reset(root);
    for (const std::string& p : parts) {
      if (!n.IsMap() || !n[p].IsDefined()) {
        n.reset(YAML::Node());
        break;
      }
      n.reset(n[p]);
    }
    r.Fail(n, key, msg);
  };
  const SimulationDef& sim = scene.simulation;
  const double ratio = sim.output_interval_s / sim.dt_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || ratio < 1.0 - 1e-9) {
    fail("simulation.output_interval", "must be a whole multiple of simulation.dt");
  }
  const double cratio = scene.controller.period_s / sim.dt_s;
  if (std::abs(cratio - std::round(cratio)) > 1e-9 * cratio || cratio < 1.0 - 1e-9) {
    fail("controller.period", "must be a whole multiple of simulation.dt");
  }
  // Zero (none, every step) or whole steps: the world can only act at its steps.
  for (const auto& [key, seconds] :
       {std::pair{"sensor.depth.sample_period", scene.sensor.depth.sample_period_s},
        std::pair{"vehicle.weight.delay", scene.vehicle.weight.delay_s}}) {
    const double steps = seconds / sim.dt_s;
    if (seconds > 0 && (std::abs(steps - std::round(steps)) > 1e-9 * steps || steps < 1.0 - 1e-9)) {
      fail(key, "must be 0 or a whole multiple of simulation.dt");
    }
    // The servo keeps one command per step of its delay: no longer than the run.
    if (seconds > sim.duration_s) fail(key, "must not exceed simulation.duration");
  }
  // Sizes that would exhaust time or memory are refused before anything runs. The runner keeps
  // every output row in memory for summary.json (17 doubles each): 1e7 rows are 1.3 GB.
  if (sim.duration_s / sim.dt_s > kMaxSteps) {
    fail("simulation.duration",
         "duration / dt = " + std::to_string(static_cast<long long>(sim.duration_s / sim.dt_s)) +
             " steps exceeds the limit of 1e9");
  }
  if (sim.duration_s / sim.output_interval_s > kMaxRows) {
    fail("simulation.output_interval",
         "duration / output_interval = " +
             std::to_string(static_cast<long long>(sim.duration_s / sim.output_interval_s)) +
             " rows exceeds the limit of 1e7");
  }
  const WavesDef& waves = scene.waves;
  if (waves.enabled && waves.type == WaveType::kRegular && waves.height_m > 0 &&
      waves.length_m <= 0 && waves.period_s <= 0) {
    fail("waves.length", "give waves.length or waves.period (> 0)");
  }
  for (const WaveSteepness& w : RegularWaveSteepnesses(scene)) {
    if (w.steepness <= kBreakingSteepness) continue;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "H/λ = %.4g at λ = %.4g m exceeds the breaking limit 1/7: no such wave exists",
                  w.steepness, w.length_m);
    fail(w.key == "waves" ? "waves.height" : "waves.components", buf);
  }
  if (waves.type == WaveType::kJonswap && !(waves.gamma >= 1.0 && waves.gamma <= 20.0)) {
    fail("waves.gamma", "must be in [1, 20]");
  }
  const bool spectrum =
      waves.type == WaveType::kJonswap || waves.type == WaveType::kPiersonMoskowitz;
  const int own = spectrum ? waves.spectrum_components
                           : (waves.type == WaveType::kRegular && waves.height_m > 0 ? 1 : 0);
  if (own + static_cast<int>(waves.components.size()) > 512) {
    fail("waves.components", "the sea may have at most 512 components in all");
  }
  for (size_t i = 1; i < scene.controller.schedule.size(); ++i) {
    if (scene.controller.schedule[i].t_s <= scene.controller.schedule[i - 1].t_s) {
      fail("controller.schedule", "times must increase");
    }
  }
  const VehicleDef& v = scene.vehicle;
  for (const SceneProblem& p : MeshHullProblems(scene)) fail(p.key.c_str(), p.message);
  for (const SceneProblem& p : MotionProblems(scene)) fail(p.key.c_str(), p.message);
  if (v.mass_in_air_kg <= v.weight.mass_kg) {
    fail("vehicle.mass_in_air", "must exceed vehicle.weight.mass");
  }
  if (v.mass_in_water_kg >= v.mass_in_air_kg) {
    fail("vehicle.mass_in_water", "must be below vehicle.mass_in_air");
  }
  if (scene.controller.soft_limit_m > v.weight.travel_limit_m) {
    fail("controller.soft_limit", "must not exceed vehicle.weight.travel_limit");
  }
  if (scene.cable.model == CableModel::kLumped && !(scene.cable.mass_per_length_kgpm > 0.0)) {
    fail("cable.mass_per_length", "must be > 0 for the lumped cable (cable.model: lumped)");
  }
  if (v.initial_chord_ratio > 1.05) {
    fail("vehicle.initial_chord_ratio", "must be <= 1.05 (the cable would start overstretched)");
  }
  return scene;
}

}  // namespace

Override ParseOverride(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) {
    FailOverride(text, "", "expected key.path=value");
  }
  Override o{text.substr(0, eq), text.substr(eq + 1)};
  if (o.path.empty()) FailOverride(text, "", "empty key path");
  return o;
}

SceneDef LoadSceneFromString(const std::string& yaml, const std::string& source_name,
                             const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    const std::string where = source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                              std::to_string(e.mark.column + 1);
    throw SceneError(where + ": invalid YAML: " + e.msg, source_name, e.mark.line + 1,
                     e.mark.column + 1, "", "invalid YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  Source src{source_name, {}};
  for (const Override& o : overrides) {
    if (!root.IsMap()) break;
    ApplyOverride(root, o);
    src.override_paths.push_back(o.path);
  }
  return ParseScene(root, src);
}

SceneDef LoadSceneFile(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SceneError(path + ": cannot open scene file", path, 0, 0, "", "cannot open scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  SceneDef scene = LoadSceneFromString(buf.str(), path, overrides);
  // Mesh files named in the scene file are relative to it; those given by --set to the working
  // directory. Both are made absolute, so the scene as written (scene.yaml) finds them too.
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  for (auto [key, hull] : {std::pair{"ship.hull.mesh", &scene.ship.hull},
                           std::pair{"vehicle.hull.mesh", &scene.vehicle.hull}}) {
    if (hull->mesh_path.empty()) continue;
    bool overridden = false;
    for (const Override& o : overrides) overridden = overridden || o.path == key;
    std::filesystem::path p(hull->mesh_path);
    if (p.is_relative() && !overridden) p = dir / p;
    hull->mesh_path = std::filesystem::absolute(p).lexically_normal().string();
  }
  return scene;
}

std::string SceneToYaml(const SceneDef& scene) {
  SceneDef copy = scene;
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer w(out);
  scene_keys::Describe(w, copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string SceneKeysMarkdown() {
  SceneDef scene = DefaultScene();
  DocWriter d;
  scene_keys::Describe(d, scene);
  return "| key | unit | default | meaning |\n|---|---|---|---|\n" + d.rows;
}

}  // namespace towsim
