#include "exercises/frs_dome_knot/knot_observer.h"

#include <cmath>
#include <numbers>

#include "engine/topology/writhe.h"

namespace exercises {

std::vector<engine::Vec3> circlePolyline(const engine::Vec3& center, const engine::Vec3& axis, engine::Real radius,
                                         int n) {
  const engine::Vec3 a = axis.normalized();
  const engine::Vec3 u = a.unitOrthogonal(), v = a.cross(u);
  std::vector<engine::Vec3> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const engine::Real phi = 2 * std::numbers::pi * i / n;
    out.push_back(center + radius * (std::cos(phi) * u + std::sin(phi) * v));
  }
  return out;
}

KnotRings knotRings(const std::array<EyeletPose, 2>& poses, const std::array<engine::Real, 2>& ringRadii) {
  // 48 points per ring: the polygon's chord error is r (1 - cos(pi / 48)) = 0.2% of r.
  constexpr int kPoints = 48;
  KnotRings r;
  for (int i = 0; i < 2; ++i) r.eyelets[i] = circlePolyline(poses[i].center, poses[i].axis, ringRadii[i], kPoints);
  const engine::Vec3 mid = 0.5 * (poses[0].center + poses[1].center);
  r.knotRing = circlePolyline(mid, poses[1].center - poses[0].center, 0.5 * (ringRadii[0] + ringRadii[1]), kPoints);
  return r;
}

namespace {

double polylineLength(const std::vector<engine::Vec3>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

}  // namespace

SutureView observeSuture(const std::vector<std::vector<engine::Vec3>>& pieces, const KnotRings& rings,
                         const engine::SurgicalKnotOptions& options) {
  SutureView best;
  int bestLinked = -1;
  double bestLength = -1;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].size() < 2) continue;
    std::array<int, 2> lk{};
    int linked = 0;
    for (int e = 0; e < 2; ++e) {
      // The open thread's Gauss integral with the ring: +-1 less the solid angle the ring subtends
      // from the ends over 4 pi (0.6% for a 3 mm ring 2 cm away). The closure at infinity would
      // be exact, but its radial rays from the centroid cross an eyelet when a tail folds back.
      lk[e] = static_cast<int>(std::lround(engine::gaussLinkingIntegral(pieces[i], false, rings.eyelets[e], true)));
      linked += lk[e] != 0 ? 1 : 0;
    }
    const double length = polylineLength(pieces[i]);
    if (linked > bestLinked || (linked == bestLinked && length > bestLength)) {
      best.piece = static_cast<int>(i);
      best.eyeletLinking = lk;
      bestLinked = linked;
      bestLength = length;
    }
  }
  if (best.piece >= 0)
    best.knot = engine::analyzeSurgicalKnot(pieces[best.piece], rings.knotRing, options,
                                            {rings.eyelets[0], rings.eyelets[1]});
  return best;
}

}  // namespace exercises
