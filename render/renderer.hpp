// The one interface both backends draw a Scene through.
#pragma once

#include <memory>
#include <string>

#include "render/image.hpp"
#include "render/scene.hpp"

namespace swivel {

struct RenderSettings {
  int width = 1280, height = 720;
  // Samples per pixel: jittered camera rays (Embree); GL: MSAA samples
  // when > 1, else one sample smoothed by FXAA (llvmpipe's MSAA is 4× only
  // and costs about three single-sampled frames).
  int samples_per_pixel = 4;
  bool shadows = true;             // hard shadows of the key light
  bool ambient_occlusion = true;   // Embree: AO rays; GL: none
  int ao_rays_per_sample = 2;      // Embree
  double ao_distance_m = 0.35;     // Embree: occluders farther away do not darken
  int threads = 0;                 // Embree: 0 = all cores; the image never depends on it
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual Image render(const Scene& scene, const RenderSettings& settings) = 0;
  virtual std::string name() const = 0;
};

// Embree 3 ray tracer (render/embree_renderer.cpp).
std::unique_ptr<Renderer> make_embree_renderer();
// OpenGL 3.3 core through OSMesa (llvmpipe), offscreen. Throws
// std::runtime_error when libOSMesa cannot be loaded or gives no core context.
std::unique_ptr<Renderer> make_osmesa_renderer();

}  // namespace swivel
