#include "towsim/engine/hydro_body_action.h"

#include <stdexcept>
#include <utility>

namespace towsim {

HydroBodyAction::HydroBodyAction(btRigidBody* body, const hydro::StripBody* model,
                                 const hydro::RegularWave* waves, const SimClock* clock,
                                 const AddedMassSplit& split, ImpulseBuffer* buffer)
    : body_(body), model_(model), waves_(waves), clock_(clock), split_(split), buffer_(buffer) {
  buffer_->DeclareGravity(waves->gravity_mps2(), "HydroBodyAction's waves");
}

HydroBodyAction::HydroBodyAction(btRigidBody* body, const hydro::StripBody* model,
                                 const hydro::Sea* sea, const SimClock* clock,
                                 const AddedMassSplit& split, ImpulseBuffer* buffer)
    : body_(body), model_(model), sea_(sea), clock_(clock), split_(split), buffer_(buffer) {
  buffer_->DeclareGravity(sea->gravity_mps2(), "HydroBodyAction's sea");
}

void HydroBodyAction::UseRadiationMemory(RadiationKernels kernels) {
  if (!sea_) throw std::invalid_argument("radiation memory needs the Sea constructor");
  if (kernels.has_sway_roll()) {
    throw std::invalid_argument("radiation memory: the planar action has no sway or roll");
  }
  memory_ = std::make_unique<BodyMemoryTerm>(*model_, std::move(kernels));
}

void HydroBodyAction::updateAction(btCollisionWorld*, btScalar dt) {
  const hydro::PlanarState s = ReadPlanarState(*body_, buffer_->frame());
  if (memory_) {
    last_ = model_->Forces(s, *sea_, clock_->t_s, memory_->Exchange());
    memory_->Push();
    // The memory wrench (heave along z_B and its moment; y_B right-handed is nose down) joins
    // the kernel's forces.
    const Eigen::Matrix<double, 6, 1>& m = memory_->wrench_B();
    const Eigen::Vector2d f_W = hydro::BodyToWorld(s.pitch_rad, Eigen::Vector2d(m(0), m(2)));
    last_.dynamic_force_W += f_W;
    last_.total.force_W += f_W;
    last_.total.moment_Nm -= m(4);
  } else {
    last_ = sea_ ? model_->Forces(s, *sea_, clock_->t_s) : model_->Forces(s, *waves_, clock_->t_s);
  }
  Eigen::Vector2d force = last_.total.force_W;
  double moment = last_.total.moment_Nm;
  // Explicit added-mass remainder from the acceleration over the last step.
  if (has_prev_ && dt > 0) {
    const Eigen::Vector2d a_W = (s.velocity_W - prev_.velocity_W) / dt;
    const double qdot = (s.pitch_rate_radps - prev_.pitch_rate_radps) / dt;
    const Eigen::Vector2d a_B = hydro::WorldToBody(s.pitch_rad, a_W);
    const Eigen::Vector2d f_B(-split_.surge_remainder_kg * a_B.x(),
                              -split_.heave_remainder_kg * a_B.y() - split_.coupling_kgm * qdot);
    force += hydro::BodyToWorld(s.pitch_rad, f_B);
    moment += -split_.coupling_kgm * a_B.y();
  }
  prev_ = s;
  has_prev_ = true;
  buffer_->AddWrench(body_, force, moment, dt);
}

}  // namespace towsim
