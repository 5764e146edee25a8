// The `towsim` command: run and validate scenes, and solve the cable alone.
// Exit codes (docs/errors.md): 0 success, 2 bad input (scene, --set or command line),
// 3 the run stopped on numerical trouble, 4 output cannot be written, 5 an external tool
// (gnuplot, ffmpeg) is missing or failed, 130 interrupted.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "towsim/cli/analysis_commands.h"
#include "towsim/cli/exit_codes.h"
#include "towsim/cli/sweep_command.h"
#include "towsim/cli/tune_command.h"
#include "towsim/hydro/catenary.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/simulation.h"
#include "towsim/study/runner.h"

namespace {

using namespace towsim::cli;  // exit codes

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop.store(true); }

towsim::SceneDef Load(const std::string& path, const std::vector<std::string>& sets) {
  std::vector<towsim::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(towsim::ParseOverride(s));
  return towsim::LoadSceneFile(path, overrides);
}

// A bar on a terminal, plain lines every 10 % otherwise.
std::function<void(double, double)> MakeProgress() {
  const bool tty = isatty(STDERR_FILENO);
  auto last_decile = std::make_shared<int>(-1);
  return [tty, last_decile](double t, double T) {
    const double f = T > 0 ? t / T : 1.0;
    if (tty) {
      const int width = 40, filled = static_cast<int>(f * width + 0.5);
      std::fprintf(stderr, "\r[%s%s] %5.1f%%  t = %.1f / %.1f s", std::string(filled, '#').c_str(),
                   std::string(width - filled, ' ').c_str(), f * 100, t, T);
      if (f >= 1.0) std::fprintf(stderr, "\n");
    } else {
      const int decile = static_cast<int>(f * 10 + 1e-9);
      if (decile != *last_decile) {
        *last_decile = decile;
        std::fprintf(stderr, "progress: %3d%%  t = %.1f s\n", decile * 10, t);
      }
    }
  };
}

int RunCommand(const std::string& scene_path, const std::string& out,
               const std::vector<std::string>& sets, bool quiet) {
  const towsim::SceneDef scene = Load(scene_path, sets);
  for (const std::string& w : towsim::SceneWarnings(scene)) {
    std::cerr << "towsim: warning: " << w << "\n";
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  towsim::study::RunOptions opt;
  opt.out_dir = out;
  if (!quiet) opt.progress = MakeProgress();
  opt.should_stop = [] { return g_stop.load(); };
  towsim::study::RunResult r;
  try {
    r = towsim::study::RunScene(scene, opt);
  } catch (const std::invalid_argument& e) {
    std::cerr << "towsim: " << scene_path << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!r.completed) {
    std::cerr << "\ntowsim: run stopped: " << r.message << "\n"
              << "towsim: results up to that time are in " << out
              << " (summary.json says complete: false)\n";
    return g_stop.load() ? kExitInterrupted : kExitNumerical;
  }
  if (!quiet) {
    std::cerr << "towsim: wrote " << r.rows << " rows to " << out
              << "/timeseries.csv, with summary.json and scene.yaml"
              << (scene.cable.model == towsim::CableModel::kLumped ? " and cable_nodes.csv" : "")
              << "\n";
  }
  return 0;
}

int CatenaryCommand(double span_x, double span_z, double length, double stiffness,
                    double mass_per_length, double gravity, bool json, int shape_points) {
  towsim::hydro::CatenaryParams p;
  p.unstretched_length_m = length;
  p.axial_stiffness_N = stiffness * length;
  p.weight_per_length_N_per_m = mass_per_length * gravity;
  try {
    towsim::hydro::CheckCatenaryParams(p);
  } catch (const std::invalid_argument& e) {
    std::cerr << "towsim catenary: " << e.what() << "\n";
    return kExitBadInput;
  }
  const towsim::hydro::CatenarySolution s =
      towsim::hydro::SolveCatenary(p, span_x, span_z, nullptr);
  if (s.status != towsim::hydro::CatenaryStatus::kOk) {
    std::cerr << "towsim catenary: " << towsim::hydro::ToString(s.status) << "\n";
    return kExitNumerical;
  }
  if (shape_points >= 2) {
    // The stretched shape at equally spaced unstretched arc lengths s from the bottom end, with
    // the tension there, T(s) = sqrt(H^2 + (V + w s)^2).
    std::vector<Eigen::Vector2d> pts(static_cast<size_t>(shape_points));
    towsim::hydro::CatenaryShape(p, s, span_x, shape_points, pts.data());
    std::printf("s_m,x_m,z_m,tension_N\n");
    for (int i = 0; i < shape_points; ++i) {
      const double arc = length * i / (shape_points - 1);
      const double v = s.vertical_force_bottom_N + p.weight_per_length_N_per_m * arc;
      std::printf("%.9g,%.9g,%.9g,%.9g\n", arc, pts[i].x(), pts[i].y(),
                  std::hypot(s.horizontal_tension_N, v));
    }
    return 0;
  }
  if (json) {
    std::printf(
        "{\"force_top_N\": [%.9g, %.9g], \"force_bottom_N\": [%.9g, %.9g], "
        "\"tension_top_N\": %.9g, \"tension_bottom_N\": %.9g, \"horizontal_tension_N\": %.9g, "
        "\"iterations\": %d}\n",
        s.force_on_top_N.x(), s.force_on_top_N.y(), s.force_on_bottom_N.x(),
        s.force_on_bottom_N.y(), s.tension_top_N, s.tension_bottom_N, s.horizontal_tension_N,
        s.iterations);
  } else {
    std::printf("force on top end     [N]: Fx = %.6g, Fz = %.6g\n", s.force_on_top_N.x(),
                s.force_on_top_N.y());
    std::printf("force on bottom end  [N]: Fx = %.6g, Fz = %.6g\n", s.force_on_bottom_N.x(),
                s.force_on_bottom_N.y());
    std::printf("tension top / bottom [N]: %.6g / %.6g\n", s.tension_top_N, s.tension_bottom_N);
  }
  return 0;
}

}  // namespace

// `towsim render ...` runs the sibling program towsim-render with the same arguments, so that
// OSMesa and LLVM are loaded by rendering only (cli/render_main.cc).
int ExecRender(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string render = (self.parent_path() / "towsim-render").string();
  if (!ec) execv(render.c_str(), argv);
  std::cerr << "towsim: cannot run " << render
            << " (the render command's program): " << std::strerror(errno) << "\n";
  return kExitTool;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "render") return ExecRender(argv);
  CLI::App app{
      "towsim: simulator of underwater towed systems (ship, cable, depth-controlled "
      "vehicle) in waves"};
  app.require_subcommand(1);

  std::string scene_path, out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  CLI::App* run = app.add_subcommand("run",
                                     "run a scene and write timeseries.csv, summary.json, "
                                     "scene.yaml (and cable_nodes.csv for the lumped cable)");
  run->add_option("scene", scene_path, "scene file (YAML)")->required();
  run->add_option("--out,-o", out_dir, "output folder (created if missing)")->required();
  run->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  run->add_flag("--quiet,-q", quiet, "no progress output");

  CLI::App* validate = app.add_subcommand(
      "validate", "check a scene without running it (it is built: meshes and floating too)");
  validate->add_option("scene", scene_path, "scene file (YAML)")->required();
  validate->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  bool print_scene = false;
  validate->add_flag("--print", print_scene, "print the scene as it would run");

  CLI::App* keys = app.add_subcommand("keys", "print every scene key with unit and default");

  double span_x = 0, span_z = 0, length = 0, stiffness = 0, mpl = 0, gravity = 9.80665;
  bool json = false;
  CLI::App* cat = app.add_subcommand("catenary",
                                     "solve the elastic catenary alone (bottom end "
                                     "at the origin, top end at (X, Z), z up)");
  cat->add_option("--span-x", span_x, "horizontal span X [m]")->required();
  cat->add_option("--span-z", span_z, "vertical span Z [m]")->required();
  cat->add_option("--length", length, "unstretched length L [m]")->required();
  cat->add_option("--stiffness", stiffness, "stiffness k [N/m]; EA = k L")->required();
  cat->add_option("--mass-per-length", mpl, "mass per length [kg/m]")->required();
  cat->add_option("--gravity", gravity, "gravity [m/s^2]");
  cat->add_flag("--json", json, "print JSON");
  int shape_points = 0;
  cat->add_option("--shape", shape_points,
                  "print the shape instead: N points as CSV s_m,x_m,z_m,tension_N (bottom end "
                  "first)")
      ->check(CLI::Range(2, 1000000));

  std::string run_dir, gnuplot = "gnuplot";
  bool check = false;
  CLI::App* report = app.add_subcommand(
      "report", "compare a run of the reference scene with the paper's Section 5 (items 1-9)");
  report->add_option("run", run_dir, "run folder (from towsim run)")->required();
  report->add_flag("--check", check, "exit 1 unless every item holds");
  CLI::App* plot =
      app.add_subcommand("plot", "plot a run's time histories and stage means (PNG, gnuplot)");
  plot->add_option("run", run_dir, "run folder (from towsim run)")->required();
  plot->add_option("--gnuplot", gnuplot, "the gnuplot program");

  std::string rao_body = "ship", rao_periods = "2:12:0.5", rao_reference;
  CLI::App* rao = app.add_subcommand(
      "rao", "heave and pitch RAOs from time-domain runs in regular waves (CSV and a plot)");
  rao->add_option("scene", scene_path, "scene file (YAML)")->required();
  rao->add_option("--out,-o", out_dir, "output folder (created if missing)")->required();
  rao->add_option("--body", rao_body, "ship (default) or vehicle");
  rao->add_option("--periods", rao_periods, "wave periods [s]: first:last:step or p1,p2,...");
  rao->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  rao->add_option("--gnuplot", gnuplot, "the gnuplot program");
  rao->add_option("--reference", rao_reference,
                  "a reference RAO table (CSV, '#' comments) to compare and plot: columns "
                  "period_s, heave_rao[_head|_beam], pitch_rao[_head|_beam]");

  double heel_max_deg = 60.0, heel_step_deg = 5.0;
  bool free_trim = false;
  CLI::App* stability = app.add_subcommand(
      "stability",
      "the ship's GM_T and righting arm GZ(heel) in calm water (prints; --out: gz.csv)");
  stability->add_option("scene", scene_path, "scene file (YAML)")->required();
  stability->add_option("--out,-o", out_dir, "output folder for gz.csv (created if missing)");
  stability->add_option("--set", sets, "override a scene key: key.path=value (repeatable)");
  stability->add_option("--heel-max", heel_max_deg, "largest heel [deg] (default 60, at most 180)");
  stability->add_option("--heel-step", heel_step_deg, "heel step [deg] (default 5)");
  stability->add_flag("--free-trim", free_trim,
                      "find the trim that balances the pitch moment at each heel (default: level)");

  towsim::cli::TuneOptions tune_opt;
  CLI::App* tune = app.add_subcommand(
      "tune", "find PID gains for the scene's schedule (derivative-free optimiser, NLopt)");
  tune->add_option("scene", tune_opt.scene_path, "scene file (YAML)")->required();
  tune->add_option("--out,-o", tune_opt.out_dir, "output folder (created if missing)")->required();
  tune->add_option("--set", tune_opt.sets, "override a scene key: key.path=value (repeatable)");
  tune->add_option("--budget", tune_opt.budget,
                   "sets of gains tried at most (default 60; with --seeds, a run per seed each)")
      ->check(CLI::Range(2, 100000));
  tune->add_option("--objective", tune_opt.objective,
                   "iae (integral |e| dt), itae (integral t|e| dt) or max-dev (largest stage "
                   "deviation, %)");
  tune->add_option("--algorithm", tune_opt.algorithm, "bobyqa (default), neldermead or sbplx");
  tune->add_option("--seeds", tune_opt.seeds,
                   "tune over these seeds of waves.seed and sensor.depth.seed: A:B (inclusive) or "
                   "a,b,c; needs an irregular sea or sensor noise");
  tune->add_option("--aggregate", tune_opt.aggregate,
                   "with --seeds: minimise the mean (default) or the worst seed's objective");
  tune->add_option("--holdout", tune_opt.holdout,
                   "after tuning, compare the start and tuned gains on these seeds (not tuned on)");
  tune->add_flag("--quiet,-q", tune_opt.quiet, "no progress output");

  towsim::cli::SweepOptions sweep_opt;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "run a scene over a grid or list of cases in parallel, or emit a Slurm array");
  sweep->add_option("scene", sweep_opt.scene_path, "scene file (YAML)");
  sweep->add_option("--out,-o", sweep_opt.out_dir, "sweep folder (created; resumed if it exists)");
  sweep->add_option("--grid", sweep_opt.grids, "key.path=v1,v2,... (repeatable: full grid)");
  sweep->add_option("--cases", sweep_opt.cases_csv, "CSV: a header of keys, one case per row");
  sweep->add_option("--set", sweep_opt.sets, "override a scene key for every case (repeatable)");
  sweep->add_option("--jobs,-j", sweep_opt.jobs, "parallel processes (default: hardware threads)")
      ->check(CLI::Range(1, 4096));
  sweep->add_option("--emit", sweep_opt.emit, "slurm: write a job-array script instead of running");
  sweep->add_option("--collect", sweep_opt.collect_dir, "gather a sweep folder into cases.csv");
  sweep->add_flag("--quiet,-q", sweep_opt.quiet, "no progress output");

  // Listed for --help; `towsim render ...` never gets here: main() hands it to towsim-render.
  app.add_subcommand("render",
                     "pictures: Figure-13 snapshots, image sequences, video (towsim render --help)")
      ->allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "towsim: " << e.what() << "\n"
              << "Run 'towsim --help' for usage.\n";
    return kExitBadInput;
  }

  try {
    if (*run) return RunCommand(scene_path, out_dir, sets, quiet);
    if (*validate) {
      const towsim::SceneDef scene = Load(scene_path, sets);
      try {
        // Built, not run: what only the build can check (mesh files, a hull that cannot
        // float, wave settings) is checked too.
        const towsim::Simulation sim(scene);
      } catch (const std::invalid_argument& e) {
        std::cerr << "towsim: " << scene_path << ": " << e.what() << "\n";
        return kExitBadInput;
      }
      if (print_scene) std::cout << towsim::SceneToYaml(scene);
      for (const std::string& w : towsim::SceneWarnings(scene)) {
        std::cerr << "towsim: warning: " << w << "\n";
      }
      std::cerr << scene_path << ": ok\n";
      return 0;
    }
    if (*keys) {
      std::cout << towsim::SceneKeysMarkdown();
      return 0;
    }
    if (*report) return towsim::cli::ReportCommand(run_dir, check);
    if (*tune) return towsim::cli::TuneCommand(tune_opt);
    if (*rao) {
      return towsim::cli::RaoCommand(scene_path, sets, rao_body, rao_periods, out_dir, gnuplot,
                                     rao_reference);
    }
    if (*stability) {
      return towsim::cli::StabilityCommand(scene_path, sets, out_dir, heel_max_deg, heel_step_deg,
                                           free_trim);
    }
    if (*sweep) return towsim::cli::SweepCommand(sweep_opt);
    if (*plot) return towsim::cli::PlotCommand(run_dir, gnuplot);
    if (*cat) {
      return CatenaryCommand(span_x, span_z, length, stiffness, mpl, gravity, json, shape_points);
    }
  } catch (const towsim::SceneError& e) {
    std::cerr << "towsim: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    std::cerr << "towsim: " << e.what() << "\n";
    return kExitOutput;
  }
  return 0;
}
