// The backend-neutral visual scene: what a picture of the towed system contains — meshes with
// poses, the sea (surface profile and water volume), the cable, the sky, text — and the camera
// looking at it, in world coordinates (hydro/frames.h). No GL here: a backend
// (render/osmesa_renderer.h) draws a DrawList made from it, and tests inspect both without GL.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace towsim::render {

/// Colour, components in [0, 1]; alpha < 1 is drawn translucent after all opaque geometry.
using Rgba = Eigen::Vector4f;

/// A triangle mesh in its own frame [m]. For body meshes that is the body frame B (x forward,
/// y to port, z up, origin at the body's reference point).
struct VisualMesh {
  std::string name;  ///< file or part name, for messages
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< one unit normal per position
  std::vector<Rgba> colors;              ///< one per position, or empty (white)
  std::vector<std::uint32_t> indices;    ///< three per triangle
};

/// A mesh placed in the world.
struct MeshInstance {
  std::shared_ptr<const VisualMesh> mesh;  ///< shared, never modified: backends may cache it
  Eigen::Isometry3d pose_W = Eigen::Isometry3d::Identity();  ///< mesh frame → world
  Rgba color = Rgba(1, 1, 1, 1);                             ///< multiplies the vertex colours
};

/// The sea surface η(x, y) on a regular grid: the 3-D sea (an oblique or short-crested one) as it
/// is, not a profile extruded across y. Sample (i, j) is at (x0 + i dx, y0 + j dy).
struct SurfaceGrid {
  double x0_m = 0.0, y0_m = 0.0;
  double dx_m = 1.0, dy_m = 1.0;  ///< spacings, > 0
  int nx = 0, ny = 0;             ///< samples along x and y, each >= 2 when used
  std::vector<double> eta_m;      ///< nx · ny elevations, x fastest: eta_m[j · nx + i]
  bool empty() const { return eta_m.empty(); }
  double x1_m() const { return x0_m + (nx - 1) * dx_m; }
  double y1_m() const { return y0_m + (ny - 1) * dy_m; }
  double At(int i, int j) const { return eta_m[static_cast<std::size_t>(j) * nx + i]; }
  /// η at (x, y): bilinear between the samples, clamped to the grid's edges.
  double Elevation(double x_m, double y_m) const;
};

/// The sea, drawn as a box of water around the towed system; what is inside is tinted as if seen
/// through its near walls. The surface is either one elevation profile along x extruded over
/// y ∈ [−half_width, half_width] (the planar model's long-crested sea), or, when `grid` is not
/// empty, the grid (6-DOF: the 3-D sea), which then also gives the box's extent.
struct WaterVolume {
  std::vector<Eigen::Vector2d> profile;  ///< (x, η) [m], x strictly increasing, >= 2 samples
  double half_width_m = 8.0;             ///< y extent of the box
  SurfaceGrid grid;                      ///< η(x, y); when set, profile and half_width unused
  double bottom_z_m = -40.0;  ///< z of the box's floor (a drawing limit, not the sea bed)
  Rgba surface_color = Rgba(0.16f, 0.45f, 0.62f, 0.55f);  ///< the wave surface seen from above
  Rgba shallow_color = Rgba(0.10f, 0.42f, 0.60f, 0.42f);  ///< side walls at z = 0
  Rgba deep_color = Rgba(0.02f, 0.12f, 0.28f, 0.70f);     ///< side walls at the floor
  /// The grid surface's brightness at the highest crest over the grid's largest |η| (and 2 −
  /// this in the deepest trough), so that a short-crested sea reads from above; 1 for none.
  float crest_brightness = 1.3f;
};

/// A cable or other line, drawn as a tube.
struct Polyline {
  std::vector<Eigen::Vector3d> points;  ///< world [m], >= 2
  double radius_m = 0.05;               ///< drawn radius (a thin cable is widened to be seen)
  Rgba color = Rgba(0.1f, 0.1f, 0.1f, 1.0f);
};

/// Vertical sky gradient behind everything.
struct Sky {
  Rgba zenith = Rgba(0.36f, 0.58f, 0.86f, 1.0f);
  Rgba horizon = Rgba(0.80f, 0.88f, 0.95f, 1.0f);
};

/// One line of overlay text; its box's top-left corner in pixels from the image's top-left.
struct TextLine {
  std::string text;  ///< printable ASCII
  float x_px = 0.0f;
  float y_px = 0.0f;
  float scale = 2.0f;  ///< glyph cell is about 6 × 7 pixels times this
  Rgba color = Rgba(1, 1, 1, 1);
};

/// A perspective camera.
struct Camera {
  Eigen::Vector3d eye_W = Eigen::Vector3d(0, -40, 2);
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  double vertical_fov_deg = 30.0;
  double near_m = 0.5;
  double far_m = 1000.0;
};

/// Everything one picture shows.
struct VisualScene {
  int width_px = 1280;
  int height_px = 720;
  Camera camera;
  Sky sky;
  WaterVolume water;
  std::vector<MeshInstance> meshes;
  std::vector<Polyline> lines;
  std::vector<TextLine> texts;
  Eigen::Vector3d light_dir_W = Eigen::Vector3d(0.3, -0.6, 0.75).normalized();  ///< toward the sun
};

/// OpenGL-style view matrix of the camera, for world points shifted by −origin_W (drawing
/// relative to a nearby origin keeps single-precision vertices exact far from x = 0).
Eigen::Matrix4d ViewMatrix(const Camera& camera, const Eigen::Vector3d& origin_W);
/// OpenGL-style perspective projection (clip z in [−w, w]).
Eigen::Matrix4d ProjectionMatrix(const Camera& camera, double aspect);

/// Pixel where world point p_W appears: (column, row) from the image's top-left corner, pixel
/// (i, j) covering [i, i+1) × [j, j+1). Empty when the point is behind the camera.
std::optional<Eigen::Vector2d> ProjectToPixel(const VisualScene& scene, const Eigen::Vector3d& p_W);

/// A mesh to draw with its model matrix (relative to DrawList::origin_W).
struct DrawItem {
  std::shared_ptr<const VisualMesh> mesh;
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  Rgba color = Rgba(1, 1, 1, 1);
  bool lit = true;         ///< diffuse lighting from light_dir, else the colour as is
  bool persistent = true;  ///< the mesh outlives this frame (a backend may keep it on the GPU)
  bool tinted = true;      ///< under the underwater tint (the sea's own walls and surface: no)
};

/// How water tints what lies below the surface (backends apply it per fragment): at world
/// height z below the local surface η(x), the colour is mixed with the water colour at z — the
/// sea box's wall colour there — by that colour's alpha. Positions relative to the origin.
struct UnderwaterTint {
  static constexpr int kMaxSamples = 512;  ///< profile samples a backend must accept
  bool enabled = false;
  float x0 = 0.0f;         ///< x of eta[0]
  float dx = 1.0f;         ///< spacing of the samples (> 0)
  std::vector<float> eta;  ///< surface z at x0 + i dx, 2 to kMaxSamples values
  float surface_z = 0.0f;  ///< the calm surface z = 0
  float bottom_z = -40.0f;
  Rgba shallow_color = Rgba(0, 0, 0, 0);  ///< at the calm surface
  Rgba deep_color = Rgba(0, 0, 0, 0);     ///< at the bottom (linear in z between)
  /// A surface varying in y too (WaterVolume's grid): its samples at (x0 + i dx, y0 + j dy),
  /// eta_grid[j · nx + i], relative to the origin; when not empty it is used instead of eta.
  std::vector<float> eta_grid;
  int nx = 0, ny = 0;
  float y0 = 0.0f;
  float dy = 1.0f;
};

/// The visual scene as triangles, in drawing order: what backends consume.
struct DrawList {
  int width_px = 0;
  int height_px = 0;
  Eigen::Vector3d origin_W = Eigen::Vector3d::Zero();  ///< positions are relative to it
  Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();
  Eigen::Vector3f light_dir = Eigen::Vector3f::UnitZ();
  Sky sky;
  std::vector<DrawItem> opaque;       ///< depth-tested and written
  std::vector<DrawItem> translucent;  ///< after opaque, far to near, depth-tested, not written
  UnderwaterTint underwater;          ///< applied to the 3-D items marked tinted
  VisualMesh overlay;                 ///< 2-D, positions in pixels from the top-left, z = 0
};

/// Tessellates the scene: the water's walls facing away from the eye and its floor (opaque,
/// the backdrop), meshes, the cable tubes, then translucent meshes and the wave surface, and the
/// overlay text. The walls facing the eye are not drawn: the underwater tint stands for them.
DrawList BuildDrawList(const VisualScene& scene);

/// The surface profile's elevation at x (linear between samples, clamped at the ends).
double ProfileElevation(const WaterVolume& water, double x_m);

/// The surface's elevation at (x, y) as drawn: the grid's (SurfaceGrid::Elevation) when the
/// water has one, else the profile's at x.
double SurfaceElevation(const WaterVolume& water, double x_m, double y_m);

}  // namespace towsim::render
