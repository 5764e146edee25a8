#include "towsim/engine/gravity_action.h"

namespace towsim {

void GravityAction::updateAction(btCollisionWorld*, btScalar dt) {
  buffer_->AddWrench(body_, {0.0, -mass_ * g_}, 0.0, dt);
}

}  // namespace towsim
