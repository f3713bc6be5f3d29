#pragma once
// Cubic Bezier curves (Jourdes 2022, eq. 8-9) and the 4-point Gauss-Legendre rule on [0, 1].

#include <array>

#include "engine/math/types.h"

namespace engine {

struct CubicBezier {
  std::array<Vec3, 4> p;  ///< control points [m]

  Vec3 position(Real u) const;      // eq. 8
  Vec3 tangent(Real u) const;       // dp/du, eq. 9 [m]
  Vec3 secondDerivative(Real u) const;  // d2p/du2 [m]
  // Arc length by 4-point Gauss-Legendre quadrature (eq. 11-12).
  Real length() const;
  // d length / d p_i, one row per control point, by the same quadrature (eq. 13, H2).
  std::array<Vec3, 4> lengthGradient() const;
  // Both at once (one pass over the Gauss points).
  Real lengthWithGradient(std::array<Vec3, 4>& gradient) const;
};

// Bernstein weights (1-u)^3, 3u(1-u)^2, 3u^2(1-u), u^3 and their first derivatives.
std::array<Real, 4> bernstein(Real u);
std::array<Real, 4> bernsteinDerivative(Real u);

// Gauss-Legendre nodes and weights on [0, 1]: u = (1 -+ sqrt(3/7 -+ (2/7) sqrt(6/5))) / 2, weights
// (18 +- sqrt(30)) / 72, the + weight with the inner nodes (DESIGN.md errata of eq. 12).
struct GaussLegendre4 {
  static const std::array<Real, 4> kNodes;
  static const std::array<Real, 4> kWeights;
};

}  // namespace engine
