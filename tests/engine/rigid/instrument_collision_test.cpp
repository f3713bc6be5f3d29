// Instrument capsules against static obstacles: overlap depth, points and normals against
// hand-computed distances for every shape type, the penalty force, and a needle driver's jaws
// pressed into a plane.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "engine/collision/triangle_mesh.h"
#include "engine/rigid/instrument.h"
#include "engine/rigid/instrument_collision.h"

namespace engine {
namespace {

// Golden-section results are within 3.5e-11 of a bracket of at most the axis length (a few cm),
// and a distance error is second order in a parameter error at a smooth minimum: 1e-10 m is
// far above that and far below every depth checked (0.1 mm and up).
constexpr Real kTol = 1e-10;

Shape capsule(const Vec3& a, const Vec3& b, Real radius) {
  Shape s;
  s.type = ShapeType::Capsule;
  s.radius = radius;
  s.halfLength = 0.5 * (b - a).norm();
  s.pose.position = 0.5 * (a + b);
  s.pose.rotation = Quat::FromTwoVectors(Vec3::UnitZ(), b - a).toRotationMatrix();
  return s;
}

std::vector<ObstacleContact> contacts(const Shape& c, const Shape& obstacle, ObstacleContactSettings s = {}) {
  const Shape caps[] = {c};
  const Shape shapes[] = {obstacle};
  return instrumentObstacleContacts(caps, shapes, s);
}

void expectVecNear(const Vec3& a, const Vec3& b, Real tol) {
  EXPECT_NEAR((a - b).norm(), 0, tol) << a.transpose() << " vs " << b.transpose();
}

// A plane at z = 1 mm; a 4 mm capsule tilted 30 degrees, its low end at z = 0: the axis is 1 mm
// under the plane there, so it overlaps by 4 + 1 = 5 mm, and the penalty is 2000 N/m * 5 mm.
TEST(InstrumentCollision, CapsuleAgainstPlane) {
  Shape plane;
  plane.type = ShapeType::Plane;
  plane.pose.position = Vec3(0, 0, 1e-3);
  const Vec3 low(0.01, 0.02, 0), high = low + 0.04 * Vec3(std::cos(kPi / 6), 0, std::sin(kPi / 6));
  const auto c = contacts(capsule(low, high, 4e-3), plane);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 5e-3, kTol);
  EXPECT_NEAR(c[0].force, 10.0, 2e3 * kTol);
  expectVecNear(c[0].axisPoint, low, kTol);
  expectVecNear(c[0].point, Vec3(0.01, 0.02, 1e-3), kTol);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-12);
  EXPECT_EQ(c[0].triangle, -1);
}

// A 10 mm sphere at the origin. Above it, an axis at z = 12 mm through x = 0: 2 mm of clearance
// for a 4 mm radius, 2 mm of overlap. An axis ending beside it at (3, 0, 9) mm: the end is
// sqrt(90) = 9.4868 mm from the centre, so the overlap is 4 + 10 - 9.4868 mm along that direction.
TEST(InstrumentCollision, CapsuleAgainstSphere) {
  Shape sphere;
  sphere.radius = 0.01;
  auto c = contacts(capsule(Vec3(-0.015, 0, 0.012), Vec3(0.025, 0, 0.012), 4e-3), sphere);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 2e-3, kTol);
  expectVecNear(c[0].axisPoint, Vec3(0, 0, 0.012), kTol);
  expectVecNear(c[0].point, Vec3(0, 0, 0.01), kTol);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-12);

  const Vec3 end(3e-3, 0, 9e-3);
  c = contacts(capsule(end, end + Vec3(0.04, 0, 0), 4e-3), sphere);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 4e-3 + 0.01 - std::sqrt(90.0) * 1e-3, kTol);
  expectVecNear(c[0].normal, end.normalized(), 1e-12);
  expectVecNear(c[0].point, 0.01 * end.normalized(), kTol);
}

// An eyelet: ring radius 3 mm, wire 0.6 mm, in the xy plane. A 1 mm jaw along x at y = 1 mm,
// z = 1.2 mm, from x = -1 mm on: the axis comes closest to the core circle where
// x^2 + y^2 = R^2, x = sqrt(8) mm, at distance z = 1.2 mm, so it overlaps by 1 - (1.2 - 0.6) =
// 0.4 mm. Only one of the two crossings is on the axis: the distance along it is not unimodal.
TEST(InstrumentCollision, CapsuleAgainstTorus) {
  Shape torus;
  torus.type = ShapeType::Torus;
  torus.ringRadius = 3e-3;
  torus.radius = 0.6e-3;
  const auto c = contacts(capsule(Vec3(-1e-3, 1e-3, 1.2e-3), Vec3(0.02, 1e-3, 1.2e-3), 1e-3), torus);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.4e-3, kTol);
  // The minimum is flat along the axis (second order): the point is located to sqrt(kTol).
  expectVecNear(c[0].axisPoint, Vec3(std::sqrt(8.0) * 1e-3, 1e-3, 1.2e-3), 1e-6);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-6);

  // The same jaw through the wire itself (a vertical axis on the core circle): the wire's centre
  // is inside the jaw's axis, 0.6 mm deeper than touching: 1.6 mm.
  const auto through = contacts(capsule(Vec3(3e-3, 0, -5e-3), Vec3(3e-3, 0, 5e-3), 1e-3), torus);
  ASSERT_EQ(through.size(), 1u);
  EXPECT_NEAR(through[0].depth, 1.6e-3, kTol);

  // Across the whole ring, long on one side and tilted so that the far crossing (x > 0) is the
  // deeper: two basins, the nearer one 0.4 mm shallower. The depth must be the deeper one's,
  // against a dense sampling of the axis (1e5 points: a parameter step of 0.46 um, a distance
  // error of order (0.46 um)^2 / 1 mm, far below the 1e-9 m tolerance).
  const Real slope = -0.4e-3 / (2 * std::sqrt(8.0) * 1e-3);
  const Vec3 a(-0.04, 1e-3, 1.2e-3 - slope * 0.04), b(6e-3, 1e-3, 1.2e-3 + slope * 6e-3);
  Real brute = 1;
  for (int k = 0; k <= 100000; ++k) brute = std::min(brute, torus.closest(a + k * 1e-5 * (b - a)).distance);
  const auto two = contacts(capsule(a, b, 1e-3), torus);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_NEAR(two[0].depth, 1e-3 - brute, 1e-9);
  EXPECT_GT(two[0].axisPoint.x(), 0);  // the deeper crossing

  // Through the hole's middle (x = y = 0) the axis stays 3 mm from the core: 2.4 mm of clearance.
  EXPECT_TRUE(contacts(capsule(Vec3(0, 0, -5e-3), Vec3(0, 0, 5e-3), 1e-3), torus).empty());
}

// A cylinder (radius 5 mm, 20 mm long, along z) and a capsule (radius 2.5 mm, along y).
TEST(InstrumentCollision, CapsuleAgainstCylinderAndCapsule) {
  Shape cylinder;
  cylinder.type = ShapeType::Cylinder;
  cylinder.radius = 5e-3;
  cylinder.halfLength = 0.01;
  // A 1.5 mm capsule along y at x = 6 mm, z = 2 mm: 1 mm from the side, 0.5 mm overlap.
  auto c = contacts(capsule(Vec3(6e-3, -0.02, 2e-3), Vec3(6e-3, 0.02, 2e-3), 1.5e-3), cylinder);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.5e-3, kTol);
  expectVecNear(c[0].normal, Vec3::UnitX(), 1e-6);
  expectVecNear(c[0].point, Vec3(5e-3, 0, 2e-3), 1e-6);

  // Crossed axes 3 mm apart, radii 1 and 2.5 mm: 0.5 mm overlap.
  const Shape other = capsule(Vec3(0, -0.02, 0), Vec3(0, 0.02, 0), 2.5e-3);
  c = contacts(capsule(Vec3(-0.02, 0.004, 3e-3), Vec3(0.02, 0.004, 3e-3), 1e-3), other);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.5e-3, 1e-15);
  expectVecNear(c[0].point, Vec3(0, 0.004, 2.5e-3), 1e-15);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-15);
}

std::shared_ptr<const TriangleMesh> oneTriangle() {
  // Counter-clockwise seen from +z: the outward normal is +z.
  return std::make_shared<TriangleMesh>(std::vector<Vec3>{Vec3(0, 0, 0), Vec3(0.02, 0, 0), Vec3(0, 0.02, 0)},
                                        std::vector<std::array<int, 3>>{{0, 1, 2}});
}

// One mesh triangle (legs 20 mm in the xy plane, normal +z), placed by a pose.
TEST(InstrumentCollision, CapsuleAgainstAMeshTriangle) {
  Shape mesh;
  mesh.type = ShapeType::Mesh;
  mesh.mesh = oneTriangle();
  mesh.pose.position = Vec3(0.1, 0, 0);
  // Flat over the face at 0.5 mm, radius 1 mm: 0.5 mm overlap straight down.
  auto c = contacts(capsule(Vec3(0.102, 0.004, 0.5e-3), Vec3(0.106, 0.008, 0.5e-3), 1e-3), mesh);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 0.5e-3, kTol);
  EXPECT_EQ(c[0].triangle, 0);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-9);

  // Vertical, its lower end 0.3 mm behind the face: that end is inside by 0.3 mm, so 1.3 mm.
  c = contacts(capsule(Vec3(0.105, 0.005, -0.3e-3), Vec3(0.105, 0.005, 9.7e-3), 1e-3), mesh);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 1.3e-3, kTol);
  expectVecNear(c[0].axisPoint, Vec3(0.105, 0.005, -0.3e-3), kTol);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-9);

  // Beside the hypotenuse, parallel to it, 1 mm out in the plane and 0.5 mm up: the closest point
  // is on the edge, sqrt(1 + 0.25) mm away; a 1.5 mm radius overlaps by 1.5 - 1.1180 mm.
  const Vec3 out = Vec3(1, 1, 0).normalized() * 1e-3;
  const Vec3 a = Vec3(0.1 + 0.005, 0.015, 0.5e-3) + out, b = Vec3(0.1 + 0.015, 0.005, 0.5e-3) + out;
  c = contacts(capsule(a, b, 1.5e-3), mesh);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 1.5e-3 - std::sqrt(1.25) * 1e-3, kTol);
  expectVecNear(c[0].normal, (out + Vec3(0, 0, 0.5e-3)).normalized(), 1e-9);
  EXPECT_NEAR(c[0].point.z(), 0, 1e-15);
  EXPECT_NEAR(c[0].point.x() - 0.1 + c[0].point.y(), 0.02, 1e-12);  // on the hypotenuse
}

// A closed 20 mm cube (12 outward triangles) and a capsule whose whole axis is 2 mm under its
// top face: inside, the overlap is the radius plus 2 mm.
TEST(InstrumentCollision, CapsuleInsideAClosedMesh) {
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 0.01 : -0.01, k & 2 ? 0.01 : -0.01, k & 4 ? 0.01 : -0.01);
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  Shape mesh;
  mesh.type = ShapeType::Mesh;
  mesh.mesh = std::make_shared<TriangleMesh>(v, t);
  const auto c = contacts(capsule(Vec3(-0.004, 0.001, 0.008), Vec3(0.005, -0.002, 0.008), 1e-3), mesh);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 3e-3, kTol);
  expectVecNear(c[0].normal, Vec3::UnitZ(), 1e-9);
  EXPECT_NEAR(c[0].point.z(), 0.01, 1e-15);
}

// The margin reports a capsule about to touch with a negative depth and no force; farther, or
// with no margin, nothing. Several capsules and shapes keep their indices.
TEST(InstrumentCollision, MarginIndicesAndTotalForce) {
  Shape sphere;
  sphere.radius = 0.01;
  Shape plane;
  plane.type = ShapeType::Plane;
  plane.pose.position = Vec3(0, 0, -0.05);
  const Shape near = capsule(Vec3(-0.01, 0, 0.0145), Vec3(0.01, 0, 0.0145), 4e-3);  // 0.5 mm gap
  const Shape deep = capsule(Vec3(-0.01, 0, -0.0495), Vec3(0.01, 0, -0.0495), 1e-3);  // 0.5 mm into the plane
  const Shape caps[] = {near, deep};
  const Shape shapes[] = {plane, sphere};
  auto c = instrumentObstacleContacts(caps, shapes, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].capsule, 1);
  EXPECT_EQ(c[0].shape, 0);
  EXPECT_NEAR(c[0].force, 1.0, 1e-9);  // 2000 N/m * 0.5 mm
  ObstacleContactSettings s;
  s.margin = 1e-3;
  s.stiffness = 400;
  c = instrumentObstacleContacts(caps, shapes, s);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].capsule, 0);
  EXPECT_EQ(c[0].shape, 1);
  EXPECT_NEAR(c[0].depth, -0.5e-3, kTol);
  EXPECT_EQ(c[0].force, 0);
  EXPECT_NEAR(totalObstacleForce(c), 400 * 0.5e-3, 1e-9);
}

// A needle driver pointing straight down with its tip 0.5 mm into a plane: each jaw's axis ends a
// jaw radius (1 mm) behind the tip, so both jaws overlap by 0.5 mm: 2 x 2000 N/m x 0.5 mm; the
// shaft is clear.
TEST(InstrumentCollision, DriverJawsPressedIntoAPlane) {
  InstrumentDef def;
  InstrumentPose pose;
  pose.tip = Vec3(0.01, -0.02, -0.5e-3);
  pose.orientation = Quat::FromTwoVectors(Vec3::UnitX(), -Vec3::UnitZ());
  const InstrumentShapes parts = instrumentShapes(def, pose, pose, 0);
  Shape plane;
  plane.type = ShapeType::Plane;
  const Shape shapes[] = {plane};
  const auto c = instrumentObstacleContacts(parts, shapes, {});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].capsule, 1);
  EXPECT_EQ(c[1].capsule, 2);
  for (const ObstacleContact& k : c) EXPECT_NEAR(k.depth, 0.5e-3, 1e-12);
  EXPECT_NEAR(totalObstacleForce(c), 2.0, 1e-9);
}

// The FRS dome mesh (a 90 mm hemispherical shell, 3 mm wall, outward-wound): a driver pointing
// at the centre with its tip 0.5 mm and 2 mm into the wall, at the pole and 30 degrees off it.
// A jaw's axis ends a jaw radius (1 mm) behind the tip: 0.5 mm out and 1 mm into the wall, so
// the overlaps are 0.5 mm and 2 mm (1 mm to the outer skin, 2 mm to the inner one). The facets
// lie inside the sphere by up to their 0.1 mm sagitta (assets/meshes/frs-dome/README.md).
TEST(InstrumentCollision, DriverPressedIntoTheDomeMesh) {
  std::string error;
  Shape dome;
  dome.type = ShapeType::Mesh;
  dome.mesh = loadTriangleMesh("assets/meshes/frs-dome/dome.obj", 1.0, error);
  ASSERT_TRUE(dome.mesh) << error;
  const Shape shapes[] = {dome};
  for (Real angle : {0.0, kPi / 6}) {
    const Vec3 outward(std::sin(angle), 0, std::cos(angle));
    for (Real into : {0.5e-3, 2e-3}) {
      InstrumentPose pose;
      pose.tip = (0.09 - into) * outward;
      pose.orientation = Quat::FromTwoVectors(Vec3::UnitX(), -outward);
      const auto c = instrumentObstacleContacts(instrumentShapes(InstrumentDef{}, pose, pose, 0), shapes, {});
      ASSERT_EQ(c.size(), 2u) << angle << " " << into;
      for (const ObstacleContact& k : c) {
        EXPECT_NEAR(k.depth, into, 0.1e-3) << angle << " " << into;
        EXPECT_GT(k.normal.dot(outward), 0.99);
      }
      EXPECT_NEAR(totalObstacleForce(c), 2 * 2000 * into, 2 * 2000 * 0.1e-3);
    }
  }
}

// A 1 mm capsule right through the dome's 3 mm wall along its normal, 30 degrees off the pole,
// from 1 mm inside the cavity to 5 mm above the skin: its deepest axis point is mid-wall, 1.5 mm
// from both surfaces, so the overlap is 2.5 mm (facets within their 0.1 mm sagitta).
TEST(InstrumentCollision, CapsuleThroughTheDomeWall) {
  std::string error;
  Shape dome;
  dome.type = ShapeType::Mesh;
  dome.mesh = loadTriangleMesh("assets/meshes/frs-dome/dome.obj", 1.0, error);
  ASSERT_TRUE(dome.mesh) << error;
  const Vec3 n(std::sin(kPi / 6), 0, std::cos(kPi / 6));
  const auto c = contacts(capsule(0.086 * n, 0.095 * n, 1e-3), dome);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].depth, 2.5e-3, 0.1e-3);
  EXPECT_NEAR(c[0].axisPoint.dot(n), 0.0885, 0.1e-3);
}

}  // namespace
}  // namespace engine
