#include "engine/topology/writhe.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace engine {

namespace {

// Unit vector, or zero when the cross product vanishes (degenerate face of the quadrangle).
Vec3 unitCross(const Vec3& a, const Vec3& b) {
  const Vec3 c = a.cross(b);
  const Real n = c.norm();
  return n > 0 ? Vec3(c / n) : Vec3::Zero();
}

Real clampedAsin(Real x) { return std::asin(std::clamp(x, Real(-1), Real(1))); }

int segmentCount(std::size_t points, bool closed) {
  if (points < 2) return 0;
  return static_cast<int>(closed ? points : points - 1);
}

}  // namespace

Real segmentPairGaussIntegral(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4) {
  // Klenin and Langowski 2000, eq. 13-16: the solid angle of the quadrangle spanned by the four
  // vectors from segment 1's ends to segment 2's ends, signed by the handedness of the pair.
  const Vec3 r12 = p2 - p1, r34 = p4 - p3, r13 = p3 - p1, r14 = p4 - p1, r23 = p3 - p2, r24 = p4 - p2;
  // Coplanar segments subtend no solid angle. Near coplanarity (collinear pieces of a straight
  // tail, say) the normals below are cross products of nearly parallel vectors, all rounding: the
  // omitted contribution is of the order of the tolerance.
  const Real orientation = r34.cross(r12).dot(r13);
  if (std::abs(orientation) <= 1e-9 * r34.norm() * r12.norm() * r13.norm()) return 0;
  const Vec3 n1 = unitCross(r13, r14), n2 = unitCross(r14, r24), n3 = unitCross(r24, r23), n4 = unitCross(r23, r13);
  if (n1.isZero() || n2.isZero() || n3.isZero() || n4.isZero()) return 0;
  const Real omega = clampedAsin(n1.dot(n2)) + clampedAsin(n2.dot(n3)) + clampedAsin(n3.dot(n4)) + clampedAsin(n4.dot(n1));
  return orientation > 0 ? omega : -omega;
}

Real writhe(const std::vector<Vec3>& p, bool closed) {
  const int m = segmentCount(p.size(), closed);
  const int n = static_cast<int>(p.size());
  Real sum = 0;
  // Each unordered pair once (the integrand is symmetric): Wr = (2 / 4 pi) sum_{i<j} Omega_ij.
  // Adjacent segments are coplanar and contribute nothing.
  for (int i = 0; i < m; ++i)
    for (int j = i + 2; j < m; ++j) {
      if (closed && i == 0 && j == m - 1) continue;
      sum += segmentPairGaussIntegral(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]);
    }
  return sum / (2 * kPi);
}

Real gaussLinkingIntegral(const std::vector<Vec3>& a, bool aClosed, const std::vector<Vec3>& b, bool bClosed) {
  const int ma = segmentCount(a.size(), aClosed), mb = segmentCount(b.size(), bClosed);
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
  Real sum = 0;
  for (int i = 0; i < ma; ++i)
    for (int j = 0; j < mb; ++j) sum += segmentPairGaussIntegral(a[i], a[(i + 1) % na], b[j], b[(j + 1) % nb]);
  return sum / (4 * kPi);
}

Real ribbonTwist(const std::vector<Vec3>& p, const std::vector<Vec3>& u, bool closed) {
  assert(p.size() == u.size());
  const int m = segmentCount(p.size(), closed);
  const int n = static_cast<int>(p.size());
  Real angle = 0;
  for (int i = 0; i < m; ++i) {
    const int k = (i + 1) % n;
    const Vec3 t = (p[k] - p[i]).normalized();
    const Vec3 a = u[i] - u[i].dot(t) * t, b = u[k] - u[k].dot(t) * t;
    angle += std::atan2(a.cross(b).dot(t), a.dot(b));
  }
  return angle / (2 * kPi);
}

}  // namespace engine
