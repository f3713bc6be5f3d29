#pragma once
// The generator's output: every mesh file of a dome geometry with its OBJ text.

#include <string>
#include <utility>
#include <vector>

#include "exercises/frs_dome_knot/dome_geometry.h"

namespace exercises {

// (file name, OBJ text) of the dome and of each eyelet, in that order; `source` names the
// geometry file in the files' comments.
std::vector<std::pair<std::string, std::string>> domeMeshFiles(const DomeGeometry& geometry, const std::string& source);

}  // namespace exercises
