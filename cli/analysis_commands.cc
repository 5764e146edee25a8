#include "towsim/cli/analysis_commands.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "towsim/cli/exit_codes.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/hydrostatics.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/model.h"
#include "towsim/sim/simulation.h"
#include "towsim/sim/timeseries.h"
#include "towsim/study/rao.h"
#include "towsim/study/reproduction.h"
#include "towsim/study/runner.h"
#include "towsim/study/stats.h"

extern char** environ;

namespace towsim::cli {
namespace {

namespace fs = std::filesystem;

// The run's scene and time series, with errors that name the file.
struct RunFolder {
  SceneDef scene;
  Timeseries ts;
};

RunFolder ReadRun(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a run folder");
  const fs::path scene = dir / "scene.yaml", csv = dir / "timeseries.csv";
  if (!fs::exists(scene)) throw std::runtime_error(scene.string() + ": missing (run the scene)");
  if (!fs::exists(csv)) throw std::runtime_error(csv.string() + ": missing (run the scene)");
  RunFolder r{LoadSceneFile(scene.string()), ReadTimeseriesCsv(csv.string())};
  for (const std::string& c : SampleColumnNames()) {
    if (!r.ts.Has(c)) throw std::runtime_error(csv.string() + ":1: no column '" + c + "'");
  }
  if (r.ts.rows() < 2) throw std::runtime_error(csv.string() + ": fewer than two rows");
  return r;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw std::ios_base::failure(path.string() + ": cannot write");
}

// gnuplot's 1-based index of a timeseries.csv column.
int Col(const std::string& name) {
  const std::vector<std::string>& cols = SampleColumnNames();
  for (size_t i = 0; i < cols.size(); ++i) {
    if (cols[i] == name) return static_cast<int>(i) + 1;
  }
  throw std::logic_error("no column " + name);
}

std::string Quoted(const fs::path& p) {
  const std::string s = p.string();
  if (s.find('"') != std::string::npos) {
    throw std::runtime_error(s + ": a path with a double quote cannot be given to gnuplot");
  }
  return "\"" + s + "\"";
}

// One time-history figure: each curve is (column, title).
struct Curve {
  std::string column, title;
};
struct Figure {
  std::string file, ylabel;
  std::vector<Curve> curves;
};

std::string FigureScript(const Figure& f, const fs::path& csv, const fs::path& out_dir) {
  std::string s =
      "set output " + Quoted(out_dir / f.file) + "\nset ylabel \"" + f.ylabel + "\"\nplot ";
  for (size_t i = 0; i < f.curves.size(); ++i) {
    if (i > 0) s += ", \\\n     ";
    s += Quoted(csv) + " skip 1 using 1:" + std::to_string(Col(f.curves[i].column)) +
         " with lines lw 1.2 title \"" + f.curves[i].title + "\"";
  }
  return s + "\n";
}

// Stage means as whitespace-separated columns, for the Figure-20 bar charts.
std::string StageMeansData(const RunFolder& run) {
  const std::vector<double>& t = run.ts["t_s"];
  std::string d =
      "# stage window_start window_end depth_m target_m weight_m pitch_deg lift_N drag_N "
      "tension_top_N tension_bottom_N\n";
  for (const Stage& st : StagesOf(run.scene)) {
    if (t.back() < st.window_start_s) break;
    const auto mean = [&](const char* c) {
      return study::ComputeWindowStats(t, run.ts[c], st.window_start_s, st.t_end_s).mean;
    };
    char line[400];
    std::snprintf(line, sizeof line, "%s %.3f %.3f %.6g %s %.6g %.6g %.6g %.6g %.6g %.6g\n",
                  st.name.c_str(), st.window_start_s, st.t_end_s, mean("vehicle_z_m"),
                  st.has_target ? std::to_string(st.target_z_m).c_str() : "nan",
                  mean("weight_pos_m"), mean("vehicle_pitch_deg"), mean("vehicle_lift_N"),
                  mean("vehicle_drag_N"), mean("tension_towpoint_N"), mean("tension_vehicle_N"));
    d += line;
  }
  return d;
}

std::string PlotScript(const RunFolder& run, const fs::path& csv, const fs::path& out,
                       const fs::path& means) {
  std::string s =
      "# Written by `towsim plot`; rerun with `gnuplot plots.gp` after editing.\n"
      "set terminal pngcairo size 1200,480 font \"Sans,11\" noenhanced\n"
      "set datafile separator \",\"\nset datafile missing \"nan\"\n"
      "set grid\nset xlabel \"t [s]\"\nset key top right\n";
  s += "set xrange [0:" + std::to_string(run.ts["t_s"].back()) + "]\n";
  // Dashed lines where the controller's target changes.
  if (run.scene.controller.enabled) {
    for (const ScheduleEntry& e : run.scene.controller.schedule) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "set arrow from %.6g, graph 0 to %.6g, graph 1 nohead dt 2 lc \"gray40\"\n",
                    e.t_s, e.t_s);
      s += buf;
    }
  }
  const std::vector<Figure> figures = {
      {"fig10_ship_heave.png",
       "ship heave [m]",
       {{"ship_heave_m", "ship heave"}, {"wave_at_ship_m", "wave at the ship"}}},
      {"fig11_ship_pitch.png", "ship pitch [deg, nose up]", {{"ship_pitch_deg", "ship pitch"}}},
      {"fig12_towpoint_z.png", "towing point z [m]", {{"towpoint_z_m", "P_s"}}},
      {"fig14_weight_position.png", "weight position L [m, aft +]", {{"weight_pos_m", "L"}}},
      {"fig15_weight_moment.png",
       "weight moment about O_2 [N m, nose up]",
       {{"weight_moment_Nm", "M_W"}}},
      {"fig16_vehicle_pitch.png",
       "vehicle pitch [deg, nose up]",
       {{"vehicle_pitch_deg", "vehicle pitch"}}},
      {"fig17_vehicle_lift_drag.png",
       "vehicle force [N]",
       {{"vehicle_lift_N", "lift (z)"}, {"vehicle_drag_N", "drag (-x)"}}},
      {"fig18_tension_towpoint.png", "tension at P_s [N]", {{"tension_towpoint_N", "T at P_s"}}},
      {"fig19_tension_vehicle.png", "tension at P_t [N]", {{"tension_vehicle_N", "T at P_t"}}},
  };
  for (const Figure& f : figures) s += FigureScript(f, csv, out);

  // Figure 9: depth with its target, and the deviation in percent.
  const std::string z = std::to_string(Col("vehicle_z_m")), zt = std::to_string(Col("target_z_m"));
  s += "set terminal pngcairo size 1200,720 font \"Sans,11\" noenhanced\n";
  s += "set output " + Quoted(out / "fig09_depth.png") + "\n";
  s += "set multiplot layout 2,1\nset ylabel \"vehicle z [m]\"\n";
  s += "plot " + Quoted(csv) + " skip 1 using 1:" + z + " with lines lw 1.2 title \"depth\", " +
       Quoted(csv) + " skip 1 using 1:" + zt + " with lines lw 1.5 dt 3 title \"target\"\n";
  s += "set ylabel \"deviation (z - z_target)/|z_target| [%]\"\n";
  s += "plot " + Quoted(csv) + " skip 1 using 1:(($" + z + "-$" + zt + ")/abs($" + zt +
       ")*100) with lines lw 1.2 title \"deviation\", 2 dt 2 lc \"red\" title \"+/-2%\", "
       "-2 dt 2 lc \"red\" notitle\n";
  s += "unset multiplot\n";

  // Figure 20: stage means as bars.
  s += "unset arrow\nset xrange [*:*]\nset datafile separator whitespace\nset xlabel \"\"\nunset "
       "key\n";
  s += "set autoscale x\nset offsets 0.4, 0.4, graph 0.15, graph 0.15\n";
  s += "set terminal pngcairo size 1200,720 font \"Sans,11\" noenhanced\n";
  s += "set output " + Quoted(out / "fig20_stage_means.png") + "\n";
  s += "set multiplot layout 2,3 title \"means over the last window of each stage\"\n";
  const std::vector<std::pair<int, std::string>> bars = {
      {4, "depth [m]"},    {6, "weight L [m]"}, {7, "pitch [deg]"},
      {8, "lift (z) [N]"}, {9, "drag [N]"},     {10, "tension at P_s [N]"}};
  for (const auto& [col, label] : bars) {
    const std::string c = std::to_string(col);
    s += "set ylabel \"" + label + "\"\nplot " + Quoted(means) + " using 0:" + c +
         ":xtic(1) with linespoints pt 7 ps 1.5 lw 2, \"\" using 0:" + c +
         ":(sprintf(\"%.4g\", abs($" + c + ") < 1e-6 ? 0 : $" + c +
         ")) with labels offset 0, 1.2\n";
  }
  s += "unset multiplot\n";
  return s;
}

// Runs `program script`; returns its exit status, or -1 if it could not be started.
int Spawn(const std::string& program, const std::string& script) {
  std::vector<char*> argv = {const_cast<char*>(program.c_str()), const_cast<char*>(script.c_str()),
                             nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

int ReportCommand(const std::string& run_dir, bool check) {
  RunFolder run;
  study::Reproduction r;
  try {
    run = ReadRun(run_dir);
    const double enc = EncounterFrequencyOf(run.scene);
    r = study::EvaluateReproduction(run.ts, enc > 0 ? 2 * hydro::kPi / enc : 0.0);
  } catch (const std::exception& e) {
    std::cerr << "towsim report: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string md =
      "# study::Reproduction of Yang et al. (2021), Section 5: " + run.scene.name + "\n\n" +
      study::ReproductionMarkdown(r);
  std::cout << md;
  try {
    WriteText(fs::path(run_dir) / "reproduction.md", md);
  } catch (const std::exception& e) {
    std::cerr << "towsim report: " << e.what() << "\n";
    return kExitOutput;
  }
  if (check && !r.AllHold()) {
    std::cerr << "towsim report: some items do not hold (see the table)\n";
    return 1;
  }
  return 0;
}

int PlotCommand(const std::string& run_dir, const std::string& gnuplot) {
  RunFolder run;
  try {
    run = ReadRun(run_dir);
  } catch (const std::exception& e) {
    std::cerr << "towsim plot: " << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path dir = fs::absolute(run_dir), out = dir / "plots";
  const fs::path script = out / "plots.gp", means = out / "stage_means.dat";
  try {
    fs::create_directories(out);
    WriteText(means, StageMeansData(run));
    WriteText(script, PlotScript(run, dir / "timeseries.csv", out, means));
  } catch (const std::exception& e) {
    std::cerr << "towsim plot: " << e.what() << "\n";
    return kExitOutput;
  }
  const int status = Spawn(gnuplot, script.string());
  if (status == -1) {
    std::cerr << "towsim plot: cannot run '" << gnuplot
              << "': install gnuplot (Debian: apt-get install gnuplot-nox) or pass --gnuplot PATH; "
                 "the script is in "
              << script.string() << "\n";
    return kExitTool;
  }
  if (status != 0) {
    std::cerr << "towsim plot: gnuplot failed (exit " << status << ") on " << script.string()
              << "\n";
    return kExitTool;
  }
  std::cerr << "towsim plot: wrote " << out.string() << "/fig*.png\n";
  return 0;
}

namespace {

// "a:b:step" (inclusive of b, to rounding) or "p1,p2,...".
std::vector<double> ParsePeriods(const std::string& text) {
  std::vector<double> out;
  const auto num = [&](const std::string& s) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || !(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument("--periods: '" + s + "' is not a period > 0 [s]");
    }
    return v;
  };
  if (text.find(':') != std::string::npos) {
    const size_t a = text.find(':'), b = text.find(':', a + 1);
    if (b == std::string::npos) throw std::invalid_argument("--periods: expected first:last:step");
    const double lo = num(text.substr(0, a)), hi = num(text.substr(a + 1, b - a - 1)),
                 step = num(text.substr(b + 1));
    if (hi < lo) throw std::invalid_argument("--periods: last is below first");
    const long n = std::lround(std::floor((hi - lo) / step + 1e-9)) + 1;
    if (n > 1000) throw std::invalid_argument("--periods: more than 1000 periods");
    for (long i = 0; i < n; ++i) out.push_back(lo + static_cast<double>(i) * step);
  } else {
    size_t a = 0;
    while (a <= text.size()) {
      size_t b = text.find(',', a);
      if (b == std::string::npos) b = text.size();
      out.push_back(num(text.substr(a, b - a)));
      a = b + 1;
    }
  }
  return out;
}

std::string Cell(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.6g", v);
  return std::isnan(v) ? "nan" : b;
}

}  // namespace

namespace {

// A reference RAO table (`towsim rao --reference`): its periods and the heave and pitch columns
// for the scene's heading — `heave_rao_head` in head seas, `_beam` in beam seas, else (or when
// those are missing) plain `heave_rao`; the same for pitch.
struct ReferenceRaos {
  std::vector<double> period_s, heave, pitch;
  int heave_column = 0, pitch_column = 0, period_column = 0;  // 1-based, for gnuplot
};

ReferenceRaos ReadReferenceRaos(const std::string& path, double heading_rad) {
  const Timeseries t = ReadTimeseriesCsv(path);
  const double c = std::cos(heading_rad);
  const std::string suffix = c < -0.999 ? "_head" : (std::abs(c) < 0.001 ? "_beam" : "");
  const auto find = [&](const std::string& base) {
    for (const std::string& name : {base + suffix, base}) {
      for (size_t i = 0; i < t.names().size(); ++i) {
        if (t.names()[i] == name) return static_cast<int>(i);
      }
    }
    throw std::invalid_argument(path + ": no column " + base + suffix +
                                (suffix.empty() ? "" : " or " + base) + " for this heading");
  };
  ReferenceRaos r;
  r.period_column = find("period_s") + 1;
  r.heave_column = find("heave_rao") + 1;
  r.pitch_column = find("pitch_rao") + 1;
  r.period_s = t[t.names()[r.period_column - 1]];
  r.heave = t[t.names()[r.heave_column - 1]];
  r.pitch = t[t.names()[r.pitch_column - 1]];
  return r;
}

// Linear interpolation of y(x) at x0 inside the table's range (x increasing), NaN outside.
double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double x0) {
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    if (x0 >= x[i] && x0 <= x[i + 1] && x[i + 1] > x[i]) {
      return y[i] + (y[i + 1] - y[i]) * (x0 - x[i]) / (x[i + 1] - x[i]);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// coefficients.csv and coefficients.gp: the ship's strip sums A33, B33, A55, B55 at each
// period's encounter frequency, beside a reference table's columns of those names (if it has
// them, interpolated in period).
void WriteShipCoefficients(const SceneDef& scene, const std::vector<study::RaoPoint>& raos,
                           const fs::path& out, const std::string& reference_path) {
  const char* names[] = {"A33", "B33", "A55", "B55"};
  Timeseries ref;
  if (!reference_path.empty()) ref = ReadTimeseriesCsv(reference_path);
  const bool has_ref = ref.Has("period_s");
  std::string csv = "period_s,encounter_frequency_radps,A33_kg,B33_Nspm,A55_kgm2,B55_Nms";
  for (const char* n : names) csv += std::string(",") + n + "_reference";
  csv += "\n";
  const std::shared_ptr<const SystemModel> model = BuildSystemModel(scene);
  for (const study::RaoPoint& p : raos) {
    if (!(p.encounter_period_s > 0.0)) continue;
    const double we = 2.0 * hydro::kPi / p.encounter_period_s;
    const study::StripSums sums = study::ShipStripSums(*model, we);
    for (double v : {p.period_s, we, sums.a33_kg, sums.b33_Nspm, sums.a55_kgm2, sums.b55_Nms}) {
      csv += Cell(v) + ",";
    }
    for (const char* n : names) {
      const double v = has_ref && ref.Has(n) ? Interpolate(ref["period_s"], ref[n], p.period_s)
                                             : std::numeric_limits<double>::quiet_NaN();
      csv += Cell(v) + (n == names[3] ? "\n" : ",");
    }
  }
  const fs::path data = out / "coefficients.csv";
  std::string gp =
      "# Written by `towsim rao`; rerun with `gnuplot coefficients.gp`.\n"
      "set terminal pngcairo size 1200,900 font \"Sans,11\" noenhanced\n"
      "set datafile separator \",\"\nset datafile missing \"nan\"\nset grid\n"
      "set output " +
      Quoted(out / "coefficients.png") +
      "\nset multiplot layout 2,2 title \"ship strip sums at the encounter frequency, " +
      scene.name + "\"\nset xlabel \"wave period [s]\"\n";
  const char* labels[] = {"A33 [kg]", "B33 [N s/m]", "A55 [kg m^2]", "B55 [N m s]"};
  for (int i = 0; i < 4; ++i) {
    gp += "set ylabel \"" + std::string(labels[i]) + "\"\nplot " + Quoted(data) +
          " skip 1 using 1:" + std::to_string(3 + i) + " with linespoints pt 7 title \"strip sum\"";
    if (has_ref && ref.Has(names[i])) {
      int col = 0;
      while (ref.names()[col] != names[i]) ++col;
      int pcol = 0;
      while (ref.names()[pcol] != "period_s") ++pcol;
      gp += ", " + Quoted(fs::absolute(reference_path)) + " every ::1 using " +
            std::to_string(pcol + 1) + ":" + std::to_string(col + 1) +
            " with points pt 6 ps 1.5 title \"reference\"";
    }
    gp += "\n";
  }
  gp += "unset multiplot\n";
  WriteText(data, csv);
  WriteText(out / "coefficients.gp", gp);
}

}  // namespace

int RaoCommand(const std::string& scene_path, const std::vector<std::string>& sets,
               const std::string& body, const std::string& periods, const std::string& out_dir,
               const std::string& gnuplot, const std::string& reference_path) {
  SceneDef scene;
  std::vector<double> ps;
  study::RaoSettings settings;
  settings.body = body;
  ReferenceRaos reference;
  try {
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(ParseOverride(s));
    scene = LoadSceneFile(scene_path, overrides);
    ps = ParsePeriods(periods);
    if (body != "ship" && body != "vehicle") {
      throw std::invalid_argument("--body: '" + body + "' is not ship or vehicle");
    }
    if (!reference_path.empty()) {
      reference = ReadReferenceRaos(reference_path, scene.waves.heading_rad);
    }
  } catch (const std::exception& e) {
    std::cerr << "towsim rao: " << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = fs::absolute(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    std::cerr << "towsim rao: " << out.string() << ": cannot create output folder\n";
    return kExitOutput;
  }
  std::vector<study::RaoPoint> raos;
  try {
    raos = study::ComputeRaos(scene, ps, settings);
  } catch (const std::invalid_argument& e) {
    std::cerr << "towsim rao: " << scene_path << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const bool has_ref = !reference_path.empty();
  std::string csv =
      "period_s,wavelength_m,encounter_period_s,heave_amplitude_m,pitch_amplitude_deg,heave_rao,"
      "pitch_rao,heave_rao_closed_form,pitch_rao_closed_form,heave_rao_reference,"
      "pitch_rao_reference,ok,message\n";
  std::string table =
      "| T [s] | lambda [m] | T_e [s] | heave RAO [m/m] | box closed form | reference | pitch RAO "
      "[-] | box closed form | reference |\n|---|---|---|---|---|---|---|---|---|\n";
  bool all_ok = true;
  for (const study::RaoPoint& p : raos) {
    all_ok = all_ok && p.ok;
    // The reference table interpolated to this period (NaN outside its range or without one).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double ref_h =
        has_ref ? Interpolate(reference.period_s, reference.heave, p.period_s) : nan;
    const double ref_p =
        has_ref ? Interpolate(reference.period_s, reference.pitch, p.period_s) : nan;
    for (double v : {p.period_s, p.length_m, p.encounter_period_s, p.heave_amplitude_m,
                     p.pitch_amplitude_deg, p.heave_rao, p.pitch_rao, p.heave_rao_closed_form,
                     p.pitch_rao_closed_form, ref_h, ref_p}) {
      csv += Cell(v);
      csv += ',';
    }
    csv += (p.ok ? "1," : "0,") + p.message + "\n";
    char row[256];
    std::snprintf(row, sizeof row,
                  "| %.2f | %.1f | %.2f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", p.period_s,
                  p.length_m, p.encounter_period_s, p.heave_rao, p.heave_rao_closed_form, ref_h,
                  p.pitch_rao, p.pitch_rao_closed_form, ref_p);
    table += row;
  }
  const fs::path csv_path = out / "rao.csv", script = out / "rao.gp";
  std::string gp =
      "# Written by `towsim rao`; rerun with `gnuplot rao.gp`.\n"
      "set terminal pngcairo size 1200,480 font \"Sans,11\" noenhanced\n"
      "set datafile separator \",\"\nset datafile missing \"nan\"\nset grid\n"
      "set key bottom right\nset output " +
      Quoted(out / "rao.png") + "\nset multiplot layout 1,2 title \"" + body + " RAOs, " +
      scene.name + "\"\nset xlabel \"wave period [s]\"\n";
  gp += "set ylabel \"heave / wave amplitude [m/m]\"\nplot " + Quoted(csv_path) +
        " skip 1 using 1:6 with linespoints pt 7 title \"time domain\"";
  if (body == "ship")
    gp += ", \"\" skip 1 using 1:8 with lines dt 2 lw 2 title \"box, linear closed form\"";
  // The reference table's own points, read from its file ('#' lines are comments to gnuplot).
  const auto ref_series = [&](int column) {
    if (!has_ref) return std::string();
    return ", " + Quoted(fs::absolute(reference_path)) + " every ::1 using " +
           std::to_string(reference.period_column) + ":" + std::to_string(column) +
           " with points pt 6 ps 1.5 title \"reference: " +
           fs::path(reference_path).filename().string() + "\"";
  };
  gp += ref_series(reference.heave_column);
  gp += "\nset ylabel \"pitch / wave slope [-]\"\nplot " + Quoted(csv_path) +
        " skip 1 using 1:7 with linespoints pt 7 title \"time domain\"";
  if (body == "ship")
    gp += ", \"\" skip 1 using 1:9 with lines dt 2 lw 2 title \"box, linear closed form\"";
  gp += ref_series(reference.pitch_column);
  gp += "\nunset multiplot\n";
  try {
    WriteText(csv_path, csv);
    WriteText(script, gp);
  } catch (const std::exception& e) {
    std::cerr << "towsim rao: " << e.what() << "\n";
    return kExitOutput;
  }
  std::cout << table;
  const bool coefficients = body == "ship";
  if (coefficients) {
    try {
      WriteShipCoefficients(scene, raos, out, reference_path);
    } catch (const std::invalid_argument& e) {
      std::cerr << "towsim rao: " << scene_path << ": " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "towsim rao: " << e.what() << "\n";
      return kExitOutput;
    }
  }
  for (const fs::path& gp_file : coefficients
                                     ? std::vector<fs::path>{script, out / "coefficients.gp"}
                                     : std::vector<fs::path>{script}) {
    if (Spawn(gnuplot, gp_file.string()) != 0) {
      std::cerr << "towsim rao: wrote " << csv_path.string() << "; no plot: cannot run '" << gnuplot
                << "' (Debian: apt-get install gnuplot-nox)\n";
      return kExitTool;
    }
  }
  std::cerr << "towsim rao: wrote " << csv_path.string() << " and rao.png"
            << (coefficients ? ", coefficients.csv and coefficients.png" : "") << "\n";
  return all_ok ? 0 : kExitNumerical;
}

namespace {

const char* HullShapeName(hydro::HullShape s) {
  switch (s) {
    case hydro::HullShape::kBox:
      return "box";
    case hydro::HullShape::kEllipsoid:
      return "ellipsoid";
    case hydro::HullShape::kMesh:
      return "mesh";
  }
  return "?";
}

}  // namespace

int StabilityCommand(const std::string& scene_path, const std::vector<std::string>& sets,
                     const std::string& out_dir, double heel_max_deg, double heel_step_deg,
                     bool free_trim) {
  constexpr double kDeg = hydro::kPi / 180.0;
  SceneDef scene;
  std::unique_ptr<const hydro::StripBody> body;
  std::unique_ptr<const hydro::HullHydrostatics> hull;
  try {
    if (!(heel_max_deg > 0.0 && heel_max_deg <= 180.0)) {
      throw std::invalid_argument("--heel-max: must be in (0, 180] deg, got " + Cell(heel_max_deg));
    }
    if (!(heel_step_deg > 0.0) || heel_max_deg / heel_step_deg > 10000.0) {
      throw std::invalid_argument(
          "--heel-step: must be > 0 deg and give at most 10000 heels, got " + Cell(heel_step_deg));
    }
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(ParseOverride(s));
    scene = LoadSceneFile(scene_path, overrides);
  } catch (const std::exception& e) {
    std::cerr << "towsim stability: " << e.what() << "\n";
    return kExitBadInput;
  }
  const double rho = scene.water.density_kgpm3, mass = scene.ship.mass_kg;
  // The ship's body origin is its centre of gravity (scene: ship.hull.center is the hull's
  // centre relative to the CG).
  const Eigen::Vector3d cg_B = Eigen::Vector3d::Zero();
  hydro::UprightStability up;
  try {
    body = std::make_unique<const hydro::StripBody>(
        hydro::StripBody::Create(WithMeshStrips(scene.ship.hull, "ship.hull")));
    hull = std::make_unique<const hydro::HullHydrostatics>(*body);
    try {
      up = hull->Upright(mass, cg_B, rho);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("ship.mass: the ship hull cannot float " + Cell(mass) + " kg");
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "towsim stability: " << scene_path << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  // The output folder first: nothing is computed for a folder that cannot be written.
  const fs::path out = out_dir.empty() ? fs::path() : fs::absolute(out_dir);
  if (!out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) {
      std::cerr << "towsim stability: " << out.string() << ": cannot create output folder\n";
      return kExitOutput;
    }
  }
  // The hull's dimensions as built (a mesh hull's from its strips), and the wall-sided closed
  // form of a box hull (it floats: 0 < draft < height).
  const hydro::StripBodyDef& def = body->def();
  const bool box = def.shape == hydro::HullShape::kBox;
  hydro::WallSidedBox wall;
  if (box) wall = hydro::WallSidedBoxOf(def.beam_m, def.height_m, up.draft_m, up.kg_m);

  char line[256];
  std::string text;
  std::snprintf(line, sizeof line, "ship hull: %s, %g x %g x %g m (L x B x D), %d strips\n",
                HullShapeName(def.shape), def.length_m, def.beam_m, def.height_m, def.strips);
  text += line;
  std::snprintf(line, sizeof line,
                "displacement %.6g kg (%.6g m^3 at %.6g kg/m^3), draft %.4f m, trim %s\n", mass,
                up.volume_m3, rho, up.draft_m, free_trim ? "free" : "held level");
  text += line;
  std::snprintf(line, sizeof line, "KB %.4f m, BM_T %.4f m, KG %.4f m, GM_T %.4f m (GM_L %.3f m)\n",
                up.kb_m, up.bm_transverse_m, up.kg_m, up.gm_transverse_m, up.gm_longitudinal_m);
  text += line;
  if (box) {
    const bool bilge = wall.bilge_rad <= wall.deck_edge_rad;
    std::snprintf(line, sizeof line,
                  "wall-sided limit: %.2f deg, where the %s (the %s at %.2f deg)\n",
                  wall.LimitRad() / kDeg, bilge ? "bilge emerges" : "deck edge immerses",
                  bilge ? "deck edge immerses" : "bilge emerges",
                  (bilge ? wall.deck_edge_rad : wall.bilge_rad) / kDeg);
  } else {
    std::snprintf(line, sizeof line,
                  "wall-sided limit: none (the formula is for box hulls; this one is %s)\n",
                  HullShapeName(def.shape));
  }
  text += line;
  text += free_trim ? "heel_deg     GZ_m  wall_sided_m  trim_deg\n"
                    : "heel_deg     GZ_m  wall_sided_m\n";

  std::string csv =
      "heel_deg,gz_m,gz_wall_sided_m,heave_m,trim_deg,buoyancy_x_B_m,buoyancy_y_B_m,"
      "buoyancy_z_B_m\n";
  const long n = std::lround(std::floor(heel_max_deg / heel_step_deg + 1e-9));
  double best_gz = -std::numeric_limits<double>::infinity(), best_heel = 0.0;
  for (long k = 0; k <= n; ++k) {
    const double heel_deg = static_cast<double>(k) * heel_step_deg;
    hydro::RightingArm a;
    try {
      a = hull->RightingArmAt(heel_deg * kDeg, mass, cg_B, rho,
                              free_trim ? hydro::TrimMode::kFree : hydro::TrimMode::kLevel);
    } catch (const std::invalid_argument& e) {
      std::cerr << "towsim stability: " << scene_path << ": at heel " << heel_deg
                << " deg: " << e.what() << "\n";
      return kExitNumerical;
    }
    const double ws = box && heel_deg * kDeg <= wall.LimitRad() + 1e-12
                          ? wall.RightingArm(heel_deg * kDeg)
                          : std::numeric_limits<double>::quiet_NaN();
    if (std::abs(a.gz_m) < 1e-12) a.gz_m = 0.0;  // round-off at the upright (no "-0.0000")
    if (a.gz_m > best_gz) best_gz = a.gz_m, best_heel = heel_deg;
    if (std::isnan(ws)) {
      std::snprintf(line, sizeof line, "%8.2f %8.4f  %12s", heel_deg, a.gz_m, "-");
    } else {
      std::snprintf(line, sizeof line, "%8.2f %8.4f  %12.4f", heel_deg, a.gz_m, ws);
    }
    text += line;
    if (free_trim) {
      std::snprintf(line, sizeof line, "  %8.3f", a.trim_rad / kDeg);
      text += line;
    }
    text += "\n";
    const double row[] = {heel_deg,
                          a.gz_m,
                          ws,
                          a.heave_m,
                          a.trim_rad / kDeg,
                          a.buoyancy_center_B.x(),
                          a.buoyancy_center_B.y(),
                          a.buoyancy_center_B.z()};
    for (size_t i = 0; i < std::size(row); ++i) {
      csv += Cell(row[i]) + (i + 1 < std::size(row) ? "," : "\n");
    }
  }
  std::snprintf(line, sizeof line, "largest GZ in the table: %.4f m at %.2f deg\n", best_gz,
                best_heel);
  text += line;
  std::cout << text;
  if (out_dir.empty()) return kExitOk;
  try {
    WriteText(out / "gz.csv", csv);
  } catch (const std::exception& e) {
    std::cerr << "towsim stability: " << e.what() << "\n";
    return kExitOutput;
  }
  std::cerr << "towsim stability: wrote " << (out / "gz.csv").string() << "\n";
  return kExitOk;
}

}  // namespace towsim::cli
