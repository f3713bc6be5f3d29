#pragma once
// Whether an instrument touches the dome or an eyelet: the engine's instruments are kinematic and
// do not collide with the static shapes, so the exercise measures it for its collision metrics.
// Each capsule's axis is sampled and tested against analytic obstacles' signed distance (the
// dome as its outer sphere, the eyelets as their tori): a mesh's closest point is a search over
// all its triangles, 30 ms a step for the dome.

#include <array>

#include "engine/solver/world.h"
#include "exercises/instrument_target.h"

namespace exercises {

// Per instrument (ids in Instrument order, -1: none), whether one of its capsules reaches within
// `margin` of an obstacle [m].
std::array<bool, kInstrumentCount> instrumentsTouching(const engine::World& world,
                                                       const std::array<int, kInstrumentCount>& ids,
                                                       const std::vector<engine::Shape>& obstacles,
                                                       engine::Real margin = 0);

}  // namespace exercises
