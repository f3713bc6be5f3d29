#include "engine/topology/knot_diagram.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace engine {

namespace {

using Vec2 = Eigen::Matrix<Real, 2, 1>;

Real cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Points of a great arc of the sphere (center, radius) from direction a to direction b, both ends
// excluded. Antipodal ends take the arc through a fixed perpendicular of a.
std::vector<Vec3> greatArc(const Vec3& center, Real radius, const Vec3& a, const Vec3& b) {
  Vec3 axis = a.cross(b);
  Real angle = std::atan2(axis.norm(), a.dot(b));
  if (axis.norm() < 1e-9) axis = a.unitOrthogonal();
  axis.normalize();
  const int pieces = std::max(2, static_cast<int>(std::ceil(angle / (kPi / 16))));
  std::vector<Vec3> out;
  for (int k = 1; k < pieces; ++k) {
    const Eigen::AngleAxis<Real> r(angle * k / pieces, axis);
    out.push_back(center + radius * (r * a));
  }
  return out;
}

}  // namespace

ClosedCurve closeAtInfinity(const std::vector<Vec3>& p) {
  assert(p.size() >= 2);
  // Arc-length centroid: it moves with the curve, not with its sampling.
  Vec3 centroid = Vec3::Zero();
  Real length = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Real l = (p[i] - p[i - 1]).norm();
    centroid += 0.5 * l * (p[i] + p[i - 1]);
    length += l;
  }
  centroid = length > 0 ? Vec3(centroid / length) : p.front();
  Real radius = 0;
  for (const Vec3& x : p) radius = std::max(radius, (x - centroid).norm());
  // An end at the centroid has no radial direction: it leaves along its own tangent instead.
  const auto outward = [&](const Vec3& end, const Vec3& inner) {
    const Vec3 r = end - centroid;
    return r.norm() > 1e-6 * radius ? Vec3(r.normalized()) : Vec3((end - inner).normalized());
  };
  const Vec3 a = outward(p.back(), p[p.size() - 2]), b = outward(p.front(), p[1]);
  const Real far = 10 * std::max(radius, Real(1e-12));
  ClosedCurve c;
  c.points = p;
  c.curveSegments = static_cast<int>(p.size()) - 1;
  c.points.push_back(centroid + far * a);
  for (const Vec3& x : greatArc(centroid, far, a, b)) c.points.push_back(x);
  c.points.push_back(centroid + far * b);
  return c;
}

ClosedCurve asClosedCurve(const std::vector<Vec3>& closed) {
  return ClosedCurve{closed, static_cast<int>(closed.size())};
}

int KnotDiagram::crossingSignSum() const {
  int s = 0;
  for (const Crossing& c : crossings) s += c.sign;
  return s;
}

std::vector<int> KnotDiagram::gaussCode() const {
  std::vector<int> code;
  for (const Passage& p : passages) code.push_back(p.over ? p.crossing + 1 : -(p.crossing + 1));
  return code;
}

KnotDiagram projectCurve(const std::vector<Vec3>& p, const Vec3& viewIn) {
  const Vec3 view = viewIn.normalized();
  const Vec3 e1 = view.unitOrthogonal(), e2 = view.cross(e1);
  const int m = static_cast<int>(p.size());
  KnotDiagram d;
  d.view = view;
  d.segmentCount = m;
  std::vector<Vec2> q(m);
  for (int i = 0; i < m; ++i) q[i] = Vec2(p[i].dot(e1), p[i].dot(e2));
  std::vector<Real> lengths(m);
  for (int i = 0; i < m; ++i) lengths[i] = (p[(i + 1) % m] - p[i]).norm();
  std::vector<Real> sorted = lengths;
  std::nth_element(sorted.begin(), sorted.begin() + m / 2, sorted.end());
  const Real medianLength = std::max(sorted[m / 2], Real(1e-300));

  // Sweep over the segments' projected boxes sorted by their left edge.
  std::vector<Real> lo(m), hi(m);
  for (int i = 0; i < m; ++i) {
    lo[i] = std::min(q[i].x(), q[(i + 1) % m].x());
    hi[i] = std::max(q[i].x(), q[(i + 1) % m].x());
  }
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return lo[a] < lo[b]; });
  // orient(a, b, c) is evaluated the same way for a vertex shared by two consecutive segments, and a
  // zero counts as positive, so a crossing through a vertex is found on exactly one of its segments.
  const auto orient = [&](int a, int b, int c) { return cross2(q[b] - q[a], q[c] - q[a]); };
  for (int oi = 0; oi < m; ++oi) {
    const int i = order[oi];
    for (int oj = oi + 1; oj < m && lo[order[oj]] <= hi[i]; ++oj) {
      const int j = order[oj];
      const int gap = std::abs(i - j);
      if (gap <= 1 || gap == m - 1) continue;
      const int i1 = (i + 1) % m, j1 = (j + 1) % m;
      if (std::max(q[i].y(), q[i1].y()) < std::min(q[j].y(), q[j1].y()) ||
          std::max(q[j].y(), q[j1].y()) < std::min(q[i].y(), q[i1].y()))
        continue;
      const Real o1 = orient(j, j1, i), o2 = orient(j, j1, i1);
      if ((o1 >= 0) == (o2 >= 0)) continue;
      const Real o3 = orient(i, i1, j), o4 = orient(i, i1, j1);
      if ((o3 >= 0) == (o4 >= 0)) continue;
      const Real s = o1 / (o1 - o2), t = o3 / (o3 - o4);
      const Vec3 a = p[i] + s * (p[i1] - p[i]), b = p[j] + t * (p[j1] - p[j]);
      const Vec3 ta = p[i1] - p[i], tb = p[j1] - p[j];
      const bool aOver = a.dot(view) >= b.dot(view);
      Crossing c;
      c.overSegment = aOver ? i : j;
      c.underSegment = aOver ? j : i;
      c.overT = aOver ? s : t;
      c.underT = aOver ? t : s;
      c.depthGap = std::abs((a - b).dot(view));
      const Vec3 to = aOver ? ta : tb, tu = aOver ? tb : ta;
      c.sign = to.cross(tu).dot(view) > 0 ? 1 : -1;
      const Vec2 qa = q[i1] - q[i], qb = q[j1] - q[j];
      c.sinAngle = std::abs(cross2(qa, qb)) / std::max(qa.norm() * qb.norm(), Real(1e-300));
      c.point = 0.5 * (a + b);
      c.overTangent = to;
      c.underTangent = tu;
      d.crossings.push_back(c);
    }
  }
  // A fixed order of crossings (by over parameter), independent of the sweep.
  std::sort(d.crossings.begin(), d.crossings.end(),
            [](const Crossing& a, const Crossing& b) { return a.overParam() < b.overParam(); });
  for (int k = 0; k < static_cast<int>(d.crossings.size()); ++k) {
    const Crossing& c = d.crossings[k];
    d.passages.push_back(Passage{k, true, c.overParam()});
    d.passages.push_back(Passage{k, false, c.underParam()});
    d.minDepthGap = k == 0 ? c.depthGap / medianLength : std::min(d.minDepthGap, c.depthGap / medianLength);
    d.minSinAngle = std::min(d.minSinAngle, c.sinAngle);
  }
  std::sort(d.passages.begin(), d.passages.end(), [](const Passage& a, const Passage& b) { return a.param < b.param; });
  return d;
}

KnotDiagram projectGeneric(const std::vector<Vec3>& closed) {
  // A Fibonacci spiral over the upper hemisphere (a view and its opposite give mirror diagrams of
  // the same knot), turned by an irrational offset away from the coordinate axes and planes that
  // symmetric test curves and straight tails favour.
  constexpr int kViews = 40;
  // A crossing at a grazing angle (below ~3 degrees) is near-degenerate: a small turn of the view
  // or of the curve adds or removes a pair there. The over/under gap is no criterion: it is at
  // least the 3D distance of the two strands, which no view improves.
  constexpr Real kMinSin = 0.05;
  const Real golden = kPi * (3 - std::sqrt(Real(5)));
  KnotDiagram best;
  bool haveClean = false;
  for (int k = 0; k < kViews; ++k) {
    const Real z = 1 - (k + 0.5) / kViews, r = std::sqrt(1 - z * z), phi = golden * k + 0.3183;
    KnotDiagram d = projectCurve(closed, Vec3(r * std::cos(phi), r * std::sin(phi), z));
    const bool clean = d.minSinAngle >= kMinSin;
    const bool better = k == 0 || (clean && !haveClean) ||
                        (clean == haveClean && (clean ? d.crossings.size() < best.crossings.size() ||
                                                            (d.crossings.size() == best.crossings.size() && d.minSinAngle > best.minSinAngle)
                                                      : d.minSinAngle > best.minSinAngle));
    if (better) {
      best = std::move(d);
      haveClean = clean;
    }
  }
  return best;
}

}  // namespace engine
