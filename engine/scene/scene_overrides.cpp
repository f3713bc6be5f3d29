#include "engine/scene/scene_overrides.h"

#include <cctype>
#include <charconv>

#include "engine/scene/scene_schema.h"

namespace engine {
namespace {

bool isKeyChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }

std::string joinPath(const std::vector<std::string>& path, std::size_t count) {
  std::string s;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) s += '.';
    s += path[i];
  }
  return s;
}

// 'a.b', or "the scene" for the empty path.
std::string quotedPath(const std::vector<std::string>& path, std::size_t count) {
  if (count == 0) return "the scene";
  std::string s(1, '\'');
  s += joinPath(path, count);
  s += '\'';
  return s;
}

ConfigError overrideError(const std::string& text, const std::string& message) {
  return ConfigError{"--set", 0, 0, text + ": " + message};
}

// Where a path goes wrong, or empty when `cur` (rebound along the way) reaches the parent of the
// last key and the last key may be set there.
std::string applyOne(YAML::Node root, const std::vector<std::string>& path, const YAML::Node& value,
                     const std::string& text, YamlReader& reader) {
  YAML::Node cur;
  cur.reset(root);
  // Where a node added to a map created on the way is reported: at the deepest node of the file.
  YAML::Mark inherited = root.Mark();
  const auto markOf = [&inherited](const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark() : inherited; };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string& key = path[i];
    const bool last = i + 1 == path.size();
    const std::string parentName = quotedPath(path, i);
    if (cur.IsMap()) {
      YAML::Node keyNode;
      YAML::Node child;
      bool found = false;
      for (auto it = cur.begin(); it != cur.end() && !found; ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == key) {
          keyNode.reset(it->first);
          child.reset(it->second);
          found = true;
        }
      }
      const std::vector<std::string> parentPath(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i));
      const KeyList known = keysAtPath(parentPath);
      if (!found) {
        bool isKnown = false;
        for (std::string_view k : known) isKnown = isKnown || k == key;
        if (!isKnown) return parentName + " has no key '" + key + "'" + closestKeyHint(key, known);
        const YAML::Mark mark = markOf(cur);
        if (!last) {
          // A map the schema knows (solver, contact, a thread's shape, ...) is created; a list is not.
          const std::vector<std::string> childPath(path.begin(),
                                                   path.begin() + static_cast<std::ptrdiff_t>(i + 1));
          if (keysAtPath(childPath).empty())
            return parentName + " has no '" + key +
                   "' in the file, and a path creates only maps, not lists (give the whole list: --set " +
                   joinPath(path, i + 1) + "=[...])";
          YAML::Node created(YAML::NodeType::Map);
          cur[key] = created;
          reader.addOverride(OverriddenNode{created, mark, text});
          cur.reset(created);
          continue;
        }
        cur[key] = value;
        reader.addOverride(OverriddenNode{value, mark, text});
        return {};
      }
      if (last) {
        const YAML::Mark mark = markOf(keyNode);
        cur[key] = value;
        reader.addOverride(OverriddenNode{value, mark, text});
        return {};
      }
      inherited = markOf(child);
      cur.reset(child);
    } else if (cur.IsSequence()) {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), index);
      if (ec != std::errc() || end != key.data() + key.size())
        return parentName + " is a list; '" + key + "' is not an index";
      if (index >= cur.size())
        return parentName + " has " + std::to_string(cur.size()) + (cur.size() == 1 ? " item" : " items") +
               "; index " + key + " is out of range";
      YAML::Node item = cur[index];
      if (last) {
        const YAML::Mark mark = markOf(item);
        cur[index] = value;
        reader.addOverride(OverriddenNode{value, mark, text});
        return {};
      }
      inherited = markOf(item);
      cur.reset(item);
    } else {
      return parentName + " is " + describeNode(cur) + ", not a map or a list, so it has no '" + key + "'";
    }
  }
  return "empty path";
}

}  // namespace

bool splitOverride(const std::string& text, std::vector<std::string>& path, std::string& value,
                   std::string* why) {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) return fail("expected key=value, e.g. thread.segments=40");
  const std::string key = text.substr(0, eq);
  if (key.empty()) return fail("the key before '=' is empty");
  path.clear();
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key.find('.', begin);
    const std::string part = key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (part.empty()) return fail("empty key in '" + key + "'");
    for (const char c : part)
      if (!isKeyChar(c))
        return fail(singleQuoted(part) + " is not a key (letters, digits, '_' and '-' only)");
    path.push_back(part);
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  value = text.substr(eq + 1);
  return true;
}

void applyOverrides(YAML::Node root, const std::vector<std::string>& overrides, YamlReader& reader,
                    std::vector<ConfigError>& errors) {
  for (const std::string& text : overrides) {
    std::vector<std::string> path;
    std::string valueText;
    std::string why;
    if (!splitOverride(text, path, valueText, &why)) {
      errors.push_back(overrideError(text, why));
      continue;
    }
    YAML::Node value;
    try {
      value = YAML::Load(valueText);
    } catch (const YAML::Exception& e) {
      errors.push_back(overrideError(text, "cannot parse the value as YAML: " + e.msg));
      continue;
    }
    const std::string problem = applyOne(root, path, value, text, reader);
    if (!problem.empty()) errors.push_back(overrideError(text, problem));
  }
}

}  // namespace engine
