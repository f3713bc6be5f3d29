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
  // Chords are shorter than the arc: sample a little more than needed, then cut to length.
  const Real turns = 1.01 * length / perTurn;
  const int samples = std::max(16, static_cast<int>(std::ceil(turns * 64)));
  std::vector<Vec3> p;
  Real walked = 0;
  for (int k = 0; k <= samples; ++k) {
    const Real a = 2 * kPi * turns * k / samples;
    const Vec3 x = start + radius * (std::cos(a) - 1) * e1 + radius * std::sin(a) * e2 + pitch * a / (2 * kPi) * axis;
    if (!p.empty()) {
      const Real piece = (x - p.back()).norm();
      if (walked + piece >= length) {
        p.push_back(p.back() + (length - walked) / piece * (x - p.back()));
        return p;
      }
      walked += piece;
    }
    p.push_back(x);
  }
  return p;
}

std::vector<Vec3> overhandKnotCenterline(const Vec3& center, Real size, Real length, Real clearance) {
  // The trefoil (sin t + 2 sin 2t, cos t - 2 cos 2t, -lift sin 3t), cut at the tip of a lobe and
  // opened by a small drift along z that lowers its start and raises its end: its three crossings
  // keep their over/under order, and straight tails leave the cut along -z and +z, outside the
  // knot's footprint. The lift grows until the strands keep `clearance` apart.
  const Real scale = size / 6;
  const int samples = 600;
  const Real t0 = 0.5 * kPi;  // (1 - 2 * 0 ... ) lobe tip: |(x, y)| = 3 at t = pi / 2
  std::vector<Vec3> knot;
  for (Real lift = 1; lift < 16; lift *= 1.2) {
    const Real drift = 0.15 * lift;
    knot.clear();
    for (int k = 0; k <= samples; ++k) {
      const Real t = t0 + 2 * kPi * k / samples;
      knot.push_back(scale * Vec3(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t),
                                  -lift * std::sin(3 * t) + drift * (t - t0 - kPi)));
    }
    if (polylineSelfDistance(knot, 0.5 * size) >= clearance) break;
  }
  if (polylineSelfDistance(knot, 0.5 * size) < clearance) return {};
  const Real tail = 0.5 * (length - polylineLength(knot));
  if (tail <= 0) return {};
  std::vector<Vec3> out;
  const int tailSamples = 32;
  for (int k = tailSamples; k > 0; --k) out.push_back(center + knot.front() - Vec3(0, 0, tail * k / tailSamples));
  for (const Vec3& p : knot) out.push_back(center + p);
  for (int k = 1; k <= tailSamples; ++k) out.push_back(center + knot.back() + Vec3(0, 0, tail * k / tailSamples));
  return out;
}

}  // namespace engine
