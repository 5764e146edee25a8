// The neutral visual scene without GL: camera projection, the water box's tessellation and the
// profile, overlay text.
#include "towsim/render/visual_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "towsim/hydro/frames.h"

namespace towsim::render {
namespace {

VisualScene SideScene() {
  VisualScene s;
  s.width_px = 640;
  s.height_px = 360;
  s.camera.eye_W = {10.0, -40.0, 3.0};
  s.camera.target_W = {10.0, 0.0, -5.0};
  for (int i = 0; i <= 40; ++i) {
    const double x = -10.0 + i;
    s.water.profile.emplace_back(x, 0.25 * std::cos(0.1745 * x));
  }
  return s;
}

TEST(ProjectToPixel, TargetAtCentreAndUpIsUp) {
  const VisualScene s = SideScene();
  // The target lies on the optical axis: exactly the image centre (up to double round-off).
  const auto c = ProjectToPixel(s, s.camera.target_W);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->x(), 320.0, 1e-9);
  EXPECT_NEAR(c->y(), 180.0, 1e-9);
  // +z is up in the image (smaller row), +x to the right (the camera looks from starboard).
  const auto up = ProjectToPixel(s, s.camera.target_W + Eigen::Vector3d(0, 0, 1));
  const auto fwd = ProjectToPixel(s, s.camera.target_W + Eigen::Vector3d(1, 0, 0));
  EXPECT_LT(up->y(), c->y());
  EXPECT_GT(fwd->x(), c->x());
  // Behind the eye: no pixel.
  EXPECT_FALSE(ProjectToPixel(s, s.camera.eye_W + Eigen::Vector3d(0, -5, 0)).has_value());
}

TEST(ProjectToPixel, MatchesThePinholeModel) {
  // A point on the target's plane perpendicular to the view, 1 m to the side at distance d,
  // appears (H/2) / tan(fov/2) / d pixels from the centre (pinhole camera, independent of the
  // matrices).
  VisualScene s = SideScene();
  s.camera.eye_W = {0, -20, 0};
  s.camera.target_W = {0, 0, 0};
  const auto p = ProjectToPixel(s, {1.0, 0.0, 0.0});
  const double f = 180.0 / std::tan(15.0 * hydro::kPi / 180.0);
  EXPECT_NEAR(p->x() - 320.0, f / 20.0, 1e-9);
}

TEST(ProfileElevation, InterpolatesAndClamps) {
  WaterVolume w;
  w.profile = {{0.0, 0.0}, {1.0, 1.0}, {3.0, -1.0}};
  EXPECT_DOUBLE_EQ(ProfileElevation(w, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(ProfileElevation(w, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(ProfileElevation(w, -4.0), 0.0);
  EXPECT_DOUBLE_EQ(ProfileElevation(w, 9.0), -1.0);
}

TEST(BuildDrawList, WallsFacingTheEyeAreLeftToTheTint) {
  const VisualScene s = SideScene();  // eye at y = −40, outside the box's −8 m side
  const DrawList d = BuildDrawList(s);
  // Opaque backdrop: the far long wall, both end walls (the eye is between them in x), the
  // floor. Translucent: the surface. The near long wall is not drawn; the tint stands for it.
  ASSERT_EQ(d.opaque.size(), 4u);
  ASSERT_EQ(d.translucent.size(), 1u);
  EXPECT_EQ(d.translucent[0].mesh->name, "water surface");
  for (const DrawItem& item : d.opaque) {
    bool all_near = true;  // every vertex on the near side y = −8 m: the near long wall
    for (const Eigen::Vector3f& p : item.mesh->positions) {
      all_near = all_near && p.y() + static_cast<float>(d.origin_W.y()) < -7.999f;
    }
    EXPECT_FALSE(all_near);
    EXPECT_FALSE(item.tinted);  // the backdrop is the water's colour already
    for (const Rgba& c : item.mesh->colors) EXPECT_EQ(c.w(), 1.0f);
  }
  // The tint's even samples are the surface profile (float: 1e-5 m).
  const UnderwaterTint& t = d.underwater;
  ASSERT_TRUE(t.enabled);
  ASSERT_EQ(t.eta.size(), static_cast<std::size_t>(UnderwaterTint::kMaxSamples));
  for (std::size_t i = 0; i < t.eta.size(); i += 37) {
    const double x = t.x0 + static_cast<double>(t.dx) * static_cast<double>(i) + d.origin_W.x();
    EXPECT_NEAR(t.eta[i] + d.origin_W.z(), ProfileElevation(s.water, x), 1e-5);
  }
  EXPECT_NEAR(t.x0 + d.origin_W.x(), -10.0, 1e-5);
  EXPECT_NEAR(t.x0 + t.dx * (t.eta.size() - 1) + d.origin_W.x(), 30.0, 1e-4);
}

TEST(BuildDrawList, CableTubeAroundThePolyline) {
  VisualScene s = SideScene();
  Polyline line;
  line.points = {{0, 0, 0}, {1, 0, -1}, {2, 0, -2}};
  line.radius_m = 0.1;
  s.lines.push_back(line);
  const DrawList d = BuildDrawList(s);
  const VisualMesh& tube = *d.opaque.back().mesh;
  ASSERT_EQ(tube.name, "cable");
  ASSERT_EQ(tube.positions.size(), 3u * 8u);  // 8 facets per point
  // Every vertex is one radius from its point (float vertices: 1e-5 m).
  for (std::size_t i = 0; i < tube.positions.size(); ++i) {
    const Eigen::Vector3d p = tube.positions[i].cast<double>() + d.origin_W;
    EXPECT_NEAR((p - line.points[i / 8]).norm(), 0.1, 1e-5);
  }
}

TEST(BuildDrawList, OverlayTextInsideItsBox) {
  VisualScene s = SideScene();
  TextLine t;
  t.text = "t = 1.00 s";
  t.x_px = 10;
  t.y_px = 20;
  t.scale = 2;
  s.texts.push_back(t);
  const DrawList d = BuildDrawList(s);
  ASSERT_GT(d.overlay.indices.size(), 6u);  // the box and glyph quads
  // The first quad is the backing box; every glyph vertex lies inside it.
  const Eigen::Vector3f lo = d.overlay.positions[0], hi = d.overlay.positions[2];
  for (std::size_t i = 4; i < d.overlay.positions.size(); ++i) {
    const Eigen::Vector3f& p = d.overlay.positions[i];
    EXPECT_GE(p.x(), lo.x());
    EXPECT_LE(p.x(), hi.x());
    EXPECT_GE(p.y(), lo.y());
    EXPECT_LE(p.y(), hi.y());
  }
}

}  // namespace
}  // namespace towsim::render
