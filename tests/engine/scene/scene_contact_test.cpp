// Obstacles, contact settings and initial thread shapes in scene files.

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/collision/triangle_mesh.h"
#include "engine/scene/scene.h"
#include "tests/engine/scene/scene_test_support.h"
#include "engine/thread/initial_shape.h"

// Tests run in the project root (suturesim_test), so paths are relative to it.

namespace engine {
namespace {

const std::string kGood = "tests/engine/scene/good/";
const std::string kBad = test::kBadScenes;
const std::string kObstacles = kGood + "obstacles.yaml";

using test::allErrors;
using test::BadScene;

using test::loadOk;

void expectNear(const Vec3& actual, const Vec3& expected, Real tolerance = 1e-12) {
  EXPECT_LT((actual - expected).norm(), tolerance) << actual.transpose() << " vs " << expected.transpose();
}

void expectRotation(const Mat3& r) {
  EXPECT_LT((r.transpose() * r - Mat3::Identity()).norm(), 1e-12);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(scene_obstacles, EveryTypeReachesItsShape) {
  const Scene s = loadOk(kObstacles);
  ASSERT_EQ(s.shapes.size(), 6u);
  for (const Shape& shape : s.shapes) expectRotation(shape.pose.rotation);

  const Shape& sphere = s.shapes[0];
  EXPECT_EQ(sphere.type, ShapeType::Sphere);
  EXPECT_EQ(sphere.pose.position, Vec3(0, 0, -0.01));
  EXPECT_EQ(sphere.pose.rotation, Mat3::Identity());
  EXPECT_DOUBLE_EQ(sphere.radius, 0.004);
  EXPECT_DOUBLE_EQ(sphere.friction, 0);

  const Shape& capsule = s.shapes[1];
  EXPECT_EQ(capsule.type, ShapeType::Capsule);
  expectNear(capsule.pose.rotation * Vec3::UnitZ(), Vec3::UnitX());
  EXPECT_DOUBLE_EQ(capsule.radius, 0.002);
  EXPECT_DOUBLE_EQ(capsule.halfLength, 0.01);
  EXPECT_DOUBLE_EQ(capsule.friction, 0.4);

  const Shape& cylinder = s.shapes[2];
  EXPECT_EQ(cylinder.type, ShapeType::Cylinder);
  EXPECT_EQ(cylinder.pose.position, Vec3(0, 0.03, 0));
  expectNear(cylinder.pose.rotation * Vec3::UnitZ(), Vec3::UnitY());
  // The pose maps the cylinder's local axis end to the world.
  expectNear(cylinder.pose.toWorld(Vec3(0, 0, 0.02)), Vec3(0, 0.05, 0));
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.005);
  EXPECT_DOUBLE_EQ(cylinder.halfLength, 0.02);
  EXPECT_DOUBLE_EQ(cylinder.friction, 0.3);

  const Shape& plane = s.shapes[3];
  EXPECT_EQ(plane.type, ShapeType::Plane);
  expectNear(plane.pose.rotation * Vec3::UnitZ(), Vec3::UnitZ());  // the axis is normalised
  EXPECT_EQ(plane.pose.position, Vec3(0, 0, -0.05));

  const Shape& torus = s.shapes[4];
  EXPECT_EQ(torus.type, ShapeType::Torus);
  expectNear(torus.pose.rotation * Vec3::UnitZ(), -Vec3::UnitY());
  EXPECT_DOUBLE_EQ(torus.radius, 0.001);
  EXPECT_DOUBLE_EQ(torus.ringRadius, 0.01);

  const Shape& mesh = s.shapes[5];
  EXPECT_EQ(mesh.type, ShapeType::Mesh);
  EXPECT_DOUBLE_EQ(mesh.friction, 0.2);
  EXPECT_EQ(mesh.pose.position, Vec3(0, 0, 0.02));
  // twist 90 degrees about the (default) z axis.
  expectNear(mesh.pose.rotation * Vec3::UnitX(), Vec3::UnitY());
  expectNear(mesh.pose.rotation * Vec3::UnitZ(), Vec3::UnitZ());
  ASSERT_TRUE(mesh.mesh);
  EXPECT_EQ(mesh.mesh->triangles().size(), 4u);
  EXPECT_EQ(mesh.mesh->vertices().size(), 4u);
  // scale 0.001: the file's millimetres in metres.
  Real extent = 0;
  for (const Vec3& v : mesh.mesh->vertices()) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  EXPECT_NEAR(extent, 0.01, 1e-15);
}

TEST(scene_obstacles, AxisOppositeToZIsAProperRotation) {
  const Scene s = loadOk(kObstacles, {"obstacles.3.axis=[0, 0, -3]"});
  expectRotation(s.shapes[3].pose.rotation);
  expectNear(s.shapes[3].pose.rotation * Vec3::UnitZ(), -Vec3::UnitZ());
}

TEST(scene_obstacles, AxisAndTwistCompose) {
  // R = align(z, axis) * Rz(twist): local x turns by the twist first, then follows the axis.
  const Scene s = loadOk(kObstacles, {"obstacles.2.twist=90"});
  const Mat3& r = s.shapes[2].pose.rotation;
  expectNear(r * Vec3::UnitZ(), Vec3::UnitY());
  // align(z, y) is a quarter turn about -x: it keeps x, takes z to y and y to -z.
  expectNear(r * Vec3::UnitY(), -Vec3::UnitX());
}

TEST(scene_contact, EveryKeyReachesTheSettings) {
  const Scene s = loadOk(kObstacles);
  const ContactSettings& c = s.world.contact;
  EXPECT_TRUE(c.enabled);
  EXPECT_FALSE(c.selfContact);
  EXPECT_TRUE(c.polyline);
  EXPECT_DOUBLE_EQ(c.tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(c.margin, 2e-4);
  EXPECT_DOUBLE_EQ(c.threadFriction, 0.25);
  EXPECT_DOUBLE_EQ(c.stabilization, 0.5);
}

TEST(scene_contact, DefaultsWithoutAContactMap) {
  const Scene s = loadOk("assets/scenes/torsion.yaml");
  const ContactSettings defaults;
  EXPECT_EQ(s.world.contact.enabled, defaults.enabled);
  EXPECT_EQ(s.world.contact.threadFriction, defaults.threadFriction);
  EXPECT_TRUE(s.shapes.empty());
}

TEST(scene_thread_shape, HelixCentrelineIsAsLongAsTheThread) {
  const Scene s = loadOk(kGood + "thread_shapes.yaml");
  ASSERT_EQ(s.threads.size(), 3u);
  const ThreadDef& t = s.threads[1];
  ASSERT_GE(t.centerline.size(), 2u);
  EXPECT_NEAR(polylineLength(t.centerline) / t.length, 1.0, 1e-9);
  expectNear(t.centerline.front(), Vec3(0.01, 0, 0));
  // Radius 0.004 around the x axis, rising 0.0015 per turn along it.
  Vec3 lo = t.centerline.front(), hi = lo;
  for (const Vec3& p : t.centerline) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(hi.y() - lo.y(), 0.008, 1e-5);
  EXPECT_NEAR(hi.z() - lo.z(), 0.008, 1e-5);
  const Real turns = 0.12 / std::hypot(2 * kPi * 0.004, 0.0015);
  EXPECT_NEAR(t.centerline.back().x() - 0.01, turns * 0.0015, 1e-5);
  // The scene of obstacles.yaml has one as well.
  const ThreadDef u = loadOk(kObstacles).threads.at(0);
  EXPECT_NEAR(polylineLength(u.centerline) / u.length, 1.0, 1e-9);
}

TEST(scene_thread_shape, KnotKeepsItsClearance) {
  const Scene s = loadOk(kGood + "knots.yaml");
  ASSERT_EQ(s.threads.size(), 2u);
  const ThreadDef& t = s.threads[0];
  ASSERT_FALSE(t.centerline.empty());
  EXPECT_GE(polylineLength(t.centerline), t.length * (1 - 1e-9));
  EXPECT_GE(polylineSelfDistance(t.centerline, 0.5 * 0.012), 0.001);
  // Tails along -z and +z around the centre.
  EXPECT_LT(t.centerline.front().z(), 0.05 - 0.01);
  EXPECT_GT(t.centerline.back().z(), 0.05 + 0.01);
  // Without a clearance: three collision diameters.
  const ThreadDef& d = s.threads[1];
  ASSERT_FALSE(d.centerline.empty());
  EXPECT_GE(polylineSelfDistance(d.centerline, 0.5 * 0.012), 3 * d.material.collisionDiameter);
}

TEST(scene_thread_shape, StraightAndPoints) {
  const Scene s = loadOk(kGood + "thread_shapes.yaml");
  ASSERT_EQ(s.threads.size(), 3u);
  const ThreadDef& straight = s.threads[0];
  EXPECT_TRUE(straight.centerline.empty());
  EXPECT_EQ(straight.start, Vec3(0, 0, 0.01));
  EXPECT_EQ(straight.direction, Vec3(0, 1, 0));
  const ThreadDef& points = s.threads[2];
  const std::vector<Vec3> expected = {Vec3(0, 0, 0.05), Vec3(0.01, 0, 0.05), Vec3(0.01, 0.01, 0.05),
                                      Vec3(0.01, 0.01, 0.06)};
  EXPECT_EQ(points.centerline, expected);
  // Scenes without a shape keep the straight start/direction definition.
  EXPECT_TRUE(loadOk("assets/scenes/torsion.yaml").threads[0].centerline.empty());
}

TEST(scene_overrides, ReachObstaclesAndContact) {
  const Scene s = loadOk(
      kObstacles, {"obstacles.2.friction=0.1", "obstacles.0.friction=0.05", "contact.thread_friction=0.2",
                   "contact.tolerance=2.0e-5", "thread.shape.radius=0.002"});
  EXPECT_DOUBLE_EQ(s.shapes[2].friction, 0.1);   // replaced
  EXPECT_DOUBLE_EQ(s.shapes[0].friction, 0.05);  // added
  EXPECT_DOUBLE_EQ(s.world.contact.threadFriction, 0.2);
  EXPECT_DOUBLE_EQ(s.world.contact.tolerance, 2e-5);
  EXPECT_DOUBLE_EQ(s.world.contact.margin, 2e-4);
  // The helix (about z) is 2 radius wide.
  const ThreadDef& t = s.threads[0];
  Vec3 lo = t.centerline.front(), hi = lo;
  for (const Vec3& p : t.centerline) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 0.004, 1e-5);
  EXPECT_NEAR(hi.y() - lo.y(), 0.004, 1e-5);
}

TEST(scene_overrides, CreateAMissingMapOnTheWay) {
  const Scene s = loadOk("assets/scenes/torsion.yaml", {"contact.tolerance=1.0e-5", "contact.enabled=false"});
  EXPECT_DOUBLE_EQ(s.world.contact.tolerance, 1e-5);
  EXPECT_FALSE(s.world.contact.enabled);
  const Scene o = loadOk("assets/scenes/torsion.yaml", {"obstacles=[{type: plane, friction: 0.5}]"});
  ASSERT_EQ(o.shapes.size(), 1u);
  EXPECT_DOUBLE_EQ(o.shapes[0].friction, 0.5);
}

struct OverrideProblem {
  std::vector<std::string> overrides;
  std::string file;
  int line;
  int column;
  std::string fragment;
};

void PrintTo(const OverrideProblem& p, std::ostream* os) { *os << "--set " << p.overrides.back(); }

class scene_override_problem : public testing::TestWithParam<OverrideProblem> {};

TEST_P(scene_override_problem, IsReportedWhereItWasSet) {
  const OverrideProblem& p = GetParam();
  const SceneLoad load = loadScene(p.file, p.overrides);
  test::expectSingleError(load, p.file, p.line, p.column, p.fragment);
  if (!load.errors.empty()) {
    EXPECT_NE(load.errors[0].message.find("(set by --set " + p.overrides.back() + ")"), std::string::npos)
        << load.errors[0].str();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Overrides, scene_override_problem,
    testing::Values(
        OverrideProblem{{"obstacles.2.radius=-1"}, kObstacles, 24, 5, "obstacles[2].radius must be positive"},
        OverrideProblem{{"obstacles.5.mesh=missing.obj"}, kObstacles, 36, 5, "no such file"},
        OverrideProblem{{"obstacles.0={type: torus, radius: 0.01, ring_radius: 0.005}"},
                        kObstacles,
                        12,
                        5,
                        "ring_radius must be greater than the tube radius"},
        OverrideProblem{{"obstacles.1.type=cone"}, kObstacles, 15, 5, "unknown obstacles[1].type 'cone'"},
        OverrideProblem{
            {"contact.margin=-1"}, "assets/scenes/torsion.yaml", 8, 1, "contact.margin must not be negative"},
        // torsion.yaml gives start and direction.
        OverrideProblem{{"thread.shape={type: helix, radius: 0.003, pitch: 0.002}"},
                        "assets/scenes/torsion.yaml",
                        15,
                        3,
                        "thread.shape cannot be given together with thread.start and thread.direction"}));

class scene_bad_shapes : public testing::TestWithParam<BadScene> {};

TEST_P(scene_bad_shapes, IsReportedAtTheOffendingNode) { test::expectReportedAt(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Files, scene_bad_shapes,
    testing::Values(
        BadScene{kBad + "unknown_obstacle_type.yaml", 4, 11,
                 "unknown obstacles[0].type 'cube'; expected sphere"},
        BadScene{kBad + "sphere_without_radius.yaml", 4, 5, "missing required key 'radius' in obstacles[0]"},
        BadScene{kBad + "negative_friction.yaml", 6, 45, "obstacles[1].friction must not be negative"},
        BadScene{kBad + "torus_ring_too_small.yaml", 5, 18,
                 "ring_radius must be greater than the tube radius"},
        BadScene{kBad + "key_not_for_type.yaml", 7, 5, "key 'ring_radius' does not apply to type 'sphere'"},
        BadScene{kBad + "missing_mesh.yaml", 6, 5, "obstacles[0].mesh: no such file"},
        BadScene{kBad + "mesh_without_triangles.yaml", 4, 19, "no_triangles.obj"},
        BadScene{kBad + "start_with_shape.yaml", 7, 10,
                 "thread.shape cannot be given together with thread.start:"},
        BadScene{kBad + "unknown_shape_type.yaml", 7, 13, "unknown threads[0].shape.type 'spiral'"},
        BadScene{kBad + "one_point.yaml", 6, 34, "thread.shape.points needs at least 2 points"},
        BadScene{kBad + "short_points.yaml", 9, 13, "shorter than the thread"},
        BadScene{kBad + "knot_too_short.yaml", 8, 5, "too short for an overhand knot"}));

TEST(scene_bad_shapes, EveryBadContactValueIsReported) {
  const SceneLoad load = loadScene(kBad + "bad_contact.yaml");
  EXPECT_FALSE(load.scene);
  const std::vector<std::pair<int, int>> expected = {{5, 12}, {6, 14}, {8, 20}, {9, 18}};
  const std::vector<std::string> fragments = {
      "contact.enabled must be true or false", "contact.tolerance must not be negative",
      "contact.thread_friction must not be negative", "contact.stabilization must be in [0, 1]"};
  ASSERT_EQ(load.errors.size(), expected.size()) << allErrors(load);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(load.errors[i].line, expected[i].first) << load.errors[i].str();
    EXPECT_EQ(load.errors[i].column, expected[i].second) << load.errors[i].str();
    EXPECT_NE(load.errors[i].message.find(fragments[i]), std::string::npos) << load.errors[i].str();
  }
}

}  // namespace
}  // namespace engine
