#include "exercises/frs_dome_knot/dome_geometry.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "engine/scene/yaml_reader.h"

namespace exercises {
namespace {

using engine::Real;
using engine::Vec3;

constexpr std::string_view kRootKeys[] = {"dome", "eyelets"};
constexpr std::string_view kDomeKeys[] = {"outer_diameter", "wall_thickness", "base_diameter",
                                          "base_thickness", "segments", "rings"};
constexpr std::string_view kEyeletKeys[] = {"name", "offset", "height", "ring_radius", "tube_radius",
                                            "segments", "sides"};
constexpr std::string_view kEyeletRequired[] = {"name", "offset", "height", "ring_radius", "tube_radius"};
// Eyelets stay on the upper part of the dome, where the tangent plane is far from vertical
// (and the x axis projects onto it).
constexpr Real kMaxPolarAngle = 75 * engine::kPi / 180;

std::string number(Real v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

class GeometryParser {
 public:
  GeometryParser(const std::string& file, std::vector<engine::ConfigError>& errors) : reader_(file, errors) {}

  DomeGeometry parse(const YAML::Node& root) {
    DomeGeometry g;
    YAML::Node eyeletList;
    reader_.forEachEntry(root, "the dome geometry", kRootKeys, [&](const std::string& key, const YAML::Node& v) {
      if (key == "dome") parseDome(v, g.dome);
      if (key == "eyelets") eyeletList.reset(v);
    });
    reader_.requireKeys(root, "the dome geometry", kRootKeys);
    // Eyelets after the dome: their checks need its radius.
    if (eyeletList.IsDefined() && !eyeletList.IsNull()) {
      std::set<std::string> names;
      reader_.forEachItem(eyeletList, "eyelets", [&](int i, const YAML::Node& item) {
        EyeletDef e;
        if (parseEyelet(i, item, g.dome, e)) {
          if (!names.insert(e.name).second)
            reader_.error(item["name"], "duplicate eyelet name '" + e.name + "'");
          else
            g.eyelets.push_back(e);
        }
      });
    }
    return g;
  }

 private:
  void parseDome(const YAML::Node& map, DomeDef& d) {
    const int before = reader_.errorCount();
    YAML::Node wall, base;
    reader_.forEachEntry(map, "dome", kDomeKeys, [&](const std::string& key, const YAML::Node& v) {
      const std::string w = "dome." + key;
      if (key == "outer_diameter") reader_.readReal(v, w, d.outerDiameter, engine::isPositive, "be positive");
      if (key == "wall_thickness") {
        wall.reset(v);
        reader_.readReal(v, w, d.wallThickness, engine::isPositive, "be positive");
      }
      if (key == "base_diameter") {
        base.reset(v);
        reader_.readReal(v, w, d.baseDiameter, engine::isPositive, "be positive");
      }
      if (key == "base_thickness") reader_.readReal(v, w, d.baseThickness, engine::isPositive, "be positive");
      if (key == "segments") reader_.readInt(v, w, d.segments, 8, 4096);
      if (key == "rings") reader_.readInt(v, w, d.rings, 2, 4096);
    });
    reader_.requireKeys(map, "dome", kDomeKeys);
    if (reader_.errorCount() != before) return;
    if (!(d.wallThickness < d.outerRadius()))
      reader_.error(wall, "dome.wall_thickness must be less than the outer radius (" +
                              number(d.outerRadius()) + " m)");
    if (!(d.baseDiameter >= d.outerDiameter))
      reader_.error(base, "dome.base_diameter must be at least the dome's outer_diameter");
  }

  bool parseEyelet(int index, const YAML::Node& item, const DomeDef& dome, EyeletDef& e) {
    const std::string what = "eyelets[" + std::to_string(index) + "]";
    const int before = reader_.errorCount();
    YAML::Node offsetNode, heightNode, tubeNode;
    reader_.forEachEntry(item, what, kEyeletKeys, [&](const std::string& key, const YAML::Node& v) {
      const std::string w = what + "." + key;
      if (key == "name") {
        if (reader_.readString(v, w, e.name) && e.name.empty()) reader_.error(v, w + " must not be empty");
      } else if (key == "offset") {
        offsetNode.reset(v);
        if (!v.IsSequence() || v.size() != 2) {
          reader_.error(v, w + " must be a list of 2 numbers [x, y] (horizontal position [m]), got " +
                               (v.IsSequence() ? "a list of " + std::to_string(v.size()) : engine::describeNode(v)));
        } else {
          reader_.readReal(v[0], w + "[0]", e.offsetX);
          reader_.readReal(v[1], w + "[1]", e.offsetY);
        }
      } else if (key == "height") {
        heightNode.reset(v);
        reader_.readReal(v, w, e.height, engine::isPositive, "be positive");
      } else if (key == "ring_radius") {
        reader_.readReal(v, w, e.ringRadius, engine::isPositive, "be positive");
      } else if (key == "tube_radius") {
        tubeNode.reset(v);
        reader_.readReal(v, w, e.tubeRadius, engine::isPositive, "be positive");
      } else if (key == "segments") {
        reader_.readInt(v, w, e.segments, 8, 4096);
      } else if (key == "sides") {
        reader_.readInt(v, w, e.sides, 4, 4096);
      }
    });
    reader_.requireKeys(item, what, kEyeletRequired);
    if (reader_.errorCount() != before) return false;
    if (!(e.tubeRadius < e.ringRadius)) {
      reader_.error(tubeNode, what + ".tube_radius must be less than ring_radius");
      return false;
    }
    const Real horizontal = std::hypot(e.offsetX, e.offsetY);
    if (!(horizontal <= dome.outerRadius() * std::sin(kMaxPolarAngle))) {
      reader_.error(offsetNode, what + ".offset is " + number(horizontal) +
                                    " m from the dome axis; eyelets must be within " +
                                    number(dome.outerRadius() * std::sin(kMaxPolarAngle)) +
                                    " m (75 degrees from the top)");
      return false;
    }
    // The ring stands in the plane of the normal: its lowest point is height - ring - tube above the surface.
    if (!(e.height >= e.ringRadius + e.tubeRadius)) {
      reader_.error(heightNode, what + ".height must be at least ring_radius + tube_radius (" +
                                    number(e.ringRadius + e.tubeRadius) +
                                    " m), or the ring cuts into the dome");
      return false;
    }
    return true;
  }

  engine::YamlReader reader_;
};

}  // namespace

const EyeletDef* DomeGeometry::findEyelet(const std::string& name) const {
  for (const EyeletDef& e : eyelets)
    if (e.name == name) return &e;
  return nullptr;
}

std::string DomeGeometry::eyeletNamesText() const {
  std::vector<std::string_view> names;
  for (const EyeletDef& e : eyelets) names.push_back(e.name);
  return engine::joinChoices(names);
}

EyeletPose DomeGeometry::pose(const EyeletDef& e) const {
  const Real r = dome.outerRadius();
  EyeletPose p;
  const Real z = std::sqrt(std::max<Real>(0, r * r - e.offsetX * e.offsetX - e.offsetY * e.offsetY));
  p.surfacePoint = Vec3(e.offsetX, e.offsetY, z);
  p.normal = p.surfacePoint / r;
  p.center = p.surfacePoint + e.height * p.normal;
  const Vec3 x = Vec3::UnitX();
  p.axis = (x - x.dot(p.normal) * p.normal).normalized();
  return p;
}

DomeGeometryLoad loadDomeGeometry(const std::string& path) {
  DomeGeometryLoad load;
  YAML::Node root;
  if (!engine::loadYamlFile(path, "dome geometry file", root, load.errors)) return load;
  GeometryParser parser(path, load.errors);
  DomeGeometry g = parser.parse(root);
  if (load.errors.empty()) load.geometry = std::move(g);
  return load;
}

}  // namespace exercises
