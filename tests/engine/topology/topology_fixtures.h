#pragma once
// Shared helpers for the topology tests: seeded rotations, noise and view directions.

#include <random>
#include <vector>

#include "engine/math/types.h"

namespace engine::test {

// A rotation drawn from a seeded generator (uniform unit quaternion, Shoemake 1992).
inline Quat randomRotation(std::mt19937& rng) {
  std::uniform_real_distribution<Real> u(0, 1);
  const Real a = u(rng), b = 2 * kPi * u(rng), c = 2 * kPi * u(rng);
  return Quat(std::sqrt(a) * std::cos(c), std::sqrt(1 - a) * std::sin(b), std::sqrt(1 - a) * std::cos(b),
              std::sqrt(a) * std::sin(c));
}

// The points rotated about the origin and moved, each displaced by uniform noise of `amplitude`.
inline std::vector<Vec3> transformed(const std::vector<Vec3>& p, const Quat& q, const Vec3& shift, Real amplitude,
                                     std::mt19937& rng) {
  std::uniform_real_distribution<Real> u(-1, 1);
  std::vector<Vec3> out;
  for (const Vec3& x : p) out.push_back(q * x + shift + amplitude * Vec3(u(rng), u(rng), u(rng)));
  return out;
}

// n directions spread evenly over the whole sphere (Fibonacci lattice).
inline std::vector<Vec3> sphereDirections(int n) {
  std::vector<Vec3> d;
  const Real golden = kPi * (3 - std::sqrt(Real(5)));
  for (int k = 0; k < n; ++k) {
    const Real z = 1 - 2 * (k + 0.5) / n, r = std::sqrt(1 - z * z);
    d.emplace_back(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
  return d;
}

}  // namespace engine::test
