// Strip-theory model of a body in waves: the hull is cut into N strips along x_B; each strip
// gets the nonlinear hydrostatic + Froude–Krylov pressure force on its part below the
// instantaneous incident-wave surface, cross-flow drag, and the radiation and diffraction forces
// of its section: on surface-piercing strips those of the 2-D radiation solver
// (hydro/section_radiation.h) in relative-motion form, once the body has been given its calm
// floating pose (WithSectionRadiation); on fully submerged strips the diffraction inertia of the
// double-body added mass; plus the body's axial resistance and its lifting surfaces. A pure
// kernel: state in, forces out (frames in hydro/frames.h).
//
// The terms, one function each in strip_body.cc, in the order StripBody::ForcesIn adds them: per
// strip, then for the body. [N, W]: a force in world x–z; [N/m, z_B]: per length along z_B.
//   HydrostaticAndFroudeKrylovForce: hydrostatic + incident-wave pressure, immersed area [N, W]
//   CrossFlowDragForce: −½ ρ C_D b |w_rel| w_rel on the wetted breadth b [N/m, z_B]
//   DiffractionInertia: a33 × the water's normal rate along the path, WaterRateAlongPath [N/m, z_B]
//   ForwardSpeedForce: STF's U a33 q [N/m, z_B]; ForwardSpeedMoment: −U a33 w_r [N m/m, nose up]
//   RadiationMemoryForce: −μ_i, the memory model's radiation force (StripRadiationIO) [N/m, z_B]
//   RadiationDampingForce: −b33 w_rel, the solver's b33 or ApproximateHeaveDamping's [N/m, z_B]
//   AxialResistance: −½ ρ C_D A (V_wet/V) |u_rel| u_rel along x_B at the hull centre [N, W]
//   LiftingSurfaceLoad: lift and drag of each lifting surface under water [N, W]
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "towsim/hydro/directional_sea.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/irregular_waves.h"
#include "towsim/hydro/lifting_surface.h"
#include "towsim/hydro/rigid_state.h"
#include "towsim/hydro/sea.h"
#include "towsim/hydro/section_clip.h"
#include "towsim/hydro/section_radiation.h"
#include "towsim/hydro/sections.h"
#include "towsim/hydro/waves.h"

namespace towsim::hydro {

/// Hull form: a box (rectangular sections, constant beam and height), an ellipsoid (elliptic
/// sections whose semi-axes follow x²/a² + y²/b² + z²/c² = 1), or strips cut from a closed mesh
/// (StripsFromMesh in hydro/hull_mesh.h; tabulated sections).
enum class HullShape { kBox, kEllipsoid, kMesh };

/// One strip: station x_B of its centre, length, section and the section centre's z_B.
struct Strip {
  double x_B = 0.0;
  double length_m = 0.0;
  double center_z_B = 0.0;
  Section section;
  /// Heave added mass per length per unit fluid density when fully submerged [m²]
  /// (a33 = ρ · this); computed once at Create() for the diffraction term.
  double submerged_added_mass_per_density_m2 = 0.0;
  /// The same in sway (SwayAddedMassPerLength), for the 3-D kernel.
  double submerged_sway_added_mass_per_density_m2 = 0.0;
};

/// Everything a strip body is made of. Immutable once built.
struct StripBodyDef {
  HullShape shape = HullShape::kBox;
  double length_m = 0.0;                                    ///< hull length along x_B (> 0)
  double beam_m = 0.0;                                      ///< largest beam (> 0)
  double height_m = 0.0;                                    ///< largest section height (> 0)
  Eigen::Vector2d hull_center_B = Eigen::Vector2d::Zero();  ///< hull's geometric centre in B
  int strips = 20;                                          ///< number of strips (>= 2)
  double crossflow_drag_coefficient = 1.0;    ///< C_D on the wetted breadth for normal flow
  double axial_drag_coefficient = 0.0;        ///< C_D on `axial_reference_area_m2`
  double axial_reference_area_m2 = 0.0;       ///< reference area for axial drag (0: max section)
  double surge_added_mass_coefficient = 0.0;  ///< A11 = k1 ρ V (Lamb's k1 for the hull)
  bool radiation_damping = true;  ///< heave radiation damping on surface-piercing strips
  /// ω at which the piercing strips' a33(ω) and b33(ω) are taken (> 0); 0: the damping is left
  /// to a memory model (StripRadiationIO) and the added mass is a∞.
  double radiation_frequency_radps = 0.0;
  /// 3-D kernel: with radiation_frequency_radps 0 (heave by memory), the ω > 0 at which the
  /// piercing strips' sway and roll coefficients (a22, a24, a44, b22, b24, b44) are taken; 0:
  /// at radiation_frequency_radps like heave (a∞ and no damping when that is 0 too), so that a
  /// memory model may radiate them (StripRadiationIO's sway spans).
  double sway_roll_frequency_radps = 0.0;
  bool diffraction_inertia = true;  ///< a33 · the water's acceleration (see StripBody)
  /// The forward-speed terms of Salvesen–Tuck–Faltinsen on surface-piercing strips with the 2-D
  /// sections (see StripBody): U a33 q along z_B and the moment −U a33 w_r per length. Off by
  /// default: without STF's transom terms and with no independent forward-speed solution to
  /// check them against, they are for study (docs/hydrodynamics.md).
  bool forward_speed_terms = false;
  /// Viscous roll damping about x_B in the 3-D kernel: −(B1 p + B2 |p| p), p the roll rate
  /// [rad/s]; B1 [N m s], B2 [N m s²] (both >= 0; 0 leaves roll to the sections' radiation).
  double roll_damping_linear_Nms = 0.0;
  double roll_damping_quadratic_Nms2 = 0.0;
  std::vector<LiftingSurfaceDef> surfaces;  ///< wings and fins
  double surface_added_mass_factor = 1.0;   ///< scales the plates' normal added mass
  /// kMesh: the hull's mesh file (body frame, metres). The hydro layer reads no files: whoever
  /// builds the body loads it into mesh_strips (the engine does, with LoadHullMesh).
  std::string mesh_path;
  /// kMesh: the strips, from StripsFromMesh. Create() takes length, beam, height and the hull
  /// centre from them and ignores the parametric fields.
  std::vector<Strip> mesh_strips;
};

/// Rigid-body added-mass terms about the body origin in B (surge, heave, pitch, nose-up sign).
struct AddedMass {
  double a11_kg = 0.0;    ///< surge
  double a33_kg = 0.0;    ///< heave
  double a55_kgm2 = 0.0;  ///< pitch
  double a35_kgm = 0.0;  ///< heave–pitch coupling: F_z = −a33 ẇ − a35 q̇, M = −a35 ẇ − a55 q̇
};

/// Diagnostics and result of one evaluation.
struct StripForces {
  PlanarWrench total;  ///< all hydro forces, moment about the body origin
  Eigen::Vector2d pressure_force_W = Eigen::Vector2d::Zero();  ///< hydrostatic + Froude–Krylov
  Eigen::Vector2d dynamic_force_W = Eigen::Vector2d::Zero();   ///< all the rest (lift, drag, …)
  double surfaces_lift_N = 0.0;                                ///< sum of lifting-surface lift
  double immersed_volume_m3 = 0.0;
};

/// Rigid-body added mass about the body origin in body axes, the 6 × 6 matrix on (u, v, w, p, q,
/// r): the origin's velocity along x_B, y_B, z_B and the angular velocity about them, all
/// right-handed (so q = −the nose-up pitch rate). Symmetric.
struct AddedMass6 {
  Eigen::Matrix<double, 6, 6> matrix = Eigen::Matrix<double, 6, 6>::Zero();
};

/// The 3-D kernel's result: the wrench about the body origin in world components.
struct StripForces3 {
  Wrench total;  ///< all hydro forces, moment about the body origin
  Eigen::Vector3d pressure_force_W = Eigen::Vector3d::Zero();  ///< hydrostatic + Froude–Krylov
  Eigen::Vector3d dynamic_force_W = Eigen::Vector3d::Zero();   ///< all the rest
  double surfaces_lift_N = 0.0;
  double immersed_volume_m3 = 0.0;
};

/// The radiation of surface-piercing strips by a memory model (Cummins, hydro/radiation_memory.h)
/// instead of a constant b33: the caller supplies each strip's radiation force per length μ_i
/// from the history of its velocities (the force on the strip is −μ_i along z_B), and receives
/// each strip's normal velocity relative to the water, w_rel,i (0 for strips that are dry or
/// fully submerged), to add to that history. The spans have one entry per strip.
///
/// The 3-D kernel also radiates sway and roll by memory when sway_relative_velocity is given
/// (the planar kernel refuses it): it hands out, per strip, the sway velocity of the strip's calm
/// waterline point O relative to the waves' orbital motion, v_O,i (0 where the strip has no
/// solved section, or is dry or fully submerged), and the roll rate p; and, if given, applies each
/// strip's sway force μ2,i [N/m] (−μ2,i along y_B at O) and roll moment μ4,i [N m/m] (−μ4,i about
/// x_B). The body's sections must then hold a∞ in sway and roll
/// (StripBodyDef::sway_roll_frequency_radps and radiation_frequency_radps 0), or the kernel throws.
/// With the force spans empty the kernel only hands out the velocities: the caller applies the
/// memory itself (BodyMemoryTerm, engine/strip_memory.h, as one wrench on the body).
struct StripRadiationIO {
  std::span<const double> force_per_length;        ///< μ_i [N/m]; empty: no memory force
  std::span<double> relative_velocity;             ///< out: w_rel,i [m/s]
  std::span<const double> sway_force_per_length;   ///< μ2,i [N/m]; empty: none applied
  std::span<const double> roll_moment_per_length;  ///< μ4,i [N m/m]; with the sway forces
  std::span<double> sway_relative_velocity;        ///< out: v_O,i [m/s]; empty: no sway memory
  double roll_rate_radps = 0.0;                    ///< out: p [rad/s], right-handed about x_B
};

/// The distinct sections of a body's strips that pierce the calm surface at a level pose, as
/// contours for the 2-D radiation solver (ExtrapolatedSectionRadiation), and per strip the index
/// of its section (−1: dry or fully submerged at rest).
struct CalmPiercingSections {
  std::vector<SectionContour> contours;
  std::vector<int> strip_section;
};

/// A validated strip body. Build with Create(); evaluate with Forces() (no allocation).
///
/// Surface-piercing strips have two models. Created alone, a body uses the approximate sections
/// of hydro/sections.h: Lewis-form a∞ in its mass, Tasai's low-frequency b33 on the velocity
/// relative to the water, and no diffraction inertia — kept for hosts and tests that use them.
/// WithSectionRadiation(heave) gives it the 2-D radiation solver's a33(ω) and b33(ω) of each
/// strip's calm-water section at radiation_frequency_radps (a∞ when that is 0), applied in the
/// relative-motion form of Salvesen–Tuck–Faltinsen strip theory: the strip's force per length
/// along z_B is −a33 (ẇ − Dw_f/Dt) − b33 (w − w_f), the water's velocity w_f and its rate of
/// change Dw_f/Dt taken at the immersed centroid as the strip moves through the wave. The
/// −a33 ẇ part is the added mass the caller puts into the body's mass (AddedMassAt); the
/// rest, the diffraction force a33 Dw_f/Dt + b33 w_f with the damping of the body's own motion,
/// is in Forces(). With forward_speed_terms, Forces() adds what the strip's forward speed U
/// (its velocity along x_B) makes of the operator −(∂/∂t − U ∂/∂x)[a33 w_r] on a section the
/// water sees pass by, beyond those terms: U a33 q along z_B (q the nose-up pitch rate) and the
/// nose-up moment −U a33 w_r per length — STF's speed-dependent couplings (B35 = U A33,
/// B53 = −U A33, the U²/ω² A33 of A55 and the (U/iω) F3 of the pitch excitation), without the
/// transom terms. In the memory model they take a∞.
class StripBody {
 public:
  /// Validates `def` and cuts the hull into strips. Throws std::invalid_argument naming the field.
  static StripBody Create(const StripBodyDef& def);

  const StripBodyDef& def() const { return def_; }
  const std::vector<Strip>& strips() const { return strips_; }
  /// Hull volume as the sum of strip volumes [m³] (computed once at Create()).
  double Volume() const { return volume_m3_; }

  /// Hydrodynamic forces on the body in state `s` at time t in wave field `w`. Sections are
  /// treated as vertical (small-pitch strip theory: each strip's waterline is the incident
  /// surface η at the strip's world x).
  StripForces Forces(const PlanarState& s, const RegularWave& w, double t_s) const;
  /// The same in an irregular sea.
  StripForces Forces(const PlanarState& s, const IrregularWave& w, double t_s) const;
  /// The same in whichever sea `sea` holds; with `radiation`, the memory model's exchange.
  StripForces Forces(const PlanarState& s, const Sea& sea, double t_s,
                     StripRadiationIO* radiation = nullptr) const;

  /// Hydrodynamic forces in three dimensions on the body in state `s` at time t in the sea `sea`
  /// (hydro/strip_body_3d.cc has the terms): each strip's section, normal to x_B, is cut by the
  /// local incident surface as a straight waterline across it (the surface's height and slope
  /// at the section centre's vertical), so heel and trim immerse it as they do; the pressure
  /// force on the immersed part with a two-point rule in the vertical; cross-flow drag, the
  /// diffraction inertia and the radiation damping in sway and heave (and roll for sections
  /// with the solver's coefficients) on the velocity relative to the water (current included);
  /// the axial resistance, the lifting surfaces in three dimensions and the viscous roll
  /// damping. `column` is the caller's workspace for the sea (allocated once). At y = 0 with no
  /// roll or yaw this is the planar Forces up to the differences its comment lists.
  StripForces3 Forces(const RigidState& s, const DirectionalSea& sea, double t_s,
                      DirectionalSea::Column* column, StripRadiationIO* radiation = nullptr) const;

  /// The 6 × 6 added mass about the body origin at a pose in calm water (AddedMass6): heave as
  /// AddedMassAt (planar), sway and roll from the solver's sections where the body has them
  /// (WithSectionRadiation) and the submerged sections' double-body values, the plates' normal
  /// added mass along their normals, surge k1 ρ V.
  AddedMass6 AddedMass6At(const RigidState& s, double density_kgpm3) const;

  /// Added mass at a pose in calm water: strips use the waterline that pose gives them;
  /// lifting surfaces add their plates' normal added mass when their centre is submerged.
  AddedMass AddedMassAt(const PlanarState& s, double density_kgpm3) const;

  /// Heave z of the body origin at which the body, level in calm water, displaces `mass_kg`.
  /// Throws std::invalid_argument if the hull cannot float that mass.
  double FloatingHeave(double mass_kg, double density_kgpm3) const;

  /// The sections of the strips that pierce the calm surface with the body level and its
  /// origin at height heave_z_m, as contours of about `panels` panels.
  CalmPiercingSections PiercingSectionsAt(double heave_z_m,
                                          int panels = kDefaultSectionPanels) const;

  /// This body with the 2-D radiation solver's coefficients for its strips that pierce the calm
  /// surface at a level pose with the origin at heave_z_m (usually FloatingHeave): each distinct
  /// section solved once (ExtrapolatedSectionRadiation) at def().radiation_frequency_radps and at
  /// infinite frequency. The coefficients are those of the calm pose at every pose (linear strip
  /// theory), and AddedMassAt takes them whatever its pose and density arguments. Throws
  /// std::invalid_argument for ρ or g <= 0.
  StripBody WithSectionRadiation(double heave_z_m, double density_kgpm3, double gravity_mps2) const;
  /// True once WithSectionRadiation has given the body its section coefficients.
  bool has_section_radiation() const { return !strip_radiation_.empty(); }
  /// Per strip: the coefficients at the radiation frequency (all zero for strips that do not
  /// pierce the calm surface); empty without WithSectionRadiation.
  std::span<const SectionRadiation> strip_section_radiation() const { return strip_radiation_; }
  /// Per strip: the infinite-frequency coefficients; empty without WithSectionRadiation.
  std::span<const SectionRadiation> strip_section_radiation_infinite() const {
    return strip_radiation_infinite_;
  }

 private:
  // The memory model's exchange: checks one entry per strip (without building the message
  // unless it fails: Forces must not allocate) and clears the relative velocities. True when
  // the caller supplies the memory force.
  static bool ResetRadiationExchange(StripRadiationIO* radiation, size_t strips);
  // The same for the 3-D kernel's sway and roll: true when the caller supplies their memory
  // forces (and the body's sections hold a∞ in sway and roll, else it throws).
  bool ResetSwayRollExchange(StripRadiationIO* radiation) const;
  // The kernel, for either wave field type (both instantiated in strip_body.cc).
  template <class Wave>
  StripForces ForcesIn(const PlanarState& s, const Wave& wave, double t_s,
                       StripRadiationIO* radiation) const;

  StripBodyDef def_;
  std::vector<Strip> strips_;
  std::vector<SectionRadiation> strip_radiation_;           // at the radiation frequency
  std::vector<SectionRadiation> strip_radiation_infinite_;  // at infinite frequency
  std::vector<char> strip_pierces_;                         // 1: coefficients from the solver
  std::vector<double> strip_waterline_zeta_;    // the calm waterline's ζ on piercing strips
  std::vector<SectionPolygon> strip_polygons_;  // each strip's section as a polygon (3-D kernel)
  double axial_area_m2_ = 0.0;
  double volume_m3_ = 0.0;
};

/// Normal added mass of a flat plate of chord c and span b moving normal to itself:
/// ρ π c² b / 4 · A/√(1 + A²), A = b/c — the 2-D strip value for long plates, tending to the
/// slender-wing value ρ π b² c / 4 as A → 0.
double PlateAddedMass(double area_m2, double span_m, double density_kgpm3);

}  // namespace towsim::hydro
