#include "towsim/engine/host_frame.h"

#include <cmath>
#include <stdexcept>

namespace towsim {

HostFrame HostFrame::YUp() {
  return HostFrame(btMatrix3x3(1, 0, 0,    // towsim x = host x
                               0, 0, -1,   // towsim y = −host z
                               0, 1, 0));  // towsim z = host y
}

HostFrame::HostFrame(const btMatrix3x3& host_to_towsim) : r_(host_to_towsim), identity_(false) {
  const btMatrix3x3 should_be_identity = r_.transposeTimes(r_);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (std::abs(should_be_identity[i][j] - (i == j ? 1.0 : 0.0)) > 1e-6 ||
          !(r_.determinant() > 0)) {
        throw std::invalid_argument("HostFrame: host_to_towsim must be a rotation");
      }
    }
  }
}

HostFrame HostFrame::FromAxes(const btVector3& forward, const btVector3& up) {
  btMatrix3x3 r;
  r[0] = forward;
  r[1] = up.cross(forward);
  r[2] = up;
  return HostFrame(r);
}

btVector3 HostFrame::Factor(const btVector3& factor_towsim) const {
  if (identity_) return factor_towsim;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double a = std::abs(r_[i][j]);
      if (a > 1e-12 && std::abs(a - 1.0) > 1e-12) {
        throw std::invalid_argument(
            "HostFrame::Factor: the frame's axes are not the host's axes up to order and sign");
      }
    }
  }
  return ToHost(factor_towsim).absolute();
}

hydro::PlanarState ReadPlanarState(const btRigidBody& body, const HostFrame& frame) {
  const btTransform& tf = body.getCenterOfMassTransform();
  // The body's forward axis and its state in towsim's world.
  const btVector3 x_axis = frame.ToTowsim(BodyForwardInHost(body, frame));
  const btVector3 origin = frame.ToTowsim(tf.getOrigin());
  const btVector3 v = frame.ToTowsim(body.getLinearVelocity());
  const btVector3 w = frame.ToTowsim(body.getAngularVelocity());
  hydro::PlanarState s;
  s.position_W = {origin.x(), origin.z()};
  s.pitch_rad = std::atan2(x_axis.z(), x_axis.x());
  s.velocity_W = {v.x(), v.z()};
  // Nose up is a negative rotation about +y.
  s.pitch_rate_radps = -w.y();
  return s;
}

hydro::RigidState ReadRigidState(const btRigidBody& body, const HostFrame& frame) {
  const btTransform& tf = body.getCenterOfMassTransform();
  const auto v3 = [](const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
  // towsim's body frame in towsim's world: R Q Rᵀ, column by column R Q Rᵀ e_i.
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    const btVector3 e(i == 0, i == 1, i == 2);
    R.col(i) = v3(frame.ToTowsim(tf.getBasis() * frame.ToHost(e)));
  }
  hydro::RigidState s;
  s.position_W = v3(frame.ToTowsim(tf.getOrigin()));
  s.orientation = Eigen::Quaterniond(R).normalized();
  s.velocity_W = v3(frame.ToTowsim(body.getLinearVelocity()));
  s.angular_velocity_W = v3(frame.ToTowsim(body.getAngularVelocity()));
  return s;
}

btVector3 BodyForwardInHost(const btRigidBody& body, const HostFrame& frame) {
  const btMatrix3x3& basis = body.getCenterOfMassTransform().getBasis();
  // The host body's local forward axis is the host's forward axis (for an x-forward host, the
  // local x column exactly).
  return frame.identity() ? basis.getColumn(0) : basis * frame.ToHost(btVector3(1, 0, 0));
}

btVector3 BodyPointInHost(const btRigidBody& body, const btVector3& p_B, const HostFrame& frame) {
  // p_B is a point of towsim's body frame; the host's body frame has it at ToHost(p_B).
  return body.getCenterOfMassTransform() * frame.ToHost(p_B);
}

btVector3 BodyPointInHost(const btRigidBody& body, const Eigen::Vector2d& p_B,
                          const HostFrame& frame) {
  return BodyPointInHost(body, BodyPoint(p_B), frame);
}

btVector3 BodyPointInTowsim(const btRigidBody& body, const btVector3& p_B, const HostFrame& frame) {
  return frame.ToTowsim(BodyPointInHost(body, p_B, frame));
}

btVector3 BodyPointInTowsim(const btRigidBody& body, const Eigen::Vector2d& p_B,
                            const HostFrame& frame) {
  return BodyPointInTowsim(body, BodyPoint(p_B), frame);
}

}  // namespace towsim
