#include "towsim/engine/catenary_cable_action.h"

namespace towsim {

CatenaryCableAction::CatenaryCableAction(btRigidBody* top_body, const btVector3& top_B,
                                         btRigidBody* bottom_body, const btVector3& bottom_B,
                                         const hydro::CatenaryParams& params, ImpulseBuffer* buffer)
    : top_(top_body),
      top_B_(top_B),
      bottom_(bottom_body),
      bottom_B_(bottom_B),
      params_(params),
      buffer_(buffer) {}

CatenaryCableAction::CatenaryCableAction(btRigidBody* top_body, const Eigen::Vector2d& top_B,
                                         btRigidBody* bottom_body, const Eigen::Vector2d& bottom_B,
                                         const hydro::CatenaryParams& params, ImpulseBuffer* buffer)
    : CatenaryCableAction(top_body, BodyPoint(top_B), bottom_body, BodyPoint(bottom_B), params,
                          buffer) {}

void CatenaryCableAction::Evaluate() {
  const btVector3 p_top = BodyPointInTowsim(*top_, top_B_, buffer_->frame());
  const btVector3 p_bot = BodyPointInTowsim(*bottom_, bottom_B_, buffer_->frame());
  span_ = {p_top.x() - p_bot.x(), p_top.z() - p_bot.z()};
  last_ = hydro::SolveCatenary3d(params_, {p_bot.x(), p_bot.y(), p_bot.z()},
                                 {p_top.x(), p_top.y(), p_top.z()}, &warm_);
  if (last_.planar.status != hydro::CatenaryStatus::kOk && !failed_) {
    failed_ = true;
    failure_ = std::string("cable solve failed (") + hydro::ToString(last_.planar.status) +
               ") at span x = " + std::to_string(span_.x()) +
               " m, z = " + std::to_string(span_.y()) + " m";
  }
}

void CatenaryCableAction::updateAction(btCollisionWorld*, btScalar dt) {
  Evaluate();
  if (last_.planar.status != hydro::CatenaryStatus::kOk) return;
  const HostFrame& f = buffer_->frame();
  buffer_->AddForceAt(top_, last_.force_on_top_N, BodyPointInTowsim(*top_, top_B_, f), dt);
  buffer_->AddForceAt(bottom_, last_.force_on_bottom_N, BodyPointInTowsim(*bottom_, bottom_B_, f),
                      dt);
}

}  // namespace towsim
