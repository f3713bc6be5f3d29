#pragma once
// Session recordings (.rec): what a replay needs to redo a session bit for bit, namely the
// exercise config text, the engine version, the fixed time step and the instrument targets of
// every step, with the world's state hash once per second of simulated time to check a replay.
//
// Binary, little-endian. A 12-byte file header, then chunks:
//   file header: 89 'S' 'S' 'R' 'E' 'C' 0D 0A (PNG-style: catches 7-bit and newline mangling),
//                u16 format version (kRecordingFormatVersion), u16 0
//   chunk:       u32 type (ASCII 'HEAD', 'STEP', 'DONE'), u32 payload length, payload,
//                u32 CRC-32 (IEEE) of type, length and payload
//   HEAD (first, once): f64 time step [s], u32 instrument count, that many names, then the
//                engine version, the exercise (path or shipped name), the config text, u32 count
//                of --set overrides and the overrides (strings: u32 byte count + UTF-8), u64 the
//                state hash before the first step
//   STEP:        u64 first step index, u32 step count n, n x instruments x 8 f64 (tip x, y, z [m];
//                orientation w, x, y, z; jaw [rad]), u64 the state hash after the chunk's last step
//   DONE (last): u64 total step count
// The writer ends a STEP chunk every second of simulated time (round(1 / h) steps) and flushes
// it, so a crash loses at most the last second; the reader returns the valid prefix of a
// truncated or damaged file and says where it stops.

#include <cstdint>
#include <fstream>
#include <functional>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "exercises/instrument_target.h"

namespace exercises {

inline constexpr std::uint16_t kRecordingFormatVersion = 1;

// The version of this build's engine, as recorded by default: the release, the compiler and the
// instruction set (replays are bit-exact between builds that agree on all three).
std::string engineVersion();

struct RecordingHeader {
  double timeStep = 1e-3;                   ///< fixed step of the session [s]
  std::string engineVersion = exercises::engineVersion();
  std::string exercise;                     ///< as given on the command line (path or shipped name)
  std::string configText;                   ///< the exercise config file's text, verbatim
  std::vector<std::string> overrides;       ///< --set key=value, in order
  std::uint64_t initialStateHash = 0;       ///< World::stateHash() before the first step
};

struct StateHashMark {
  std::int64_t steps = 0;  ///< the hash is of the state after this many steps
  std::uint64_t hash = 0;
};

struct Recording {
  RecordingHeader header;
  std::vector<InstrumentTargets> steps;  ///< targets commanded for each step, in order
  std::vector<StateHashMark> hashes;     ///< one per STEP chunk
  bool complete = false;                 ///< the DONE chunk was read

  double duration() const { return static_cast<double>(steps.size()) * header.timeStep; }
};

class RecordingWriter {
 public:
  // Creates (or truncates) `path` and writes the header, flushed. Check error() before use.
  RecordingWriter(const std::string& path, const RecordingHeader& header);

  // Empty while every write succeeded, else what went wrong (the file's name and the reason).
  const std::string& error() const { return error_; }
  // Adds the targets that the step just taken used. At the end of each second of simulated time
  // it calls stateHash() for the state after this step and writes and flushes the chunk.
  // Returns false once writing has failed.
  bool addStep(const InstrumentTargets& targets, const std::function<std::uint64_t()>& stateHash);
  // Writes the steps since the last full second with the current state's hash, and the end
  // chunk; the writer is closed afterwards. Returns false if writing failed.
  bool finish(std::uint64_t stateHash);

  std::int64_t stepCount() const { return steps_; }
  int stepsPerChunk() const { return stepsPerChunk_; }

 private:
  void writeChunk(std::uint32_t type, const std::vector<unsigned char>& payload);
  void writeStepChunk(std::uint64_t stateHash);

  std::string path_;
  std::ofstream out_;
  std::string error_;
  int stepsPerChunk_ = 1;
  std::int64_t steps_ = 0;       ///< steps added
  std::int64_t chunkFirst_ = 0;  ///< first step of the pending chunk
  std::vector<InstrumentTargets> pending_;
  bool finished_ = false;
};

struct RecordingRead {
  // Set when the file header and the HEAD chunk are intact; then it holds every intact chunk
  // before the first problem.
  std::optional<Recording> recording;
  // Empty when the file is intact and complete; else one line naming the file, the byte offset,
  // the problem and how far the recording is valid (steps and simulated time).
  std::string error;
  std::uint64_t validBytes = 0;  ///< length of the intact prefix [bytes]

  std::int64_t validSteps() const { return recording ? static_cast<std::int64_t>(recording->steps.size()) : 0; }
};

// Reads a recording; `name` names it in errors. Never throws, whatever the bytes.
RecordingRead readRecording(std::istream& in, const std::string& name);
RecordingRead readRecordingFile(const std::string& path);

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), continued from `crc`.
std::uint32_t crc32(const unsigned char* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace exercises
