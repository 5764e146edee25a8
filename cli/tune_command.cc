#include "towsim/cli/tune_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "towsim/cli/exit_codes.h"
#include "towsim/scene/scene_io.h"
#include "towsim/study/tuning.h"

namespace towsim::cli {
namespace {

namespace fs = std::filesystem;

std::string Num(double v) {
  if (std::isnan(v)) return "nan";
  char b[48];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string Short(double v, const char* f = "%.3g") {
  if (std::isnan(v)) return "never";
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void Write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::runtime_error(p.string() + ": cannot write");
}

// One column of the report: a set of gains and what they achieved.
struct Column {
  std::string title;
  study::PidGains g;
  double value;
  study::RunMetrics m;
};

std::string Report(const SceneDef& scene, const study::TuneResult& r,
                   const std::vector<Column>& cols, study::Objective objective) {
  std::string md = "# PID tuning of " + scene.name + "\n\n";
  md += "study::Objective " + ToString(objective) + ", " + std::to_string(r.history.size()) +
        " simulations, stopped: " + r.stop_reason + ".\n\n| | ";
  std::string rule = "|---|";
  for (const Column& c : cols) {
    md += c.title + " | ";
    rule += "---|";
  }
  md += "\n" + rule + "\n";
  const auto row = [&](const std::string& name, auto get) {
    md += "| " + name + " | ";
    for (const Column& c : cols) md += get(c) + " | ";
    md += "\n";
  };
  row("Kp", [](const Column& c) { return Short(c.g.kp, "%.4g"); });
  row("Ki", [](const Column& c) { return Short(c.g.ki, "%.4g"); });
  row("Kd", [](const Column& c) { return Short(c.g.kd, "%.4g"); });
  row("objective (" + ToString(objective) + ")",
      [](const Column& c) { return Short(c.value, "%.4g"); });
  row("IAE [m s]", [](const Column& c) { return Short(c.m.iae, "%.4g"); });
  row("max deviation [%]", [](const Column& c) { return Short(c.m.max_deviation_pct, "%.3g"); });
  for (size_t i = 0; i < cols.front().m.stages.size(); ++i) {
    const std::string st = cols.front().m.stages[i].name;
    const auto stage = [&](const Column& c) -> const study::StageMetrics* {
      return i < c.m.stages.size() ? &c.m.stages[i] : nullptr;
    };
    row(st + " max deviation [%]", [&](const Column& c) {
      return stage(c) ? Short(stage(c)->max_deviation_pct) : std::string("-");
    });
    row(st + " settling time (2%) [s]", [&](const Column& c) {
      return stage(c) ? Short(stage(c)->settling_s, "%.1f") : std::string("-");
    });
    row(st + " overshoot [m]", [&](const Column& c) {
      return stage(c) ? Short(stage(c)->overshoot_m, "%.2f") : std::string("-");
    });
    row(st + " weight travel [m]", [&](const Column& c) {
      return stage(c) ? Short(stage(c)->weight_travel_m, "%.3f") : std::string("-");
    });
    row(st + " time at the stops [s]", [&](const Column& c) {
      return stage(c) ? Short(stage(c)->weight_at_stop_s, "%.1f") : std::string("-");
    });
  }
  return md;
}

}  // namespace

int TuneCommand(const TuneOptions& o) {
  SceneDef scene;
  study::TuneSettings ts;
  try {
    std::vector<Override> overrides;
    for (const std::string& s : o.sets) overrides.push_back(ParseOverride(s));
    scene = LoadSceneFile(o.scene_path, overrides);
  } catch (const SceneError& e) {
    std::cerr << "towsim: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!study::ParseObjective(o.objective, &ts.objective)) {
    std::cerr << "towsim tune: --objective: '" << o.objective
              << "' is not one of iae, itae, max-dev\n";
    return kExitBadInput;
  }
  ts.budget = o.budget;
  ts.algorithm = o.algorithm;
  const fs::path out = o.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::cerr << "towsim tune: " << out.string() << ": cannot create output folder\n";
    return kExitOutput;
  }
  double best = INFINITY;
  if (!o.quiet) {
    ts.on_evaluation = [&](int n, const study::PidGains& g, double v) {
      best = std::min(best, v);
      std::fprintf(stderr, "tune: %3d/%d  %s = %-10.5g best %-10.5g  kp %.4g ki %.4g kd %.4g\n", n,
                   o.budget, ToString(ts.objective).c_str(), v, best, g.kp, g.ki, g.kd);
    };
  }
  study::TuneResult r;
  try {
    r = study::TuneGains(scene, ts);
  } catch (const std::invalid_argument& e) {
    std::cerr << "towsim tune: " << o.scene_path << ": " << e.what() << "\n";
    return kExitBadInput;
  }

  // The paper's gains for comparison: simulated once more unless they are the start.
  const ControllerDef paper = DefaultScene().controller;
  std::vector<Column> cols;
  if (paper.kp == r.start.kp && paper.ki == r.start.ki && paper.kd == r.start.kd) {
    cols.push_back({"start = paper", r.start, r.start_value, r.start_metrics});
  } else {
    SceneDef p = scene;
    p.controller.kp = paper.kp;
    p.controller.ki = paper.ki;
    p.controller.kd = paper.kd;
    const study::RunMetrics pm =
        study::ComputeRunMetrics(p, TimeseriesFromSamples(SimulateSamples(p)));
    cols.push_back({"paper", {paper.kp, paper.ki, paper.kd}, pm.Value(ts.objective), pm});
    cols.push_back({"start", r.start, r.start_value, r.start_metrics});
  }
  cols.push_back({"tuned", r.best, r.best_value, r.best_metrics});

  SceneDef tuned = scene;
  tuned.name = scene.name + "_tuned";
  tuned.controller.kp = r.best.kp;
  tuned.controller.ki = r.best.ki;
  tuned.controller.kd = r.best.kd;
  std::string hist = "evaluation,kp,ki,kd,objective,ok";
  for (const std::string& c : study::MetricColumns(scene)) hist += "," + c;
  hist += "\n";
  const size_t n_stages = r.start_metrics.stages.size();
  for (size_t i = 0; i < r.history.size(); ++i) {
    const study::TuneEvaluation& e = r.history[i];
    hist += std::to_string(i + 1) + "," + Num(e.gains.kp) + "," + Num(e.gains.ki) + "," +
            Num(e.gains.kd) + "," + Num(e.value) + "," + (e.ok ? "1" : "0");
    for (double v : study::MetricValues(e.metrics, n_stages)) {
      hist += ',';
      hist += Num(v);
    }
    hist += "\n";
  }
  const std::string md = Report(scene, r, cols, ts.objective);
  try {
    Write(out / "tuned.yaml", "# Written by towsim tune from " + o.scene_path + " (objective " +
                                  ToString(ts.objective) + ")\n" + SceneToYaml(tuned));
    Write(out / "tune_history.csv", hist);
    Write(out / "tune_report.md", md);
  } catch (const std::exception& e) {
    std::cerr << "towsim tune: " << e.what() << "\n";
    return kExitOutput;
  }
  std::cout << md;
  if (!o.quiet) std::cerr << "towsim tune: wrote " << (out / "tuned.yaml").string() << "\n";
  return 0;
}

}  // namespace towsim::cli
