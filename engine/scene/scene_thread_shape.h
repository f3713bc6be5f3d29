#pragma once
// A thread's initial shape: map (straight, helix, overhand_knot or points). Internal to the scene
// library.

#include <optional>
#include <string>
#include <vector>

#include "engine/scene/yaml_reader.h"
#include "engine/thread/thread.h"

namespace engine {

// What a shape: map says; read with the thread's map, built once the thread's length and material
// are known.
struct ThreadShapeSpec {
  bool given = false;  ///< the thread has a shape: key
  bool valid = false;  ///< it was read without problems
  int type = -1;       ///< a ThreadShapeType, or -1 when missing or invalid
  YAML::Node node;     ///< the shape's map, where problems of the shape as a whole are reported
  YamlReader::Context context = nullptr;
  std::string what;  ///< "thread.shape", for messages
  Vec3 start = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
  Vec3 axis = Vec3::UnitZ();
  Vec3 center = Vec3::Zero();
  Real radius = 0;                ///< helix [m]
  Real pitch = 0;                 ///< helix: rise per turn [m]
  Real size = 0;                  ///< knot: loop size [m]
  std::optional<Real> clearance;  ///< knot: between strands [m]; default 3 collision diameters
  std::vector<Vec3> points;
  YAML::Node pointsNode;
  YamlReader::Context pointsContext = nullptr;
};

ThreadShapeSpec readThreadShape(YamlReader& reader, const YAML::Node& map, const std::string& what);

// Sets def's start and direction (straight) or its centerline (the other types); def.length and
// def.material must be final. Reports a knot the thread is too short for, a knot that cannot keep
// its clearance and a centreline shorter than the thread.
void buildThreadShape(YamlReader& reader, const ThreadShapeSpec& spec, ThreadDef& def);

// Cuts a polyline at arc length `length` (unchanged when it is not longer).
void trimPolyline(std::vector<Vec3>& points, Real length);

}  // namespace engine
