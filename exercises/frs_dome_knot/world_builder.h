#pragma once
// The FRS dome knot-tying world from a checked config: the dome, the chosen pair of eyelets and
// the thread (the instruments come with the engine's instrument bodies).

#include <optional>
#include <string>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/solver/settings.h"
#include "engine/thread/thread.h"
#include "exercises/frs_dome_knot/config.h"

namespace exercises {

struct FrsDomeKnotWorld {
  engine::WorldDef def;              ///< the config's time step, gravity -z, contacts on
  std::vector<engine::Shape> shapes;  ///< the dome (its generated mesh), then the two eyelets (exact tori)
  engine::ThreadDef thread;          ///< free, straight through the centres of both eyelets
};

// The dome mesh is dome.obj beside the geometry file (tools/frs_dome_geometry writes it). The
// thread starts on the line through the two ring centres, centred between them, so that it
// passes through both rings: the start of the task with the suture through the eyelets
// (an assumption, until the needle brings it there). Returns nothing, with `error`, when the
// mesh cannot be loaded.
std::optional<FrsDomeKnotWorld> buildFrsDomeKnotWorld(const FrsDomeKnotConfig& config, std::string& error);

}  // namespace exercises
