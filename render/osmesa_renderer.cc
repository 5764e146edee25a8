#include "towsim/render/osmesa_renderer.h"

// Core-profile prototypes resolve against libOSMesa itself, which exports the whole GL API;
// libGL must not be linked as well (with both, drawing silently does nothing).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h pulls in the legacy GL/gl.h; glcorearb.h adds the core-profile entry points.
#include <GL/glcorearb.h>

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace towsim::render {
namespace {

constexpr const char* kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
uniform mat4 view_projection;
uniform mat4 model;
out vec3 v_normal;
out vec4 v_color;
out vec3 v_world;
void main() {
  vec4 world = model * vec4(position, 1.0);
  gl_Position = view_projection * world;
  v_normal = mat3(model) * normal;
  v_color = color;
  v_world = world.xyz;
}
)";

constexpr const char* kFragmentShader = R"(#version 450 core
in vec3 v_normal;
in vec4 v_color;
in vec3 v_world;
uniform vec4 tint;
uniform vec3 light_dir;
uniform int lit;
// Underwater tint (render/visual_scene.h UnderwaterTint): the surface profile packed four
// samples per vec4.
uniform int water_on;
uniform vec4 eta4[128];
uniform int eta_n;
uniform float eta_x0, eta_dx, surface_z, bottom_z;
uniform vec4 shallow, deep;
// A surface varying in y too: the grid of samples in a one-channel float texture, bilinear
// between them as the mesh is (texelFetch: no filtering state).
uniform int water_grid;
uniform sampler2D eta_grid;
uniform ivec2 grid_n;
uniform float eta_y0, eta_dy;
out vec4 frag;
float Eta(int i) { return eta4[i >> 2][i & 3]; }
float GridEta(vec2 p) {
  vec2 u = clamp((p - vec2(eta_x0, eta_y0)) / vec2(eta_dx, eta_dy), vec2(0.0), vec2(grid_n - 1));
  ivec2 i = min(ivec2(u), grid_n - 2);
  vec2 f = u - vec2(i);
  float lo = mix(texelFetch(eta_grid, i, 0).r, texelFetch(eta_grid, i + ivec2(1, 0), 0).r, f.x);
  float hi = mix(texelFetch(eta_grid, i + ivec2(0, 1), 0).r, texelFetch(eta_grid, i + 1, 0).r, f.x);
  return mix(lo, hi, f.y);
}
void main() {
  vec4 c = v_color * tint;
  if (lit != 0) {
    float d = abs(dot(normalize(v_normal), light_dir));  // two-sided: plates, open tubes
    c.rgb *= 0.45 + 0.55 * d;
  }
  if (water_on != 0) {
    float eta;
    if (water_grid != 0) {
      eta = GridEta(v_world.xy);
    } else {
      float u = clamp((v_world.x - eta_x0) / eta_dx, 0.0, float(eta_n - 1));
      int i = min(int(u), eta_n - 2);
      eta = mix(Eta(i), Eta(i + 1), u - float(i));
    }
    if (v_world.z < eta) {
      vec4 w = mix(shallow, deep, clamp((v_world.z - surface_z) / (bottom_z - surface_z), 0.0, 1.0));
      c.rgb = mix(c.rgb, w.rgb, w.a);
    }
  }
  frag = c;
}
)";

GLuint Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("OSMesa renderer: shader does not compile: ") + log);
  }
  return s;
}

// Interleaved vertex: position, normal, colour.
struct Vertex {
  float p[3];
  float n[3];
  float c[4];
};

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
  std::shared_ptr<const VisualMesh> keep;  // holds the key's address stable
};

void Upload(const VisualMesh& m, GpuMesh* g, GLenum usage, std::vector<Vertex>* scratch) {
  scratch->resize(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    Vertex& v = (*scratch)[i];
    for (int k = 0; k < 3; ++k) {
      v.p[k] = m.positions[i][k];
      v.n[k] = i < m.normals.size() ? m.normals[i][k] : (k == 2 ? 1.0f : 0.0f);
    }
    for (int k = 0; k < 4; ++k) v.c[k] = i < m.colors.size() ? m.colors[i][k] : 1.0f;
  }
  glBindVertexArray(g->vao);
  glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch->size() * sizeof(Vertex)),
               scratch->data(), usage);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               usage);
  g->count = static_cast<GLsizei>(m.indices.size());
}

void CreateBuffers(GpuMesh* g) {
  glGenVertexArrays(1, &g->vao);
  glGenBuffers(1, &g->vbo);
  glGenBuffers(1, &g->ibo);
  glBindVertexArray(g->vao);
  glBindBuffer(GL_ARRAY_BUFFER, g->vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g->ibo);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, p)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, n)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, c)));
}

void DeleteBuffers(GpuMesh* g) {
  glDeleteBuffers(1, &g->vbo);
  glDeleteBuffers(1, &g->ibo);
  glDeleteVertexArrays(1, &g->vao);
}

}  // namespace

struct OsMesaRenderer::Impl {
  int width = 0, height = 0;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> rgba;  // OSMesa's colour buffer (framebuffer 0), rows from the top
  GLuint program = 0;
  GLint u_view_projection = -1, u_model = -1, u_tint = -1, u_light = -1, u_lit = -1;
  GLint u_water_on = -1, u_eta4 = -1, u_eta_n = -1, u_eta_x0 = -1, u_eta_dx = -1;
  GLint u_surface_z = -1, u_bottom_z = -1, u_shallow = -1, u_deep = -1;
  GLint u_water_grid = -1, u_eta_grid = -1, u_grid_n = -1, u_eta_y0 = -1, u_eta_dy = -1;
  GLuint grid_texture = 0;  // the tint's surface grid (texture unit 0)
  std::vector<float> eta_packed;
  bool water_on = false;  // the tint applies to the items drawn next that are marked tinted

  // Sets the underwater tint's uniforms (or switches it off).
  void SetWater(const UnderwaterTint* t) {
    water_on = t != nullptr && t->enabled &&
               (t->eta.size() >= 2 || (t->nx >= 2 && t->ny >= 2 && !t->eta_grid.empty()));
    if (!water_on) return;
    const bool grid = !t->eta_grid.empty();
    glUniform1i(u_water_grid, grid ? 1 : 0);
    if (grid) {
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, grid_texture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, t->nx, t->ny, 0, GL_RED, GL_FLOAT,
                   t->eta_grid.data());
      glUniform1i(u_eta_grid, 0);
      glUniform2i(u_grid_n, t->nx, t->ny);
      glUniform1f(u_eta_y0, t->y0);
      glUniform1f(u_eta_dy, t->dy);
    } else {
      const std::size_t n = std::min<std::size_t>(t->eta.size(), UnderwaterTint::kMaxSamples);
      eta_packed.assign(UnderwaterTint::kMaxSamples, 0.0f);
      std::copy(t->eta.begin(), t->eta.begin() + static_cast<std::ptrdiff_t>(n),
                eta_packed.begin());
      glUniform4fv(u_eta4, UnderwaterTint::kMaxSamples / 4, eta_packed.data());
      glUniform1i(u_eta_n, static_cast<GLint>(n));
    }
    glUniform1f(u_eta_x0, t->x0);
    glUniform1f(u_eta_dx, t->dx);
    glUniform1f(u_surface_z, t->surface_z);
    glUniform1f(u_bottom_z, t->bottom_z);
    glUniform4fv(u_shallow, 1, t->shallow_color.data());
    glUniform4fv(u_deep, 1, t->deep_color.data());
  }
  std::unordered_map<const VisualMesh*, GpuMesh> persistent;
  GpuMesh stream;  // per-frame geometry
  std::vector<Vertex> scratch;

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() == context) return;  // rebinding costs a framebuffer set-up
    if (!OSMesaMakeCurrent(context, rgba.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesa renderer: OSMesaMakeCurrent failed");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the image's top row
  }

  void Draw(const DrawItem& item, const Eigen::Matrix4f& view_projection) {
    if (!item.mesh || item.mesh->indices.empty()) return;
    GpuMesh* g = &stream;
    if (item.persistent) {
      auto it = persistent.find(item.mesh.get());
      if (it == persistent.end()) {
        if (persistent.size() >= 256) {  // callers that make new meshes each frame: start over
          for (auto& [key, old] : persistent) DeleteBuffers(&old);
          persistent.clear();
        }
        GpuMesh fresh;
        fresh.keep = item.mesh;
        CreateBuffers(&fresh);
        Upload(*item.mesh, &fresh, GL_STATIC_DRAW, &scratch);
        it = persistent.emplace(item.mesh.get(), fresh).first;
      }
      g = &it->second;
    } else {
      Upload(*item.mesh, &stream, GL_STREAM_DRAW, &scratch);
    }
    glBindVertexArray(g->vao);
    glUniformMatrix4fv(u_view_projection, 1, GL_FALSE, view_projection.data());
    glUniformMatrix4fv(u_model, 1, GL_FALSE, item.model.data());
    glUniform4fv(u_tint, 1, item.color.data());
    glUniform1i(u_lit, item.lit ? 1 : 0);
    glUniform1i(u_water_on, water_on && item.tinted ? 1 : 0);
    glDrawElements(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, nullptr);
  }
};

OsMesaRenderer::OsMesaRenderer(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (width_px < 1 || height_px < 1) {
    throw std::invalid_argument("OSMesa renderer: image size must be positive");
  }
  m.width = width_px;
  m.height = height_px;
  m.rgba.assign(4u * static_cast<std::size_t>(width_px) * height_px, 0);
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  m.context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!m.context) {
    throw std::runtime_error(
        "OSMesa renderer: no OpenGL 4.5 core context (is Debian's libosmesa6 installed?)");
  }
  m.MakeCurrent();
  const GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
  m.program = glCreateProgram();
  glAttachShader(m.program, vs);
  glAttachShader(m.program, fs);
  glLinkProgram(m.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(m.program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("OSMesa renderer: shader program does not link");
  m.u_view_projection = glGetUniformLocation(m.program, "view_projection");
  m.u_model = glGetUniformLocation(m.program, "model");
  m.u_tint = glGetUniformLocation(m.program, "tint");
  m.u_light = glGetUniformLocation(m.program, "light_dir");
  m.u_lit = glGetUniformLocation(m.program, "lit");
  m.u_water_on = glGetUniformLocation(m.program, "water_on");
  m.u_eta4 = glGetUniformLocation(m.program, "eta4");
  m.u_eta_n = glGetUniformLocation(m.program, "eta_n");
  m.u_eta_x0 = glGetUniformLocation(m.program, "eta_x0");
  m.u_eta_dx = glGetUniformLocation(m.program, "eta_dx");
  m.u_surface_z = glGetUniformLocation(m.program, "surface_z");
  m.u_bottom_z = glGetUniformLocation(m.program, "bottom_z");
  m.u_shallow = glGetUniformLocation(m.program, "shallow");
  m.u_deep = glGetUniformLocation(m.program, "deep");
  m.u_water_grid = glGetUniformLocation(m.program, "water_grid");
  m.u_eta_grid = glGetUniformLocation(m.program, "eta_grid");
  m.u_grid_n = glGetUniformLocation(m.program, "grid_n");
  m.u_eta_y0 = glGetUniformLocation(m.program, "eta_y0");
  m.u_eta_dy = glGetUniformLocation(m.program, "eta_dy");
  glGenTextures(1, &m.grid_texture);
  glBindTexture(GL_TEXTURE_2D, m.grid_texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  CreateBuffers(&m.stream);
}

OsMesaRenderer::~OsMesaRenderer() {
  Impl& m = *impl_;
  if (!m.context) return;
  if (OSMesaMakeCurrent(m.context, m.rgba.data(), GL_UNSIGNED_BYTE, m.width, m.height)) {
    for (auto& [key, g] : m.persistent) DeleteBuffers(&g);
    DeleteBuffers(&m.stream);
    glDeleteTextures(1, &m.grid_texture);
    glDeleteProgram(m.program);
  }
  OSMesaDestroyContext(m.context);
}

int OsMesaRenderer::width_px() const { return impl_->width; }
int OsMesaRenderer::height_px() const { return impl_->height; }

std::string OsMesaRenderer::Describe() const {
  impl_->MakeCurrent();
  return std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + ", " +
         reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

void OsMesaRenderer::Render(const DrawList& list, Image* out) {
  Impl& m = *impl_;
  if (list.width_px != m.width || list.height_px != m.height) {
    throw std::invalid_argument("OSMesa renderer: draw list is " + std::to_string(list.width_px) +
                                "x" + std::to_string(list.height_px) + ", renderer is " +
                                std::to_string(m.width) + "x" + std::to_string(m.height));
  }
  m.MakeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);  // OSMesa copies pixels out of framebuffer 0 only
  glViewport(0, 0, m.width, m.height);
  glDisable(GL_CULL_FACE);
  glClearColor(list.sky.horizon.x(), list.sky.horizon.y(), list.sky.horizon.z(), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(m.program);
  glUniform3fv(m.u_light, 1, list.light_dir.data());

  // 2-D pass matrix: pixels from the top-left → clip space.
  Eigen::Matrix4f pixels = Eigen::Matrix4f::Identity();
  pixels(0, 0) = 2.0f / static_cast<float>(m.width);
  pixels(0, 3) = -1.0f;
  pixels(1, 1) = -2.0f / static_cast<float>(m.height);
  pixels(1, 3) = 1.0f;

  // The 3-D scene's opaque part, with depth writes; what is under water is tinted.
  m.SetWater(&list.underwater);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  for (const DrawItem& item : list.opaque) m.Draw(item, list.view_projection);

  // Sky: a screen-sized gradient (zenith at the top) at the far plane, drawn after the opaque
  // geometry so the depth test spares the pixels already covered (most of them, by water).
  {
    auto sky = std::make_shared<VisualMesh>();
    const float w = static_cast<float>(m.width), h = static_cast<float>(m.height);
    sky->positions = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
    sky->normals.assign(4, Eigen::Vector3f::UnitZ());
    sky->colors = {list.sky.zenith, list.sky.zenith, list.sky.horizon, list.sky.horizon};
    sky->indices = {0, 1, 2, 0, 2, 3};
    DrawItem item;
    item.mesh = sky;
    item.lit = false;
    item.persistent = false;
    Eigen::Matrix4f far_plane = pixels;
    far_plane(2, 2) = 0.0f;
    far_plane(2, 3) = 1.0f;  // NDC z = 1: depth 1.0, the cleared value
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    m.SetWater(nullptr);
    m.Draw(item, far_plane);
    m.SetWater(&list.underwater);
    glDepthFunc(GL_LESS);
  }

  // Translucent geometry over it, depth-tested but not written.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const DrawItem& item : list.translucent) m.Draw(item, list.view_projection);

  // Overlay text on top.
  glDisable(GL_DEPTH_TEST);
  m.SetWater(nullptr);
  if (!list.overlay.indices.empty()) {
    DrawItem item;
    item.mesh = std::shared_ptr<const VisualMesh>(&list.overlay, [](const VisualMesh*) {});
    item.lit = false;
    item.persistent = false;
    m.Draw(item, pixels);
  }
  glDepthMask(GL_TRUE);
  glFinish();

  // RGBA → RGB.
  out->width = m.width;
  out->height = m.height;
  const std::size_t n = static_cast<std::size_t>(m.width) * m.height;
  out->rgb.resize(3 * n);
  const std::uint8_t* src = m.rgba.data();
  std::uint8_t* dst = out->rgb.data();
  for (std::size_t i = 0; i < n; ++i, src += 4, dst += 3) {
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
  }
}

Image OsMesaRenderer::Render(const DrawList& list) {
  Image image;
  Render(list, &image);
  return image;
}

}  // namespace towsim::render
