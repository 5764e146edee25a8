// Dynamic lumped-mass cable: N straight elastic segments between N + 1 nodes in three
// dimensions, both end nodes prescribed (the attachment points on two bodies), the interior nodes
// integrated explicitly with sub-steps chosen from the axial wave speed sqrt(EA/m), so the caller
// keeps its own (larger) time step. Axial elasticity with Kelvin-Voigt damping and no compression
// stiffness, weight and buoyancy, Morison drag on the 3-D velocity u relative to the water (its
// tangential part (u.t) t along the segment and its normal part u - (u.t) t, in whatever
// direction across the segment), added mass normal to the cable (the plane normal to the local
// tangent). Returns the forces the cable exerts on the two attachment points.
//
// World frame (hydro/frames.h): x in the towing direction, y to port, z up, 0 at the calm
// surface; every vector is (x, y, z). A cable whose nodes, ends, current and water velocities
// all have y = 0 stays at y = 0 exactly, and its x and z are bit for bit those of the same
// arithmetic in the x-z plane (the y terms are exact zeros, and no sum has more than two nonzero
// terms). Node 0 is the bottom end (the towed vehicle's attachment), node N the top end (the
// towing point), as s, the unstretched arc length, runs from the bottom end in hydro/catenary.h.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace towsim::hydro {

/// Properties of the cable and of the water it moves in, SI. Validated by LumpedCable::Create.
struct LumpedCableParams {
  double unstretched_length_m = 0.0;  ///< L > 0
  int segments = 20;                  ///< N >= 1; segment length l = L / N
  double axial_stiffness_N = 0.0;     ///< EA > 0
  double mass_per_length_kgpm = 0.0;  ///< m > 0, structural mass per unstretched length
  /// Net weight per unstretched length along -z [N/m], any sign: m g (the paper's dry weight) or
  /// m g - rho g pi d^2 / 4 (in water; < 0 for a buoyant cable).
  double weight_per_length_N_per_m = 0.0;
  double diameter_m = 0.0;                   ///< d >= 0, for drag and added mass
  double water_density_kgpm3 = 1025.0;       ///< rho > 0
  double normal_drag_coefficient = 0.0;      ///< C_dn >= 0 on d per stretched length
  double tangential_drag_coefficient = 0.0;  ///< C_dt >= 0 on pi d per stretched length
  double added_mass_coefficient = 0.0;       ///< C_a >= 0, normal to the cable: C_a rho pi d^2 / 4
  /// Kelvin-Voigt internal damping C >= 0 [N s]: axial force EA e + C de/dt (e the strain) while
  /// the segment is stretched and that sum is positive, else 0 (no compression).
  double internal_damping_Ns = 0.0;
  /// Extra absolute-velocity damping beta >= 0 [1/s], force -beta (node mass) v. Not physical:
  /// for relaxing to a static shape (tests, initial conditions); 0 in a simulation.
  double mass_damping_per_s = 0.0;
  Eigen::Vector3d current_mps = Eigen::Vector3d::Zero();  ///< uniform water velocity (x, y, z)
  /// Sub-step as a fraction (0, 1] of the explicit stability limit (axial, damping, drag).
  double stability_fraction = 0.5;
};

/// Water velocity that is not uniform (e.g. the wave orbital velocity), added to the current.
/// Called by LumpedCable::Advance once per node at the start of each call (positions and time
/// at the start of the step), never during sub-steps; must be safe to call from that thread and
/// must not allocate if the caller needs an allocation-free step.
class WaterVelocityField {
 public:
  virtual ~WaterVelocityField() = default;
  /// Water velocity at world point p_W at time t_s [m/s], world (x, y, z).
  virtual Eigen::Vector3d VelocityAt(const Eigen::Vector3d& p_W, double t_s) const = 0;
};

/// Everything that changes while the cable moves. Sized by LumpedCable::MakeState; Advance then
/// never allocates. Positions and velocities are world frame; index 0 = bottom end.
struct LumpedCableState {
  double t_s = 0.0;
  std::vector<Eigen::Vector3d> position_W;  ///< N + 1 nodes [m]
  std::vector<Eigen::Vector3d> velocity_W;  ///< N + 1 nodes [m/s]
  std::vector<double> tension_N;            ///< N segments, axial force at the last evaluation
  Eigen::Vector3d force_on_bottom_N = Eigen::Vector3d::Zero();  ///< on the bottom attachment
  Eigen::Vector3d force_on_top_N = Eigen::Vector3d::Zero();     ///< on the top attachment
  int last_substeps = 0;  ///< sub-steps taken by the last Advance
  // Scratch (sized once): water velocity and force per node, unit tangent per segment.
  std::vector<Eigen::Vector3d> water_W;
  std::vector<Eigen::Vector3d> force_W;
  std::vector<Eigen::Vector3d> tangent_W;
};

/// Outcome of LumpedCable::Advance.
enum class LumpedCableStatus {
  kOk,
  kNonFinite,  ///< a node position or velocity became non-finite (state left as it was then);
               ///< the end motion per step was too violent: reduce the step or the end speed
};

/// Returns a human-readable message for a status (static string, never null).
const char* ToString(LumpedCableStatus s) noexcept;

/// The cable model: immutable once created, one per cable; its state lives in LumpedCableState.
class LumpedCable {
 public:
  /// Validates p and precomputes the per-node constants. Throws std::invalid_argument naming the
  /// first bad field and its rule, with the value: "segments must be in [1, 100000] (got 0)".
  static LumpedCable Create(const LumpedCableParams& p);

  const LumpedCableParams& params() const { return p_; }
  int segments() const { return p_.segments; }
  double segment_length_m() const { return seg_len_; }
  /// Axial wave speed sqrt(EA / m) [m/s] (in unstretched arc length per second).
  double axial_wave_speed_mps() const { return wave_speed_; }
  /// Largest sub-step [s] allowed by the axial dynamics and internal damping (times
  /// stability_fraction); drag can lower it further at run time (see Advance).
  double axial_substep_s() const { return axial_dt_; }

  /// A state with nodes at points[0 .. N] (bottom to top) and velocities interpolated linearly
  /// in the node index between v_bottom and v_top, at time t_s. Forces are evaluated (no motion)
  /// so force_on_* are those of the given shape. points must hold N + 1 finite points.
  LumpedCableState MakeState(const Eigen::Vector3d* points, const Eigen::Vector3d& v_bottom,
                             const Eigen::Vector3d& v_top, double t_s,
                             const WaterVelocityField* field) const;

  /// Advances the state by dt_s > 0 while the end nodes move to bottom_p_W / top_p_W with
  /// velocities bottom_v_W / top_v_W at t + dt (positions and velocities interpolated linearly
  /// in time from their values in the state). The water velocity is the current plus
  /// field->VelocityAt (field may be null) at each node's position at the start, held over the
  /// step. Sub-steps: ceil(dt / min(axial_substep_s, drag limit)) of symplectic Euler. On return
  /// state->force_on_bottom_N / force_on_top_N are the forces on the two attachment points:
  /// the end segment's axial force plus the end node's half-segment weight and drag. Never
  /// throws, never allocates.
  LumpedCableStatus Advance(double dt_s, const Eigen::Vector3d& bottom_p_W,
                            const Eigen::Vector3d& bottom_v_W, const Eigen::Vector3d& top_p_W,
                            const Eigen::Vector3d& top_v_W, const WaterVelocityField* field,
                            LumpedCableState* state) const;

 private:
  explicit LumpedCable(const LumpedCableParams& p);
  // Forces on every node from the current positions and velocities (ends included); fills
  // state->force_W and state->tension_N. Returns the largest speed of a segment relative to the
  // water (for the drag's stability limit).
  double ComputeForces(LumpedCableState* state) const;
  void SampleWater(const WaterVelocityField* field, LumpedCableState* state) const;

  LumpedCableParams p_;
  double seg_len_ = 0.0;
  double node_mass_kg_ = 0.0;        // m l (interior node)
  double node_added_mass_kg_ = 0.0;  // C_a rho pi d^2/4 l, normal to the cable
  double node_weight_N_ = 0.0;       // w l
  double normal_drag_ = 0.0;         // 1/2 rho C_dn d  [kg/m^2]
  double tangential_drag_ = 0.0;     // 1/2 rho C_dt pi d
  double wave_speed_ = 0.0;
  double axial_dt_ = 0.0;
};

}  // namespace towsim::hydro
