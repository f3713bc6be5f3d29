#include "app/render/shader.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "app/text_file.h"

#ifndef SUTURESIM_SOURCE_DIR
#define SUTURESIM_SOURCE_DIR "."
#endif

namespace app {
namespace {

GLuint compile(GLenum type, const std::string& source, const std::string& name, std::string& error) {
  const GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    glGetShaderInfoLog(s, length, nullptr, log.data());
    std::string first(log.data());
    if (const auto nl = first.find('\n'); nl != std::string::npos) first.resize(nl);
    error = name + ": " + first;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

std::string findShaderDir() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("SUTURESIM_SHADERS"); env && *env) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / "shaders");
  candidates.push_back(fs::path(SUTURESIM_SOURCE_DIR) / "shaders");
  for (const fs::path& dir : candidates)
    if (fs::is_regular_file(dir / "lit.frag", ec)) return dir.string();
  return {};
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

bool ShaderProgram::build(const std::string& dir, const std::string& vertexFile, const std::string& fragmentFile,
                          std::string& error) {
  std::string vs, fs;
  const std::string vp = dir + "/" + vertexFile, fp = dir + "/" + fragmentFile;
  if (!readTextFile(vp, vs)) {
    error = "cannot read shader " + vp;
    return false;
  }
  if (!readTextFile(fp, fs)) {
    error = "cannot read shader " + fp;
    return false;
  }
  const GLuint v = compile(GL_VERTEX_SHADER, vs, vp, error);
  if (!v) return false;
  const GLuint f = compile(GL_FRAGMENT_SHADER, fs, fp, error);
  if (!f) {
    glDeleteShader(v);
    return false;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[512] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    error = "linking " + vertexFile + " + " + fragmentFile + ": " + log;
    glDeleteProgram(p);
    return false;
  }
  if (id_) glDeleteProgram(id_);
  id_ = p;
  return true;
}

}  // namespace app
