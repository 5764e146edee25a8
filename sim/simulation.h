// The towed system's world: ship, vehicle and shifting weight as constrained Bullet rigid bodies
// with towsim's hydro, cable and controller adapters, built from a SystemModel (sim/model.h)
// and stepped at the scene's fixed time step. It holds only what changes while stepping; the
// model is shared and const. Bullet stays behind a pimpl so this header is cheap to include.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>

#include "towsim/scene/scene.h"
#include "towsim/sim/model.h"
#include "towsim/sim/sample.h"

namespace towsim {

/// Why a step stopped, each with the setting to change (Simulation::FailureMessage says it in
/// words, with the numbers).
enum class StepFailure {
  kNone,
  kCableSolve,      ///< the catenary found no shape for the span: reduce simulation.dt
  kCableNonFinite,  ///< the lumped cable's state became non-finite: reduce simulation.dt
  kDriveStep,       ///< Bullet stepped by another length than the weight drive's fixed step
  kBodyNonFinite,   ///< a body's state became non-finite: reduce simulation.dt
  kBodyLeftDomain,  ///< a body went farther than 10 km from the surface: reduce simulation.dt
  kBodyTooFast,     ///< a body moved faster than 100 m/s: reduce simulation.dt
};

/// What a step reports: nothing is allocated or formatted while stepping.
struct StepStatus {
  StepFailure failure = StepFailure::kNone;
  const char* body = "";  ///< "ship", "vehicle" or "weight" for the kBody* failures
  double t_s = 0.0;       ///< when it happened
  bool ok() const { return failure == StepFailure::kNone; }
};

/// The system's bodies.
enum class Body { kShip, kVehicle, kWeight };

/// A body's state in towsim's world frame (hydro/frames.h: z up, x the towing direction).
struct BodyState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< centre of mass (the frame origin)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   ///< body to world
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();            ///< of the centre of mass
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  ///< world axes
};

/// The cable's forces on its two ends [N], world axes.
struct CableEndForces {
  Eigen::Vector3d on_ship_N = Eigen::Vector3d::Zero();     ///< at the towing point P_s
  Eigen::Vector3d on_vehicle_N = Eigen::Vector3d::Zero();  ///< at the attachment P_t
};

class Simulation {
 public:
  /// Builds the world of a model; the model is shared (and may be shared with other worlds).
  explicit Simulation(std::shared_ptr<const SystemModel> model);
  /// Builds the model of `scene` (BuildSystemModel, which throws std::invalid_argument naming
  /// the scene key) and its world. Throws std::invalid_argument also for what only a world can
  /// check (a lumped cable that would need too many sub-steps).
  explicit Simulation(const SceneDef& scene);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one fixed step. Returns a failed status (and stays failed) if the cable fails or
  /// a body state becomes non-finite or runs away.
  StepStatus Step();
  /// What a failed status means and which setting to change, with the numbers (the cable's
  /// span at the failure, the period the step must resolve).
  std::string FailureMessage(const StepStatus& status) const;
  /// Current outputs.
  Sample CurrentSample() const;
  double time_s() const;
  /// The lumped cable's current nodes (cable.model: lumped), world x–z, node 0 at the vehicle's
  /// attachment P_t to node N = cable.segments at the towing point P_s (both ends exactly the
  /// attachment points of CurrentSample's instant); empty with the catenary, which has no
  /// nodes. Valid until the next Step.
  std::span<const Eigen::Vector2d> LumpedCableNodes_W() const;
  /// The same nodes in 3-D (world x, y, z; y is 0 in the planar model), as the cable has them.
  /// Valid until the next Step.
  std::span<const Eigen::Vector3d> LumpedCableNodes3_W() const;
  /// A body's pose and velocities now.
  BodyState StateOf(Body body) const;
  /// Adds a velocity change to a body before the next step, for disturbance and stability
  /// studies: Δv [m/s] to its centre of mass and Δω [rad/s] to its angular velocity, world
  /// axes. A kick of the vehicle moves the weight on its slider with it (Δv + Δω × r, r from
  /// the vehicle's origin to the weight's). The hydrodynamics see it as the acceleration Δv/dt
  /// over one step, so the added mass takes its share of the kick as it would of a blow.
  void Kick(Body body, const Eigen::Vector3d& dv_mps, const Eigen::Vector3d& dw_radps);
  /// The cable's end forces of the last step (at t = 0: those the first step starts with).
  CableEndForces CableForces() const;
  /// controller.mode external: the weight speed [m/s, positive aft] to command from the next
  /// control period on; the drive limits it as it limits the PID (speed, travel, soft limit) and
  /// the servo delays it, applies its dead band and acceleration limit. The weight is held at
  /// L = 0 until the schedule's first target, as with the PID. Throws std::logic_error in PID
  /// mode.
  void SetWeightCommand(double mps);
  const SystemModel& model() const;
  const SceneDef& scene() const { return model().scene; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace towsim
