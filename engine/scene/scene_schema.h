#pragma once
// The keys a scene file may use, per map. Internal to the scene library.

#include <string>
#include <vector>

#include "engine/scene/yaml_reader.h"

namespace engine {

KeyList sceneKeys();        ///< the top-level map
KeyList solverKeys();       ///< solver:
KeyList threadKeys();       ///< thread: and each item of threads:
KeyList clampKeys();        ///< each item of clamps:
KeyList loadKeys();         ///< each item of loads:
KeyList pointMassKeys();    ///< each item of point_masses:
KeyList driveKeys();        ///< each item of drives:
KeyList contactKeys();      ///< contact:
KeyList obstacleKeys();     ///< each item of obstacles: (all types)
KeyList threadShapeKeys();  ///< a thread's shape: (all types)

KeyList solverMethodNames();      ///< in ConstraintSolver order
KeyList lengthConstraintNames();  ///< in LengthConstraintKind order
KeyList obstacleTypeNames();      ///< in ShapeType order
KeyList threadShapeTypeNames();   ///< in ThreadShapeType order

// The kinds of a thread's shape: map.
enum class ThreadShapeType { Straight, Helix, OverhandKnot, Points };

// The keys an obstacle or a thread shape of one type (an index of the names above) may have,
// and those it must have.
KeyList obstacleKeysFor(int type);
KeyList obstacleRequiredKeys(int type);
KeyList threadShapeKeysFor(int type);
KeyList threadShapeRequiredKeys(int type);

// The keys of the map at a dotted path (list indices included), e.g. {"threads", "0", "loads",
// "1"} -> loadKeys(); empty for a path the schema does not know.
KeyList keysAtPath(const std::vector<std::string>& path);

}  // namespace engine
