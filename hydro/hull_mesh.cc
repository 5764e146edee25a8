#include "towsim/hydro/hull_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "towsim/hydro/require.h"

namespace towsim::hydro {
namespace {

std::string Point(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", p.x(), p.y(), p.z());
  return buf;
}

// No triangles, indices out of range, repeated vertices or non-finite coordinates.
void RequireWellFormed(const TriangleMesh& m) {
  Require(!m.triangles.empty(), "mesh has no triangles");
  Require(m.vertices.size() <= static_cast<size_t>(std::numeric_limits<int>::max()),
          "mesh has too many vertices");
  const int n = static_cast<int>(m.vertices.size());
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const std::array<int, 3>& tri = m.triangles[t];
    for (int k = 0; k < 3; ++k) {
      Require(tri[k] >= 0 && tri[k] < n, "mesh triangle " + std::to_string(t) +
                                             " has vertex index " + std::to_string(tri[k]) +
                                             " outside [0, " + std::to_string(n) + ")");
    }
    Require(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0],
            "mesh triangle " + std::to_string(t) + " repeats a vertex");
  }
  for (int v = 0; v < n; ++v) {
    Require(m.vertices[v].allFinite(), "mesh vertex " + std::to_string(v) + " is not finite");
  }
}

// Lower and upper corners of the box around the vertices the triangles use.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds(const TriangleMesh& m) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const std::array<int, 3>& tri : m.triangles) {
    for (int v : tri) {
      lo = lo.cwiseMin(m.vertices[v]);
      hi = hi.cwiseMax(m.vertices[v]);
    }
  }
  return {lo, hi};
}

// A point of a slice, in (y_B, z_B).
using Point2 = Eigen::Vector2d;

// Where the edge from `below` to `above` crosses the level `at` of coordinate `axis`. Always
// taken from the vertex below to the one above, so the two triangles sharing an edge get the
// same point, bit for bit, and a slice's polylines close exactly.
template <typename Vec>
Vec Crossing(const Vec& below, const Vec& above, int axis, double at) {
  const double t = (at - below[axis]) / (above[axis] - below[axis]);
  return below + t * (above - below);
}

// Segments in which the plane x = xs cuts the triangles `candidates` (those whose x range may
// reach xs). A vertex counts as beyond the plane if x >= xs, so every triangle the plane cuts
// has exactly two edges across it.
void Slice(const TriangleMesh& m, const std::vector<int>& candidates, double xs,
           std::vector<std::pair<Point2, Point2>>* segments) {
  segments->clear();
  for (int t : candidates) {
    const std::array<int, 3>& tri = m.triangles[t];
    Point2 ends[2];
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = m.vertices[tri[k]];
      const Eigen::Vector3d& q = m.vertices[tri[(k + 1) % 3]];
      const bool p_beyond = p.x() >= xs, q_beyond = q.x() >= xs;
      if (p_beyond == q_beyond) continue;
      const Eigen::Vector3d c = p_beyond ? Crossing(q, p, 0, xs) : Crossing(p, q, 0, xs);
      ends[found++] = Point2(c.y(), c.z());
    }
    if (found == 2) segments->emplace_back(ends[0], ends[1]);
  }
}

// Total length inside the slice of the line z = level: crossings sorted and paired. With
// `from_above` a point at the level counts as below it (the limit z → level⁺), otherwise as
// above (z → level⁻). The slice's polylines are closed, so the crossings come in pairs.
double BreadthAtLevel(const std::vector<std::pair<Point2, Point2>>& segments, double level,
                      bool from_above, std::vector<double>* ys) {
  ys->clear();
  for (const auto& [a, b] : segments) {
    const bool a_up = from_above ? a.y() > level : a.y() >= level;
    const bool b_up = from_above ? b.y() > level : b.y() >= level;
    if (a_up == b_up) continue;
    ys->push_back((a_up ? Crossing(b, a, 1, level) : Crossing(a, b, 1, level)).x());
  }
  std::sort(ys->begin(), ys->end());
  double breadth = 0.0;
  for (size_t i = 0; i + 1 < ys->size(); i += 2) breadth += (*ys)[i + 1] - (*ys)[i];
  return breadth;
}

}  // namespace

std::string MeshEdgeReport::Message() const {
  if (closed()) return "";
  return "mesh is not closed: " + std::to_string(open_edges) + " open edges, " +
         std::to_string(non_manifold_edges) + " non-manifold edges, " +
         std::to_string(misoriented_edges) + " inconsistently oriented edges, e.g. edge " +
         Point(example_a) + "-" + Point(example_b);
}

MeshEdgeReport CheckMeshEdges(const TriangleMesh& m) {
  RequireWellFormed(m);
  // Every directed edge as (undirected key, direction), sorted so each edge's uses are adjacent.
  std::vector<std::pair<std::uint64_t, bool>> uses;
  uses.reserve(3 * m.triangles.size());
  for (const std::array<int, 3>& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint64_t>(tri[k]);
      const auto b = static_cast<std::uint64_t>(tri[(k + 1) % 3]);
      uses.emplace_back(std::min(a, b) << 32 | std::max(a, b), a < b);
    }
  }
  std::sort(uses.begin(), uses.end());
  MeshEdgeReport r;
  bool have_example = false;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i, forward = 0;
    for (; j < uses.size() && uses[j].first == uses[i].first; ++j) forward += uses[j].second;
    const size_t count = j - i;
    ++r.edges;
    const bool open = count == 1, non_manifold = count > 2,
               misoriented = count == 2 && forward != 1;
    r.open_edges += open;
    r.non_manifold_edges += non_manifold;
    r.misoriented_edges += misoriented;
    if ((open || non_manifold || misoriented) && !have_example) {
      r.example_a = m.vertices[uses[i].first >> 32];
      r.example_b = m.vertices[uses[i].first & 0xffffffffu];
      have_example = true;
    }
    i = j;
  }
  return r;
}

double MeshVolume(const TriangleMesh& m) {
  const MeshEdgeReport edges = CheckMeshEdges(m);
  Require(edges.closed(), edges.Message());
  const auto [lo, hi] = Bounds(m);
  const Eigen::Vector3d o = 0.5 * (lo + hi);
  double six_volume = 0.0;
  for (const std::array<int, 3>& tri : m.triangles) {
    const Eigen::Vector3d a = m.vertices[tri[0]] - o, b = m.vertices[tri[1]] - o,
                          c = m.vertices[tri[2]] - o;
    six_volume += a.dot(b.cross(c));
  }
  const double volume = six_volume / 6.0;
  Require(volume > 0.0,
          "mesh is inside out: its triangles enclose a volume of " + std::to_string(volume) +
              " m^3 (normals pointing inwards); reverse each triangle's vertex order");
  return volume;
}

std::vector<Strip> StripsFromMesh(const TriangleMesh& m, int strips) {
  Require(strips >= 2 && strips <= 100000,
          "strips must be in [2, 100000], got " + std::to_string(strips));
  RequireWellFormed(m);
  // Not a structured binding: the lambdas below capture lo, which clang 14 (the fuzz build's)
  // refuses for bindings.
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds = Bounds(m);
  const Eigen::Vector3d& lo = bounds.first;
  const Eigen::Vector3d& hi = bounds.second;
  const double length = hi.x() - lo.x();
  Require(length > 0.0, "mesh has zero extent along x_B");
  MeshVolume(m);  // closed and outward
  const double dx = length / strips;
  const auto station = [&](int i) { return lo.x() + (i + 0.5) * dx; };

  // Triangles by the strips whose station their x range may reach (one strip of margin each
  // side for rounding; Slice decides exactly).
  std::vector<std::vector<int>> candidates(strips);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
    for (int v : m.triangles[t]) {
      t_lo = std::min(t_lo, m.vertices[v].x());
      t_hi = std::max(t_hi, m.vertices[v].x());
    }
    const int first = std::max(0, static_cast<int>(std::floor((t_lo - lo.x()) / dx - 0.5)) - 1);
    const int last =
        std::min(strips - 1, static_cast<int>(std::ceil((t_hi - lo.x()) / dx - 0.5)) + 1);
    for (int i = first; i <= last; ++i) candidates[i].push_back(static_cast<int>(t));
  }

  std::vector<Strip> out(strips);
  std::vector<std::pair<Point2, Point2>> segments;
  std::vector<double> ys;
  for (int i = 0; i < strips; ++i) {
    Strip& s = out[i];
    s.x_B = station(i);
    s.length_m = dx;
    Slice(m, candidates[i], s.x_B, &segments);
    std::array<double, kTabulatedLevels> breadth{};
    if (segments.empty()) {
      s.section = TabulatedSection(0.0, breadth);
      continue;
    }
    // The slice's z extent, then its breadth at the levels spread over it.
    double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
    for (const auto& [a, b] : segments) {
      z_lo = std::min({z_lo, a.y(), b.y()});
      z_hi = std::max({z_hi, a.y(), b.y()});
    }
    const double height = z_hi - z_lo;
    s.center_z_B = 0.5 * (z_lo + z_hi);
    for (int k = 0; k < kTabulatedLevels; ++k) {
      const double level = k == 0                      ? z_lo
                           : k == kTabulatedLevels - 1 ? z_hi
                                                       : s.center_z_B + TabulationLevel(height, k);
      breadth[k] = BreadthAtLevel(segments, level, k == 0, &ys);
    }
    s.section = TabulatedSection(height, breadth);
  }
  return out;
}

}  // namespace towsim::hydro
