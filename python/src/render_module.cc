// towsim._render: the off-screen renderer (OSMesa, render/) for the Python module. A separate
// extension so that `import towsim` does not load OSMesa and LLVM; towsim.Renderer imports it
// when something first renders. It takes the scene as YAML and a sample as the CSV's values, so
// it shares no C++ types with towsim._core.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/render/image.h"
#include "towsim/render/mesh_io.h"
#include "towsim/render/models.h"
#include "towsim/render/osmesa_renderer.h"
#include "towsim/render/scene_builder.h"
#include "towsim/scene/scene_io.h"
#include "towsim/sim/sample.h"

namespace py = pybind11;

namespace towsim::python {
namespace {

render::CameraKind ParseCamera(const std::string& name) {
  if (name == "side") return render::CameraKind::kSide;
  if (name == "follow") return render::CameraKind::kFollow;
  if (name == "orbit") return render::CameraKind::kOrbit;
  throw std::invalid_argument("camera must be side, follow or orbit, got '" + name + "'");
}

// One OSMesa context and the scene's view and meshes; one per thread.
class Renderer {
 public:
  Renderer(const std::string& scene_yaml, int width, int height, const std::string& camera)
      : view_(LoadSceneFromString(scene_yaml, "scene")),
        camera_(ParseCamera(camera)),
        width_(width),
        height_(height) {
    if (width < 16 || height < 16 || width > 8192 || height > 8192) {
      throw std::invalid_argument("image size must be 16 to 8192 pixels each way, got " +
                                  std::to_string(width) + "x" + std::to_string(height));
    }
    // The meshes from the scene's own geometry (what models/ holds for the reference scene); a
    // hull taken from a mesh file is drawn from that file, as `towsim render` draws it.
    const SceneDef& scene = view_.scene();
    models_ = render::MakeSystemModels(scene);
    if (scene.ship.hull.shape == hydro::HullShape::kMesh) {
      models_.ship_hull = render::LoadMesh(scene.ship.hull.mesh_path);
      models_.ship_deckhouse = nullptr;
    }
    if (scene.vehicle.hull.shape == hydro::HullShape::kMesh) {
      models_.vehicle_hull = render::LoadMesh(scene.vehicle.hull.mesh_path);
    }
    renderer_ = std::make_unique<render::OsMesaRenderer>(width, height);
  }

  // One frame: the sample's values in the CSV's column order, the lumped cable's nodes as
  // cable_nodes.csv holds them (N x 2; empty for the catenary). Returns height x width x 3.
  py::array_t<std::uint8_t> Render(const std::vector<double>& values,
                                   const py::array_t<double, py::array::c_style>& nodes,
                                   bool overlay) {
    const std::vector<SampleColumn>& columns = SampleColumns();
    if (values.size() != columns.size()) {
      throw std::invalid_argument("render: expected " + std::to_string(columns.size()) +
                                  " sample values (towsim.COLUMNS), got " +
                                  std::to_string(values.size()));
    }
    Sample s;
    for (std::size_t i = 0; i < columns.size(); ++i) s.*columns[i].field = values[i];
    std::vector<Eigen::Vector2d> cable;
    if (nodes.size() > 0) {
      if (nodes.ndim() != 2 || nodes.shape(1) != 2) {
        throw std::invalid_argument("render: cable nodes must be an N x 2 array");
      }
      const auto n = nodes.unchecked<2>();
      for (py::ssize_t i = 0; i < n.shape(0); ++i) cable.emplace_back(n(i, 0), n(i, 1));
    }
    {
      py::gil_scoped_release release;
      const render::SystemPose pose = view_.PoseOf(s, cable);
      const double aspect = static_cast<double>(width_) / height_;
      const render::VisualScene vs = render::BuildVisualScene(
          view_, models_, pose, render::MakeCamera(view_, pose, camera_, aspect), width_, height_,
          overlay ? render::StateOverlay(s) : std::vector<std::string>{});
      renderer_->Render(render::BuildDrawList(vs), &image_);
    }
    py::array_t<std::uint8_t> out({py::ssize_t{height_}, py::ssize_t{width_}, py::ssize_t{3}});
    std::copy(image_.rgb.begin(), image_.rgb.end(), out.mutable_data());
    return out;
  }

  std::string Describe() const { return renderer_->Describe(); }

 private:
  render::SystemView view_;
  render::CameraKind camera_;
  int width_, height_;
  render::SystemModels models_;
  std::unique_ptr<render::OsMesaRenderer> renderer_;
  render::Image image_;
};

void WritePng(const py::array_t<std::uint8_t, py::array::c_style>& rgb, const std::string& path) {
  if (rgb.ndim() != 3 || rgb.shape(2) != 3) {
    throw std::invalid_argument("write_png: expected a height x width x 3 uint8 array");
  }
  render::Image image;
  image.height = static_cast<int>(rgb.shape(0));
  image.width = static_cast<int>(rgb.shape(1));
  image.rgb.assign(rgb.data(), rgb.data() + rgb.size());
  render::WritePng(image, path);
}

}  // namespace
}  // namespace towsim::python

PYBIND11_MODULE(_render, m) {
  using namespace towsim::python;
  m.doc() = "towsim's off-screen renderer (use towsim.Renderer, docs/python.md)";
  py::class_<Renderer>(m, "Renderer")
      .def(py::init<const std::string&, int, int, const std::string&>(), py::arg("scene_yaml"),
           py::arg("width"), py::arg("height"), py::arg("camera"))
      .def("render", &Renderer::Render, py::arg("values"), py::arg("cable_nodes"),
           py::arg("overlay"))
      .def("describe", &Renderer::Describe);
  m.def("write_png", &WritePng, py::arg("rgb"), py::arg("path"));
}
