#include "engine/scene/scene_schema.h"

#include <array>
#include <cctype>

#include "engine/scene/material_fields.h"

namespace engine {
namespace {

constexpr std::array<std::string_view, 13> kScene = {
    "name",   "time_step", "duration", "gravity", "solver",       "contact", "obstacles",
    "thread", "threads",   "clamps",   "loads",   "point_masses", "drives"};
constexpr std::array<std::string_view, 8> kSolver = {"method",        "iterations",     "tolerance",
                                                     "stabilization", "damping_mass",   "damping_stiffness",
                                                     "quasi_static",  "constraint_work"};
constexpr std::array<std::string_view, 14> kThread = {
    "length",    "segments",  "material", "material_overrides",
    "start",     "direction", "shape",    "shape_relax_time",
    "length_constraint", "compliant", "clamps", "loads",
    "point_masses", "drives"};
constexpr std::array<std::string_view, 4> kClamp = {"node", "position", "rotation", "spin"};
constexpr std::array<std::string_view, 5> kLoad = {"node", "force", "torque", "ramp", "ramp_start"};
constexpr std::array<std::string_view, 2> kPointMass = {"node", "mass"};
constexpr std::array<std::string_view, 2> kDrive = {"node", "keyframes"};
constexpr std::array<std::string_view, 7> kContact = {
    "enabled", "self_contact", "polyline", "tolerance", "margin", "thread_friction", "stabilization"};

// Obstacles: every type takes the pose keys and friction.
constexpr std::array<std::string_view, 10> kObstacle = {
    "type", "position", "axis", "twist", "radius", "half_length", "ring_radius", "mesh", "scale", "friction"};
constexpr std::array<std::string_view, 6> kObstacleTypes = {"sphere", "capsule", "cylinder",
                                                            "plane",  "torus",   "mesh"};
constexpr std::array<std::string_view, 6> kSphere = {"type",  "position", "axis",
                                                     "twist", "radius",   "friction"};
constexpr std::array<std::string_view, 7> kCapsule = {"type",   "position",    "axis",    "twist",
                                                      "radius", "half_length", "friction"};
constexpr std::array<std::string_view, 5> kPlane = {"type", "position", "axis", "twist", "friction"};
constexpr std::array<std::string_view, 7> kTorus = {"type",   "position",    "axis",    "twist",
                                                    "radius", "ring_radius", "friction"};
constexpr std::array<std::string_view, 7> kMesh = {"type", "position", "axis",    "twist",
                                                   "mesh", "scale",    "friction"};
constexpr std::array<std::string_view, 2> kNeedsRadius = {"type", "radius"};
constexpr std::array<std::string_view, 3> kNeedsHalfLength = {"type", "radius", "half_length"};
constexpr std::array<std::string_view, 1> kNeedsType = {"type"};
constexpr std::array<std::string_view, 3> kNeedsRingRadius = {"type", "radius", "ring_radius"};
constexpr std::array<std::string_view, 2> kNeedsMesh = {"type", "mesh"};

// Thread shapes.
constexpr std::array<std::string_view, 10> kThreadShape = {
    "type", "start", "direction", "axis", "radius", "pitch", "center", "size", "clearance", "points"};
constexpr std::array<std::string_view, 4> kThreadShapeTypes = {"straight", "helix", "overhand_knot",
                                                               "points"};
constexpr std::array<std::string_view, 3> kStraight = {"type", "start", "direction"};
constexpr std::array<std::string_view, 5> kHelix = {"type", "start", "axis", "radius", "pitch"};
constexpr std::array<std::string_view, 4> kKnot = {"type", "center", "size", "clearance"};
constexpr std::array<std::string_view, 2> kPoints = {"type", "points"};
constexpr std::array<std::string_view, 3> kNeedsPitch = {"type", "radius", "pitch"};
constexpr std::array<std::string_view, 2> kNeedsSize = {"type", "size"};
constexpr std::array<std::string_view, 2> kNeedsPoints = {"type", "points"};

constexpr std::array<std::string_view, 2> kMethods = {"direct", "gauss_seidel"};
constexpr std::array<std::string_view, 3> kLengthConstraints = {"bezier", "chord", "none"};

bool isIndex(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

KeyList sceneKeys() { return kScene; }
KeyList solverKeys() { return kSolver; }
KeyList threadKeys() { return kThread; }
KeyList clampKeys() { return kClamp; }
KeyList loadKeys() { return kLoad; }
KeyList pointMassKeys() { return kPointMass; }
KeyList driveKeys() { return kDrive; }
KeyList contactKeys() { return kContact; }
KeyList obstacleKeys() { return kObstacle; }
KeyList threadShapeKeys() { return kThreadShape; }
KeyList solverMethodNames() { return kMethods; }
KeyList lengthConstraintNames() { return kLengthConstraints; }
KeyList obstacleTypeNames() { return kObstacleTypes; }
KeyList threadShapeTypeNames() { return kThreadShapeTypes; }

KeyList obstacleKeysFor(int type) {
  switch (type) {
    case 0:
      return kSphere;
    case 1:
    case 2:
      return kCapsule;
    case 3:
      return kPlane;
    case 4:
      return kTorus;
    case 5:
      return kMesh;
    default:
      return kObstacle;
  }
}

KeyList obstacleRequiredKeys(int type) {
  switch (type) {
    case 0:
      return kNeedsRadius;
    case 1:
    case 2:
      return kNeedsHalfLength;
    case 4:
      return kNeedsRingRadius;
    case 5:
      return kNeedsMesh;
    default:
      return kNeedsType;
  }
}

KeyList threadShapeKeysFor(int type) {
  switch (type) {
    case 0:
      return kStraight;
    case 1:
      return kHelix;
    case 2:
      return kKnot;
    case 3:
      return kPoints;
    default:
      return kThreadShape;
  }
}

KeyList threadShapeRequiredKeys(int type) {
  switch (type) {
    case 1:
      return kNeedsPitch;
    case 2:
      return kNeedsSize;
    case 3:
      return kNeedsPoints;
    default:
      return kNeedsType;
  }
}

KeyList keysAtPath(const std::vector<std::string>& path) {
  // Lists hold maps of one kind, so the last named key decides which map an index reaches.
  std::vector<const std::string*> names;
  for (const std::string& s : path)
    if (!isIndex(s)) names.push_back(&s);
  if (names.empty()) return path.empty() ? kScene : KeyList();
  const bool item = isIndex(path.back());
  const std::string& last = *names.back();
  if (!item) {
    if (last == "solver") return kSolver;
    if (last == "thread") return kThread;
    if (last == "contact") return kContact;
    if (last == "shape") return kThreadShape;
    if (last == "material_overrides") return materialFieldKeys();
    return {};
  }
  if (last == "threads") return kThread;
  if (last == "clamps") return kClamp;
  if (last == "loads") return kLoad;
  if (last == "point_masses") return kPointMass;
  if (last == "drives") return kDrive;
  if (last == "obstacles") return kObstacle;
  return {};
}

}  // namespace engine
