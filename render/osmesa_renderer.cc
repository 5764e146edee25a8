#include "render/osmesa_renderer.h"

// Core-profile prototypes resolve against libOSMesa itself, which exports the whole GL API;
// libGL must not be linked as well (with both, drawing silently does nothing).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h pulls in the legacy GL/gl.h; glcorearb.h adds the core-profile entry points.
#include <GL/glcorearb.h>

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
void main() {
  gl_Position = view_projection * model * vec4(position, 1.0);
  v_normal = mat3(model) * normal;
  v_color = color;
}
)";

constexpr const char* kFragmentShader = R"(#version 450 core
in vec3 v_normal;
in vec4 v_color;
uniform vec4 tint;
uniform vec3 light_dir;
uniform int lit;
out vec4 frag;
void main() {
  vec4 c = v_color * tint;
  if (lit != 0) {
    float d = abs(dot(normalize(v_normal), light_dir));  // two-sided: plates, open tubes
    c.rgb *= 0.45 + 0.55 * d;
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
  std::shared_ptr<const TriangleMesh> keep;  // holds the key's address stable
};

void Upload(const TriangleMesh& m, GpuMesh* g, GLenum usage, std::vector<Vertex>* scratch) {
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
  std::unordered_map<const TriangleMesh*, GpuMesh> persistent;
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
  CreateBuffers(&m.stream);
}

OsMesaRenderer::~OsMesaRenderer() {
  Impl& m = *impl_;
  if (!m.context) return;
  if (OSMesaMakeCurrent(m.context, m.rgba.data(), GL_UNSIGNED_BYTE, m.width, m.height)) {
    for (auto& [key, g] : m.persistent) DeleteBuffers(&g);
    DeleteBuffers(&m.stream);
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

  // Sky: a screen-filling gradient, zenith at the top.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  {
    auto sky = std::make_shared<TriangleMesh>();
    const float w = static_cast<float>(m.width), h = static_cast<float>(m.height);
    sky->positions = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
    sky->normals.assign(4, Eigen::Vector3f::UnitZ());
    sky->colors = {list.sky.zenith, list.sky.zenith, list.sky.horizon, list.sky.horizon};
    sky->indices = {0, 1, 2, 0, 2, 3};
    DrawItem item;
    item.mesh = sky;
    item.lit = false;
    item.persistent = false;
    m.Draw(item, pixels);
  }

  // The 3-D scene: opaque with depth writes, then translucent over it.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  for (const DrawItem& item : list.opaque) m.Draw(item, list.view_projection);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const DrawItem& item : list.translucent) m.Draw(item, list.view_projection);

  // Overlay text on top.
  glDisable(GL_DEPTH_TEST);
  if (!list.overlay.indices.empty()) {
    DrawItem item;
    item.mesh = std::shared_ptr<const TriangleMesh>(&list.overlay, [](const TriangleMesh*) {});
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
