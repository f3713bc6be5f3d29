#include "exercises/asset_files.h"

#include <cstdlib>
#include <filesystem>

namespace exercises {

std::string findAssetFile(const std::string& nearPath, const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* assets = std::getenv("SUTURESIM_ASSETS"); assets != nullptr && *assets != '\0')
    return (fs::path(assets) / name).string();
  fs::path dir = fs::absolute(fs::path(nearPath), ec).parent_path();
  if (ec) return {};
  while (true) {
    for (const fs::path& candidate : {dir / name, dir / "assets" / name})
      if (fs::is_regular_file(candidate, ec)) {
        // Relative paths keep messages short.
        if (fs::path(nearPath).is_relative()) {
          const fs::path relative = fs::relative(candidate, ec);
          if (!ec && !relative.empty()) return relative.string();
        }
        return candidate.lexically_normal().string();
      }
    if (!dir.has_parent_path() || dir.parent_path() == dir) return {};
    dir = dir.parent_path();
  }
}

}  // namespace exercises
