#include "engine/scene/scene.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "engine/scene/material_fields.h"
#include "engine/scene/materials.h"
#include "engine/scene/scene_obstacles.h"
#include "engine/scene/scene_overrides.h"
#include "engine/scene/scene_schema.h"
#include "engine/scene/scene_thread_shape.h"
#include "engine/scene/yaml_reader.h"

namespace engine {
namespace {

// Beyond this a definition is a typo, and building it would exhaust memory.
constexpr int kMaxSegments = 100000;

// In the order of solverMethodNames() and lengthConstraintNames().
constexpr ConstraintSolver kMethods[] = {ConstraintSolver::Direct, ConstraintSolver::GaussSeidel};
constexpr LengthConstraintKind kLengthConstraints[] = {
    LengthConstraintKind::Bezier, LengthConstraintKind::Chord, LengthConstraintKind::None};

// A node index to check once the thread's segment count is known.
struct NodeRef {
  int node = 0;
  YAML::Node yaml;
  YamlReader::Context context = nullptr;
  std::string what;
};

struct ThreadEntry {
  ThreadDef def;
  YAML::Node yaml;  ///< the thread's map
  YamlReader::Context context = nullptr;
  std::string what;  ///< "thread" or "threads[i]"
  bool segmentsValid = false;
  ThreadShapeSpec shape;  ///< its shape: map, if any
  int problems = 0;       ///< errors found while reading it
  std::vector<NodeRef> nodes;
};

class SceneParser {
 public:
  SceneParser(const std::string& path, std::vector<ConfigError>& errors)
      : path_(path), reader_(path, errors), errors_(errors) {}

  YamlReader& reader() { return reader_; }
  std::optional<Scene> parse(const YAML::Node& root);

 private:
  void parseSolver(const YAML::Node& map, SolverSettings& s);
  void parseContact(const YAML::Node& map, ContactSettings& c);
  void parseThread(const YAML::Node& map, ThreadEntry& t);
  // clamps, loads, point_masses or drives, into t.
  void parseThreadList(const std::string& key, const YAML::Node& list, const std::string& prefix,
                       ThreadEntry& t);
  void parseNodeIndex(const YAML::Node& node, const std::string& what, ThreadEntry& t, int& out);
  void parseKeyframes(const YAML::Node& list, const std::string& what, Drive& drive);
  const Material* findPreset(const YAML::Node& node, const std::string& name);
  void finishThread(ThreadEntry& t);

  std::string path_;
  YamlReader reader_;
  std::vector<ConfigError>& errors_;
  std::optional<MaterialsLoad> materials_;
};

void SceneParser::parseSolver(const YAML::Node& map, SolverSettings& s) {
  const auto unitInterval = [](Real x) { return x >= 0 && x <= 1; };
  reader_.forEachEntry(map, "solver", solverKeys(), [&](const std::string& key, const YAML::Node& v) {
    const std::string what = "solver." + key;
    int m = 0;
    if (key == "method") {
      if (reader_.readChoice(v, what, solverMethodNames(), m)) s.method = kMethods[m];
    } else if (key == "iterations") {
      reader_.readInt(v, what, s.maxIterations, 1, std::numeric_limits<int>::max());
    } else if (key == "tolerance") {
      reader_.readReal(v, what, s.tolerance, isPositive, "be positive");
    } else if (key == "stabilization") {
      reader_.readReal(v, what, s.stabilization, unitInterval, "be in [0, 1]");
    } else if (key == "damping_mass") {
      reader_.readReal(v, what, s.dampingMass, isNonNegative, "not be negative");
    } else if (key == "damping_stiffness") {
      reader_.readReal(v, what, s.dampingStiffness, isNonNegative, "not be negative");
    } else if (key == "quasi_static") {
      reader_.readBool(v, what, s.quasiStatic);
    } else if (key == "constraint_work") {
      reader_.readBool(v, what, s.constraintWork);
    }
  });
}

void SceneParser::parseContact(const YAML::Node& map, ContactSettings& c) {
  const auto unitInterval = [](Real x) { return x >= 0 && x <= 1; };
  reader_.forEachEntry(map, "contact", contactKeys(), [&](const std::string& key, const YAML::Node& v) {
    const std::string what = "contact." + key;
    if (key == "enabled") {
      reader_.readBool(v, what, c.enabled);
    } else if (key == "self_contact") {
      reader_.readBool(v, what, c.selfContact);
    } else if (key == "polyline") {
      reader_.readBool(v, what, c.polyline);
    } else if (key == "tolerance") {
      reader_.readReal(v, what, c.tolerance, isNonNegative, "not be negative");
    } else if (key == "margin") {
      reader_.readReal(v, what, c.margin, isNonNegative, "not be negative");
    } else if (key == "thread_friction") {
      reader_.readReal(v, what, c.threadFriction, isNonNegative, "not be negative");
    } else if (key == "stabilization") {
      reader_.readReal(v, what, c.stabilization, unitInterval, "be in [0, 1]");
    }
  });
}

const Material* SceneParser::findPreset(const YAML::Node& node, const std::string& name) {
  if (!materials_) {
    const std::string file = findMaterialsFile(path_);
    if (file.empty()) {
      materials_ = MaterialsLoad{};
      reader_.error(node, "no materials.yaml found for material '" + name +
                              "' (looked in the scene's directory and its parents, also under assets/; "
                              "set SUTURESIM_ASSETS to a directory that has one)");
      return nullptr;
    }
    materials_ = loadMaterials(file);
    errors_.insert(errors_.end(), materials_->errors.begin(), materials_->errors.end());
  }
  // A broken or missing presets file has been reported once already.
  if (!materials_->library) return nullptr;
  const Material* m = materials_->library->find(name);
  if (m == nullptr)
    reader_.error(node, "unknown material '" + name + "'; expected a preset of " + materials_->library->path +
                            ": " + materials_->library->namesText());
  return m;
}

void SceneParser::parseNodeIndex(const YAML::Node& node, const std::string& what, ThreadEntry& t, int& out) {
  if (node.IsScalar() && node.Scalar() == "first") {
    out = 0;
  } else if (node.IsScalar() && node.Scalar() == "last") {
    out = -1;
  } else {
    int i = 0;
    if (!node.IsScalar() || !parseInteger(node.Scalar(), i)) {
      reader_.error(node, what +
                              " must be a node index (negative counts from the end) or first or last, got " +
                              describeNode(node));
      return;
    }
    out = i;
  }
  t.nodes.push_back(NodeRef{out, node, reader_.context(), what});
}

void SceneParser::parseKeyframes(const YAML::Node& list, const std::string& what, Drive& drive) {
  if (list.IsSequence() && list.size() == 0) {
    reader_.error(list, what + " needs at least one keyframe [t, x, y, z]");
    return;
  }
  bool havePrevious = false;
  Real previous = 0;
  reader_.forEachItem(list, what, [&](int i, const YAML::Node& item) {
    const std::string name = what + "[" + std::to_string(i) + "]";
    if (!item.IsSequence() || item.size() != 4) {
      reader_.error(
          item, name + " must be a list of 4 numbers [t, x, y, z], got " +
                    (item.IsSequence() ? "a list of " + std::to_string(item.size()) : describeNode(item)));
      havePrevious = false;
      return;
    }
    Keyframe k;
    bool ok = reader_.readReal(item[0], name + " time", k.time);
    for (int c = 0; c < 3; ++c)
      ok = reader_.readReal(item[static_cast<std::size_t>(c + 1)], name + " position", k.position[c]) && ok;
    if (!ok) {
      havePrevious = false;
      return;
    }
    if (havePrevious && !(k.time > previous)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", previous);
      reader_.error(item[0], name + " time " + item[0].Scalar() +
                                 " s must be greater than the previous keyframe's " + buf + " s");
    }
    havePrevious = true;
    previous = k.time;
    drive.keyframes.push_back(k);
  });
}

void SceneParser::parseThreadList(const std::string& key, const YAML::Node& list, const std::string& prefix,
                                  ThreadEntry& t) {
  const std::string listName = prefix + key;
  reader_.forEachItem(list, listName, [&](int i, const YAML::Node& item) {
    const std::string what = listName + "[" + std::to_string(i) + "]";
    if (key == "clamps") {
      Clamp c;
      reader_.forEachEntry(item, what, clampKeys(), [&](const std::string& k, const YAML::Node& v) {
        if (k == "node")
          parseNodeIndex(v, what + ".node", t, c.node);
        else if (k == "position")
          reader_.readBool(v, what + ".position", c.position);
        else if (k == "rotation")
          reader_.readBool(v, what + ".rotation", c.rotation);
        else if (k == "spin")
          reader_.readVec3(v, what + ".spin", c.spin);
      });
      t.def.clamps.push_back(c);
    } else if (key == "loads") {
      PointLoad l;
      reader_.forEachEntry(item, what, loadKeys(), [&](const std::string& k, const YAML::Node& v) {
        if (k == "node") {
          parseNodeIndex(v, what + ".node", t, l.node);
        } else if (k == "force") {
          reader_.readVec3(v, what + ".force", l.force);
        } else if (k == "torque") {
          reader_.readVec3(v, what + ".torque", l.torque);
        } else if (k == "ramp") {
          reader_.readReal(v, what + ".ramp", l.rampTime, isNonNegative, "not be negative");
        } else if (k == "ramp_start") {
          reader_.readReal(v, what + ".ramp_start", l.rampStart, isNonNegative, "not be negative");
        }
      });
      t.def.loads.push_back(l);
    } else if (key == "point_masses") {
      PointMass p;
      reader_.forEachEntry(item, what, pointMassKeys(), [&](const std::string& k, const YAML::Node& v) {
        if (k == "node") {
          parseNodeIndex(v, what + ".node", t, p.node);
        } else if (k == "mass") {
          reader_.readReal(v, what + ".mass", p.mass, isNonNegative, "not be negative");
        }
      });
      t.def.pointMasses.push_back(p);
    } else if (key == "drives") {
      Drive d;
      reader_.forEachEntry(item, what, driveKeys(), [&](const std::string& k, const YAML::Node& v) {
        if (k == "node")
          parseNodeIndex(v, what + ".node", t, d.node);
        else if (k == "keyframes")
          parseKeyframes(v, what + ".keyframes", d);
      });
      static constexpr std::string_view kRequired[] = {"keyframes"};
      reader_.requireKeys(item, what, kRequired);
      t.def.drives.push_back(std::move(d));
    }
  });
}

void SceneParser::parseThread(const YAML::Node& map, ThreadEntry& t) {
  const int before = reader_.errorCount();
  t.yaml.reset(map);
  t.context = reader_.context();
  Material preset;
  bool havePreset = false;
  Material overrides;
  std::vector<std::string> overridden;
  bool lengthValid = false;
  std::vector<std::string> straightKeys;  // start and direction, which a shape: replaces
  const std::string p = t.what + ".";
  reader_.forEachEntry(map, t.what, threadKeys(), [&](const std::string& key, const YAML::Node& v) {
    const std::string what = p + key;
    if (key == "start" || key == "direction") straightKeys.push_back(what);
    if (key == "length") {
      lengthValid = reader_.readReal(v, what, t.def.length, isPositive, "be positive");
    } else if (key == "shape") {
      t.shape = readThreadShape(reader_, v, what);
    } else if (key == "shape_relax_time") {
      reader_.readReal(v, what, t.def.shapeRelaxTime, isNonNegative, "not be negative");
    } else if (key == "segments") {
      t.segmentsValid = reader_.readInt(v, what, t.def.segments, 1, kMaxSegments);
    } else if (key == "material") {
      std::string name;
      if (!reader_.readString(v, what, name)) return;
      if (const Material* m = findPreset(v, name)) {
        preset = *m;
        havePreset = true;
      }
    } else if (key == "material_overrides") {
      overridden = readMaterialFields(reader_, v, what, overrides);
    } else if (key == "start") {
      reader_.readVec3(v, what, t.def.start);
    } else if (key == "direction") {
      Vec3 d;
      if (!reader_.readVec3(v, what, d)) return;
      if (!(d.norm() > 1e-12))
        reader_.error(v, what + " must be a non-zero vector");
      else
        t.def.direction = d;
    } else if (key == "length_constraint") {
      int k = 0;
      if (reader_.readChoice(v, what, lengthConstraintNames(), k))
        t.def.lengthConstraint = kLengthConstraints[k];
    } else if (key == "compliant") {
      reader_.readBool(v, what, t.def.compliant);
    } else {
      parseThreadList(key, v, p, t);
    }
  });
  static constexpr std::string_view kRequired[] = {"length", "segments", "material"};
  reader_.requireKeys(map, t.what, kRequired);
  if (havePreset) {
    t.def.material = preset;
    for (const std::string& key : overridden) copyMaterialField(key, overrides, t.def.material);
  }
  if (t.shape.given && !straightKeys.empty()) {
    const std::string keys =
        straightKeys.front() + (straightKeys.size() > 1 ? " and " + straightKeys[1] : std::string());
    reader_.error(t.shape.context, t.shape.node,
                  t.shape.what + " cannot be given together with " + keys +
                      ": both set the initial shape (a straight shape is {type: straight, start: [...], "
                      "direction: [...]})");
  } else if (t.shape.valid && lengthValid) {
    // A knot's default clearance depends on the material.
    const bool needsMaterial =
        t.shape.type == static_cast<int>(ThreadShapeType::OverhandKnot) && !t.shape.clearance;
    if (havePreset || !needsMaterial) buildThreadShape(reader_, t.shape, t.def);
  }
  t.problems += reader_.errorCount() - before;
}

void SceneParser::finishThread(ThreadEntry& t) {
  const int before = reader_.errorCount();
  if (t.segmentsValid) {
    const int n = t.def.segments + 1;
    for (const NodeRef& r : t.nodes) {
      const int i = resolveNode(r.node, n);
      if (i < 0 || i >= n)
        reader_.error(r.context, r.yaml,
                      r.what + " " + std::to_string(r.node) + " is not on the thread (it has nodes 0 to " +
                          std::to_string(n - 1) + ", or -" + std::to_string(n) +
                          " to -1 counted from the end)");
    }
  }
  t.problems += reader_.errorCount() - before;
  // The engine's own check, in case it knows a rule this reader does not.
  if (t.problems == 0) {
    const std::string problem = validateThreadDef(t.def);
    if (!problem.empty()) reader_.error(t.context, t.yaml, t.what + ": " + problem);
  }
}

std::optional<Scene> SceneParser::parse(const YAML::Node& root) {
  Scene scene;
  scene.path = path_;
  scene.name = std::filesystem::path(path_).stem().string();
  if (!root.IsMap()) {
    reader_.error(root, root.IsNull() ? "the scene file is empty; it needs at least duration and thread"
                                      : "a scene must be a map of " + joinChoices(sceneKeys()) + ", got " +
                                            describeNode(root));
    return std::nullopt;
  }
  std::vector<ThreadEntry> threads;
  ThreadEntry topLists;  // clamps, loads, ... given at the top level, for the single thread
  topLists.what = "thread";
  YAML::Node threadsKey;
  std::vector<YAML::Node> topListKeys;
  bool haveThread = false;
  bool haveThreads = false;
  reader_.forEachEntry(root, "the scene", sceneKeys(), [&](const std::string& key, const YAML::Node& v) {
    if (key == "name") {
      reader_.readString(v, key, scene.name);
    } else if (key == "time_step") {
      reader_.readReal(v, key, scene.world.timeStep, isPositive, "be positive");
    } else if (key == "duration") {
      reader_.readReal(v, key, scene.duration, isNonNegative, "not be negative");
    } else if (key == "gravity") {
      reader_.readVec3(v, key, scene.world.gravity);
    } else if (key == "solver") {
      parseSolver(v, scene.world.solver);
    } else if (key == "contact") {
      parseContact(v, scene.world.contact);
    } else if (key == "obstacles") {
      readObstacles(reader_, v, std::filesystem::path(path_).parent_path().string(), scene.shapes);
    } else if (key == "thread") {
      haveThread = true;
      threads.emplace_back();
      threads.back().what = "thread";
      parseThread(v, threads.back());
    } else if (key == "threads") {
      haveThreads = true;
      threadsKey.reset(v);
      if (v.IsSequence() && v.size() == 0) reader_.error(v, "threads needs at least one thread");
      reader_.forEachItem(v, "threads", [&](int i, const YAML::Node& item) {
        ThreadEntry t;
        t.what = "threads[" + std::to_string(i) + "]";
        parseThread(item, t);
        threads.push_back(std::move(t));
      });
    } else {
      const int before = reader_.errorCount();
      parseThreadList(key, v, "", topLists);
      topLists.problems += reader_.errorCount() - before;
      topListKeys.push_back(v);
    }
  });
  // `threads` may stand in for `thread`.
  static constexpr std::string_view kRequired[] = {"duration", "thread"};
  reader_.requireKeys(root, "the scene", KeyList(kRequired).first(haveThread || haveThreads ? 1 : 2));
  if (haveThread && haveThreads)
    reader_.error(threadsKey, "give either thread (one thread) or threads (a list), not both");
  if (haveThreads && !topListKeys.empty()) {
    for (const YAML::Node& v : topListKeys)
      reader_.error(v,
                    "top-level clamps, loads, point_masses and drives apply to a single 'thread'; "
                    "with 'threads', give them inside each thread");
  } else if (haveThread && !threads.empty()) {
    ThreadEntry& t = threads.front();
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(t.def.clamps, topLists.def.clamps);
    append(t.def.loads, topLists.def.loads);
    append(t.def.pointMasses, topLists.def.pointMasses);
    append(t.def.drives, topLists.def.drives);
    append(t.nodes, topLists.nodes);
    t.problems += topLists.problems;
  }
  for (ThreadEntry& t : threads) finishThread(t);
  if (!errors_.empty()) return std::nullopt;
  for (ThreadEntry& t : threads) scene.threads.push_back(std::move(t.def));
  return scene;
}

// Problems of the command line first, then the scene file in file order, then other files.
void sortErrors(std::vector<ConfigError>& errors, const std::string& scenePath) {
  auto rank = [&](const ConfigError& e) { return e.file == "--set" ? 0 : e.file == scenePath ? 1 : 2; };
  std::stable_sort(errors.begin(), errors.end(), [&](const ConfigError& a, const ConfigError& b) {
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    if (rank(a) != 1) return false;
    return std::pair(a.line, a.column) < std::pair(b.line, b.column);
  });
}

}  // namespace

bool isOverrideSyntaxValid(const std::string& override, std::string* why) {
  std::vector<std::string> path;
  std::string value;
  return splitOverride(override, path, value, why);
}

SceneLoad loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  SceneLoad result;
  try {
    YAML::Node root;
    if (!loadYamlFile(path, "scene file", root, result.errors)) {
      // Still check the overrides' syntax, so that every problem shows at once.
      for (const std::string& o : overrides) {
        std::string why;
        if (!isOverrideSyntaxValid(o, &why))
          result.errors.push_back(ConfigError{"--set", 0, 0, o + ": " + why});
      }
      sortErrors(result.errors, path);
      return result;
    }
    SceneParser parser(path, result.errors);
    applyOverrides(root, overrides, parser.reader(), result.errors);
    result.scene = parser.parse(root);
    if (!result.errors.empty()) result.scene.reset();
  } catch (const std::exception& e) {
    result.errors.push_back(
        ConfigError{path, 0, 0, std::string("internal error while reading the scene: ") + e.what()});
    result.scene.reset();
  }
  sortErrors(result.errors, path);
  return result;
}

}  // namespace engine
