#pragma once
// Headless rendering: an EGL context, an offscreen framebuffer and the shared Renderer.

#include <memory>
#include <string>

#include "app/render/egl_context.h"
#include "app/render/framebuffer.h"
#include "app/render/renderer.h"

namespace app {

class OffscreenRenderer {
 public:
  // samples: multisampling of the framebuffer (4 keeps the thin thread smooth). Null with
  // `error` set on failure (no EGL, no shaders, bad size).
  static std::unique_ptr<OffscreenRenderer> create(int width, int height, int samples, std::string& error);

  Renderer& renderer() { return *renderer_; }
  int width() const { return framebuffer_->width(); }
  int height() const { return framebuffer_->height(); }
  Image render(const WorldSnapshot& snapshot, const Bounds& bounds, const OrbitCamera& camera,
               const RenderOptions& options);

 private:
  OffscreenRenderer() = default;
  std::unique_ptr<EglContext> context_;
  std::unique_ptr<Framebuffer> framebuffer_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace app
