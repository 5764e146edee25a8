#include "towsim/hydro/strip_body.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace towsim::hydro {
namespace {

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

bool Finite(double v) { return std::isfinite(v); }

// Diffraction inertia of a section in relative-motion form: its added mass a [kg/m] times the
// rate at which the water's normal velocity changes along the strip's path [m/s²] (N/m).
double DiffractionInertia(double added_mass_per_length, double water_normal_rate) {
  return added_mass_per_length * water_normal_rate;
}

// Forward-speed terms of a section moving forward at u through the water (STF's main terms):
// the force per length U a33 q along z_B, and the nose-up moment per length −U a33 w_r.
double ForwardSpeedForce(double added_mass_per_length, double u, double pitch_rate) {
  return u * added_mass_per_length * pitch_rate;
}
double ForwardSpeedMoment(double added_mass_per_length, double u, double w_rel) {
  return -u * added_mass_per_length * w_rel;
}

// The water's velocity as it changes along the path of a point moving at world x velocity v_x:
// ∂u/∂t + v_x ∂u/∂x (linear: the vertical convection is of second order).
template <class Wave>
Vec2 WaterRateAlongPath(const Wave& w, const typename Wave::Point& at, double v_x) {
  return w.Acceleration(at) + v_x * w.VelocityGradientX(at);
}

bool SameSection(const Section& a, const Section& b) {
  return a.shape == b.shape && a.beam_m == b.beam_m && a.height_m == b.height_m &&
         a.breadth_m == b.breadth_m;
}

}  // namespace

double PlateAddedMass(double area, double span, double rho) {
  if (area <= 0.0 || span <= 0.0) return 0.0;
  const double chord = area / span;
  const double aspect = span / chord;
  return rho * kPi * chord * chord * span / 4.0 * aspect / std::sqrt(1.0 + aspect * aspect);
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
  Require(Finite(d.surface_added_mass_factor) && d.surface_added_mass_factor >= 0.0,
          "surface added_mass_factor must be >= 0");
  for (size_t i = 0; i < d.surfaces.size(); ++i) {
    const LiftingSurfaceDef& s = d.surfaces[i];
    const std::string at = "surfaces[" + std::to_string(i) + "].";
    Require(Finite(s.area_m2) && s.area_m2 > 0.0, at + "area must be > 0");
    Require(Finite(s.span_m) && s.span_m > 0.0, at + "span must be > 0");
    Require(Finite(s.center_B.x()) && Finite(s.center_B.y()), at + "position must be finite");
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
  }
  return b;
}

template <class Wave>
StripForces StripBody::ForcesIn(const PlanarState& st, const Wave& w, double t,
                                StripRadiationIO* radiation) const {
  StripForces out;
  const double rho = w.density_kgpm3();
  const double g = w.gravity_mps2();
  const double th = st.pitch_rad;
  // BodyToWorld with the pitch's cosine and sine taken once (same expression, same bits).
  const double cos_th = std::cos(th), sin_th = std::sin(th);
  const auto to_world = [cos_th, sin_th](double x_B, double z_B) -> Eigen::Vector2d {
    return {cos_th * x_B - sin_th * z_B, sin_th * x_B + cos_th * z_B};
  };
  const Eigen::Vector2d n_W = to_world(0.0, 1.0);  // z_B in the world
  const Eigen::Vector2d x_W = to_world(1.0, 0.0);  // x_B in the world
  // Radiation damping of the hull's widest waterline (every surface-piercing strip of a box).
  const bool radiating = def_.radiation_damping && def_.radiation_frequency_radps > 0.0;
  const HeaveRadiationDamping b33_at_beam(radiating ? def_.beam_m : 0.0,
                                          def_.radiation_frequency_radps, rho, g);
  double volume = 0.0;
  const bool memory = radiation && !radiation->force_per_length.empty();
  if (radiation) {
    // Checked without building the message unless it fails: Forces must not allocate.
    if (radiation->relative_velocity.size() != strips_.size() ||
        (memory && radiation->force_per_length.size() != strips_.size())) {
      throw std::invalid_argument("StripRadiationIO: one entry per strip (" +
                                  std::to_string(strips_.size()) + ")");
    }
    for (double& v : radiation->relative_velocity) v = 0.0;
  }
  for (size_t i = 0; i < strips_.size(); ++i) {
    const Strip& s = strips_[i];
    // Where the strip is and how deep its section sits below the local incident surface. The
    // wave's phase on the strip's vertical is computed once for all its queries.
    const Eigen::Vector2d r_W = to_world(s.x_B, s.center_z_B);
    const Eigen::Vector2d p = st.position_W + r_W;
    const typename Wave::Column column = w.ColumnAt(p.x(), t);
    const ImmersedSection im = Immerse(s.section, column.eta_m - p.y());
    if (im.area_m2 <= 0.0) continue;
    volume += im.area_m2 * s.length_m;
    // The pressures are taken on the strip's world vertical (c), but the force acts at the
    // immersed centroid as it sits in the tilted section (r_c): that arm puts the centre of
    // buoyancy at its height KB, so pitch restores with ρ g V GM_L (GM_L = KB + BM_L − KG).
    // On the vertical through p the restoring would use the section centre's height instead
    // (6 % too stiff for a 10 × 4 × 2 m barge; tests/engine/seakeeping_verification_test.cc).
    const Eigen::Vector2d c(p.x(), p.y() + im.centroid_zeta_m);  // immersed centroid, world
    const Eigen::Vector2d r_c = to_world(s.x_B, s.center_z_B + im.centroid_zeta_m);
    const typename Wave::Point at_c = w.PointAt(column, c.y());

    // Hydrostatic + Froude–Krylov: −∫∫∇p dA over the immersed area. Vertical part exact for
    // rectangles (B·(p_bottom − p_top)); otherwise, and for the horizontal part, the gradient at
    // the centroid times the area (exact for hydrostatics, O((k d)³) for the wave part).
    const Vec2 grad = w.PressureGradient(at_c);
    Eigen::Vector2d f_p(-grad.x() * im.area_m2, -grad.y() * im.area_m2);
    if (s.section.shape == SectionShape::kRectangle) {
      const double p_bot = w.TotalPressure(w.PointAt(column, p.y() + im.bottom_zeta_m));
      const double p_top =
          im.fully_submerged ? w.TotalPressure(w.PointAt(column, p.y() + im.top_zeta_m)) : 0.0;
      f_p.y() = s.section.beam_m * (p_bot - p_top);
    }
    f_p *= s.length_m;
    out.pressure_force_W += f_p;
    out.total.moment_Nm += NoseUpMoment(r_c, f_p);

    // Velocity of the strip relative to the water, normal component in the body frame.
    const Eigen::Vector2d v_p = PointVelocity(st.velocity_W, st.pitch_rate_radps, r_W);
    const Vec2 u_f = w.Velocity(at_c);
    const double w_rel = (v_p - u_f).dot(n_W);
    double f_n = 0.0;
    // Cross-flow drag on the wetted breadth.
    const double breadth =
        im.top_zeta_m >= 0.0 ? s.section.beam_m : BreadthAt(s.section, im.top_zeta_m);
    f_n -= 0.5 * rho * def_.crossflow_drag_coefficient * breadth * std::abs(w_rel) * w_rel;
    if (im.fully_submerged) {
      // Diffraction inertia: the sectional added mass times the rate at which the water's
      // normal velocity changes along the strip's path.
      if (def_.diffraction_inertia) {
        const double a33 = rho * s.submerged_added_mass_per_density_m2;
        f_n += DiffractionInertia(a33, WaterRateAlongPath(w, at_c, v_p.x()).dot(n_W));
      }
    } else if (!strip_pierces_.empty() && strip_pierces_[i]) {
      // The 2-D solver's section: diffraction inertia a33 Dw_f/Dt, then the radiation damping
      // on the relative velocity (or the memory model's force, which convolves it).
      const SectionRadiation& section = strip_radiation_[i];
      if (def_.diffraction_inertia) {
        f_n += DiffractionInertia(section.a33, WaterRateAlongPath(w, at_c, v_p.x()).dot(n_W));
      }
      if (def_.forward_speed_terms) {
        const double u = v_p.dot(x_W);
        f_n += ForwardSpeedForce(section.a33, u, st.pitch_rate_radps);
        out.total.moment_Nm += ForwardSpeedMoment(section.a33, u, w_rel) * s.length_m;
      }
      if (radiation) {
        radiation->relative_velocity[i] = w_rel;
        if (memory) f_n -= radiation->force_per_length[i];
      } else if (radiating) {
        f_n -= section.b33 * w_rel;
      }
    } else if (radiation) {
      // The memory model's force, and this step's velocity for its history.
      radiation->relative_velocity[i] = w_rel;
      if (memory) f_n -= radiation->force_per_length[i];
    } else if (radiating) {
      // Radiation damping on the velocity relative to the incident flow.
      const double b33 =
          im.waterline_beam_m == b33_at_beam.waterline_beam_m()
              ? b33_at_beam.PerLength(im.draft_m)
              : HeaveRadiationDampingPerLength(im.waterline_beam_m, im.draft_m,
                                               def_.radiation_frequency_radps, rho, g);
      f_n -= b33 * w_rel;
    }
    const Eigen::Vector2d f_d = f_n * s.length_m * n_W;
    out.dynamic_force_W += f_d;
    out.total.moment_Nm += NoseUpMoment(r_W, f_d);
  }
  out.immersed_volume_m3 = volume;

  // Axial resistance on the immersed fraction of the hull, at the hull centre.
  const double hull_volume = Volume();
  if (def_.axial_drag_coefficient > 0.0 && volume > 0.0 && hull_volume > 0.0) {
    const Eigen::Vector2d r_W = to_world(def_.hull_center_B.x(), def_.hull_center_B.y());
    const Eigen::Vector2d c = st.position_W + r_W;
    const Eigen::Vector2d v_c = PointVelocity(st.velocity_W, st.pitch_rate_radps, r_W);
    const double u_rel = (v_c - w.Velocity(c.x(), c.y(), t)).dot(x_W);
    const double frac = volume / hull_volume;
    const Eigen::Vector2d f = -0.5 * rho * def_.axial_drag_coefficient * axial_area_m2_ * frac *
                              std::abs(u_rel) * u_rel * x_W;
    out.dynamic_force_W += f;
    out.total.moment_Nm += NoseUpMoment(r_W, f);
  }

  // Lifting surfaces whose aerodynamic centre is under water.
  for (const LiftingSurfaceDef& ls : def_.surfaces) {
    const Eigen::Vector2d r_W = to_world(ls.center_B.x(), ls.center_B.y());
    const Eigen::Vector2d c = st.position_W + r_W;
    const typename Wave::Point at_c = w.PointAt(w.ColumnAt(c.x(), t), c.y());
    if (!at_c.wet) continue;
    const Eigen::Vector2d v_c = PointVelocity(st.velocity_W, st.pitch_rate_radps, r_W);
    const LiftingSurfaceForce lf = ComputeLiftingSurfaceForce(ls, th, v_c, w.Velocity(at_c), rho);
    out.dynamic_force_W += lf.force_W;
    out.surfaces_lift_N += lf.lift_N;
    out.total.moment_Nm += NoseUpMoment(r_W, lf.force_W);
  }
  out.total.force_W = out.pressure_force_W + out.dynamic_force_W;
  return out;
}

StripForces StripBody::Forces(const PlanarState& st, const RegularWave& w, double t) const {
  return ForcesIn(st, w, t, nullptr);
}

StripForces StripBody::Forces(const PlanarState& st, const IrregularWave& w, double t) const {
  return ForcesIn(st, w, t, nullptr);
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
    const Eigen::Vector2d p = st.position_W + BodyToWorld(th, {s.x_B, s.center_z_B});
    const bool solved = !strip_pierces_.empty() && strip_pierces_[i];
    const double m =
        (solved ? strip_radiation_[i].a33 : HeaveAddedMassPerLength(s.section, -p.y(), rho)) *
        s.length_m;
    a.a33_kg += m;
    a.a35_kgm += m * s.x_B;
    a.a55_kgm2 += m * s.x_B * s.x_B;
  }
  for (const LiftingSurfaceDef& ls : def_.surfaces) {
    const Eigen::Vector2d p = st.position_W + BodyToWorld(th, ls.center_B);
    if (p.y() > 0.0) continue;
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
  std::vector<SectionRadiation> at_w, at_inf;
  for (const SectionContour& c : sections.contours) {
    at_inf.push_back(ExtrapolatedSectionRadiation(c, kInf, rho, g));
    at_w.push_back(w == kInf ? at_inf.back() : ExtrapolatedSectionRadiation(c, w, rho, g));
  }
  StripBody b = *this;
  b.strip_radiation_.assign(strips_.size(), SectionRadiation{});
  b.strip_radiation_infinite_.assign(strips_.size(), SectionRadiation{});
  b.strip_pierces_.assign(strips_.size(), 0);
  for (size_t i = 0; i < strips_.size(); ++i) {
    const int k = sections.strip_section[i];
    if (k < 0) continue;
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
