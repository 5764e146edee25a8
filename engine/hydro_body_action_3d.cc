#include "towsim/engine/hydro_body_action_3d.h"

#include <utility>

namespace towsim {

HydroBodyAction3::HydroBodyAction3(btRigidBody* body, const hydro::StripBody* model,
                                   const hydro::DirectionalSea* sea, const SimClock* clock,
                                   const AddedMassSplit6& split, ImpulseBuffer* buffer)
    : body_(body), model_(model), sea_(sea), clock_(clock), split_(split), buffer_(buffer) {
  buffer_->DeclareGravity(sea->gravity_mps2(), "HydroBodyAction3's sea");
}

void HydroBodyAction3::UseRadiationMemory(RadiationKernels kernels) {
  memory_ = std::make_unique<BodyMemoryTerm>(*model_, std::move(kernels));
}

void HydroBodyAction3::updateAction(btCollisionWorld*, btScalar dt) {
  const hydro::RigidState s = ReadRigidState(*body_, buffer_->frame());
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();  // body axes to world
  if (memory_) {
    last_ = model_->Forces(s, *sea_, clock_->t_s, &column_, memory_->Exchange());
    memory_->Push();
    // The memory wrench, in body axes at this step's attitude, joins the kernel's forces.
    const Eigen::Vector3d f_W = R * memory_->wrench_B().head<3>();
    last_.dynamic_force_W += f_W;
    last_.total.force_W += f_W;
    last_.total.moment_W += R * memory_->wrench_B().tail<3>();
  } else {
    last_ = model_->Forces(s, *sea_, clock_->t_s, &column_);
  }
  hydro::Wrench w = last_.total;
  // The explicit added-mass remainder −R a from this step's acceleration, predicted from the
  // last two: a ≈ 2 a_{n−1} − a_{n−2}. The last step's alone lags by a step, which for a
  // deficit (R < 0, as sway under a heave-sized Bullet mass) is a negative damping |R| ω² dt
  // (235 N s/m in the reference ship's sway at the wave frequency, enough to make it drift);
  // the prediction leaves O((ω dt)²), and its iteration stays stable for every spectral ratio
  // r < 1 of the split (the roots of λ² − 2 r λ + r have |λ| = √r).
  if (has_prev_ && dt > 0) {
    Eigen::Matrix<double, 6, 1> a_B;
    a_B << R.transpose() * (s.velocity_W - prev_.velocity_W) / dt,
        R.transpose() * (s.angular_velocity_W - prev_.angular_velocity_W) / dt;
    const Eigen::Matrix<double, 6, 1> predicted = has_prev_accel_ ? 2.0 * a_B - prev_accel_ : a_B;
    prev_accel_ = a_B;
    has_prev_accel_ = true;
    const Eigen::Matrix<double, 6, 1> f_B = -split_.remainder * predicted;
    w.force_W += R * f_B.head<3>();
    w.moment_W += R * f_B.tail<3>();
  }
  prev_ = s;
  has_prev_ = true;
  applied_ = w;
  buffer_->AddWrench(body_, w, dt);
}

}  // namespace towsim
