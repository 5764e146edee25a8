// The ship's mean-track autopilot in six degrees of freedom, as a seakeeping frame holds a ship:
// on average on its course (+x) at its speed, while at wave frequencies it moves freely.
#pragma once

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <Eigen/Core>
#include <functional>

#include "towsim/engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "towsim/engine/clock.h"
#include "towsim/engine/impulse_buffer.h"

namespace towsim {

/// The autopilot's settings. The track is the line y = 0 along +x, x_ref(t) = x0 + U t, the
/// heading ψ_ref = 0.
struct TrackAutopilotSettings {
  double speed_mps = 0.0;         ///< U along +x
  double time_constant_s = 60.0;  ///< τ: the loops' closed-loop time constant
  double surge_mass_kg = 0.0;     ///< m + A11, the inertia the surge loop drives
  double sway_mass_kg = 0.0;      ///< m + A22
  double yaw_inertia_kgm2 = 0.0;  ///< I66 + A66
  double start_x_m = 0.0;         ///< x0
  /// The ship's hydrodynamic forces at t = 0 (world x, y and the moment about z): D̂ starts
  /// there, so the run does not start with a transient.
  Eigen::Vector3d initial_disturbance = Eigen::Vector3d::Zero();
};

/// A weak autopilot on surge, sway and yaw, acting at the ship's CG in world axes. Each loop
/// (coordinate e: x − x_ref, y, ψ; inertia M) applies
///   F = −T − D̂ − M (2 ė/τ + e/τ²):
/// - −T: the towing cable's pull (its x and y force and its moment about z at the CG, from
///   `tow`), balanced at once, as a towing ship's propulsion and rudder balance their tow: the
///   ship is not dragged about by what it tows (its heave, roll and pitch still feel the cable);
/// - −D̂: the rest of the ship's forces (hydrodynamics: wave drift, a current's drag) low-passed
///   with τ: D̂ follows D = M ë − F_previous − T_previous (the acceleration over the last step
///   says what else pushed), D̂ ← D̂ + (dt/τ)(D − D̂), starting from the forces at t = 0;
/// - a critically damped PD of time constant τ on the track error.
/// So a wave force at ω ≫ 1/τ moves the ship as if it were free, the loops' reaction staying
/// below 2/(ω τ) of its inertia force (1.9 % at the reference encounter frequency, τ = 60 s),
/// and the mean track error decays with τ. What it costs: a steady force that appears after
/// the start (the waves' added resistance) is learnt over τ, so the ship falls behind by up to
/// D τ²/M and recovers at a speed off by up to about 1 % (measured on the reference scene:
/// 9 m, +1.1 % over 150–400 s); a scene that needs the exact speed imposes it
/// (ship.surge: imposed). Why the cable's pull is balanced at once: the
/// reference ship (3.9 t) meets tension changes of hundreds of newtons as the vehicle changes
/// depth; balanced only through a 60 s loop, each would slow it by ΔT τ/M ≈ 1.5 m/s per
/// 100 N and leave it 100 m behind (measured before this feed-forward). Heave, roll and pitch
/// are not touched.
class TrackAutopilotAction : public btActionInterface {
 public:
  /// The towing cable's pull on the ship now: its world x and y force [N] and its moment about
  /// the world z axis through the CG [N m] (called once per update, after the cable's).
  using TowPull = std::function<Eigen::Vector3d()>;
  TrackAutopilotAction(btRigidBody* ship, const TrackAutopilotSettings& settings,
                       const SimClock* clock, ImpulseBuffer* buffer, TowPull tow);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}
  /// The force (world x, y) and yaw moment of the last update [N, N, N m].
  const Eigen::Vector3d& last_command() const { return command_; }

 private:
  btRigidBody* ship_;
  TrackAutopilotSettings s_;
  const SimClock* clock_;
  ImpulseBuffer* buffer_;
  TowPull tow_;
  Eigen::Vector3d disturbance_;  // D̂: x, y, yaw
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tow_pull_ = Eigen::Vector3d::Zero();   // T at the last update
  Eigen::Vector3d prev_rate_ = Eigen::Vector3d::Zero();  // (v_x, v_y, r) at the last update
  bool has_prev_ = false;
};

}  // namespace towsim
