// towsim._core: the Python module's C++ part (docs/python.md). Scenes as the CLI reads them,
// runs in memory or to the CLI's files, a Simulation stepped from Python, the catenary, RAOs
// and run metrics. The GIL is released while anything simulates. No OSMesa here: rendering is
// towsim._render.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "towsim/hydro/catenary.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/model.h"
#include "towsim/sim/sample.h"
#include "towsim/sim/simulation.h"
#include "towsim/sim/stages.h"
#include "towsim/sim/step_loop.h"
#include "towsim/sim/timeseries.h"
#include "towsim/study/metrics.h"
#include "towsim/study/rao.h"
#include "towsim/study/runner.h"

namespace py = pybind11;

namespace towsim::python {
namespace {

// A scene that cannot be built (BuildSystemModel's std::invalid_argument): raised as
// towsim.SceneError with the scene's source as its file, as the CLI prints it.
struct BuildError : std::runtime_error {
  BuildError(const std::string& source, const std::string& what)
      : std::runtime_error(source + ": " + what), source_name(source), detail(what) {}
  std::string source_name, detail;
};

// A step that failed (numerical trouble): towsim.SimulationError with the failure in words.
struct StepError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Raises towsim.<name>(text, **fields) from towsim._errors (the classes live in Python, so the
// pure-Python package raises the same ones).
void RaisePythonError(const char* name, const std::string& text, const py::dict& fields) {
  const py::object cls = py::module_::import("towsim._errors").attr(name);
  const py::object instance = cls(text, **fields);
  PyErr_SetObject(cls.ptr(), instance.ptr());
}

py::object LineOrNone(int v) { return v > 0 ? py::object(py::int_(v)) : py::object(py::none()); }

// A loaded scene: its definition, the name errors give it, and its model built once on demand
// (shared by every run and Simulation of it, on any thread).
class Scene {
 public:
  Scene(SceneDef def, std::string source) : def_(std::move(def)), source_(std::move(source)) {}

  const SceneDef& def() const { return def_; }
  const std::string& source() const { return source_; }

  // Call without the GIL: building takes milliseconds to seconds.
  std::shared_ptr<const SystemModel> Model() const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!model_) {
      try {
        model_ = BuildSystemModel(def_);
      } catch (const std::invalid_argument& e) {
        throw BuildError(source_, e.what());
      }
    }
    return model_;
  }

 private:
  SceneDef def_;
  std::string source_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const SystemModel> model_;
};

using Overrides = std::vector<std::pair<std::string, std::string>>;

std::vector<Override> ToOverrides(const Overrides& sets) {
  std::vector<Override> out;
  out.reserve(sets.size());
  for (const auto& [path, value] : sets) out.push_back({path, value});
  return out;
}

std::shared_ptr<Scene> LoadScene(const std::string& path, const Overrides& sets) {
  return std::make_shared<Scene>(LoadSceneFile(path, ToOverrides(sets)), path);
}

std::shared_ptr<Scene> SceneFromYaml(const std::string& yaml, const std::string& source,
                                     const Overrides& sets) {
  return std::make_shared<Scene>(LoadSceneFromString(yaml, source, ToOverrides(sets)), source);
}

// The scene with more overrides on top, checked like the file (as the sweep checks its cases).
std::shared_ptr<Scene> WithSet(const Scene& scene, const Overrides& sets) {
  return std::make_shared<Scene>(
      LoadSceneFromString(SceneToYaml(scene.def()), scene.source(), ToOverrides(sets)),
      scene.source());
}

const char* ModeName(ControllerMode m) { return m == ControllerMode::kPid ? "pid" : "external"; }

// The column names as Python strings, made once.
const std::vector<py::str>& ColumnNames() {
  static const std::vector<py::str>* names = [] {
    auto* v = new std::vector<py::str>();
    for (const SampleColumn& c : SampleColumns()) v->emplace_back(c.name);
    return v;
  }();
  return *names;
}

py::dict SampleDict(const Sample& s) {
  py::dict d;
  const std::vector<SampleColumn>& columns = SampleColumns();
  const std::vector<py::str>& names = ColumnNames();
  for (std::size_t i = 0; i < columns.size(); ++i) d[names[i]] = s.*columns[i].field;
  return d;
}

// The CSV's columns of the samples, each a numpy array.
py::dict TimeseriesDict(const std::vector<Sample>& samples) {
  py::dict d;
  const std::vector<SampleColumn>& columns = SampleColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    py::array_t<double> a(static_cast<py::ssize_t>(samples.size()));
    double* p = a.mutable_data();
    for (const Sample& s : samples) *p++ = s.*columns[i].field;
    d[ColumnNames()[i]] = std::move(a);
  }
  return d;
}

py::array_t<double> Vec3(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  double* p = a.mutable_data();
  p[0] = v.x();
  p[1] = v.y();
  p[2] = v.z();
  return a;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What a run gives Python: the columns, summary.json's text, the scene as run.
py::dict RunResultDict(py::dict timeseries, const std::string& summary_json,
                       const std::string& scene_yaml, bool complete, const std::string& message) {
  py::dict r;
  r["timeseries"] = std::move(timeseries);
  r["summary_json"] = summary_json;
  r["scene_yaml"] = scene_yaml;
  r["complete"] = complete;
  r["message"] = message;
  return r;
}

// Polls Python's signal handlers now and then from a run without the GIL, so Ctrl-C stops it
// (only the main thread sees signals; elsewhere this never stops).
class InterruptPoll {
 public:
  bool operator()() {
    if (++count_ % 4096 != 0) return false;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted_ = true;
      PyErr_Clear();  // raised again below, as KeyboardInterrupt, once the run has stopped
    }
    return interrupted_;
  }
  void RaiseIfInterrupted() const {
    if (interrupted_) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }

 private:
  long count_ = 0;
  bool interrupted_ = false;
};

// towsim.run: in memory (full precision), or with `out` through the CLI's own writer
// (study::RunScene: timeseries.csv, summary.json, scene.yaml, cable_nodes.csv), read back.
py::dict Run(const Scene& scene, const std::string& out) {
  InterruptPoll poll;
  if (out.empty()) {
    std::vector<Sample> samples;
    std::string summary;
    StepLoopResult r;
    {
      py::gil_scoped_release release;
      const std::shared_ptr<const SystemModel> model = scene.Model();
      // What only a world can check raises SceneError, as towsim.Simulation does.
      std::unique_ptr<Simulation> world;
      try {
        world = std::make_unique<Simulation>(model);
      } catch (const std::invalid_argument& e) {
        throw BuildError(scene.source(), e.what());
      }
      Simulation& sim = *world;
      StepLoopOptions loop = SceneStepLoop(scene.def());
      loop.should_stop = [&poll](const Simulation&) { return poll(); };
      samples.reserve(static_cast<std::size_t>(loop.steps / loop.sample_every + 2));
      r = RunSteps(sim, loop, [&samples](const Sample& s) { samples.push_back(s); });
      summary = study::SummaryJson(*model, samples, r.completed, r.message);
    }
    poll.RaiseIfInterrupted();
    return RunResultDict(TimeseriesDict(samples), summary, SceneToYaml(scene.def()), r.completed,
                         r.message);
  }
  study::RunResult r;
  Timeseries ts;
  {
    py::gil_scoped_release release;
    scene.Model();  // a scene that cannot be built: SceneError, as from the in-memory run
    study::RunOptions opt;
    opt.out_dir = out;
    opt.should_stop = [&poll] { return poll(); };
    try {
      r = study::RunScene(scene.def(), opt);
    } catch (const std::invalid_argument& e) {
      throw BuildError(scene.source(), e.what());
    }
    ts = ReadTimeseriesCsv(out + "/timeseries.csv");
  }
  poll.RaiseIfInterrupted();
  py::dict columns;
  for (const std::string& name : ts.names()) {
    const std::vector<double>& c = ts[name];
    columns[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(c.size()), c.data());
  }
  return RunResultDict(columns, ReadFile(out + "/summary.json"), ReadFile(out + "/scene.yaml"),
                       r.completed, r.message);
}

// A Simulation stepped from Python. It records the samples at the scene's output interval, as
// `towsim run` takes them, so result() gives the run's timeseries and summary.json.
class PySimulation {
 public:
  explicit PySimulation(std::shared_ptr<Scene> scene) : scene_(std::move(scene)) {
    py::gil_scoped_release release;
    const std::shared_ptr<const SystemModel> model = scene_->Model();
    try {
      sim_ = std::make_unique<Simulation>(model);
    } catch (const std::invalid_argument& e) {
      throw BuildError(scene_->source(), e.what());
    }
    const StepLoopOptions loop = SceneStepLoop(scene_->def());
    steps_ = loop.steps;
    sample_every_ = loop.sample_every;
    samples_.reserve(static_cast<std::size_t>(steps_ / sample_every_ + 2));
    samples_.push_back(sim_->CurrentSample());
  }

  // n steps; stops at a failed one and raises SimulationError. The GIL is released for long
  // calls only: releasing it costs more than the call's own overhead.
  void Step(long n) {
    if (n < 0) throw std::invalid_argument("step: n must be >= 0, got " + std::to_string(n));
    if (n >= 16) {
      py::gil_scoped_release release;
      StepN(n);
    } else {
      StepN(n);
    }
  }

  double t_s() const { return sim_->time_s(); }
  long step_count() const { return step_; }
  long scene_steps() const { return steps_; }
  bool ok() const { return failure_.empty(); }
  const std::string& failure() const { return failure_; }
  py::dict sample() const { return SampleDict(sim_->CurrentSample()); }
  // The sample as an array in the CSV's column order (cheaper than the dict).
  py::array_t<double> sample_array() const {
    const Sample s = sim_->CurrentSample();
    const std::vector<SampleColumn>& columns = SampleColumns();
    py::array_t<double> a(static_cast<py::ssize_t>(columns.size()));
    double* p = a.mutable_data();
    for (const SampleColumn& c : columns) *p++ = s.*c.field;
    return a;
  }
  BodyState state(Body b) const { return sim_->StateOf(b); }
  CableEndForces cable_forces() const { return sim_->CableForces(); }
  void kick(Body b, const std::array<double, 3>& dv, const std::array<double, 3>& dw) {
    for (double x : {dv[0], dv[1], dv[2], dw[0], dw[1], dw[2]}) {
      if (!std::isfinite(x)) throw std::invalid_argument("kick: dv and dw must be finite");
    }
    sim_->Kick(b, {dv[0], dv[1], dv[2]}, {dw[0], dw[1], dw[2]});
  }
  void set_weight_command(double mps) {
    if (!std::isfinite(mps)) {
      throw std::invalid_argument("set_weight_command: the speed must be finite, got " +
                                  std::to_string(mps));
    }
    sim_->SetWeightCommand(mps);
  }
  // The lumped cable's nodes as cable_nodes.csv holds them (node 0 at the vehicle, x relative
  // to the towing point); (0, 2) for the catenary.
  py::array_t<double> cable_nodes() const { return CableNodes<2>(); }
  // The same nodes in 3-D, N x 3 (x and z as cable_nodes(), y the world's relative to the
  // towing point as x is, 0 in the planar model), in both models: a 6-DOF run's
  // cable_nodes.csv has y too, and cable_nodes() keeps its N x 2 for the callers that have
  // it; (0, 3) for the catenary.
  py::array_t<double> cable_nodes3() const { return CableNodes<3>(); }
  // The recorded samples as `towsim.run` gives them: complete once the scene's duration is
  // reached without a failure.
  py::dict result() const {
    const bool complete = failure_.empty() && step_ >= steps_;
    std::string message = failure_;
    if (message.empty() && !complete) {
      message = "stepped to t = " + std::to_string(sim_->time_s()) + " s of " +
                std::to_string(scene_->def().simulation.duration_s) + " s";
    }
    const std::string summary = study::SummaryJson(sim_->model(), samples_, complete, message);
    return RunResultDict(TimeseriesDict(samples_), summary, SceneToYaml(scene_->def()), complete,
                         message);
  }
  std::shared_ptr<Scene> scene() const { return scene_; }

 private:
  // The nodes as an N x D array: D = 2 gives x and z, D = 3 x, y and z.
  template <int D>
  py::array_t<double> CableNodes() const {
    std::vector<Eigen::Matrix<double, D, 1>> nodes;
    study::CableNodesRelativeToTowpoint(*sim_, &nodes);
    py::array_t<double> a({static_cast<py::ssize_t>(nodes.size()), py::ssize_t{D}});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      for (int j = 0; j < D; ++j) m(static_cast<py::ssize_t>(i), j) = nodes[i][j];
    }
    return a;
  }
  void StepN(long n) {
    for (long i = 0; i < n; ++i) {
      const StepStatus st = sim_->Step();
      if (!st.ok()) {
        if (failure_.empty()) failure_ = sim_->FailureMessage(st);
        throw StepError(failure_);
      }
      ++step_;
      if (step_ <= steps_ && step_ % sample_every_ == 0) samples_.push_back(sim_->CurrentSample());
    }
  }

  std::shared_ptr<Scene> scene_;
  std::unique_ptr<Simulation> sim_;
  long step_ = 0, steps_ = 0, sample_every_ = 1;
  std::vector<Sample> samples_;
  std::string failure_;
};

py::dict Catenary(double span_x, double span_z, double length, double stiffness,
                  double mass_per_length, double gravity, int shape_points) {
  hydro::CatenaryParams p;
  p.unstretched_length_m = length;
  p.axial_stiffness_N = stiffness * length;
  p.weight_per_length_N_per_m = mass_per_length * gravity;
  hydro::CheckCatenaryParams(p);  // std::invalid_argument: ValueError naming the field
  if (!std::isfinite(span_x) || !std::isfinite(span_z)) {
    throw std::invalid_argument("catenary: span_x and span_z must be finite");
  }
  const hydro::CatenarySolution s = hydro::SolveCatenary(p, span_x, span_z, nullptr);
  if (s.status != hydro::CatenaryStatus::kOk) throw StepError(hydro::ToString(s.status));
  py::dict d;
  d["force_top_N"] = std::vector<double>{s.force_on_top_N.x(), s.force_on_top_N.y()};
  d["force_bottom_N"] = std::vector<double>{s.force_on_bottom_N.x(), s.force_on_bottom_N.y()};
  d["tension_top_N"] = s.tension_top_N;
  d["tension_bottom_N"] = s.tension_bottom_N;
  d["horizontal_tension_N"] = s.horizontal_tension_N;
  d["vertical_force_bottom_N"] = s.vertical_force_bottom_N;
  d["iterations"] = s.iterations;
  d["residual_m"] = s.residual_m;
  if (shape_points >= 2) {
    // As `towsim catenary --shape N`: s, x, z and the tension T(s) = sqrt(H^2 + (V + w s)^2).
    std::vector<Eigen::Vector2d> pts(static_cast<std::size_t>(shape_points));
    hydro::CatenaryShape(p, s, span_x, shape_points, pts.data());
    py::array_t<double> shape({static_cast<py::ssize_t>(shape_points), py::ssize_t{4}});
    auto m = shape.mutable_unchecked<2>();
    for (int i = 0; i < shape_points; ++i) {
      const double arc = length * i / (shape_points - 1);
      m(i, 0) = arc;
      m(i, 1) = pts[static_cast<std::size_t>(i)].x();
      m(i, 2) = pts[static_cast<std::size_t>(i)].y();
      m(i, 3) = std::hypot(s.horizontal_tension_N,
                           s.vertical_force_bottom_N + p.weight_per_length_N_per_m * arc);
    }
    d["shape"] = shape;
  } else if (shape_points != 0) {
    throw std::invalid_argument("catenary: shape must be 0 or >= 2 points, got " +
                                std::to_string(shape_points));
  }
  return d;
}

py::dict Rao(const Scene& scene, const std::vector<double>& periods, const std::string& body,
             double settle_cycles, double measure_cycles) {
  study::RaoSettings settings;
  settings.body = body;
  settings.settle_cycles = settle_cycles;
  settings.measure_cycles = measure_cycles;
  std::vector<study::RaoPoint> points;
  {
    py::gil_scoped_release release;
    try {
      points = study::ComputeRaos(scene.def(), periods, settings);
    } catch (const std::invalid_argument& e) {
      throw BuildError(scene.source(), e.what());
    }
  }
  // The columns of rao.csv (without the reference table's).
  const std::vector<std::pair<const char*, double study::RaoPoint::*>> fields = {
      {"period_s", &study::RaoPoint::period_s},
      {"wavelength_m", &study::RaoPoint::length_m},
      {"encounter_period_s", &study::RaoPoint::encounter_period_s},
      {"heave_amplitude_m", &study::RaoPoint::heave_amplitude_m},
      {"pitch_amplitude_deg", &study::RaoPoint::pitch_amplitude_deg},
      {"heave_rao", &study::RaoPoint::heave_rao},
      {"pitch_rao", &study::RaoPoint::pitch_rao},
      {"heave_rao_closed_form", &study::RaoPoint::heave_rao_closed_form},
      {"pitch_rao_closed_form", &study::RaoPoint::pitch_rao_closed_form}};
  py::dict d;
  for (const auto& [name, field] : fields) {
    std::vector<double> v;
    for (const study::RaoPoint& p : points) v.push_back(p.*field);
    d[name] = py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
  }
  std::vector<bool> ok;
  std::vector<std::string> messages;
  for (const study::RaoPoint& p : points) {
    ok.push_back(p.ok);
    messages.push_back(p.message);
  }
  d["ok"] = ok;
  d["message"] = messages;
  return d;
}

// The metrics `towsim sweep` writes to cases.csv, of a run's columns.
py::dict Metrics(const Scene& scene, const py::dict& columns) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;
  for (const auto& [k, v] : columns) {
    names.push_back(py::cast<std::string>(k));
    values.push_back(py::cast<std::vector<double>>(v));
  }
  const Timeseries ts(names, values);
  std::size_t n_stages = 0;
  for (const Stage& st : StagesOf(scene.def())) n_stages += st.has_target ? 1 : 0;
  const std::vector<std::string> cols = study::MetricColumns(scene.def());
  const std::vector<double> vals =
      study::MetricValues(study::ComputeRunMetrics(scene.def(), ts), n_stages);
  py::dict d;
  for (std::size_t i = 0; i < cols.size(); ++i) d[py::str(cols[i])] = vals[i];
  return d;
}

}  // namespace
}  // namespace towsim::python

PYBIND11_MODULE(_core, m) {
  using namespace towsim;
  using namespace towsim::python;
  m.doc() = "towsim's C++ core (use the towsim package, docs/python.md)";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      py::dict f;
      f["file"] = e.file();
      f["line"] = LineOrNone(e.line());
      f["column"] = LineOrNone(e.column());
      f["key"] = e.key().empty() ? py::object(py::none()) : py::object(py::str(e.key()));
      f["message"] = e.message();
      RaisePythonError("SceneError", e.what(), f);
    } catch (const BuildError& e) {
      py::dict f;
      f["file"] = e.source_name;
      f["line"] = py::none();
      f["column"] = py::none();
      f["key"] = py::none();
      f["message"] = e.detail;
      RaisePythonError("SceneError", e.what(), f);
    } catch (const StepError& e) {
      RaisePythonError("SimulationError", e.what(), py::dict());
    }
  });

  m.attr("COLUMNS") = SampleColumnNames();
  // The Bullet precision the module was built with (engine/bullet_precision.h): body states
  // carry single precision's rounding when false.
  m.attr("BULLET_DOUBLE") = static_cast<bool>(TOWSIM_BULLET_DOUBLE);

  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene")
      .def_static("_load", &LoadScene, py::arg("path"), py::arg("sets"))
      .def_static("_from_yaml", &SceneFromYaml, py::arg("yaml"), py::arg("source"), py::arg("sets"))
      .def("_with_set", &WithSet, py::arg("sets"))
      .def(
          "to_yaml", [](const Scene& s) { return SceneToYaml(s.def()); },
          "The scene as YAML, every key present, overrides applied (as scene.yaml).")
      .def(
          "validate",
          [](const Scene& s) {
            py::gil_scoped_release release;
            s.Model();
          },
          "Builds the scene's model, as `towsim validate` does (meshes, floating, waves); "
          "raises SceneError if it cannot be built.")
      .def_property_readonly("warnings", [](const Scene& s) { return SceneWarnings(s.def()); })
      .def_property_readonly("source", &Scene::source)
      .def_property_readonly("name", [](const Scene& s) { return s.def().name; })
      .def_property_readonly("dt", [](const Scene& s) { return s.def().simulation.dt_s; })
      .def_property_readonly("duration",
                             [](const Scene& s) { return s.def().simulation.duration_s; })
      .def_property_readonly("output_interval",
                             [](const Scene& s) { return s.def().simulation.output_interval_s; })
      .def_property_readonly("controller_mode",
                             [](const Scene& s) { return ModeName(s.def().controller.mode); })
      .def_property_readonly("controller_enabled",
                             [](const Scene& s) { return s.def().controller.enabled; })
      .def_property_readonly("controller_period",
                             [](const Scene& s) { return s.def().controller.period_s; })
      .def_property_readonly("controller_gains",
                             [](const Scene& s) {
                               const ControllerDef& c = s.def().controller;
                               return py::make_tuple(c.kp, c.ki, c.kd);
                             })
      .def_property_readonly("soft_limit",
                             [](const Scene& s) { return s.def().controller.soft_limit_m; })
      .def_property_readonly("schedule",
                             [](const Scene& s) {
                               py::list l;
                               for (const ScheduleEntry& e : s.def().controller.schedule) {
                                 l.append(py::make_tuple(e.t_s, e.z_m));
                               }
                               return l;
                             })
      .def_property_readonly("stages",
                             [](const Scene& s) {
                               py::list l;
                               for (const Stage& st : StagesOf(s.def())) {
                                 py::dict d;
                                 d["name"] = st.name;
                                 d["t_start_s"] = st.t_start_s;
                                 d["t_end_s"] = st.t_end_s;
                                 d["target_z_m"] = st.has_target
                                                       ? py::object(py::float_(st.target_z_m))
                                                       : py::object(py::none());
                                 l.append(d);
                               }
                               return l;
                             })
      .def_property_readonly("weight_max_speed",
                             [](const Scene& s) { return s.def().vehicle.weight.max_speed_mps; })
      .def_property_readonly("weight_travel_limit",
                             [](const Scene& s) { return s.def().vehicle.weight.travel_limit_m; })
      .def_property_readonly("initial_depth",
                             [](const Scene& s) { return s.def().vehicle.initial_depth_m; })
      .def(py::pickle(
          [](const Scene& s) { return py::make_tuple(SceneToYaml(s.def()), s.source()); },
          [](const py::tuple& t) {
            return SceneFromYaml(t[0].cast<std::string>(), t[1].cast<std::string>(), {});
          }));

  py::class_<BodyState>(m, "BodyState",
                        "A body's state, world frame (x the towing direction, z up): position "
                        "of the centre of mass [m], orientation (w, x, y, z) body to world, "
                        "velocity [m/s], angular velocity [rad/s] in world axes.")
      .def_property_readonly("position", [](const BodyState& b) { return Vec3(b.position_m); })
      .def_property_readonly("orientation",
                             [](const BodyState& b) {
                               py::array_t<double> a(4);
                               double* p = a.mutable_data();
                               p[0] = b.orientation.w();
                               p[1] = b.orientation.x();
                               p[2] = b.orientation.y();
                               p[3] = b.orientation.z();
                               return a;
                             })
      .def_property_readonly("velocity", [](const BodyState& b) { return Vec3(b.velocity_mps); })
      .def_property_readonly("angular_velocity",
                             [](const BodyState& b) { return Vec3(b.angular_velocity_radps); })
      .def("__repr__", [](const BodyState& b) {
        std::ostringstream o;
        o << "BodyState(position=[" << b.position_m.transpose() << "], velocity=["
          << b.velocity_mps.transpose() << "])";
        return o.str();
      });

  py::class_<CableEndForces>(m, "CableForces",
                             "The cable's forces on its ends [N], world axes: on_ship at the "
                             "towing point P_s, on_vehicle at the attachment P_t.")
      .def_property_readonly("on_ship", [](const CableEndForces& f) { return Vec3(f.on_ship_N); })
      .def_property_readonly("on_vehicle",
                             [](const CableEndForces& f) { return Vec3(f.on_vehicle_N); });

  py::enum_<Body>(m, "Body")
      .value("ship", Body::kShip)
      .value("vehicle", Body::kVehicle)
      .value("weight", Body::kWeight);

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init<std::shared_ptr<Scene>>(), py::arg("scene"))
      .def("step", &PySimulation::Step, py::arg("n") = 1,
           "Advances n fixed steps (simulation.dt each). Raises SimulationError on numerical "
           "trouble (the world stays failed).")
      .def_property_readonly("t_s", &PySimulation::t_s, "simulated time [s]")
      .def_property_readonly("step_count", &PySimulation::step_count)
      .def_property_readonly("scene_steps", &PySimulation::scene_steps,
                             "steps of the scene's duration")
      .def_property_readonly("ok", &PySimulation::ok)
      .def_property_readonly("failure", &PySimulation::failure)
      .def("sample", &PySimulation::sample, "The outputs now: a dict with the CSV's columns.")
      .def("sample_array", &PySimulation::sample_array,
           "The outputs now as an array in towsim.COLUMNS order.")
      .def("state", &PySimulation::state, py::arg("body"))
      .def_property_readonly("ship", [](const PySimulation& s) { return s.state(Body::kShip); })
      .def_property_readonly("vehicle",
                             [](const PySimulation& s) { return s.state(Body::kVehicle); })
      .def_property_readonly("weight", [](const PySimulation& s) { return s.state(Body::kWeight); })
      .def("cable_forces", &PySimulation::cable_forces)
      .def("kick", &PySimulation::kick, py::arg("body"), py::arg("dv") = std::array<double, 3>{},
           py::arg("dw") = std::array<double, 3>{},
           "Adds dv [m/s] to a body's velocity and dw [rad/s] to its angular velocity (world "
           "axes) before the next step, for disturbance and stability studies; a kick of the "
           "vehicle carries the weight with it. Planar bodies keep only their plane's part.")
      .def("cable_nodes", &PySimulation::cable_nodes)
      .def("cable_nodes3", &PySimulation::cable_nodes3)
      .def("set_weight_command", &PySimulation::set_weight_command, py::arg("mps"),
           "controller.mode external: the weight speed [m/s, positive aft] from the next "
           "control period on, within the servo's limits.")
      .def("_result", &PySimulation::result)
      .def_property_readonly("scene", &PySimulation::scene);

  m.def(
      "_parse_override",
      [](const std::string& text) {
        const Override o = ParseOverride(text);
        return py::make_tuple(o.path, o.value);
      },
      py::arg("text"));
  m.def("_run", &Run, py::arg("scene"), py::arg("out"));
  m.def("_catenary", &Catenary, py::arg("span_x"), py::arg("span_z"), py::arg("length"),
        py::arg("stiffness"), py::arg("mass_per_length"), py::arg("gravity"), py::arg("shape"));
  m.def("_rao", &Rao, py::arg("scene"), py::arg("periods"), py::arg("body"),
        py::arg("settle_cycles"), py::arg("measure_cycles"));
  m.def("_metrics", &Metrics, py::arg("scene"), py::arg("timeseries"));
}
