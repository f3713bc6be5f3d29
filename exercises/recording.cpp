#include "exercises/recording.h"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#ifndef SUTURESIM_VERSION
#define SUTURESIM_VERSION "unknown"
#endif

namespace exercises {
namespace {

constexpr std::array<unsigned char, 8> kMagic = {0x89, 'S', 'S', 'R', 'E', 'C', 0x0D, 0x0A};
constexpr std::size_t kFileHeaderSize = 12;
constexpr std::size_t kChunkOverhead = 12;  // type, length, CRC
constexpr std::size_t kValuesPerTarget = 8;
constexpr std::size_t kTargetBytes = kValuesPerTarget * 8;
constexpr std::size_t kStepBytes = kInstrumentCount * kTargetBytes;

using ChunkType = std::array<char, 4>;
constexpr ChunkType kHead = {'H', 'E', 'A', 'D'};
constexpr ChunkType kStep = {'S', 'T', 'E', 'P'};
constexpr ChunkType kDone = {'D', 'O', 'N', 'E'};

constexpr std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> kCrcTable = makeCrcTable();

class ByteWriter {
 public:
  std::vector<unsigned char> bytes;
  void u16(std::uint16_t v) { uint(v, 2); }
  void u32(std::uint32_t v) { uint(v, 4); }
  void u64(std::uint64_t v) { uint(v, 8); }
  void f64(double v) {
    std::uint64_t u = 0;
    std::memcpy(&u, &v, 8);
    u64(u);
  }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }

 private:
  void uint(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
};

// Reads from a payload; a read past its end sets failed() and returns zeros.
class ByteReader {
 public:
  explicit ByteReader(const std::vector<unsigned char>& b) : b_(b) {}
  bool failed() const { return failed_; }
  bool atEnd() const { return pos_ == b_.size(); }
  std::size_t remaining() const { return b_.size() - pos_; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(uint(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(uint(4)); }
  std::uint64_t u64() { return uint(8); }
  double f64() {
    const std::uint64_t u = u64();
    double v = 0;
    std::memcpy(&v, &u, 8);
    return v;
  }
  std::string str() {
    const std::uint32_t n = u32();
    if (failed_ || n > remaining()) {
      failed_ = true;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    return s;
  }

 private:
  std::uint64_t uint(int n) {
    if (failed_ || remaining() < static_cast<std::size_t>(n)) {
      failed_ = true;
      return 0;
    }
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  const std::vector<unsigned char>& b_;
  std::size_t pos_ = 0;
  bool failed_ = false;
};

std::uint32_t readU32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::string typeText(const unsigned char* p) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const unsigned char c = p[i];
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      s += buf;
    }
  }
  return s;
}

bool isType(const unsigned char* p, const ChunkType& t) { return std::memcmp(p, t.data(), 4) == 0; }

void writeTarget(ByteWriter& w, const InstrumentTarget& t) {
  for (int i = 0; i < 3; ++i) w.f64(t.position[i]);
  w.f64(t.orientation.w());
  w.f64(t.orientation.x());
  w.f64(t.orientation.y());
  w.f64(t.orientation.z());
  w.f64(t.jaw);
}

InstrumentTarget readTarget(ByteReader& r) {
  InstrumentTarget t;
  for (int i = 0; i < 3; ++i) t.position[i] = r.f64();
  const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
  t.orientation = engine::Quat(w, x, y, z);
  t.jaw = r.f64();
  return t;
}

}  // namespace

std::string engineVersion() {
  const std::string isa = SUTURESIM_ISA;
  return std::string(SUTURESIM_VERSION) + " (" + SUTURESIM_COMPILER + ", -march=" + (isa.empty() ? "default" : isa) + ")";
}

std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc) {
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = kCrcTable[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

// ---- writer

RecordingWriter::RecordingWriter(const std::string& path, const RecordingHeader& header) : path_(path) {
  if (!(header.timeStep > 0) || !std::isfinite(header.timeStep)) {
    error_ = path + ": the time step must be a positive number of seconds";
    return;
  }
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) {
    error_ = "cannot create '" + path + "': " + std::strerror(errno);
    return;
  }
  const double perSecond = std::round(1 / header.timeStep);
  stepsPerChunk_ = perSecond < 1 ? 1 : perSecond > 1e7 ? 10000000 : static_cast<int>(perSecond);

  ByteWriter file;
  file.bytes.assign(kMagic.begin(), kMagic.end());
  file.u16(kRecordingFormatVersion);
  file.u16(0);
  out_.write(reinterpret_cast<const char*>(file.bytes.data()), static_cast<std::streamsize>(file.bytes.size()));

  ByteWriter head;
  head.f64(header.timeStep);
  head.u32(kInstrumentCount);
  for (std::string_view name : kInstrumentNames) head.str(std::string(name));
  head.str(header.engineVersion);
  head.str(header.exercise);
  head.str(header.configText);
  head.u32(static_cast<std::uint32_t>(header.overrides.size()));
  for (const std::string& o : header.overrides) head.str(o);
  head.u64(header.initialStateHash);
  writeChunk(0, head.bytes);
  pending_.reserve(static_cast<std::size_t>(stepsPerChunk_));
}

void RecordingWriter::writeChunk(std::uint32_t type, const std::vector<unsigned char>& payload) {
  if (!error_.empty()) return;
  const ChunkType& t = type == 0 ? kHead : type == 1 ? kStep : kDone;
  ByteWriter frame;
  frame.bytes.assign(t.begin(), t.end());
  frame.u32(static_cast<std::uint32_t>(payload.size()));
  std::uint32_t crc = crc32(frame.bytes.data(), frame.bytes.size());
  crc = crc32(payload.data(), payload.size(), crc);
  ByteWriter tail;
  tail.u32(crc);
  out_.write(reinterpret_cast<const char*>(frame.bytes.data()), static_cast<std::streamsize>(frame.bytes.size()));
  out_.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  out_.write(reinterpret_cast<const char*>(tail.bytes.data()), 4);
  // Each chunk reaches the operating system at once: a crash of the program loses no chunk.
  out_.flush();
  if (!out_) error_ = "cannot write '" + path_ + "': " + std::strerror(errno);
}

void RecordingWriter::writeStepChunk(std::uint64_t stateHash) {
  ByteWriter w;
  w.bytes.reserve(24 + pending_.size() * kStepBytes);
  w.u64(static_cast<std::uint64_t>(chunkFirst_));
  w.u32(static_cast<std::uint32_t>(pending_.size()));
  for (const InstrumentTargets& step : pending_)
    for (const InstrumentTarget& t : step) writeTarget(w, t);
  w.u64(stateHash);
  writeChunk(1, w.bytes);
  chunkFirst_ = steps_;
  pending_.clear();
}

bool RecordingWriter::addStep(const InstrumentTargets& targets, const std::function<std::uint64_t()>& stateHash) {
  if (!error_.empty() || finished_) return false;
  pending_.push_back(targets);
  ++steps_;
  if (static_cast<int>(pending_.size()) == stepsPerChunk_) writeStepChunk(stateHash());
  return error_.empty();
}

bool RecordingWriter::finish(std::uint64_t stateHash) {
  if (!error_.empty() || finished_) return false;
  if (!pending_.empty()) writeStepChunk(stateHash);
  ByteWriter done;
  done.u64(static_cast<std::uint64_t>(steps_));
  writeChunk(2, done.bytes);
  finished_ = true;
  out_.close();
  if (!out_ && error_.empty()) error_ = "cannot close '" + path_ + "': " + std::strerror(errno);
  return error_.empty();
}

// ---- reader

namespace {

class RecordingParser {
 public:
  RecordingParser(std::istream& in, const std::string& name) : in_(in), name_(name) {}

  RecordingRead parse() {
    in_.seekg(0, std::ios::end);
    const std::streamoff end = in_.tellg();
    in_.seekg(0, std::ios::beg);
    if (end < 0 || !in_) return fail(0, "cannot read the file");
    size_ = static_cast<std::uint64_t>(end);

    unsigned char header[kFileHeaderSize] = {};
    const std::size_t got = readBytes(header, kFileHeaderSize);
    const std::size_t magicBytes = got < kMagic.size() ? got : kMagic.size();
    if (got == 0) return fail(0, "empty file, not a SutureSim recording");
    if (std::memcmp(header, kMagic.data(), magicBytes) != 0)
      return fail(0, "not a SutureSim recording (wrong magic bytes)");
    if (got < kFileHeaderSize) return fail(got, "truncated inside the file header");
    const unsigned version = static_cast<unsigned>(header[8] | header[9] << 8);
    if (version != kRecordingFormatVersion)
      return fail(8, "recording format version " + std::to_string(version) + ", this build reads version " +
                         std::to_string(kRecordingFormatVersion));
    if (header[10] != 0 || header[11] != 0) return fail(10, "corrupt file header (reserved bytes are not zero)");
    offset_ = kFileHeaderSize;
    read_.validBytes = offset_;

    std::vector<unsigned char> payload;
    while (true) {
      const std::uint64_t chunkStart = offset_;
      const std::uint64_t remaining = size_ - offset_;
      if (remaining == 0) {
        if (!read_.recording) return fail(chunkStart, "no header chunk");
        return fail(chunkStart, "ends without its end chunk (the session did not finish, or the file was cut)");
      }
      unsigned char frame[8];
      if (remaining < 8 || readBytes(frame, 8) != 8) return fail(chunkStart, "truncated inside a chunk header");
      const std::uint32_t length = readU32(frame + 4);
      if (length > remaining - 8 || remaining - 8 - length < 4)
        return fail(chunkStart, "the " + typeText(frame) + " chunk here needs " + std::to_string(length + 12ull) +
                                    " bytes but only " + std::to_string(remaining) +
                                    " remain (truncated, or a corrupt length)");
      payload.resize(length);
      unsigned char crcBytes[4];
      if (readBytes(payload.data(), length) != length || readBytes(crcBytes, 4) != 4)
        return fail(chunkStart, "cannot read the chunk");
      std::uint32_t crc = crc32(frame, 8);
      crc = crc32(payload.data(), payload.size(), crc);
      if (crc != readU32(crcBytes))
        return fail(chunkStart, "checksum mismatch in the chunk here (corrupt data)");
      offset_ = chunkStart + 8 + length + 4;

      std::string problem;
      if (!read_.recording && !isType(frame, kHead)) {
        problem = "the first chunk is '" + typeText(frame) + "', not the header chunk 'HEAD'";
      } else if (isType(frame, kHead)) {
        problem = read_.recording ? "a second header chunk" : parseHead(payload);
      } else if (isType(frame, kStep)) {
        problem = parseStep(payload);
      } else if (isType(frame, kDone)) {
        problem = parseDone(payload);
      } else {
        problem = "unknown chunk type '" + typeText(frame) + "'";
      }
      if (!problem.empty()) return fail(chunkStart, problem);
      read_.validBytes = offset_;
      if (read_.recording->complete) {
        if (offset_ != size_) return fail(offset_, "data after the end chunk");
        return std::move(read_);
      }
    }
  }

 private:
  std::size_t readBytes(unsigned char* out, std::size_t n) {
    in_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n));
    const std::streamsize got = in_.gcount();
    if (!in_) in_.clear();
    return got < 0 ? 0 : static_cast<std::size_t>(got);
  }

  std::string parseHead(const std::vector<unsigned char>& payload) {
    ByteReader r(payload);
    Recording rec;
    rec.header.timeStep = r.f64();
    const std::uint32_t instruments = r.u32();
    if (r.failed()) return "malformed header chunk";
    if (instruments != kInstrumentCount)
      return "recorded with " + std::to_string(instruments) + " instruments, this build has " +
             std::to_string(kInstrumentCount);
    for (std::string_view expected : kInstrumentNames) {
      const std::string name = r.str();
      if (r.failed()) return "malformed header chunk";
      if (name != expected)
        return "recorded instrument '" + name + "' where this build has '" + std::string(expected) + "'";
    }
    rec.header.engineVersion = r.str();
    rec.header.exercise = r.str();
    rec.header.configText = r.str();
    const std::uint32_t overrides = r.u32();
    for (std::uint32_t i = 0; i < overrides && !r.failed(); ++i) rec.header.overrides.push_back(r.str());
    rec.header.initialStateHash = r.u64();
    if (r.failed() || !r.atEnd()) return "malformed header chunk";
    if (!(rec.header.timeStep > 0) || !std::isfinite(rec.header.timeStep))
      return "malformed header chunk (the time step is not a positive number)";
    read_.recording = std::move(rec);
    return {};
  }

  std::string parseStep(const std::vector<unsigned char>& payload) {
    ByteReader r(payload);
    Recording& rec = *read_.recording;
    const std::uint64_t first = r.u64();
    const std::uint32_t count = r.u32();
    if (r.failed() || r.remaining() != static_cast<std::uint64_t>(count) * kStepBytes + 8)
      return "malformed step chunk (its length does not match its step count)";
    if (first != rec.steps.size())
      return "step chunk starts at step " + std::to_string(first) + ", expected step " +
             std::to_string(rec.steps.size());
    if (count == 0) return "empty step chunk";
    rec.steps.reserve(rec.steps.size() + count);
    for (std::uint32_t s = 0; s < count; ++s) {
      InstrumentTargets step;
      for (InstrumentTarget& t : step) t = readTarget(r);
      rec.steps.push_back(step);
    }
    rec.hashes.push_back(StateHashMark{static_cast<std::int64_t>(rec.steps.size()), r.u64()});
    return {};
  }

  std::string parseDone(const std::vector<unsigned char>& payload) {
    ByteReader r(payload);
    const std::uint64_t total = r.u64();
    if (r.failed() || !r.atEnd()) return "malformed end chunk";
    if (total != read_.recording->steps.size())
      return "the end chunk counts " + std::to_string(total) + " steps, the file holds " +
             std::to_string(read_.recording->steps.size());
    read_.recording->complete = true;
    return {};
  }

  RecordingRead fail(std::uint64_t at, const std::string& problem) {
    std::string valid;
    if (!read_.recording) {
      valid = "nothing in it is usable";
    } else {
      const Recording& rec = *read_.recording;
      char buf[96];
      std::snprintf(buf, sizeof buf, "valid up to step %zu (t = %.3f s)", rec.steps.size(), rec.duration());
      valid = buf;
    }
    read_.error = name_ + ": byte " + std::to_string(at) + ": " + problem + "; " + valid;
    return std::move(read_);
  }

  std::istream& in_;
  std::string name_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  RecordingRead read_;
};

}  // namespace

RecordingRead readRecording(std::istream& in, const std::string& name) { return RecordingParser(in, name).parse(); }

RecordingRead readRecordingFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    RecordingRead r;
    r.error = path + ": cannot open the recording: " + std::strerror(errno);
    return r;
  }
  return readRecording(in, path);
}

}  // namespace exercises
