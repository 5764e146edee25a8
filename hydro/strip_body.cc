#include "towsim/hydro/strip_body.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

bool Finite(double v) { return std::isfinite(v); }

bool SameSection(const Section& a, const Section& b) {
  return a.shape == b.shape && a.beam_m == b.beam_m && a.height_m == b.height_m &&
         a.breadth_m == b.breadth_m;
}

// ---------------------------------------------------------------------------------------------
// Where things are. Monogram names: Bo is the body origin, S a strip's section centre, C the
// immersed centroid of its section, H the hull centre, A a lifting surface's aerodynamic centre;
// p_BoS_W is the position of S from Bo and v_WS the velocity of S, both in world components;
// Bx_W and Bz_W are the body's axes x_B and z_B in the world.

// The body's axes for pitch θ, with cos θ and sin θ taken once. ToWorld is BodyToWorld
// (hydro/frames.h): the same expression, the same bits.
struct BodyAxes {
  explicit BodyAxes(double pitch_rad) : cos_th(std::cos(pitch_rad)), sin_th(std::sin(pitch_rad)) {}
  // A body-frame offset (x_B, z_B) [m] in world x–z components [m].
  Eigen::Vector2d ToWorld(double x_B, double z_B) const {
    return {cos_th * x_B - sin_th * z_B, sin_th * x_B + cos_th * z_B};
  }
  const double cos_th, sin_th;
  const Eigen::Vector2d Bz_W = ToWorld(0.0, 1.0);  // z_B, the strips' normal
  const Eigen::Vector2d Bx_W = ToWorld(1.0, 0.0);  // x_B, the hull's axis
};

// A strip S in the incident wave: where it is, how deep its section sits below the local
// incident surface η (sections treated as vertical), and the wave at its immersed centroid C.
// The wave's phase on S's world vertical is computed once (the column) for all its queries.
template <class Wave>
struct StripInWave {
  Eigen::Vector2d p_BoS_W = Eigen::Vector2d::Zero();  // S from the body origin [m, world]
  Eigen::Vector2d p_WS = Eigen::Vector2d::Zero();     // S in the world [m]
  typename Wave::Column column;                       // the wave on S's world vertical
  ImmersedSection immersed;                           // area 0: the strip is dry
  // Only when wet: C from the body origin, as C sits in the tilted section [m, world], and the
  // wave at C's height on S's vertical.
  Eigen::Vector2d p_BoC_W = Eigen::Vector2d::Zero();
  typename Wave::Point at_C;
};

template <class Wave>
StripInWave<Wave> LocateStrip(const Strip& s, const Eigen::Vector2d& p_WBo, const BodyAxes& axes,
                              const Wave& wave, double t) {
  StripInWave<Wave> S;
  S.p_BoS_W = axes.ToWorld(s.x_B, s.center_z_B);
  S.p_WS = p_WBo + S.p_BoS_W;
  S.column = wave.ColumnAt(S.p_WS.x(), t);
  S.immersed = Immerse(s.section, S.column.eta_m - S.p_WS.y());
  if (S.immersed.area_m2 <= 0.0) return S;
  // The pressures are taken on the strip's world vertical (at C's height z_WC), but the force
  // acts at C as it sits in the tilted section (p_BoC_W): that arm puts the centre of buoyancy
  // at its height KB, so pitch restores with ρ g V GM_L (GM_L = KB + BM_L − KG). On the vertical
  // through S the restoring would use the section centre's height instead (6 % too stiff for a
  // 10 × 4 × 2 m barge; tests/engine/seakeeping_verification_test.cc).
  const double z_WC = S.p_WS.y() + S.immersed.centroid_zeta_m;
  S.p_BoC_W = axes.ToWorld(s.x_B, s.center_z_B + S.immersed.centroid_zeta_m);
  S.at_C = wave.PointAt(S.column, z_WC);
  return S;
}

// The model of a wet strip's section: fully submerged (double-body added mass, no radiation),
// surface-piercing with the 2-D radiation solver's coefficients (WithSectionRadiation), or
// surface-piercing with the approximate sections of hydro/sections.h (Lewis a∞, Tasai b33).
enum class SectionModel { kSubmerged, kSolved, kApproximate };

// The model of a wet strip's section as immersed now; `solved`: the strip has the solver's
// coefficients (it pierces the calm surface at rest).
SectionModel ModelOf(const ImmersedSection& im, bool solved) {
  if (im.fully_submerged) return SectionModel::kSubmerged;
  return solved ? SectionModel::kSolved : SectionModel::kApproximate;
}

// ---------------------------------------------------------------------------------------------
// The hydrodynamic terms, one function each, in the order ForcesIn adds them. Strip terms along
// the strip's normal z_B are per length [N/m]; ForcesIn multiplies their sum by the strip length.

// Hydrostatic + Froude–Krylov force on strip S [N, world x–z]: −∫∫∇p dA over the immersed area
// below the incident surface, times the strip length, with the total (hydrostatic + incident
// wave) pressure p. The vertical part is exact for rectangles, B (p_bottom − p_top); otherwise,
// and for the horizontal part, the pressure gradient at C times the area (exact for
// hydrostatics, O((k d)³) for the wave part). Acts at C (StripInWave::p_BoC_W).
template <class Wave>
Eigen::Vector2d HydrostaticAndFroudeKrylovForce(const Wave& wave, const Strip& s,
                                                const StripInWave<Wave>& S) {
  const ImmersedSection& im = S.immersed;
  const Vec2 grad_pressure_W = wave.PressureGradient(S.at_C);  // [Pa/m]
  Eigen::Vector2d F_W(-grad_pressure_W.x() * im.area_m2, -grad_pressure_W.y() * im.area_m2);
  if (s.section.shape == SectionShape::kRectangle) {
    const double pressure_bottom_Pa =
        wave.TotalPressure(wave.PointAt(S.column, S.p_WS.y() + im.bottom_zeta_m));
    const double pressure_top_Pa =
        im.fully_submerged ? wave.TotalPressure(wave.PointAt(S.column, S.p_WS.y() + im.top_zeta_m))
                           : 0.0;
    F_W.y() = s.section.beam_m * (pressure_bottom_Pa - pressure_top_Pa);
  }
  F_W *= s.length_m;
  return F_W;
}

// Cross-flow drag per length [N/m along z_B]: −½ ρ C_D b |w_rel| w_rel, w_rel the strip's
// velocity relative to the water along z_B [m/s] and b the wetted breadth (the beam once the
// water is at or above the section's centre, the breadth at the waterline below it).
double CrossFlowDragForce(double rho, double drag_coefficient, const Section& section,
                          const ImmersedSection& im, double w_rel) {
  const double breadth = im.top_zeta_m >= 0.0 ? section.beam_m : BreadthAt(section, im.top_zeta_m);
  return -(0.5 * rho * drag_coefficient * breadth * std::abs(w_rel) * w_rel);
}

// Diffraction inertia of a section in relative-motion form [N/m along z_B]: its added mass a
// [kg/m] times the rate at which the water's normal velocity changes along the strip's path
// [m/s²] (WaterRateAlongPath · z_B).
double DiffractionInertia(double added_mass_per_length, double water_normal_rate) {
  return added_mass_per_length * water_normal_rate;
}

// The water's velocity as it changes along the path of a point moving at world x velocity v_x
// [m/s², world x–z]: ∂u/∂t + v_x ∂u/∂x (linear: the vertical convection is of second order).
template <class Wave>
Vec2 WaterRateAlongPath(const Wave& wave, const typename Wave::Point& at, double v_x) {
  return wave.Acceleration(at) + v_x * wave.VelocityGradientX(at);
}

// Forward-speed terms of a section moving forward at u [m/s] along x_B through the water (STF's
// main terms): the force per length U a33 q along z_B [N/m], q the nose-up pitch rate [rad/s],
// and the nose-up moment per length −U a33 w_r [N m/m].
double ForwardSpeedForce(double added_mass_per_length, double u, double pitch_rate) {
  return u * added_mass_per_length * pitch_rate;
}
double ForwardSpeedMoment(double added_mass_per_length, double u, double w_rel) {
  return -u * added_mass_per_length * w_rel;
}

// Radiation damping with a constant coefficient [N/m along z_B]: −b33 w_rel, b33 [N s/m²] the
// section's heave damping at the radiation frequency (the 2-D solver's, or
// ApproximateHeaveDamping's) and w_rel the strip's velocity relative to the water along z_B.
double RadiationDampingForce(double b33, double w_rel) { return -b33 * w_rel; }

// Radiation by the memory model (StripRadiationIO) [N/m along z_B]: −μ_i, the caller's
// convolution of the strip's relative-velocity history.
double RadiationMemoryForce(double force_per_length) { return -force_per_length; }

// Axial resistance on the immersed fraction of the hull [N, world x–z, along x_B], and its
// nose-up moment about the body origin [N m]: −½ ρ C_D A (V_wet/V) |u_rel| u_rel x_B at the hull
// centre H, u_rel = H's velocity relative to the water along x_B [m/s].
template <class Wave>
PlanarWrench AxialResistance(const StripBodyDef& def, double reference_area_m2,
                             double immersed_fraction, const PlanarState& st, const BodyAxes& axes,
                             const Wave& wave, double t) {
  const double rho = wave.density_kgpm3();
  const Eigen::Vector2d p_BoH_W = axes.ToWorld(def.hull_center_B.x(), def.hull_center_B.y());
  const Eigen::Vector2d p_WH = st.position_W + p_BoH_W;
  const Eigen::Vector2d v_WH = PointVelocity(st.velocity_W, st.pitch_rate_radps, p_BoH_W);
  const double u_rel = (v_WH - wave.Velocity(p_WH.x(), p_WH.y(), t)).dot(axes.Bx_W);
  PlanarWrench out;
  out.force_W = -0.5 * rho * def.axial_drag_coefficient * reference_area_m2 * immersed_fraction *
                std::abs(u_rel) * u_rel * axes.Bx_W;
  out.moment_Nm = NoseUpMoment(p_BoH_W, out.force_W);
  return out;
}

// Lift and drag of one lifting surface (ComputeLiftingSurfaceForce, hydro/lifting_surface.h)
// whose aerodynamic centre A is under water [N, world x–z], with its lift [N] and its nose-up
// moment about the body origin [N m]; `wet` false (and nothing else set) when A is dry.
struct SurfaceLoad {
  bool wet = false;
  PlanarWrench wrench;
  double lift_N = 0.0;
};
template <class Wave>
SurfaceLoad LiftingSurfaceLoad(const LiftingSurfaceDef& ls, const PlanarState& st,
                               const BodyAxes& axes, const Wave& wave, double t) {
  SurfaceLoad out;
  const Eigen::Vector2d p_BoA_W = axes.ToWorld(ls.center_B.x(), ls.center_B.y());
  const Eigen::Vector2d p_WA = st.position_W + p_BoA_W;
  const typename Wave::Point at_A = wave.PointAt(wave.ColumnAt(p_WA.x(), t), p_WA.y());
  if (!at_A.wet) return out;
  const Eigen::Vector2d v_WA = PointVelocity(st.velocity_W, st.pitch_rate_radps, p_BoA_W);
  const LiftingSurfaceForce lf =
      ComputeLiftingSurfaceForce(ls, st.pitch_rad, v_WA, wave.Velocity(at_A), wave.density_kgpm3());
  out.wet = true;
  out.wrench.force_W = lf.force_W;
  out.wrench.moment_Nm = NoseUpMoment(p_BoA_W, lf.force_W);
  out.lift_N = lf.lift_N;
  return out;
}

}  // namespace

double PlateAddedMass(double area, double span, double rho) {
  if (area <= 0.0 || span <= 0.0) return 0.0;
  const double chord = area / span;
  const double aspect = span / chord;
  return rho * kPi * chord * chord * span / 4.0 * aspect / std::sqrt(1.0 + aspect * aspect);
}

// The radiation exchange of the memory model: checks one entry per strip (without building the
// message unless it fails: Forces must not allocate) and clears the relative velocities (0 for
// strips that stay dry or fully submerged). True when the caller supplies the memory force.
bool StripBody::ResetRadiationExchange(StripRadiationIO* radiation, size_t strips) {
  if (!radiation) return false;
  const bool memory = !radiation->force_per_length.empty();
  if (radiation->relative_velocity.size() != strips ||
      (memory && radiation->force_per_length.size() != strips)) {
    throw std::invalid_argument("StripRadiationIO: one entry per strip (" + std::to_string(strips) +
                                ")");
  }
  for (double& v : radiation->relative_velocity) v = 0.0;
  return memory;
}

bool StripBody::ResetSwayRollExchange(StripRadiationIO* radiation) const {
  if (!radiation || radiation->sway_relative_velocity.empty()) return false;
  const size_t n = strips_.size();
  const bool forces = !radiation->sway_force_per_length.empty();
  if (radiation->sway_relative_velocity.size() != n ||
      (forces && (radiation->sway_force_per_length.size() != n ||
                  radiation->roll_moment_per_length.size() != n))) {
    throw std::invalid_argument("StripRadiationIO: one sway and roll entry per strip (" +
                                std::to_string(n) + ")");
  }
  if (def_.radiation_frequency_radps > 0.0 || def_.sway_roll_frequency_radps > 0.0) {
    throw std::invalid_argument(
        "StripRadiationIO: sway and roll by memory need the sections' a∞ "
        "(radiation_frequency_radps and sway_roll_frequency_radps 0)");
  }
  for (double& v : radiation->sway_relative_velocity) v = 0.0;
  radiation->roll_rate_radps = 0.0;
  return true;
}

StripBody StripBody::Create(const StripBodyDef& def) {
  StripBodyDef d = def;
  if (d.shape == HullShape::kMesh) {
    // The hull's dimensions from its strips: length, largest beam and height, and the centre of
    // their x extent and z extent (axial drag acts there; FloatingHeave searches around it).
    Require(!d.mesh_strips.empty(), "hull.mesh: the mesh hull has no strips");
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double x0 = kInf, x1 = -kInf, z0 = kInf, z1 = -kInf;
    d.beam_m = d.height_m = 0.0;
    for (const Strip& s : d.mesh_strips) {
      Require(Finite(s.x_B) && Finite(s.length_m) && s.length_m > 0.0 && Finite(s.center_z_B),
              "hull.mesh: bad strip");
      x0 = std::min(x0, s.x_B - 0.5 * s.length_m);
      x1 = std::max(x1, s.x_B + 0.5 * s.length_m);
      if (s.section.height_m > 0.0) {
        z0 = std::min(z0, s.center_z_B - 0.5 * s.section.height_m);
        z1 = std::max(z1, s.center_z_B + 0.5 * s.section.height_m);
      }
      d.beam_m = std::max(d.beam_m, s.section.beam_m);
      d.height_m = std::max(d.height_m, s.section.height_m);
    }
    Require(z1 > z0, "hull.mesh: the mesh hull has no volume");
    d.length_m = x1 - x0;
    d.hull_center_B = {0.5 * (x0 + x1), 0.5 * (z0 + z1)};
    d.strips = static_cast<int>(d.mesh_strips.size());
  }
  Require(Finite(d.length_m) && d.length_m > 0.0, "hull.length must be > 0");
  Require(Finite(d.beam_m) && d.beam_m > 0.0, "hull.beam must be > 0");
  Require(Finite(d.height_m) && d.height_m > 0.0, "hull.height must be > 0");
  Require(d.strips >= 2 && d.strips <= 100000, "hull.strips must be in [2, 100000]");
  Require(Finite(d.crossflow_drag_coefficient) && d.crossflow_drag_coefficient >= 0.0,
          "crossflow_drag_coefficient must be >= 0");
  Require(Finite(d.axial_drag_coefficient) && d.axial_drag_coefficient >= 0.0,
          "axial_drag_coefficient must be >= 0");
  Require(Finite(d.axial_reference_area_m2) && d.axial_reference_area_m2 >= 0.0,
          "axial_reference_area must be >= 0");
  Require(Finite(d.radiation_frequency_radps) && d.radiation_frequency_radps >= 0.0,
          "radiation frequency must be >= 0");
  Require(Finite(d.sway_roll_frequency_radps) && d.sway_roll_frequency_radps >= 0.0,
          "sway-roll radiation frequency must be >= 0");
  Require(Finite(d.surface_added_mass_factor) && d.surface_added_mass_factor >= 0.0,
          "surface added_mass_factor must be >= 0");
  Require(Finite(d.roll_damping_linear_Nms) && d.roll_damping_linear_Nms >= 0.0,
          "roll_damping_linear must be >= 0");
  Require(Finite(d.roll_damping_quadratic_Nms2) && d.roll_damping_quadratic_Nms2 >= 0.0,
          "roll_damping_quadratic must be >= 0");
  for (size_t i = 0; i < d.surfaces.size(); ++i) {
    const LiftingSurfaceDef& s = d.surfaces[i];
    const std::string at = "surfaces[" + std::to_string(i) + "].";
    Require(Finite(s.area_m2) && s.area_m2 > 0.0, at + "area must be > 0");
    Require(Finite(s.span_m) && s.span_m > 0.0, at + "span must be > 0");
    Require(Finite(s.center_B.x()) && Finite(s.center_B.y()) && Finite(s.center_y_B_m),
            at + "position must be finite");
    Require(Finite(s.incidence_rad), at + "incidence must be finite");
    Require(Finite(s.section_lift_slope_per_rad) && s.section_lift_slope_per_rad > 0.0,
            at + "section_lift_slope must be > 0");
    Require(Finite(s.zero_lift_drag) && s.zero_lift_drag >= 0.0, at + "zero_lift_drag >= 0");
    Require(Finite(s.oswald_efficiency) && s.oswald_efficiency > 0.0, at + "oswald_efficiency > 0");
    Require(Finite(s.stall_angle_rad) && s.stall_angle_rad > 0.0, at + "stall_angle must be > 0");
  }
  StripBody b;
  b.def_ = d;
  // Equal-length strips; each takes the section at its mid-station.
  const double dx = d.length_m / d.strips;
  b.strips_.reserve(d.strips);
  if (d.shape == HullShape::kMesh) b.strips_ = d.mesh_strips;
  for (int i = 0; i < d.strips && d.shape != HullShape::kMesh; ++i) {
    const double xi = -0.5 * d.length_m + (i + 0.5) * dx;  // relative to the hull centre
    Strip s;
    s.x_B = d.hull_center_B.x() + xi;
    s.length_m = dx;
    s.center_z_B = d.hull_center_B.y();
    if (d.shape == HullShape::kBox) {
      s.section = {SectionShape::kRectangle, d.beam_m, d.height_m};
    } else {
      // Ellipsoid: the section at xi has semi-axes scaled by √(1 − (2xi/L)²); strips use the
      // mean section area over their length so the strip volumes sum to the ellipsoid's.
      const double u0 = (xi - 0.5 * dx) / (0.5 * d.length_m);
      const double u1 = (xi + 0.5 * dx) / (0.5 * d.length_m);
      const double mean_sq = 1.0 - (u1 * u1 * u1 - u0 * u0 * u0) / (3.0 * (u1 - u0));
      const double f = std::sqrt(std::max(0.0, mean_sq));
      s.section = {SectionShape::kEllipse, d.beam_m * f, d.height_m * f};
    }
    b.strips_.push_back(s);
  }
  double max_area = 0.0;
  for (const Strip& s : b.strips_) max_area = std::max(max_area, SectionArea(s.section));
  b.axial_area_m2_ = d.axial_reference_area_m2 > 0.0 ? d.axial_reference_area_m2 : max_area;
  for (Strip& s : b.strips_) {
    b.volume_m3_ += SectionArea(s.section) * s.length_m;
    // The submerged value does not depend on depth: any waterline above the section will do.
    s.submerged_added_mass_per_density_m2 =
        HeaveAddedMassPerLength(s.section, s.section.height_m, 1.0);
    s.submerged_sway_added_mass_per_density_m2 = SwayAddedMassPerLength(s.section, 1.0);
    b.strip_polygons_.push_back(MakeSectionPolygon(s.section));
  }
  return b;
}

// The kernel as an outline, one call per term above: per wet strip the pressure force at its
// immersed centroid and the terms along its normal summed per length, then the hull's axial
// resistance and the lifting surfaces. Each accumulator adds in the same order as ever (results
// pinned bit for bit by Run.SameSceneSameBytes).
template <class Wave>
StripForces StripBody::ForcesIn(const PlanarState& st, const Wave& wave, double t,
                                StripRadiationIO* radiation) const {
  const double rho = wave.density_kgpm3();
  const double g = wave.gravity_mps2();
  const double q = st.pitch_rate_radps;
  const BodyAxes axes(st.pitch_rad);
  // Constant-b33 radiation damping, and the approximate sections' b33 of the hull's widest
  // waterline; the memory model's exchange, checked and cleared.
  const bool radiating = def_.radiation_damping && def_.radiation_frequency_radps > 0.0;
  const HeaveRadiationDamping b33_at_beam(radiating ? def_.beam_m : 0.0,
                                          def_.radiation_frequency_radps, rho, g);
  const bool memory = ResetRadiationExchange(radiation, strips_.size());
  if (radiation && !radiation->sway_relative_velocity.empty()) {
    throw std::invalid_argument("StripRadiationIO: the planar kernel has no sway or roll memory");
  }

  StripForces out;
  double volume = 0.0;
  for (size_t i = 0; i < strips_.size(); ++i) {
    const Strip& s = strips_[i];
    const StripInWave<Wave> S = LocateStrip(s, st.position_W, axes, wave, t);
    if (S.immersed.area_m2 <= 0.0) continue;  // dry
    volume += S.immersed.area_m2 * s.length_m;
    const SectionModel model =
        ModelOf(S.immersed, !strip_pierces_.empty() && strip_pierces_[i] != 0);

    const Eigen::Vector2d F_p_W = HydrostaticAndFroudeKrylovForce(wave, s, S);
    out.pressure_force_W += F_p_W;
    out.total.moment_Nm += NoseUpMoment(S.p_BoC_W, F_p_W);

    // The rest acts along z_B at S, per length, on S's velocity relative to the water at C.
    const Eigen::Vector2d v_WS = PointVelocity(st.velocity_W, q, S.p_BoS_W);
    const double w_rel = (v_WS - wave.Velocity(S.at_C)).dot(axes.Bz_W);
    double f_n = 0.0;  // [N/m]
    f_n += CrossFlowDragForce(rho, def_.crossflow_drag_coefficient, s.section, S.immersed, w_rel);
    if (def_.diffraction_inertia && model != SectionModel::kApproximate) {
      const double a33 = model == SectionModel::kSubmerged
                             ? rho * s.submerged_added_mass_per_density_m2
                             : strip_radiation_[i].a33;
      f_n += DiffractionInertia(a33, WaterRateAlongPath(wave, S.at_C, v_WS.x()).dot(axes.Bz_W));
    }
    if (def_.forward_speed_terms && model == SectionModel::kSolved) {
      const double u = v_WS.dot(axes.Bx_W);  // S's forward speed along x_B
      f_n += ForwardSpeedForce(strip_radiation_[i].a33, u, q);
      out.total.moment_Nm += ForwardSpeedMoment(strip_radiation_[i].a33, u, w_rel) * s.length_m;
    }
    if (model != SectionModel::kSubmerged) {
      if (radiation) {
        radiation->relative_velocity[i] = w_rel;  // this step's, for the memory's history
        if (memory) f_n += RadiationMemoryForce(radiation->force_per_length[i]);
      } else if (radiating) {
        const double b33 =
            model == SectionModel::kSolved
                ? strip_radiation_[i].b33
                : b33_at_beam.PerLengthAt(S.immersed.waterline_beam_m, S.immersed.draft_m);
        f_n += RadiationDampingForce(b33, w_rel);
      }
    }
    const Eigen::Vector2d F_n_W = f_n * s.length_m * axes.Bz_W;
    out.dynamic_force_W += F_n_W;
    out.total.moment_Nm += NoseUpMoment(S.p_BoS_W, F_n_W);
  }
  out.immersed_volume_m3 = volume;

  if (def_.axial_drag_coefficient > 0.0 && volume > 0.0 && Volume() > 0.0) {
    const PlanarWrench axial =
        AxialResistance(def_, axial_area_m2_, volume / Volume(), st, axes, wave, t);
    out.dynamic_force_W += axial.force_W;
    out.total.moment_Nm += axial.moment_Nm;
  }
  for (const LiftingSurfaceDef& ls : def_.surfaces) {
    const SurfaceLoad surface = LiftingSurfaceLoad(ls, st, axes, wave, t);
    if (!surface.wet) continue;
    out.dynamic_force_W += surface.wrench.force_W;
    out.surfaces_lift_N += surface.lift_N;
    out.total.moment_Nm += surface.wrench.moment_Nm;
  }
  out.total.force_W = out.pressure_force_W + out.dynamic_force_W;
  return out;
}

StripForces StripBody::Forces(const PlanarState& st, const RegularWave& wave, double t) const {
  return ForcesIn(st, wave, t, nullptr);
}

StripForces StripBody::Forces(const PlanarState& st, const IrregularWave& wave, double t) const {
  return ForcesIn(st, wave, t, nullptr);
}

StripForces StripBody::Forces(const PlanarState& st, const Sea& sea, double t,
                              StripRadiationIO* radiation) const {
  return sea.is_irregular() ? ForcesIn(st, sea.irregular(), t, radiation)
                            : ForcesIn(st, sea.regular(), t, radiation);
}

AddedMass StripBody::AddedMassAt(const PlanarState& st, double rho) const {
  AddedMass a;
  const double th = st.pitch_rad;
  for (size_t i = 0; i < strips_.size(); ++i) {
    const Strip& s = strips_[i];
    const Eigen::Vector2d p_WS = st.position_W + BodyToWorld(th, {s.x_B, s.center_z_B});
    const bool solved = !strip_pierces_.empty() && strip_pierces_[i];
    const double m =
        (solved ? strip_radiation_[i].a33 : HeaveAddedMassPerLength(s.section, -p_WS.y(), rho)) *
        s.length_m;
    a.a33_kg += m;
    a.a35_kgm += m * s.x_B;
    a.a55_kgm2 += m * s.x_B * s.x_B;
  }
  for (const LiftingSurfaceDef& ls : def_.surfaces) {
    const Eigen::Vector2d p_WA = st.position_W + BodyToWorld(th, ls.center_B);
    if (p_WA.y() > 0.0) continue;
    const double m = def_.surface_added_mass_factor * PlateAddedMass(ls.area_m2, ls.span_m, rho);
    a.a33_kg += m;
    a.a35_kgm += m * ls.center_B.x();
    a.a55_kgm2 += m * ls.center_B.x() * ls.center_B.x();
  }
  a.a11_kg = def_.surge_added_mass_coefficient * rho * Volume();
  return a;
}

CalmPiercingSections StripBody::PiercingSectionsAt(double heave_z, int panels) const {
  CalmPiercingSections out;
  std::vector<std::pair<const Section*, double>> keys;  // distinct (section, waterline ζ)
  for (const Strip& s : strips_) {
    const double h = -(heave_z + s.center_z_B);
    const double half = 0.5 * s.section.height_m;
    if (!(h > -half && h < half) || s.section.beam_m <= 0.0 || BreadthAt(s.section, h) <= 0.0) {
      out.strip_section.push_back(-1);
      continue;
    }
    size_t k = 0;
    while (k < keys.size() && !(keys[k].second == h && SameSection(*keys[k].first, s.section))) {
      ++k;
    }
    if (k == keys.size()) {
      keys.emplace_back(&s.section, h);
      out.contours.push_back(ImmersedHalfContour(s.section, h, panels));
    }
    out.strip_section.push_back(static_cast<int>(k));
  }
  return out;
}

StripBody StripBody::WithSectionRadiation(double heave_z, double rho, double g) const {
  Require(Finite(heave_z), "WithSectionRadiation: heave must be finite");
  Require(Finite(rho) && rho > 0.0 && Finite(g) && g > 0.0,
          "WithSectionRadiation: density and gravity must be > 0");
  const CalmPiercingSections sections = PiercingSectionsAt(heave_z);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double w = def_.radiation_frequency_radps > 0.0 ? def_.radiation_frequency_radps : kInf;
  // Heave by memory (w infinite) with sway and roll at their own frequency: a33 = a∞ and no b33,
  // the sway-roll block solved at that frequency.
  const double w_sr =
      w == kInf && def_.sway_roll_frequency_radps > 0.0 ? def_.sway_roll_frequency_radps : w;
  std::vector<SectionRadiation> at_w, at_inf;
  for (const SectionContour& c : sections.contours) {
    at_inf.push_back(ExtrapolatedSectionRadiation(c, kInf, rho, g));
    at_w.push_back(w == kInf ? at_inf.back() : ExtrapolatedSectionRadiation(c, w, rho, g));
    if (w_sr != w) {
      const SectionRadiation sr = ExtrapolatedSectionRadiation(c, w_sr, rho, g);
      SectionRadiation& r = at_w.back();
      r.a22 = sr.a22, r.a24 = sr.a24, r.a44 = sr.a44;
      r.b22 = sr.b22, r.b24 = sr.b24, r.b44 = sr.b44;
    }
  }
  StripBody b = *this;
  b.strip_radiation_.assign(strips_.size(), SectionRadiation{});
  b.strip_radiation_infinite_.assign(strips_.size(), SectionRadiation{});
  b.strip_pierces_.assign(strips_.size(), 0);
  b.strip_waterline_zeta_.assign(strips_.size(), 0.0);
  for (size_t i = 0; i < strips_.size(); ++i) {
    const int k = sections.strip_section[i];
    if (k < 0) continue;
    b.strip_waterline_zeta_[i] = -(heave_z + strips_[i].center_z_B);
    b.strip_radiation_[i] = at_w[k];
    b.strip_radiation_infinite_[i] = at_inf[k];
    b.strip_pierces_[i] = 1;
  }
  return b;
}

double StripBody::FloatingHeave(double mass_kg, double rho) const {
  Require(mass_kg > 0.0, "mass must be > 0");
  Require(rho * Volume() > mass_kg, "the hull's volume cannot float its mass");
  const RegularWave calm = RegularWave::Calm(rho);
  // Bisection on the heave: the buoyancy falls monotonically as the body rises.
  const double reach = def_.length_m + def_.height_m + def_.hull_center_B.norm();
  double lo = -reach, hi = reach;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    PlanarState s;
    s.position_W = {0.0, mid};
    const double displaced = Forces(s, calm, 0.0).immersed_volume_m3 * rho;
    (displaced > mass_kg ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace towsim::hydro
