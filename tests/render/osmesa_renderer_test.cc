// The OSMesa backend on small images: the water, the ship and the vehicle show where their
// projected positions say; the same state gives the same bytes; a PNG written decodes.
#include "towsim/render/osmesa_renderer.h"

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <filesystem>

#include "towsim/render/models.h"
#include "towsim/render/scene_builder.h"
#include "towsim/scene/scene_io.h"

namespace towsim::render {
namespace {

constexpr int kW = 320, kH = 180;

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = LoadSceneFile(std::string(TOWSIM_SOURCE_DIR) + "/scenes/paper_head_waves.yaml");
    view_ = std::make_unique<SystemView>(scene_);
    models_ = LoadSystemModels(DefaultModelsDir());
    sample_.t_s = 30.0;
    sample_.ship_heave_m = 0.1;
    sample_.ship_pitch_deg = 1.0;
    sample_.vehicle_x_m = -20.9;
    sample_.vehicle_z_m = -15.5;
    sample_.vehicle_pitch_deg = -1.0;
    sample_.weight_pos_m = 0.2;
    pose_ = view_->PoseOf(sample_);
  }
  VisualScene Scene(CameraKind kind) const {
    return BuildVisualScene(*view_, models_, pose_,
                            MakeCamera(*view_, pose_, kind, double(kW) / kH), kW, kH, {});
  }
  // Pixels that differ between two images, as a mask.
  static std::vector<bool> Diff(const Image& a, const Image& b) {
    std::vector<bool> d(static_cast<std::size_t>(a.width) * a.height);
    for (std::size_t i = 0; i < d.size(); ++i) {
      for (int k = 0; k < 3; ++k) d[i] = d[i] || a.rgb[3 * i + k] != b.rgb[3 * i + k];
    }
    return d;
  }
  // The pixel box that the corners of a mesh's bounds project to, grown by `grow` pixels.
  static Eigen::AlignedBox2d ProjectedBox(const VisualScene& v, const MeshInstance& mi,
                                          double grow) {
    Eigen::AlignedBox3d b;
    for (const Eigen::Vector3f& p : mi.mesh->positions) b.extend(p.cast<double>());
    Eigen::AlignedBox2d out;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner = b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
      out.extend(*ProjectToPixel(v, mi.pose_W * corner));
    }
    out.min().array() -= grow;
    out.max().array() += grow;
    return out;
  }
  // Every differing pixel lies in `box`, and the pixel at `at` differs.
  static void ExpectChangeOnlyIn(const std::vector<bool>& diff, const Eigen::AlignedBox2d& box,
                                 const Eigen::Vector2d& at) {
    int changed = 0, outside = 0;
    for (int r = 0; r < kH; ++r) {
      for (int c = 0; c < kW; ++c) {
        if (!diff[static_cast<std::size_t>(r) * kW + c]) continue;
        ++changed;
        if (!box.contains(Eigen::Vector2d(c + 0.5, r + 0.5))) ++outside;
      }
    }
    EXPECT_GT(changed, 0);
    EXPECT_EQ(outside, 0);
    EXPECT_TRUE(diff[static_cast<std::size_t>(at.y()) * kW + static_cast<std::size_t>(at.x())]);
  }

  SceneDef scene_;
  std::unique_ptr<SystemView> view_;
  SystemModels models_;
  Sample sample_;
  SystemPose pose_;
};

// Water seen through the near wall: blue well above red, and above green.
bool Bluish(const std::uint8_t* p) { return p[2] > p[0] + 40 && p[2] > p[1]; }

TEST_F(RendererTest, WaterBelowTheSurfaceSkyAbove) {
  const VisualScene v = Scene(CameraKind::kSide);
  OsMesaRenderer r(kW, kH);
  const Image img = r.Render(BuildDrawList(v));
  // A column ahead of the ship, where nothing but water and sky is. On the near wall (y = −8 m)
  // the surface is at the profile's η; 4 m below it is water (blue well above red), 4 m above
  // it is the sky's vertical gradient, zenith at the top row to horizon at the bottom.
  const double x = pose_.ship_W.translation().x() + 6.0, y = -v.water.half_width_m;
  const double eta = ProfileElevation(v.water, x);
  const Eigen::Vector2d under = *ProjectToPixel(v, {x, y, eta - 4.0});
  const Eigen::Vector2d over = *ProjectToPixel(v, {x, y, eta + 4.0});
  const std::uint8_t* pw = img.Pixel(int(under.x()), int(under.y()));
  EXPECT_TRUE(Bluish(pw)) << int(pw[0]) << " " << int(pw[1]) << " " << int(pw[2]);
  const int row = int(over.y());
  const std::uint8_t* ps = img.Pixel(int(over.x()), row);
  const float f = (static_cast<float>(row) + 0.5f) / kH;
  for (int k = 0; k < 3; ++k) {
    const float sky = 255.0f * ((1.0f - f) * v.sky.zenith[k] + f * v.sky.horizon[k]);
    // Interpolated colour rounded to 8 bits: within 1.5 of the exact value.
    EXPECT_NEAR(ps[k], sky, 1.5) << "channel " << k;
  }
}

TEST_F(RendererTest, ShipAppearsWhereItProjects) {
  VisualScene with = Scene(CameraKind::kSide);
  VisualScene without = with;
  without.meshes.erase(without.meshes.begin(), without.meshes.begin() + 2);  // hull, deckhouse
  OsMesaRenderer r(kW, kH);
  const Image a = r.Render(BuildDrawList(with)), b = r.Render(BuildDrawList(without));
  // Rasterisation covers pixels whose centres are inside a triangle: 1 pixel of slack on the
  // projected bounds of hull and deckhouse together.
  Eigen::AlignedBox2d box = ProjectedBox(with, with.meshes[0], 1.0);
  box.extend(ProjectedBox(with, with.meshes[1], 1.0));
  // The hull's starboard side at mid-length, half-way up its freeboard, is the red hull.
  const Eigen::Vector3d side = with.meshes[0].pose_W * Eigen::Vector3d(0.0, -1.0, 0.8);
  const Eigen::Vector2d at = *ProjectToPixel(with, side);
  ExpectChangeOnlyIn(Diff(a, b), box, at);
  const std::uint8_t* p = a.Pixel(int(at.x()), int(at.y()));
  EXPECT_GT(p[0], 2 * p[2]) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
}

TEST_F(RendererTest, VehicleAppearsWhereItProjects) {
  // Close up (follow camera) so the 2 m vehicle covers many pixels.
  VisualScene with = Scene(CameraKind::kFollow);
  VisualScene without = with;
  without.meshes.erase(without.meshes.begin() + 2, without.meshes.end());  // wings, weight, hull
  OsMesaRenderer r(kW, kH);
  const Image a = r.Render(BuildDrawList(with)), b = r.Render(BuildDrawList(without));
  Eigen::AlignedBox2d box;
  for (std::size_t i = 2; i < 5; ++i) box.extend(ProjectedBox(with, with.meshes[i], 1.0));
  // O_2 is inside the hull (translucent) just above the wing: the picture changes there.
  const Eigen::Vector2d at =
      *ProjectToPixel(with, with.meshes[4].pose_W * Eigen::Vector3d(0.5, 0, 0.1));
  ExpectChangeOnlyIn(Diff(a, b), box, at);
  // Yellow-orange through the water: more red than the blue-green water around it.
  const std::uint8_t* p = a.Pixel(int(at.x()), int(at.y()));
  const std::uint8_t* q = b.Pixel(int(at.x()), int(at.y()));
  EXPECT_GT(int(p[0]) - int(p[2]), int(q[0]) - int(q[2]) + 40)
      << int(p[0]) << " " << int(p[2]) << " vs " << int(q[0]) << " " << int(q[2]);
}

TEST_F(RendererTest, SameStateSameBytes) {
  const DrawList d = BuildDrawList(Scene(CameraKind::kSide));
  OsMesaRenderer r1(kW, kH);
  const Image a = r1.Render(d);
  const Image b = r1.Render(d);
  OsMesaRenderer r2(kW, kH);
  const Image c = r2.Render(BuildDrawList(Scene(CameraKind::kSide)));
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb, c.rgb);
  // And a different state does change the image (the test can fail).
  sample_.t_s += 1.0;
  pose_ = view_->PoseOf(sample_);
  EXPECT_NE(a.rgb, r1.Render(BuildDrawList(Scene(CameraKind::kSide))).rgb);
}

TEST_F(RendererTest, WrittenPngDecodesToThePixels) {
  OsMesaRenderer r(kW, kH);
  const Image img = r.Render(BuildDrawList(Scene(CameraKind::kOrbit)));
  const std::string path =
      (std::filesystem::temp_directory_path() / "towsim_render_test.png").string();
  WritePng(img, path);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
  ASSERT_NE(data, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, kW);
  EXPECT_EQ(h, kH);
  EXPECT_EQ(n, 3);
  EXPECT_TRUE(std::equal(img.rgb.begin(), img.rgb.end(), data));  // PNG is lossless
  stbi_image_free(data);
  std::filesystem::remove(path);
}

TEST_F(RendererTest, RejectsADrawListOfAnotherSize) {
  OsMesaRenderer r(kW, kH);
  DrawList d = BuildDrawList(Scene(CameraKind::kSide));
  d.width_px = 64;
  EXPECT_THROW(r.Render(d), std::invalid_argument);
}

}  // namespace
}  // namespace towsim::render
