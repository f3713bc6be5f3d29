#include "engine/math/bezier.h"

#include <cmath>

namespace engine {
namespace {

std::array<Real, 4> makeNodes() {
  const Real inner = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const Real outer = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  return {(1 - outer) / 2, (1 - inner) / 2, (1 + inner) / 2, (1 + outer) / 2};
}

std::array<Real, 4> makeWeights() {
  const Real innerW = (18 + std::sqrt(30.0)) / 72;
  const Real outerW = (18 - std::sqrt(30.0)) / 72;
  return {outerW, innerW, innerW, outerW};
}

}  // namespace

const std::array<Real, 4> GaussLegendre4::kNodes = makeNodes();
const std::array<Real, 4> GaussLegendre4::kWeights = makeWeights();

std::array<Real, 4> bernstein(Real u) {
  const Real v = 1 - u;
  return {v * v * v, 3 * u * v * v, 3 * u * u * v, u * u * u};
}

std::array<Real, 4> bernsteinDerivative(Real u) {
  const Real v = 1 - u;
  return {-3 * v * v, 3 * v * v - 6 * u * v, 6 * u * v - 3 * u * u, 3 * u * u};
}

Vec3 CubicBezier::position(Real u) const {
  const auto b = bernstein(u);
  return b[0] * p[0] + b[1] * p[1] + b[2] * p[2] + b[3] * p[3];
}

Vec3 CubicBezier::tangent(Real u) const {
  const auto d = bernsteinDerivative(u);
  return d[0] * p[0] + d[1] * p[1] + d[2] * p[2] + d[3] * p[3];
}

Vec3 CubicBezier::secondDerivative(Real u) const {
  return 6 * ((1 - u) * (p[2] - 2 * p[1] + p[0]) + u * (p[3] - 2 * p[2] + p[1]));
}

Real CubicBezier::length() const {
  Real sum = 0;
  for (int k = 0; k < 4; ++k) sum += GaussLegendre4::kWeights[k] * tangent(GaussLegendre4::kNodes[k]).norm();
  return sum;
}

std::array<Vec3, 4> CubicBezier::lengthGradient() const {
  std::array<Vec3, 4> g;
  lengthWithGradient(g);
  return g;
}

Real CubicBezier::lengthWithGradient(std::array<Vec3, 4>& g) const {
  g = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  Real length = 0;
  for (int k = 0; k < 4; ++k) {
    const Real u = GaussLegendre4::kNodes[k];
    const Vec3 t = tangent(u);
    const Real n = t.norm();
    length += GaussLegendre4::kWeights[k] * n;
    if (n <= 0) continue;  // degenerate curve point: the length is not differentiable there
    const Vec3 unit = t / n;
    const auto d = bernsteinDerivative(u);
    for (int i = 0; i < 4; ++i) g[i] += GaussLegendre4::kWeights[k] * d[i] * unit;
  }
  return length;
}

}  // namespace engine
