#include "engine/collision/shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/collision/triangle_mesh.h"

namespace engine {
namespace {

// Unit vector along v, or `fallback` when v is (nearly) zero.
Vec3 direction(const Vec3& v, const Vec3& fallback) {
  const Real n = v.norm();
  return n > 1e-300 ? Vec3(v / n) : fallback;
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const Real d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const Real d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const Real d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const Real denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

WorldTriangle Shape::worldTriangle(int triangle) const {
  const auto& t = mesh->triangles()[triangle];
  WorldTriangle w;
  w.a = pose.toWorld(mesh->vertices()[t[0]]);
  w.b = pose.toWorld(mesh->vertices()[t[1]]);
  w.c = pose.toWorld(mesh->vertices()[t[2]]);
  w.face = direction((w.b - w.a).cross(w.c - w.a), Vec3::UnitZ());
  return w;
}

SurfacePoint closestOnTriangle(const WorldTriangle& t, const Vec3& x) {
  SurfacePoint s;
  s.point = closestOnTriangle(x, t.a, t.b, t.c);
  const Vec3 r = x - s.point;
  s.distance = r.norm();
  s.normal = s.distance > 1e-9 ? Vec3(r / s.distance) : t.face;
  return s;
}

SurfacePoint Shape::closest(const Vec3& xWorld) const {
  const Vec3 x = pose.toLocal(xWorld);
  SurfacePoint s;  // in local coordinates until the end
  switch (type) {
    case ShapeType::Sphere: {
      s.normal = direction(x, Vec3::UnitZ());
      s.distance = x.norm() - radius;
      s.point = radius * s.normal;
      break;
    }
    case ShapeType::Capsule: {
      const Vec3 axis(0, 0, std::clamp(x.z(), -halfLength, halfLength));
      s.normal = direction(x - axis, Vec3::UnitX());
      s.distance = (x - axis).norm() - radius;
      s.point = axis + radius * s.normal;
      break;
    }
    case ShapeType::Cylinder: {
      const Vec3 radial = direction(Vec3(x.x(), x.y(), 0), Vec3::UnitX());
      const Real dr = std::hypot(x.x(), x.y()) - radius;
      const Real dz = std::abs(x.z()) - halfLength;
      const Real sz = x.z() >= 0 ? 1 : -1;
      if (dr <= 0 && dz <= 0) {  // inside: nearest of the side and the caps
        if (dr > dz) {
          s = {radius * radial + Vec3(0, 0, x.z()), radial, dr};
        } else {
          s = {Vec3(x.x(), x.y(), sz * halfLength), Vec3(0, 0, sz), dz};
        }
      } else {
        const Real rr = std::min<Real>(std::hypot(x.x(), x.y()), radius);
        s.point = rr * radial + Vec3(0, 0, std::clamp(x.z(), -halfLength, halfLength));
        s.distance = (x - s.point).norm();
        s.normal = direction(x - s.point, radial);
      }
      break;
    }
    case ShapeType::Plane: {
      s = {Vec3(x.x(), x.y(), 0), Vec3::UnitZ(), x.z()};
      break;
    }
    case ShapeType::Torus: {
      const Vec3 radial = direction(Vec3(x.x(), x.y(), 0), Vec3::UnitX());
      const Vec3 core = ringRadius * radial;
      s.normal = direction(x - core, Vec3::UnitZ());
      s.distance = (x - core).norm() - radius;
      s.point = core + radius * s.normal;
      break;
    }
    case ShapeType::Mesh: {
      SurfacePoint best;
      best.distance = std::numeric_limits<Real>::infinity();
      for (int t = 0; t < static_cast<int>(mesh->triangles().size()); ++t) {
        const SurfacePoint c = closestOnTriangle(t, xWorld);
        if (c.distance < best.distance) best = c;
      }
      return best;
    }
  }
  return {pose.toWorld(s.point), pose.rotation * s.normal, s.distance};
}

std::pair<Vec3, Vec3> Shape::bounds() const {
  const Real inf = std::numeric_limits<Real>::infinity();
  Vec3 extent = Vec3::Zero();
  switch (type) {
    case ShapeType::Plane:
      return {Vec3::Constant(-inf), Vec3::Constant(inf)};
    case ShapeType::Mesh: {
      Aabb box;
      for (const Vec3& v : mesh->vertices()) box.grow(pose.toWorld(v));
      return {box.lo, box.hi};
    }
    case ShapeType::Sphere:
      return {pose.position.array() - radius, pose.position.array() + radius};
    case ShapeType::Torus:
      extent = Vec3(ringRadius + radius, ringRadius + radius, radius);
      break;
    case ShapeType::Capsule:
      extent = Vec3(radius, radius, halfLength + radius);
      break;
    case ShapeType::Cylinder:
      extent = Vec3(radius, radius, halfLength);
      break;
  }
  // Box of the rotated local box.
  const Vec3 half = pose.rotation.cwiseAbs() * extent;
  return {pose.position - half, pose.position + half};
}

}  // namespace engine
