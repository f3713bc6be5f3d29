#include "engine/scene/scene_obstacles.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "engine/collision/triangle_mesh.h"
#include "engine/math/so3.h"
#include "engine/scene/scene_schema.h"

namespace engine {
namespace {

// In the order of obstacleTypeNames().
constexpr ShapeType kTypes[] = {ShapeType::Sphere, ShapeType::Capsule, ShapeType::Cylinder,
                                ShapeType::Plane,  ShapeType::Torus,   ShapeType::Mesh};

std::string number(Real v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct LoadedMesh {
  std::shared_ptr<const TriangleMesh> mesh;
  std::string error;
};

class ObstacleReader {
 public:
  ObstacleReader(YamlReader& reader, std::string directory)
      : reader_(reader), directory_(std::move(directory)) {}
  void read(int index, const YAML::Node& item, std::vector<Shape>& shapes);

 private:
  const LoadedMesh& load(const std::string& file, Real scale);

  YamlReader& reader_;
  std::string directory_;
  std::map<std::pair<std::string, Real>, LoadedMesh> meshes_;
};

const LoadedMesh& ObstacleReader::load(const std::string& file, Real scale) {
  const auto key = std::make_pair(file, scale);
  auto it = meshes_.find(key);
  if (it != meshes_.end()) return it->second;
  LoadedMesh m;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    m.error = "no such file '" + file + "' (a mesh path is relative to the scene file's directory)";
  } else if (std::filesystem::is_directory(file, ec)) {
    m.error = "'" + file + "' is a directory, not a mesh file";
  } else {
    m.mesh = loadTriangleMesh(file, scale, m.error);
    if (!m.mesh && m.error.empty()) m.error = file + ": cannot load mesh";
  }
  return meshes_.emplace(key, std::move(m)).first->second;
}

void ObstacleReader::read(int index, const YAML::Node& item, std::vector<Shape>& shapes) {
  const std::string what = "obstacles[" + std::to_string(index) + "]";
  const int before = reader_.errorCount();
  Shape s;
  Vec3 axis = Vec3::UnitZ();
  Real twist = 0;
  Real scale = 1;
  bool haveRadius = false;
  bool haveRing = false;
  YAML::Node ringNode;
  YamlReader::Context ringContext = nullptr;
  std::string meshFile;
  YAML::Node meshKey;
  YamlReader::Context meshContext = nullptr;
  const int type = reader_.forEachTypedEntry(
      item, what, obstacleTypeNames(), obstacleKeys(), obstacleKeysFor, obstacleRequiredKeys,
      [&](const std::string& key, const YAML::Node& v) {
        const std::string w = what + "." + key;
        if (key == "position") {
          reader_.readVec3(v, w, s.pose.position);
        } else if (key == "axis") {
          Vec3 a;
          if (!reader_.readVec3(v, w, a)) return;
          if (!(a.norm() > 1e-12))
            reader_.error(v, w + " must be a non-zero vector");
          else
            axis = a;
        } else if (key == "twist") {
          reader_.readReal(v, w, twist);
        } else if (key == "radius") {
          haveRadius = reader_.readReal(v, w, s.radius, isPositive, "be positive");
        } else if (key == "half_length") {
          reader_.readReal(v, w, s.halfLength, isPositive, "be positive");
        } else if (key == "ring_radius") {
          haveRing = reader_.readReal(v, w, s.ringRadius, isPositive, "be positive");
          ringNode.reset(v);
          ringContext = reader_.context();
        } else if (key == "mesh") {
          std::string file;
          if (!reader_.readString(v, w, file)) return;
          if (file.empty()) {
            reader_.error(v, w + " must name a mesh file (OBJ, STL or glTF)");
            return;
          }
          meshFile = file;
          meshKey.reset(findKey(item, "mesh"));
          meshContext = reader_.context();
        } else if (key == "scale") {
          reader_.readReal(v, w, scale, isPositive, "be positive");
        } else if (key == "friction") {
          reader_.readReal(v, w, s.friction, isNonNegative, "not be negative");
        }
      });
  if (type < 0) return;
  s.type = kTypes[type];
  if (s.type == ShapeType::Torus && haveRadius && haveRing && !(s.ringRadius > s.radius))
    reader_.error(ringContext, ringNode,
                  what + ".ring_radius must be greater than the tube radius " + number(s.radius) +
                      " m (a torus with ring_radius <= radius has no hole), got " + describeNode(ringNode));
  if (s.type == ShapeType::Mesh && !meshFile.empty()) {
    const std::filesystem::path file = std::filesystem::path(directory_) / meshFile;
    const LoadedMesh& m = load(file.lexically_normal().string(), scale);
    if (m.mesh)
      s.mesh = m.mesh;
    else
      reader_.error(meshContext, meshKey, what + ".mesh: " + m.error);
  }
  if (reader_.errorCount() != before) return;
  s.pose.rotation = obstacleRotation(axis, twist);
  shapes.push_back(std::move(s));
}

}  // namespace

Mat3 obstacleRotation(const Vec3& axis, Real twistDegrees) {
  const Mat3 twist = Eigen::AngleAxis<Real>(twistDegrees * kPi / 180, Vec3::UnitZ()).toRotationMatrix();
  return alignRotation(Vec3::UnitZ(), axis.normalized()) * twist;
}

void readObstacles(YamlReader& reader, const YAML::Node& list, const std::string& sceneDirectory,
                   std::vector<Shape>& shapes) {
  ObstacleReader obstacles(reader, sceneDirectory);
  reader.forEachItem(list, "obstacles",
                     [&](int i, const YAML::Node& item) { obstacles.read(i, item, shapes); });
}

}  // namespace engine
