#include "engine/bullet_adapters.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace towsim {

namespace {

// The in-plane components of one side of a row. The linear effect is Bullet's
// c.m_contactNormal * body.internalGetInvMass(), component by component.
template <typename Side>
Side MakeRowSide(int body, const btVector3& normal, const btVector3& relpos_cross_normal,
                 const btVector3& angular_component, const btVector3& inv_mass) {
  const btVector3 linear = normal * inv_mass;
  Side s;
  s.body = body;
  s.n_x = normal.x();
  s.n_z = normal.z();
  s.r_y = relpos_cross_normal.y();
  s.l_x = linear.x();
  s.l_z = linear.z();
  s.w_y = angular_component.y();
  return s;
}

// Bullet's normal·Δv + (relpos × normal)·Δω without the locked (exactly zero) components.
template <typename Side, typename Body>
double Sees(const Side& s, const Body& b) {
  return (s.n_x * b.dv_x + s.n_z * b.dv_z) + s.r_y * b.dw_y;
}

// Bullet's btSolverBody::internalApplyImpulse on the free components (factors 1).
template <typename Side, typename Body>
void Apply(const Side& s, Body& b, double impulse) {
  b.dv_x += s.l_x * impulse;
  b.dv_z += s.l_z * impulse;
  b.dw_y += s.w_y * impulse;
}

// True if the last sweep left every body's corrections exactly (bit for bit) as it found them.
template <typename Body>
bool SweepLeftCorrections(const std::vector<Body>& bodies) {
  for (const Body& p : bodies) {
    const std::array<double, 3> now = {p.dv_x, p.dv_z, p.dw_y};
    for (int i = 0; i < 3; ++i) {
      if (std::bit_cast<std::uint64_t>(now[i]) != std::bit_cast<std::uint64_t>(p.sweep_start[i])) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

PlanarJointSolver::PlanarJointSolver() {
  planar_bodies_.reserve(8);
  planar_rows_.reserve(24);
}

int PlanarJointSolver::PlanarIndex(int id) {
  btSolverBody& sb = m_tmpSolverBodyPool[id];
  if (!sb.m_originalBody) return kFixed;  // internalApplyImpulse leaves it at rest
  for (size_t i = 0; i < planar_bodies_.size(); ++i) {
    if (planar_bodies_[i].body == &sb) return static_cast<int>(i);
  }
  // Only the unit factors of the x–z plane make the dropped components exactly zero and the
  // kept ones unscaled.
  if (sb.m_linearFactor != btVector3(1, 0, 1) || sb.m_angularFactor != btVector3(0, 1, 0)) {
    return kNotPlanar;
  }
  const btVector3 dv = sb.internalGetDeltaLinearVelocity();
  const btVector3 dw = sb.internalGetDeltaAngularVelocity();
  planar_bodies_.push_back({&sb, dv.x(), dv.z(), dw.y(), {}});
  return static_cast<int>(planar_bodies_.size()) - 1;
}

bool PlanarJointSolver::Gather(btTypedConstraint** constraints, int num_constraints,
                               const btContactSolverInfo& info) {
  planar_bodies_.clear();
  planar_rows_.clear();
  if (m_tmpSolverContactConstraintPool.size() != 0 ||
      m_tmpSolverContactFrictionConstraintPool.size() != 0 ||
      m_tmpSolverContactRollingFrictionConstraintPool.size() != 0 ||
      (info.m_solverMode & SOLVER_RANDMIZE_ORDER) ||
      m_resolveSingleConstraintRowGeneric != getScalarConstraintRowSolverGeneric()) {
    return false;
  }
  // Sliders only: their solveConstraintObsolete is Bullet's no-op, which the loop leaves out.
  for (int j = 0; j < num_constraints; ++j) {
    if (constraints[j]->getConstraintType() != SLIDER_CONSTRAINT_TYPE) return false;
  }
  for (int j = 0; j < m_tmpSolverNonContactConstraintPool.size(); ++j) {
    btSolverConstraint& c = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
    const int a = PlanarIndex(c.m_solverBodyIdA), b = PlanarIndex(c.m_solverBodyIdB);
    if (a == kNotPlanar || b == kNotPlanar) return false;
    PlanarRow r;
    r.row = &c;
    r.a = MakeRowSide<RowSide>(a, c.m_contactNormal1, c.m_relpos1CrossNormal, c.m_angularComponentA,
                               m_tmpSolverBodyPool[c.m_solverBodyIdA].internalGetInvMass());
    r.b = MakeRowSide<RowSide>(b, c.m_contactNormal2, c.m_relpos2CrossNormal, c.m_angularComponentB,
                               m_tmpSolverBodyPool[c.m_solverBodyIdB].internalGetInvMass());
    r.rhs = c.m_rhs;
    r.cfm = c.m_cfm;
    r.jac_inv = c.m_jacDiagABInv;
    r.residual_scale = 1. / c.m_jacDiagABInv;  // Bullet divides in every iteration; same value
    r.lower = c.m_lowerLimit;
    r.upper = c.m_upperLimit;
    r.applied = c.m_appliedImpulse;
    r.iterations = c.m_overrideNumSolverIterations;
    planar_rows_.push_back(r);
  }
  return true;
}

btScalar PlanarJointSolver::solveGroupCacheFriendlyIterations(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  // The planar loop does Bullet's arithmetic in double: with single-precision Bullet it would
  // not be Bullet's bit for bit, so such builds always take Bullet's own loop.
  planar_path_ = sizeof(btScalar) == sizeof(double) && Gather(constraints, num_constraints, info);
  if (!planar_path_) {
    return btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyIterations(
        bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
        debug_drawer);
  }
  // Bullet's loop (btSequentialImpulseConstraintSolver::solveGroupCacheFriendlyIterations): the
  // split-impulse pass (contacts only, so nothing here), then Gauss–Seidel sweeps until the
  // largest squared row residual is at most the threshold or the iterations are used up.
  solveGroupCacheFriendlySplitImpulseIterations(bodies, num_bodies, manifolds, num_manifolds,
                                                constraints, num_constraints, info, debug_drawer);
  const int max_iterations = std::max(m_maxOverrideNumSolverIterations, info.m_numIterations);
  PlanarBody* pb = planar_bodies_.data();
  const PlanarBody at_rest;  // what a row sees of a fixed body
  // A sweep that leaves every velocity correction bit for bit where it found it is repeated
  // exactly by every later sweep, as long as each row takes the same branch: a row's update
  // depends on the corrections, and on its own impulse only through cfm (0 here) and the
  // limits. A row held at a limit (its last update 0) stays there; a free row adds the same
  // delta to its impulse in every sweep. So the repeated sweeps reduce to those additions,
  // until a free row would reach a limit; then full sweeps resume.
  bool repeatable = true;
  for (const PlanarRow& r : planar_rows_) {
    repeatable = repeatable && r.cfm == 0.0 && r.iterations >= max_iterations;
  }
  int iteration = 0;
  for (; iteration < max_iterations; ++iteration) {
    for (PlanarBody& p : planar_bodies_) p.sweep_start = {p.dv_x, p.dv_z, p.dw_y};
    bool same_branches = true;  // every row free, or held at a limit it was already at
    double residual_max = 0.0;
    for (PlanarRow& r : planar_rows_) {
      if (iteration >= r.iterations) continue;
      // gResolveSingleConstraintRowGeneric_scalar_reference on the in-plane components.
      double delta = r.rhs - r.applied * r.cfm;
      const double dot_a = Sees(r.a, r.a.body >= 0 ? pb[r.a.body] : at_rest);
      const double dot_b = Sees(r.b, r.b.body >= 0 ? pb[r.b.body] : at_rest);
      delta -= dot_a * r.jac_inv;
      delta -= dot_b * r.jac_inv;
      const double sum = r.applied + delta;
      r.held = true;
      if (sum < r.lower) {
        delta = r.lower - r.applied;
        r.applied = r.lower;
      } else if (sum > r.upper) {
        delta = r.upper - r.applied;
        r.applied = r.upper;
      } else {
        r.applied = sum;
        r.held = false;
      }
      same_branches = same_branches && (!r.held || delta == 0.0);
      r.last_delta = delta;
      if (r.a.body >= 0) Apply(r.a, pb[r.a.body], delta);
      if (r.b.body >= 0) Apply(r.b, pb[r.b.body], delta);
      const double residual = delta * r.residual_scale;
      residual_max = btMax(residual_max, residual * residual);
    }
    m_leastSquaresResidual = residual_max;
    if (m_leastSquaresResidual <= info.m_leastSquaresResidualThreshold ||
        iteration >= max_iterations - 1) {
      break;
    }
    if (!repeatable || !same_branches || !SweepLeftCorrections(planar_bodies_)) continue;
    // The repeated sweeps: the same residual (above the threshold, or we would have stopped).
    int next = iteration + 1;
    for (; next < max_iterations; ++next) {
      bool reaches_limit = false;
      for (const PlanarRow& r : planar_rows_) {
        const double sum = r.applied + r.last_delta;
        reaches_limit = reaches_limit || (!r.held && (sum < r.lower || sum > r.upper));
      }
      if (reaches_limit) break;
      for (PlanarRow& r : planar_rows_) {
        if (!r.held) r.applied = r.applied + r.last_delta;
      }
    }
    repeated_sweeps_ += next - iteration - 1;
    iteration = next - 1;  // the last sweep done; a full sweep follows if any remain
    if (next >= max_iterations) break;
  }
  // Back into Bullet's solver bodies and rows, for solveGroupCacheFriendlyFinish.
  for (const PlanarBody& p : planar_bodies_) {
    p.body->internalGetDeltaLinearVelocity().setX(p.dv_x);
    p.body->internalGetDeltaLinearVelocity().setZ(p.dv_z);
    p.body->internalGetDeltaAngularVelocity().setY(p.dw_y);
  }
  for (const PlanarRow& r : planar_rows_) r.row->m_appliedImpulse = r.applied;
  // The same analytics Bullet records (none when there was no iteration).
  if (max_iterations <= 0) return 0.f;
  m_analyticsData.m_numSolverCalls++;
  m_analyticsData.m_numIterationsUsed = iteration + 1;
  m_analyticsData.m_islandId = num_bodies > 0 ? bodies[0]->getCompanionId() : -2;
  m_analyticsData.m_numBodies = num_bodies;
  m_analyticsData.m_numContactManifolds = num_manifolds;
  m_analyticsData.m_remainingLeastSquaresResidual = m_leastSquaresResidual;
  return 0.f;
}

bool ContactFreeWorld::contact_free() const {
  if (m_debugDrawer) return false;
  for (int i = 0; i < m_collisionObjects.size(); ++i) {
    const btCollisionObject* o = m_collisionObjects[i];
    const btBroadphaseProxy* proxy = o->getBroadphaseHandle();
    if (!proxy || proxy->m_collisionFilterGroup != 0 || proxy->m_collisionFilterMask != 0) {
      return false;
    }
    if (o->getCcdSquareMotionThreshold() != 0.0) return false;
    const btRigidBody* body = btRigidBody::upcast(o);
    if (body && body->getMotionState()) return false;
  }
  return true;
}

void ContactFreeWorld::performDiscreteCollisionDetection() {
  // No pair can form, so there is nothing to find and nobody reads the AABBs.
  if (!contact_free()) btDiscreteDynamicsWorld::performDiscreteCollisionDetection();
}

void ContactFreeWorld::predictUnconstraintMotion(btScalar dt) {
  if (!contact_free()) {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(dt);
    return;
  }
  // Bullet's loop without predictIntegratedTransform into the interpolation transform.
  for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
    btRigidBody* body = m_nonStaticRigidBodies[i];
    if (!body->isStaticOrKinematicObject()) body->applyDamping(dt);
  }
}

void ContactFreeWorld::createPredictiveContacts(btScalar dt) {
  if (!contact_free()) {
    btDiscreteDynamicsWorld::createPredictiveContacts(dt);
    return;
  }
  // Without CCD, Bullet's createPredictiveContactsInternal only resets the hit fractions.
  releasePredictiveContacts();
  for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
    m_nonStaticRigidBodies[i]->setHitFraction(1.f);
  }
}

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

hydro::PlanarState ReadPlanarState(const btRigidBody& body, const HostFrame& frame) {
  const btTransform& tf = body.getCenterOfMassTransform();
  // The body's forward axis and its state in towsim's world (the body's local x is forward in
  // every host convention HostFrame covers).
  const btVector3 x_axis = frame.ToTowsim(tf.getBasis().getColumn(0));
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

btVector3 BodyPointInWorld(const btRigidBody& body, const Eigen::Vector2d& p_B,
                           const HostFrame& frame) {
  // (x_B, z_B) is a point of towsim's body frame; the host's body frame has it at ToHost(...).
  return frame.ToTowsim(body.getCenterOfMassTransform() *
                        frame.ToHost(btVector3(p_B.x(), 0.0, p_B.y())));
}

void ImpulseBuffer::AddForceAt(btRigidBody* body, const Eigen::Vector2d& f, const btVector3& p_W,
                               double dt) {
  const btVector3 impulse(f.x() * dt, 0.0, f.y() * dt);
  const btVector3 lever = p_W - frame_.ToTowsim(body->getCenterOfMassPosition());
  // Rotations keep cross products: the host's angular impulse is the rotated towsim one.
  entries_.push_back({body, frame_.ToHost(impulse), frame_.ToHost(lever.cross(impulse))});
}

void ImpulseBuffer::AddWrench(btRigidBody* body, const Eigen::Vector2d& f, double moment_Nm,
                              double dt) {
  // Nose-up moments are negative rotations about +y.
  entries_.push_back({body, frame_.ToHost(btVector3(f.x() * dt, 0.0, f.y() * dt)),
                      frame_.ToHost(btVector3(0.0, -moment_Nm * dt, 0.0))});
}

void ImpulseBuffer::updateAction(btCollisionWorld*, btScalar) {
  for (const Entry& e : entries_) {
    e.body->applyCentralImpulse(e.linear);
    e.body->applyTorqueImpulse(e.angular);
  }
  entries_.clear();  // keeps its capacity: no allocation after the first steps
}

void GravityAction::updateAction(btCollisionWorld*, btScalar dt) {
  buffer_->AddWrench(body_, {0.0, -mass_ * g_}, 0.0, dt);
}

AddedMassSplit SplitAddedMass(double dry_mass, double dry_inertia, const hydro::AddedMass& a,
                              bool surge_free) {
  AddedMassSplit s;
  const double a_iso = surge_free ? std::max(a.a11_kg, a.a33_kg) : a.a33_kg;
  s.bullet_mass_kg = dry_mass + a_iso;
  s.bullet_pitch_inertia_kgm2 = dry_inertia + a.a55_kgm2;
  s.surge_remainder_kg = surge_free ? a.a11_kg - a_iso : 0.0;
  s.heave_remainder_kg = a.a33_kg - a_iso;
  s.coupling_kgm = a.a35_kgm;
  if (std::abs(s.coupling_kgm) >= 0.5 * std::sqrt(s.bullet_mass_kg * s.bullet_pitch_inertia_kgm2)) {
    throw std::invalid_argument(
        "heave-pitch added-mass coupling A35 is too large for the explicit remainder; move the "
        "body origin (CG) closer to the hull's centre of added mass");
  }
  return s;
}

HydroBodyAction::HydroBodyAction(btRigidBody* body, const hydro::StripBody* model,
                                 const hydro::RegularWave* waves, const SimClock* clock,
                                 const AddedMassSplit& split, ImpulseBuffer* buffer)
    : body_(body), model_(model), waves_(waves), clock_(clock), split_(split), buffer_(buffer) {}

HydroBodyAction::HydroBodyAction(btRigidBody* body, const hydro::StripBody* model,
                                 const hydro::Sea* sea, const SimClock* clock,
                                 const AddedMassSplit& split, ImpulseBuffer* buffer)
    : body_(body), model_(model), sea_(sea), clock_(clock), split_(split), buffer_(buffer) {}

void HydroBodyAction::UseRadiationMemory(std::vector<hydro::RetardationKernel> kernels,
                                         const std::vector<int>& strip_kernel) {
  const size_t n = model_->strips().size();
  if (!sea_) throw std::invalid_argument("radiation memory needs the Sea constructor");
  if (strip_kernel.size() != n || kernels.empty()) {
    throw std::invalid_argument("radiation memory: one kernel index per strip");
  }
  kernels_ = std::move(kernels);
  strip_kernels_.clear();
  for (int k : strip_kernel) {
    if (k < 0 || static_cast<size_t>(k) >= kernels_.size() ||
        kernels_[k].size() != kernels_[0].size()) {
      throw std::invalid_argument("radiation memory: bad kernel index or length");
    }
    strip_kernels_.push_back(&kernels_[k]);
  }
  memory_ =
      std::make_unique<hydro::RadiationMemory>(n, kernels_[0].size(), kernels_[0].time_step_s());
  memory_force_.assign(n, 0.0);
  relative_velocity_.assign(n, 0.0);
}

void HydroBodyAction::updateAction(btCollisionWorld*, btScalar dt) {
  const hydro::PlanarState s = ReadPlanarState(*body_, buffer_->frame());
  if (memory_) {
    memory_->Forces(strip_kernels_, memory_force_);
    hydro::StripRadiationIO io{memory_force_, relative_velocity_};
    last_ = model_->Forces(s, *sea_, clock_->t_s, &io);
    memory_->Push(relative_velocity_);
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

CatenaryCableAction::CatenaryCableAction(btRigidBody* top_body, const Eigen::Vector2d& top_B,
                                         btRigidBody* bottom_body, const Eigen::Vector2d& bottom_B,
                                         const hydro::CatenaryParams& params, ImpulseBuffer* buffer)
    : top_(top_body),
      top_B_(top_B),
      bottom_(bottom_body),
      bottom_B_(bottom_B),
      params_(params),
      buffer_(buffer) {}

void CatenaryCableAction::Evaluate() {
  const btVector3 p_top = BodyPointInWorld(*top_, top_B_, buffer_->frame());
  const btVector3 p_bot = BodyPointInWorld(*bottom_, bottom_B_, buffer_->frame());
  span_ = {p_top.x() - p_bot.x(), p_top.z() - p_bot.z()};
  last_ = hydro::SolveCatenary(params_, span_.x(), span_.y(), &warm_);
  if (last_.status != hydro::CatenaryStatus::kOk && !failed_) {
    failed_ = true;
    failure_ = std::string("cable solve failed (") + hydro::ToString(last_.status) +
               ") at span x = " + std::to_string(span_.x()) +
               " m, z = " + std::to_string(span_.y()) + " m";
  }
}

void CatenaryCableAction::updateAction(btCollisionWorld*, btScalar dt) {
  Evaluate();
  if (last_.status != hydro::CatenaryStatus::kOk) return;
  const HostFrame& f = buffer_->frame();
  buffer_->AddForceAt(top_, last_.force_on_top_N, BodyPointInWorld(*top_, top_B_, f), dt);
  buffer_->AddForceAt(bottom_, last_.force_on_bottom_N, BodyPointInWorld(*bottom_, bottom_B_, f),
                      dt);
}

WeightDriveAction::WeightDriveAction(btSliderConstraint* slider, btRigidBody* vehicle,
                                     btRigidBody* weight, const Eigen::Vector2d& neutral_B,
                                     const ControllerDef& controller, const WeightDef& weight_def,
                                     const SimClock* clock, double dt_s, const HostFrame& frame)
    : slider_(slider),
      vehicle_(vehicle),
      weight_(weight),
      neutral_B_(neutral_B),
      def_(controller),
      weight_def_(weight_def),
      clock_(clock),
      frame_(frame),
      pid_(controller.kp, controller.ki, controller.kd, controller.soft_limit_m),
      target_(std::numeric_limits<double>::quiet_NaN()) {
  steps_per_control_ = std::max(1L, std::lround(controller.period_s / dt_s));
  control_period_s_ = static_cast<double>(steps_per_control_) * dt_s;
  // Held at L = 0 until control starts.
  slider_->setLowerLinLimit(0.0);
  slider_->setUpperLinLimit(0.0);
  slider_->setPoweredLinMotor(true);
  slider_->setTargetLinMotorVelocity(0.0);
  slider_->setMaxLinMotorForce(weight_def.max_force_N);
}

double WeightDriveAction::WeightPosition() const {
  // In the host's world: a rotation keeps the dot product.
  const btVector3 neutral = frame_.ToHost(BodyPointInWorld(*vehicle_, neutral_B_, frame_));
  const btVector3 aft = -vehicle_->getCenterOfMassTransform().getBasis().getColumn(0);
  return (weight_->getCenterOfMassPosition() - neutral).dot(aft);
}

void WeightDriveAction::updateAction(btCollisionWorld*, btScalar) {
  const long step = step_++;
  if (step % steps_per_control_ != 0) return;
  double z_target = 0.0;
  const bool has_target = def_.enabled && TargetAt(def_.schedule, clock_->t_s, &z_target);
  if (!has_target) return;
  if (!active_) {
    // Control starts: release the weight within its hard stops.
    active_ = true;
    slider_->setLowerLinLimit(-weight_def_.travel_limit_m);
    slider_->setUpperLinLimit(weight_def_.travel_limit_m);
  }
  target_ = z_target;
  const double z = frame_.ToTowsim(vehicle_->getCenterOfMassPosition()).z();
  const double v = pid_.Update(z, z_target, WeightPosition());
  command_ = std::clamp(v, -weight_def_.max_speed_mps, weight_def_.max_speed_mps);
  // The servo stops at the travel limit instead of running into the hard stop: no faster than
  // reaches the limit by the end of this control period. (The slider's limit stays as a
  // backstop; enforced by impulses alone it let L overshoot by ~0.6 um.)
  const double L = WeightPosition(), limit = weight_def_.travel_limit_m;
  command_ = std::clamp(command_, std::min(0.0, (-limit - L) / control_period_s_),
                        std::max(0.0, (limit - L) / control_period_s_));
  slider_->setTargetLinMotorVelocity(command_);
}

}  // namespace towsim
