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

// A vertical wall along x at y = y_wall, from the floor to the wave profile.
std::shared_ptr<VisualMesh> LongWall(const WaterVolume& w, double y_wall, double side,
                                     const Eigen::Vector3d& origin) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "water wall";
  const Eigen::Vector3f n(0.0f, static_cast<float>(side), 0.0f);
  for (std::size_t i = 0; i + 1 < w.profile.size(); ++i) {
    const Eigen::Vector2d a = w.profile[i], b = w.profile[i + 1];
    const std::array<Eigen::Vector3f, 4> p = {
        Local({a.x(), y_wall, w.bottom_z_m}, origin), Local({b.x(), y_wall, w.bottom_z_m}, origin),
        Local({b.x(), y_wall, b.y()}, origin), Local({a.x(), y_wall, a.y()}, origin)};
    const Rgba lo = WallColor(w, w.bottom_z_m);
    AddQuad(*m, p, {lo, lo, WallColor(w, b.y()), WallColor(w, a.y())}, n);
  }
  return m;
}

// A vertical wall across y at the box's end x = profile end.
std::shared_ptr<VisualMesh> EndWall(const WaterVolume& w, bool at_max_x,
                                    const Eigen::Vector3d& origin) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "water wall";
  const Eigen::Vector2d e = at_max_x ? w.profile.back() : w.profile.front();
  const double s = at_max_x ? 1.0 : -1.0, hw = w.half_width_m;
  std::array<Eigen::Vector3f, 4> p = {
      Local({e.x(), -s * hw, w.bottom_z_m}, origin), Local({e.x(), s * hw, w.bottom_z_m}, origin),
      Local({e.x(), s * hw, e.y()}, origin), Local({e.x(), -s * hw, e.y()}, origin)};
  const Rgba lo = WallColor(w, w.bottom_z_m), hi = WallColor(w, e.y());
  AddQuad(*m, p, {lo, lo, hi, hi}, Eigen::Vector3f(static_cast<float>(s), 0.0f, 0.0f));
  return m;
}

std::shared_ptr<VisualMesh> Floor(const WaterVolume& w, const Eigen::Vector3d& origin) {
  auto m = std::make_shared<VisualMesh>();
  m->name = "water floor";
  const double x0 = w.profile.front().x(), x1 = w.profile.back().x(), hw = w.half_width_m;
  const double z = w.bottom_z_m;
  const Rgba c = WallColor(w, z);
  AddQuad(*m,
          {Local({x0, -hw, z}, origin), Local({x0, hw, z}, origin), Local({x1, hw, z}, origin),
           Local({x1, -hw, z}, origin)},
          {c, c, c, c}, Eigen::Vector3f(0, 0, -1));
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
  if (w.profile.size() >= 2) {
    const double hw = w.half_width_m;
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
      backdrop(LongWall(w, side * hw, side, o), side * (eye.y() - side * hw) > 0.0);
    }
    backdrop(EndWall(w, false, o), eye.x() < w.profile.front().x());
    backdrop(EndWall(w, true, o), eye.x() > w.profile.back().x());
    backdrop(Floor(w, o), false);

    // The tint's profile: the surface resampled at even spacing.
    UnderwaterTint& t = d.underwater;
    t.enabled = true;
    const double x0 = w.profile.front().x(), x1 = w.profile.back().x();
    const int n = UnderwaterTint::kMaxSamples;
    t.x0 = static_cast<float>(x0 - o.x());
    t.dx = static_cast<float>((x1 - x0) / (n - 1));
    t.eta.resize(n);
    for (int i = 0; i < n; ++i) {
      t.eta[static_cast<std::size_t>(i)] =
          static_cast<float>(ProfileElevation(w, x0 + (x1 - x0) * i / (n - 1)) - o.z());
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
  if (w.profile.size() >= 2) {
    DrawItem surface;
    surface.mesh = Surface(w, o);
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
