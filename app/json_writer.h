#pragma once
// A small streaming JSON writer: objects and arrays with two-space indentation, strings escaped
// (invalid UTF-8 replaced by U+FFFD), doubles at full precision (%.17g) and non-finite numbers
// written as null.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace app {

class JsonWriter {
 public:
  // A compact container and everything inside it stays on one line.
  JsonWriter& beginObject(bool compact = false);
  JsonWriter& endObject();
  JsonWriter& beginArray(bool compact = false);
  JsonWriter& endArray();
  // The name of the next value in an object.
  JsonWriter& key(std::string_view name);

  JsonWriter& string(std::string_view s);
  JsonWriter& number(double v);
  JsonWriter& integer(std::int64_t v);
  JsonWriter& boolean(bool v);
  JsonWriter& null();

  // The document so far; complete once the outermost container is closed.
  const std::string& text() const { return out_; }
  bool complete() const { return stack_.empty() && !out_.empty(); }

 private:
  struct Level {
    bool object = false;
    bool compact = false;
    int count = 0;
  };
  void beforeValue();
  void begin(bool object, bool compact);
  void end(bool object);
  void newline(std::size_t depth);

  std::vector<Level> stack_;
  bool afterKey_ = false;
  std::string out_;
};

// s as a quoted JSON string.
std::string jsonQuote(std::string_view s);
// v as a JSON number with 17 significant digits, or null when it is not finite.
std::string jsonNumber(double v);

}  // namespace app
