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
  double time_constant_s = 60.0;  ///< τ: the track loops' time constant and the estimate's
  /// τ_ψ: the heading loop's time constant, on the wave-filtered heading (kHeadingFilterRatio).
  double heading_time_constant_s = 6.0;
  double surge_mass_kg = 0.0;     ///< m + A11, the inertia the surge loop drives
  double sway_mass_kg = 0.0;      ///< m + A22
  double yaw_inertia_kgm2 = 0.0;  ///< I66 + A66
  double start_x_m = 0.0;         ///< x0
  /// The ship's steady hydrodynamic forces at t = 0 (world x, y and the moment about z), those
  /// of its start pose in calm water (with the current): D̂ starts at their difference from
  /// calm_load, what the track's load misses, so the run does not start with a transient and
  /// the waves' mean load is fed forward from the start. (Started from the forces in the waves,
  /// less the load, the feed-forward and the estimate summed to that t = 0 snapshot whatever
  /// the load, which then had no effect in seas that are not ramped in.)
  Eigen::Vector3d initial_disturbance = Eigen::Vector3d::Zero();
  /// The ship's load on its nominal track in calm water and its mean in the waves (world x, y
  /// and the moment about z; sim's SystemModel::ship_calm_load, ship_wave_mean_load), fed
  /// forward as L_calm + r(t)² (L_waves − L_calm), r the sea's ramp of `wave_ramp_s` seconds
  /// (a mean drift goes with the square of the wave amplitude). D̂ then learns only the rest.
  Eigen::Vector3d calm_load = Eigen::Vector3d::Zero();
  Eigen::Vector3d wave_mean_load = Eigen::Vector3d::Zero();
  double wave_ramp_s = 0.0;
  /// The encounter frequency ω_e of the sea's waves (its peak's) [rad/s]: the cable's pull is
  /// balanced through the wave filter H of ω_c = ω_e/kPullFilterRatio, so that its
  /// wave-frequency part surges and sways the ship. 0 (calm water), or ω_c below
  /// kMinimumPullFilterRatio/τ: the pull is balanced at once.
  double encounter_frequency_radps = 0.0;
};

/// A weak autopilot on surge, sway and yaw, acting at the ship's CG in world axes. Each loop
/// (coordinate e: x − x_ref, y, ψ; inertia M) applies
///   F = −[H + (1 − ρ(t)) (1 − H)] T − L − D̂ − M (2 ė/τ + e/τ²)
/// (the heading loop with τ_ψ, on the filtered heading; below):
/// - the towing cable's pull T (its x and y force and its moment about z at the CG, from
///   `tow`) through a wave filter H, as a towing ship's propulsion and rudder balance their tow
///   but not its wave-frequency part, which surges, sways and yaws the ship; ρ(t) =
///   PullRelease releases that part after the waves' ramp (below);
/// - −L: the ship's load on its nominal track, worked out before the run (the calm water's,
///   a current's drag, the waves' mean yaw moment on the hull held on the track, and in head
///   and following long-crested seas the mean surge force on the ship moving in them, its added
///   resistance, in an irregular sea the sum of its components'), as a dynamic positioning
///   system feeds forward the mean wave drift;
/// - −D̂: the rest of the ship's forces (the drift that its motions add, what the track's load
///   misses) low-passed with τ: D̂ follows D = M ë − F_previous − T_previous − L_previous,
///   F the command (the acceleration over the last step says what else pushed),
///   D̂ ← D̂ + (dt/τ)(D − D̂), starting from the calm-water forces at t = 0 less L_calm;
/// - a critically damped PD of time constant τ on the track error.
/// So a wave force at ω ≫ 1/τ moves the ship as if it were free, the loops' reaction staying
/// below 2/(ω τ) of its inertia force (1.9 % at the reference encounter frequency, τ = 60 s),
/// and the mean track error decays with τ. What it costs: a steady force that appears after
/// the start and is not fed forward is learnt over τ, so the ship falls behind by up to
/// D τ²/M and recovers at a speed off by up to about 1 %. The waves' added resistance in head
/// and following seas is fed forward (the load's surge part, measured on the moving ship
/// before the run: sim/model.cc), which took the reference ship's largest track error from
/// 9.3 m to 2.6 m; the waves' ramp (sim's waves.ramp_time: auto with the surge free) took it
/// to 0.85 m (1.0 m with the wave pull left to the ship, below), as the ship started at U in full
/// waves would carry its wave-frequency surge's velocity at t = 0 as a mean; off the course the
/// estimate learns it. A scene that needs the exact speed imposes it (ship.surge: imposed). Why the
/// cable's pull is balanced by a feed-forward at all: the reference ship (3.9 t) meets tension
/// changes of hundreds of newtons as the vehicle changes depth; balanced only through a 60 s loop,
/// each would slow it by ΔT τ/M ≈ 1.5 m/s per 100 N and leave it 100 m behind (measured before this
/// feed-forward).
///
/// The wave filter: H(s) = (ω_c² + 2 ζ ω_c s)/(s² + 2 ζ ω_c s + ω_c²), ω_c = ω_e/6, ζ = 0.5, so
/// what the ship feels of the pull is (1 − H) T, a second-order high-pass,
/// s²/(s² + 2 ζ ω_c s + ω_c²): at the encounter frequency 1.014 of the pull with a lead of 9.7°
/// (the wave pull then surges the reference ship by ±0.05 m/s against its ±0.22 m/s from the
/// waves), while a slow change of the pull leaves no lasting push (1 − H has a double zero at
/// s = 0: a step ΔT moves the ship by at most 1.16 ΔT/(M ω_c²), 0.35 m for 100 N, measured 0.28 m,
/// and the loops bring it back). A low-pass H (tried: 0.5 rad/s) let every tension step slow the
/// ship for its lag (ΔT · 2/ω_c of impulse) and left it 15 m off its track; a notch at ω_e (tried,
/// ζ = 0.5) did the same for its lag of 2 ζ/ω_e = 0.57 s, 2.9 m and 0.59 % fast through stage I.
/// The wave part is released after the waves' ramp, over another ramp's length (PullRelease), so
/// that the tow's start transient, as the vehicle settles while the waves come in, is balanced
/// (released with the waves, it ran the reference ship 1 m ahead and left it 0.45 % slow through
/// the free stage). Without waves (ω_e = 0), or where ω_c τ < 10 (a following sea's low
/// encounter frequency: 0.86 rad/s for the reference wave, ω_c τ = 8.6), the pull is balanced at
/// once. Heave, roll and pitch are not touched.
///
/// The heading loop is faster, τ_ψ (6 s by default), and has an integral, because a 60 s loop
/// cannot hold a hull without directional stability: the waves' mean yaw moment on the
/// reference box grows with the heading by 66 N m/rad in beam seas (destabilising; the 3-D
/// kernel averaged over 300 s on the fixed track), against I/τ² = 5.4 N m/rad at τ = 60 s, so
/// the ship turned until the mean moment changed sign, 38° off with the waves at 135°. It is
/// a PID, as a ship's autopilot is, on the heading seen through a wave filter:
///   N = −(I/τ_ψ²) (2 τ_ψ ψ̇_f + ψ_f + ∫ψ_f dt / T_i),  T_i = 4 τ_ψ,
/// ψ_f the heading through a critically damped second-order low-pass of ω_f = 6/τ_ψ, so that
/// the rudder does not chase the wave-frequency yaw. Its stiffness I/τ_ψ² (544 N m/rad for the
/// reference ship) is eight times that wave yaw stiffness; the phase margin is 40°. What it
/// costs: at wave frequencies the loop, past its crossover, adds to the yaw amplitude
/// |1/(1 + C F/(I s²))| − 1: 5.0 % at the reference's encounter frequency with the waves at
/// 135° (1.63 rad/s), 9.7 % abeam (1.31 rad/s), less in shorter waves (tests/engine/
/// track_autopilot_test.cc measures both).
class TrackAutopilotAction : public btActionInterface {
 public:
  /// The towing cable's pull on the ship now: its world x and y force [N] and its moment about
  /// the world z axis through the CG [N m] (called once per update, after the cable's).
  using TowPull = std::function<Eigen::Vector3d()>;
  /// ω_f τ_ψ of the heading's wave filter.
  static constexpr double kHeadingFilterRatio = 6.0;
  /// T_i / τ_ψ of the heading loop's integral.
  static constexpr double kHeadingIntegralRatio = 4.0;
  /// ω_e/ω_c of the pull's wave filter.
  static constexpr double kPullFilterRatio = 6.0;
  /// ζ of the pull's wave filter.
  static constexpr double kPullFilterDamping = 0.5;
  /// The pull's wave filter is used only where ω_c τ reaches this: a step ΔT of the pull moves
  /// the ship by up to 1.163 ΔT/(M ω_c²) = 1.163 (ΔT τ²/M)/(ω_c τ)², under 1.1 m per 100 N
  /// for the reference ship at 10, and the track loops (1/τ) stay well below ω_c.
  static constexpr double kMinimumPullFilterRatio = 10.0;
  TrackAutopilotAction(btRigidBody* ship, const TrackAutopilotSettings& settings,
                       const SimClock* clock, ImpulseBuffer* buffer, TowPull tow);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}
  /// The share of the pull's wave part left to the ship at t: 0 until the waves' ramp of
  /// `wave_ramp_s` is over, then rising over as long again as the ramp does (1 without a ramp).
  static double PullRelease(double t_s, double wave_ramp_s);
  /// The force (world x, y) and yaw moment of the last update [N, N, N m].
  const Eigen::Vector3d& last_command() const { return command_; }

 private:
  // The pull the command balances: the cable's through the wave filter (or all of it).
  Eigen::Vector3d BalancedPull(const Eigen::Vector3d& pull, double dt);

  btRigidBody* ship_;
  TrackAutopilotSettings s_;
  const SimClock* clock_;
  ImpulseBuffer* buffer_;
  TowPull tow_;
  Eigen::Vector3d disturbance_;  // D̂: x, y, yaw
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d tow_pull_ = Eigen::Vector3d::Zero();   // T at the last update
  Eigen::Vector3d prev_rate_ = Eigen::Vector3d::Zero();  // (v_x, v_y, r) at the last update
  Eigen::Vector3d load_ = Eigen::Vector3d::Zero();       // L at the last update
  // The pull's wave filter: its low-pass state and that state's rate.
  Eigen::Vector3d pull_f_ = Eigen::Vector3d::Zero(), pull_rate_f_ = Eigen::Vector3d::Zero();
  bool pull_filter_primed_ = false;
  bool has_prev_ = false;
  double heading_f_ = 0.0, heading_rate_f_ = 0.0;  // the wave-filtered ψ and its rate
  double heading_integral_ = 0.0;                  // ∫ ψ_f dt
};

}  // namespace towsim
