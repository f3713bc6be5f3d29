#include "app/render/offscreen.h"

namespace app {

std::unique_ptr<OffscreenRenderer> OffscreenRenderer::create(int width, int height, int samples, std::string& error) {
  std::unique_ptr<OffscreenRenderer> o(new OffscreenRenderer);
  o->context_ = EglContext::create(error);
  if (!o->context_) return nullptr;
  o->framebuffer_ = std::make_unique<Framebuffer>();
  error = o->framebuffer_->create(width, height, samples);
  if (!error.empty()) return nullptr;
  o->renderer_ = Renderer::create(findShaderDir(), error);
  if (!o->renderer_) return nullptr;
  return o;
}

Image OffscreenRenderer::render(const WorldSnapshot& snapshot, const Bounds& bounds, const OrbitCamera& camera,
                                const RenderOptions& options) {
  framebuffer_->bind();
  renderer_->render(snapshot, bounds, camera, width(), height(), options);
  return framebuffer_->read();
}

}  // namespace app
