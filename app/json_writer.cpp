#include "app/json_writer.h"

#include <cassert>
#include <cmath>
#include <cstdio>

namespace app {
namespace {

// Length of the valid UTF-8 sequence at s[i], or 0 if it is not valid (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8Length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned char lo = 0x80;
  unsigned char hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

std::string jsonQuote(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x80) {
      const std::size_t n = utf8Length(s, i);
      if (n == 0) {
        out += "\\ufffd";
        ++i;
      } else {
        out.append(s.substr(i, n));
        i += n;
      }
      continue;
    }
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
    ++i;
  }
  out += '"';
  return out;
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void JsonWriter::newline(std::size_t depth) {
  out_ += '\n';
  out_.append(2 * depth, ' ');
}

void JsonWriter::beforeValue() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (stack_.empty()) {
    assert(out_.empty() && "a JSON document has one top-level value");
    return;
  }
  Level& level = stack_.back();
  assert(!level.object && "a value in an object needs a key first");
  if (level.count > 0) out_ += level.compact ? ", " : ",";
  if (!level.compact) newline(stack_.size());
  ++level.count;
}

void JsonWriter::begin(bool object, bool compact) {
  beforeValue();
  const bool inCompact = !stack_.empty() && stack_.back().compact;
  out_ += object ? '{' : '[';
  stack_.push_back(Level{object, compact || inCompact, 0});
}

void JsonWriter::end(bool object) {
  assert(!stack_.empty() && stack_.back().object == object && !afterKey_);
  const Level level = stack_.back();
  stack_.pop_back();
  if (level.count > 0 && !level.compact) newline(stack_.size());
  out_ += object ? '}' : ']';
  if (stack_.empty()) out_ += '\n';
}

JsonWriter& JsonWriter::beginObject(bool compact) {
  begin(true, compact);
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  end(true);
  return *this;
}

JsonWriter& JsonWriter::beginArray(bool compact) {
  begin(false, compact);
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  end(false);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  assert(!stack_.empty() && stack_.back().object && !afterKey_);
  Level& level = stack_.back();
  if (level.count > 0) out_ += level.compact ? ", " : ",";
  if (!level.compact) newline(stack_.size());
  ++level.count;
  out_ += jsonQuote(name);
  out_ += ": ";
  afterKey_ = true;
  return *this;
}

JsonWriter& JsonWriter::string(std::string_view s) {
  beforeValue();
  out_ += jsonQuote(s);
  return *this;
}

JsonWriter& JsonWriter::number(double v) {
  beforeValue();
  out_ += jsonNumber(v);
  return *this;
}

JsonWriter& JsonWriter::integer(std::int64_t v) {
  beforeValue();
  out_ += std::to_string(v);
  return *this;
}

JsonWriter& JsonWriter::boolean(bool v) {
  beforeValue();
  out_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::null() {
  beforeValue();
  out_ += "null";
  return *this;
}

}  // namespace app
