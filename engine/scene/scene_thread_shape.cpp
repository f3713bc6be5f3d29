#include "engine/scene/scene_thread_shape.h"

#include <cstdio>

#include "engine/scene/scene_schema.h"
#include "engine/thread/initial_shape.h"

namespace engine {
namespace {

std::string number(Real v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

bool isNonZero(Real v) { return v != 0; }

// Reads a non-zero vector into out.
void readDirection(YamlReader& reader, const YAML::Node& v, const std::string& what, Vec3& out) {
  Vec3 d;
  if (!reader.readVec3(v, what, d)) return;
  if (!(d.norm() > 1e-12))
    reader.error(v, what + " must be a non-zero vector");
  else
    out = d;
}

}  // namespace

void trimPolyline(std::vector<Vec3>& p, Real length) {
  Real walked = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Real step = (p[i] - p[i - 1]).norm();
    if (walked + step >= length) {
      if (i + 1 == p.size() && walked + step == length) return;
      const Real f = step > 0 ? (length - walked) / step : 0;
      p[i] = p[i - 1] + f * (p[i] - p[i - 1]);
      p.resize(i + 1);
      return;
    }
    walked += step;
  }
}

ThreadShapeSpec readThreadShape(YamlReader& reader, const YAML::Node& map, const std::string& what) {
  ThreadShapeSpec s;
  s.given = true;
  s.what = what;
  s.node.reset(map);
  s.context = reader.context();
  const int before = reader.errorCount();
  s.type = reader.forEachTypedEntry(
      map, what, threadShapeTypeNames(), threadShapeKeys(), threadShapeKeysFor, threadShapeRequiredKeys,
      [&](const std::string& key, const YAML::Node& v) {
        const std::string w = what + "." + key;
        if (key == "start") {
          reader.readVec3(v, w, s.start);
        } else if (key == "direction") {
          readDirection(reader, v, w, s.direction);
        } else if (key == "axis") {
          readDirection(reader, v, w, s.axis);
        } else if (key == "center") {
          reader.readVec3(v, w, s.center);
        } else if (key == "radius") {
          reader.readReal(v, w, s.radius, isPositive, "be positive");
        } else if (key == "pitch") {
          reader.readReal(v, w, s.pitch, isNonZero, "not be zero (negative for a left-handed helix)");
        } else if (key == "size") {
          reader.readReal(v, w, s.size, isPositive, "be positive");
        } else if (key == "clearance") {
          Real c = 0;
          if (reader.readReal(v, w, c, isPositive, "be positive")) s.clearance = c;
        } else if (key == "points") {
          s.pointsNode.reset(v);
          s.pointsContext = reader.context();
          reader.forEachItem(v, w, [&](int i, const YAML::Node& item) {
            Vec3 p;
            if (reader.readVec3(item, w + "[" + std::to_string(i) + "]", p)) s.points.push_back(p);
          });
          if (v.IsSequence() && v.size() < 2)
            reader.error(v, w + " needs at least 2 points [x, y, z], got " + std::to_string(v.size()));
        }
      });
  s.valid = s.type >= 0 && reader.errorCount() == before;
  return s;
}

void buildThreadShape(YamlReader& reader, const ThreadShapeSpec& s, ThreadDef& def) {
  const Real length = def.length;
  switch (static_cast<ThreadShapeType>(s.type)) {
    case ThreadShapeType::Straight:
      def.start = s.start;
      def.direction = s.direction;
      def.centerline.clear();
      return;
    case ThreadShapeType::Helix: {
      std::vector<Vec3> p = helixCenterline(s.start, s.axis, s.radius, s.pitch, length);
      // Chords of the sampled helix are shorter than its arcs: take a little more curve and cut
      // it at the thread's length.
      if (polylineLength(p) < length) p = helixCenterline(s.start, s.axis, s.radius, s.pitch, 1.01 * length);
      trimPolyline(p, length);
      def.centerline = std::move(p);
      break;
    }
    case ThreadShapeType::OverhandKnot: {
      const Real clearance = s.clearance.value_or(3 * def.material.collisionDiameter);
      std::vector<Vec3> p = overhandKnotCenterline(s.center, s.size, length, clearance);
      if (p.empty()) {
        reader.error(s.context, s.node,
                     s.what + ": a thread " + number(length) +
                         " m long is too short for an overhand knot of size " + number(s.size) +
                         " m; make the thread longer or the knot smaller");
        return;
      }
      const Real gap = polylineSelfDistance(p, 0.5 * s.size);
      if (gap < clearance) {
        reader.error(s.context, s.node,
                     s.what + ": the strands of an overhand knot of size " + number(s.size) +
                         " m come within " + number(gap) + " m of each other, less than the clearance " +
                         number(clearance) + " m; make the knot larger or the clearance smaller");
        return;
      }
      def.centerline = std::move(p);
      break;
    }
    case ThreadShapeType::Points:
      def.centerline = s.points;
      if (polylineLength(def.centerline) < length * (1 - 1e-9)) {
        reader.error(s.pointsContext, s.pointsNode,
                     s.what + ".points is a polyline " + number(polylineLength(def.centerline)) +
                         " m long, shorter than the thread (" + number(length) + " m)");
        return;
      }
      return;
  }
  if (polylineLength(def.centerline) < length * (1 - 1e-9))
    reader.error(s.context, s.node,
                 s.what + ": the " + std::string(threadShapeTypeNames()[static_cast<std::size_t>(s.type)]) +
                     " centreline is " + number(polylineLength(def.centerline)) +
                     " m long, shorter than the thread (" + number(length) + " m)");
}

}  // namespace engine
