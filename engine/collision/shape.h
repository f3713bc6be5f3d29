#pragma once
// Rigid obstacle shapes the thread collides with, as signed distance queries in world space.

#include <memory>
#include <vector>

#include "engine/math/types.h"

namespace engine {

class TriangleMesh;

enum class ShapeType { Sphere, Capsule, Cylinder, Plane, Torus, Mesh };

struct Pose {
  Vec3 position = Vec3::Zero();  ///< [m]
  Mat3 rotation = Mat3::Identity();
  Vec3 toLocal(const Vec3& x) const { return rotation.transpose() * (x - position); }
  Vec3 toWorld(const Vec3& x) const { return rotation * x + position; }
};

// The closest surface point to a query point, the outward normal there, and the signed distance
// (negative inside a solid; a mesh is a thin shell, its distance is never negative).
struct SurfacePoint {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  Real distance = 0;
};

// A mesh triangle's corners and face normal in world space (the mesh shape's pose applied).
struct WorldTriangle {
  Vec3 a, b, c;
  Vec3 face;  ///< unit normal of abc (right-handed)
};

// Distance to a triangle; on its face the normal is the face's, towards the query side, at
// edges and corners it points from the closest point to the query.
SurfacePoint closestOnTriangle(const WorldTriangle& t, const Vec3& x);

// Local frames: a capsule and a cylinder lie along z, centred at the origin; a plane is z = 0
// with its normal +z; a torus (a ring) lies in the xy plane around the origin.
struct Shape {
  ShapeType type = ShapeType::Sphere;
  Pose pose;
  Real radius = 0;      ///< sphere, capsule, cylinder; torus tube [m]
  Real halfLength = 0;  ///< capsule and cylinder: half the axis length [m]
  Real ringRadius = 0;  ///< torus: radius of the centre circle [m]
  std::shared_ptr<const TriangleMesh> mesh;
  Real friction = 0;  ///< Coulomb coefficient against the thread
  // Rigid motion of a moving (kinematic) shape during the step; zero for static ones.
  Vec3 velocity = Vec3::Zero();         ///< of pose.position [m/s]
  Vec3 angularVelocity = Vec3::Zero();  ///< world frame [rad/s]
  Vec3 velocityAt(const Vec3& x) const { return velocity + angularVelocity.cross(x - pose.position); }

  SurfacePoint closest(const Vec3& x) const;
  // Distance to one triangle of a mesh shape (world space).
  SurfacePoint closestOnTriangle(int triangle, const Vec3& x) const {
    return engine::closestOnTriangle(worldTriangle(triangle), x);
  }
  WorldTriangle worldTriangle(int triangle) const;
  // World-space bounding box [lo, hi] (meshes: of all vertices; planes: unbounded).
  std::pair<Vec3, Vec3> bounds() const;
};

}  // namespace engine
