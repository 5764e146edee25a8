#include "towsim/hydro/section_clip.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

// Area and first moments (about the origin) of a closed polygon by the shoelace sums, taken
// relative to its first vertex (smaller terms, so thin slivers keep their digits).
struct PolygonSums {
  double area = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

PolygonSums Shoelace(const double* y, const double* z, int n) {
  PolygonSums r;
  if (n < 3) return r;
  const double y0 = y[0], z0 = z[0];
  double a2 = 0.0, my = 0.0, mz = 0.0;  // twice the area, six times the moments about vertex 0
  for (int i = 1; i + 1 < n; ++i) {
    const double ya = y[i] - y0, za = z[i] - z0, yb = y[i + 1] - y0, zb = z[i + 1] - z0;
    const double cross = ya * zb - yb * za;
    a2 += cross;
    my += (ya + yb) * cross;
    mz += (za + zb) * cross;
  }
  r.area = 0.5 * a2;
  if (a2 != 0.0) r.centroid = {y0 + my / (3.0 * a2), z0 + mz / (3.0 * a2)};
  return r;
}

// Drops the vertices that add nothing to a polygon: repeats of the one before, and those on the
// straight line from the one before to the one after, going on (a tabulated side of constant
// slope: a box's sides keep their two ends) — fewer for the clip to visit, the same polygon (the
// area changes by at most 1e-12 of the product of the two edges, round-off). Spikes (a
// zero-breadth keel, the line turning back) stay: they carry the section's lowest point.
void DropStraightVertices(SectionPolygon& p) {
  auto& y = p.y_m;
  auto& z = p.zeta_m;
  const auto straight = [&](int a, int b, int c) {
    const double uy = y[b] - y[a], uz = z[b] - z[a], vy = y[c] - y[b], vz = z[c] - z[b];
    if (uy == 0.0 && uz == 0.0) return true;  // b repeats a
    const double cross = uy * vz - uz * vy, dot = uy * vy + uz * vz;
    return dot > 0.0 && std::abs(cross) <= 1e-12 * std::hypot(uy, uz) * std::hypot(vy, vz);
  };
  int m = 0;
  for (int i = 0; i < p.vertex_count; ++i) {
    y[m] = y[i], z[m] = z[i], ++m;
    while (m >= 3 && straight(m - 3, m - 2, m - 1)) {
      y[m - 2] = y[m - 1], z[m - 2] = z[m - 1], --m;
    }
  }
  // Around the closing corner: the last vertex between its neighbour and the first, then the
  // first between the last and the second.
  while (m >= 3 && straight(m - 2, m - 1, 0)) --m;
  while (m >= 3 && straight(m - 1, 0, 1)) {
    std::copy(y.begin() + 1, y.begin() + m, y.begin());
    std::copy(z.begin() + 1, z.begin() + m, z.begin());
    --m;
  }
  p.vertex_count = m;
}

void SetSums(SectionPolygon& p) {
  const PolygonSums s = Shoelace(p.y_m.data(), p.zeta_m.data(), p.vertex_count);
  p.area_m2 = s.area;
  p.centroid_m = s.centroid;
}

}  // namespace

SectionPolygon MakeSectionPolygon(const Section& s) {
  SectionPolygon p;
  if (!(s.beam_m > 0.0) || !(s.height_m > 0.0)) return p;
  const double hb = 0.5 * s.beam_m, hd = 0.5 * s.height_m;
  if (s.shape == SectionShape::kRectangle) {
    p.vertex_count = 4;
    p.y_m[0] = hb, p.zeta_m[0] = -hd;
    p.y_m[1] = hb, p.zeta_m[1] = hd;
    p.y_m[2] = -hb, p.zeta_m[2] = hd;
    p.y_m[3] = -hb, p.zeta_m[3] = -hd;
  } else if (s.shape == SectionShape::kTabulated) {
    // Up the port side from the keel, then down the starboard side.
    constexpr int n = kTabulatedLevels;
    p.vertex_count = 2 * n;
    for (int k = 0; k < n; ++k) {
      const double zeta = TabulationLevel(s.height_m, k);
      p.y_m[k] = 0.5 * s.breadth_m[k];
      p.zeta_m[k] = zeta;
      p.y_m[2 * n - 1 - k] = -0.5 * s.breadth_m[k];
      p.zeta_m[2 * n - 1 - k] = zeta;
    }
    DropStraightVertices(p);
  } else {
    // Regular N-gon with vertices at 2πk/N, scaled by √(2π / (N sin(2π/N))) so that its area
    // (N/2) r² sin(2π/N) is π a b. The first quadrant is computed and mirrored, so the polygon
    // is exactly symmetric about both axes (and about the centre).
    constexpr int n = kEllipsePolygonVertices;
    static_assert(n % 4 == 0, "the ellipse polygon is built by quadrants");
    const double scale = std::sqrt(2.0 * kPi / (n * std::sin(2.0 * kPi / n)));
    const double a = hb * scale, b = hd * scale;
    p.vertex_count = n;
    for (int k = 0; k <= n / 4; ++k) {
      const double t = 2.0 * kPi * k / n;
      const double y = k == n / 4 ? 0.0 : a * std::cos(t);
      const double z = k == 0 ? 0.0 : (k == n / 4 ? b : b * std::sin(t));
      p.y_m[k] = y, p.zeta_m[k] = z;                                // first quadrant
      p.y_m[n / 2 - k] = -y, p.zeta_m[n / 2 - k] = z;               // second, mirrored in y
      p.y_m[(n / 2 + k) % n] = -y, p.zeta_m[(n / 2 + k) % n] = -z;  // third, through the centre
      p.y_m[(n - k) % n] = y, p.zeta_m[(n - k) % n] = -z;           // fourth, mirrored in ζ
    }
  }
  SetSums(p);
  return p;
}

TiltedImmersion ImmerseBelowLine(const SectionPolygon& p, double n_y, double n_zeta, double c) {
  TiltedImmersion r;
  const int n = p.vertex_count;
  if (n < 3) return r;
  // Signed level of each vertex over the line (negative: wet), and the extremes.
  std::array<double, kSectionPolygonMaxVertices> s;
  bool any_wet = false, any_dry = false;
  double z_low = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    s[i] = n_y * p.y_m[i] + n_zeta * p.zeta_m[i] - c;
    any_wet = any_wet || s[i] < 0.0;
    any_dry = any_dry || s[i] > 0.0;
    z_low = std::min(z_low, p.zeta_m[i]);
  }
  if (n_y == 0.0 && n_zeta == 0.0) {  // no line: the half-plane is everything or nothing
    any_wet = c >= 0.0;
    any_dry = !any_wet;
  }
  if (!any_wet) {  // dry (vertices on the line at most)
    r.bottom_zeta_m = r.top_zeta_m = z_low;
    return r;
  }
  // Clip: Sutherland–Hodgman against the one line. Wet vertices are kept, and a crossing point is
  // added on every edge that crosses the line (s changes between < 0 and >= 0): at most 3/2 of
  // the vertices (each dry run between two wet ones adds two crossings).
  std::array<double, 2 * kSectionPolygonMaxVertices> cy, cz;
  int m = 0;
  const Eigen::Vector2d dir = Eigen::Vector2d(n_zeta, -n_y).normalized();  // along the line
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min, length = 0.0;
  if (any_dry) {
    for (int i = 0; i < n; ++i) {
      const int j = i + 1 == n ? 0 : i + 1;
      const bool wet_i = s[i] < 0.0, wet_j = s[j] < 0.0;
      if (wet_i) cy[m] = p.y_m[i], cz[m++] = p.zeta_m[i];
      if (wet_i == wet_j) continue;
      const double f = s[i] / (s[i] - s[j]);
      const double y = p.y_m[i] + f * (p.y_m[j] - p.y_m[i]);
      const double z = p.zeta_m[i] + f * (p.zeta_m[j] - p.zeta_m[i]);
      cy[m] = y, cz[m++] = z;
      // The interior lies left of a counter-clockwise edge: going from dry to wet the edge
      // enters the section along `dir`, going from wet to dry it leaves it.
      const double t = dir.x() * y + dir.y() * z;
      length += wet_i ? t : -t;
      if (t < t_min) t_min = t, r.waterline_start_m = {y, z};
      if (t > t_max) t_max = t, r.waterline_end_m = {y, z};
    }
    r.waterline_length_m = std::max(0.0, length);
  } else {
    r.fully_submerged = true;
    m = n;
    std::copy_n(p.y_m.begin(), n, cy.begin());
    std::copy_n(p.zeta_m.begin(), n, cz.begin());
  }
  double y_lo = cy[0], y_hi = cy[0], z_lo = cz[0], z_hi = cz[0];
  for (int i = 1; i < m; ++i) {
    y_lo = std::min(y_lo, cy[i]), y_hi = std::max(y_hi, cy[i]);
    z_lo = std::min(z_lo, cz[i]), z_hi = std::max(z_hi, cz[i]);
  }
  r.bottom_zeta_m = z_lo;
  r.top_zeta_m = z_hi;
  r.breadth_y_m = y_hi - y_lo;
  r.height_zeta_m = z_hi - z_lo;
  if (r.fully_submerged) {
    r.area_m2 = p.area_m2;
    r.centroid_m = p.centroid_m;
  } else {
    const PolygonSums sums = Shoelace(cy.data(), cz.data(), m);
    r.area_m2 = std::max(0.0, sums.area);
    r.centroid_m = sums.centroid;
  }
  return r;
}

bool ImmerseRectangleAcrossSides(double beam_m, double height_m, double h, double slope,
                                 TiltedImmersion* out) {
  const double hb = 0.5 * beam_m, hd = 0.5 * height_m;
  const double z_starboard = h - slope * hb, z_port = h + slope * hb;
  if (!(std::abs(z_starboard) < hd && std::abs(z_port) < hd)) return false;
  const double d = h + hd;  // the wet depth on the centreline, > 0 as both sides are wet
  TiltedImmersion& r = *out;
  r = TiltedImmersion{};
  r.area_m2 = beam_m * d;
  const double b2 = beam_m * beam_m;
  r.centroid_m = {slope * b2 / (12.0 * d), -hd + 0.5 * d + slope * slope * b2 / (24.0 * d)};
  r.bottom_zeta_m = -hd;
  r.top_zeta_m = std::max(z_starboard, z_port);
  r.breadth_y_m = beam_m;
  r.height_zeta_m = r.top_zeta_m - r.bottom_zeta_m;
  r.waterline_start_m = {-hb, z_starboard};
  r.waterline_end_m = {hb, z_port};
  r.waterline_length_m = beam_m * std::sqrt(1.0 + slope * slope);
  return true;
}

TiltedImmersion ImmerseTilted(const SectionPolygon& p, double h, double slope) {
  return ImmerseBelowLine(p, -slope, 1.0, h);
}

TiltedImmersion ImmerseTilted(const Section& s, double h, double slope) {
  return ImmerseTilted(MakeSectionPolygon(s), h, slope);
}

}  // namespace towsim::hydro
