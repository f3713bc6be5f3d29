#pragma once
// Reading a whole file as text (shaders, the scene a recording names).

#include <fstream>
#include <sstream>
#include <string>

namespace app {

// The file's bytes in out; false when it cannot be opened.
inline bool readTextFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

}  // namespace app
