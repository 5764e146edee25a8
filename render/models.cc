#include "towsim/render/models.h"

#include <cmath>

#include "towsim/hydro/frames.h"
#include "towsim/hydro/strip_body.h"
#include "towsim/render/mesh_io.h"
#include "towsim/sim/model.h"

namespace towsim::render {
namespace {

constexpr double kSteelDensity = 7850.0;  // [kg/m³]

// An axis-aligned box with flat-shaded faces, centred at c, sizes (sx, sy, sz).
std::shared_ptr<VisualMesh> Box(const std::string& name, const Eigen::Vector3d& c,
                                const Eigen::Vector3d& size) {
  auto m = std::make_shared<VisualMesh>();
  m->name = name;
  const Eigen::Vector3d h = size / 2.0;
  for (int axis = 0; axis < 3; ++axis) {
    for (double s : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = s;
      const auto base = static_cast<std::uint32_t>(m->positions.size());
      for (auto [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        Eigen::Vector3d p = c;
        p[axis] += s * h[axis];
        p[u] += a * h[u];
        p[v] += (s > 0 ? b : -b) * h[v];  // counter-clockwise seen from outside
        m->positions.push_back(p.cast<float>());
        m->normals.push_back(n.cast<float>());
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m->indices.push_back(base + i);
    }
  }
  return m;
}

// An ellipsoid of semi-axes (a, b, c) along x, y, z centred at c0, smooth normals.
std::shared_ptr<VisualMesh> Ellipsoid(const std::string& name, const Eigen::Vector3d& c0,
                                      const Eigen::Vector3d& semi, int rings, int segments) {
  auto m = std::make_shared<VisualMesh>();
  m->name = name;
  for (int i = 0; i <= rings; ++i) {
    const double u = hydro::kPi * i / rings;  // from the nose (x = +a) to the tail
    for (int j = 0; j < segments; ++j) {
      const double v = 2.0 * hydro::kPi * j / segments;
      const Eigen::Vector3d d(std::cos(u), std::sin(u) * std::cos(v), std::sin(u) * std::sin(v));
      const Eigen::Vector3d p = c0 + semi.cwiseProduct(d);
      const Eigen::Vector3d n = d.cwiseQuotient(semi).normalized();
      m->positions.push_back(p.cast<float>());
      m->normals.push_back(n.cast<float>());
    }
  }
  const auto s = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rings); ++i) {
    for (std::uint32_t j = 0; j < s; ++j) {
      const std::uint32_t a = i * s + j, b = i * s + (j + 1) % s, c = a + s, d = b + s;
      if (i > 0) m->indices.insert(m->indices.end(), {a, c, b});
      if (i + 1 < static_cast<std::uint32_t>(rings)) m->indices.insert(m->indices.end(), {b, c, d});
    }
  }
  return m;
}

// Appends `part` to `into`, rotated by r about `pivot`.
void Append(VisualMesh* into, const VisualMesh& part, const Eigen::Vector3d& pivot,
            const Eigen::Matrix3d& r) {
  const auto base = static_cast<std::uint32_t>(into->positions.size());
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    const Eigen::Vector3d p = part.positions[i].cast<double>();
    into->positions.push_back((pivot + r * (p - pivot)).cast<float>());
    into->normals.push_back((r * part.normals[i].cast<double>()).cast<float>());
  }
  for (std::uint32_t k : part.indices) into->indices.push_back(base + k);
}

}  // namespace

SystemModels MakeSystemModels(const SceneDef& scene) {
  SystemModels models;
  // Ship: the strip model's box, and a deckhouse aft of midships on the deck.
  const hydro::StripBodyDef& sh = scene.ship.hull;
  const Eigen::Vector3d ship_c(sh.hull_center_B.x(), 0.0, sh.hull_center_B.y());
  models.ship_hull = Box("ship_hull", ship_c, {sh.length_m, sh.beam_m, sh.height_m});
  const double deck_z = ship_c.z() + sh.height_m / 2.0;
  const Eigen::Vector3d house(0.3 * sh.length_m, 0.8 * sh.beam_m, 0.55 * sh.height_m);
  models.ship_deckhouse =
      Box("ship_deckhouse", {ship_c.x() - 0.1 * sh.length_m, 0.0, deck_z + house.z() / 2.0}, house);

  // Vehicle hull: the ellipsoid with the simulation's displacement scaling of beam and height.
  const hydro::StripBodyDef& vh = scene.vehicle.hull;
  const double scale = std::sqrt(BuildSystemModel(scene)->vehicle_hull->Volume() /
                                 hydro::StripBody::Create(vh).Volume());
  const Eigen::Vector3d semi(vh.length_m / 2.0, scale * vh.beam_m / 2.0, scale * vh.height_m / 2.0);
  const Eigen::Vector3d veh_c(vh.hull_center_B.x(), 0.0, vh.hull_center_B.y());
  models.vehicle_hull = vh.shape == hydro::HullShape::kBox
                            ? Box("vehicle_hull", veh_c, 2.0 * semi)
                            : Ellipsoid("vehicle_hull", veh_c, semi, 24, 32);

  // Wings and fins: plates with their aerodynamic centre (x_B, y_B, z_B) at quarter chord. A
  // wing or horizontal tail lies in the x–y plane of the body (normal z_B, span along y_B) and
  // its incidence turns the leading edge up, about y_B; a vertical fin lies in the x–z plane
  // (normal y_B, span along z_B) and its incidence turns the leading edge toward its normal +y_B,
  // about z_B (hydro/lifting_surface.h: α = atan2(−v·n, v·x_B) + incidence for either).
  auto wings = std::make_shared<VisualMesh>();
  wings->name = "vehicle_wings";
  for (const hydro::LiftingSurfaceDef& s : vh.surfaces) {
    const double chord = s.area_m2 / s.span_m, thickness = 0.03;
    const bool fin = s.orientation == hydro::SurfaceOrientation::kVertical;
    const Eigen::Vector3d ac(s.center_B.x(), s.center_y_B_m, s.center_B.y());
    const Eigen::Vector3d size = fin ? Eigen::Vector3d(chord, thickness, s.span_m)
                                     : Eigen::Vector3d(chord, s.span_m, thickness);
    const auto plate = Box("plate", ac + Eigen::Vector3d(-chord / 4.0, 0.0, 0.0), size);
    const Eigen::Matrix3d turn =
        fin ? Eigen::AngleAxisd(s.incidence_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix()
            : Eigen::AngleAxisd(-s.incidence_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    Append(wings.get(), *plate, ac, turn);
  }
  models.vehicle_wings = wings;

  // The shifting weight: a steel block of the weight's mass.
  const double section_y = 0.12, section_z = 0.08;
  const double length = scene.vehicle.weight.mass_kg / (kSteelDensity * section_y * section_z);
  models.weight = Box("weight", Eigen::Vector3d::Zero(), {length, section_y, section_z});
  return models;
}

SystemModels LoadSystemModels(const std::string& dir) {
  auto load = [&](const char* file) { return LoadMesh(dir + "/" + file); };
  SystemModels m;
  m.ship_hull = load(kModelFiles[0]);
  m.ship_deckhouse = load(kModelFiles[1]);
  m.vehicle_hull = load(kModelFiles[2]);
  m.vehicle_wings = load(kModelFiles[3]);
  m.weight = load(kModelFiles[4]);
  return m;
}

std::string ModelHeader(const std::string& scene_name) {
  return "towsim model, written by towsim_make_models from the scene '" + scene_name +
         "'\n(render/models.h). Body frame: x forward, y to port, z up; metres.";
}

std::string DefaultModelsDir() { return TOWSIM_MODELS_DIR; }

}  // namespace towsim::render
