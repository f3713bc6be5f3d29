#pragma once
// Finding the project's asset files from a config's location.

#include <string>

namespace exercises {

// $SUTURESIM_ASSETS/NAME when that variable is set, else the first NAME or assets/NAME in the
// directory of `nearPath` or one of its parents (relative when nearPath is). Empty when there is none.
std::string findAssetFile(const std::string& nearPath, const std::string& name);

}  // namespace exercises
