#pragma once
// A problem found in a configuration file (a scene, the material presets, a --set override).

#include <string>

namespace engine {

struct ConfigError {
  std::string file;     ///< the file, or "--set" for a command-line override
  int line = 0;         ///< 1-based; 0 when the problem has no position in a file
  int column = 0;       ///< 1-based; 0 when the problem has no position in a file
  std::string message;  ///< what is wrong, in words a person can act on

  // "file:line:column: message", or "file: message" when there is no position.
  std::string str() const;
};

}  // namespace engine
