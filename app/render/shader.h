#pragma once
// GLSL programs built from the files in shaders/, found at run time.

#include <string>

#include "app/render/gl.h"

namespace app {

// The shaders folder: $SUTURESIM_SHADERS if set, else `shaders/` next to the executable, else the
// source tree's. Empty if none of them has the shaders.
std::string findShaderDir();

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Compiles dir/vertexFile and dir/fragmentFile; on failure returns false with a message.
  bool build(const std::string& dir, const std::string& vertexFile, const std::string& fragmentFile,
             std::string& error);
  void use() const { glUseProgram(id_); }
  GLint location(const char* name) const { return glGetUniformLocation(id_, name); }
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace app
