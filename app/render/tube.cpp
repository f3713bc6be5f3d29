#include "app/render/tube.h"

#include <algorithm>
#include <cmath>

#include "engine/thread/beam_element.h"

namespace app {
namespace {

using engine::Vec3;

// A unit vector perpendicular to t.
Vec3 anyPerpendicular(const Vec3& t) {
  const Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(a).normalized();
}

void put(float* out, const Vec3& v) {
  out[0] = static_cast<float>(v.x());
  out[1] = static_cast<float>(v.y());
  out[2] = static_cast<float>(v.z());
}

TubeVertex vertex(const Vec3& centre, const Vec3& normal, const Rgb& color, double radius) {
  TubeVertex v{};
  put(v.centre, centre);
  put(v.normal, normal);
  v.color[0] = color[0];
  v.color[1] = color[1];
  v.color[2] = color[2];
  v.radius = static_cast<float>(radius);
  return v;
}

}  // namespace

double sampleTension(const ThreadView& thread, int segment, double u) {
  const int m = thread.segmentCount();
  const double mid = thread.tension[segment];
  if (u < 0.5) {
    const double end = segment > 0 ? 0.5 * (mid + thread.tension[segment - 1]) : mid;
    return end + (mid - end) * (u / 0.5);
  }
  const double end = segment + 1 < m ? 0.5 * (mid + thread.tension[segment + 1]) : mid;
  return mid + (end - mid) * ((u - 0.5) / 0.5);
}

void appendTube(const ThreadView& thread, const ColorCues& cues, const TubeSettings& settings,
                std::vector<TubeVertex>& vertices, std::vector<std::uint32_t>& indices) {
  const int m = thread.segmentCount();
  if (m == 0) return;
  const int samples = std::max(1, settings.samplesPerSegment);
  const int sides = std::max(3, settings.sides);
  const Rgb& own = cues.threadColor(thread.material);
  TensionCue cue = cues.tension;
  cue.enabled = cue.enabled && settings.tensionCue;

  // Centreline samples with their tangents and colours.
  struct Sample {
    Vec3 p, t;
    Rgb c;
  };
  std::vector<Sample> line;
  line.reserve(static_cast<std::size_t>(m * samples + 1));
  for (int i = 0; i < m; ++i) {
    const engine::CubicBezier curve = engine::segmentCurve(thread.nodes[i], thread.nodes[i + 1], thread.restLength[i]);
    const int last = i + 1 == m ? samples : samples - 1;
    for (int j = 0; j <= last; ++j) {
      const double u = static_cast<double>(j) / samples;
      Vec3 t = curve.tangent(u);
      if (!(t.norm() > 1e-12)) t = thread.nodes[i + 1].x - thread.nodes[i].x;
      if (!(t.norm() > 1e-12)) t = Vec3::UnitX();
      line.push_back({curve.position(u), t.normalized(),
                      tensionColor(cue, own, sampleTension(thread, i, u), thread.ruptureForce)});
    }
  }

  // Rings with a parallel-transported normal, so the tube does not twist.
  const double r = thread.collisionRadius;
  const auto base = static_cast<std::uint32_t>(vertices.size());
  Vec3 normal = anyPerpendicular(line[0].t);
  for (std::size_t k = 0; k < line.size(); ++k) {
    if (k > 0) {
      normal -= normal.dot(line[k].t) * line[k].t;
      normal = normal.norm() > 1e-9 ? normal.normalized() : anyPerpendicular(line[k].t);
    }
    const Vec3 binormal = line[k].t.cross(normal);
    for (int s = 0; s < sides; ++s) {
      const double a = 2 * engine::kPi * s / sides;
      vertices.push_back(vertex(line[k].p, std::cos(a) * normal + std::sin(a) * binormal, line[k].c, r));
    }
  }
  const auto n = static_cast<std::uint32_t>(sides);
  for (std::uint32_t k = 0; k + 1 < line.size(); ++k) {
    for (std::uint32_t s = 0; s < n; ++s) {
      const std::uint32_t a = base + k * n + s, b = base + k * n + (s + 1) % n;
      const std::uint32_t c = a + n, d = b + n;
      indices.insert(indices.end(), {a, b, d, a, d, c});
    }
  }

  // Round caps: latitude rings of a hemisphere around each end point.
  constexpr int kCapRings = 3;
  auto cap = [&](const Sample& end, double sign, std::uint32_t ringStart) {
    const Vec3 axis = sign * end.t;
    Vec3 nrm = anyPerpendicular(axis);
    // Start from the tube's own last ring so the cap joins it.
    const Vec3 first(vertices[ringStart].normal[0], vertices[ringStart].normal[1], vertices[ringStart].normal[2]);
    if (first.norm() > 0.5) nrm = first.normalized();
    const Vec3 bin = end.t.cross(nrm);
    std::uint32_t prev = ringStart;
    for (int ring = 1; ring <= kCapRings; ++ring) {
      const double phi = 0.5 * engine::kPi * ring / kCapRings;
      const auto start = static_cast<std::uint32_t>(vertices.size());
      if (ring == kCapRings) {
        vertices.push_back(vertex(end.p, axis, end.c, r));
        for (std::uint32_t s = 0; s < n; ++s) {
          const std::uint32_t a = prev + s, b = prev + (s + 1) % n;
          if (sign > 0)
            indices.insert(indices.end(), {a, b, start});
          else
            indices.insert(indices.end(), {b, a, start});
        }
        break;
      }
      for (int s = 0; s < sides; ++s) {
        const double a = 2 * engine::kPi * s / sides;
        const Vec3 radial = std::cos(a) * nrm + std::sin(a) * bin;
        vertices.push_back(vertex(end.p, std::cos(phi) * radial + std::sin(phi) * axis, end.c, r));
      }
      for (std::uint32_t s = 0; s < n; ++s) {
        const std::uint32_t a = prev + s, b = prev + (s + 1) % n, c = start + s, d = start + (s + 1) % n;
        if (sign > 0)
          indices.insert(indices.end(), {a, b, d, a, d, c});
        else
          indices.insert(indices.end(), {b, a, c, b, c, d});
      }
      prev = start;
    }
  };
  cap(line.back(), 1, base + static_cast<std::uint32_t>((line.size() - 1) * n));
  cap(line.front(), -1, base);
}

}  // namespace app
