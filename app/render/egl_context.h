#pragma once
// A headless OpenGL 3.3 core context through EGL on Mesa's surfaceless platform: no display and
// no X server. Draw into a Framebuffer.

#include <memory>
#include <string>

namespace app {

class EglContext {
 public:
  // Creates the context and makes it current on this thread; null with `error` set on failure.
  static std::unique_ptr<EglContext> create(std::string& error);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void makeCurrent();
  std::string renderer() const;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace app
