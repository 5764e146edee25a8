#include "towsim/render/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "towsim/hydro/frames.h"

namespace towsim::render {
namespace {

constexpr double kDegToRad = hydro::kPi / 180.0;
constexpr double kVerticalFovDeg = 30.0;

Eigen::Isometry3d PlanarPose(const Eigen::Vector2d& p_W, double pitch_rad) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Nose-up pitch is a negative rotation about +y (hydro/frames.h).
  pose.linear() = Eigen::AngleAxisd(-pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p_W.x(), 0.0, p_W.y());
  return pose;
}

Eigen::Vector3d OnPlane(const Eigen::Vector2d& p) { return {p.x(), 0.0, p.y()}; }

// Distance from which a box of half sizes (hw, hh) fills the view.
double FitDistance(double half_width, double half_height, double aspect) {
  const double tv = std::tan(0.5 * kVerticalFovDeg * kDegToRad);
  return std::max(half_width / (tv * aspect), half_height / tv);
}

}  // namespace

SystemView::SystemView(const SceneDef& scene) : SystemView(BuildSystemModel(scene)) {}

SystemView::SystemView(std::shared_ptr<const SystemModel> model) : model_(std::move(model)) {}

SystemPose SystemView::PoseOf(const Sample& s, std::span<const Eigen::Vector2d> cable_nodes) const {
  SystemPose p;
  p.sample = s;
  p.ship_W = {model_->scene.ship.speed_mps * s.t_s, model_->ship_equilibrium_z_m + s.ship_heave_m};
  p.ship_pitch_rad = s.ship_pitch_deg * kDegToRad;
  p.towpoint_W = p.ship_W + hydro::BodyToWorld(p.ship_pitch_rad, model_->scene.ship.towpoint_B);
  p.vehicle_W = {p.towpoint_W.x() + s.vehicle_x_m, s.vehicle_z_m};
  p.vehicle_pitch_rad = s.vehicle_pitch_deg * kDegToRad;
  p.attach_W =
      p.vehicle_W + hydro::BodyToWorld(p.vehicle_pitch_rad, model_->scene.vehicle.attach_B);
  p.weight_W =
      p.vehicle_W + hydro::BodyToWorld(p.vehicle_pitch_rad,
                                       {-s.weight_pos_m, model_->scene.vehicle.weight.z_B_m});
  p.cable_nodes_W.reserve(cable_nodes.size());
  for (const Eigen::Vector2d& q : cable_nodes) {
    p.cable_nodes_W.emplace_back(p.towpoint_W.x() + q.x(), q.y());
  }
  return p;
}

std::vector<Eigen::Vector3d> SystemView::CableShape(const SystemPose& pose, int n) const {
  if (!pose.cable_nodes_W.empty()) {  // the simulated nodes, reversed: from the towing point down
    std::vector<Eigen::Vector3d> out;
    out.reserve(pose.cable_nodes_W.size());
    for (auto it = pose.cable_nodes_W.rbegin(); it != pose.cable_nodes_W.rend(); ++it) {
      out.push_back(OnPlane(*it));
    }
    return out;
  }
  n = std::max(n, 2);
  const Eigen::Vector2d span = pose.towpoint_W - pose.attach_W;  // bottom end at P_t
  const hydro::CatenarySolution sol =
      hydro::SolveCatenary(model_->catenary, span.x(), span.y(), nullptr);
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(n));
  if (sol.status != hydro::CatenaryStatus::kOk) {
    for (int i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / (n - 1);
      out[static_cast<std::size_t>(i)] = OnPlane(pose.towpoint_W - f * span);
    }
    return out;
  }
  std::vector<Eigen::Vector2d> pts(static_cast<std::size_t>(n));
  hydro::CatenaryShape(model_->catenary, sol, span.x(), n, pts.data());
  for (int i = 0; i < n; ++i) {  // reversed: from the towing point down
    out[static_cast<std::size_t>(i)] =
        OnPlane(pose.attach_W + pts[static_cast<std::size_t>(n - 1 - i)]);
  }
  return out;
}

Eigen::AlignedBox2d SystemView::SystemBoxRelativeToShip() const {
  const hydro::StripBodyDef& sh = model_->scene.ship.hull;
  double z_deep = model_->scene.vehicle.initial_depth_m;
  for (const ScheduleEntry& e : model_->scene.controller.schedule) z_deep = std::min(z_deep, e.z_m);
  const double ship_top = model_->ship_equilibrium_z_m + sh.hull_center_B.y() + sh.height_m / 2.0 +
                          0.55 * sh.height_m;  // the deckhouse (render/models.h)
  const Eigen::Vector2d tp = model_->scene.ship.towpoint_B;
  const Eigen::Vector2d at = model_->scene.vehicle.attach_B;
  const double dz = (model_->ship_equilibrium_z_m + tp.y()) - (z_deep + at.y());
  const double dx = std::sqrt(
      std::max(model_->scene.cable.length_m * model_->scene.cable.length_m - dz * dz, 0.0));
  const double vehicle_x = tp.x() - dx - at.x();
  const double half_vehicle = model_->scene.vehicle.hull.length_m / 2.0;
  return Eigen::AlignedBox2d(
      Eigen::Vector2d(vehicle_x - half_vehicle - 2.5, z_deep - 1.5),
      Eigen::Vector2d(sh.hull_center_B.x() + sh.length_m / 2.0 + 2.5, ship_top + 1.0));
}

Camera MakeCamera(const SystemView& view, const SystemPose& pose, CameraKind kind, double aspect) {
  Camera c;
  c.vertical_fov_deg = kVerticalFovDeg;
  const Eigen::AlignedBox2d box = view.SystemBoxRelativeToShip();
  const Eigen::Vector2d center = box.center() + Eigen::Vector2d(pose.ship_W.x(), 0.0);
  const Eigen::Vector2d half = box.sizes() / 2.0;
  const double fit = FitDistance(half.x(), half.y(), aspect);
  const double eye_z = 3.0;  // 3 m above the calm water: the surface shows as a thin band
  switch (kind) {
    case CameraKind::kSide:
      c.target_W = OnPlane(center);
      c.eye_W = {center.x(), -fit, eye_z};
      break;
    case CameraKind::kFollow:
      c.target_W = OnPlane(pose.vehicle_W);
      c.eye_W = c.target_W + Eigen::Vector3d(0.0, -13.0, 2.5);
      break;
    case CameraKind::kOrbit: {
      const double a = 2.0 * hydro::kPi * pose.sample.t_s / 60.0;
      const double r = 1.2 * fit;
      c.target_W = OnPlane(center);
      c.eye_W = {center.x() + r * std::sin(a), -r * std::cos(a), eye_z + 5.0};
      break;
    }
  }
  c.near_m = 0.5;
  c.far_m = 1000.0;
  return c;
}

VisualScene BuildVisualScene(const SystemView& view, const SystemModels& models,
                             const SystemPose& pose, const Camera& camera, int width_px,
                             int height_px, const std::vector<std::string>& overlay) {
  VisualScene v;
  v.width_px = width_px;
  v.height_px = height_px;
  v.camera = camera;

  // Bodies.
  const Eigen::Isometry3d ship = PlanarPose(pose.ship_W, pose.ship_pitch_rad);
  const Eigen::Isometry3d vehicle = PlanarPose(pose.vehicle_W, pose.vehicle_pitch_rad);
  v.meshes.push_back({models.ship_hull, ship, Rgba(0.62f, 0.12f, 0.10f, 1.0f)});
  if (models.ship_deckhouse) {  // none on a hull from a mesh file
    v.meshes.push_back({models.ship_deckhouse, ship, Rgba(0.92f, 0.92f, 0.88f, 1.0f)});
  }
  v.meshes.push_back({models.vehicle_wings, vehicle, Rgba(0.95f, 0.50f, 0.05f, 1.0f)});
  v.meshes.push_back({models.weight, PlanarPose(pose.weight_W, pose.vehicle_pitch_rad),
                      Rgba(0.10f, 0.10f, 0.12f, 1.0f)});
  v.meshes.push_back({models.vehicle_hull, vehicle, Rgba(1.0f, 0.78f, 0.15f, 0.6f)});

  // The cable, widened to about 10 cm so that it shows at a system-wide framing.
  Polyline cable;
  cable.points = view.CableShape(pose, 48);
  cable.radius_m = std::max(0.05, view.scene().cable.diameter_m / 2.0);
  v.lines.push_back(std::move(cable));

  // Water: a box around the target. Seen straight from starboard (side, follow) a long one, 16 m
  // wide; from any other direction (orbit) a square one small enough that the eye stays outside.
  WaterVolume& w = v.water;
  const double tx = camera.target_W.x();
  double half_x = 60.0;
  if (std::abs(camera.eye_W.x() - tx) > 1e-9) {
    const Eigen::Vector2d d(camera.eye_W.x() - tx, camera.eye_W.y() - camera.target_W.y());
    half_x = 0.65 * d.norm();  // the corner at 0.92 × the eye's distance
    w.half_width_m = half_x;
  }
  const double t = pose.sample.t_s, step = 0.25;
  const int n = static_cast<int>(std::ceil(2.0 * half_x / step));
  w.profile.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double x = tx - half_x + i * (2.0 * half_x / n);
    w.profile.emplace_back(x, view.waves().Elevation(x, t));
  }
  w.bottom_z_m = std::min(-40.0, view.SystemBoxRelativeToShip().min().y() - 15.0);

  // Overlay at the top left, scaled with the image height (2 at 720 rows).
  const float scale = std::max(1.0f, static_cast<float>(height_px) / 360.0f);
  for (std::size_t i = 0; i < overlay.size(); ++i) {
    TextLine line;
    line.text = overlay[i];
    line.scale = scale;
    line.x_px = 8.0f * scale;
    line.y_px = 8.0f * scale + static_cast<float>(i) * 13.0f * scale;
    v.texts.push_back(line);
  }
  return v;
}

std::vector<std::string> StateOverlay(const Sample& s) {
  char buf[4][128];
  std::snprintf(buf[0], sizeof buf[0], "t = %.2f s", s.t_s);
  if (std::isnan(s.target_z_m)) {
    std::snprintf(buf[1], sizeof buf[1], "depth z = %.3f m   target: none (free towing)",
                  s.vehicle_z_m);
  } else {
    std::snprintf(buf[1], sizeof buf[1], "depth z = %.3f m   target %.3f m", s.vehicle_z_m,
                  s.target_z_m);
  }
  std::snprintf(buf[2], sizeof buf[2], "vehicle pitch %.2f deg (nose up +)", s.vehicle_pitch_deg);
  std::snprintf(buf[3], sizeof buf[3], "weight position L = %.3f m (aft +)", s.weight_pos_m);
  return {buf[0], buf[1], buf[2], buf[3]};
}

}  // namespace towsim::render
