// The OpenGL 3.3 core rasterizer: draws a Scene in whatever context is
// current (OSMesa offscreen; the GUI's GLFW window), through GlApi's
// function table. Shading follows render/shading.hpp; the key light's hard
// shadow comes from a shadow map (3×3 PCF); translucent instances are drawn
// back to front after the opaque ones, back faces first; no AO. Closed
// meshes (TriangleMesh::closed) are drawn with back faces culled; the
// shadow map is redrawn only when casters or the key light move.
#pragma once

#include <functional>
#include <memory>

#include "render/renderer.hpp"

namespace swivel {

class GlSceneRenderer {
 public:
  // Loads the GL function table through get_proc and creates the shaders;
  // the context must be current and stay current for every call.
  explicit GlSceneRenderer(const std::function<void*(const char*)>& get_proc);
  ~GlSceneRenderer();
  GlSceneRenderer(const GlSceneRenderer&) = delete;
  GlSceneRenderer& operator=(const GlSceneRenderer&) = delete;

  // Draws into framebuffer `target` (0: the window's) of settings.width ×
  // settings.height, multisampled inside, resolved into `target`.
  void draw(const Scene& scene, const RenderSettings& settings, unsigned target = 0);
  // Draws offscreen and reads the pixels back.
  Image render(const Scene& scene, const RenderSettings& settings);
  // "OpenGL 4.5 (Core Profile) Mesa …, llvmpipe …".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swivel
