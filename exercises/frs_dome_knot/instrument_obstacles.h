#pragma once
// The instruments' overlaps with the dome and the eyelets, for the exercise's collision and
// excessive-force metrics: the engine's penalty contacts (engine/rigid/instrument_collision.h),
// the same model the renderer's force cues show. The dome mesh is searched only for an
// instrument whose bounding box reaches into the dome's outer sphere, since the mesh query costs
// up to 2.3 ms near the pole where its triangles fan into one vertex.

#include <array>

#include "engine/rigid/instrument_collision.h"
#include "engine/solver/world.h"
#include "exercises/instrument_target.h"
#include "exercises/world_metrics.h"

namespace exercises {

// The static shapes of `world` against the capsules of the instruments `ids` (Instrument order,
// -1: none). Static shape `dome` is the dome mesh, inside the sphere of `domeRadius` about the
// origin (the dome frame is the world frame).
ObstacleSample instrumentObstacles(const engine::World& world, const std::array<int, kInstrumentCount>& ids,
                                        int dome, engine::Real domeRadius,
                                        const engine::ObstacleContactSettings& settings = {});

}  // namespace exercises
