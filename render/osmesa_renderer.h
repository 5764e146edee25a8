// The OSMesa backend: draws a DrawList (render/visual_scene.h) off-screen with Mesa's llvmpipe
// (OpenGL 4.5 core, no display, no GPU) and returns the pixels. This header includes no GL; only
// osmesa_renderer.cc does.
#pragma once

#include <memory>
#include <string>

#include "towsim/render/image.h"
#include "towsim/render/visual_scene.h"

namespace towsim::render {

/// One OSMesa context with a width × height colour and depth buffer. Not thread-safe; use one
/// renderer per thread. Its meshes marked persistent stay on the GPU while it lives.
class OsMesaRenderer {
 public:
  /// Creates the context. Throws std::runtime_error if OSMesa cannot give an OpenGL 4.5 core
  /// context or the shaders do not build.
  OsMesaRenderer(int width_px, int height_px);
  ~OsMesaRenderer();
  OsMesaRenderer(const OsMesaRenderer&) = delete;
  OsMesaRenderer& operator=(const OsMesaRenderer&) = delete;

  int width_px() const;
  int height_px() const;
  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile)".
  std::string Describe() const;

  /// Draws `list` (its size must equal the renderer's; throws std::invalid_argument otherwise)
  /// and writes the finished pixels into `out` (resized as needed; no allocation when reused).
  void Render(const DrawList& list, Image* out);
  Image Render(const DrawList& list);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace towsim::render
