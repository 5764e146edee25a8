#include "towsim/render/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "towsim/hydro/attitude.h"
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

// A body's pose from its position and Euler angles, R = R_z(ψ) R_y(−θ) R_x(φ)
// (hydro/attitude.h).
Eigen::Isometry3d Pose3(const Eigen::Vector3d& p_W, double roll_deg, double pitch_deg,
                        double yaw_deg) {
  const hydro::EulerAngles a{roll_deg * kDegToRad, pitch_deg * kDegToRad, yaw_deg * kDegToRad};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = hydro::OrientationFromEuler(a).toRotationMatrix();
  pose.translation() = p_W;
  return pose;
}

// A body point given as (x_B, z_B) and its y_B (as engine/host_frame.h's BodyPoint).
Eigen::Vector3d BodyPoint3(const Eigen::Vector2d& xz_B, double y_B) {
  return {xz_B.x(), y_B, xz_B.y()};
}

// Distance from which a box of half sizes (hw, hh) fills the view.
double FitDistance(double half_width, double half_height, double aspect) {
  const double tv = std::tan(0.5 * kVerticalFovDeg * kDegToRad);
  return std::max(half_width / (tv * aspect), half_height / tv);
}

// The water box's horizontal half sizes (x, y) for the camera: seen straight from the side, a
// long box 16 m wide; looking down steeper than 63° (top), what the view covers at the box's
// floor;
// from any other direction (orbit, cable) a square one small enough that the eye stays outside.
Eigen::Vector2d WaterHalfSizes(const Camera& camera, double aspect, double bottom_z_m) {
  const Eigen::Vector3d d = camera.eye_W - camera.target_W;
  const double horizontal = Eigen::Vector2d(d.x(), d.y()).norm();
  if (d.z() > 2.0 * horizontal) {
    const double tv = std::tan(0.5 * camera.vertical_fov_deg * kDegToRad);
    const double half_y = 1.05 * (camera.eye_W.z() - bottom_z_m) * tv;
    return {half_y * aspect, half_y};
  }
  if (std::abs(d.x()) > 1e-9) {
    const double half = 0.65 * horizontal;  // the corner at 0.92 × the eye's distance
    return {half, half};
  }
  return {60.0, 8.0};
}

}  // namespace

SystemView::SystemView(const SceneDef& scene) : SystemView(BuildSystemModel(scene)) {}

SystemView::SystemView(std::shared_ptr<const SystemModel> model) : model_(std::move(model)) {}

SystemPose SystemView::PoseOf(const Sample& s, std::span<const Eigen::Vector2d> cable_nodes) const {
  std::vector<Eigen::Vector3d> nodes;
  nodes.reserve(cable_nodes.size());
  for (const Eigen::Vector2d& q : cable_nodes) nodes.emplace_back(q.x(), 0.0, q.y());
  return PoseOf(s, nodes, false);
}

SystemPose SystemView::PoseOf(const Sample& s, std::span<const Eigen::Vector3d> cable_nodes,
                              bool nodes_have_y) const {
  const SceneDef& scene = model_->scene;
  SystemPose p;
  p.sample = s;
  const double ship_z = model_->ship_equilibrium_z_m + s.ship_heave_m;
  if (six_dof()) {
    p.ship_W =
        Pose3({s.ship_x_m, s.ship_y_m, ship_z}, s.ship_roll_deg, s.ship_pitch_deg, s.ship_yaw_deg);
    p.towpoint_W = p.ship_W * BodyPoint3(scene.ship.towpoint_B, scene.ship.towpoint_y_B_m);
    p.vehicle_W = Pose3(p.towpoint_W + Eigen::Vector3d(s.vehicle_x_m, s.vehicle_y_m, 0.0),
                        s.vehicle_roll_deg, s.vehicle_pitch_deg, s.vehicle_yaw_deg);
    p.vehicle_W.translation().z() = s.vehicle_z_m;
    p.attach_W = p.vehicle_W * BodyPoint3(scene.vehicle.attach_B, scene.vehicle.attach_y_B_m);
    p.weight_W = p.vehicle_W;
    p.weight_W.translation() =
        p.vehicle_W * Eigen::Vector3d(-s.weight_pos_m, 0.0, scene.vehicle.weight.z_B_m);
  } else {
    // The planar model's own arithmetic in the x–z plane (the pictures of planar runs keep their
    // bytes).
    const Eigen::Vector2d ship{scene.ship.speed_mps * s.t_s, ship_z};
    const double ship_pitch = s.ship_pitch_deg * kDegToRad;
    const Eigen::Vector2d towpoint = ship + hydro::BodyToWorld(ship_pitch, scene.ship.towpoint_B);
    const Eigen::Vector2d vehicle{towpoint.x() + s.vehicle_x_m, s.vehicle_z_m};
    const double vehicle_pitch = s.vehicle_pitch_deg * kDegToRad;
    p.ship_W = PlanarPose(ship, ship_pitch);
    p.towpoint_W = OnPlane(towpoint);
    p.vehicle_W = PlanarPose(vehicle, vehicle_pitch);
    p.attach_W = OnPlane(vehicle + hydro::BodyToWorld(vehicle_pitch, scene.vehicle.attach_B));
    p.weight_W = PlanarPose(
        vehicle + hydro::BodyToWorld(vehicle_pitch, {-s.weight_pos_m, scene.vehicle.weight.z_B_m}),
        vehicle_pitch);
  }
  // The nodes at the towing point's x and y (a node without y on the vertical plane through
  // P_s and P_t); in the planar model at y = 0.
  const Eigen::Vector3d chord = p.attach_W - p.towpoint_W;
  p.cable_nodes_W.reserve(cable_nodes.size());
  for (std::size_t i = 0; i < cable_nodes.size(); ++i) {
    const Eigen::Vector3d& q = cable_nodes[i];
    double y = 0.0;
    if (six_dof() && nodes_have_y) {
      y = p.towpoint_W.y() + q.y();
    } else if (six_dof()) {
      const double f = std::abs(chord.x()) > 1e-6
                           ? q.x() / chord.x()
                           : 1.0 - static_cast<double>(i) / (cable_nodes.size() - 1);
      y = p.towpoint_W.y() + f * chord.y();
    }
    p.cable_nodes_W.emplace_back(p.towpoint_W.x() + q.x(), y, q.z());
  }
  return p;
}

double SystemView::Elevation(double x_m, double y_m, double t_s) const {
  return six_dof() ? model_->sea3.Elevation(x_m, y_m, t_s) : model_->sea.Elevation(x_m, t_s);
}

std::vector<Eigen::Vector3d> SystemView::CableShape(const SystemPose& pose, int n) const {
  if (!pose.cable_nodes_W.empty()) {  // the simulated nodes, reversed: from the towing point down
    return {pose.cable_nodes_W.rbegin(), pose.cable_nodes_W.rend()};
  }
  n = std::max(n, 2);
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(n));
  const auto chord = [&] {  // the straight chord, if the catenary does not converge
    for (int i = 0; i < n; ++i) {
      const double f = static_cast<double>(i) / (n - 1);
      out[static_cast<std::size_t>(i)] = pose.towpoint_W + f * (pose.attach_W - pose.towpoint_W);
    }
    return out;
  };
  if (six_dof()) {  // in the vertical plane through the two ends (hydro::SolveCatenary3d)
    const hydro::CatenarySolution3d sol =
        hydro::SolveCatenary3d(model_->catenary, pose.attach_W, pose.towpoint_W, nullptr);
    if (sol.planar.status != hydro::CatenaryStatus::kOk) return chord();
    hydro::CatenaryShape3d(model_->catenary, sol, pose.attach_W, n, out.data());
    std::reverse(out.begin(), out.end());  // from the towing point down
    return out;
  }
  const Eigen::Vector2d top(pose.towpoint_W.x(), pose.towpoint_W.z());
  const Eigen::Vector2d bottom(pose.attach_W.x(), pose.attach_W.z());
  const Eigen::Vector2d span = top - bottom;  // bottom end at P_t
  const hydro::CatenarySolution sol =
      hydro::SolveCatenary(model_->catenary, span.x(), span.y(), nullptr);
  if (sol.status != hydro::CatenaryStatus::kOk) return chord();
  std::vector<Eigen::Vector2d> pts(static_cast<std::size_t>(n));
  hydro::CatenaryShape(model_->catenary, sol, span.x(), n, pts.data());
  for (int i = 0; i < n; ++i) {  // reversed: from the towing point down
    out[static_cast<std::size_t>(i)] = OnPlane(bottom + pts[static_cast<std::size_t>(n - 1 - i)]);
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

const char* CameraName(CameraKind kind) {
  switch (kind) {
    case CameraKind::kSide:
      return "side";
    case CameraKind::kFollow:
      return "follow";
    case CameraKind::kOrbit:
      return "orbit";
    case CameraKind::kTop:
      return "top";
    case CameraKind::kCable:
      return "cable";
  }
  return "?";
}

Camera MakeCamera(const SystemView& view, const SystemPose& pose, CameraKind kind, double aspect) {
  Camera c;
  c.vertical_fov_deg = kVerticalFovDeg;
  const Eigen::AlignedBox2d box = view.SystemBoxRelativeToShip();
  const Eigen::Vector3d ship = pose.ship_W.translation();
  const Eigen::Vector2d center = box.center() + Eigen::Vector2d(ship.x(), 0.0);
  const Eigen::Vector2d half = box.sizes() / 2.0;
  const double fit = FitDistance(half.x(), half.y(), aspect);
  const double eye_z = 3.0;   // 3 m above the calm water: the surface shows as a thin band
  const double y = ship.y();  // 0 in the planar model
  const Eigen::Vector3d target(center.x(), y, center.y());
  switch (kind) {
    case CameraKind::kSide:
      c.target_W = target;
      c.eye_W = {center.x(), y - fit, eye_z};
      break;
    case CameraKind::kFollow:
      c.target_W = pose.vehicle_W.translation();
      c.eye_W = c.target_W + Eigen::Vector3d(0.0, -13.0, 2.5);
      break;
    case CameraKind::kOrbit: {
      const double a = 2.0 * hydro::kPi * pose.sample.t_s / 60.0;
      const double r = 1.2 * fit;
      c.target_W = target;
      c.eye_W = {center.x() + r * std::sin(a), y - r * std::cos(a), eye_z + 5.0};
      break;
    }
    case CameraKind::kTop: {
      // Straight down on the calm surface between the ship and the vehicle: the system's length
      // (and 12 m either side of the ship's track) in view; +y (port) is up in the picture.
      const double y_mid = 0.5 * (y + pose.vehicle_W.translation().y());
      const double half_y =
          std::max(12.0, 0.5 * std::abs(pose.vehicle_W.translation().y() - y) + 8.0);
      c.target_W = {center.x(), y_mid, 0.0};
      c.eye_W =
          c.target_W + Eigen::Vector3d(0.0, 0.0, 1.05 * FitDistance(half.x(), half_y, aspect));
      c.up_W = Eigen::Vector3d::UnitY();
      break;
    }
    case CameraKind::kCable: {
      // Above and behind the towing point (clear of the ship), a little to starboard of the
      // cable so that it does not hide the vehicle, looking down the cable at the vehicle:
      // forward is the cable's horizontal direction from P_t to P_s, or the ship's heading if
      // the two are on one vertical.
      Eigen::Vector3d forward = pose.towpoint_W - pose.attach_W;
      forward.z() = 0.0;
      if (forward.norm() < 1e-6) forward = pose.ship_W.linear().col(0);
      forward.z() = 0.0;
      forward.normalize();
      c.target_W = pose.vehicle_W.translation();
      const Eigen::Vector3d starboard = forward.cross(Eigen::Vector3d::UnitZ());
      c.eye_W = pose.towpoint_W - 3.0 * forward + 1.5 * starboard + Eigen::Vector3d(0.0, 0.0, 4.0);
      c.vertical_fov_deg = 15.0;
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
  v.meshes.push_back({models.ship_hull, pose.ship_W, Rgba(0.62f, 0.12f, 0.10f, 1.0f)});
  if (models.ship_deckhouse) {  // none on a hull from a mesh file
    v.meshes.push_back({models.ship_deckhouse, pose.ship_W, Rgba(0.92f, 0.92f, 0.88f, 1.0f)});
  }
  v.meshes.push_back({models.vehicle_wings, pose.vehicle_W, Rgba(0.95f, 0.50f, 0.05f, 1.0f)});
  v.meshes.push_back({models.weight, pose.weight_W, Rgba(0.10f, 0.10f, 0.12f, 1.0f)});
  v.meshes.push_back({models.vehicle_hull, pose.vehicle_W, Rgba(1.0f, 0.78f, 0.15f, 0.6f)});

  // The cable, widened to about 10 cm so that it shows at a system-wide framing.
  Polyline cable;
  cable.points = view.CableShape(pose, 48);
  cable.radius_m = std::max(0.05, view.scene().cable.diameter_m / 2.0);
  v.lines.push_back(std::move(cable));

  // Water: a box around the target (WaterHalfSizes), its top the sea at t.
  WaterVolume& w = v.water;
  w.bottom_z_m = std::min(-40.0, view.SystemBoxRelativeToShip().min().y() - 15.0);
  const double aspect = static_cast<double>(width_px) / height_px;
  const Eigen::Vector2d half = WaterHalfSizes(camera, aspect, w.bottom_z_m);
  const double tx = camera.target_W.x(), t = pose.sample.t_s, step = 0.25;
  if (view.six_dof()) {
    // The 3-D sea on a grid of at most 400 × 240 samples, 0.25 m apart where that allows.
    SurfaceGrid& g = w.grid;
    g.nx = std::min(400, static_cast<int>(std::ceil(2.0 * half.x() / step))) + 1;
    g.ny = std::min(240, static_cast<int>(std::ceil(2.0 * half.y() / step))) + 1;
    g.dx_m = 2.0 * half.x() / (g.nx - 1);
    g.dy_m = 2.0 * half.y() / (g.ny - 1);
    g.x0_m = tx - half.x();
    g.y0_m = camera.target_W.y() - half.y();
    g.eta_m.resize(static_cast<std::size_t>(g.nx) * g.ny);
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        g.eta_m[static_cast<std::size_t>(j) * g.nx + i] =
            view.waves3().Elevation(g.x0_m + i * g.dx_m, g.y0_m + j * g.dy_m, t);
      }
    }
  } else {
    const double half_x = half.x();
    w.half_width_m = half.y();
    const int n = static_cast<int>(std::ceil(2.0 * half_x / step));
    w.profile.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
      const double x = tx - half_x + i * (2.0 * half_x / n);
      w.profile.emplace_back(x, view.waves().Elevation(x, t));
    }
  }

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

std::vector<std::string> StateOverlay(const Sample& s, bool six_dof) {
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
  std::vector<std::string> lines = {buf[0], buf[1], buf[2], buf[3]};
  if (six_dof) {
    char more[160];
    std::snprintf(
        more, sizeof more, "vehicle roll %.2f yaw %.2f deg, y %.2f m; ship roll %.2f yaw %.2f deg",
        s.vehicle_roll_deg, s.vehicle_yaw_deg, s.vehicle_y_m, s.ship_roll_deg, s.ship_yaw_deg);
    lines.emplace_back(more);
  }
  return lines;
}

}  // namespace towsim::render
