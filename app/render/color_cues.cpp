#include "app/render/color_cues.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace app {
namespace {

struct CueError {
  std::string message;
};

std::string where(const std::string& path, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

Rgb readRgb(const std::string& path, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 3)
    throw CueError{where(path, node) + "'" + key + "' must be a list of three numbers in [0, 1]"};
  Rgb c{};
  for (std::size_t i = 0; i < 3; ++i) {
    double v = 0;
    try {
      v = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw CueError{where(path, node[i]) + "'" + key + "' entries must be numbers"};
    }
    if (!(v >= 0 && v <= 1)) throw CueError{where(path, node[i]) + "'" + key + "' entries must lie in [0, 1]"};
    c[i] = static_cast<float>(v);
  }
  return c;
}

void unknownKey(const std::string& path, const YAML::Node& key, const std::string& section) {
  throw CueError{where(path, key) + "unknown key '" + key.as<std::string>() + "' in " + section};
}

bool readBool(const std::string& path, const YAML::Node& node, const std::string& key) {
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    throw CueError{where(path, node) + "'" + key + "' must be true or false"};
  }
}

void readTension(const std::string& path, const YAML::Node& node, TensionCue& t) {
  if (!node.IsMap()) throw CueError{where(path, node) + "'tension' must be a map"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "enabled") {
      t.enabled = readBool(path, kv.second, key);
    } else if (key == "warning_fraction") {
      double f = -1;
      try {
        f = kv.second.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!(f >= 0 && f < 1))
        throw CueError{where(path, kv.second) + "'warning_fraction' must be a number in [0, 1)"};
      t.warningFraction = f;
    } else if (key == "warning_colour") {
      t.warningColor = readRgb(path, kv.second, key);
    } else if (key == "rupture_colour") {
      t.ruptureColor = readRgb(path, kv.second, key);
    } else {
      unknownKey(path, kv.first, "'tension'");
    }
  }
}

// A load cue's section; `fullKey` names its full-load field, empty where it is fixed (the
// needle's breakage, a load fraction of 1).
void readLoadCue(const std::string& path, const YAML::Node& node, const std::string& section,
                 const std::string& fullKey, LoadCue& cue) {
  if (!node.IsMap()) throw CueError{where(path, node) + "'" + section + "' must be a map"};
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key == "enabled") {
      cue.enabled = readBool(path, kv.second, key);
    } else if (key == "onset_fraction") {
      double f = -1;
      try {
        f = kv.second.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!(f >= 0 && f < 1)) throw CueError{where(path, kv.second) + "'onset_fraction' must be a number in [0, 1)"};
      cue.onsetFraction = f;
    } else if (!fullKey.empty() && key == fullKey) {
      double f = -1;
      try {
        f = kv.second.as<double>();
      } catch (const YAML::Exception&) {
      }
      if (!(f > 0 && std::isfinite(f)))
        throw CueError{where(path, kv.second) + "'" + fullKey + "' must be a positive number of newtons"};
      cue.fullLoad = f;
    } else if (key == "colour") {
      cue.color = readRgb(path, kv.second, key);
    } else {
      unknownKey(path, kv.first, "'" + section + "'");
    }
  }
}

}  // namespace

Rgb loadColor(const LoadCue& cue, const Rgb& own, double load) {
  if (!cue.enabled || !(cue.fullLoad > 0)) return own;
  const double onset = cue.onsetFraction * cue.fullLoad;
  if (!(load > onset)) return own;
  const double s = std::clamp((load - onset) / (cue.fullLoad - onset), 0.0, 1.0);
  Rgb c{};
  for (int i = 0; i < 3; ++i) c[i] = static_cast<float>((1 - s) * own[i] + s * cue.color[i]);
  return c;
}

ColorCues withExerciseWarnings(ColorCues cues, double tensionWarning, double instrumentForceWarning,
                               double domeForceWarning) {
  cues.tension.warningFraction = tensionWarning;
  cues.instrumentForce.fullLoad = instrumentForceWarning;
  cues.obstacleForce.fullLoad = domeForceWarning;
  return cues;
}

const Rgb& ColorCues::threadColor(const std::string& material) const {
  const auto it = threadColors.find(material);
  return it == threadColors.end() ? defaultThread : it->second;
}

Rgb tensionColor(const TensionCue& cue, const Rgb& own, double tension, double rupture) {
  if (!cue.enabled || !(rupture > 0)) return own;
  const double f = tension / rupture;
  if (!(f >= cue.warningFraction)) return own;
  const double s = std::clamp((f - cue.warningFraction) / (1 - cue.warningFraction), 0.0, 1.0);
  Rgb c{};
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<float>((1 - s) * cue.warningColor[i] + s * cue.ruptureColor[i]);
  return c;
}

ColorCuesLoad loadColorCues(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return {std::nullopt, path + ": cannot open the colour-cue file"};
  } catch (const YAML::ParserException& e) {
    return {std::nullopt, path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                              ": " + e.msg};
  }
  ColorCues cues;
  try {
    if (!root.IsMap()) throw CueError{path + ":1:1: expected a map of colour-cue sections"};
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      const YAML::Node& v = kv.second;
      if (key == "tension") {
        readTension(path, v, cues.tension);
      } else if (key == "instrument_force") {
        readLoadCue(path, v, key, "full_force", cues.instrumentForce);
      } else if (key == "obstacle_force") {
        readLoadCue(path, v, key, "full_force", cues.obstacleForce);
      } else if (key == "needle_load") {
        readLoadCue(path, v, key, "", cues.needleLoad);
      } else if (key == "thread_colours") {
        if (!v.IsMap()) throw CueError{where(path, v) + "'thread_colours' must map material names to colours"};
        for (const auto& m : v) {
          const std::string name = m.first.as<std::string>();
          if (name == "default")
            cues.defaultThread = readRgb(path, m.second, name);
          else
            cues.threadColors[name] = readRgb(path, m.second, name);
        }
      } else if (key == "shape_colour") {
        cues.shapeColor = readRgb(path, v, key);
      } else if (key == "instrument_colour") {
        cues.instrumentColor = readRgb(path, v, key);
      } else if (key == "shaft_colour") {
        cues.shaftColor = readRgb(path, v, key);
      } else if (key == "needle_colour") {
        cues.needleColor = readRgb(path, v, key);
      } else if (key == "floor_colour") {
        cues.floorColor = readRgb(path, v, key);
      } else if (key == "background_top") {
        cues.backgroundTop = readRgb(path, v, key);
      } else if (key == "background_bottom") {
        cues.backgroundBottom = readRgb(path, v, key);
      } else if (key == "left_target_colour") {
        cues.leftTargetColor = readRgb(path, v, key);
      } else if (key == "right_target_colour") {
        cues.rightTargetColor = readRgb(path, v, key);
      } else {
        unknownKey(path, kv.first, "the colour-cue file");
      }
    }
  } catch (const CueError& e) {
    return {std::nullopt, e.message};
  } catch (const YAML::Exception& e) {
    return {std::nullopt, path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                              ": " + e.msg};
  }
  return {cues, {}};
}

}  // namespace app
