// Thread-mesh contacts through one ContactDetector over several steps: the detector keeps a mesh's
// triangles in world space while its shape keeps its pose, and must see the shape where it is now.
#include <gtest/gtest.h>

#include <memory>

#include "engine/collision/contact.h"
#include "engine/collision/triangle_mesh.h"
#include "tests/engine/solver/thread_fixtures.h"

namespace engine {
namespace {

// A 2 cm square of two triangles in the z = 0 plane of its frame, under a straight thread 0.1 mm
// above it (less than the thread's 0.125 mm radius: an overlap of 25 um).
TEST(MeshContact, TheDetectorFollowsAMovedMesh) {
  ThreadDef d;
  d.material = test::vicryl30();
  d.length = 0.01;
  d.segments = 10;
  d.start = Vec3(-0.005, 0, 1e-4);
  const std::vector<Thread> threads{Thread(d)};
  const std::vector<std::vector<Vec3>> still{std::vector<Vec3>(threads[0].nodeCount(), Vec3::Zero())};
  Shape square;
  square.type = ShapeType::Mesh;
  square.mesh = std::make_shared<const TriangleMesh>(
      std::vector<Vec3>{{-0.01, -0.01, 0}, {0.01, -0.01, 0}, {0.01, 0.01, 0}, {-0.01, 0.01, 0}},
      std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}});
  ContactSettings settings;
  ContactDetector detector;
  std::vector<Contact> contacts;
  auto deepest = [&] {
    Real gap = 1;
    for (const Contact& c : contacts) gap = std::min(gap, c.gap);
    return gap;
  };

  detector.detect(threads, still, {square}, settings, 1e-3, 1e-3, contacts);
  ASSERT_FALSE(contacts.empty());
  EXPECT_NEAR(deepest(), 1e-4 - 0.125e-3 - settings.tolerance, 1e-12);

  // Lowered 0.1 mm: 75 um clear, still within the contact margin (the thread's radius).
  square.pose.position = Vec3(0, 0, -1e-4);
  detector.detect(threads, still, {square}, settings, 1e-3, 1e-3, contacts);
  ASSERT_FALSE(contacts.empty());
  EXPECT_NEAR(deepest(), 2e-4 - 0.125e-3 - settings.tolerance, 1e-12);

  // Turned on end about y, the square stands across the thread: the contact is on its face x = 0.
  square.pose.position = Vec3::Zero();
  square.pose.rotation = Eigen::AngleAxis<Real>(0.5 * kPi, Vec3::UnitY()).toRotationMatrix();
  detector.detect(threads, still, {square}, settings, 1e-3, 1e-3, contacts);
  ASSERT_FALSE(contacts.empty());
  for (const Contact& c : contacts) EXPECT_NEAR(std::abs(c.pointB.x()), 0, 1e-12);

  // Moved 1 cm away: nothing.
  square.pose.position = Vec3(0, 0, 0.01);
  square.pose.rotation = Mat3::Identity();
  detector.detect(threads, still, {square}, settings, 1e-3, 1e-3, contacts);
  EXPECT_TRUE(contacts.empty());
}

}  // namespace
}  // namespace engine
