// Fills the visual scene from the simulation's state: poses of the ship, vehicle and weight in
// world coordinates (the Sample row has no absolute x; it follows from the ship's constant
// speed), the wave surface, the cable (the lumped cable's simulated nodes, or the catenary's
// shape), the cameras and the overlay. No GL.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "towsim/hydro/catenary.h"
#include "towsim/hydro/sea.h"
#include "towsim/render/models.h"
#include "towsim/render/visual_scene.h"
#include "towsim/scene/scene.h"
#include "towsim/sim/model.h"
#include "towsim/sim/sample.h"

namespace towsim::render {

/// Where the bodies are at one instant (world x–z plane; pitch nose up).
struct SystemPose {
  Sample sample;                                     ///< the row it is made from
  Eigen::Vector2d ship_W = Eigen::Vector2d::Zero();  ///< ship CG
  double ship_pitch_rad = 0.0;
  Eigen::Vector2d towpoint_W = Eigen::Vector2d::Zero();  ///< P_s
  Eigen::Vector2d vehicle_W = Eigen::Vector2d::Zero();   ///< O_2
  double vehicle_pitch_rad = 0.0;
  Eigen::Vector2d attach_W = Eigen::Vector2d::Zero();  ///< P_t
  Eigen::Vector2d weight_W = Eigen::Vector2d::Zero();  ///< centre of the shifting weight
  /// The lumped cable's simulated nodes, node 0 at P_t to node N at P_s; empty for the
  /// catenary, whose shape follows from the two ends.
  std::vector<Eigen::Vector2d> cable_nodes_W;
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
  double ship_equilibrium_z_m() const { return model_->ship_equilibrium_z_m; }

  /// Absolute poses for a sample: the ship's CG at x = speed · t (it starts at x = 0 and surges
  /// at the constant scene speed), z = equilibrium + heave; the vehicle at the towing point's x
  /// plus vehicle_x_m; the weight at body point (−L, weight.z). `cable_nodes` are the lumped
  /// cable's nodes as cable_nodes.csv holds them (x relative to the towing point, z absolute,
  /// node 0 at the vehicle; study::CableNodesRelativeToTowpoint), placed at this pose's towing
  /// point x; empty for the catenary.
  SystemPose PoseOf(const Sample& s, std::span<const Eigen::Vector2d> cable_nodes = {}) const;

  /// The cable from P_s down to P_t: the pose's lumped-cable nodes as they are (N + 1 points,
  /// straight segments between them, as the model has them; n is not used), or else n >= 2
  /// points along the elastic catenary through the two ends (hydro::CatenaryShape), falling
  /// back to the straight chord if the catenary does not converge.
  std::vector<Eigen::Vector3d> CableShape(const SystemPose& pose, int n) const;

  /// A box around the whole towed system for this scene, relative to the ship's CG x: from
  /// behind the vehicle at the deepest depth the scene asks for to ahead of the bow (x), and
  /// from below that depth to above the deckhouse (z, absolute).
  Eigen::AlignedBox2d SystemBoxRelativeToShip() const;

 private:
  std::shared_ptr<const SystemModel> model_;
};

/// The camera kinds of `towsim render --camera`.
enum class CameraKind { kSide, kFollow, kOrbit };

/// Camera for a pose: side (fixed framing of SystemBoxRelativeToShip, moving with the ship,
/// from starboard, slightly above the water), follow (13 m to starboard of the vehicle), or
/// orbit (around
/// the system, one turn per 60 s of simulated time).
Camera MakeCamera(const SystemView& view, const SystemPose& pose, CameraKind kind, double aspect);

/// Builds the visual scene of one instant: the models at their poses (vehicle hull translucent
/// so the weight shows), the water box around the camera's target with the wave profile at t,
/// the cable (CableShape, 48 points on a catenary), the sky, and `overlay` lines of text at the top
/// left.
VisualScene BuildVisualScene(const SystemView& view, const SystemModels& models,
                             const SystemPose& pose, const Camera& camera, int width_px,
                             int height_px, const std::vector<std::string>& overlay);

/// The usual overlay: time, depth and target, pitch, weight position.
std::vector<std::string> StateOverlay(const Sample& s);

}  // namespace towsim::render
