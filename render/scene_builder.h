// Fills the visual scene from the simulation's state: poses of the ship, vehicle and weight in
// world coordinates (the Sample row has no absolute x; it follows from the ship's constant
// speed), the wave surface, the cable (the lumped cable's simulated nodes, or the catenary's
// shape), the cameras and the overlay. No GL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "towsim/hydro/catenary.h"
#include "towsim/hydro/directional_sea.h"
#include "towsim/hydro/sea.h"
#include "towsim/render/models.h"
#include "towsim/render/visual_scene.h"
#include "towsim/scene/scene.h"
#include "towsim/sim/model.h"
#include "towsim/sim/sample.h"

namespace towsim::render {

/// Where the bodies are at one instant, in the world frame (hydro/frames.h: x the towing
/// direction, y to port, z up). Each body's pose maps its body frame B (x_B forward, y_B to port,
/// z_B up) to the world; its rotation is R = R_z(ψ) R_y(−θ) R_x(φ) of the sample's roll φ,
/// pitch θ and yaw ψ (hydro/attitude.h), which in the planar model is the pitch alone.
struct SystemPose {
  Sample sample;                                                ///< the row it is made from
  Eigen::Isometry3d ship_W = Eigen::Isometry3d::Identity();     ///< ship frame, origin at its CG
  Eigen::Vector3d towpoint_W = Eigen::Vector3d::Zero();         ///< P_s
  Eigen::Isometry3d vehicle_W = Eigen::Isometry3d::Identity();  ///< vehicle frame, origin O_2
  Eigen::Vector3d attach_W = Eigen::Vector3d::Zero();           ///< P_t
  /// The shifting weight: its centre, in the vehicle's attitude.
  Eigen::Isometry3d weight_W = Eigen::Isometry3d::Identity();
  /// The lumped cable's simulated nodes, node 0 at P_t to node N at P_s; empty for the
  /// catenary, whose shape follows from the two ends.
  std::vector<Eigen::Vector3d> cable_nodes_W;
};

/// The part of the picture that follows from the scene alone: wave field, cable properties, the
/// ship's calm-water equilibrium, and a framing of the whole system. Immutable.
class SystemView {
 public:
  /// The view of a scene's model (BuildSystemModel, which throws std::invalid_argument if the
  /// scene cannot be built).
  explicit SystemView(const SceneDef& scene);
  explicit SystemView(std::shared_ptr<const SystemModel> model);

  const SystemModel& model() const { return *model_; }
  const SceneDef& scene() const { return model_->scene; }
  const hydro::Sea& waves() const { return model_->sea; }
  /// The sea in three dimensions (η at any x, y; the short-crested sea of a 6-DOF scene).
  const hydro::DirectionalSea& waves3() const { return model_->sea3; }
  /// Whether the scene runs in six degrees of freedom (simulation.motion: 6dof): the poses then
  /// take the sample's y, roll and yaw, and the sea surface is drawn from waves3().
  bool six_dof() const { return model_->scene.simulation.motion == Motion::kSixDof; }
  double ship_equilibrium_z_m() const { return model_->ship_equilibrium_z_m; }

  /// Absolute poses for a sample. Planar scenes: the ship's CG at x = speed · t (it starts at
  /// x = 0 and surges at the constant scene speed), z = equilibrium + heave, pitched; 6-DOF
  /// scenes: the CG at (ship_x_m, ship_y_m, equilibrium + heave) in the sample's roll, pitch and
  /// yaw. The towing point and the attachment are the body points (ship.towpoint,
  /// vehicle.attach: x_B and z_B, and in 6-DOF their y_B, towpoint_y_B_m and attach_y_B_m); the
  /// vehicle at the towing point plus (vehicle_x_m, vehicle_y_m) and at z = vehicle_z_m; the
  /// weight at body point (−L, 0, weight.z).
  /// `cable_nodes` are the lumped cable's nodes as cable_nodes.csv holds them (x and y relative
  /// to the towing point, z absolute, node 0 at the vehicle; study::CableNodesRelativeToTowpoint),
  /// placed at this pose's towing point. Nodes without their own y (`nodes_have_y` false: a
  /// 6-DOF cable_nodes.csv of an older towsim, which had x and z only) are placed on the vertical
  /// plane through P_s and P_t, at their x along the chord, the plane the catenary hangs in. In
  /// a planar scene every node is at y = 0.
  SystemPose PoseOf(const Sample& s, std::span<const Eigen::Vector3d> cable_nodes,
                    bool nodes_have_y = true) const;
  /// The same with nodes of x and z only (x relative to the towing point, z absolute; no y, so
  /// a 6-DOF pose puts them on the plane through the cable's ends).
  SystemPose PoseOf(const Sample& s, std::span<const Eigen::Vector2d> cable_nodes = {}) const;

  /// The cable from P_s down to P_t: the pose's lumped-cable nodes as they are (N + 1 points,
  /// straight segments between them, as the model has them; n is not used), or else n >= 2
  /// points along the elastic catenary through the two ends (hydro::CatenaryShape), falling
  /// back to the straight chord if the catenary does not converge.
  std::vector<Eigen::Vector3d> CableShape(const SystemPose& pose, int n) const;

  /// The sea's elevation η at (x, y) and time t as the picture draws it: the planar sea's η(x, t)
  /// (long-crested, the same at every y) in a planar scene, the 3-D sea's η(x, y, t) in 6-DOF.
  double Elevation(double x_m, double y_m, double t_s) const;

  /// A box around the whole towed system for this scene, relative to the ship's CG x: from
  /// behind the vehicle at the deepest depth the scene asks for to ahead of the bow (x), and
  /// from below that depth to above the deckhouse (z, absolute).
  Eigen::AlignedBox2d SystemBoxRelativeToShip() const;

 private:
  std::shared_ptr<const SystemModel> model_;
};

/// The camera kinds of `towsim render --camera`.
enum class CameraKind { kSide, kFollow, kOrbit, kTop, kCable };

/// The name of each kind, as `--camera` takes it: side, follow, orbit, top, cable.
const char* CameraName(CameraKind kind);

/// Camera for a pose: side (fixed framing of SystemBoxRelativeToShip, moving with the ship,
/// from starboard, slightly above the water), follow (13 m to starboard of the vehicle), orbit
/// (around the system, one turn per 60 s of simulated time), top (straight down from above the
/// system: +x to the right, +y (port) up in the picture, the whole system's length in view), or
/// cable (from 4 m above the towing point, 3 m behind it along the cable's horizontal direction
/// and 1.5 m to starboard of it, clear of the ship, looking at the vehicle O_2 with a 15° field
/// of view, so the cable runs from the bottom edge to the vehicle at the centre). The side, follow
/// and orbit eyes are placed as in the planar model, offset by the ship's y (6-DOF).
Camera MakeCamera(const SystemView& view, const SystemPose& pose, CameraKind kind, double aspect);

/// Builds the visual scene of one instant: the models at their poses (vehicle hull translucent
/// so the weight shows), the water box around the camera's target with the wave surface at t
/// (the planar profile along x; in 6-DOF a grid of the 3-D sea's η(x, y, t), WaterVolume's
/// grid), the cable (CableShape, 48 points on a catenary), the sky, and `overlay` lines of text
/// at the top left. A camera looking down more steeply than 63° (top) gets a water box that
/// covers its whole view down to the box's floor.
VisualScene BuildVisualScene(const SystemView& view, const SystemModels& models,
                             const SystemPose& pose, const Camera& camera, int width_px,
                             int height_px, const std::vector<std::string>& overlay);

/// The usual overlay: time, depth and target, pitch, weight position; with `six_dof` a fifth
/// line with the vehicle's roll and yaw and the ship's.
std::vector<std::string> StateOverlay(const Sample& s, bool six_dof = false);

}  // namespace towsim::render
