#include "engine/thread/initial_shape.h"

#include <algorithm>
#include <cmath>

namespace engine {

Real polylineLength(const std::vector<Vec3>& p) {
  Real l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

Real polylineSelfDistance(const std::vector<Vec3>& p, Real skip) {
  std::vector<Real> s(p.size(), 0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  Real best = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (s[j] - s[i] > skip) best = std::min(best, (p[i] - p[j]).norm());
  return best;
}

std::vector<Vec3> helixCenterline(const Vec3& start, const Vec3& axisIn, Real radius, Real pitch, Real length) {
  const Vec3 axis = axisIn.normalized();
  const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const Real perTurn = std::hypot(2 * kPi * radius, pitch);
  const Real turns = length / perTurn;
  const int samples = std::max(16, static_cast<int>(std::ceil(turns * 64)));
  std::vector<Vec3> p;
  for (int k = 0; k <= samples; ++k) {
    const Real a = 2 * kPi * turns * k / samples;
    // Starts at `start` itself.
    p.push_back(start + radius * (std::cos(a) - 1) * e1 + radius * std::sin(a) * e2 + pitch * a / (2 * kPi) * axis);
  }
  return p;
}

std::vector<Vec3> overhandKnotCenterline(const Vec3& center, Real size, Real length, Real clearance) {
  // The trefoil (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t), opened where it crosses the x axis
  // at its outermost point and pulled into tails: t from t0 to t0 + 2 pi. The z amplitude is
  // raised until the strands keep `clearance` apart.
  const Real scale = size / 6;
  std::vector<Vec3> knot;
  for (Real lift = 1; lift < 8; lift *= 1.25) {
    knot.clear();
    const int samples = 400;
    const Real t0 = -kPi / 2;  // the point (-3, 0, 1)... rotated so the tails leave along x
    for (int k = 0; k <= samples; ++k) {
      const Real t = t0 + 2 * kPi * k / samples;
      const Vec3 q(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -lift * std::sin(3 * t));
      knot.push_back(scale * q);
    }
    if (polylineSelfDistance(knot, 0.5 * size) >= clearance) break;
  }
  // Rotate so the open ends' mean direction is along x, then add straight tails.
  const Vec3 mid = 0.5 * (knot.front() + knot.back());
  const Vec3 gapDir = (knot.back() - knot.front()).normalized();
  const Mat3 R = Eigen::Quaternion<Real>::FromTwoVectors(gapDir, Vec3::UnitX()).toRotationMatrix();
  for (Vec3& p : knot) p = R * (p - mid);
  const Real tail = 0.5 * (length - polylineLength(knot));
  if (tail <= 0) return {};
  std::vector<Vec3> out;
  const Vec3 a = knot.front(), b = knot.back();
  const Vec3 da = (a - knot[1]).normalized(), db = (b - knot[knot.size() - 2]).normalized();
  const int tailSamples = 32;
  for (int k = tailSamples; k > 0; --k) out.push_back(center + a + da * (tail * k / tailSamples));
  for (const Vec3& p : knot) out.push_back(center + p);
  for (int k = 1; k <= tailSamples; ++k) out.push_back(center + b + db * (tail * k / tailSamples));
  return out;
}

}  // namespace engine
