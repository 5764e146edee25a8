// Thin adapters that put towsim's hydro kernels, cable and controller into a Bullet world as
// btActionInterface objects (Bullet's hook for per-step forces). Each reads its bodies' states,
// calls a kernel and applies the result as impulses; they can be added to any
// btDiscreteDynamicsWorld whose up axis is +z (hydro/frames.h).
//
// Step-order contract: Bullet calls actions after it has integrated positions, in the order they
// were added. Every adapter reads body states and puts its impulse F·dt into an ImpulseBuffer;
// the buffer, added last, applies them all at once. So all adapters see the same post-step
// state whatever their order (an adapter applying its impulse at once would change the velocity
// the next one reads), and the forces act over the next step (semi-implicit Euler).
// Add a ClockAction first so that all adapters agree on t, and the ImpulseBuffer last.
#pragma once

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/bullet_precision.h"  // fails to build with the other precision than towsim's
#include "engine/pid.h"
#include "hydro/catenary.h"
#include "hydro/radiation_memory.h"
#include "hydro/strip_body.h"

namespace towsim {

/// Bullet's sequential-impulse solver with a lean Gauss–Seidel loop for the worlds towsim builds:
/// no contacts, only slider joints, and every body held in the x–z plane (linear factor (1, 0, 1),
/// angular factor (0, 1, 0)). The iterations then run on the in-plane components only — three
/// per body — with, row by row and in Bullet's order, the operations of Bullet's scalar row
/// solver on those components. The locked components of the velocity corrections are exactly
/// zero in Bullet's loop (every impulse is multiplied by a zero factor), so each dropped term is
/// a ±0 added to a sum: the results are Bullet's bit for bit, except possibly the sign of a zero.
/// What it saves is Bullet's per-row indirect call, the products with the locked components and
/// the per-iteration passes over the empty contact pools. Any other world (contacts, other
/// joints, randomised order, other factors, a non-scalar row solver) runs Bullet's own loop.
class PlanarJointSolver : public btSequentialImpulseConstraintSolver {
 public:
  /// Room for a few sliders' rows (at most 6 each) up front, so that no solve allocates.
  PlanarJointSolver();
  /// False when the last solve ran Bullet's own iterations.
  bool planar_path() const { return planar_path_; }
  /// Sweeps so far that repeated the one before exactly and were reduced to impulse additions.
  long repeated_sweeps() const { return repeated_sweeps_; }

 protected:
  btScalar solveGroupCacheFriendlyIterations(btCollisionObject** bodies, int num_bodies,
                                             btPersistentManifold** manifolds, int num_manifolds,
                                             btTypedConstraint** constraints, int num_constraints,
                                             const btContactSolverInfo& info,
                                             btIDebugDraw* debug_drawer) override;

 private:
  // In-plane velocity corrections of one solver body: linear x, z and angular y.
  struct PlanarBody {
    btSolverBody* body = nullptr;
    double dv_x = 0.0, dv_z = 0.0, dw_y = 0.0;
    std::array<double, 3> sweep_start{};  // the corrections when the current sweep began
  };
  // One side of a constraint row: its body (an index into planar_bodies_, or kFixed) and the
  // in-plane components of what the row sees of the body and what a unit impulse does to it.
  struct RowSide {
    int body = -1;
    double n_x = 0.0, n_z = 0.0, r_y = 0.0;  // contact normal, relpos × normal
    double l_x = 0.0, l_z = 0.0, w_y = 0.0;  // normal · inverse mass, angular component
  };
  struct PlanarRow {
    btSolverConstraint* row = nullptr;
    RowSide a, b;
    double rhs = 0.0, cfm = 0.0, jac_inv = 0.0, residual_scale = 0.0;
    double lower = 0.0, upper = 0.0, applied = 0.0;
    double last_delta = 0.0;  // this row's impulse change in the last sweep
    bool held = false;        // the last sweep clamped it to a limit
    int iterations = 0;
  };
  // Fills planar_bodies_ and planar_rows_; false if this solve is not one the loop covers.
  bool Gather(btTypedConstraint** constraints, int num_constraints,
              const btContactSolverInfo& info);
  // Index into planar_bodies_ of a solver body (added on first use), or one of these.
  static constexpr int kFixed = -1;
  static constexpr int kNotPlanar = -2;
  int PlanarIndex(int solver_body_id);

  bool planar_path_ = false;
  long repeated_sweeps_ = 0;
  std::vector<PlanarBody> planar_bodies_;  // cleared, not freed: no allocation once warm
  std::vector<PlanarRow> planar_rows_;
};

/// A btDiscreteDynamicsWorld for bodies that never collide (towsim adds every body with
/// collision group and mask 0: its forces all come from the adapters). While that holds — and no
/// body has continuous collision detection or a motion state — a step skips the work whose
/// results nothing reads: the broadphase update and pair search, the predictive contacts (only
/// the hit fractions are reset, as Bullet does) and the predicted interpolation transforms
/// (only read by those two; integrateTransforms sets them to the new pose). Damping is applied
/// as in Bullet. The bodies' motion is therefore Bullet's bit for bit. A world that can collide
/// steps as Bullet's.
class ContactFreeWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  /// True if no collision object can collide and none needs CCD or a motion state.
  bool contact_free() const;
  void performDiscreteCollisionDetection() override;

 protected:
  void predictUnconstraintMotion(btScalar dt) override;
  void createPredictiveContacts(btScalar dt) override;
};

/// Simulated time shared by the adapters of one world.
struct SimClock {
  double t_s = 0.0;
};

/// Advances a SimClock by each internal step. Add it to the world before the other adapters.
class ClockAction : public btActionInterface {
 public:
  explicit ClockAction(SimClock* clock) : clock_(clock) {}
  void updateAction(btCollisionWorld*, btScalar dt) override { clock_->t_s += dt; }
  void debugDraw(btIDebugDraw*) override {}

 private:
  SimClock* clock_;
};

/// The host world's axes as towsim sees them. towsim's world is z up with x the towing
/// direction (hydro/frames.h); a host whose world (and whose bodies' local frames) are y up says
/// so once, with HostFrame::YUp(), on the ImpulseBuffer (and the WeightDriveAction) of its
/// world, and keeps its world as it is. Any other orientation: a rotation from host to towsim.
class HostFrame {
 public:
  /// towsim's own frame (the default): nothing is transformed.
  static HostFrame ZUp() { return HostFrame(); }
  /// Host x forward, y up, z to starboard: towsim (x, y, z) = host (x, −z, y).
  static HostFrame YUp();
  /// `host_to_towsim` rotates host-world vectors into towsim's world.
  explicit HostFrame(const btMatrix3x3& host_to_towsim);
  btVector3 ToTowsim(const btVector3& v_host) const { return identity_ ? v_host : r_ * v_host; }
  btVector3 ToHost(const btVector3& v_towsim) const {
    return identity_ ? v_towsim : v_towsim * r_;  // r_ᵀ v: the inverse rotation
  }
  bool identity() const { return identity_; }

 private:
  HostFrame() : r_(btMatrix3x3::getIdentity()), identity_(true) {}
  btMatrix3x3 r_;
  bool identity_;
};

/// Reads a Bullet body's planar state (x–z plane, pitch nose up) at its centre of mass, in
/// towsim's world.
hydro::PlanarState ReadPlanarState(const btRigidBody& body,
                                   const HostFrame& frame = HostFrame::ZUp());

/// Position in towsim's world of a body-frame point (x_B, z_B) of a body.
btVector3 BodyPointInWorld(const btRigidBody& body, const Eigen::Vector2d& p_B,
                           const HostFrame& frame = HostFrame::ZUp());

/// Collects the adapters' impulses during Bullet's action phase and applies them when its own
/// updateAction runs. Add it to the world after every adapter that uses it.
class ImpulseBuffer : public btActionInterface {
 public:
  /// The adapters that use this buffer read and push their bodies in `frame`'s host world.
  explicit ImpulseBuffer(const HostFrame& frame = HostFrame::ZUp()) : frame_(frame) {}
  const HostFrame& frame() const { return frame_; }
  /// A planar force (world x, z) at world point p over a step dt.
  void AddForceAt(btRigidBody* body, const Eigen::Vector2d& force_W, const btVector3& p_W,
                  double dt);
  /// A planar force at the centre of mass and a nose-up moment over a step dt.
  void AddWrench(btRigidBody* body, const Eigen::Vector2d& force_W, double moment_Nm, double dt);
  void updateAction(btCollisionWorld*, btScalar) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  struct Entry {
    btRigidBody* body;
    btVector3 linear;
    btVector3 angular;
  };
  HostFrame frame_;
  std::vector<Entry> entries_;
};

/// Applies gravity of a given (dry) mass to a body, whatever its Bullet mass holds (added
/// mass folded into the Bullet mass must not weigh anything).
class GravityAction : public btActionInterface {
 public:
  GravityAction(btRigidBody* body, double mass_kg, double g_mps2, ImpulseBuffer* buffer)
      : body_(body), mass_(mass_kg), g_(g_mps2), buffer_(buffer) {}
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  btRigidBody* body_;
  double mass_;
  double g_;
  ImpulseBuffer* buffer_;
};

/// How a body's added mass is split between Bullet's mass and explicit forces. Bullet has a
/// scalar mass and applying −A·a from the previous step's acceleration is unstable once A
/// exceeds the body's mass. So the largest translational added mass A_iso and the pitch added
/// inertia go into the Bullet mass and inertia (implicit, always stable); what is left — the
/// surge deficit A11 − A_iso (<= 0) and the heave–pitch coupling A35 — is applied explicitly
/// from the previous step's acceleration. With ΔA <= 0 that lagged term converges
/// monotonically (ratio |ΔA|/m_bullet < 1), and the coupling is checked to stay below the
/// Bullet inertia (|A35| < √(m I)/2).
struct AddedMassSplit {
  double bullet_mass_kg = 0.0;             ///< dry mass + A_iso
  double bullet_pitch_inertia_kgm2 = 0.0;  ///< dry inertia + A55
  double surge_remainder_kg = 0.0;         ///< A11 − A_iso (<= 0)
  double heave_remainder_kg = 0.0;         ///< A33 − A_iso (<= 0)
  double coupling_kgm = 0.0;               ///< A35
};

/// Builds the split; throws std::invalid_argument if the explicit coupling would be unstable.
AddedMassSplit SplitAddedMass(double dry_mass_kg, double dry_pitch_inertia_kgm2,
                              const hydro::AddedMass& a, bool surge_free);

/// Strip-theory hydrodynamics on one body, plus the explicit added-mass remainder.
class HydroBodyAction : public btActionInterface {
 public:
  /// `model`, `waves` and `clock` must outlive the action.
  HydroBodyAction(btRigidBody* body, const hydro::StripBody* model, const hydro::RegularWave* waves,
                  const SimClock* clock, const AddedMassSplit& split, ImpulseBuffer* buffer);
  /// The same in any sea (regular, irregular or calm); `sea` must outlive the action.
  HydroBodyAction(btRigidBody* body, const hydro::StripBody* model, const hydro::Sea* sea,
                  const SimClock* clock, const AddedMassSplit& split, ImpulseBuffer* buffer);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Forces of the last update (for outputs).
  const hydro::StripForces& last_forces() const { return last_; }

  /// Radiates the surface-piercing strips by the Cummins memory term instead of the model's
  /// constant b33 (give the model radiation_frequency_radps = 0): `kernels[strip_kernel[i]]` is
  /// strip i's retardation kernel, sampled at the world's fixed step. Each update convolves the
  /// strips' relative velocities up to the previous step (an explicit, one-step lag) and adds
  /// this step's. Needs the Sea constructor. Throws std::invalid_argument on a size mismatch.
  void UseRadiationMemory(std::vector<hydro::RetardationKernel> kernels,
                          const std::vector<int>& strip_kernel);

 private:
  btRigidBody* body_;
  const hydro::StripBody* model_;
  const hydro::RegularWave* waves_ = nullptr;  // one of waves_ and sea_ is set
  const hydro::Sea* sea_ = nullptr;
  const SimClock* clock_;
  AddedMassSplit split_;
  ImpulseBuffer* buffer_;
  hydro::PlanarState prev_;
  bool has_prev_ = false;
  hydro::StripForces last_;
  // Radiation memory (UseRadiationMemory): kernels, each strip's, history and buffers.
  std::vector<hydro::RetardationKernel> kernels_;
  std::vector<const hydro::RetardationKernel*> strip_kernels_;
  std::unique_ptr<hydro::RadiationMemory> memory_;
  std::vector<double> memory_force_, relative_velocity_;
};

/// A quasi-static elastic catenary between a top point on one body and a bottom point on another.
class CatenaryCableAction : public btActionInterface {
 public:
  CatenaryCableAction(btRigidBody* top_body, const Eigen::Vector2d& top_point_B,
                      btRigidBody* bottom_body, const Eigen::Vector2d& bottom_point_B,
                      const hydro::CatenaryParams& params, ImpulseBuffer* buffer);
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Solves for the current body states without applying forces (for initial outputs).
  void Evaluate();
  const hydro::CatenarySolution& last_solution() const { return last_; }
  /// Span (top − bottom) of the last solve, world x–z.
  const Eigen::Vector2d& last_span() const { return span_; }
  /// True once a solve has failed; the message says why.
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  btRigidBody* top_;
  Eigen::Vector2d top_B_;
  btRigidBody* bottom_;
  Eigen::Vector2d bottom_B_;
  hydro::CatenaryParams params_;
  ImpulseBuffer* buffer_;
  hydro::CatenaryWarmStart warm_;
  hydro::CatenarySolution last_;
  Eigen::Vector2d span_ = Eigen::Vector2d::Zero();
  bool failed_ = false;
  std::string failure_;
};

/// Drives the shifting weight's slider from the depth PID every control period. Before the
/// first schedule entry (or with the controller disabled) the weight is locked at L = 0.
class WeightDriveAction : public btActionInterface {
 public:
  /// The slider's axis must point aft (its linear position is L). `vehicle` is the body whose
  /// origin z is controlled.
  WeightDriveAction(btSliderConstraint* slider, btRigidBody* vehicle, btRigidBody* weight,
                    const Eigen::Vector2d& neutral_B, const ControllerDef& controller,
                    const WeightDef& weight_def, const SimClock* clock, double dt_s,
                    const HostFrame& frame = HostFrame::ZUp());
  void updateAction(btCollisionWorld*, btScalar dt) override;
  void debugDraw(btIDebugDraw*) override {}

  /// Position L of the weight along −x_B from its neutral point [m], from the body poses.
  double WeightPosition() const;
  double command_mps() const { return command_; }
  bool active() const { return active_; }
  /// Target depth in force now; NaN before the schedule starts.
  double target_z_m() const { return target_; }

 private:
  btSliderConstraint* slider_;
  btRigidBody* vehicle_;
  btRigidBody* weight_;
  Eigen::Vector2d neutral_B_;
  ControllerDef def_;
  WeightDef weight_def_;
  const SimClock* clock_;
  HostFrame frame_;
  DepthPid pid_;
  long steps_per_control_ = 1;
  double control_period_s_ = 0.0;
  long step_ = 0;
  bool active_ = false;
  double command_ = 0.0;
  double target_;
};

}  // namespace towsim
