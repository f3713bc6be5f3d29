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
  Real u = 0.5 * (lo + hi);
  if (u < 1e-6) u = 0;  // end points exactly, so that joint duplicates are recognised
  if (u > 1 - 1e-6) u = 1;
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

// Largest distance of a curve's inner control points from its chord: the curve stays within it.
Real deviation(const CubicBezier& c) {
  const Vec3 d = c.p[3] - c.p[0];
  const Real l2 = d.squaredNorm();
  Real worst = 0;
  for (int k = 1; k <= 2; ++k) {
    const Vec3 r = c.p[k] - c.p[0];
    const Real t = l2 > 0 ? std::clamp<Real>(r.dot(d) / l2, 0, 1) : 0;
    worst = std::max(worst, (r - t * d).norm());
  }
  return worst;
}

// Two points of one thread can only touch if the thread between them can bend round: they must
// be at least pi r apart along it (a fold of radius r). Segments closer than that in index are
// never a pair; adjacent ones never are.
int minimumGap(const Thread& t) {
  const Real l = t.segmentCount() > 0 ? t.restLength(0) : 1;
  const Real r = 0.5 * t.material().collisionDiameter;
  return 1 + std::max(1, static_cast<int>(std::ceil(kPi * r / l)));
}

}  // namespace

std::uint64_t Contact::key() const {
  // Segments and threads fit in 16 bits each in any scene this engine runs.
  const auto pack = [](std::uint64_t v, int bits) { return v & ((std::uint64_t(1) << bits) - 1); };
  std::uint64_t k = pack(a.thread, 8) << 56 | pack(a.segment, 16) << 40 | pack(feature, 3) << 37;
  if (threadThread()) return k | pack(1, 1) << 36 | pack(b.thread, 8) << 28 | pack(b.segment, 16) << 12;
  return k | pack(shape, 12) << 24 | pack(triangle + 1, 24);
}

CubicBezier contactCurve(const Thread& thread, int segment, bool polyline) {
  const auto& nodes = thread.nodes();
  if (polyline) return lineAsBezier(nodes[segment].x, nodes[segment + 1].x);
  return segmentCurve(nodes[segment].frame(), nodes[segment + 1].frame(), thread.restLength(segment));
}

const std::vector<WorldTriangle>& ContactDetector::worldTriangles(int shapeIndex, const Shape& shape) {
  if (static_cast<int>(worldMeshes_.size()) <= shapeIndex) worldMeshes_.resize(shapeIndex + 1);
  WorldMesh& w = worldMeshes_[shapeIndex];
  if (w.mesh != shape.mesh || w.pose.position != shape.pose.position || w.pose.rotation != shape.pose.rotation) {
    w.mesh = shape.mesh;
    w.pose = shape.pose;
    w.triangles.resize(shape.mesh->triangles().size());
    for (int t = 0; t < static_cast<int>(w.triangles.size()); ++t) w.triangles[t] = shape.worldTriangle(t);
  }
  return w.triangles;
}

void ContactDetector::detect(const std::vector<Thread>& threads, const std::vector<std::vector<Vec3>>& motion,
                             const std::vector<Shape>& shapes, const ContactSettings& s, Real h, Real sweep,
                             std::vector<Contact>& out) {
  out.clear();
  if (!s.enabled) return;
  const int threadCount = static_cast<int>(threads.size());
  trees_.resize(threadCount);
  boxes_.resize(threadCount);
  curves_.resize(threadCount);
  auto& curves = curves_;
  for (int k = 0; k < threadCount; ++k) {
    const Thread& t = threads[k];
    const Real r = 0.5 * t.material().collisionDiameter;
    const Real base = r + s.tolerance + (s.margin > 0 ? s.margin : r);
    if (trees_[k].leafCount() != t.segmentCount()) trees_[k].build(t.segmentCount());
    boxes_[k].resize(t.segmentCount());
    curves[k].resize(t.segmentCount());
    for (int i = 0; i < t.segmentCount(); ++i) {
      curves[k][i] = contactCurve(t, i, s.polyline);
      boxes_[k][i] = curveBox(curves[k][i]);
      // Swept by the segment's own motion in the step (h v, doubled), capped by `sweep`.
      const Real travel = std::min(sweep, 2 * h * std::max(motion[k][i].norm(), motion[k][i + 1].norm()));
      boxes_[k][i].inflate(base + travel);
    }
    trees_[k].refit(boxes_[k]);
  }

  auto radius = [&](int thread) { return 0.5 * threads[thread].material().collisionDiameter; };
  auto margin = [&](int thread) { return s.margin > 0 ? s.margin : radius(thread); };
  // Velocity of a curve point, interpolated between its segment's nodes.
  auto velocity = [&](int thread, int segment, Real u) {
    const auto& v = motion[thread];
    return Vec3((1 - u) * v[segment] + u * v[segment + 1]);
  };
  // A contact is made when the gap is within the margin, or closes within the step (twice h
  // times the approach speed, capped by `sweep`): speculative contacts against tunnelling.
  auto within = [&](Real gap, Real marginSum, const Vec3& relativeVelocity, const Vec3& normal) {
    const Real approach = std::max<Real>(0, -relativeVelocity.dot(normal));
    return gap <= marginSum + std::min(sweep, 2 * h * approach);
  };

  // Thread-thread (section 3.4.1-3.4.2): edge-edge contacts at interior closest points of two
  // segment curves, and vertex-edge contacts of each segment's start node (and the thread's last
  // node) against the other curve, so that every node is held as well as the curves between.
  if (s.selfContact) {
    for (int ka = 0; ka < threadCount; ++ka) {
      for (int kb = ka; kb < threadCount; ++kb) {
        if (ka == kb) trees_[ka].selfPairs(minimumGap(threads[ka]), pairs_);
        else trees_[ka].crossPairs(trees_[kb], pairs_);
        const Real clearance = radius(ka) + radius(kb) + s.tolerance;
        const Real reach = margin(ka) + margin(kb);
        auto add = [&](int i, Real u, int j, Real v, int feature) {
          const Vec3 pa = curves[ka][i].position(u), pb = curves[kb][j].position(v);
          const Vec3 d = pa - pb;
          const Real dist = d.norm();
          if (dist - clearance > reach + sweep) return;
          Contact c;
          c.a = {ka, i, u};
          c.b = {kb, j, v};
          c.feature = feature;
          c.pointA = pa;
          c.pointB = pb;
          if (dist > 1e-12) {
            c.normal = d / dist;
          } else {  // centrelines cross: push apart across both tangents
            const Vec3 n = curves[ka][i].tangent(u).cross(curves[kb][j].tangent(v));
            c.normal = n.norm() > 1e-300 ? Vec3(n.normalized()) : curves[ka][i].tangent(u).unitOrthogonal();
          }
          c.gap = c.normal.dot(d) - clearance;
          if (!within(c.gap, reach, velocity(ka, i, u) - velocity(kb, j, v), c.normal)) return;
          c.friction = s.threadFriction;
          out.push_back(c);
        };
        // A vertex at parameter w of a segment is the thread's own node if w is 0, or 1 on the
        // last segment; the other vertices belong to the neighbouring segment's test.
        auto ownsVertex = [&](int thread, int seg, Real w) {
          return w == 0 || (w == 1 && seg + 1 == threads[thread].segmentCount());
        };
        for (const auto& [i, j] : pairs_) {
          // Cheap lower bound first: the chords' distance less each curve's deviation from its
          // chord (the convex hull property), against what the nodes' relative motion can close.
          const auto& ca = curves[ka][i].p;
          const auto& cb = curves[kb][j].p;
          const Real lower = closestPointsBetweenSegments(ca[0], ca[3], cb[0], cb[3]).distance -
                             deviation(curves[ka][i]) - deviation(curves[kb][j]);
          const auto& va = motion[ka];
          const auto& vb = motion[kb];
          Real closing = 0;
          for (int x = i; x <= i + 1; ++x)
            for (int y = j; y <= j + 1; ++y) closing = std::max(closing, (va[x] - vb[y]).norm());
          if (lower - clearance > reach + std::min(sweep, 2 * h * closing)) continue;
          if (s.polyline) {
            const auto& c1 = curves[ka][i].p;
            const auto& c2 = curves[kb][j].p;
            const SegmentPair sp = closestPointsBetweenSegments(c1[0], c1[3], c2[0], c2[3]);
            if ((sp.s > 0 && sp.s < 1 && sp.t > 0 && sp.t < 1)) add(i, sp.s, j, sp.t, 0);
          } else {
            const CurvePair cp = closestPointsBetweenCurves(curves[ka][i], curves[kb][j]);
            if (cp.u > 0 && cp.u < 1 && cp.v > 0 && cp.v < 1) add(i, cp.u, j, cp.v, 0);
          }
          for (Real w : {0.0, 1.0}) {
            if (ownsVertex(ka, i, w)) {
              const CurvePoint cp = closestPointOnCurve(curves[kb][j], curves[ka][i].position(w));
              if (!duplicateAtJoint(threads[kb], j, cp.u)) add(i, w, j, cp.u, w == 0 ? 1 : 2);
            }
            if (ownsVertex(kb, j, w)) {
              const CurvePoint cp = closestPointOnCurve(curves[ka][i], curves[kb][j].position(w));
              if (cp.u > 0 && cp.u < 1) add(i, cp.u, j, w, w == 0 ? 3 : 4);  // vertex-vertex was added above
            }
          }
        }
      }
    }
  }

  // Thread-shape: vertex contacts at each segment's start node (and the thread's last node) and
  // the interior curve point of least signed distance, per segment and shape (per triangle for
  // meshes, keeping the closest).
  for (int sh = 0; sh < static_cast<int>(shapes.size()); ++sh) {
    const Shape& shape = shapes[sh];
    const std::vector<WorldTriangle>* world = shape.type == ShapeType::Mesh ? &worldTriangles(sh, shape) : nullptr;
    const auto [lo, hi] = shape.bounds();
    Aabb shapeBox;
    shapeBox.lo = lo;
    shapeBox.hi = hi;
    // A moving shape sweeps its box in the step (doubled, as the segments' boxes).
    const Real extent = 0.5 * (hi - lo).norm();
    if (std::isfinite(extent)) {
      const Real speed = shape.velocity.norm() + shape.angularVelocity.norm() * extent;
      shapeBox.inflate(std::min(sweep, 2 * h * speed));
    }
    for (int k = 0; k < threadCount; ++k) {
      trees_[k].query(shapeBox, hits_);
      std::sort(hits_.begin(), hits_.end());
      const Real clearance = radius(k) + s.tolerance;
      for (int i : hits_) {
        const CubicBezier& curve = curves[k][i];
        std::vector<int>& triangles = triangles_;
        triangles.assign(1, -1);
        if (shape.type == ShapeType::Mesh) {
          Aabb local;  // the segment box in the mesh's coordinates
          const Aabb& b = boxes_[k][i];
          for (int c = 0; c < 8; ++c)
            local.grow(shape.pose.toLocal(Vec3((c & 1 ? b.hi : b.lo).x(), (c & 2 ? b.hi : b.lo).y(), (c & 4 ? b.hi : b.lo).z())));
          shape.mesh->query(local, triangles);
        }
        auto surface = [&](int triangle, const Vec3& x) {
          return triangle < 0 ? shape.closest(x) : closestOnTriangle((*world)[triangle], x);
        };
        // Per parameter kind (start vertex, interior, end vertex): the closest over the triangles.
        Contact best[3];
        for (Contact& c : best) c.gap = 1e300;
        auto consider = [&](int slot, int triangle, Real u) {
          const Vec3 p = curve.position(u);
          const SurfacePoint sp = surface(triangle, p);
          const Real gap = sp.distance - clearance;
          if (gap >= best[slot].gap) return;
          Contact& c = best[slot];
          c.a = {k, i, u};
          c.shape = sh;
          c.triangle = triangle;
          c.feature = slot == 0 ? 1 : slot == 1 ? 0 : 2;
          c.pointA = p;
          c.pointB = sp.point;
          c.normal = sp.normal;
          c.gap = gap;
          c.friction = shape.friction;
        };
        // A triangle beyond any contact's reach from the ball round the control points (which
        // holds the curve) cannot give a contact: skipped, with the same result.
        Vec3 centre = Vec3::Zero();
        Real reach = 0;
        if (world) {
          for (const Vec3& p : curve.p) centre += 0.25 * p;
          Real ball = 0;
          for (const Vec3& p : curve.p) ball = std::max(ball, (p - centre).norm());
          reach = clearance + margin(k) + sweep + ball;
        }
        for (int t : triangles) {
          if (t >= 0 && surface(t, centre).distance > reach) continue;
          consider(0, t, 0);
          if (i + 1 == threads[k].segmentCount()) consider(2, t, 1);
          const Real u = minimiseAlongCurve(curve, [&](const Vec3& x) { return surface(t, x).distance; });
          if (u > 0 && u < 1) consider(1, t, u);
        }
        for (const Contact& c : best)
          if (c.gap < 1e300 && within(c.gap, margin(k), velocity(k, i, c.a.u) - shape.velocityAt(c.pointB), c.normal))
            out.push_back(c);
      }
    }
  }
}

}  // namespace engine
