#include "engine/scene/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

namespace engine {
namespace {

// Levenshtein distance, for "did you mean" hints.
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// from_chars does not take the leading '+' that YAML allows.
std::string_view withoutPlus(std::string_view s) { return !s.empty() && s.front() == '+' ? s.substr(1) : s; }

}  // namespace

YAML::Node findKey(const YAML::Node& map, std::string_view key) {
  if (map.IsMap())
    for (auto it = map.begin(); it != map.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
  return YAML::Node(YAML::NodeType::Null);
}

bool parseInteger(std::string_view s, int& out) {
  s = withoutPlus(s);
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return false;
  out = v;
  return true;
}

std::string singleQuoted(std::string_view word) {
  std::string s;
  s.reserve(word.size() + 2);
  s += '\'';
  s.append(word);
  s += '\'';
  return s;
}

std::string describeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar: {
      std::string s = node.Scalar();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return singleQuoted(s);
    }
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string closestKeyHint(std::string_view word, KeyList keys) {
  std::string_view best;
  std::size_t bestDistance = 3;
  for (std::string_view k : keys) {
    const std::size_t d = editDistance(word, k);
    if (d < bestDistance) {
      best = k;
      bestDistance = d;
    }
  }
  return best.empty() ? std::string() : " (did you mean '" + std::string(best) + "'?)";
}

std::string joinChoices(KeyList keys) {
  std::string s;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i > 0) s += i + 1 == keys.size() ? " or " : ", ";
    s += keys[i];
  }
  return s;
}

ConfigError errorAtMark(const std::string& file, const YAML::Mark& mark, std::string message) {
  const bool known = mark.line >= 0 && mark.column >= 0;
  return ConfigError{file, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, std::move(message)};
}

bool loadYamlFile(const std::string& path, std::string_view what, YAML::Node& out,
                  std::vector<ConfigError>& errors) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    errors.push_back(ConfigError{path, 0, 0, "is a directory, not a " + std::string(what)});
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.push_back(
        ConfigError{path, 0, 0, "cannot open " + std::string(what) + ": " + std::strerror(errno)});
    return false;
  }
  try {
    out = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    errors.push_back(errorAtMark(path, e.mark, "YAML syntax error: " + e.msg));
    return false;
  }
  return true;
}

YamlReader::YamlReader(std::string file, std::vector<ConfigError>& errors)
    : file_(std::move(file)), errors_(errors) {}

const OverriddenNode* YamlReader::overrideOf(const YAML::Node& node) const {
  // The latest override wins when one replaced a node inside another.
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it)
    if (it->node.is(node)) return &*it;
  return nullptr;
}

void YamlReader::error(Context context, const YAML::Node& node, const std::string& message) {
  const OverriddenNode* o = overrideOf(node);
  if (o == nullptr) o = context;
  if (o != nullptr) {
    errors_.push_back(errorAtMark(file_, o->mark, message + " (set by --set " + o->text + ")"));
  } else {
    errors_.push_back(errorAtMark(file_, node.Mark(), message));
  }
}

void YamlReader::visitChild(const YAML::Node& child, const std::function<void()>& visit) {
  const OverriddenNode* o = overrideOf(child);
  if (o != nullptr) active_.push_back(o);
  visit();
  if (o != nullptr) active_.pop_back();
}

void YamlReader::forEachEntry(const YAML::Node& map, std::string_view what, KeyList keys,
                              const std::function<void(const std::string&, const YAML::Node&)>& visit) {
  forEachKeyedEntry(map, what, keys, [&](const YAML::Node&, const std::string& key, const YAML::Node& value) {
    visit(key, value);
  });
}

int YamlReader::forEachTypedEntry(const YAML::Node& map, std::string_view what, KeyList typeNames,
                                  KeyList allKeys, KeyList (*keysFor)(int), KeyList (*requiredFor)(int),
                                  const std::function<void(const std::string&, const YAML::Node&)>& visit) {
  int type = -1;
  if (map.IsMap()) {
    for (auto it = map.begin(); it != map.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != "type") continue;
      const YAML::Node value = it->second;
      visitChild(value, [&] {
        int t = 0;
        if (readChoice(value, std::string(what) + ".type", typeNames, t)) type = t;
      });
      break;
    }
  }
  forEachKeyedEntry(map, what, allKeys,
                    [&](const YAML::Node& keyNode, const std::string& key, const YAML::Node& value) {
                      if (key == "type") return;
                      if (type >= 0) {
                        const KeyList keys = keysFor(type);
                        if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
                          error(keyNode, "key '" + key + "' does not apply to type '" +
                                             std::string(typeNames[static_cast<std::size_t>(type)]) +
                                             "' in " + std::string(what) + "; expected " + joinChoices(keys));
                          return;
                        }
                      }
                      visit(key, value);
                    });
  requireKeys(map, what, requiredFor(type));
  return type;
}

void YamlReader::forEachKeyedEntry(
    const YAML::Node& map, std::string_view what, KeyList keys,
    const std::function<void(const YAML::Node&, const std::string&, const YAML::Node&)>& visit) {
  if (!map.IsMap()) {
    error(map,
          std::string(what) + " must be a map (keys: " + joinChoices(keys) + "), got " + describeNode(map));
    return;
  }
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    if (!key.IsScalar()) {
      error(key, "a key of " + std::string(what) + " must be a plain name, got " + describeNode(key));
      continue;
    }
    const std::string& name = key.Scalar();
    if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
      error(key, "unknown key '" + name + "' in " + std::string(what) + closestKeyHint(name, keys) +
                     "; expected " + joinChoices(keys));
      continue;
    }
    if (!seen.insert(name).second) {
      error(key, "duplicate key '" + name + "' in " + std::string(what));
      continue;
    }
    visitChild(value, [&] { visit(key, name, value); });
  }
}

void YamlReader::forEachItem(const YAML::Node& list, std::string_view what,
                             const std::function<void(int, const YAML::Node&)>& visit) {
  if (!list.IsSequence()) {
    error(list, std::string(what) + " must be a list, got " + describeNode(list));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    visitChild(item, [&] { visit(static_cast<int>(i), item); });
  }
}

void YamlReader::requireKeys(const YAML::Node& map, std::string_view what, KeyList required) {
  if (!map.IsMap()) return;
  std::vector<std::string_view> missing;
  for (std::string_view k : required) {
    bool found = false;
    for (auto it = map.begin(); it != map.end() && !found; ++it)
      found = it->first.IsScalar() && it->first.Scalar() == k;
    if (!found) missing.push_back(k);
  }
  if (missing.empty()) return;
  std::string names;
  for (std::size_t i = 0; i < missing.size(); ++i) {
    if (i > 0) names += i + 1 == missing.size() ? " and " : ", ";
    names += singleQuoted(missing[i]);
  }
  error(map, (missing.size() == 1 ? "missing required key " : "missing required keys ") + names + " in " +
                 std::string(what));
}

bool YamlReader::readReal(const YAML::Node& node, std::string_view what, Real& out) {
  if (!node.IsScalar()) {
    error(node, std::string(what) + " must be a number, got " + describeNode(node));
    return false;
  }
  const std::string_view s = withoutPlus(node.Scalar());
  Real v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) {
    error(node, std::string(what) + " is out of range: " + describeNode(node));
    return false;
  }
  // YAML's spellings of infinity and NaN.
  const bool nonFinite = s == ".inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf" || s == ".INF" ||
                         s == "-.INF" || s == ".nan" || s == ".NaN" || s == ".NAN";
  if (!nonFinite && (ec != std::errc() || end != s.data() + s.size() || s.empty())) {
    error(node, std::string(what) + " must be a number, got " + describeNode(node));
    return false;
  }
  if (nonFinite || !std::isfinite(v)) {
    error(node, std::string(what) + " must be a finite number, got " + describeNode(node));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::readReal(const YAML::Node& node, std::string_view what, Real& out, bool (*ok)(Real),
                          std::string_view rule) {
  Real v = 0;
  if (!readReal(node, what, v)) return false;
  if (!ok(v)) {
    error(node, std::string(what) + " must " + std::string(rule) + ", got " + describeNode(node));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::readInt(const YAML::Node& node, std::string_view what, int& out, int min, int max) {
  int v = 0;
  if (!readInt(node, what, v)) return false;
  if (v < min || v > max) {
    error(node, std::string(what) +
                    (v < min ? " must be at least " + std::to_string(min)
                             : " must be at most " + std::to_string(max)) +
                    ", got " + describeNode(node));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::readInt(const YAML::Node& node, std::string_view what, int& out) {
  if (!node.IsScalar()) {
    error(node, std::string(what) + " must be an integer, got " + describeNode(node));
    return false;
  }
  const std::string_view s = withoutPlus(node.Scalar());
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) {
    error(node, std::string(what) + " is out of range: " + describeNode(node));
    return false;
  }
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) {
    error(node, std::string(what) + " must be an integer, got " + describeNode(node));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::readBool(const YAML::Node& node, std::string_view what, bool& out) {
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
    error(node, std::string(what) + " must be true or false, got " + describeNode(node));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::readString(const YAML::Node& node, std::string_view what, std::string& out) {
  if (!node.IsScalar()) {
    error(node, std::string(what) + " must be a string, got " + describeNode(node));
    return false;
  }
  out = node.Scalar();
  return true;
}

bool YamlReader::readVec3(const YAML::Node& node, std::string_view what, Vec3& out) {
  if (!node.IsSequence() || node.size() != 3) {
    error(node, std::string(what) + " must be a list of 3 numbers [x, y, z], got " +
                    (node.IsSequence() ? "a list of " + std::to_string(node.size()) : describeNode(node)));
    return false;
  }
  Vec3 v;
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    const YAML::Node c = node[static_cast<std::size_t>(i)];
    visitChild(c, [&] { ok = readReal(c, std::string(what) + "[" + std::to_string(i) + "]", v[i]) && ok; });
  }
  if (ok) out = v;
  return ok;
}

bool YamlReader::readChoice(const YAML::Node& node, std::string_view what, KeyList choices, int& out) {
  std::string s;
  if (!readString(node, what, s)) return false;
  const auto it = std::find(choices.begin(), choices.end(), s);
  if (it == choices.end()) {
    error(node, "unknown " + std::string(what) + " '" + s + "'; expected " + joinChoices(choices));
    return false;
  }
  out = static_cast<int>(it - choices.begin());
  return true;
}

}  // namespace engine
