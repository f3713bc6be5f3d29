#pragma once
// The obstacles: list of a scene (rigid shapes the threads collide with). Internal to the scene
// library.

#include <string>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/scene/yaml_reader.h"

namespace engine {

// Reads every item of `list` into `shapes` (items with problems are reported and left out).
// Mesh paths are relative to sceneDirectory; each mesh file is loaded once per (file, scale).
void readObstacles(YamlReader& reader, const YAML::Node& list, const std::string& sceneDirectory,
                   std::vector<Shape>& shapes);

// The rotation taking local +z onto `axis` (the smallest such), after a rotation by twistDegrees
// about local z.
Mat3 obstacleRotation(const Vec3& axis, Real twistDegrees);

}  // namespace engine
