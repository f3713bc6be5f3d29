#pragma once
// The keys a scene file may use, per map. Internal to the scene library.

#include <string>
#include <vector>

#include "engine/scene/yaml_reader.h"

namespace engine {

KeyList sceneKeys();      ///< the top-level map
KeyList solverKeys();     ///< solver:
KeyList threadKeys();     ///< thread: and each item of threads:
KeyList clampKeys();      ///< each item of clamps:
KeyList loadKeys();       ///< each item of loads:
KeyList pointMassKeys();  ///< each item of point_masses:
KeyList driveKeys();      ///< each item of drives:

KeyList solverMethodNames();      ///< in ConstraintSolver order
KeyList lengthConstraintNames();  ///< in LengthConstraintKind order

// The keys of the map at a dotted path (list indices included), e.g. {"threads", "0", "loads",
// "1"} -> loadKeys(); empty for a path the schema does not know.
KeyList keysAtPath(const std::vector<std::string>& path);

}  // namespace engine
