#include "exercises/frs_dome_knot/dome_mesh.h"

#include <cmath>
#include <cstdio>

namespace exercises {
namespace {

using engine::kPi;
using engine::Real;
using engine::Vec3;

// A hemisphere of radius r from the pole (z = r) to the equator (z = 0): the pole vertex, then
// `rings` rings of `segments` vertices. Returns the index of the first equator vertex.
int addHemisphere(MeshData& m, Real r, int segments, int rings, bool outward) {
  const int pole = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, r);
  for (int k = 1; k <= rings; ++k) {
    const Real theta = 0.5 * kPi * k / rings;
    // The equator exactly at z = 0, so that the rim and the base plate meet it.
    const Real z = k == rings ? 0 : r * std::cos(theta), s = k == rings ? r : r * std::sin(theta);
    for (int j = 0; j < segments; ++j) {
      const Real phi = 2 * kPi * j / segments;
      m.vertices.emplace_back(s * std::cos(phi), s * std::sin(phi), z);
    }
  }
  const auto at = [&](int k, int j) { return pole + 1 + (k - 1) * segments + (j % segments); };
  const auto add = [&](int a, int b, int c) {
    m.triangles.push_back(outward ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
  };
  for (int j = 0; j < segments; ++j) add(pole, at(1, j), at(1, j + 1));
  for (int k = 1; k < rings; ++k)
    for (int j = 0; j < segments; ++j) {
      add(at(k, j), at(k + 1, j), at(k + 1, j + 1));
      add(at(k, j), at(k + 1, j + 1), at(k, j + 1));
    }
  return at(rings, 0);
}

}  // namespace

MeshData domeMesh(const DomeDef& d) {
  MeshData m;
  const int n = d.segments;
  const int outer = addHemisphere(m, d.outerRadius(), n, d.rings, true);
  const int inner = addHemisphere(m, d.innerRadius(), n, d.rings, false);
  // Rim: the annulus between the two equators, facing down.
  for (int j = 0; j < n; ++j) {
    const int o0 = outer + j, o1 = outer + (j + 1) % n, i0 = inner + j, i1 = inner + (j + 1) % n;
    m.triangles.push_back({o0, i1, o1});
    m.triangles.push_back({o0, i0, i1});
  }
  // Base plate: a closed cylinder.
  const Real rb = 0.5 * d.baseDiameter;
  const int top = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, 0);
  m.vertices.emplace_back(0, 0, -d.baseThickness);
  const int ring = top + 2;
  for (int j = 0; j < n; ++j) {
    const Real phi = 2 * kPi * j / n;
    m.vertices.emplace_back(rb * std::cos(phi), rb * std::sin(phi), 0);
    m.vertices.emplace_back(rb * std::cos(phi), rb * std::sin(phi), -d.baseThickness);
  }
  for (int j = 0; j < n; ++j) {
    const int t0 = ring + 2 * j, b0 = t0 + 1, t1 = ring + 2 * ((j + 1) % n), b1 = t1 + 1;
    m.triangles.push_back({top, t0, t1});
    m.triangles.push_back({top + 1, b1, b0});
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
  }
  return m;
}

MeshData eyeletMesh(const DomeGeometry& g, const EyeletDef& e) {
  const EyeletPose p = g.pose(e);
  // The ring's plane holds the dome normal and the tangent normal to the axis.
  const Vec3 u = p.normal, v = p.axis.cross(p.normal);
  MeshData m;
  for (int i = 0; i < e.segments; ++i) {
    const Real a = 2 * kPi * i / e.segments;
    const Vec3 radial = std::cos(a) * u + std::sin(a) * v;
    for (int j = 0; j < e.sides; ++j) {
      const Real b = 2 * kPi * j / e.sides;
      m.vertices.push_back(p.center + (e.ringRadius + e.tubeRadius * std::cos(b)) * radial +
                           e.tubeRadius * std::sin(b) * p.axis);
    }
  }
  const auto at = [&](int i, int j) { return (i % e.segments) * e.sides + (j % e.sides); };
  for (int i = 0; i < e.segments; ++i)
    for (int j = 0; j < e.sides; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

std::string objText(const MeshData& mesh, const std::vector<std::string>& comments) {
  std::string s;
  for (const std::string& c : comments) s += "# " + c + "\n";
  char buf[128];
  for (const Vec3& v : mesh.vertices) {
    // "-0.0000000" and "0.0000000" differ as text: print a clean zero.
    const auto clean = [](Real x) { return std::abs(x) < 5e-8 ? 0.0 : x; };
    std::snprintf(buf, sizeof buf, "v %.7f %.7f %.7f\n", clean(v.x()), clean(v.y()), clean(v.z()));
    s += buf;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(buf, sizeof buf, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    s += buf;
  }
  return s;
}

std::string eyeletMeshFile(const EyeletDef& e) { return "eyelet-" + e.name + ".obj"; }

}  // namespace exercises
