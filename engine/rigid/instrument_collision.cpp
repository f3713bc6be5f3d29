#include "engine/rigid/instrument_collision.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "engine/collision/aabb.h"
#include "engine/collision/closest_point.h"
#include "engine/collision/triangle_mesh.h"

namespace engine {
namespace {

constexpr int kGoldenIterations = 50;  // 0.618^50 = 3.5e-11 of the bracket: 2e-12 m on a 6 cm shaft
constexpr int kMeshSamples = 16;

// A capsule's axis, a at t = 0 to b at t = 1.
struct Axis {
  Vec3 a, b;
  Vec3 at(Real t) const { return a + t * (b - a); }
};

Axis axisOf(const Shape& capsule) {
  return {capsule.pose.toWorld(Vec3(0, 0, -capsule.halfLength)), capsule.pose.toWorld(Vec3(0, 0, capsule.halfLength))};
}

// Golden-section search for the minimum of f on [lo, hi] (f unimodal there).
template <typename F>
Real goldenMinimum(F&& f, Real lo, Real hi) {
  const Real phi = 0.5 * (std::sqrt(5.0) - 1);
  Real x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  Real f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < kGoldenIterations; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = f(x2);
    }
  }
  return 0.5 * (lo + hi);
}

// The minimiser of f over [0, 1]: the best of `samples` + 1 even samples and the `extra`
// parameters, refined by a golden-section search between the even samples around it. Exact when
// f is unimodal between neighbouring samples (convex shapes with samples = 2).
template <typename F>
Real minimiseOnAxis(F&& f, int samples, const std::vector<Real>& extra = {}) {
  Real best = 0, bestF = f(0.0);
  auto consider = [&](Real t) {
    const Real v = f(t);
    if (v < bestF) best = t, bestF = v;
  };
  for (int k = 1; k <= samples; ++k) consider(Real(k) / samples);
  for (Real t : extra) consider(t);
  const Real step = Real(1) / samples;
  const Real t = goldenMinimum(f, std::max<Real>(0, best - step), std::min<Real>(1, best + step));
  return f(t) < bestF ? t : best;
}

// Signed distance to a closed, outward-wound mesh from its candidate triangles: the closest
// triangle; of triangles tied at an edge or corner, the one whose face the point is most squarely
// in front of or behind, whose side is then right for the whole feature.
struct MeshPoint {
  SurfacePoint surface;  // normal out of the mesh
  int triangle = -1;
};

MeshPoint signedMeshPoint(const Shape& mesh, const std::vector<int>& triangles, const Vec3& x) {
  MeshPoint best;
  best.surface.distance = std::numeric_limits<Real>::infinity();
  Real bestFacing = -1, bestSide = 1;
  Vec3 bestFace = Vec3::UnitZ();
  for (int k : triangles) {
    const SurfacePoint s = mesh.closestOnTriangle(k, x);
    const auto& tri = mesh.mesh->triangles()[k];
    const Vec3 p0 = mesh.pose.toWorld(mesh.mesh->vertices()[tri[0]]);
    const Vec3 p1 = mesh.pose.toWorld(mesh.mesh->vertices()[tri[1]]);
    const Vec3 p2 = mesh.pose.toWorld(mesh.mesh->vertices()[tri[2]]);
    const Vec3 face = (p1 - p0).cross(p2 - p0).normalized();
    const Real along = (x - s.point).dot(face);
    const Real facing = s.distance > 0 ? std::abs(along) / s.distance : 1;
    const Real tie = 1e-12 + 1e-9 * s.distance;
    const bool closer = s.distance < best.surface.distance - tie;
    const bool tied = !closer && s.distance <= best.surface.distance + tie;
    if (closer || (tied && facing > bestFacing)) {
      best.surface = s;
      best.triangle = k;
      bestFacing = facing;
      bestSide = along < 0 ? -1 : 1;
      bestFace = face;
    }
  }
  if (best.triangle < 0) return best;
  best.surface.distance *= bestSide;
  // Out of the mesh: from the surface to an outside point, from an inside point to the surface.
  const Vec3 r = x - best.surface.point;
  best.surface.normal = r.norm() > 1e-12 ? Vec3(bestSide * r.normalized()) : bestFace;
  return best;
}

// Fills the contact of one capsule with one shape from the axis point of least signed distance;
// false when they are farther apart than the margin.
bool contactWith(const Shape& capsule, const Shape& shape, const ObstacleContactSettings& settings, ObstacleContact& c) {
  const Axis axis = axisOf(capsule);
  const Real reach = capsule.radius + settings.margin;
  Real t = 0;
  SurfacePoint sp;
  switch (shape.type) {
    case ShapeType::Sphere: {
      // The axis point nearest the centre.
      const Vec3 d = axis.b - axis.a;
      const Real l2 = d.squaredNorm();
      t = l2 > 0 ? std::clamp<Real>((shape.pose.position - axis.a).dot(d) / l2, 0, 1) : 0;
      sp = shape.closest(axis.at(t));
      break;
    }
    case ShapeType::Capsule: {
      const Axis other = axisOf(shape);
      const SegmentPair pair = closestPointsBetweenSegments(axis.a, axis.b, other.a, other.b);
      t = pair.s;
      const Vec3 onOther = other.at(pair.t), x = axis.at(t);
      sp.normal = pair.distance > 1e-12 ? Vec3((x - onOther) / pair.distance) : shape.closest(x).normal;
      sp.distance = pair.distance - shape.radius;
      sp.point = onOther + shape.radius * sp.normal;
      break;
    }
    case ShapeType::Plane: {
      // Linear along the axis: the deeper end.
      const Real da = shape.closest(axis.a).distance, db = shape.closest(axis.b).distance;
      t = db < da ? 1 : 0;
      sp = shape.closest(axis.at(t));
      break;
    }
    case ShapeType::Cylinder: {
      t = minimiseOnAxis([&](Real s) { return shape.closest(axis.at(s)).distance; }, 2);
      sp = shape.closest(axis.at(t));
      break;
    }
    case ShapeType::Torus: {
      // The distance to the core circle has basins about a ring radius wide.
      const Real length = (axis.b - axis.a).norm();
      const int samples = std::clamp(static_cast<int>(std::ceil(length / (0.25 * shape.ringRadius))), 2, 512);
      t = minimiseOnAxis([&](Real s) { return shape.closest(axis.at(s)).distance; }, samples);
      sp = shape.closest(axis.at(t));
      break;
    }
    case ShapeType::Mesh: {
      Aabb local;  // the capsule's box in the mesh's coordinates, widened by the search distance
      for (const Vec3& p : {axis.a, axis.b}) local.grow(shape.pose.toLocal(p));
      local.inflate(reach + settings.meshSearch);
      std::vector<int> triangles;
      shape.mesh->query(local, triangles);
      if (triangles.empty()) return false;
      // Each triangle's distance is convex along the axis, so its minimiser is exact, and the
      // closest of them is the axis' closest approach to the surface. Away from the surface the
      // axis lies on one side: outside, that is its deepest point; touching or inside, the
      // deepest point is searched for on the signed distance, over the triangles within the
      // search distance of the axis.
      Real closest = std::numeric_limits<Real>::infinity();
      std::vector<int> near;
      for (int k : triangles) {
        const auto distance = [&](Real s) { return shape.closestOnTriangle(k, axis.at(s)).distance; };
        const Real s = minimiseOnAxis(distance, 2);
        const Real d = distance(s);
        if (d > reach + settings.meshSearch) continue;
        near.push_back(k);
        if (d < closest) closest = d, t = s;
      }
      if (near.empty()) return false;
      triangles.swap(near);
      // Within 1 nm the axis crosses the surface (the sign there is rounding).
      if (!(closest > 1e-9) || !(signedMeshPoint(shape, triangles, axis.at(t)).surface.distance > 0))
        t = minimiseOnAxis([&](Real s) { return signedMeshPoint(shape, triangles, axis.at(s)).surface.distance; },
                           kMeshSamples, {t});
      const MeshPoint m = signedMeshPoint(shape, triangles, axis.at(t));
      sp = m.surface;
      c.triangle = m.triangle;
      break;
    }
  }
  if (!(sp.distance < reach)) return false;
  c.axisPoint = axis.at(t);
  c.point = sp.point;
  c.normal = sp.normal;
  c.depth = capsule.radius - sp.distance;
  c.force = settings.stiffness * std::max<Real>(c.depth, 0);
  return true;
}

bool boxesOverlap(const std::pair<Vec3, Vec3>& a, const std::pair<Vec3, Vec3>& b, Real pad) {
  return (a.first.array() - pad <= b.second.array()).all() && (b.first.array() - pad <= a.second.array()).all();
}

}  // namespace

std::vector<ObstacleContact> instrumentObstacleContacts(std::span<const Shape> capsules, std::span<const Shape> shapes,
                                                        const ObstacleContactSettings& settings) {
  std::vector<ObstacleContact> out;
  for (int i = 0; i < static_cast<int>(capsules.size()); ++i) {
    const Shape& capsule = capsules[i];
    assert(capsule.type == ShapeType::Capsule);
    const auto box = capsule.bounds();
    for (int k = 0; k < static_cast<int>(shapes.size()); ++k) {
      const Shape& shape = shapes[k];
      const Real pad = settings.margin + (shape.type == ShapeType::Mesh ? settings.meshSearch : 0);
      if (shape.type != ShapeType::Plane && !boxesOverlap(box, shape.bounds(), pad)) continue;
      ObstacleContact c;
      c.capsule = i;
      c.shape = k;
      if (contactWith(capsule, shape, settings, c)) out.push_back(c);
    }
  }
  return out;
}

Real totalObstacleForce(const std::vector<ObstacleContact>& contacts) {
  Real f = 0;
  for (const ObstacleContact& c : contacts) f += c.force;
  return f;
}

}  // namespace engine
