#include "towsim/engine/lumped_cable_action.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/hydro/catenary.h"
#include "towsim/hydro/frames.h"

namespace towsim {
namespace {

// More segment updates than this per world step would make a run crawl: refused up front.
constexpr double kMaxSegmentUpdatesPerStep = 1e7;

Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
// The x and z of a world vector: what ImpulseBuffer::AddForceAt takes.
Eigen::Vector2d Planar(const Eigen::Vector3d& v) { return {v.x(), v.z()}; }

// The cable of p, or std::invalid_argument with Create's message prefixed by the scene section.
hydro::LumpedCable CreateCable(const hydro::LumpedCableParams& p) {
  try {
    return hydro::LumpedCable::Create(p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("cable: ") + e.what());
  }
}

// Velocity in towsim's world (x, y, z) of a body's point at p_W (towsim's world), the body in
// the host's world of `frame`.
Eigen::Vector3d PointVelocity(const btRigidBody& body, const btVector3& p_W,
                              const HostFrame& frame) {
  const btVector3 r_host = frame.ToHost(p_W) - body.getCenterOfMassPosition();
  return ToEigen(frame.ToTowsim(body.getVelocityInLocalPoint(r_host)));
}

}  // namespace

Eigen::Vector3d LumpedCableAction::WaveWater::VelocityAt(const Eigen::Vector3d& p_W,
                                                         double t_s) const {
  if (sea3) return sea3->Velocity(p_W.x(), p_W.y(), p_W.z(), t_s);
  const Eigen::Vector2d v = waves->Velocity(p_W.x(), p_W.z(), t_s);
  return {v.x(), 0.0, v.y()};
}

LumpedCableAction::LumpedCableAction(btRigidBody* top_body, const Eigen::Vector2d& top_B,
                                     btRigidBody* bottom_body, const Eigen::Vector2d& bottom_B,
                                     const hydro::LumpedCableParams& params,
                                     const hydro::Sea* waves, const SimClock* clock, double dt_s,
                                     ImpulseBuffer* buffer, const hydro::DirectionalSea* sea3)
    : LumpedCableAction(top_body, BodyPoint(top_B), bottom_body, BodyPoint(bottom_B), params, waves,
                        clock, dt_s, buffer, sea3) {}

LumpedCableAction::LumpedCableAction(btRigidBody* top_body, const btVector3& top_B,
                                     btRigidBody* bottom_body, const btVector3& bottom_B,
                                     const hydro::LumpedCableParams& params,
                                     const hydro::Sea* waves, const SimClock* clock, double dt_s,
                                     ImpulseBuffer* buffer, const hydro::DirectionalSea* sea3)
    : top_(top_body),
      top_B_(top_B),
      bottom_(bottom_body),
      bottom_B_(bottom_B),
      cable_(CreateCable(params)),
      clock_(clock),
      buffer_(buffer) {
  water_.waves = waves;
  water_.sea3 = sea3;
  const int n = cable_.segments();
  // Sub-steps per world step, refused if absurd (segments up, or an extreme stiffness).
  const double substeps = std::ceil(dt_s / cable_.axial_substep_s());
  if (substeps * n > kMaxSegmentUpdatesPerStep) {
    throw std::invalid_argument("cable.segments: " + std::to_string(n) + " segments need " +
                                std::to_string(static_cast<long long>(substeps)) +
                                " sub-steps per simulation.dt (axial wave speed " +
                                std::to_string(cable_.axial_wave_speed_mps()) +
                                " m/s); use fewer segments");
  }
  // Start on the elastic catenary through the two attachment points (in their vertical plane).
  const HostFrame& frame = buffer_->frame();
  const btVector3 bt_top = BodyPointInTowsim(*top_, top_B_, frame);
  const btVector3 bt_bot = BodyPointInTowsim(*bottom_, bottom_B_, frame);
  const Eigen::Vector3d p_top = ToEigen(bt_top), p_bot = ToEigen(bt_bot);
  hydro::CatenaryParams cp;
  cp.unstretched_length_m = params.unstretched_length_m;
  cp.axial_stiffness_N = params.axial_stiffness_N;
  cp.weight_per_length_N_per_m = params.weight_per_length_N_per_m;
  const hydro::CatenarySolution3d sol = hydro::SolveCatenary3d(cp, p_bot, p_top, nullptr);
  std::vector<Eigen::Vector3d> points(n + 1);
  const bool shaped =
      sol.planar.status == hydro::CatenaryStatus::kOk && sol.planar.tension_top_N > 0.0;
  if (shaped) {
    hydro::CatenaryShape3d(cp, sol, p_bot, n + 1, points.data());
  } else {
    // Straight chord if the catenary has no defined shape (a slack weightless cable).
    const Eigen::Vector3d span = p_top - p_bot;
    for (int i = 0; i <= n; ++i) points[i] = p_bot + span * (static_cast<double>(i) / n);
  }
  points[0] = p_bot;
  points[n] = p_top;
  state_ = cable_.MakeState(points.data(), PointVelocity(*bottom_, bt_bot, frame),
                            PointVelocity(*top_, bt_top, frame), clock_->t_s, &water_);
}

void LumpedCableAction::updateAction(btCollisionWorld*, btScalar dt) {
  if (failed_) return;
  const HostFrame& frame = buffer_->frame();
  const btVector3 p_top = BodyPointInTowsim(*top_, top_B_, frame);
  const btVector3 p_bot = BodyPointInTowsim(*bottom_, bottom_B_, frame);
  // Advance only when the clock has (the set-up call at t = 0 only applies the forces).
  if (clock_->t_s > state_.t_s + 0.5 * dt) {
    const hydro::LumpedCableStatus status =
        cable_.Advance(dt, ToEigen(p_bot), PointVelocity(*bottom_, p_bot, frame), ToEigen(p_top),
                       PointVelocity(*top_, p_top, frame), &water_, &state_);
    state_.t_s = clock_->t_s;
    if (status != hydro::LumpedCableStatus::kOk) {
      failed_ = true;
      failure_ = std::string("lumped cable: ") + hydro::ToString(status) +
                 " at t = " + std::to_string(clock_->t_s) + " s";
      return;
    }
  }
  if (water_.sea3) {
    buffer_->AddForceAt(top_, state_.force_on_top_N, p_top, dt);
    buffer_->AddForceAt(bottom_, state_.force_on_bottom_N, p_bot, dt);
  } else {
    buffer_->AddForceAt(top_, Planar(state_.force_on_top_N), p_top, dt);
    buffer_->AddForceAt(bottom_, Planar(state_.force_on_bottom_N), p_bot, dt);
  }
}

}  // namespace towsim
