#pragma once
// An offscreen render target: multisampled colour and depth, resolved into a plain framebuffer
// to read the pixels back. Needs a current GL context.

#include <string>

#include "app/render/gl.h"
#include "app/render/image.h"

namespace app {

class Framebuffer {
 public:
  Framebuffer() = default;
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // samples 0 or 1: no multisampling. Empty on success, else why not.
  std::string create(int width, int height, int samples);
  void bind() const;  ///< draw into it, with the viewport set to its size
  Image read();       ///< resolve and read back the colour
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  GLuint resolveFbo_ = 0, resolveColor_ = 0;
};

}  // namespace app
