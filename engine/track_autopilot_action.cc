#include "towsim/engine/track_autopilot_action.h"

#include <utility>

#include "towsim/engine/host_frame.h"
#include "towsim/hydro/attitude.h"

namespace towsim {

TrackAutopilotAction::TrackAutopilotAction(btRigidBody* ship,
                                           const TrackAutopilotSettings& settings,
                                           const SimClock* clock, ImpulseBuffer* buffer,
                                           TowPull tow)
    : ship_(ship),
      s_(settings),
      clock_(clock),
      buffer_(buffer),
      tow_(std::move(tow)),
      disturbance_(settings.initial_disturbance) {}

void TrackAutopilotAction::updateAction(btCollisionWorld*, btScalar dt) {
  const hydro::RigidState st = ReadRigidState(*ship_, buffer_->frame());
  const double yaw = hydro::EulerFromOrientation(st.orientation).yaw_rad;
  const Eigen::Vector3d rate(st.velocity_W.x(), st.velocity_W.y(), st.angular_velocity_W.z());
  const Eigen::Vector3d inertia(s_.surge_mass_kg, s_.sway_mass_kg, s_.yaw_inertia_kgm2);
  if (has_prev_ && dt > 0) {
    // What else pushed over the last step: M ë − F_previous − T_previous.
    const Eigen::Vector3d pushed =
        inertia.cwiseProduct((rate - prev_rate_) / dt) - command_ - tow_pull_;
    disturbance_ += (dt / s_.time_constant_s) * (pushed - disturbance_);
  }
  const double tau = s_.time_constant_s;
  const Eigen::Vector3d error(st.position_W.x() - (s_.start_x_m + s_.speed_mps * clock_->t_s),
                              st.position_W.y(), yaw);
  const Eigen::Vector3d error_rate(rate.x() - s_.speed_mps, rate.y(), rate.z());
  tow_pull_ = tow_();
  command_ = -tow_pull_ - disturbance_ -
             inertia.cwiseProduct(2.0 * error_rate / tau + error / (tau * tau));
  prev_rate_ = rate;
  has_prev_ = true;
  hydro::Wrench w;
  w.force_W = {command_.x(), command_.y(), 0.0};
  w.moment_W = {0.0, 0.0, command_.z()};
  buffer_->AddWrench(ship_, w, dt);
}

}  // namespace towsim
