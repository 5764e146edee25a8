#include "towsim/engine/track_autopilot_action.h"

#include <cmath>
#include <utility>

#include "towsim/engine/host_frame.h"
#include "towsim/hydro/attitude.h"
#include "towsim/hydro/directional_sea.h"

namespace towsim {
namespace {

// L(t) = L_calm + r(t)² (L_waves − L_calm).
Eigen::Vector3d LoadAt(const TrackAutopilotSettings& s, double t_s) {
  const double r = hydro::DirectionalSea::RampFactor(t_s, s.wave_ramp_s);
  return s.calm_load + (r * r) * (s.wave_mean_load - s.calm_load);
}

}  // namespace

TrackAutopilotAction::TrackAutopilotAction(btRigidBody* ship,
                                           const TrackAutopilotSettings& settings,
                                           const SimClock* clock, ImpulseBuffer* buffer,
                                           TowPull tow)
    : ship_(ship),
      s_(settings),
      clock_(clock),
      buffer_(buffer),
      tow_(std::move(tow)),
      disturbance_(settings.initial_disturbance - settings.calm_load) {}

void TrackAutopilotAction::updateAction(btCollisionWorld*, btScalar dt) {
  const hydro::RigidState st = ReadRigidState(*ship_, buffer_->frame());
  const double yaw = hydro::EulerFromOrientation(st.orientation).yaw_rad;
  const Eigen::Vector3d rate(st.velocity_W.x(), st.velocity_W.y(), st.angular_velocity_W.z());
  const Eigen::Vector3d inertia(s_.surge_mass_kg, s_.sway_mass_kg, s_.yaw_inertia_kgm2);
  if (has_prev_ && dt > 0) {
    // What else pushed over the last step: M ë − F_previous − T_previous.
    const Eigen::Vector3d pushed =
        inertia.cwiseProduct((rate - prev_rate_) / dt) - command_ - tow_pull_ - load_;
    disturbance_ += (dt / s_.time_constant_s) * (pushed - disturbance_);
  }
  const double tau = s_.time_constant_s;
  // The track loops' errors, x − x_ref and y, and their rates.
  const Eigen::Vector2d error(st.position_W.x() - (s_.start_x_m + s_.speed_mps * clock_->t_s),
                              st.position_W.y());
  const Eigen::Vector2d error_rate(rate.x() - s_.speed_mps, rate.y());
  // The wave filter, by semi-implicit Euler (ω_f dt = 0.006 at the reference's dt and τ_ψ), on
  // the heading unwrapped about the filtered one.
  const double tau_psi = s_.heading_time_constant_s;
  const double wf = kHeadingFilterRatio / tau_psi;
  if (dt > 0) {
    const double psi = heading_f_ + std::remainder(yaw - heading_f_, 2.0 * hydro::kPi);
    heading_rate_f_ += dt * (wf * wf * (psi - heading_f_) - 2.0 * wf * heading_rate_f_);
    heading_f_ += dt * heading_rate_f_;
  }
  tow_pull_ = tow_();
  load_ = LoadAt(s_, clock_->t_s);
  // The track loops' critically damped PD of τ, and the heading loop's PID of τ_ψ on the
  // filtered heading.
  const Eigen::Vector2d track =
      inertia.head<2>().cwiseProduct(2.0 * error_rate / tau + error / (tau * tau));
  const double heading_error = std::remainder(heading_f_, 2.0 * hydro::kPi);  // ψ_ref = 0
  if (dt > 0) heading_integral_ += dt * heading_error;
  const double heading = inertia.z() / (tau_psi * tau_psi) *
                         (2.0 * tau_psi * heading_rate_f_ + heading_error +
                          heading_integral_ / (kHeadingIntegralRatio * tau_psi));
  command_ = -BalancedPull(tow_pull_, dt) - load_ - disturbance_ -
             Eigen::Vector3d(track.x(), track.y(), heading);
  prev_rate_ = rate;
  has_prev_ = true;
  hydro::Wrench w;
  w.force_W = {command_.x(), command_.y(), 0.0};
  w.moment_W = {0.0, 0.0, command_.z()};
  buffer_->AddWrench(ship_, w, dt);
}

Eigen::Vector3d TrackAutopilotAction::BalancedPull(const Eigen::Vector3d& pull, double dt) {
  const double wc = s_.encounter_frequency_radps / kPullFilterRatio;
  if (!(wc * s_.time_constant_s >= kMinimumPullFilterRatio)) return pull;
  if (!pull_filter_primed_) {
    pull_f_ = pull;  // at rest on the first pull
    pull_filter_primed_ = true;
  }
  // x'' + 2 ζ ω_c x' + ω_c² x = ω_c² T by semi-implicit Euler (ω_c dt = 0.003 at the
  // reference's), and H T = x + (2 ζ / ω_c) x'.
  if (dt > 0) {
    pull_rate_f_ +=
        dt * (wc * wc * (pull - pull_f_) - 2.0 * kPullFilterDamping * wc * pull_rate_f_);
    pull_f_ += dt * pull_rate_f_;
  }
  const Eigen::Vector3d wave_part = pull - pull_f_ - (2.0 * kPullFilterDamping / wc) * pull_rate_f_;
  return pull - PullRelease(clock_->t_s, s_.wave_ramp_s) * wave_part;
}

double TrackAutopilotAction::PullRelease(double t_s, double wave_ramp_s) {
  if (t_s < wave_ramp_s) return 0.0;
  return hydro::DirectionalSea::RampFactor(t_s - wave_ramp_s, wave_ramp_s);
}

}  // namespace towsim
