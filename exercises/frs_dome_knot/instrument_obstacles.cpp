#include "exercises/frs_dome_knot/instrument_obstacles.h"

#include <algorithm>
#include <span>
#include <vector>

namespace exercises {

namespace {

// Whether the box [lo, hi] comes within `reach` of the origin.
bool boxWithin(const engine::Vec3& lo, const engine::Vec3& hi, engine::Real reach) {
  const engine::Vec3 nearest = engine::Vec3::Zero().cwiseMax(lo).cwiseMin(hi);
  return nearest.norm() <= reach;
}

}  // namespace

ObstacleSample instrumentObstacles(const engine::World& world, const std::array<int, kInstrumentCount>& ids,
                                        int dome, engine::Real domeRadius,
                                        const engine::ObstacleContactSettings& settings) {
  ObstacleSample out;
  const std::vector<engine::Shape>& shapes = world.collisionShapes();
  const int statics = static_cast<int>(world.shapes().size());
  const std::span<const engine::Shape> obstacles(shapes.data(), statics);
  std::vector<double> load(statics, 0.0);
  // Without the dome: the shapes before it and after it.
  const std::span<const engine::Shape> before = obstacles.first(dome), after = obstacles.subspan(dome + 1);
  const int count = static_cast<int>(shapes.size());
  for (int first = statics; first + engine::kInstrumentShapes <= count; first += engine::kInstrumentShapes) {
    const int id = world.shapeOwner(first);
    const auto which = std::find(ids.begin(), ids.end(), id);
    if (id < 0 || which == ids.end()) continue;
    const auto i = static_cast<std::size_t>(which - ids.begin());
    const std::span<const engine::Shape> capsules(shapes.data() + first, engine::kInstrumentShapes);
    engine::Vec3 lo = engine::Vec3::Constant(1e30), hi = -lo;
    for (const engine::Shape& c : capsules) {
      const auto [a, b] = c.bounds();
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(b);
    }
    // The mesh's facets lie inside its outer sphere: a box outside that sphere cannot touch it.
    const bool nearDome = boxWithin(lo, hi, domeRadius + settings.margin);
    auto add = [&](std::span<const engine::Shape> part, int offset) {
      for (const engine::ObstacleContact& c : engine::instrumentObstacleContacts(capsules, part, settings)) {
        if (c.depth > 0) out.colliding[i] = true;
        out.force[i] += c.force;
        load[c.shape + offset] += c.force;
      }
    };
    if (nearDome) {
      add(obstacles, 0);
    } else {
      add(before, 0);
      add(after, dome + 1);
    }
  }
  for (double l : load) out.loadMax = std::max(out.loadMax, l);
  return out;
}

}  // namespace exercises
