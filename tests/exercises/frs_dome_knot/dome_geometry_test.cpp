#include "exercises/frs_dome_knot/dome_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "engine/collision/triangle_mesh.h"
#include "exercises/frs_dome_knot/dome_files.h"
#include "exercises/frs_dome_knot/dome_mesh.h"
#include "tests/exercises/test_support.h"

namespace exercises {
namespace {

using engine::kPi;
using engine::Vec3;

const std::string kGeometry = "assets/meshes/frs-dome/geometry.yaml";
const std::string kMeshDir = "assets/meshes/frs-dome/";

DomeGeometry loadShipped() {
  const DomeGeometryLoad load = loadDomeGeometry(kGeometry);
  EXPECT_TRUE(load.errors.empty()) << test::allErrors(load.errors);
  return load.geometry.value_or(DomeGeometry{});
}

// Signed volume enclosed by a closed mesh wound counter-clockwise from outside.
double volume(const MeshData& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}

// Every directed edge once, and its reverse once: closed and consistently wound.
void expectClosed(const MeshData& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) ++edges[{t[i], t[(i + 1) % 3]}];
  for (const auto& [e, count] : edges) {
    ASSERT_EQ(count, 1) << e.first << "-" << e.second;
    ASSERT_EQ(edges.count({e.second, e.first}), 1u) << "open edge " << e.first << "-" << e.second;
  }
}

TEST(DomeGeometry, ShippedFileHasTheFrsDiameter) {
  const DomeGeometry g = loadShipped();
  // frs_dome_diameter (frsurgery.org): 180 mm.
  EXPECT_DOUBLE_EQ(g.dome.outerDiameter, 0.180);
  ASSERT_EQ(g.eyelets.size(), 4u);
  ASSERT_NE(g.findEyelet("top-left"), nullptr);
  EXPECT_EQ(g.findEyelet("nope"), nullptr);
  EXPECT_EQ(g.eyeletNamesText(), "top-left, top-right, front-left or front-right");
}

TEST(DomeGeometry, DomeMeshIsAClosedShellOfTheRightSize) {
  const DomeGeometry g = loadShipped();
  const MeshData m = domeMesh(g.dome);
  expectClosed(m);
  const double R = g.dome.outerRadius(), r = g.dome.innerRadius(), rb = 0.5 * g.dome.baseDiameter;
  const double expected = 2.0 / 3 * kPi * (R * R * R - r * r * r) + kPi * rb * rb * g.dome.baseThickness;
  // Inscribed polyhedra lose a little volume (3.75 degree facets: below 0.5%).
  EXPECT_NEAR(volume(m), expected, 5e-3 * expected);
  EXPECT_LT(volume(m), expected);
  double top = -1, bottom = 1;
  for (const Vec3& v : m.vertices) {
    top = std::max(top, v.z());
    bottom = std::min(bottom, v.z());
    const bool onShell = std::abs(v.norm() - R) < 1e-12 || std::abs(v.norm() - r) < 1e-12;
    EXPECT_TRUE(v.z() <= 0 || onShell) << v.transpose();
  }
  EXPECT_DOUBLE_EQ(top, R);
  EXPECT_DOUBLE_EQ(bottom, -g.dome.baseThickness);
}

TEST(DomeGeometry, EyeletsAreRingsStandingOnTheDome) {
  const DomeGeometry g = loadShipped();
  for (const EyeletDef& e : g.eyelets) {
    const MeshData m = eyeletMesh(g, e);
    expectClosed(m);
    const double torus = 2 * kPi * kPi * e.ringRadius * e.tubeRadius * e.tubeRadius;
    EXPECT_NEAR(volume(m), torus, 0.04 * torus) << e.name;
    const EyeletPose p = g.pose(e);
    EXPECT_NEAR(p.surfacePoint.norm(), g.dome.outerRadius(), 1e-15);
    EXPECT_NEAR(p.axis.dot(p.normal), 0, 1e-15);
    // Clear of the dome surface, and the hole is open along the axis.
    for (const Vec3& v : m.vertices) EXPECT_GT(v.norm(), g.dome.outerRadius()) << e.name;
    EXPECT_GT(p.center.norm() - g.dome.outerRadius(), 0);
  }
  // The top pair faces each other along x: the axis is close to the line between them.
  const EyeletPose a = g.pose(*g.findEyelet("top-left")), b = g.pose(*g.findEyelet("top-right"));
  EXPECT_GT(std::abs((b.center - a.center).normalized().dot(a.axis)), 0.99);
  EXPECT_NEAR((b.center - a.center).norm(), 0.0225, 5e-4);
}

// Parses "v" lines into numbers and keeps the other lines as text.
struct ObjLines {
  std::vector<Vec3> vertices;
  std::vector<std::string> other;
};
ObjLines parseObj(const std::string& text) {
  ObjLines o;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) {
      std::istringstream l(line.substr(2));
      Vec3 v;
      l >> v.x() >> v.y() >> v.z();
      o.vertices.push_back(v);
    } else {
      o.other.push_back(line);
    }
  }
  return o;
}

// The committed meshes are the generator's output for the committed geometry file (up to the
// last printed digit, which another libm may round differently).
TEST(DomeGeometry, CommittedMeshesAreUpToDate) {
  const DomeGeometry g = loadShipped();
  const auto files = domeMeshFiles(g, "geometry.yaml");
  ASSERT_EQ(files.size(), 1 + g.eyelets.size());
  for (const auto& [name, text] : files) {
    const std::string committed = test::readText(kMeshDir + name);
    ASSERT_FALSE(committed.empty()) << name << " is missing: cmake --build build --target frs_dome_meshes";
    const ObjLines want = parseObj(text), have = parseObj(committed);
    EXPECT_EQ(have.other, want.other) << name << " is stale: cmake --build build --target frs_dome_meshes";
    ASSERT_EQ(have.vertices.size(), want.vertices.size()) << name;
    for (std::size_t i = 0; i < want.vertices.size(); ++i)
      ASSERT_LT((have.vertices[i] - want.vertices[i]).cwiseAbs().maxCoeff(), 2e-7) << name << " vertex " << i;
  }
}

// The engine's assimp loader reads them.
TEST(DomeGeometry, EngineLoadsTheMeshes) {
  const DomeGeometry g = loadShipped();
  std::string error;
  const auto dome = engine::loadTriangleMesh(kMeshDir + kDomeMeshFile, 1.0, error);
  ASSERT_TRUE(dome) << error;
  EXPECT_EQ(dome->triangles().size(), domeMesh(g.dome).triangles.size());
  EXPECT_NEAR(dome->bounds().hi.z(), 0.090, 1e-7);
  EXPECT_NEAR(dome->bounds().lo.x(), -0.120, 1e-7);
  for (const EyeletDef& e : g.eyelets) {
    const auto ring = engine::loadTriangleMesh(kMeshDir + eyeletMeshFile(e), 1.0, error);
    ASSERT_TRUE(ring) << error;
    EXPECT_EQ(ring->vertices().size(), static_cast<std::size_t>(e.segments * e.sides));
  }
}

TEST(DomeGeometryErrors, ReportedAtTheirPlace) {
  const test::TempDir dir;
  const std::string dome =
      "dome:\n  outer_diameter: 0.18\n  wall_thickness: 0.003\n  base_diameter: 0.24\n  base_thickness: 0.006\n"
      "  segments: 32\n  rings: 8\n";
  const auto check = [&](const std::string& eyelets, int line, int column, const std::string& fragment) {
    const std::string file = dir.write("g.yaml", dome + eyelets);
    const DomeGeometryLoad load = loadDomeGeometry(file);
    EXPECT_FALSE(load.geometry);
    test::expectSingleError(load.errors, file, line, column, fragment);
  };
  const std::string ring = "    height: 0.004\n    ring_radius: 0.003\n    tube_radius: 0.0006\n";
  check("eyelets:\n  - name: a\n    offset: [0, 0]\n" + ring + "  - name: a\n    offset: [0.01, 0]\n" + ring, 14, 11,
        "duplicate eyelet name 'a'");
  check("eyelets:\n  - name: a\n    offset: [0, 0]\n    height: 0.004\n    ring_radius: 0.003\n    tube_radius: 0.003\n",
        13, 18, "tube_radius must be less than ring_radius");
  check("eyelets:\n  - name: a\n    offset: [0, 0]\n    height: 0.002\n    ring_radius: 0.003\n    tube_radius: 0.0006\n",
        11, 13, "height must be at least ring_radius + tube_radius");
  check("eyelets:\n  - name: a\n    offset: [0.09, 0]\n" + ring, 10, 13, "eyelets must be within");
  check("eyelets:\n  - name: a\n    offset: 0.01\n" + ring, 10, 13, "offset must be a list of 2 numbers");
  {
    // A misspelt key is unknown, and the key it should have been is missing.
    const std::string file = dir.write("typo.yaml", dome + "eyelets:\n  - name: a\n    ofset: [0, 0]\n" + ring);
    const DomeGeometryLoad load = loadDomeGeometry(file);
    ASSERT_EQ(load.errors.size(), 2u) << test::allErrors(load.errors);
    EXPECT_EQ(load.errors[0].str(), file + ":10:5: unknown key 'ofset' in eyelets[0] (did you mean 'offset'?); expected "
                                           "name, offset, height, ring_radius, tube_radius, segments or sides");
    EXPECT_EQ(load.errors[1].str(), file + ":9:5: missing required key 'offset' in eyelets[0]");
  }
  check("eyelets:\n  - name: a\n" + ring, 9, 5, "missing required key 'offset' in eyelets[0]");

  const std::string bad = dir.write("d.yaml", "dome:\n  outer_diameter: 0.18\n  wall_thickness: 0.1\n  base_diameter: 0.24\n"
                                              "  base_thickness: 0.006\n  segments: 32\n  rings: 8\neyelets: []\n");
  test::expectSingleError(loadDomeGeometry(bad).errors, bad, 3, 19, "wall_thickness must be less than the outer radius");
}

}  // namespace
}  // namespace exercises
