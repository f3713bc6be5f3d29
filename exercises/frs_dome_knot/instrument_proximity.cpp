#include "exercises/frs_dome_knot/instrument_proximity.h"

namespace exercises {

std::array<bool, kInstrumentCount> instrumentsTouching(const engine::World& world,
                                                       const std::array<int, kInstrumentCount>& ids,
                                                       const std::vector<engine::Shape>& obstacles,
                                                       engine::Real margin) {
  // 9 samples along a capsule: on the 10 mm jaws 1.25 mm apart, close to the jaw's 1 mm radius,
  // so a flat surface touched between two samples is missed by at most r (1 - cos) ~ 0.2 mm.
  constexpr int kSamples = 9;
  std::array<bool, kInstrumentCount> out{};
  const std::vector<engine::Shape>& shapes = world.collisionShapes();
  const std::size_t statics = world.shapes().size();
  for (std::size_t c = statics; c < shapes.size(); ++c) {
    const int owner = world.shapeOwner(static_cast<int>(c));
    int which = -1;
    for (int i = 0; i < kInstrumentCount; ++i)
      if (ids[i] == owner) which = i;
    if (which < 0 || out[which]) continue;
    const engine::Shape& capsule = shapes[c];
    for (int k = 0; k < kSamples && !out[which]; ++k) {
      const engine::Real z = capsule.halfLength * (2.0 * k / (kSamples - 1) - 1.0);
      const engine::Vec3 x = capsule.pose.toWorld(engine::Vec3(0, 0, z));
      for (const engine::Shape& obstacle : obstacles)
        if (obstacle.closest(x).distance < capsule.radius + margin) {
          out[which] = true;
          break;
        }
    }
  }
  return out;
}

}  // namespace exercises
