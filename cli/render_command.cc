#include "towsim/cli/render_command.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "towsim/cli/exit_codes.h"
#include "towsim/render/image.h"
#include "towsim/render/mesh_io.h"
#include "towsim/render/osmesa_renderer.h"
#include "towsim/render/scene_builder.h"
#include "towsim/render/timeline.h"
#include "towsim/scene/scene_io.h"

extern char** environ;

namespace towsim::cli {
namespace {

// Set by SIGINT or SIGTERM: the frame loop stops at the next frame and the video is finished
// (or removed) before exiting with kExitInterrupted.
std::atomic<bool> g_interrupted{false};
extern "C" void OnInterrupt(int) { g_interrupted.store(true); }
static_assert(std::atomic<bool>::is_always_lock_free);

// The handlers are reset on delivery (SA_RESETHAND): a second Ctrl-C ends towsim at once, and
// ffmpeg, in its own process group (VideoPipe), still sees the end of its input and finishes.
void CatchInterrupts() {
  struct sigaction sa = {};
  sa.sa_handler = OnInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;  // no SA_RESTART: a blocked write to ffmpeg returns EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

struct RenderOptions {
  std::string scene_path;
  std::vector<std::string> sets;
  std::string out_dir;
  std::string snapshots;
  std::string at;
  std::string size = "1280x720";
  bool frames = false;
  double fps = 25.0;
  std::optional<double> from_s, to_s;
  std::string camera = "side";
  std::string video;
  std::string from_run;
  std::string models_dir;
  bool quiet = false;
};

// A bad option or input: one line, exit 2, found before any rendering.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// ffmpeg missing or failed: exit 5.
struct ToolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string file = dirs.substr(start, end - start) + "/" + program;
    if (access(file.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

// Everything decided before the first frame: the scene, the states, where the output goes.
struct Plan {
  SceneDef scene;
  int width = 0, height = 0;
  render::CameraKind camera = render::CameraKind::kSide;
  std::vector<double> times;
  std::vector<Sample> run_rows;                  // --from-run: the run's rows
  std::vector<render::CableNodesRow> run_cable;  // --from-run: its cable_nodes.csv, if any
  bool run_cable_has_y = true;                   // whether that file has the nodes' y
  std::vector<std::string> names;                // output file per time (PNG), empty for a video
  std::vector<std::string> titles;               // first overlay line per time
  std::string models_dir;
  std::unique_ptr<render::SystemView> view;  // what the scene implies for drawing
};

constexpr render::CameraKind kCameras[] = {render::CameraKind::kSide, render::CameraKind::kFollow,
                                           render::CameraKind::kOrbit, render::CameraKind::kTop,
                                           render::CameraKind::kCable};

// The camera `--camera` names (CLI11 has checked it is one of kCameras' names).
render::CameraKind ParseCamera(const std::string& s) {
  for (render::CameraKind k : kCameras) {
    if (s == render::CameraName(k)) return k;
  }
  throw BadInput("--camera: unknown camera '" + s + "'");
}

// Checks the options and works out what to render. Throws BadInput.
Plan MakePlan(const RenderOptions& o) {
  if (o.snapshots.empty() == !o.frames) {
    throw BadInput("give one of --snapshots figure13 or --frames");
  }
  if (!o.snapshots.empty() && o.snapshots != "figure13") {
    throw BadInput("--snapshots: unknown set '" + o.snapshots + "' (known: figure13)");
  }
  if (o.frames && !o.at.empty()) throw BadInput("--at applies to --snapshots only");
  if (!o.frames && (!o.video.empty() || o.from_s || o.to_s)) {
    throw BadInput("--video, --from and --to apply to --frames only");
  }
  if (!(o.fps > 0.0 && o.fps <= 240.0)) throw BadInput("--fps: must be in (0, 240]");
  Plan p;
  try {
    render::ParseImageSize(o.size, &p.width, &p.height);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  if (!o.video.empty()) {
    if (p.width % 2 != 0 || p.height % 2 != 0) {
      throw BadInput("--size: width and height must be even for --video (yuv420p)");
    }
    if (!OnPath("ffmpeg")) {
      throw ToolError("--video needs ffmpeg on PATH (Debian: apt-get install ffmpeg)");
    }
  }
  p.camera = ParseCamera(o.camera);
  p.models_dir = o.models_dir.empty() ? render::DefaultModelsDir() : o.models_dir;

  // The scene: the file given, or the run's scene.yaml.
  if (!o.from_run.empty()) {
    if (!o.scene_path.empty() || !o.sets.empty()) {
      throw BadInput("--from-run DIR uses DIR/scene.yaml: give no SCENE and no --set with it");
    }
    p.scene = LoadSceneFile(o.from_run + "/scene.yaml");
    const std::string nodes_csv = o.from_run + "/cable_nodes.csv";
    const bool lumped = p.scene.cable.model == CableModel::kLumped;
    try {
      p.run_rows = render::ReadRunSamples(o.from_run + "/timeseries.csv");
      if (lumped && std::filesystem::exists(nodes_csv)) {
        p.run_cable = render::ReadCableNodes(nodes_csv, &p.run_cable_has_y);
      }
    } catch (const std::runtime_error& e) {
      throw BadInput(e.what());
    }
    if (!p.run_cable.empty() &&
        p.run_cable.front().nodes.size() != static_cast<std::size_t>(p.scene.cable.segments) + 1) {
      throw BadInput(
          nodes_csv + ":1: " + std::to_string(p.run_cable.front().nodes.size()) +
          " nodes, but scene.yaml's cable.segments = " + std::to_string(p.scene.cable.segments) +
          " has " + std::to_string(p.scene.cable.segments + 1));
    }
    if (!p.run_cable.empty() && !p.run_cable_has_y &&
        p.scene.simulation.motion == Motion::kSixDof) {
      std::cerr << "towsim render: warning: " << nodes_csv
                << " has no y columns (a 6-DOF run by an older towsim?): the nodes are drawn on "
                   "the vertical plane through the cable's two ends\n";
    }
    if (lumped && p.run_cable.empty()) {
      std::cerr << "towsim render: warning: " << nodes_csv
                << " is missing (a run by an older towsim?): the cable is drawn as the catenary "
                   "through its two ends, not as simulated\n";
    } else if (!lumped && std::filesystem::exists(nodes_csv)) {
      std::cerr << "towsim render: warning: " << nodes_csv
                << " is not used: scene.yaml's cable.model is catenary\n";
    }
  } else {
    if (o.scene_path.empty()) throw BadInput("give a SCENE file or --from-run DIR");
    std::vector<Override> overrides;
    for (const std::string& s : o.sets) overrides.push_back(ParseOverride(s));
    p.scene = LoadSceneFile(o.scene_path, overrides);
  }
  try {
    p.view = std::make_unique<render::SystemView>(p.scene);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  const double t_last = p.run_rows.empty() ? p.scene.simulation.duration_s : p.run_rows.back().t_s;
  const double t_first = p.run_rows.empty() ? 0.0 : p.run_rows.front().t_s;

  if (!o.snapshots.empty()) {
    // Figure 13: four phases of one encounter cycle late in the stage.
    // Default: stage I, or free towing when the scene schedules no target.
    const std::string at = !o.at.empty()                         ? o.at
                           : p.scene.controller.schedule.empty() ? "free"
                                                                 : "I";
    try {
      const Stage stage = render::FindStage(p.scene, at);
      const std::array<double, 4> t = render::Figure13Times(*p.view, stage);
      p.times.assign(t.begin(), t.end());
      static const char* kPhase[] = {"a_trough", "b_trough_to_crest", "c_crest",
                                     "d_crest_to_trough"};
      static const char* kText[] = {
          "(a) ship at the wave trough", "(b) ship between trough and crest",
          "(c) ship on the wave crest", "(d) ship between crest and trough"};
      for (int i = 0; i < 4; ++i) {
        p.names.push_back(std::string("figure13_") + kPhase[i] + ".png");
        p.titles.push_back(std::string("Figure 13 ") + kText[i] + ", stage " + at);
      }
    } catch (const std::invalid_argument& e) {
      throw BadInput(e.what());
    }
    if (p.times.front() < t_first || p.times.back() > t_last + 1e-9) {
      throw BadInput("--at " + at + ": the snapshots (t = " + std::to_string(p.times.front()) +
                     " s on) lie outside the results (" + std::to_string(t_first) + " to " +
                     std::to_string(t_last) + " s)");
    }
  } else {
    const double t0 = o.from_s.value_or(t_first), t1 = o.to_s.value_or(t_last);
    if (t0 < t_first || t1 > t_last + 1e-9 || !(t1 >= t0)) {
      throw BadInput("--from/--to: need " + std::to_string(t_first) +
                     " <= from <= to <= " + std::to_string(t_last) + " s, got " +
                     std::to_string(t0) + " to " + std::to_string(t1));
    }
    p.times = render::FrameTimes(t0, t1, o.fps);
    for (std::size_t i = 0; i < p.times.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", i);
      if (o.video.empty()) p.names.emplace_back(name);
      p.titles.emplace_back(p.scene.name);
    }
  }
  return p;
}

// ffmpeg reading raw RGB frames on its stdin.
class VideoPipe {
 public:
  VideoPipe(const std::string& path, int width, int height, double fps) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("cannot create a pipe to ffmpeg");
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.9g", fps);
    std::vector<std::string> args = {
        "ffmpeg",  "-hide_banner", "-loglevel", "error", "-y", "-f",       "rawvideo", "-pix_fmt",
        "rgb24",   "-s",           size,        "-r",    rate, "-i",       "-",        "-c:v",
        "libx264", "-preset",      "ultrafast", "-crf",  "23", "-pix_fmt", "yuv420p",  path};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    // ffmpeg in a process group of its own: a Ctrl-C on the terminal reaches towsim alone, which
    // then stops feeding frames and closes the pipe, so ffmpeg writes the file's trailer. With
    // the default SIGINT, SIGTERM and SIGPIPE whatever towsim has set.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t defaults;
    sigemptyset(&defaults);
    for (int sig : {SIGINT, SIGTERM, SIGPIPE}) sigaddset(&defaults, sig);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setpgroup(&attr, 0);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
    const int rc = posix_spawnp(&pid_, "ffmpeg", &actions, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[0]);
    if (rc != 0) {
      close(fds[1]);
      throw ToolError(std::string("cannot start ffmpeg: ") + std::strerror(rc));
    }
    fd_ = fds[1];
    std::signal(SIGPIPE, SIG_IGN);  // a failed write reports EPIPE instead of killing us
  }
  ~VideoPipe() { Close(); }
  void Write(const render::Image& image) {
    const std::uint8_t* p = image.rgb.data();
    std::size_t left = image.rgb.size();
    while (left > 0) {
      const ssize_t n = write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw ToolError("ffmpeg stopped reading frames (see its message above)");
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  // Closes ffmpeg's input, so that it encodes what it has and writes the file's trailer, and
  // waits for it. Returns "" if it exited 0, else how it ended. Once; later calls return that.
  std::string Close() {
    if (fd_ < 0) return outcome_;
    close(fd_);
    fd_ = -1;
    int status = 0;
    pid_t r;
    do {
      r = waitpid(pid_, &status, 0);
    } while (r < 0 && errno == EINTR);
    if (r < 0) {
      outcome_ = std::string("cannot wait for ffmpeg: ") + std::strerror(errno);
    } else if (WIFSIGNALED(status)) {
      outcome_ = "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      outcome_ = "ffmpeg failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    }
    return outcome_;
  }

 private:
  pid_t pid_ = 0;
  int fd_ = -1;
  std::string outcome_;
};

// Prints the one-line message and returns the exit code.
int Fail(int code, const std::exception& e) {
  std::cerr << "towsim render: " << e.what() << "\n";
  return code;
}

int Run(const RenderOptions& o) {
  CatchInterrupts();
  // 1. Options, scene, times and models: all checked before any work.
  Plan plan;
  render::SystemModels models;
  try {
    plan = MakePlan(o);
    models = render::LoadSystemModels(plan.models_dir);
    // A hull the scene takes from a mesh file is drawn from that file (and the reference
    // ship's deckhouse, sized for its box, is left off).
    const SceneDef& scene = plan.view->scene();
    if (scene.ship.hull.shape == hydro::HullShape::kMesh) {
      models.ship_hull = render::LoadMesh(scene.ship.hull.mesh_path);
      models.ship_deckhouse = nullptr;
    }
    if (scene.vehicle.hull.shape == hydro::HullShape::kMesh) {
      models.vehicle_hull = render::LoadMesh(scene.vehicle.hull.mesh_path);
    }
  } catch (const ToolError& e) {
    return Fail(kExitTool, e);
  } catch (const std::runtime_error& e) {  // BadInput, SceneError, a missing or corrupt mesh
    return Fail(kExitBadInput, e);
  }
  const render::SystemView* view = plan.view.get();
  for (const std::filesystem::path& dir :
       {std::filesystem::path(o.out_dir), std::filesystem::path(o.video).parent_path()}) {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
    if (ec) {
      std::cerr << "towsim render: " << dir.string()
                << ": cannot create the folder: " << ec.message() << "\n";
      return kExitOutput;
    }
  }

  // 2. The states at the frame times: the run's rows (and cable nodes), or the scene run here.
  std::vector<render::FrameState> states;
  if (!plan.run_rows.empty()) {
    for (double t : plan.times) {
      render::FrameState& f = states.emplace_back();
      f.sample = render::InterpolateSample(plan.run_rows, t);
      if (!plan.run_cable.empty()) f.cable_nodes = render::InterpolateCableNodes(plan.run_cable, t);
      f.cable_nodes_have_y = plan.run_cable_has_y;
    }
  } else {
    try {
      states =
          render::SimulateStatesAt(plan.scene, plan.times, [] { return g_interrupted.load(); });
    } catch (const std::runtime_error& e) {
      if (g_interrupted.load()) {
        std::cerr << "towsim render: interrupted while simulating the scene, before the first "
                     "frame: no frames written\n";
        return kExitInterrupted;
      }
      return Fail(kExitNumerical, e);
    }
  }

  // 3. Render, and write PNGs or feed ffmpeg; stop at the next frame on SIGINT or SIGTERM.
  const std::size_t n = states.size();
  std::size_t done = 0;  // frames written or handed to ffmpeg
  int code = kExitOk;
  std::unique_ptr<VideoPipe> video;
  try {
    render::OsMesaRenderer renderer(plan.width, plan.height);
    if (!o.video.empty())
      video = std::make_unique<VideoPipe>(o.video, plan.width, plan.height, o.fps);
    const double aspect = static_cast<double>(plan.width) / plan.height;
    render::Image image;
    for (std::size_t i = 0; i < n && !g_interrupted.load(); ++i) {
      const Sample& sample = states[i].sample;
      const render::SystemPose pose =
          view->PoseOf(sample, states[i].cable_nodes, states[i].cable_nodes_have_y);
      std::vector<std::string> overlay = render::StateOverlay(sample, view->six_dof());
      overlay.insert(overlay.begin(), plan.titles[i]);
      const render::VisualScene vs = render::BuildVisualScene(
          *view, models, pose, render::MakeCamera(*view, pose, plan.camera, aspect), plan.width,
          plan.height, overlay);
      renderer.Render(render::BuildDrawList(vs), &image);
      if (video) {
        video->Write(image);  // a whole frame, even if a signal comes in the middle
      } else {
        render::WritePng(image, o.out_dir + "/" + plan.names[i]);
      }
      ++done;
      if (!o.quiet && n >= 20 && (i + 1) % (n / 10) == 0) {
        std::fprintf(stderr, "towsim render: %zu / %zu frames\n", i + 1, n);
      }
    }
  } catch (const ToolError& e) {
    code = Fail(kExitTool, e);
  } catch (const std::runtime_error& e) {
    code = Fail(kExitOutput, e);
  }
  const bool interrupted = g_interrupted.load() && done < n;

  // 4. The video: finished by ffmpeg and kept, or removed; never left half-written.
  if (video) {
    const std::string ffmpeg = video->Close();
    if (code == kExitOk && !ffmpeg.empty() && !interrupted) {
      code = Fail(kExitTool, ToolError(ffmpeg));
    }
    if (code != kExitOk || !ffmpeg.empty() || done == 0) {
      std::error_code ec;
      std::filesystem::remove(o.video, ec);
      const std::string why = !ffmpeg.empty() ? ffmpeg : done == 0 ? "no frames" : "unfinished";
      std::cerr << "towsim render: " << (interrupted ? "interrupted after " : "stopped after ")
                << done << " of " << n << " frames; " << o.video
                << (ec ? " is unfinished and cannot be removed: " + ec.message()
                       : " removed (" + why + ")")
                << "\n";
    } else if (interrupted) {
      std::cerr << "towsim render: interrupted after " << done << " of " << n
                << " frames; ffmpeg finished " << o.video << " with those " << done
                << " frames (playable)\n";
    }
  } else if (interrupted && code == kExitOk) {
    std::cerr << "towsim render: interrupted after " << done << " of " << n << " frames"
              << (done == 0 ? "; none written\n"
                            : "; " + plan.names.front() + " to " + plan.names[done - 1] +
                                  " are in " + o.out_dir + "\n");
  }
  if (interrupted) return kExitInterrupted;
  if (code != kExitOk) return code;
  if (!o.quiet) {
    std::cerr << "towsim render: wrote " << n << (o.video.empty() ? " PNGs to " : " frames to ")
              << (o.video.empty() ? o.out_dir : o.video) << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "draw a scene or a finished run: Figure-13 snapshots, PNG frames or a video");
  cmd->add_option("scene", o->scene_path, "scene file (YAML); omit with --from-run");
  cmd->add_option("--set", o->sets, "override a scene key: key.path=value (repeatable)");
  cmd->add_option("--out,-o", o->out_dir, "output folder (created if missing)")->required();
  cmd->add_option("--snapshots", o->snapshots, "a set of still images: figure13");
  cmd->add_option(
      "--at", o->at,
      "stage of the snapshots: free, I, II, III (default I, or free without a schedule)");
  cmd->add_option("--size", o->size, "image size WIDTHxHEIGHT (default 1280x720)");
  cmd->add_flag("--frames", o->frames, "an image sequence frame_00000.png, ... (or --video)");
  cmd->add_option("--fps", o->fps, "frames per simulated second (default 25)");
  cmd->add_option("--from", o->from_s, "first frame time [s] (default: the start)");
  cmd->add_option("--to", o->to_s, "last frame time [s] (default: the end)");
  std::vector<std::string> cameras;
  for (render::CameraKind k : kCameras) cameras.emplace_back(render::CameraName(k));
  cmd->add_option("--camera", o->camera,
                  "side (default), follow, orbit, top (from above) or cable (down the cable at "
                  "the vehicle)")
      ->check(CLI::IsMember(cameras));
  cmd->add_option("--video", o->video, "write an H.264 video here through ffmpeg, not PNGs");
  cmd->add_option("--from-run", o->from_run,
                  "draw a run's results (DIR/timeseries.csv, scene.yaml)");
  cmd->add_option("--models", o->models_dir,
                  "folder of the OBJ models (default: towsim's models/)");
  cmd->add_flag("--quiet,-q", o->quiet, "no progress output");
  cmd->callback([o] {
    const int code = Run(*o);
    if (code != 0) std::exit(code);
  });
}

}  // namespace towsim::cli
