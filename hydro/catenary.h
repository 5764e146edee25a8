// Quasi-static elastic catenary (Irvine; Yang et al. 2021 eqs (6)-(9)): the end forces of a
// uniform, elastic, weighted cable hanging between two points, for use as a tow-cable or
// tether force element inside the time-step loop. No seabed contact, no current drag.
//
// Frame ("span frame"): the vertical plane of the cable, bottom end at the origin, top end at
// (span_x, span_z), z up. span_x may be negative and span_z may have either sign. s is the
// unstretched arc length measured from the bottom end; w is the weight per unstretched length.
//
// In three dimensions (SolveCatenary3d) the cable hangs in the vertical plane through its two
// ends, whatever their azimuth: the span frame's x is the horizontal direction from the bottom
// end to the top end, span_x the horizontal distance (>= 0), span_z the height difference.
#pragma once

#include <Eigen/Core>
#include <string>

namespace towsim::hydro {

/// Properties of the cable, SI.
struct CatenaryParams {
  double unstretched_length_m = 0.0;       ///< L_r, > 0
  double axial_stiffness_N = 0.0;          ///< EA = k * L_r, > 0
  double weight_per_length_N_per_m = 0.0;  ///< w (weight per unstretched length, in water or
                                           ///< dry); < 0: buoyant, the cable floats upward
};

/// Outcome of SolveCatenary.
enum class CatenaryStatus {
  kOk,             ///< end position residual <= 1e-10 * max(L, chord, 1 m, |w| L^2 / EA)
  kMaxIterations,  ///< no convergence (iteration cap or stalled line search); best iterate returned
  kInvalidInput,   ///< params or span not finite / out of range; all forces zero
};

/// Warm-start state carried between calls by the caller (one per cable). Forces in N.
struct CatenaryWarmStart {
  double horizontal_tension_N = 0.0;     ///< H of the previous solution (>= 0)
  double vertical_force_bottom_N = 0.0;  ///< V of the previous solution
  bool valid = false;                    ///< false: SolveCatenary starts from its own guess
};

/// Result of SolveCatenary. Forces in N, span frame.
struct CatenarySolution {
  CatenaryStatus status = CatenaryStatus::kInvalidInput;
  double horizontal_tension_N = 0.0;     ///< H >= 0, constant along the cable
  double vertical_force_bottom_N = 0.0;  ///< V: tension's vertical component at the bottom end
                                         ///< (> 0 when the cable pulls the bottom end upward)
  /// Force the cable exerts on the bottom end, (x, z) = (sign(span_x) H, V).
  Eigen::Vector2d force_on_bottom_N = Eigen::Vector2d::Zero();
  /// Force the cable exerts on the top end, (x, z) = (-sign(span_x) H, -(V + w L)).
  Eigen::Vector2d force_on_top_N = Eigen::Vector2d::Zero();
  double tension_bottom_N = 0.0;  ///< |force_on_bottom_N|
  double tension_top_N = 0.0;     ///< |force_on_top_N|
  int iterations = 0;             ///< Newton steps taken (0 for the closed-form cases and when the
                                  ///< initial guess already meets the tolerance)
  double residual_m = 0.0;        ///< |end position error| of the returned solution [m]
                                  ///< (+inf for kInvalidInput)
};

/// Returns a human-readable message for a status (static string, never null).
const char* ToString(CatenaryStatus s) noexcept;

/// Validates params where a cable is defined (finite, L > 0, EA > 0; w of either sign). Throws
/// std::invalid_argument naming the first bad field and its rule, with the value:
/// "unstretched_length_m must be finite and > 0 (got -1)". Not for the step loop (SolveCatenary
/// reports kInvalidInput instead).
void CheckCatenaryParams(const CatenaryParams& p);

/// Solves for the equilibrium of the cable whose bottom end is at the origin and top end at
/// (span_x_m, span_z_m) [m], span frame. Never throws, never allocates.
///
/// warm may be nullptr. If non-null and valid (finite, H > 0), it is a candidate initial guess;
/// on kOk it is overwritten with the new solution. A warm-started solve after a small end motion
/// (mm per step) takes 1-3 Newton steps.
///
/// Method: damped Newton (analytic Jacobian, line search on the convex complementary energy
/// whose gradient is the end-position residual) from the lowest-energy of the warm start, a taut
/// parabolic-sag guess and (cold only) the inextensible catenary. If damped Newton makes poor
/// progress (near-vertical cables whose tension nearly vanishes somewhere), a nested solve
/// continues (V balancing z for each H, bracketed Newton on ln x in ln H). At most 100 steps.
///
/// Convergence: |end position residual| <= 1e-10 * max(L, chord, 1 m, |w| L^2 / EA) and, unless
/// rounding prevents it, damped Newton's next step below 1e-7 of the larger end tension.
/// Every finite geometry has a unique solution and is handled: slack, taut, stretched beyond L,
/// vertical (|span_x| <= 1e-13 * the same scale is solved in closed form with H = 0, and the
/// returned residual then includes |span_x|), level, inverted (span_z < 0), coincident ends
/// (w > 0: the cable hangs as a loop from both ends), buoyant (w < 0: solved as the mirror image
/// in z of the cable of weight |w|, so it floats up as a heavy one hangs). A weightless cable
/// (|w| <= 1e-200 * EA / L, including w == 0) is a straight elastic string: tension EA (chord / L -
/// 1) along the chord when chord > L, and zero tension (forces exactly zero, shape not determined)
/// when chord <= L. Note: for the elastic cable T_top - T_bottom = w (span_z - (V L + w L^2 / 2) /
/// EA), i.e. w span_z only up to w times the elastic vertical stretch.
CatenarySolution SolveCatenary(const CatenaryParams& p, double span_x_m, double span_z_m,
                               CatenaryWarmStart* warm) noexcept;

/// Writes the stretched shape of the solved cable at n >= 2 equally spaced unstretched arc lengths
/// from the bottom end (index 0 = origin) to the top end (index n - 1, = (span_x, span_z) up to
/// sol.residual_m) into out_points[0 .. n-1], span frame, x sign following span_x_m. Uses the
/// parametric equations with sol's H and V. Does nothing if n < 2 or out_points is null; writes
/// zeros for invalid params. The tensionless weightless string (w == 0, chord <= L) has no
/// determined shape: all points are then written at the origin. Never throws, never allocates.
void CatenaryShape(const CatenaryParams& p, const CatenarySolution& sol, double span_x_m, int n,
                   Eigen::Vector2d* out_points) noexcept;

/// Result of SolveCatenary3d. Forces in N, world axes (hydro/frames.h).
struct CatenarySolution3d {
  /// The planar solve in the vertical plane through the two ends (span_x = horizontal_span_m,
  /// span_z = vertical_span_m): status, H, V, tensions, iterations and residual are this one's.
  CatenarySolution planar;
  /// The plane's horizontal axis: the unit vector (x, y, 0) from the bottom end toward the top
  /// end. When the ends are on one vertical (horizontal_span_m == 0) the plane is not
  /// determined and this is (1, 0, 0); H is then 0 (SolveCatenary's vertical closed form), so
  /// the forces have no horizontal part whatever the axis.
  Eigen::Vector3d horizontal_W = Eigen::Vector3d::UnitX();
  double horizontal_span_m = 0.0;  ///< |top - bottom| in the x-y plane, >= 0
  double vertical_span_m = 0.0;    ///< top.z - bottom.z
  /// Force the cable exerts on the bottom end: H horizontal_W + V z.
  Eigen::Vector3d force_on_bottom_N = Eigen::Vector3d::Zero();
  /// Force the cable exerts on the top end: -H horizontal_W - (V + w L) z.
  Eigen::Vector3d force_on_top_N = Eigen::Vector3d::Zero();
};

/// The elastic catenary between two points in world coordinates [m] (z up): bottom_W (e.g. the
/// towed vehicle's attachment) and top_W (the towing point), at any azimuth. Solves
/// SolveCatenary in the vertical plane through the two ends (span_x = their horizontal distance,
/// span_z = their height difference) and turns the end forces into world axes; the forces lie in
/// that plane. warm works as for SolveCatenary (H and V do not depend on the azimuth, so a warm
/// start survives the plane turning). With both ends at y = 0 the x and z of the forces are
/// bit for bit SolveCatenary's at (top.x - bottom.x, top.z - bottom.z), and their y is 0.
/// Non-finite input: kInvalidInput with zero forces. Never throws, never allocates.
CatenarySolution3d SolveCatenary3d(const CatenaryParams& p, const Eigen::Vector3d& bottom_W,
                                   const Eigen::Vector3d& top_W, CatenaryWarmStart* warm) noexcept;

/// The solved cable's shape in world coordinates: n >= 2 points at equally spaced unstretched arc
/// lengths, out_points[0] = bottom_W, out_points[n - 1] = the top end (up to the residual), in
/// the plane of sol (CatenaryShape's points placed at bottom_W along sol.horizontal_W and z).
/// Same rules as CatenaryShape otherwise (nothing for n < 2 or null out_points, bottom_W for
/// invalid params or the undetermined shape of a slack weightless string). Never throws, never
/// allocates.
void CatenaryShape3d(const CatenaryParams& p, const CatenarySolution3d& sol,
                     const Eigen::Vector3d& bottom_W, int n, Eigen::Vector3d* out_points) noexcept;

}  // namespace towsim::hydro
