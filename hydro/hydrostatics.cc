#include "towsim/hydro/hydrostatics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "towsim/hydro/attitude.h"
#include "towsim/hydro/frames.h"
#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

// A pose of the body origin at height z with heel φ and trim θ, yaw 0.
Eigen::Quaterniond Attitude(double heel_rad, double trim_rad) {
  EulerAngles a;
  a.roll_rad = heel_rad;
  a.pitch_rad = trim_rad;
  return OrientationFromEuler(a);
}

// Trim search (kFree): its range, first step and resolution [rad].
constexpr double kTrimLimitRad = 80.0 * kPi / 180.0;
constexpr double kTrimFirstStepRad = 1e-3;
constexpr double kTrimToleranceRad = 1e-10;

}  // namespace

HullHydrostatics::HullHydrostatics(const StripBody& body) {
  keel_z_B_ = std::numeric_limits<double>::infinity();
  strips_.reserve(body.strips().size());
  for (const Strip& s : body.strips()) {
    HullStrip h;
    h.x_B = s.x_B;
    h.length_m = s.length_m;
    h.center_z_B = s.center_z_B;
    h.polygon = MakeSectionPolygon(s.section);
    volume_m3_ += h.polygon.area_m2 * h.length_m;
    if (h.polygon.vertex_count > 0) {
      keel_z_B_ = std::min(keel_z_B_, s.center_z_B - 0.5 * s.section.height_m);
    }
    for (int k = 0; k < h.polygon.vertex_count; ++k) {
      const double x = std::abs(h.x_B) + 0.5 * h.length_m;
      const double z = h.center_z_B + h.polygon.zeta_m[k];
      reach_m_ = std::max(reach_m_, std::sqrt(x * x + h.polygon.y_m[k] * h.polygon.y_m[k] + z * z));
    }
    strips_.push_back(h);
  }
  if (!std::isfinite(keel_z_B_)) keel_z_B_ = 0.0;
}

Buoyancy HullHydrostatics::At(const Eigen::Vector3d& position_W,
                              const Eigen::Quaterniond& orientation, double rho, double g) const {
  const Eigen::Matrix3d R = orientation.normalized().toRotationMatrix();
  const double r31 = R(2, 0), r32 = R(2, 1), r33 = R(2, 2);
  // |(r32, r33)| is the cosine of x_B's elevation: below sin(1e-6), x_B is within 1e-6 rad of
  // vertical and the sections lie flat (no waterline crosses them).
  Require(std::hypot(r32, r33) > 1e-6,
          "hydrostatics: the hull's x axis is within 1e-6 rad of vertical (|pitch| = 90 deg): "
          "its sections have no waterline");
  Buoyancy b;
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();  // Σ V_i × centroid_i (body)
  for (const HullStrip& s : strips_) {
    const double c = -(position_W.z() + r31 * s.x_B + r33 * s.center_z_B);
    const TiltedImmersion wet = ImmerseBelowLine(s.polygon, r32, r33, c);
    if (wet.area_m2 <= 0.0) continue;
    const double v = wet.area_m2 * s.length_m;
    b.volume_m3 += v;
    moment_B += v * Eigen::Vector3d(s.x_B, wet.centroid_m.x(), s.center_z_B + wet.centroid_m.y());
  }
  if (b.volume_m3 > 0.0) b.center_B = moment_B / b.volume_m3;
  const Eigen::Vector3d arm_W = R * b.center_B;
  b.center_W = position_W + arm_W;
  b.force_W = {0.0, 0.0, rho * g * b.volume_m3};
  b.moment_W = arm_W.cross(b.force_W);
  return b;
}

Buoyancy HullHydrostatics::AtAttitude(double heave_z, double heel_rad, double trim_rad) const {
  return At({0.0, 0.0, heave_z}, Attitude(heel_rad, trim_rad), 1.0, 1.0);
}

double HullHydrostatics::FloatingHeave(double mass_kg, double rho, double heel_rad,
                                       double trim_rad) const {
  Require(std::isfinite(mass_kg) && mass_kg > 0.0, "hydrostatics: mass must be > 0", mass_kg);
  Require(std::isfinite(rho) && rho > 0.0, "hydrostatics: density must be > 0", rho);
  Require(std::isfinite(heel_rad) && std::isfinite(trim_rad),
          "hydrostatics: heel and trim must be finite");
  const double target = mass_kg / rho;
  Require(target < volume_m3_, "hydrostatics: the hull's volume cannot float its mass", mass_kg);
  // Bisection on the heave: the immersed volume falls monotonically as the body rises, from the
  // whole hull at −reach to nothing at +reach.
  const double reach = reach_m_ + 1.0;
  double lo = -reach, hi = reach;
  const double tol = 1e-12 * reach;
  for (int i = 0; i < 200 && hi - lo > tol; ++i) {
    const double mid = 0.5 * (lo + hi);
    (AtAttitude(mid, heel_rad, trim_rad).volume_m3 > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

UprightStability HullHydrostatics::Upright(double mass_kg, const Eigen::Vector3d& cg_B,
                                           double rho) const {
  UprightStability u;
  u.heave_m = FloatingHeave(mass_kg, rho);
  const Buoyancy b = AtAttitude(u.heave_m, 0.0, 0.0);
  u.volume_m3 = b.volume_m3;
  u.keel_z_B_m = keel_z_B_;
  u.draft_m = -(u.heave_m + keel_z_B_);
  u.kb_m = b.center_B.z() - keel_z_B_;
  u.kg_m = cg_B.z() - keel_z_B_;
  // The waterplane, strip by strip: the level waterline ζ = −(z + z_i) from y1 to y2 (a single
  // piece on every section shape when level: breadths are symmetric about y = 0).
  double area = 0.0, first_y = 0.0, first_x = 0.0, second_y = 0.0, second_x = 0.0;
  for (const HullStrip& s : strips_) {
    const TiltedImmersion wet = ImmerseTilted(s.polygon, -(u.heave_m + s.center_z_B), 0.0);
    const double l = wet.waterline_length_m, L = s.length_m;
    if (l <= 0.0) continue;
    const double y1 = wet.waterline_start_m.x(), y2 = wet.waterline_end_m.x();
    area += l * L;
    first_y += L * (y2 * y2 - y1 * y1) / 2.0;
    second_y += L * (y2 * y2 * y2 - y1 * y1 * y1) / 3.0;
    first_x += l * L * s.x_B;
    second_x += l * (L * s.x_B * s.x_B + L * L * L / 12.0);
  }
  u.waterplane_area_m2 = area;
  if (area > 0.0 && u.volume_m3 > 0.0) {
    // About the waterplane's centroid lines (parallel axes).
    u.bm_transverse_m = (second_y - first_y * first_y / area) / u.volume_m3;
    u.bm_longitudinal_m = (second_x - first_x * first_x / area) / u.volume_m3;
  }
  u.gm_transverse_m = u.kb_m + u.bm_transverse_m - u.kg_m;
  u.gm_longitudinal_m = u.kb_m + u.bm_longitudinal_m - u.kg_m;
  return u;
}

RightingArm HullHydrostatics::ArmAtTrim(double heel_rad, double trim_rad, double mass_kg,
                                        const Eigen::Vector3d& cg_B, double rho) const {
  RightingArm a;
  a.heel_rad = heel_rad;
  a.trim_rad = trim_rad;
  a.heave_m = FloatingHeave(mass_kg, rho, heel_rad, trim_rad);
  const Buoyancy b = AtAttitude(a.heave_m, heel_rad, trim_rad);
  const Eigen::Vector3d g_W =
      Eigen::Vector3d(0.0, 0.0, a.heave_m) + Attitude(heel_rad, trim_rad) * cg_B;
  a.gz_m = g_W.y() - b.center_W.y();
  a.trim_lever_m = b.center_W.x() - g_W.x();
  a.volume_m3 = b.volume_m3;
  a.buoyancy_center_B = b.center_B;
  a.buoyancy_center_W = b.center_W;
  return a;
}

RightingArm HullHydrostatics::RightingArmAt(double heel_rad, double mass_kg,
                                            const Eigen::Vector3d& cg_B, double rho,
                                            TrimMode trim) const {
  if (trim == TrimMode::kLevel) return ArmAtTrim(heel_rad, 0.0, mass_kg, cg_B, rho);
  // Free trim: the buoyancy's nose-up moment about G, per ρ g ∇, is the lever (B − G)·x̂_W; it
  // falls as the trim rises (the stern goes down, B moves aft). From trim 0, step toward the
  // moment's sign, doubling the step, until it changes sign; then bisect.
  const auto lever = [&](double theta) {
    return ArmAtTrim(heel_rad, theta, mass_kg, cg_B, rho).trim_lever_m;
  };
  double a = 0.0, fa = lever(a);
  // Balanced at the level trim to round-off (a fore-and-aft symmetric hull): no search.
  if (std::abs(fa) <= 1e-12 * reach_m_) return ArmAtTrim(heel_rad, 0.0, mass_kg, cg_B, rho);
  const double dir = fa > 0.0 ? 1.0 : -1.0;
  double b = a, fb = fa, step = kTrimFirstStepRad;
  while ((fb > 0.0) == (fa > 0.0) && fb != 0.0) {
    Require(std::abs(b) < kTrimLimitRad,
            "hydrostatics: no trim within +-80 deg balances the hull's pitch moment at this heel");
    a = b, fa = fb;
    b = dir * std::min(std::abs(b) + step, kTrimLimitRad);
    step *= 2.0;
    fb = lever(b);
  }
  while (std::abs(b - a) > kTrimToleranceRad && fb != 0.0) {
    const double mid = 0.5 * (a + b), fm = lever(mid);
    if ((fm > 0.0) == (fa > 0.0)) {
      a = mid, fa = fm;
    } else {
      b = mid, fb = fm;
    }
  }
  return ArmAtTrim(heel_rad, fb == 0.0 ? b : 0.5 * (a + b), mass_kg, cg_B, rho);
}

double WallSidedBox::RightingArm(double heel_rad) const {
  const double t = std::tan(heel_rad);
  return std::sin(heel_rad) * (gm_m + 0.5 * bm_m * t * t);
}

WallSidedBox WallSidedBoxOf(double beam_m, double height_m, double draft_m, double kg_m) {
  Require(beam_m > 0.0 && height_m > 0.0 && draft_m > 0.0 && draft_m < height_m,
          "wall-sided box: needs beam, height > 0 and 0 < draft < height");
  WallSidedBox w;
  w.kb_m = 0.5 * draft_m;
  w.bm_m = beam_m * beam_m / (12.0 * draft_m);
  w.gm_m = w.kb_m + w.bm_m - kg_m;
  w.deck_edge_rad = std::atan(2.0 * (height_m - draft_m) / beam_m);
  w.bilge_rad = std::atan(2.0 * draft_m / beam_m);
  return w;
}

}  // namespace towsim::hydro
