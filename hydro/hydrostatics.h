// Calm-water hydrostatics of a strip hull at any heel and trim: immersed volume, centre of
// buoyancy, the buoyancy force and its moment, the floating heave at a given attitude, the
// upright metacentric heights and the righting arm GZ(φ) (issue 16's hydrostatics).
//
// The hull is its strips (StripBody::strips()): strip i is a slab of length L_i, perpendicular
// to x_B, centred at station x_i, its section centre at the body point (x_i, 0, z_i). At a pose
// (body origin at p_W, orientation R body to world, conventions in hydro/attitude.h) a body
// point b lies at z_W = p_z + R₃·b, R₃ = (r31, r32, r33) the third row of R. In strip i's section
// plane, b = (x_i, y, z_i + ζ), so the calm surface z_W = 0 is the line
//   r32 y + r33 ζ = c_i,   c_i = −(p_z + r31 x_i + r33 z_i),
// wet below it (r32 y + r33 ζ <= c_i): for r33 > 0 the waterline ζ = h + m y with m = −r32/r33,
// h = c_i / r33. It is clipped in this general form (ImmerseBelowLine, hydro/section_clip.h), so
// heels up to and past 90° (r33 <= 0) need no special case; only a section plane that is itself
// level, x_B vertical (|pitch| = 90°: r32 = r33 = 0), has no waterline, and a pose within
// 1e-6 rad of it is refused. Each strip contributes A_i L_i at its immersed centroid
// (x_i, y_c, z_i + ζ_c): the line of the strip's mid-station stands for the whole slab (the
// midpoint rule along x_B), whose error in trim is O(N⁻²) (docs/hydrodynamics.md,
// "Hydrostatics at heel and trim", and tests/hydro/hydrostatics_test.cc give the figures); the
// sections are clipped exactly (rectangles, tabulated) or to the 64-gon's error (ellipses).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "towsim/hydro/section_clip.h"
#include "towsim/hydro/strip_body.h"

namespace towsim::hydro {

/// The buoyancy of a hull at one pose in calm water.
struct Buoyancy {
  double volume_m3 = 0.0;  ///< immersed volume ∇
  /// Centre of buoyancy in the body frame and in the world (the body origin when dry).
  Eigen::Vector3d center_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();   ///< ρ g ∇ ẑ
  Eigen::Vector3d moment_W = Eigen::Vector3d::Zero();  ///< (center_W − p_W) × force_W
};

/// The hull floating level (heel and trim 0) with a given displacement, and its metacentric
/// heights. Heights are above the keel, the hull's lowest point (the lowest section bottom).
struct UprightStability {
  double heave_m = 0.0;             ///< z_W of the body origin
  double volume_m3 = 0.0;           ///< ∇ = mass / ρ
  double keel_z_B_m = 0.0;          ///< z_B of the keel
  double draft_m = 0.0;             ///< depth of the keel below the surface
  double waterplane_area_m2 = 0.0;  ///< Σ ℓ_i L_i (ℓ_i: strip i's waterline length)
  double kb_m = 0.0;                ///< centre of buoyancy above the keel
  double kg_m = 0.0;                ///< centre of gravity above the keel
  /// BM_T = I_T/∇, I_T = Σ L_i ∫ y² dy along each waterline, about the waterplane's centroid.
  double bm_transverse_m = 0.0;
  double gm_transverse_m = 0.0;  ///< GM_T = KB + BM_T − KG
  /// BM_L = I_L/∇, I_L = Σ ℓ_i (L_i x_i² + L_i³/12) about the centre of flotation: the slabs'
  /// own waterplane (a box's exactly). The strips' restoring moment in trim has the midpoint
  /// sum Σ ℓ_i L_i x_i² instead, BM_L (1 − 1/N²) for a box of N strips.
  double bm_longitudinal_m = 0.0;
  double gm_longitudinal_m = 0.0;  ///< GM_L = KB + BM_L − KG
};

/// Whether the righting arm holds the trim at 0 (the level trim) or finds the trim at which
/// the buoyancy's moment about the centre of gravity has no pitch component (free trim). A
/// box, or any hull that is symmetric fore and aft with its CG amidships, needs no trim: both
/// give the same.
enum class TrimMode { kLevel, kFree };

/// The righting arm at one heel, at constant displacement.
struct RightingArm {
  double heel_rad = 0.0;  ///< roll φ about x_B (positive starboard down)
  double trim_rad = 0.0;  ///< pitch θ, nose up: 0 (kLevel) or the one found (kFree)
  double heave_m = 0.0;   ///< z_W of the body origin
  /// GZ: the horizontal lever (G − B)·ŷ_W between the centre of gravity and the centre of
  /// buoyancy, the orientation yaw-free: positive when it rights the hull (for φ > 0 the
  /// buoyancy then acts to starboard of G). The righting moment is ρ g ∇ GZ.
  double gz_m = 0.0;
  /// The longitudinal lever (B − G)·x̂_W: the buoyancy's nose-up moment is ρ g ∇ times it
  /// (0 at free trim).
  double trim_lever_m = 0.0;
  double volume_m3 = 0.0;  ///< the immersed volume found, mass / ρ
  /// Centre of buoyancy in the body frame and in the world.
  Eigen::Vector3d buoyancy_center_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d buoyancy_center_W = Eigen::Vector3d::Zero();
};

/// The hydrostatics of a strip hull: its strips' stations, lengths, section centres and
/// section polygons (MakeSectionPolygon), copied once from a StripBody.
class HullHydrostatics {
 public:
  explicit HullHydrostatics(const StripBody& body);

  /// The strips' volume Σ A_i L_i of their polygons [m³] (StripBody::Volume() to round-off for
  /// box and mesh hulls, to the 64-gon's area round-off for ellipsoids).
  double Volume() const { return volume_m3_; }
  /// The lowest section bottom, z_B [m].
  double KeelZ() const { return keel_z_B_; }

  /// Buoyancy at the pose: body origin at position_W, `orientation` body to world (need not be
  /// normalised), in water of density ρ under gravity g. Throws std::invalid_argument if x_B is
  /// within 1e-6 rad of vertical.
  Buoyancy At(const Eigen::Vector3d& position_W, const Eigen::Quaterniond& orientation,
              double density_kgpm3, double gravity_mps2) const;

  /// z_W of the body origin at which the hull, at heel φ and trim θ (yaw 0), displaces
  /// `mass_kg`: bisection to 1e-12 of the hull's reach, as StripBody::FloatingHeave. Throws
  /// std::invalid_argument if mass <= 0 or the hull's volume cannot float it.
  double FloatingHeave(double mass_kg, double density_kgpm3, double heel_rad = 0.0,
                       double trim_rad = 0.0) const;

  /// The level hull floating with `mass_kg`, its centre of gravity at cg_B (body frame).
  UprightStability Upright(double mass_kg, const Eigen::Vector3d& cg_B, double density_kgpm3) const;

  /// GZ at heel φ for displacement `mass_kg`, the centre of gravity at cg_B. kFree searches the
  /// trim in ±80° (bisection on the pitch moment, to 1e-10 rad) and throws std::invalid_argument
  /// if no trim there balances it.
  RightingArm RightingArmAt(double heel_rad, double mass_kg, const Eigen::Vector3d& cg_B,
                            double density_kgpm3, TrimMode trim = TrimMode::kLevel) const;

 private:
  struct HullStrip {
    double x_B = 0.0, length_m = 0.0, center_z_B = 0.0;
    SectionPolygon polygon;
  };
  // Volume and centre of buoyancy at heave z, heel φ, trim θ, yaw 0 (force per unit ρ g).
  Buoyancy AtAttitude(double heave_z, double heel_rad, double trim_rad) const;
  // Heave and GZ at heel φ and trim θ held.
  RightingArm ArmAtTrim(double heel_rad, double trim_rad, double mass_kg,
                        const Eigen::Vector3d& cg_B, double density_kgpm3) const;

  std::vector<HullStrip> strips_;
  double volume_m3_ = 0.0;
  double keel_z_B_ = 0.0;
  double reach_m_ = 0.0;  // the largest distance of a hull vertex from the body origin
};

/// The wall-sided closed form for a box of beam B and height D floating level at draft T with
/// its centre of gravity KG above the keel: KB = T/2, BM_T = B²/(12 T), GM_T = KB + BM_T − KG,
/// GZ(φ) = sin φ (GM_T + ½ BM_T tan² φ) (the wall-sided formula of the ship-stability texts,
/// e.g. Biran & López-Pulido, Ship Hydrostatics and Stability), which holds until a deck edge
/// immerses (tan φ = 2 (D − T)/B) or the bilge emerges (tan φ = 2 T/B).
struct WallSidedBox {
  double kb_m = 0.0, bm_m = 0.0, gm_m = 0.0;
  double deck_edge_rad = 0.0;  ///< heel at which a deck edge immerses
  double bilge_rad = 0.0;      ///< heel at which the bilge emerges
  /// Where the formula stops holding: the smaller of the two.
  double LimitRad() const { return deck_edge_rad < bilge_rad ? deck_edge_rad : bilge_rad; }
  double RightingArm(double heel_rad) const;
};
WallSidedBox WallSidedBoxOf(double beam_m, double height_m, double draft_m, double kg_m);

}  // namespace towsim::hydro
