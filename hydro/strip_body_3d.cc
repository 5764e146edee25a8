// The strip kernel in three dimensions (StripBody::Forces on a RigidState in a DirectionalSea),
// term by term as strip_body.cc has the planar one. Where it differs from the planar kernel on
// a planar state (y = 0, no roll or yaw, a long-crested sea along x):
// - a section's waterline is the local surface cut by the section's plane, which is normal to
//   x_B: the section is immersed to (η − z_S)/cos θ along z_B, not to η − z_S (the planar
//   kernel treats sections as vertical; the difference is (1/cos θ − 1) of the immersion, 0.14 %
//   at 3° of trim);
// - the pressure force is the pressure gradient at the immersed centroid times the area for
//   every section, where the planar kernel takes, for rectangles, the exact difference of the
//   bottom and top pressures in the vertical: the wave part of a box's vertical force differs
//   by (k T)²/24 of itself (T the draft; 6e-5 for the reference ship's 0.21 m in the 36 m wave);
// - drag and the axial resistance see the current (FlowVelocity), and the diffraction inertia
//   the water's convection along the strip's horizontal path in both x and y.
#include <algorithm>
#include <cmath>

#include "towsim/hydro/section_clip.h"
#include "towsim/hydro/strip_body.h"

namespace towsim::hydro {
namespace {

using Vec3 = Eigen::Vector3d;

// The body's axes in the world: R's columns are x_B, y_B and z_B in world components.
struct Axes3 {
  explicit Axes3(const Eigen::Quaterniond& q) : R(q.normalized().toRotationMatrix()) {}
  Vec3 ToWorld(double x_B, double y_B, double z_B) const { return R * Vec3(x_B, y_B, z_B); }
  const Eigen::Matrix3d R;
  const Vec3 Bx_W = R.col(0), By_W = R.col(1), Bz_W = R.col(2);
};

// The straight waterline ζ = h + m y in a section's plane (y along y_B, ζ along z_B, from the
// section centre S): where the plane meets the incident surface, linearised across the section
// about S's vertical (height η and slope ∇η there). A point (y, ζ) of the section is at
// p_WS + y y_B + ζ z_B; it is on the surface when its z equals η + ∇η · (its horizontal offset).
// The height h is the surface's; the slope m across the section is that of the isobar p = 0
// through the surface point with the horizontal slope `across` (below, SectionCutSlope).
struct SectionWaterline {
  double h = 0.0, slope = 0.0;
};
SectionWaterline WaterlineInSection(const Strip& s, const Vec3& p_WS, const Axes3& axes,
                                    const DirectionalSea::Column& c,
                                    const Eigen::Vector2d& across) {
  const Vec3& ey = axes.By_W;
  const Vec3& ez = axes.Bz_W;
  const double den = ez.z() - (c.slope_x * ez.x() + c.slope_y * ez.y());
  SectionWaterline w;
  // The section plane nearly parallel to the surface (a body on its beam ends or standing on its
  // nose): the strip is wet or dry by its centre.
  if (den < 1e-3) {
    const double reach = s.section.height_m + s.section.beam_m;
    w.h = c.eta_m > p_WS.z() ? reach : -reach;
    return w;
  }
  w.h = (c.eta_m - p_WS.z()) / den;
  w.slope = (across.x() * ey.x() + across.y() * ey.y() - ey.z()) / den;
  return w;
}

// The horizontal slope of the cut across a section: the slope of the isobar p = 0 at the
// section's keel depth z_K (the bottom of its centreline), ∇_h p_d / (ρ g − ∂p_d/∂z),
// which for one wave is the surface's slope times e^{k z_K}. Cut with the surface's own slope,
// the section's immersed centroid moved across as under a hydrostatic heel of the whole slope,
// which gives the roll moment its BM_T part at full strength where the pressure on the bottom
// has only e^{k z_K} of it: the exact Froude–Krylov moment of a box in beam seas,
// −i k ρ g [B³/12 e^{−kT} + B ∫(z − z_G) e^{kz} dz] (study/rao.h), has its B³/12 from the
// bottom. Cut by the keel's isobar the box's moment is right to first order in kT (the sides'
// part comes from the gradient at the centroid, e^{k z_C}); the surface-slope cut overstated
// it by (1 − e^{−kT}) BM_T/GM_T, 6.6 % for the reference box in the 4.8 s wave
// (tests/engine/beam_sea_rao_test.cc). For a rounded section the keel's depth is the deepest
// of its pressure; the cut is then a little too flat.
Eigen::Vector2d SectionCutSlope(const Strip& s, const Vec3& p_WS, const Axes3& axes,
                                const DirectionalSea& sea, const DirectionalSea::Column& c) {
  // Next to nothing across the section (calm water; head or following seas on a body whose yaw
  // is at round-off): the cut is level to 1e-9 whatever the depth, and the extra sea
  // evaluation (a tenth of a 6-DOF run's cost) is saved.
  if (std::abs(c.slope_x * axes.By_W.x() + c.slope_y * axes.By_W.y()) <= 1e-9) return {0.0, 0.0};
  // The keel on the section's centreline (not its bounding box's lowest corner, whose depth
  // would grow with |heel|, a first-order and rectified change of the cut that moved the
  // reference box's roll RAO at 3 s by 2.5 %).
  const double z_keel = p_WS.z() - 0.5 * s.section.height_m * axes.Bz_W.z();
  const DirectionalSea::Point at_K = sea.PointAt(c, std::min(z_keel, c.eta_m));
  const double dz = sea.density_kgpm3() * sea.gravity_mps2() - at_K.dynamic_gradient.z();
  return {at_K.dynamic_gradient.x() / dz, at_K.dynamic_gradient.y() / dz};
}

// A strip S in the sea: where it is, its section cut by the local waterline, and the sea at
// the immersed centroid C (on S's vertical, at C's height, as the planar kernel takes it).
struct StripInSea {
  Vec3 p_BoS_W = Vec3::Zero();  // S from the body origin [m, world]
  Vec3 p_WS = Vec3::Zero();     // S in the world [m]
  SectionWaterline waterline;
  TiltedImmersion wet;          // area 0: dry
  Vec3 p_BoC_W = Vec3::Zero();  // C from the body origin [m, world], only when wet
  DirectionalSea::Point at_C;
};

StripInSea LocateStrip(const Strip& s, const SectionPolygon& polygon, const Vec3& p_WBo,
                       const Axes3& axes, const DirectionalSea& sea, double t,
                       DirectionalSea::Column* column) {
  StripInSea S;
  S.p_BoS_W = axes.ToWorld(s.x_B, 0.0, s.center_z_B);
  S.p_WS = p_WBo + S.p_BoS_W;
  sea.ColumnAt(S.p_WS.x(), S.p_WS.y(), t, column);
  S.waterline =
      WaterlineInSection(s, S.p_WS, axes, *column, SectionCutSlope(s, S.p_WS, axes, sea, *column));
  // A waterline clear of the section's bounding box leaves it whole or dry without a clip (the
  // box taken 0.1 % large: an ellipse's polygon, scaled to its area, reaches 2e-4 beyond it).
  const double half_height = 0.5005 * s.section.height_m;
  const double reach = std::abs(S.waterline.slope) * 0.5005 * s.section.beam_m;
  if (S.waterline.h + reach <= -half_height) return S;  // dry: area 0
  if (S.waterline.h - reach >= half_height) {
    S.wet.area_m2 = polygon.area_m2;
    S.wet.centroid_m = polygon.centroid_m;
    S.wet.bottom_zeta_m = -0.5 * s.section.height_m;
    S.wet.top_zeta_m = 0.5 * s.section.height_m;
    S.wet.fully_submerged = true;
  } else if (s.section.shape != SectionShape::kRectangle ||
             !ImmerseRectangleAcrossSides(s.section.beam_m, s.section.height_m, S.waterline.h,
                                          S.waterline.slope, &S.wet)) {
    S.wet = ImmerseTilted(polygon, S.waterline.h, S.waterline.slope);
  }
  if (S.wet.area_m2 <= 0.0) return S;
  if (S.wet.fully_submerged) {
    // The section's own extents, not its polygon's (an ellipse's polygon is scaled to the
    // ellipse's area, so its extents are 2e-4 larger).
    S.wet.breadth_y_m = s.section.beam_m;
    S.wet.height_zeta_m = s.section.height_m;
  }
  S.p_BoC_W = S.p_BoS_W + S.wet.centroid_m.x() * axes.By_W + S.wet.centroid_m.y() * axes.Bz_W;
  S.at_C = sea.PointAt(*column, p_WBo.z() + S.p_BoC_W.z());
  return S;
}

// Hydrostatic + Froude–Krylov force on strip S [N, world]: −∫∫∇p dA over the immersed part,
// times the strip length, as the total pressure's gradient at C times the area (exact for the
// hydrostatic part, ρ g A ẑ per length, at any heel; O((k d)²) for the wave's, d the immersed
// depth). Acts at C.
Vec3 HydrostaticAndFroudeKrylovForce(const DirectionalSea& sea, const Strip& s,
                                     const StripInSea& S) {
  return -(S.wet.area_m2 * s.length_m) * sea.PressureGradient(S.at_C);
}

// Cross-flow drag per length in the section plane [N/m along y_B and z_B]: −½ ρ C_D b |v_n| v_n
// componentwise with the wetted width the flow meets, v_n = (v, w) the strip's velocity relative
// to the water along y_B and z_B: the immersed part's height across sway and its breadth across
// heave (the planar kernel's breadth rule: the beam once the water is over the section's
// widest point). One C_D for both directions (the scene's crossflow_drag_coefficient).
Eigen::Vector2d CrossFlowDragForce(double rho, double drag_coefficient, const TiltedImmersion& wet,
                                   double v_rel, double w_rel) {
  // √(v² + w²), not std::hypot: no overflow to guard against at these speeds, and hypot's
  // care cost 6 % of a 6-DOF reference run (perf).
  const double speed = std::sqrt(v_rel * v_rel + w_rel * w_rel);
  const double q = 0.5 * rho * drag_coefficient * speed;
  return {-q * wet.height_zeta_m * v_rel, -q * wet.breadth_y_m * w_rel};
}

// The water's velocity as it changes along the horizontal path of a point moving at v [m/s²,
// world]: ∂u/∂t + v_x ∂u/∂x + v_y ∂u/∂y (linear: the vertical convection is of second order).
Vec3 WaterRateAlongPath(const DirectionalSea::Point& at, const Vec3& v) {
  return at.acceleration + at.velocity_gradient * Vec3(v.x(), v.y(), 0.0);
}

// Radiation damping of a section with the solver's coefficients, per length: the sway force
// and the roll moment about its calm waterline point O, −b22 v_O − b24 p and −b24 v_O − b44 p,
// on O's sway velocity relative to the water v_O [m/s] and the roll rate p [rad/s].
Eigen::Vector2d SwayRollDamping(const SectionRadiation& r, double v_O, double p) {
  return {-r.b22 * v_O - r.b24 * p, -r.b24 * v_O - r.b44 * p};
}

// Viscous roll damping about x_B [N m]: −(B1 p + B2 |p| p).
double ViscousRollMoment(const StripBodyDef& def, double p) {
  return -(def.roll_damping_linear_Nms * p + def.roll_damping_quadratic_Nms2 * std::abs(p) * p);
}

// Axial resistance on the immersed fraction of the hull [N, world, along x_B] at the hull centre
// H, on H's velocity relative to the water (current included) along x_B; with its moment about
// the body origin.
Wrench AxialResistance(const StripBodyDef& def, double reference_area_m2, double immersed_fraction,
                       const RigidState& st, const Axes3& axes, const DirectionalSea& sea,
                       double t) {
  const Vec3 p_BoH_W = axes.ToWorld(def.hull_center_B.x(), 0.0, def.hull_center_B.y());
  const Vec3 p_WH = st.position_W + p_BoH_W;
  const Vec3 u_f = sea.FlowVelocity(p_WH.x(), p_WH.y(), p_WH.z(), t);
  const double u_rel = (PointVelocity(st, p_BoH_W) - u_f).dot(axes.Bx_W);
  Wrench out;
  out.force_W = -0.5 * sea.density_kgpm3() * def.axial_drag_coefficient * reference_area_m2 *
                immersed_fraction * std::abs(u_rel) * u_rel * axes.Bx_W;
  out.moment_W = p_BoH_W.cross(out.force_W);
  return out;
}

// The body point of a lifting surface's aerodynamic centre A, from the origin [m, world].
Vec3 SurfaceCentre(const LiftingSurfaceDef& ls, const Axes3& axes) {
  return axes.ToWorld(ls.center_B.x(), ls.center_y_B_m, ls.center_B.y());
}

}  // namespace

StripForces3 StripBody::Forces(const RigidState& st, const DirectionalSea& sea, double t,
                               DirectionalSea::Column* column, StripRadiationIO* radiation) const {
  const double rho = sea.density_kgpm3();
  const double g = sea.gravity_mps2();
  const Axes3 axes(st.orientation);
  const double roll_rate = st.angular_velocity_W.dot(axes.Bx_W);    // p, right-handed
  const double pitch_rate = -st.angular_velocity_W.dot(axes.By_W);  // nose up
  const bool radiating = def_.radiation_damping && def_.radiation_frequency_radps > 0.0;
  // Sway and roll radiate at their own frequency while heave radiates by memory.
  const bool sway_roll_radiating =
      radiating || (def_.radiation_damping && def_.sway_roll_frequency_radps > 0.0);
  const HeaveRadiationDamping b33_at_beam(radiating ? def_.beam_m : 0.0,
                                          def_.radiation_frequency_radps, rho, g);
  const bool memory = ResetRadiationExchange(radiation, strips_.size());
  const bool sway_roll_memory = ResetSwayRollExchange(radiation);
  if (sway_roll_memory) radiation->roll_rate_radps = roll_rate;

  StripForces3 out;
  double volume = 0.0;
  for (size_t i = 0; i < strips_.size(); ++i) {
    const Strip& s = strips_[i];
    const StripInSea S = LocateStrip(s, strip_polygons_[i], st.position_W, axes, sea, t, column);
    if (S.wet.area_m2 <= 0.0) continue;  // dry
    volume += S.wet.area_m2 * s.length_m;
    const bool solved = !strip_pierces_.empty() && strip_pierces_[i] != 0;
    const bool submerged = S.wet.fully_submerged;

    const Vec3 F_p_W = HydrostaticAndFroudeKrylovForce(sea, s, S);
    out.pressure_force_W += F_p_W;
    out.total.moment_W += S.p_BoC_W.cross(F_p_W);

    // The rest acts in the section plane, per length, on S's velocity relative to the water at
    // C (or on the calm waterline point O's, for the solver's sway and roll).
    const Vec3 v_WS = PointVelocity(st, S.p_BoS_W);
    const Vec3 u_f = sea.FlowVelocity(S.at_C);
    const Vec3 v_rel = v_WS - u_f;
    const double v2 = v_rel.dot(axes.By_W), w = v_rel.dot(axes.Bz_W);
    // Radiation acts on the velocity relative to the waves' orbital motion, not to the current:
    // a steady relative velocity radiates nothing (b(ω) → 0 as ω → 0), and on the current's the
    // constant b22(ω_e) of the sections made a 0.3 m/s cross current push the reference ship,
    // held on its track, with 960 N where its drag is 87 N. (Viscous drag sees the current.)
    const Vec3 u_wave = u_f - sea.current_mps();
    const double w_rad = (v_WS - u_wave).dot(axes.Bz_W);
    const Eigen::Vector2d drag =
        CrossFlowDragForce(rho, def_.crossflow_drag_coefficient, S.wet, v2, w);
    double f2_S = drag.x(), f3 = drag.y();  // at S [N/m]
    double f2_O = 0.0, m4_O = 0.0;          // at O [N/m, N m/m]
    const Vec3 p_BoO_W =
        solved ? axes.ToWorld(s.x_B, 0.0, s.center_z_B + strip_waterline_zeta_[i]) : S.p_BoS_W;
    if (def_.diffraction_inertia && (submerged || solved)) {
      const Vec3 rate = WaterRateAlongPath(S.at_C, v_WS);
      const double a33 =
          submerged ? rho * s.submerged_added_mass_per_density_m2 : strip_radiation_[i].a33;
      const double a22 =
          submerged ? rho * s.submerged_sway_added_mass_per_density_m2 : strip_radiation_[i].a22;
      f3 += a33 * rate.dot(axes.Bz_W);
      const double rate_y = rate.dot(axes.By_W);
      if (submerged) {
        f2_S += a22 * rate_y;
      } else {
        f2_O += a22 * rate_y;
        m4_O += strip_radiation_[i].a24 * rate_y;
      }
    }
    if (def_.forward_speed_terms && solved && !submerged) {
      const double u = v_WS.dot(axes.Bx_W);
      f3 += u * strip_radiation_[i].a33 * pitch_rate;
      // The nose-up moment −U a33 w_r per length is a moment about −y_B.
      out.total.moment_W += (u * strip_radiation_[i].a33 * w_rad * s.length_m) * axes.By_W;
    }
    if (!submerged) {
      if (radiation) {
        radiation->relative_velocity[i] = w_rad;
        if (memory) f3 -= radiation->force_per_length[i];
      } else if (radiating) {
        const double b33 = solved ? strip_radiation_[i].b33
                                  : b33_at_beam.PerLengthAt(S.wet.breadth_y_m, S.wet.height_zeta_m);
        f3 -= b33 * w_rad;
      }
      if (solved && (sway_roll_radiating || sway_roll_memory)) {
        const double v_O = (PointVelocity(st, p_BoO_W) - u_wave).dot(axes.By_W);
        if (sway_roll_memory) {
          radiation->sway_relative_velocity[i] = v_O;
          if (!radiation->sway_force_per_length.empty()) {
            f2_O -= radiation->sway_force_per_length[i];
            m4_O -= radiation->roll_moment_per_length[i];
          }
        } else {
          const Eigen::Vector2d sr = SwayRollDamping(strip_radiation_[i], v_O, roll_rate);
          f2_O += sr.x();
          m4_O += sr.y();
        }
      }
    }
    const Vec3 F_S_W = s.length_m * (f2_S * axes.By_W + f3 * axes.Bz_W);
    const Vec3 F_O_W = (f2_O * s.length_m) * axes.By_W;
    out.dynamic_force_W += F_S_W + F_O_W;
    out.total.moment_W +=
        S.p_BoS_W.cross(F_S_W) + p_BoO_W.cross(F_O_W) + (m4_O * s.length_m) * axes.Bx_W;
  }
  out.immersed_volume_m3 = volume;

  if (def_.axial_drag_coefficient > 0.0 && volume > 0.0 && Volume() > 0.0) {
    const Wrench axial = AxialResistance(def_, axial_area_m2_, volume / Volume(), st, axes, sea, t);
    out.dynamic_force_W += axial.force_W;
    out.total.moment_W += axial.moment_W;
  }
  for (const LiftingSurfaceDef& ls : def_.surfaces) {
    const Vec3 p_BoA_W = SurfaceCentre(ls, axes);
    const Vec3 p_WA = st.position_W + p_BoA_W;
    const DirectionalSea::Point at_A = sea.PointAt(p_WA.x(), p_WA.y(), p_WA.z(), t);
    if (!at_A.wet) continue;
    const LiftingSurfaceForce3 lf = ComputeLiftingSurfaceForce3(
        ls, axes.R, PointVelocity(st, p_BoA_W), sea.FlowVelocity(at_A), rho, roll_rate);
    out.dynamic_force_W += lf.force_W;
    out.surfaces_lift_N += lf.lift_N;
    out.total.moment_W += p_BoA_W.cross(lf.force_W) + lf.moment_W;
  }
  if (volume > 0.0) out.total.moment_W += ViscousRollMoment(def_, roll_rate) * axes.Bx_W;
  out.total.force_W = out.pressure_force_W + out.dynamic_force_W;
  return out;
}

AddedMass6 StripBody::AddedMass6At(const RigidState& st, double rho) const {
  AddedMass6 out;
  Eigen::Matrix<double, 6, 6>& A = out.matrix;
  const Axes3 axes(st.orientation);
  // A mass m along the body direction n (a unit vector in B) at the body point r: the point's
  // velocity along n is J·(u, v, w, p, q, r) with J = (n, r × n), and it adds m Jᵀ J.
  auto add_along = [&A](double m, const Vec3& n_B, const Vec3& r_B) {
    Eigen::Matrix<double, 6, 1> J;
    J << n_B, r_B.cross(n_B);
    A += m * J * J.transpose();
  };
  for (size_t i = 0; i < strips_.size(); ++i) {
    const Strip& s = strips_[i];
    const Vec3 r_S_B(s.x_B, 0.0, s.center_z_B);
    const Vec3 p_WS = st.position_W + axes.R * r_S_B;
    const bool solved = !strip_pierces_.empty() && strip_pierces_[i];
    // Heave, as the planar AddedMassAt.
    const double m33 =
        (solved ? strip_radiation_[i].a33 : HeaveAddedMassPerLength(s.section, -p_WS.z(), rho)) *
        s.length_m;
    add_along(m33, Vec3::UnitZ(), r_S_B);
    if (solved) {
      // Sway and roll about the calm waterline point O, with their coupling a24: the 2 × 2
      // block on (v_O, p) mapped by J = [(ŷ, r_O × ŷ); (0, x̂)].
      const SectionRadiation& r = strip_radiation_[i];
      const Vec3 r_O_B(s.x_B, 0.0, s.center_z_B + strip_waterline_zeta_[i]);
      Eigen::Matrix<double, 2, 6> J = Eigen::Matrix<double, 2, 6>::Zero();
      J.block<1, 3>(0, 0) = Vec3::UnitY().transpose();
      J.block<1, 3>(0, 3) = r_O_B.cross(Vec3::UnitY()).transpose();
      J(1, 3) = 1.0;
      Eigen::Matrix2d a;
      a << r.a22, r.a24, r.a24, r.a44;
      A += s.length_m * J.transpose() * a * J;
    } else if (-p_WS.z() >= 0.5 * s.section.height_m) {
      // A submerged strip: its double-body sway added mass (no value is kept for a section
      // piercing the surface without the solver's coefficients).
      add_along(rho * s.submerged_sway_added_mass_per_density_m2 * s.length_m, Vec3::UnitY(),
                r_S_B);
    }
  }
  for (const LiftingSurfaceDef& ls : def_.surfaces) {
    const Vec3 r_A_B(ls.center_B.x(), ls.center_y_B_m, ls.center_B.y());
    if ((st.position_W + axes.R * r_A_B).z() > 0.0) continue;
    const double m = def_.surface_added_mass_factor * PlateAddedMass(ls.area_m2, ls.span_m, rho);
    add_along(m, ls.orientation == SurfaceOrientation::kVertical ? Vec3::UnitY() : Vec3::UnitZ(),
              r_A_B);
  }
  A(0, 0) += def_.surge_added_mass_coefficient * rho * Volume();
  return out;
}

}  // namespace towsim::hydro
