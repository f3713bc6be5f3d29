#pragma once
// A straight thread with a known tension profile, built directly as a snapshot (no physics).

#include <cmath>

#include "app/render/snapshot.h"
#include "engine/math/types.h"

namespace app::testing_scene {

inline constexpr int kSegments = 30;
inline constexpr double kLength = 0.12;   // [m]
inline constexpr double kRupture = 17.4;  // [N]

// Along +x from the origin, 12 cm above a floor; tension rises linearly from 0 on the first
// segment to 0.99 of rupture on the last.
inline WorldSnapshot tensionRamp() {
  WorldSnapshot s;
  s.gravity = engine::Vec3(0, 0, -9.81);
  ThreadView t;
  t.material = "vicryl-3-0";
  t.collisionRadius = 0.125e-3;
  t.ruptureForce = kRupture;
  const double l = kLength / kSegments;
  for (int i = 0; i <= kSegments; ++i) {
    t.nodes.push_back(engine::NodeFrame{engine::Vec3(i * l, 0, 0), engine::Mat3::Identity()});
    t.anchored.push_back(0);
  }
  for (int i = 0; i < kSegments; ++i) {
    t.restLength.push_back(l);
    t.tension.push_back(0.99 * kRupture * i / (kSegments - 1));
  }
  s.threads.push_back(t);
  return s;
}

// Centre of segment i.
inline engine::Vec3 segmentMiddle(int i) { return engine::Vec3((i + 0.5) * kLength / kSegments, 0, 0); }

}  // namespace app::testing_scene
