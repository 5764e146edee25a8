// Hull meshes: the closedness check, the divergence-theorem volume and the strips sliced from a
// mesh, against prisms whose sections are known in closed form and a faceted ellipsoid whose
// volume and sections are known in closed form too.
#include "towsim/hydro/hull_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/hydro/frames.h"

namespace towsim::hydro {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// A prism along x_B: the convex polygon `yz` (counter-clockwise in the y–z plane) at each of the
// stations `xs` (increasing), side quads between consecutive stations, fan-triangulated caps;
// outward normals.
TriangleMesh Prism(const std::vector<Vec2>& yz, const std::vector<double>& xs) {
  TriangleMesh m;
  const int n = static_cast<int>(yz.size());
  for (double x : xs) {
    for (const Vec2& p : yz) m.vertices.emplace_back(x, p.x(), p.y());
  }
  for (int s = 0; s + 1 < static_cast<int>(xs.size()); ++s) {
    for (int i = 0; i < n; ++i) {
      const int a = s * n + i, b = s * n + (i + 1) % n, c = b + n, d = a + n;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  const int front = (static_cast<int>(xs.size()) - 1) * n;
  for (int i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, i + 1, i});                      // back cap, normal −x
    m.triangles.push_back({front, front + i, front + i + 1});  // front cap, normal +x
  }
  return m;
}

// Box of length L, beam B, height D centred at (xc, 0, zc): 12 triangles.
TriangleMesh Box(double L, double B, double D, double xc = 0.0, double zc = 0.0) {
  return Prism(
      {{-B / 2, zc - D / 2}, {B / 2, zc - D / 2}, {B / 2, zc + D / 2}, {-B / 2, zc + D / 2}},
      {xc - L / 2, xc + L / 2});
}

// UV ellipsoid x²/a² + y²/b² + z²/c² = 1 with its poles on x_B: `rings` − 1 rings at polar
// angles φ_j = π j/rings, `around` vertices per ring at ψ_i = 2π i/around; triangles wind
// (φ, ψ) → (φ + dφ, ψ) → (φ + dφ, ψ + dψ), outward since ∂p/∂φ × ∂p/∂ψ points out.
TriangleMesh Ellipsoid(double a, double b, double c, int around, int rings) {
  TriangleMesh m;
  m.vertices.emplace_back(a, 0.0, 0.0);  // pole +x
  for (int j = 1; j < rings; ++j) {
    const double phi = kPi * j / rings;
    for (int i = 0; i < around; ++i) {
      const double psi = 2 * kPi * i / around;
      m.vertices.emplace_back(a * std::cos(phi), b * std::sin(phi) * std::cos(psi),
                              c * std::sin(phi) * std::sin(psi));
    }
  }
  m.vertices.emplace_back(-a, 0.0, 0.0);  // pole −x
  const int last = static_cast<int>(m.vertices.size()) - 1;
  const auto ring = [around](int j, int i) { return 1 + (j - 1) * around + i % around; };
  for (int i = 0; i < around; ++i) {
    m.triangles.push_back({0, ring(1, i), ring(1, i + 1)});
    for (int j = 1; j + 1 < rings; ++j) {
      m.triangles.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      m.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
    m.triangles.push_back({last, ring(rings - 1, i + 1), ring(rings - 1, i)});
  }
  return m;
}

// Both meshes as one (b's indices shifted past a's vertices).
TriangleMesh Merged(TriangleMesh a, const TriangleMesh& b) {
  const int offset = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) {
    a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return a;
}

double StripVolume(const std::vector<Strip>& strips) {
  double v = 0.0;
  for (const Strip& s : strips) v += SectionArea(s.section) * s.length_m;
  return v;
}

std::string ThrownMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(HullMesh, BoxIsClosedAndEnclosesItsVolume) {
  const TriangleMesh box = Box(4.0, 1.5, 0.8, 10.0, -3.0);
  ASSERT_EQ(box.triangles.size(), 12u);
  const MeshEdgeReport r = CheckMeshEdges(box);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.edges, 18);  // 12 box edges + one diagonal on each of the 6 faces
  EXPECT_EQ(r.Message(), "");
  // L B D; 1e-12 for the rounding of 12 triple products.
  EXPECT_NEAR(MeshVolume(box), 4.0 * 1.5 * 0.8, 1e-12);
}

TEST(HullMesh, BoxStripsAreTheRectangleSection) {
  // Every slice of a box is its B × D rectangle, centred on the box's z: the tabulated section
  // must immerse like SectionShape::kRectangle (to the 1e-12 rounding of a 64-trapezoid sum).
  const double L = 4.0, B = 1.5, D = 0.8, xc = 10.0, zc = -3.0;
  const std::vector<Strip> strips = StripsFromMesh(Box(L, B, D, xc, zc), 8);
  ASSERT_EQ(strips.size(), 8u);
  const Section rect{SectionShape::kRectangle, B, D};
  for (size_t i = 0; i < strips.size(); ++i) {
    const Strip& s = strips[i];
    EXPECT_NEAR(s.x_B, xc - L / 2 + (i + 0.5) * L / 8, 1e-12);
    EXPECT_DOUBLE_EQ(s.length_m, L / 8);
    EXPECT_DOUBLE_EQ(s.center_z_B, zc);
    EXPECT_EQ(s.section.shape, SectionShape::kTabulated);
    EXPECT_DOUBLE_EQ(s.section.beam_m, B);
    EXPECT_DOUBLE_EQ(s.section.height_m, D);
    EXPECT_EQ(s.submerged_added_mass_per_density_m2, 0.0);  // StripBody::Create fills it
    for (const double h : {-0.5, -0.4, -0.123, 0.0, 0.31, 0.4, 1.0}) {
      const ImmersedSection a = Immerse(s.section, h), e = Immerse(rect, h);
      EXPECT_NEAR(a.area_m2, e.area_m2, 1e-12) << "strip " << i << ", h = " << h;
      EXPECT_NEAR(a.centroid_zeta_m, e.centroid_zeta_m, 1e-12) << "strip " << i << ", h = " << h;
      EXPECT_NEAR(a.waterline_beam_m, e.waterline_beam_m, 1e-12) << "strip " << i << ", h = " << h;
      EXPECT_NEAR(a.draft_m, e.draft_m, 1e-15) << "strip " << i << ", h = " << h;
      EXPECT_EQ(a.fully_submerged, e.fully_submerged) << "strip " << i << ", h = " << h;
    }
  }
  EXPECT_NEAR(StripVolume(strips), L * B * D, 1e-12);
}

TEST(HullMesh, TrapezoidAndVPrismsGiveTheClosedFormImmersion) {
  // Breadth linear in z, so the tabulation is exact: a trapezoid of bottom breadth b0 at z0 and
  // top breadth b1 at z1 immersed to draft d has breadth b = b0 + (b1 − b0) d/H at the
  // waterline, area (b0 + b) d/2 and centroid d (b0 + 2b)/(3 (b0 + b)) above the bottom. b0 = 0
  // is the V-section.
  const double z0 = -1.0, z1 = 0.5, H = z1 - z0, b1 = 2.0;
  for (const double b0 : {0.0, 0.7}) {
    std::vector<Vec2> yz{{b0 / 2, z0}, {b1 / 2, z1}, {-b1 / 2, z1}, {-b0 / 2, z0}};
    if (b0 == 0.0) yz.erase(yz.begin());  // the keel is a single vertex
    const std::vector<Strip> strips = StripsFromMesh(Prism(yz, {-2.0, 3.0}), 5);
    for (const Strip& s : strips) {
      EXPECT_DOUBLE_EQ(s.center_z_B, 0.5 * (z0 + z1));
      EXPECT_DOUBLE_EQ(s.section.height_m, H);
      EXPECT_NEAR(SectionArea(s.section), 0.5 * (b0 + b1) * H, 1e-13);
      for (const double d : {0.1, 0.537, 0.75, 1.2}) {
        const double b = b0 + (b1 - b0) * d / H;
        const ImmersedSection im = Immerse(s.section, z0 + d - s.center_z_B);
        EXPECT_NEAR(im.area_m2, 0.5 * (b0 + b) * d, 1e-13) << "b0 = " << b0 << ", d = " << d;
        EXPECT_NEAR(s.center_z_B + im.centroid_zeta_m, z0 + d * (b0 + 2 * b) / (3 * (b0 + b)),
                    1e-13)
            << "b0 = " << b0 << ", d = " << d;
        EXPECT_NEAR(im.waterline_beam_m, b, 1e-13) << "b0 = " << b0 << ", d = " << d;
      }
    }
    EXPECT_NEAR(StripVolume(strips), 0.5 * (b0 + b1) * H * 5.0, 1e-12) << "b0 = " << b0;
  }
}

TEST(HullMesh, StationsThroughVerticesAndGapsBetweenParts) {
  // A box whose sides have a ring of vertices at x = 0, sliced with 3 strips over [−1.5, 1.5]:
  // the middle station lies on those vertices and must still see the whole rectangle.
  const double B = 1.2, D = 0.5;
  const std::vector<Vec2> rect{{-B / 2, -D / 2}, {B / 2, -D / 2}, {B / 2, D / 2}, {-B / 2, D / 2}};
  for (const Strip& s : StripsFromMesh(Prism(rect, {-1.5, 0.0, 1.5}), 3)) {
    EXPECT_NEAR(SectionArea(s.section), B * D, 1e-13) << "x = " << s.x_B;
    EXPECT_DOUBLE_EQ(s.section.beam_m, B) << "x = " << s.x_B;
  }
  // Two unit cubes at x ∈ [0, 1] and [2, 3] in one mesh: the middle strip of three is empty.
  const std::vector<Strip> strips =
      StripsFromMesh(Merged(Box(1.0, 1.0, 1.0, 0.5), Box(1.0, 1.0, 1.0, 2.5)), 3);
  EXPECT_NEAR(SectionArea(strips[0].section), 1.0, 1e-13);
  EXPECT_EQ(SectionArea(strips[1].section), 0.0);
  EXPECT_EQ(Immerse(strips[1].section, 10.0).area_m2, 0.0);
  EXPECT_NEAR(SectionArea(strips[2].section), 1.0, 1e-13);
}

TEST(HullMesh, TwinHullsAddTheirBreadths) {
  // Two B × D boxes side by side at y = ±s in one mesh (a catamaran): every horizontal line
  // through the slice crosses four sides, and the breadth is the inside length, 2B, not the
  // span 2s + B.
  const double B = 1.0, D = 0.5, s = 1.5;
  const auto hull = [=](double y) {
    return Prism({{y - B / 2, -D / 2}, {y + B / 2, -D / 2}, {y + B / 2, D / 2}, {y - B / 2, D / 2}},
                 {0.0, 6.0});
  };
  for (const Strip& strip : StripsFromMesh(Merged(hull(-s), hull(s)), 3)) {
    EXPECT_DOUBLE_EQ(strip.section.beam_m, 2 * B);
    EXPECT_NEAR(SectionArea(strip.section), 2 * B * D, 1e-13);
    EXPECT_NEAR(Immerse(strip.section, 0.0).waterline_beam_m, 2 * B, 1e-13);
  }
}

TEST(HullMesh, EllipsoidVolumeAndStripsMatchTheFacetedClosedForms) {
  const double a = 3.0, b = 1.0, c = 0.7;
  const int around = 64, rings = 32, n_strips = 100;
  const TriangleMesh mesh = Ellipsoid(a, b, c, around, rings);
  ASSERT_TRUE(CheckMeshEdges(mesh).closed());
  // The faceted ellipsoid is the unit UV sphere scaled by (a, b, c): a stack of frusta whose
  // sections are regular `around`-gons of circumradius r (area A₁ r², A₁ = (n/2) sin(2π/n))
  // between rings at x_j = cos φ_j, r_j = sin φ_j: V = a b c A₁ Σ Δx/3 (r₀² + r₀ r₁ + r₁²).
  const double A1 = 0.5 * around * std::sin(2 * kPi / around);
  std::vector<double> xr(rings + 1), rr(rings + 1);
  for (int j = 0; j <= rings; ++j) {
    xr[j] = std::cos(kPi * j / rings);
    rr[j] = std::sin(kPi * j / rings);
  }
  double v_faceted = 0.0;
  for (int j = 0; j < rings; ++j) {
    v_faceted +=
        (xr[j] - xr[j + 1]) / 3 * (rr[j] * rr[j] + rr[j] * rr[j + 1] + rr[j + 1] * rr[j + 1]);
  }
  v_faceted *= a * b * c * A1;
  // Divergence theorem against the frusta: the same polyhedron, rounding only.
  const double v_mesh = MeshVolume(mesh);
  EXPECT_NEAR(v_mesh, v_faceted, 1e-12 * v_faceted);

  // Strips: the plane x = a ξ cuts the polyhedron in the `around`-gon of radius r(ξ) (linear
  // between rings) scaled by b across and c up. Its tabulated area is r² b c T₁, where T₁ is the
  // trapezoid sum over kTabulatedLevels levels of the unit polygon's breadth (the polygon has a
  // vertex at the keel and at the top; its breadth at z is twice the interpolated half-breadth
  // of its right-hand chain of vertices (cos ψ, sin ψ), ψ ∈ [−π/2, π/2]).
  std::vector<double> chain_y, chain_z;
  for (int i = 0; i <= around / 2; ++i) {
    const double psi = -0.5 * kPi + 2 * kPi * i / around;
    chain_y.push_back(std::cos(psi));
    chain_z.push_back(std::sin(psi));
  }
  const auto unit_breadth = [&](double z) {
    for (size_t i = 0; i + 1 < chain_z.size(); ++i) {
      if (z <= chain_z[i + 1] || i + 2 == chain_z.size()) {
        const double f = std::clamp((z - chain_z[i]) / (chain_z[i + 1] - chain_z[i]), 0.0, 1.0);
        return 2 * (chain_y[i] + f * (chain_y[i + 1] - chain_y[i]));
      }
    }
    return 0.0;
  };
  double T1 = 0.0;
  for (int k = 0; k + 1 < kTabulatedLevels; ++k) {
    const double za = TabulationLevel(2.0, k), zb = TabulationLevel(2.0, k + 1);
    T1 += 0.5 * (zb - za) * (unit_breadth(za) + unit_breadth(zb));
  }
  // The trapezoid rule loses the area next to keel and top, where the breadth grows like √s:
  // Navot's expansion gives 1 − T₁/A₁ ≈ 2 |ζ(−1/2)| · 2√2 h^{3/2}/π = 2.07e-3 for a circle with
  // h = 2/64; the 64-gon's own value is within 2 % of it (the facets flatten the keel).
  const double h = 2.0 / (kTabulatedLevels - 1);
  const double navot = 2 * 0.2078862250 * 2 * std::sqrt(2.0) * std::pow(h, 1.5) / kPi;
  EXPECT_NEAR(1 - T1 / A1, navot, 0.05 * navot);

  const std::vector<Strip> strips = StripsFromMesh(mesh, n_strips);
  ASSERT_EQ(strips.size(), static_cast<size_t>(n_strips));
  double v_expected = 0.0, v_midpoint = 0.0;
  for (const Strip& s : strips) {
    const double xi = s.x_B / a;
    size_t j = 0;
    while (j + 2 < xr.size() && xi < xr[j + 1]) ++j;
    const double r = rr[j] + (xi - xr[j]) / (xr[j + 1] - xr[j]) * (rr[j + 1] - rr[j]);
    EXPECT_NEAR(s.center_z_B, 0.0, 1e-12);
    EXPECT_NEAR(s.section.height_m, 2 * c * r, 1e-12) << "x = " << s.x_B;
    EXPECT_NEAR(s.section.beam_m, 2 * b * r, 1e-12) << "x = " << s.x_B;
    EXPECT_NEAR(SectionArea(s.section), r * r * b * c * T1, 1e-12) << "x = " << s.x_B;
    v_expected += r * r * b * c * T1 * s.length_m;
    v_midpoint += r * r * b * c * A1 * s.length_m;
  }
  const double v_strips = StripVolume(strips);
  EXPECT_NEAR(v_strips, v_expected, 1e-12 * v_expected);
  // Against MeshVolume: the strips are the midpoint rule over x of the polyhedron's section
  // areas (v_midpoint, from the closed form above), times the tabulation's T₁/A₁. On the smooth
  // ellipsoid the midpoint rule adds (Δx/a)²/8 = 1/(2 N²) of the volume (A(x) is concave); on
  // the faceted one A(x) is convex between rings (where the rule under-counts) and concave only
  // at the rings, so it adds less.
  const double midpoint_error = v_midpoint / v_mesh - 1;
  EXPECT_GT(midpoint_error, 0.0);
  EXPECT_LT(midpoint_error, 0.5 / (n_strips * n_strips));
  EXPECT_NEAR(v_strips / v_mesh, (1 + midpoint_error) * T1 / A1, 1e-12);
  // Against the smooth ellipsoid 4/3 π a b c: the facets lose θ²/6 + φ²/4 of the volume, θ = 2π/64
  // around and φ = π/32 along (the inscribed polygon and the inscribed meridian, to leading
  // order), 4.02e-3; with the tabulation's 2.07e-3 the strips hold about 0.6 % less.
  const double v_smooth = 4.0 / 3.0 * kPi * a * b * c;
  const double theta = 2 * kPi / around, phi = kPi / rings;
  const double facet_error = theta * theta / 6 + phi * phi / 4;
  EXPECT_NEAR(1 - v_faceted / v_smooth, facet_error, 0.01 * facet_error);
  EXPECT_NEAR(v_strips / v_smooth, (1 - facet_error) * (1 - navot) * (1 + midpoint_error),
              0.05 * navot + 0.01 * facet_error);
}

TEST(HullMesh, OpenMeshIsRejectedWithItsEdges) {
  TriangleMesh box = Box(2.0, 1.0, 1.0);
  box.triangles.pop_back();  // a hole: the missing triangle's three edges are used once
  const MeshEdgeReport r = CheckMeshEdges(box);
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.open_edges, 3);
  EXPECT_EQ(r.non_manifold_edges, 0);
  // The example edge is one of the hole's: both ends are front-cap corners (x = 1).
  EXPECT_EQ(r.example_a.x(), 1.0);
  EXPECT_EQ(r.example_b.x(), 1.0);
  const std::string msg = ThrownMessage([&] { MeshVolume(box); });
  EXPECT_EQ(msg.rfind("mesh is not closed: 3 open edges, 0 non-manifold edges, 0 inconsistently "
                      "oriented edges, e.g. edge (1, ",
                      0),
            0u)
      << msg;
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(box, 4); }), msg);
}

TEST(HullMesh, DuplicatedTriangleIsNonManifold) {
  TriangleMesh box = Box(2.0, 1.0, 1.0);
  box.triangles.push_back(box.triangles.front());  // its three edges now have three triangles
  const MeshEdgeReport r = CheckMeshEdges(box);
  EXPECT_EQ(r.open_edges, 0);
  EXPECT_EQ(r.non_manifold_edges, 3);
  const std::string msg = ThrownMessage([&] { MeshVolume(box); });
  EXPECT_NE(msg.find("mesh is not closed: 0 open edges, 3 non-manifold edges"), std::string::npos)
      << msg;
}

TEST(HullMesh, FlippedTriangleIsInconsistentlyOriented) {
  TriangleMesh box = Box(2.0, 1.0, 1.0);
  std::swap(box.triangles[3][1], box.triangles[3][2]);  // its three edges now run one way twice
  EXPECT_EQ(CheckMeshEdges(box).misoriented_edges, 3);
  EXPECT_NE(ThrownMessage([&] { MeshVolume(box); }).find("3 inconsistently oriented edges"),
            std::string::npos);
}

TEST(HullMesh, InsideOutMeshIsRejected) {
  TriangleMesh box = Box(2.0, 1.0, 1.0);
  for (auto& t : box.triangles) std::swap(t[1], t[2]);  // closed, but every normal inwards
  EXPECT_TRUE(CheckMeshEdges(box).closed());
  const std::string msg = ThrownMessage([&] { MeshVolume(box); });
  EXPECT_NE(msg.find("mesh is inside out"), std::string::npos) << msg;
  EXPECT_NE(msg.find("-2.0"), std::string::npos) << msg;  // the volume it encloses: −L B D
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(box, 4); }), msg);
}

TEST(HullMesh, DegenerateInputIsRejected) {
  const TriangleMesh box = Box(2.0, 1.0, 1.0);
  EXPECT_EQ(ThrownMessage([] { StripsFromMesh(TriangleMesh{}, 4); }), "mesh has no triangles");
  TriangleMesh bad = box;
  bad.triangles[5][2] = 8;
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(bad, 4); }),
            "mesh triangle 5 has vertex index 8 outside [0, 8)");
  bad = box;
  bad.triangles[2][1] = bad.triangles[2][0];
  EXPECT_EQ(ThrownMessage([&] { MeshVolume(bad); }), "mesh triangle 2 repeats a vertex");
  bad = box;
  bad.vertices[6].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(bad, 4); }), "mesh vertex 6 is not finite");
  // A closed mesh flat in x: two faces of one triangle back to back.
  const TriangleMesh flat{{{0, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 2, 1}}};
  EXPECT_TRUE(CheckMeshEdges(flat).closed());
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(flat, 4); }), "mesh has zero extent along x_B");
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(box, 1); }), "strips must be in [2, 100000], got 1");
  EXPECT_EQ(ThrownMessage([&] { StripsFromMesh(box, 100001); }),
            "strips must be in [2, 100000], got 100001");
}

}  // namespace
}  // namespace towsim::hydro
