#include "app/render/shape_mesh.h"

#include <cmath>

#include "engine/collision/triangle_mesh.h"

namespace app {
namespace {

using engine::kPi;
using engine::Vec3;

constexpr int kSlices = 48;
constexpr int kStacks = 24;

struct Builder {
  const engine::Pose& pose;
  MeshData mesh;

  std::uint32_t add(const Vec3& localPoint, const Vec3& localNormal) {
    const Vec3 p = pose.toWorld(localPoint);
    const Vec3 n = (pose.rotation * localNormal).normalized();
    MeshVertex v{};
    for (int i = 0; i < 3; ++i) {
      v.position[i] = static_cast<float>(p[i]);
      v.normal[i] = static_cast<float>(n[i]);
    }
    mesh.vertices.push_back(v);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  }
  // A grid of (rows + 1) x (cols + 1) vertices from f(i, j, p, n), joined into quads.
  template <class F>
  void grid(int rows, int cols, F f) {
    const auto start = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int i = 0; i <= rows; ++i)
      for (int j = 0; j <= cols; ++j) {
        Vec3 p, n;
        f(i, j, p, n);
        add(p, n);
      }
    const auto w = static_cast<std::uint32_t>(cols + 1);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rows); ++i)
      for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(cols); ++j) {
        const std::uint32_t a = start + i * w + j, b = a + 1, c = a + w, d = c + 1;
        mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
      }
  }
};

Vec3 ring(double phi) { return Vec3(std::cos(phi), std::sin(phi), 0); }

}  // namespace

MeshData shapeMesh(const engine::Shape& shape, double planeExtent, const Vec3& planeCentre) {
  Builder b{shape.pose, {}};
  const double r = shape.radius, h = shape.halfLength;
  switch (shape.type) {
    case engine::ShapeType::Sphere:
    case engine::ShapeType::Capsule: {
      // A sphere split at its equator; a capsule moves the halves apart by +-h along z, and the
      // band of quads across the equator becomes its cylindrical side.
      const double offset = shape.type == engine::ShapeType::Capsule ? h : 0;
      b.grid(kStacks, kSlices, [&](int i, int j, Vec3& p, Vec3& n) {
        const double theta = kPi * i / kStacks;  // from +z down to -z
        const double phi = 2 * kPi * j / kSlices;
        n = Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        p = r * n + Vec3(0, 0, i <= kStacks / 2 ? offset : -offset);
      });
      break;
    }
    case engine::ShapeType::Cylinder: {
      b.grid(1, kSlices, [&](int i, int j, Vec3& p, Vec3& n) {
        n = ring(2 * kPi * j / kSlices);
        p = r * n + Vec3(0, 0, i == 0 ? h : -h);
      });
      for (double s : {1.0, -1.0})
        b.grid(1, kSlices, [&](int i, int j, Vec3& p, Vec3& n) {
          n = Vec3(0, 0, s);
          p = (i == 0 ? 0.0 : r) * ring(2 * kPi * j / kSlices) + Vec3(0, 0, s * h);
        });
      break;
    }
    case engine::ShapeType::Torus: {
      const double R = shape.ringRadius;
      b.grid(kSlices, kStacks, [&](int i, int j, Vec3& p, Vec3& n) {
        const double phi = 2 * kPi * i / kSlices, theta = 2 * kPi * j / kStacks;
        const Vec3 radial = ring(phi);
        n = std::cos(theta) * radial + std::sin(theta) * Vec3::UnitZ();
        p = R * radial + r * n;
      });
      break;
    }
    case engine::ShapeType::Plane: {
      const Vec3 local = shape.pose.toLocal(planeCentre);
      b.grid(1, 1, [&](int i, int j, Vec3& p, Vec3& n) {
        n = Vec3::UnitZ();
        p = Vec3(local.x() + (j == 0 ? -planeExtent : planeExtent), local.y() + (i == 0 ? -planeExtent : planeExtent), 0);
      });
      break;
    }
    case engine::ShapeType::Mesh: {
      if (!shape.mesh) break;
      // Flat shading: three vertices per triangle with the face normal (the mesh may be a
      // shell with sharp edges, such as a dome's rim).
      const auto& v = shape.mesh->vertices();
      for (const auto& t : shape.mesh->triangles()) {
        const Vec3 a = v[t[0]], c = v[t[1]], d = v[t[2]];
        Vec3 n = (c - a).cross(d - a);
        if (!(n.norm() > 0)) continue;
        n.normalize();
        const std::uint32_t i0 = b.add(a, n), i1 = b.add(c, n), i2 = b.add(d, n);
        b.mesh.indices.insert(b.mesh.indices.end(), {i0, i1, i2});
      }
      break;
    }
  }
  return std::move(b.mesh);
}

}  // namespace app
