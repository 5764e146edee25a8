#include "towsim/cli/sweep_command.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "towsim/cli/exit_codes.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/timeseries.h"
#include "towsim/study/metrics.h"

extern char** environ;

namespace towsim::cli {
namespace {

namespace fs = std::filesystem;
constexpr size_t kMaxCases = 100000;

std::atomic<bool> g_sweep_stop{false};
extern "C" void OnSweepSignal(int) { g_sweep_stop.store(true); }

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One case: the keys it sets and their values (as YAML text), in the sweep's key order.
struct Case {
  std::vector<std::string> values;
};
struct CaseList {
  std::vector<std::string> keys;
  std::vector<Case> cases;
};

// Splits at commas outside [] and {} and quotes, so "[0.2,0.4]" stays one value.
std::vector<std::string> SplitValues(const std::string& s) {
  std::vector<std::string> out(1);
  int depth = 0;
  char quote = 0;
  for (char c : s) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.emplace_back();
      continue;
    }
    out.back() += c;
  }
  return out;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// CSV with RFC 4180 quoting: a field with a comma, quote or newline is quoted, quotes doubled.
std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// Appends ",field" in two steps: g++ 12 warns (-Wrestrict, a false positive) on "," + string.
void AppendField(std::string* row, const std::string& field) {
  *row += ',';
  *row += field;
}

std::vector<std::string> ParseCsvLine(const std::string& line, const std::string& where) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  if (quoted) throw BadInput(where + ": unterminated quote");
  return out;
}

CaseList FromGrids(const std::vector<std::string>& grids) {
  CaseList cl;
  std::vector<std::vector<std::string>> axes;
  for (const std::string& g : grids) {
    const size_t eq = g.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw BadInput("--grid " + g + ": expected key.path=v1,v2,...");
    }
    const std::string key = Trim(g.substr(0, eq));
    for (const std::string& k : cl.keys) {
      if (k == key) throw BadInput("--grid " + key + ": the key is given twice");
    }
    std::vector<std::string> values;
    for (const std::string& v : SplitValues(g.substr(eq + 1))) {
      if (Trim(v).empty()) throw BadInput("--grid " + key + ": empty value in '" + g + "'");
      values.push_back(Trim(v));
    }
    cl.keys.push_back(key);
    axes.push_back(values);
  }
  size_t n = 1;
  for (const auto& a : axes) {
    n *= a.size();
    if (n > kMaxCases) throw BadInput("--grid: more than 100000 cases");
  }
  // The first grid varies slowest, as in nested loops written in the order given.
  for (size_t i = 0; i < n; ++i) {
    Case c;
    size_t rest = i;
    std::vector<std::string> vals(axes.size());
    for (size_t k = axes.size(); k-- > 0;) {
      vals[k] = axes[k][rest % axes[k].size()];
      rest /= axes[k].size();
    }
    c.values = vals;
    cl.cases.push_back(c);
  }
  return cl;
}

CaseList FromCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot read");
  std::string line;
  if (!std::getline(in, line)) throw BadInput(path + ":1: empty, expected a header of keys");
  CaseList cl;
  for (const std::string& k : ParseCsvLine(line, path + ":1")) {
    if (Trim(k).empty()) throw BadInput(path + ":1: empty key in the header");
    cl.keys.push_back(Trim(k));
  }
  long no = 1;
  while (std::getline(in, line)) {
    ++no;
    if (Trim(line).empty()) continue;
    const std::string where = path + ":" + std::to_string(no);
    std::vector<std::string> v = ParseCsvLine(line, where);
    if (v.size() != cl.keys.size()) {
      throw BadInput(where + ": " + std::to_string(v.size()) + " values for " +
                     std::to_string(cl.keys.size()) + " keys");
    }
    for (std::string& x : v) x = Trim(x);
    cl.cases.push_back({v});
    if (cl.cases.size() > kMaxCases) throw BadInput(path + ": more than 100000 cases");
  }
  if (cl.cases.empty()) throw BadInput(path + ": no cases");
  return cl;
}

std::string CaseName(size_t i) {
  char b[32];
  std::snprintf(b, sizeof b, "case_%04zu", i);
  return b;
}

std::string CaseListCsv(const CaseList& cl) {
  std::string s = "case";
  for (const std::string& k : cl.keys) AppendField(&s, CsvField(k));
  s += "\n";
  for (size_t i = 0; i < cl.cases.size(); ++i) {
    s += CaseName(i);
    for (const std::string& v : cl.cases[i].values) AppendField(&s, CsvField(v));
    s += "\n";
  }
  return s;
}

CaseList ReadCaseList(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path.string() + ": missing; is this a sweep folder?");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head = ParseCsvLine(line, path.string() + ":1");
  if (head.empty() || head[0] != "case") throw BadInput(path.string() + ":1: not a case list");
  CaseList cl;
  cl.keys.assign(head.begin() + 1, head.end());
  long no = 1;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty()) continue;
    std::vector<std::string> v = ParseCsvLine(line, path.string() + ":" + std::to_string(no));
    if (v.size() != head.size()) {
      throw BadInput(path.string() + ":" + std::to_string(no) + ": wrong number of fields");
    }
    cl.cases.push_back({std::vector<std::string>(v.begin() + 1, v.end())});
  }
  return cl;
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAtomically(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, p);
}

// The "--set" arguments of one case, one per line (values never hold a newline).
std::string ArgsFile(const CaseList& cl, size_t i) {
  std::string s;
  for (size_t k = 0; k < cl.keys.size(); ++k) s += cl.keys[k] + "=" + cl.cases[i].values[k] + "\n";
  return s;
}

bool Completed(const fs::path& case_dir) {
  const std::string j = ReadAll(case_dir / "summary.json");
  return j.find("\"complete\": true") != std::string::npos;
}

// The "message" string of summary.json (JSON-escaped quotes and backslashes undone).
std::string SummaryMessage(const fs::path& case_dir) {
  const std::string j = ReadAll(case_dir / "summary.json");
  const std::string key = "\"message\": \"";
  size_t i = j.find(key);
  if (i == std::string::npos) return "";
  std::string m;
  for (i += key.size(); i < j.size() && j[i] != '"'; ++i) {
    if (j[i] == '\\' && i + 1 < j.size()) ++i;
    m += j[i];
  }
  return m;
}

// Writes the sweep folder's fixed part (base scene, case list, each case's args); refuses a
// folder that holds a different sweep. Returns true when it resumes an existing sweep.
bool PrepareFolder(const fs::path& dir, const std::string& base_yaml, const CaseList& cl) {
  const std::string list = CaseListCsv(cl);
  const fs::path list_path = dir / "case_list.csv", base_path = dir / "base_scene.yaml";
  bool resume = false;
  if (fs::exists(list_path)) {
    if (ReadAll(list_path) != list || ReadAll(base_path) != base_yaml) {
      throw BadInput(dir.string() +
                     " holds a different sweep (its case_list.csv or base_scene.yaml differ); "
                     "choose another --out or remove it");
    }
    resume = true;
  }
  fs::create_directories(dir / "cases");
  if (!resume) {
    WriteAtomically(base_path, base_yaml);
    WriteAtomically(list_path, list);
  }
  for (size_t i = 0; i < cl.cases.size(); ++i) {
    const fs::path cd = dir / "cases" / CaseName(i);
    fs::create_directories(cd);
    if (!fs::exists(cd / "args")) WriteAtomically(cd / "args", ArgsFile(cl, i));
  }
  return resume;
}

std::string Clock(double s) {
  const long t = static_cast<long>(s + 0.5);
  char b[32];
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return b;
}

// Starts `towsim run` for one case, its output to the case's log.txt. Returns the pid or -1.
pid_t StartCase(const std::string& self, const fs::path& dir, const CaseList& cl, size_t i) {
  const fs::path cd = dir / "cases" / CaseName(i);
  std::vector<std::string> args = {self,    "run",       (dir / "base_scene.yaml").string(),
                                   "--out", cd.string(), "--quiet"};
  for (size_t k = 0; k < cl.keys.size(); ++k) {
    args.push_back("--set");
    args.push_back(cl.keys[k] + "=" + cl.cases[i].values[k]);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (cd / "log.txt").string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, self.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

struct RunTally {
  size_t done = 0, failed = 0;
  bool interrupted = false;
};

RunTally RunCases(const fs::path& dir, const CaseList& cl, int jobs, bool quiet) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<size_t> todo;
  for (size_t i = 0; i < cl.cases.size(); ++i) {
    if (!Completed(dir / "cases" / CaseName(i))) todo.push_back(i);
  }
  RunTally tally;
  const size_t skipped = cl.cases.size() - todo.size();
  if (!quiet && skipped > 0) {
    std::fprintf(stderr, "sweep: %zu of %zu cases already done, running %zu\n", skipped,
                 cl.cases.size(), todo.size());
  }
  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  std::map<pid_t, size_t> running;
  size_t next = 0;
  const auto report = [&]() {
    if (quiet) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const size_t finished = tally.done + tally.failed;
    const double eta = finished ? el / finished * (todo.size() - finished) : 0.0;
    std::fprintf(stderr, "%ssweep: %zu/%zu done, %zu failed, elapsed %s, ETA %s%s", tty ? "\r" : "",
                 finished, todo.size(), tally.failed, Clock(el).c_str(),
                 finished ? Clock(eta).c_str() : "-", tty ? "   " : "\n");
  };
  while ((next < todo.size() && !g_sweep_stop.load()) || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs && !g_sweep_stop.load()) {
      const size_t i = todo[next++];
      const pid_t pid = StartCase(self, dir, cl, i);
      if (pid < 0) {
        std::fprintf(stderr, "\nsweep: %s: cannot start %s\n", CaseName(i).c_str(), self.c_str());
        ++tally.failed;
        continue;
      }
      running[pid] = i;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        // Interrupted: pass the stop on to the cases still running (they keep their rows).
        for (const auto& [p, i] : running) kill(p, SIGTERM);
        continue;
      }
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t i = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const fs::path cd = dir / "cases" / CaseName(i);
    WriteAtomically(cd / "exit_code", std::to_string(code) + "\n");
    if (code == 0) {
      ++tally.done;
    } else if (!g_sweep_stop.load()) {
      ++tally.failed;
      std::fprintf(stderr, "%ssweep: %s failed (exit %d); see %s\n", tty ? "\n" : "",
                   CaseName(i).c_str(), code, (cd / "log.txt").c_str());
    }
    report();
  }
  if (tty && !quiet) std::fprintf(stderr, "\n");
  tally.interrupted = g_sweep_stop.load();
  return tally;
}

// Gathers every case's result into cases.csv. Returns how many cases are not complete.
size_t Collect(const fs::path& dir, bool quiet) {
  const CaseList cl = ReadCaseList(dir / "case_list.csv");
  const SceneDef base = LoadSceneFile((dir / "base_scene.yaml").string());
  const std::vector<std::string> metric_cols = study::MetricColumns(base);
  size_t n_stages = 0;
  for (const Stage& st : StagesOf(base)) n_stages += st.has_target ? 1 : 0;
  std::string csv = "case,status";
  for (const std::string& k : cl.keys) AppendField(&csv, CsvField(k));
  for (const std::string& c : metric_cols) AppendField(&csv, c);
  csv += ",message\n";
  size_t not_ok = 0;
  for (size_t i = 0; i < cl.cases.size(); ++i) {
    const fs::path cd = dir / "cases" / CaseName(i);
    std::string status;
    const std::string code = Trim(ReadAll(cd / "exit_code"));
    if (!fs::exists(cd / "summary.json")) {
      status = code.empty() ? "not run" : "failed (exit " + code + ")";
    } else if (Completed(cd)) {
      status = "ok";
    } else {
      status = "incomplete";
    }
    std::string message = fs::exists(cd / "summary.json") ? SummaryMessage(cd) : "";
    if (message.empty() && status.rfind("failed", 0) == 0) {
      std::string log = Trim(ReadAll(cd / "log.txt"));
      const size_t nl = log.find('\n');
      message = nl == std::string::npos ? log : log.substr(0, nl);
    }
    std::vector<double> values(metric_cols.size(), std::nan(""));
    if (fs::exists(cd / "timeseries.csv") && fs::exists(cd / "scene.yaml")) {
      try {
        const SceneDef s = LoadSceneFile((cd / "scene.yaml").string());
        values = study::MetricValues(
            study::ComputeRunMetrics(s, ReadTimeseriesCsv((cd / "timeseries.csv").string())),
            n_stages);
      } catch (const std::exception& e) {
        status = "unreadable";
        message = e.what();
      }
    }
    if (status != "ok") ++not_ok;
    csv += CaseName(i);
    AppendField(&csv, CsvField(status));
    for (const std::string& v : cl.cases[i].values) AppendField(&csv, CsvField(v));
    for (double v : values) {
      char b[48];
      std::snprintf(b, sizeof b, "%.9g", v);
      AppendField(&csv, std::isnan(v) ? "nan" : b);
    }
    AppendField(&csv, CsvField(message));
    csv += "\n";
  }
  WriteAtomically(dir / "cases.csv", csv);
  if (!quiet) {
    std::fprintf(stderr, "sweep: %s: %zu cases, %zu not complete\n", (dir / "cases.csv").c_str(),
                 cl.cases.size(), not_ok);
  }
  return not_ok;
}

std::string SlurmScript(const fs::path& dir, const CaseList& cl, int jobs) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::string s = "#!/bin/bash\n";
  s += "# Written by `towsim sweep --emit slurm`. Submit with: sbatch " +
       (dir / "sweep.sbatch").string() + "\n# then gather: towsim sweep --collect " + dir.string() +
       "\n";
  s += "#SBATCH --job-name=towsim-sweep\n";
  s += "#SBATCH --array=0-" + std::to_string(cl.cases.size() - 1) +
       (jobs > 0 ? "%" + std::to_string(jobs) : "") + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  s += "#SBATCH --output=" + (dir / "cases" / "slurm-%A_%a.out").string() + "\n";
  s += "set -u\n";
  s += "TOWSIM=${TOWSIM:-'" + self + "'}\n";
  s += "SWEEP='" + dir.string() + "'\n";
  s += "id=$(printf 'case_%04d' \"${SLURM_ARRAY_TASK_ID:?run under sbatch, or set it}\")\n";
  s += "case_dir=\"$SWEEP/cases/$id\"\n";
  s += "# A case already complete (a resubmitted array) is not run again.\n";
  s += "if grep -q '\"complete\": true' \"$case_dir/summary.json\" 2>/dev/null; then exit 0; fi\n";
  s += "args=()\nwhile IFS= read -r set; do args+=(--set \"$set\"); done < \"$case_dir/args\"\n";
  s += "\"$TOWSIM\" run \"$SWEEP/base_scene.yaml\" --out \"$case_dir\" --quiet \"${args[@]}\" "
       "> \"$case_dir/log.txt\" 2>&1\n";
  s += "rc=$?\necho \"$rc\" > \"$case_dir/exit_code\"\nexit \"$rc\"\n";
  return s;
}

}  // namespace

int SweepCommand(const SweepOptions& o) {
  try {
    if (!o.collect_dir.empty()) {
      if (!o.scene_path.empty() || !o.grids.empty() || !o.cases_csv.empty()) {
        throw BadInput("--collect DIR takes no scene, --grid or --cases");
      }
      return Collect(fs::absolute(o.collect_dir), o.quiet) == 0 ? 0 : kExitNumerical;
    }
    if (o.scene_path.empty() || o.out_dir.empty()) {
      throw BadInput("sweep needs SCENE and --out DIR (or --collect DIR)");
    }
    if (o.grids.empty() == o.cases_csv.empty()) {
      throw BadInput("give the cases with --grid key=v1,v2,... or with --cases FILE.csv");
    }
    if (!o.emit.empty() && o.emit != "slurm") {
      throw BadInput("--emit: '" + o.emit + "' is not supported (slurm)");
    }
    const CaseList cl = o.grids.empty() ? FromCsv(o.cases_csv) : FromGrids(o.grids);
    // The scene with the sweep's --set, then every case checked before anything runs.
    std::vector<Override> base_sets;
    for (const std::string& s : o.sets) base_sets.push_back(ParseOverride(s));
    const std::string base_yaml = SceneToYaml(LoadSceneFile(o.scene_path, base_sets));
    for (size_t i = 0; i < cl.cases.size(); ++i) {
      std::vector<Override> sets;
      for (size_t k = 0; k < cl.keys.size(); ++k) {
        sets.push_back({cl.keys[k], cl.cases[i].values[k]});
      }
      LoadSceneFromString(base_yaml, o.scene_path + " (" + CaseName(i) + ")", sets);
    }
    const int jobs =
        o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const fs::path dir = fs::absolute(o.out_dir);
    bool resume = false;
    try {
      resume = PrepareFolder(dir, base_yaml, cl);
    } catch (const fs::filesystem_error& e) {
      std::cerr << "towsim sweep: " << dir.string() << ": cannot write (" << e.what() << ")\n";
      return kExitOutput;
    }
    if (o.emit == "slurm") {
      WriteAtomically(dir / "sweep.sbatch", SlurmScript(dir, cl, o.jobs));
      std::cout << "sbatch " << (dir / "sweep.sbatch").string() << "\n";
      if (!o.quiet) {
        std::cerr << "towsim sweep: " << cl.cases.size() << " cases prepared in " << dir.string()
                  << "; submit the line above, then: towsim sweep --collect " << dir.string()
                  << "\n";
      }
      return 0;
    }
    if (!o.quiet) {
      std::fprintf(stderr, "sweep: %zu cases on %d processes in %s%s\n", cl.cases.size(), jobs,
                   dir.c_str(), resume ? " (resuming)" : "");
    }
    struct sigaction sa {};
    sa.sa_handler = OnSweepSignal;  // no SA_RESTART: waitpid returns EINTR
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    const RunTally t = RunCases(dir, cl, jobs, o.quiet);
    const size_t not_ok = Collect(dir, o.quiet);
    if (t.interrupted) {
      std::cerr << "towsim sweep: interrupted; run the same command again to resume\n";
      return kExitInterrupted;
    }
    return not_ok == 0 ? 0 : kExitNumerical;
  } catch (const BadInput& e) {
    std::cerr << "towsim sweep: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const SceneError& e) {
    std::cerr << "towsim sweep: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "towsim sweep: " << e.what() << "\n";
    return kExitOutput;
  }
}

}  // namespace towsim::cli
