#include "towsim/cli/tune_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <tuple>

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

// "1:8,11": the seeds as --seeds takes them, runs of consecutive seeds as ranges.
std::string SeedsText(const std::vector<int>& seeds) {
  std::string t;
  for (size_t i = 0; i < seeds.size();) {
    size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!t.empty()) t += ',';
    t += std::to_string(seeds[i]);
    if (j > i) {
      t += ':';
      t += std::to_string(seeds[j]);
    }
    i = j + 1;
  }
  return t;
}

// By how much `tuned` lowers `base`: 100 (1 − tuned/base) % (negative: it raises it).
double ImprovementPct(double base, double tuned) { return 100.0 * (1.0 - tuned / base); }

// "lower the held-out mean iae by 12.3 % (98.1 → 86)", or "raise …" if it does.
std::string Improvement(const std::string& what, double base, double tuned) {
  const double pct = ImprovementPct(base, tuned);
  return std::string(pct >= 0 ? "lower " : "raise ") + what + " by " +
         Short(std::fabs(pct), "%.1f") + " % (" + Short(base, "%.4g") + " → " +
         Short(tuned, "%.4g") + ")";
}

// One column of the report: a set of gains and what they achieved.
struct Column {
  std::string title, key;  // key: its name in tune_seeds.json
  std::string whose;       // "the paper's", in the report's sentences
  study::PidGains g;
  double value;
  study::RunMetrics m;
  study::SeedRuns tuning, holdout;  // with seeds / holdout seeds
};

std::string Report(const SceneDef& scene, const study::TuneResult& r,
                   const std::vector<Column>& cols, const study::TuneSettings& ts) {
  const std::string obj = ToString(ts.objective);
  const bool robust = !ts.seeds.empty();
  std::string md = "# PID tuning of " + scene.name + "\n\n";
  md += "Objective " + obj;
  if (robust) {
    md += ", the " + ToString(ts.aggregate) + " over " + std::to_string(ts.seeds.size()) +
          " seeds (" + SeedsText(ts.seeds) + "; each sets waves.seed and sensor.depth.seed)";
  }
  md += ", " + std::to_string(r.history.size());
  if (robust) {
    md += " evaluations (" + std::to_string(r.history.size() * ts.seeds.size()) + " simulations)";
  } else {
    md += " simulations";
  }
  md += ", stopped: " + r.stop_reason + ".\n\n| | ";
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
  row("objective (" + obj + (robust ? ", " + ToString(ts.aggregate) : std::string()) + ")",
      [](const Column& c) { return Short(c.value, "%.4g"); });
  if (robust) {
    row("tuning seeds: mean " + obj, [](const Column& c) { return Short(c.tuning.mean, "%.4g"); });
    row("tuning seeds: worst " + obj,
        [](const Column& c) { return Short(c.tuning.worst, "%.4g"); });
  }
  if (!ts.holdout.empty()) {
    row("held-out seeds: mean " + obj,
        [](const Column& c) { return Short(c.holdout.mean, "%.4g"); });
    row("held-out seeds: worst " + obj,
        [](const Column& c) { return Short(c.holdout.worst, "%.4g"); });
  }
  if (!robust) {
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
  }
  if (!ts.holdout.empty()) {
    md += "\n";
    // Against the paper's column (the first) and, if it is another, the start's.
    const Column& tuned = cols.back();
    md += "On the " + std::to_string(ts.holdout.size()) +
          (ts.holdout.size() == 1 ? " held-out seed (" : " held-out seeds (") +
          SeedsText(ts.holdout) + "), not tuned on:\n\n";
    for (size_t i = 0; i + 1 < cols.size(); ++i) {
      const Column& base = cols[i];
      md +=
          "- against " + base.whose + " gains, the tuned gains " +
          Improvement("the held-out mean " + obj, base.holdout.mean, tuned.holdout.mean) + " and " +
          Improvement("the worst held-out " + obj, base.holdout.worst, tuned.holdout.worst) + ".\n";
    }
    md += "\n";
  }
  if (robust || !ts.holdout.empty()) {
    if (ts.holdout.empty()) md += "\n";
    md += "| seed | | ";
    for (const Column& c : cols) md += c.title + " | ";
    md += "\n" + rule + "---|\n";
    const auto seed_rows = [&](const std::string& set, const study::SeedRuns Column::*runs) {
      const size_t n = (cols.front().*runs).runs.size();
      for (size_t k = 0; k < n; ++k) {
        md += "| " + std::to_string((cols.front().*runs).runs[k].seed) + " | " + set + " | ";
        for (const Column& c : cols) {
          const study::SeedRun& run = (c.*runs).runs[k];
          md += (run.ok ? Short(run.value, "%.4g") : std::string("stopped")) + " | ";
        }
        md += "\n";
      }
    };
    seed_rows("tuning", &Column::tuning);
    seed_rows("held out", &Column::holdout);
    md += "\n" + obj +
          " per seed, also in tune_seeds.json; every metric of each tuning run is in "
          "tune_history.csv.\n";
  }
  return md;
}

std::string JsonNum(double v) { return std::isfinite(v) ? Num(v) : "null"; }

std::string SeedRunsJson(const study::SeedRuns& s) {
  std::string j = "{\"mean\": " + JsonNum(s.mean) + ", \"worst\": " + JsonNum(s.worst) +
                  ", \"ok\": " + (s.ok ? "true" : "false") + ", \"per_seed\": [";
  for (size_t i = 0; i < s.runs.size(); ++i) {
    j += std::string(i ? ", " : "") + "{\"seed\": " + std::to_string(s.runs[i].seed) +
         ", \"value\": " + JsonNum(s.runs[i].value) +
         ", \"ok\": " + (s.runs[i].ok ? "true" : "false") + "}";
  }
  return j + "]}";
}

std::string SeedsJson(const std::vector<int>& seeds) {
  std::string j = "[";
  for (size_t i = 0; i < seeds.size(); ++i) j += (i ? ", " : "") + std::to_string(seeds[i]);
  return j + "]";
}

// tune_seeds.json: every column's runs on the tuning and the held-out seeds, and the tuned gains'
// improvement of the held-out mean and worst against each other column.
std::string SeedReportJson(const std::vector<Column>& cols, const study::TuneSettings& ts) {
  std::string j = "{\n  \"objective\": \"" + ToString(ts.objective) + "\",\n";
  j += "  \"aggregate\": " +
       (ts.seeds.empty() ? std::string("null") : "\"" + ToString(ts.aggregate) + "\"") + ",\n";
  j += "  \"tuning_seeds\": " + SeedsJson(ts.seeds) + ",\n";
  j += "  \"holdout_seeds\": " + SeedsJson(ts.holdout) + ",\n  \"gains\": {\n";
  for (size_t i = 0; i < cols.size(); ++i) {
    const Column& c = cols[i];
    j += "    \"" + c.key + "\": {\"kp\": " + JsonNum(c.g.kp) + ", \"ki\": " + JsonNum(c.g.ki) +
         ", \"kd\": " + JsonNum(c.g.kd) +
         ",\n      \"tuning\": " + (ts.seeds.empty() ? "null" : SeedRunsJson(c.tuning)) +
         ",\n      \"holdout\": " + (ts.holdout.empty() ? "null" : SeedRunsJson(c.holdout)) + "}" +
         (i + 1 < cols.size() ? "," : "") + "\n";
  }
  j += "  },\n  \"holdout_improvement_pct\": ";
  if (ts.holdout.empty()) {
    j += "null";
  } else {
    // The tuned gains against each other column: by how much they lower its mean and worst.
    const Column& tuned = cols.back();
    j += "{";
    for (size_t i = 0; i + 1 < cols.size(); ++i) {
      j += std::string(i ? ", " : "") + "\"against_" + cols[i].key +
           "\": {\"mean\": " + JsonNum(ImprovementPct(cols[i].holdout.mean, tuned.holdout.mean)) +
           ", \"worst\": " + JsonNum(ImprovementPct(cols[i].holdout.worst, tuned.holdout.worst)) +
           "}";
    }
    j += "}";
  }
  j += "\n}\n";
  return j;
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
  if (!study::ParseAggregate(o.aggregate.empty() ? "mean" : o.aggregate, &ts.aggregate)) {
    std::cerr << "towsim tune: --aggregate: '" << o.aggregate << "' is not one of mean, worst\n";
    return kExitBadInput;
  }
  for (const auto& [option, text, seeds] : {std::tuple{"--seeds", &o.seeds, &ts.seeds},
                                            std::tuple{"--holdout", &o.holdout, &ts.holdout}}) {
    if (text->empty()) continue;
    try {
      *seeds = study::ParseSeeds(*text);
    } catch (const std::invalid_argument& e) {
      std::cerr << "towsim tune: " << option << ": " << e.what() << "\n";
      return kExitBadInput;
    }
  }
  if (!o.aggregate.empty() && ts.seeds.empty()) {
    std::cerr << "towsim tune: --aggregate: needs --seeds (it chooses how the seeds' objectives "
                 "combine)\n";
    return kExitBadInput;
  }
  ts.budget = o.budget;
  ts.algorithm = o.algorithm;
  const bool robust = !ts.seeds.empty();
  const fs::path out = o.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::cerr << "towsim tune: " << out.string() << ": cannot create output folder\n";
    return kExitOutput;
  }
  double best = INFINITY;
  const std::string value_name =
      robust ? ToString(ts.aggregate) + " " + ToString(ts.objective) : ToString(ts.objective);
  if (!o.quiet) {
    ts.on_evaluation = [&](int n, const study::PidGains& g, double v) {
      best = std::min(best, v);
      std::fprintf(stderr, "tune: %3d/%d  %s = %-10.5g best %-10.5g  kp %.4g ki %.4g kd %.4g\n", n,
                   o.budget, value_name.c_str(), v, best, g.kp, g.ki, g.kd);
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
  const study::TuneEvaluation& start_eval = r.history.front();
  const study::TuneEvaluation* best_eval = &start_eval;
  for (const study::TuneEvaluation& e : r.history) {
    if (e.gains.kp == r.best.kp && e.gains.ki == r.best.ki && e.gains.kd == r.best.kd) {
      best_eval = &e;
      break;
    }
  }
  std::vector<Column> cols;
  if (paper.kp == r.start.kp && paper.ki == r.start.ki && paper.kd == r.start.kd) {
    cols.push_back({"start = paper", "start", "the paper's", r.start, r.start_value,
                    r.start_metrics, start_eval.over_seeds, r.start_holdout});
  } else {
    const study::PidGains pg{paper.kp, paper.ki, paper.kd};
    Column pc{"paper", "paper", "the paper's", pg, 0.0, {}, {}, {}};
    if (robust) {
      pc.tuning = study::RunOverSeeds(scene, pg, ts.seeds, ts.objective);
      pc.value = pc.tuning.Value(ts.aggregate);
    } else {
      SceneDef p = scene;
      p.controller.kp = paper.kp;
      p.controller.ki = paper.ki;
      p.controller.kd = paper.kd;
      pc.m = study::ComputeRunMetrics(p, TimeseriesFromSamples(SimulateSamples(p)));
      pc.value = pc.m.Value(ts.objective);
    }
    pc.holdout = study::RunOverSeeds(scene, pg, ts.holdout, ts.objective);
    cols.push_back(pc);
    cols.push_back({"start", "start", "the starting", r.start, r.start_value, r.start_metrics,
                    start_eval.over_seeds, r.start_holdout});
  }
  cols.push_back({"tuned", "tuned", "the tuned", r.best, r.best_value, r.best_metrics,
                  best_eval->over_seeds, r.best_holdout});

  SceneDef tuned = scene;
  tuned.name = scene.name + "_tuned";
  tuned.controller.kp = r.best.kp;
  tuned.controller.ki = r.best.ki;
  tuned.controller.kd = r.best.kd;
  // With seeds, a row per seed's run: its objective beside the evaluation's aggregate.
  std::string hist = robust ? "evaluation,seed,kp,ki,kd,objective,aggregate,ok"
                            : "evaluation,kp,ki,kd,objective,ok";
  for (const std::string& c : study::MetricColumns(scene)) hist += "," + c;
  hist += "\n";
  const size_t n_stages = r.start_metrics.stages.size();
  const auto hist_row = [&](size_t i, const study::TuneEvaluation& e, const study::SeedRun* run) {
    hist += std::to_string(i + 1) + "," + (run ? std::to_string(run->seed) + "," : "") +
            Num(e.gains.kp) + "," + Num(e.gains.ki) + "," + Num(e.gains.kd) + "," +
            (run ? Num(run->value) + "," + Num(e.value) : Num(e.value)) + "," +
            ((run ? run->ok : e.ok) ? "1" : "0");
    for (double v : study::MetricValues(run ? run->metrics : e.metrics, n_stages)) {
      hist += ',';
      hist += Num(v);
    }
    hist += "\n";
  };
  for (size_t i = 0; i < r.history.size(); ++i) {
    const study::TuneEvaluation& e = r.history[i];
    if (!robust) hist_row(i, e, nullptr);
    for (const study::SeedRun& run : e.over_seeds.runs) hist_row(i, e, &run);
  }
  const std::string md = Report(scene, r, cols, ts);
  try {
    std::string how = "objective " + ToString(ts.objective);
    if (robust) how += ", " + ToString(ts.aggregate) + " over seeds " + SeedsText(ts.seeds);
    Write(out / "tuned.yaml", "# Written by towsim tune from " + o.scene_path + " (" + how + ")\n" +
                                  SceneToYaml(tuned));
    Write(out / "tune_history.csv", hist);
    Write(out / "tune_report.md", md);
    if (robust || !ts.holdout.empty()) Write(out / "tune_seeds.json", SeedReportJson(cols, ts));
  } catch (const std::exception& e) {
    std::cerr << "towsim tune: " << e.what() << "\n";
    return kExitOutput;
  }
  std::cout << md;
  if (!o.quiet) std::cerr << "towsim tune: wrote " << (out / "tuned.yaml").string() << "\n";
  return 0;
}

}  // namespace towsim::cli
