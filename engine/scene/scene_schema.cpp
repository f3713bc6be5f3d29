#include "engine/scene/scene_schema.h"

#include <array>
#include <cctype>

#include "engine/scene/material_fields.h"

namespace engine {
namespace {

constexpr std::array<std::string_view, 11> kScene = {"name",   "time_step",    "duration", "gravity",
                                                     "solver", "thread",       "threads",  "clamps",
                                                     "loads",  "point_masses", "drives"};
constexpr std::array<std::string_view, 8> kSolver = {"method",        "iterations",     "tolerance",
                                                     "stabilization", "damping_mass",   "damping_stiffness",
                                                     "quasi_static",  "constraint_work"};
constexpr std::array<std::string_view, 12> kThread = {
    "length",    "segments", "material", "material_overrides", "start", "direction", "length_constraint",
    "compliant", "clamps",   "loads",    "point_masses",       "drives"};
constexpr std::array<std::string_view, 3> kClamp = {"node", "position", "rotation"};
constexpr std::array<std::string_view, 4> kLoad = {"node", "force", "torque", "ramp"};
constexpr std::array<std::string_view, 2> kPointMass = {"node", "mass"};
constexpr std::array<std::string_view, 2> kDrive = {"node", "keyframes"};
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
KeyList solverMethodNames() { return kMethods; }
KeyList lengthConstraintNames() { return kLengthConstraints; }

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
    if (last == "material_overrides") return materialFieldKeys();
    return {};
  }
  if (last == "threads") return kThread;
  if (last == "clamps") return kClamp;
  if (last == "loads") return kLoad;
  if (last == "point_masses") return kPointMass;
  if (last == "drives") return kDrive;
  return {};
}

}  // namespace engine
