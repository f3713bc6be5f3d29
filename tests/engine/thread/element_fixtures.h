#pragma once
// Shared helpers for element tests: perturbing the 12 element dofs [x0, theta0, x1, theta1].

#include <random>

#include "engine/math/so3.h"
#include "engine/thread/beam_element.h"

namespace engine::test {

// The element's node frames after a step e along dof k (rotations as R <- exp(e e_k) R).
inline std::pair<NodeFrame, NodeFrame> perturbed(NodeFrame n0, NodeFrame n1, int k, Real e) {
  NodeFrame& n = k < 6 ? n0 : n1;
  const int d = k % 6;
  if (d < 3) {
    n.x(d) += e;
  } else {
    n.R = expSO3(e * Vec3::Unit(d - 3)) * n.R;
  }
  return {n0, n1};
}

inline Vec3 randomVec(std::mt19937& rng, Real scale) {
  std::uniform_real_distribution<Real> d(-scale, scale);
  return Vec3(d(rng), d(rng), d(rng));
}

// A segment of rest length l along a random direction, its nodes displaced by `strain` (relative
// position noise) and rotated by up to `twist` radians.
inline std::pair<NodeFrame, NodeFrame> randomSegment(std::mt19937& rng, Real l, Real strain, Real twist) {
  const Mat3 R = expSO3(randomVec(rng, 3.0));
  const Vec3 origin = randomVec(rng, 0.1);
  NodeFrame n0{origin + strain * l * randomVec(rng, 1), expSO3(randomVec(rng, twist)) * R};
  NodeFrame n1{origin + l * R.col(0) + strain * l * randomVec(rng, 1), expSO3(randomVec(rng, twist)) * R};
  return {n0, n1};
}

}  // namespace engine::test
