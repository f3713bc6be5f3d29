#include "engine/collision/contact.h"

#include <algorithm>
#include <cmath>

#include "engine/collision/closest_point.h"
#include "engine/collision/triangle_mesh.h"

namespace engine {
namespace {

constexpr int kCurveSamples = 8;
constexpr int kGoldenIterations = 40;

// Minimises the signed distance to a surface along a curve: best of a sampling, then a golden
// section search in the bracket around it (derivative-free, so it serves every shape).
template <typename Distance>
Real minimiseAlongCurve(const CubicBezier& c, Distance&& distance) {
  int best = 0;
  Real bestD = distance(c.position(0));
  for (int k = 1; k <= kCurveSamples; ++k) {
    const Real d = distance(c.position(Real(k) / kCurveSamples));
    if (d < bestD) best = k, bestD = d;
  }
  Real lo = std::max(0, best - 1) / Real(kCurveSamples), hi = std::min(kCurveSamples, best + 1) / Real(kCurveSamples);
  const Real phi = 0.5 * (std::sqrt(5.0) - 1);
  Real x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  Real f1 = distance(c.position(x1)), f2 = distance(c.position(x2));
  for (int it = 0; it < kGoldenIterations; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = distance(c.position(x1));
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = distance(c.position(x2));
    }
  }
  const Real u = 0.5 * (lo + hi);
  return distance(c.position(u)) <= bestD ? u : Real(best) / kCurveSamples;
}

Aabb curveBox(const CubicBezier& c) {
  Aabb box;
  for (const Vec3& p : c.p) box.grow(p);  // the convex hull property of Bezier curves
  return box;
}

// A contact at the end u = 1 of a segment that has a successor is the same as the one at u = 0
// of that successor: keep one.
bool duplicateAtJoint(const Thread& t, int segment, Real u) {
  return u >= 1 && segment + 1 < t.segmentCount();
}

}  // namespace

std::uint64_t Contact::key() const {
  // Segments and threads fit in 16 bits each in any scene this engine runs.
  const auto pack = [](std::uint64_t v, int bits) { return v & ((std::uint64_t(1) << bits) - 1); };
  std::uint64_t k = pack(a.thread, 8) << 56 | pack(a.segment, 16) << 40;
  if (threadThread()) return k | pack(1, 1) << 39 | pack(b.thread, 8) << 31 | pack(b.segment, 16) << 15;
  return k | pack(shape, 12) << 27 | pack(triangle + 1, 27);
}

CubicBezier contactCurve(const Thread& thread, int segment, bool polyline) {
  const auto& nodes = thread.nodes();
  if (polyline) return lineAsBezier(nodes[segment].x, nodes[segment + 1].x);
  return segmentCurve(nodes[segment].frame(), nodes[segment + 1].frame(), thread.restLength(segment));
}

void ContactDetector::detect(const std::vector<Thread>& threads, const std::vector<Shape>& shapes,
                             const ContactSettings& s, Real sweep, std::vector<Contact>& out) {
  out.clear();
  if (!s.enabled) return;
  const int threadCount = static_cast<int>(threads.size());
  trees_.resize(threadCount);
  boxes_.resize(threadCount);
  std::vector<std::vector<CubicBezier>> curves(threadCount);
  for (int k = 0; k < threadCount; ++k) {
    const Thread& t = threads[k];
    const Real r = 0.5 * t.material().collisionDiameter;
    const Real reach = r + s.tolerance + (s.margin > 0 ? s.margin : r) + sweep;
    if (trees_[k].leafCount() != t.segmentCount()) trees_[k].build(t.segmentCount());
    boxes_[k].resize(t.segmentCount());
    curves[k].resize(t.segmentCount());
    for (int i = 0; i < t.segmentCount(); ++i) {
      curves[k][i] = contactCurve(t, i, s.polyline);
      boxes_[k][i] = curveBox(curves[k][i]);
      boxes_[k][i].inflate(reach);
    }
    trees_[k].refit(boxes_[k]);
  }

  auto radius = [&](int thread) { return 0.5 * threads[thread].material().collisionDiameter; };
  auto margin = [&](int thread) { return (s.margin > 0 ? s.margin : radius(thread)) + sweep; };

  // Thread-thread: closest points of the two curves (section 3.4.2), gap of eq. 15.
  if (s.selfContact) {
    for (int ka = 0; ka < threadCount; ++ka) {
      for (int kb = ka; kb < threadCount; ++kb) {
        if (ka == kb) trees_[ka].selfPairs(pairs_);
        else trees_[ka].crossPairs(trees_[kb], pairs_);
        for (const auto& [i, j] : pairs_) {
          const CurvePair cp = s.polyline
                                   ? [&] {
                                       const auto& c1 = curves[ka][i].p;
                                       const auto& c2 = curves[kb][j].p;
                                       const SegmentPair sp = closestPointsBetweenSegments(c1[0], c1[3], c2[0], c2[3]);
                                       return CurvePair{sp.s, sp.t, sp.distance};
                                     }()
                                   : closestPointsBetweenCurves(curves[ka][i], curves[kb][j]);
          const Real clearance = radius(ka) + radius(kb) + s.tolerance;
          if (cp.distance - clearance > margin(ka) + margin(kb)) continue;
          if (duplicateAtJoint(threads[ka], i, cp.u) || duplicateAtJoint(threads[kb], j, cp.v)) continue;
          Contact c;
          c.a = {ka, i, cp.u};
          c.b = {kb, j, cp.v};
          c.pointA = curves[ka][i].position(cp.u);
          c.pointB = curves[kb][j].position(cp.v);
          const Vec3 d = c.pointA - c.pointB;
          if (cp.distance > 1e-12) {
            c.normal = d / cp.distance;
          } else {  // centrelines cross: push apart across both tangents
            const Vec3 n = curves[ka][i].tangent(cp.u).cross(curves[kb][j].tangent(cp.v));
            c.normal = n.norm() > 1e-300 ? Vec3(n.normalized()) : curves[ka][i].tangent(cp.u).unitOrthogonal();
          }
          c.gap = c.normal.dot(d) - clearance;
          c.friction = s.threadFriction;
          out.push_back(c);
        }
      }
    }
  }

  // Thread-shape: the curve point of least signed distance to the shape, one per segment and
  // shape (per triangle for meshes, keeping the closest).
  for (int sh = 0; sh < static_cast<int>(shapes.size()); ++sh) {
    const Shape& shape = shapes[sh];
    const auto [lo, hi] = shape.bounds();
    Aabb shapeBox;
    shapeBox.lo = lo;
    shapeBox.hi = hi;
    for (int k = 0; k < threadCount; ++k) {
      trees_[k].query(shapeBox, hits_);
      std::sort(hits_.begin(), hits_.end());
      const Real clearance = radius(k) + s.tolerance;
      for (int i : hits_) {
        const CubicBezier& curve = curves[k][i];
        Contact best;
        best.gap = 1e300;
        auto consider = [&](int triangle, auto&& surface) {
          const Real u = minimiseAlongCurve(curve, [&](const Vec3& x) { return surface(x).distance; });
          const Vec3 p = curve.position(u);
          const SurfacePoint sp = surface(p);
          const Real gap = sp.distance - clearance;
          if (gap < best.gap) {
            best.a = {k, i, u};
            best.shape = sh;
            best.triangle = triangle;
            best.pointA = p;
            best.pointB = sp.point;
            best.normal = sp.normal;
            best.gap = gap;
          }
        };
        if (shape.type == ShapeType::Mesh) {
          Aabb local;  // the segment box in the mesh's coordinates
          for (int c = 0; c < 8; ++c) {
            const Vec3 corner((c & 1 ? boxes_[k][i].hi : boxes_[k][i].lo).x(), (c & 2 ? boxes_[k][i].hi : boxes_[k][i].lo).y(),
                              (c & 4 ? boxes_[k][i].hi : boxes_[k][i].lo).z());
            local.grow(shape.pose.toLocal(corner));
          }
          std::vector<int> triangles;
          shape.mesh->query(local, triangles);
          for (int t : triangles) consider(t, [&](const Vec3& x) { return shape.closestOnTriangle(t, x); });
        } else {
          consider(-1, [&](const Vec3& x) { return shape.closest(x); });
        }
        if (best.gap > margin(k) || duplicateAtJoint(threads[k], i, best.a.u)) continue;
        best.friction = shape.friction;
        out.push_back(best);
      }
    }
  }
}

}  // namespace engine
