#pragma once
// Typed reading of YAML nodes that turns every problem into a ConfigError at the node's
// line:column instead of throwing, and keeps going so that all problems are reported.
// Internal to the scene library: the public headers do not include yaml-cpp.

#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/math/types.h"
#include "engine/scene/config_error.h"

namespace engine {

using KeyList = std::span<const std::string_view>;

// A node that a --set override put in place of the file's node. Problems inside it are reported
// at the place in the file that it replaced.
struct OverriddenNode {
  YAML::Node node;
  YAML::Mark mark;   ///< where the replaced key (or list item) is in the file
  std::string text;  ///< the override as given, "path=value"
};

class YamlReader {
 public:
  YamlReader(std::string file, std::vector<ConfigError>& errors);

  const std::string& file() const { return file_; }
  int errorCount() const { return static_cast<int>(errors_.size()); }
  void addOverride(OverriddenNode o) { overrides_.push_back(std::move(o)); }

  // The override enclosing the node being read; lets a check that runs later report a problem
  // at the same place as it would have been reported while reading.
  using Context = const OverriddenNode*;
  Context context() const { return active_.empty() ? nullptr : active_.back(); }

  // Records a problem at the node (or at the key that a --set override replaced).
  void error(const YAML::Node& node, const std::string& message) { error(context(), node, message); }
  void error(Context context, const YAML::Node& node, const std::string& message);

  // Calls visit(key, value) for every entry of a map; a non-map, a non-scalar key, a duplicate
  // key and a key missing from `keys` are errors. `what` names the map in messages.
  void forEachEntry(const YAML::Node& map, std::string_view what, KeyList keys,
                    const std::function<void(const std::string& key, const YAML::Node& value)>& visit);
  // A map whose `type` key (one of typeNames) decides which keys it may have: reads the type first,
  // then calls visit(key, value) for every other entry. A key missing from allKeys, one that
  // keysFor(type) lacks and a missing key of requiredFor(type) are errors. Returns the type's index,
  // or -1 when it is missing or invalid (then only allKeys and `type` itself are checked).
  int forEachTypedEntry(const YAML::Node& map, std::string_view what, KeyList typeNames, KeyList allKeys,
                        KeyList (*keysFor)(int), KeyList (*requiredFor)(int),
                        const std::function<void(const std::string& key, const YAML::Node& value)>& visit);
  // Calls visit(index, item) for every item of a list; a non-list is an error.
  void forEachItem(const YAML::Node& list, std::string_view what,
                   const std::function<void(int index, const YAML::Node& item)>& visit);
  // Reports every key of `required` that the map lacks.
  void requireKeys(const YAML::Node& map, std::string_view what, KeyList required);

  // Each reader leaves `out` unchanged and records an error when the node does not fit.
  bool readReal(const YAML::Node& node, std::string_view what, Real& out);
  // A number that must also satisfy ok(); otherwise "<what> must <rule>, got ..." is recorded.
  bool readReal(const YAML::Node& node, std::string_view what, Real& out, bool (*ok)(Real),
                std::string_view rule);
  bool readInt(const YAML::Node& node, std::string_view what, int& out);
  // An integer in [min, max].
  bool readInt(const YAML::Node& node, std::string_view what, int& out, int min, int max);
  bool readBool(const YAML::Node& node, std::string_view what, bool& out);
  bool readString(const YAML::Node& node, std::string_view what, std::string& out);
  bool readVec3(const YAML::Node& node, std::string_view what, Vec3& out);
  // One of `choices`; out is its index.
  bool readChoice(const YAML::Node& node, std::string_view what, KeyList choices, int& out);

 private:
  const OverriddenNode* overrideOf(const YAML::Node& node) const;
  void visitChild(const YAML::Node& child, const std::function<void()>& visit);
  void forEachKeyedEntry(const YAML::Node& map, std::string_view what, KeyList keys,
                         const std::function<void(const YAML::Node& keyNode, const std::string& key,
                                                  const YAML::Node& value)>& visit);

  std::string file_;
  std::vector<ConfigError>& errors_;
  std::vector<OverriddenNode> overrides_;
  std::vector<const OverriddenNode*> active_;  ///< overrides enclosing the node being read
};

// The key node of a map's entry `key` (for errors about the key rather than its value); a null
// node when the map has no such key.
YAML::Node findKey(const YAML::Node& map, std::string_view key);
// A decimal integer with an optional sign, the whole of s.
bool parseInteger(std::string_view s, int& out);
// Rules for readReal.
inline bool isPositive(Real v) { return v > 0; }
inline bool isNonNegative(Real v) { return v >= 0; }

// 'word', for messages.
std::string singleQuoted(std::string_view word);
// "a map", "a list", "nothing" or the quoted scalar, for messages.
std::string describeNode(const YAML::Node& node);
// " (did you mean 'x'?)" when a key of `keys` is a small edit away from `word`, else empty.
std::string closestKeyHint(std::string_view word, KeyList keys);
// "a, b or c".
std::string joinChoices(KeyList keys);
// Reads and parses a YAML file; a missing file or a syntax error is recorded in errors.
bool loadYamlFile(const std::string& path, std::string_view what, YAML::Node& out,
                  std::vector<ConfigError>& errors);
// 1-based line/column of a 0-based yaml-cpp mark (0 when the mark is unset).
ConfigError errorAtMark(const std::string& file, const YAML::Mark& mark, std::string message);

}  // namespace engine
