#include "towsim/render/visual_scene.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::render {
namespace {

constexpr double kDegToRad = hydro::kPi / 180.0;

Eigen::Vector3f Local(const Eigen::Vector3d& p_W, const Eigen::Vector3d& origin_W) {
  return (p_W - origin_W).cast<float>();
}

// Appends a quad of corners p[0..3] in order around it (backends draw both sides).
void AddQuad(VisualMesh& m, const std::array<Eigen::Vector3f, 4>& p, const std::array<Rgba, 4>& c,
             const Eigen::Vector3f& normal) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (int i = 0; i < 4; ++i) {
    m.positions.push_back(p[i]);
    m.normals.push_back(normal);
    m.colors.push_back(c[i]);
  }
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

// Backdrop colour at height z: shallow at z >= 0 blending to deep at the floor, opaque.
Rgba WallColor(const WaterVolume& w, double z) {
  const float f = static_cast<float>(std::clamp(z / w.bottom_z_m, 0.0, 1.0));
  const Rgba c = (1.0f - f) * w.shallow_color + f * w.deep_color;
  return Rgba(c.x(), c.y(), c.z(), 1.0f);
}

// A vertical wall from the floor up to the surface points `top` (in order along the wall).
std::shared_ptr<VisualMesh> Wall(const WaterVolume& w, const std::vector<Eigen::Vector3d>& top,
                                 const Eigen::Vector3f& normal, const Eigen::Vector3d& origin) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "water wall";
  const Rgba lo = WallColor(w, w.bottom_z_m);
  for (std::size_t i = 0; i + 1 < top.size(); ++i) {
    const Eigen::Vector3d& a = top[i];
    const Eigen::Vector3d& b = top[i + 1];
    const std::array<Eigen::Vector3f, 4> p = {Local({a.x(), a.y(), w.bottom_z_m}, origin),
                                              Local({b.x(), b.y(), w.bottom_z_m}, origin),
                                              Local(b, origin), Local(a, origin)};
    AddQuad(*m, p, {lo, lo, WallColor(w, b.z()), WallColor(w, a.z())}, normal);
  }
  return m;
}

// The box's horizontal extent: the profile's x and ±half_width, or the grid's.
Eigen::AlignedBox2d Extent(const WaterVolume& w) {
  if (!w.grid.empty()) {
    return Eigen::AlignedBox2d(Eigen::Vector2d(w.grid.x0_m, w.grid.y0_m),
                               Eigen::Vector2d(w.grid.x1_m(), w.grid.y1_m()));
  }
  return Eigen::AlignedBox2d(Eigen::Vector2d(w.profile.front().x(), -w.half_width_m),
                             Eigen::Vector2d(w.profile.back().x(), w.half_width_m));
}

// The surface along a wall of the box along x, at its side y < 0 (side −1) or y > 0 (+1).
std::vector<Eigen::Vector3d> LongEdge(const WaterVolume& w, double side) {
  std::vector<Eigen::Vector3d> top;
  if (!w.grid.empty()) {
    const int j = side < 0.0 ? 0 : w.grid.ny - 1;
    const double y = w.grid.y0_m + j * w.grid.dy_m;
    for (int i = 0; i < w.grid.nx; ++i) {
      top.emplace_back(w.grid.x0_m + i * w.grid.dx_m, y, w.grid.At(i, j));
    }
    return top;
  }
  for (const Eigen::Vector2d& q : w.profile) top.emplace_back(q.x(), side * w.half_width_m, q.y());
  return top;
}

// The surface along a wall across y at the box's end, from its −s y side to its +s y side.
std::vector<Eigen::Vector3d> EndEdge(const WaterVolume& w, bool at_max_x) {
  const double s = at_max_x ? 1.0 : -1.0;
  std::vector<Eigen::Vector3d> top;
  if (!w.grid.empty()) {
    const int i = at_max_x ? w.grid.nx - 1 : 0;
    const double x = w.grid.x0_m + i * w.grid.dx_m;
    for (int k = 0; k < w.grid.ny; ++k) {
      const int j = at_max_x ? k : w.grid.ny - 1 - k;
      top.emplace_back(x, w.grid.y0_m + j * w.grid.dy_m, w.grid.At(i, j));
    }
    return top;
  }
  const Eigen::Vector2d e = at_max_x ? w.profile.back() : w.profile.front();
  const double hw = w.half_width_m;
  return {{e.x(), -s * hw, e.y()}, {e.x(), s * hw, e.y()}};
}

std::shared_ptr<VisualMesh> Floor(const WaterVolume& w, const Eigen::Vector3d& origin) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "water floor";
  const Eigen::AlignedBox2d box = Extent(w);
  const double x0 = box.min().x(), x1 = box.max().x(), y0 = box.min().y(), y1 = box.max().y();
  const double z = w.bottom_z_m;
  const Rgba c = WallColor(w, z);
  AddQuad(*m,
          {Local({x0, y0, z}, origin), Local({x0, y1, z}, origin), Local({x1, y1, z}, origin),
           Local({x1, y0, z}, origin)},
          {c, c, c, c}, Eigen::Vector3f(0, 0, -1));
  return m;
}

// The grid surface: normals from central differences, brighter on the crests.
std::shared_ptr<VisualMesh> GridSurface(const WaterVolume& w, const Eigen::Vector3d& origin) {
  const SurfaceGrid& g = w.grid;
  auto m = std::make_shared<VisualMesh>();
  m->name = "water surface";
  double largest = 0.0;
  for (double eta : g.eta_m) largest = std::max(largest, std::abs(eta));
  const double gain = largest > 0.0 ? (w.crest_brightness - 1.0) / largest : 0.0;
  for (int j = 0; j < g.ny; ++j) {
    const int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, g.ny - 1);
    for (int i = 0; i < g.nx; ++i) {
      const int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, g.nx - 1);
      const double sx = (g.At(i1, j) - g.At(i0, j)) / ((i1 - i0) * g.dx_m);
      const double sy = (g.At(i, j1) - g.At(i, j0)) / ((j1 - j0) * g.dy_m);
      const double eta = g.At(i, j);
      m->positions.push_back(Local({g.x0_m + i * g.dx_m, g.y0_m + j * g.dy_m, eta}, origin));
      m->normals.push_back(Eigen::Vector3d(-sx, -sy, 1.0).normalized().cast<float>());
      const auto b = static_cast<float>(1.0 + gain * eta);
      m->colors.push_back(Rgba(b, b, b, 1.0f));
    }
  }
  const auto nx = static_cast<std::uint32_t>(g.nx);
  for (std::uint32_t j = 0; j + 1 < static_cast<std::uint32_t>(g.ny); ++j) {
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;
      for (std::uint32_t k : {a, b, c, a, c, d}) m->indices.push_back(k);
    }
  }
  return m;
}

// The wave surface: the profile extruded over the box's width, normals from the slope.
std::shared_ptr<VisualMesh> Surface(const WaterVolume& w, const Eigen::Vector3d& origin) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "water surface";
  const std::size_t n = w.profile.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i0 = i == 0 ? 0 : i - 1, i1 = std::min(i + 1, n - 1);
    const double slope =
        (w.profile[i1].y() - w.profile[i0].y()) / (w.profile[i1].x() - w.profile[i0].x());
    const Eigen::Vector3f normal = Eigen::Vector3d(-slope, 0.0, 1.0).normalized().cast<float>();
    for (double y : {-w.half_width_m, w.half_width_m}) {
      m->positions.push_back(Local({w.profile[i].x(), y, w.profile[i].y()}, origin));
      m->normals.push_back(normal);
      m->colors.push_back(Rgba(1, 1, 1, 1));
    }
  }
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 3, d = 2 * i + 2;
    for (std::uint32_t k : {a, d, c, a, c, b}) m->indices.push_back(k);
  }
  return m;
}

// A tube of `sides` facets around the polyline.
std::shared_ptr<VisualMesh> Tube(const Polyline& line, const Eigen::Vector3d& origin, int sides) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "cable";
  const std::size_t n = line.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t i0 = i == 0 ? 0 : i - 1, i1 = std::min(i + 1, n - 1);
    Eigen::Vector3d t = line.points[i1] - line.points[i0];
    if (t.norm() == 0.0) t = Eigen::Vector3d::UnitX();
    t.normalize();
    const Eigen::Vector3d ref =
        std::abs(t.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d u = t.cross(ref).normalized(), v = t.cross(u);
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * hydro::kPi * k / sides;
      const Eigen::Vector3d r = std::cos(a) * u + std::sin(a) * v;
      m->positions.push_back(Local(line.points[i] + line.radius_m * r, origin));
      m->normals.push_back(r.cast<float>());
    }
  }
  const auto s = static_cast<std::uint32_t>(sides);
  for (std::uint32_t i = 0; i + 1 < n; ++i) {
    for (std::uint32_t k = 0; k < s; ++k) {
      const std::uint32_t a = i * s + k, b = i * s + (k + 1) % s, c = a + s, d = b + s;
      for (std::uint32_t q : {a, b, d, a, d, c}) m->indices.push_back(q);
    }
  }
  return m;
}

// Text through stb_easy_font's quads, on a translucent dark box.
void AddText(VisualMesh& overlay, const TextLine& line) {
  std::vector<char> text(line.text.begin(), line.text.end());
  text.push_back('\0');
  const float pad = 2.0f * line.scale;
  const float w = static_cast<float>(stb_easy_font_width(text.data())) * line.scale;
  const float h = static_cast<float>(stb_easy_font_height(text.data())) * line.scale;
  const Rgba box(0.0f, 0.0f, 0.0f, 0.45f);
  const float x0 = line.x_px - pad, y0 = line.y_px - pad, x1 = line.x_px + w + pad,
              y1 = line.y_px + h + pad;
  const Eigen::Vector3f n(0, 0, 1);
  AddQuad(overlay, {Eigen::Vector3f(x0, y0, 0), {x0, y1, 0}, {x1, y1, 0}, {x1, y0, 0}},
          {box, box, box, box}, n);
  // stb_easy_font writes 4 vertices of 16 bytes (x, y, z floats, RGBA bytes) per quad.
  std::vector<float> buffer(line.text.size() * 4 * 4 * 70 + 64);
  unsigned char white[4] = {255, 255, 255, 255};
  const int quads = stb_easy_font_print(0.0f, 0.0f, text.data(), white, buffer.data(),
                                        static_cast<int>(buffer.size() * sizeof(float)));
  for (int q = 0; q < quads; ++q) {
    std::array<Eigen::Vector3f, 4> p;
    for (int k = 0; k < 4; ++k) {
      const float* v = &buffer[static_cast<std::size_t>((q * 4 + k) * 4)];
      p[k] = Eigen::Vector3f(line.x_px + v[0] * line.scale, line.y_px + v[1] * line.scale, 0);
    }
    AddQuad(overlay, p, {line.color, line.color, line.color, line.color}, n);
  }
}

}  // namespace

Eigen::Matrix4d ViewMatrix(const Camera& camera, const Eigen::Vector3d& origin_W) {
  const Eigen::Vector3d eye = camera.eye_W - origin_W;
  const Eigen::Vector3d f = (camera.target_W - camera.eye_W).normalized();
  const Eigen::Vector3d s = f.cross(camera.up_W).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = s.transpose();
  v.block<1, 3>(1, 0) = u.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -s.dot(eye);
  v(1, 3) = -u.dot(eye);
  v(2, 3) = f.dot(eye);
  return v;
}

Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect) {
  const double t = 1.0 / std::tan(0.5 * camera.vertical_fov_deg * kDegToRad);
  const double n = camera.near_m, f = camera.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2.0 * f * n / (n - f);
  p(3, 2) = -1.0;
  return p;
}

std::optional<Eigen::Vector2d> ProjectToPixel(const VisualScene& scene,
                                              const Eigen::Vector3d& p_W) {
  const double aspect = static_cast<double>(scene.width_px) / scene.height_px;
  const Eigen::Vector4d clip = ProjectionMatrix(scene.camera, aspect) *
                               ViewMatrix(scene.camera, Eigen::Vector3d::Zero()) *
                               p_W.homogeneous();
  if (clip.w() <= 0.0) return std::nullopt;
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2d((x + 1.0) * 0.5 * scene.width_px, (1.0 - y) * 0.5 * scene.height_px);
}

double ProfileElevation(const WaterVolume& water, double x_m) {
  const auto& p = water.profile;
  if (p.empty()) return 0.0;
  if (x_m <= p.front().x()) return p.front().y();
  if (x_m >= p.back().x()) return p.back().y();
  const auto it = std::upper_bound(p.begin(), p.end(), x_m,
                                   [](double x, const Eigen::Vector2d& q) { return x < q.x(); });
  const Eigen::Vector2d b = *it, a = *(it - 1);
  return a.y() + (b.y() - a.y()) * (x_m - a.x()) / (b.x() - a.x());
}

double SurfaceGrid::Elevation(double x_m, double y_m) const {
  const double u = std::clamp((x_m - x0_m) / dx_m, 0.0, static_cast<double>(nx - 1));
  const double v = std::clamp((y_m - y0_m) / dy_m, 0.0, static_cast<double>(ny - 1));
  const int i = std::min(static_cast<int>(u), nx - 2), j = std::min(static_cast<int>(v), ny - 2);
  const double fu = u - i, fv = v - j;
  const double lo = At(i, j) + fu * (At(i + 1, j) - At(i, j));
  const double hi = At(i, j + 1) + fu * (At(i + 1, j + 1) - At(i, j + 1));
  return lo + fv * (hi - lo);
}

double SurfaceElevation(const WaterVolume& water, double x_m, double y_m) {
  return water.grid.empty() ? ProfileElevation(water, x_m) : water.grid.Elevation(x_m, y_m);
}

DrawList BuildDrawList(const VisualScene& scene) {
  DrawList d;
  d.width_px = scene.width_px;
  d.height_px = scene.height_px;
  d.origin_W = scene.camera.target_W;
  const double aspect = static_cast<double>(scene.width_px) / scene.height_px;
  d.view_projection =
      (ProjectionMatrix(scene.camera, aspect) * ViewMatrix(scene.camera, d.origin_W)).cast<float>();
  d.light_dir = scene.light_dir_W.normalized().cast<float>();
  d.sky = scene.sky;
  const Eigen::Vector3d& o = d.origin_W;
  const Eigen::Vector3d& eye = scene.camera.eye_W;

  // Water walls facing away from the eye are the opaque backdrop; the tint replaces the others.
  const WaterVolume& w = scene.water;
  const bool has_water = w.profile.size() >= 2 || (w.grid.nx >= 2 && w.grid.ny >= 2);
  if (has_water) {
    const Eigen::AlignedBox2d box = Extent(w);
    auto backdrop = [&](std::shared_ptr<VisualMesh> mesh, bool faces_eye) {
      if (faces_eye) return;
      DrawItem item;
      item.lit = false;
      item.persistent = false;
      item.tinted = false;  // already the water's colour
      item.mesh = std::move(mesh);
      d.opaque.push_back(std::move(item));
    };
    for (double side : {-1.0, 1.0}) {
      const bool faces_eye = side < 0.0 ? eye.y() < box.min().y() : eye.y() > box.max().y();
      backdrop(Wall(w, LongEdge(w, side), Eigen::Vector3f(0.0f, static_cast<float>(side), 0.0f), o),
               faces_eye);
    }
    for (bool at_max_x : {false, true}) {
      const float s = at_max_x ? 1.0f : -1.0f;
      backdrop(Wall(w, EndEdge(w, at_max_x), Eigen::Vector3f(s, 0.0f, 0.0f), o),
               at_max_x ? eye.x() > box.max().x() : eye.x() < box.min().x());
    }
    backdrop(Floor(w, o), false);

    // The tint's surface: the grid as it is, or the profile resampled at even spacing.
    UnderwaterTint& t = d.underwater;
    t.enabled = true;
    if (!w.grid.empty()) {
      const SurfaceGrid& g = w.grid;
      t.x0 = static_cast<float>(g.x0_m - o.x());
      t.dx = static_cast<float>(g.dx_m);
      t.y0 = static_cast<float>(g.y0_m - o.y());
      t.dy = static_cast<float>(g.dy_m);
      t.nx = g.nx;
      t.ny = g.ny;
      t.eta_grid.resize(g.eta_m.size());
      for (std::size_t k = 0; k < g.eta_m.size(); ++k) {
        t.eta_grid[k] = static_cast<float>(g.eta_m[k] - o.z());
      }
    } else {
      const double x0 = w.profile.front().x(), x1 = w.profile.back().x();
      const int n = UnderwaterTint::kMaxSamples;
      t.x0 = static_cast<float>(x0 - o.x());
      t.dx = static_cast<float>((x1 - x0) / (n - 1));
      t.eta.resize(n);
      for (int i = 0; i < n; ++i) {
        t.eta[static_cast<std::size_t>(i)] =
            static_cast<float>(ProfileElevation(w, x0 + (x1 - x0) * i / (n - 1)) - o.z());
      }
    }
    t.surface_z = static_cast<float>(-o.z());
    t.bottom_z = static_cast<float>(w.bottom_z_m - o.z());
    t.shallow_color = w.shallow_color;
    t.deep_color = w.deep_color;
  }

  // Meshes (opaque first, translucent after), then the cables.
  for (const MeshInstance& mi : scene.meshes) {
    DrawItem item;
    item.mesh = mi.mesh;
    Eigen::Isometry3d pose = mi.pose_W;
    pose.translation() -= o;
    item.model = pose.matrix().cast<float>();
    item.color = mi.color;
    (mi.color.w() < 1.0f ? d.translucent : d.opaque).push_back(std::move(item));
  }
  for (const Polyline& line : scene.lines) {
    if (line.points.size() < 2) continue;
    DrawItem item;
    item.mesh = Tube(line, o, 8);
    item.color = line.color;
    item.persistent = false;
    d.opaque.push_back(std::move(item));
  }
  if (has_water) {
    DrawItem surface;
    surface.mesh = w.grid.empty() ? Surface(w, o) : GridSurface(w, o);
    surface.color = w.surface_color;
    surface.persistent = false;
    surface.tinted = false;
    d.translucent.push_back(std::move(surface));
  }

  d.overlay.name = "overlay";
  for (const TextLine& t : scene.texts) AddText(d.overlay, t);
  return d;
}

}  // namespace towsim::render
