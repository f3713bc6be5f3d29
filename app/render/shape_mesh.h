#pragma once
// Triangle meshes (world space) of the rigid shapes, for drawing. Pure geometry, no GL.

#include <cstdint>
#include <vector>

#include "engine/collision/shape.h"

namespace app {

struct MeshVertex {
  float position[3];
  float normal[3];
};

struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
};

// The shape's surface in world coordinates. A plane gives a square of half-size `planeExtent`
// around the point of the plane closest to `planeCentre`.
MeshData shapeMesh(const engine::Shape& shape, double planeExtent = 1.0,
                   const engine::Vec3& planeCentre = engine::Vec3::Zero());

}  // namespace app
