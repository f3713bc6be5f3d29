#include "exercises/recording.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace exercises {
namespace {

namespace fs = std::filesystem;

class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("suturesim_recording_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// Targets that change every step in every bit-significant way (irrational-ish values).
InstrumentTargets targetsAt(std::int64_t step) {
  InstrumentTargets t;
  for (int i = 0; i < kInstrumentCount; ++i) {
    const double s = static_cast<double>(step) * 0.001 + i;
    t[static_cast<std::size_t>(i)].position = engine::Vec3(std::sin(s), std::cos(3 * s), s / 7);
    t[static_cast<std::size_t>(i)].orientation = engine::Quat(Eigen::AngleAxisd(s, engine::Vec3(1, 2, 3).normalized()));
    t[static_cast<std::size_t>(i)].jaw = 0.3 + 0.3 * std::sin(5 * s);
  }
  return t;
}

std::uint64_t hashAt(std::int64_t steps) { return 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(steps + 1); }

RecordingHeader testHeader() {
  RecordingHeader h;
  h.timeStep = 0.01;  // 100 steps a second: small files
  h.exercise = "frs-dome-knot";
  h.configText = "exercise: frs-dome-knot\nthread: {length: 0.15}\n\xc3\xa9\n";
  h.overrides = {"thread.segments=40", "time_limit=90"};
  h.initialStateHash = 0x0123456789ABCDEFull;
  return h;
}

// Writes `steps` steps; finished or left as after a crash.
void writeSession(const std::string& file, std::int64_t steps, bool finish) {
  RecordingWriter w(file, testHeader());
  ASSERT_TRUE(w.error().empty()) << w.error();
  for (std::int64_t i = 0; i < steps; ++i) ASSERT_TRUE(w.addStep(targetsAt(i), [&] { return hashAt(i + 1); }));
  if (finish) {
    ASSERT_TRUE(w.finish(hashAt(steps))) << w.error();
  }
}

std::string readBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RecordingRead readText(const std::string& bytes) {
  std::istringstream in(bytes);
  return readRecording(in, "x.rec");
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameTargets(const InstrumentTargets& a, const InstrumentTargets& b) {
  for (int i = 0; i < kInstrumentCount; ++i) {
    const InstrumentTarget &x = a[static_cast<std::size_t>(i)], &y = b[static_cast<std::size_t>(i)];
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(sameBits(x.position[c], y.position[c]));
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(sameBits(x.orientation.coeffs()[c], y.orientation.coeffs()[c]));
    EXPECT_TRUE(sameBits(x.jaw, y.jaw));
  }
}

TEST(Crc32, KnownValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const unsigned char*>(s), 9), 0xCBF43926u);
}

TEST_F(RecordingTest, RoundTripIsBitExact) {
  writeSession(path("a.rec"), 250, true);
  const RecordingRead r = readRecordingFile(path("a.rec"));
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_TRUE(r.recording);
  const Recording& rec = *r.recording;
  const RecordingHeader h = testHeader();
  EXPECT_TRUE(rec.complete);
  EXPECT_TRUE(sameBits(rec.header.timeStep, h.timeStep));
  EXPECT_EQ(rec.header.engineVersion, engineVersion());
  EXPECT_EQ(rec.header.exercise, h.exercise);
  EXPECT_EQ(rec.header.configText, h.configText);
  EXPECT_EQ(rec.header.overrides, h.overrides);
  EXPECT_EQ(rec.header.initialStateHash, h.initialStateHash);
  ASSERT_EQ(rec.steps.size(), 250u);
  for (std::size_t i = 0; i < rec.steps.size(); ++i) expectSameTargets(rec.steps[i], targetsAt(static_cast<std::int64_t>(i)));
  // A hash at every full second (100 steps) and at the end.
  ASSERT_EQ(rec.hashes.size(), 3u);
  const std::int64_t marks[] = {100, 200, 250};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(rec.hashes[i].steps, marks[i]);
    EXPECT_EQ(rec.hashes[i].hash, hashAt(marks[i]));
  }
  EXPECT_EQ(r.validBytes, fs::file_size(path("a.rec")));
}

TEST_F(RecordingTest, ExactSecondsNeedNoPartialChunk) {
  writeSession(path("b.rec"), 200, true);
  const RecordingRead r = readRecordingFile(path("b.rec"));
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.recording->hashes.size(), 2u);
  writeSession(path("c.rec"), 0, true);
  const RecordingRead empty = readRecordingFile(path("c.rec"));
  ASSERT_TRUE(empty.error.empty()) << empty.error;
  EXPECT_TRUE(empty.recording->steps.empty());
}

// The file is written as the session goes: after a crash every full second is on disk.
TEST_F(RecordingTest, UnfinishedSessionKeepsEveryFullSecond) {
  RecordingWriter w(path("live.rec"), testHeader());
  for (std::int64_t i = 0; i < 230; ++i) w.addStep(targetsAt(i), [&] { return hashAt(i + 1); });
  // Still open: read what is on disk now.
  const RecordingRead r = readRecordingFile(path("live.rec"));
  ASSERT_TRUE(r.recording);
  EXPECT_EQ(r.validSteps(), 200);
  EXPECT_FALSE(r.recording->complete);
  EXPECT_NE(r.error.find("without its end chunk"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("valid up to step 200 (t = 2.000 s)"), std::string::npos) << r.error;
}

// Cutting the file anywhere never crashes and gives back exactly the intact full chunks.
TEST_F(RecordingTest, TruncationAtEveryOffsetReportsTheValidPrefix) {
  writeSession(path("t.rec"), 250, true);
  const std::string bytes = readBytes(path("t.rec"));
  const RecordingRead whole = readText(bytes);
  ASSERT_TRUE(whole.error.empty());
  // Chunk ends, from the offsets of the intact prefixes of every cut.
  for (std::size_t cut = 0; cut < bytes.size(); cut += (cut < 400 ? 1 : 211)) {
    const RecordingRead r = readText(bytes.substr(0, cut));
    ASSERT_FALSE(r.error.empty()) << cut;
    EXPECT_EQ(r.error.find('\n'), std::string::npos);
    EXPECT_LE(r.validBytes, cut);
    if (!r.recording) continue;
    // Whole chunks only: full seconds of 100 steps, and the last 50.
    EXPECT_TRUE(r.validSteps() % 100 == 0 || r.validSteps() == 250) << cut;
    EXPECT_EQ(r.recording->header.configText, testHeader().configText);
    for (std::int64_t i = 0; i < r.validSteps(); i += 37)
      expectSameTargets(r.recording->steps[static_cast<std::size_t>(i)], targetsAt(i));
    char expected[64];
    std::snprintf(expected, sizeof expected, "valid up to step %lld (t = %.3f s)", static_cast<long long>(r.validSteps()),
                  static_cast<double>(r.validSteps()) * 0.01);
    EXPECT_NE(r.error.find(expected), std::string::npos) << r.error;
  }
  // A cut just after the second STEP chunk keeps exactly its 200 steps.
  std::uint32_t headLength = 0;
  std::memcpy(&headLength, bytes.data() + 16, 4);
  const std::size_t afterTwo = 12 + (12 + headLength) + 2 * (12 + 8 + 4 + 100 * 192 + 8);
  const RecordingRead two = readText(bytes.substr(0, afterTwo));
  EXPECT_EQ(two.validSteps(), 200);
  EXPECT_EQ(two.validBytes, afterTwo);
}

// A changed byte anywhere is detected, and everything before its chunk is still valid.
TEST_F(RecordingTest, SingleByteCorruptionIsDetected) {
  writeSession(path("c.rec"), 250, true);
  const std::string bytes = readBytes(path("c.rec"));
  // Chunk boundaries of the intact file: header 12 bytes, then each chunk's frame.
  std::vector<std::size_t> chunkStarts;
  std::vector<std::int64_t> stepsBefore;
  {
    std::size_t at = 12;
    std::int64_t steps = 0;
    while (at < bytes.size()) {
      chunkStarts.push_back(at);
      stepsBefore.push_back(steps);
      std::uint32_t length = 0;
      std::memcpy(&length, bytes.data() + at + 4, 4);
      if (std::memcmp(bytes.data() + at, "STEP", 4) == 0) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + at + 16, 4);
        steps += count;
      }
      at += 12 + length;
    }
    ASSERT_EQ(at, bytes.size());
    ASSERT_EQ(chunkStarts.size(), 5u);  // HEAD, 3 STEP, DONE
  }
  for (std::size_t at = 0; at < bytes.size(); at += (at < 300 ? 1 : 31)) {
    for (const int flip : {0x01, 0x80, 0xFF}) {
      std::string bad = bytes;
      bad[at] = static_cast<char>(static_cast<unsigned char>(bad[at]) ^ flip);
      const RecordingRead r = readText(bad);
      ASSERT_FALSE(r.error.empty()) << "byte " << at << " ^ " << flip << " not detected";
      if (at < 12) continue;
      std::size_t chunk = 0;
      while (chunk + 1 < chunkStarts.size() && chunkStarts[chunk + 1] <= at) ++chunk;
      EXPECT_EQ(r.validSteps(), stepsBefore[chunk]) << "byte " << at << ": " << r.error;
      EXPECT_EQ(r.validBytes, chunkStarts[chunk]) << "byte " << at;
      EXPECT_NE(r.error.find("byte " + std::to_string(chunkStarts[chunk]) + ":"), std::string::npos) << r.error;
    }
  }
}

TEST_F(RecordingTest, WrongMagicOrVersion) {
  writeSession(path("m.rec"), 10, true);
  const std::string bytes = readBytes(path("m.rec"));
  std::string notRec = bytes;
  notRec[1] = 'X';
  EXPECT_EQ(readText(notRec).error, "x.rec: byte 0: not a SutureSim recording (wrong magic bytes); nothing in it is usable");
  EXPECT_FALSE(readText(notRec).recording);
  std::string newer = bytes;
  newer[8] = 2;
  EXPECT_EQ(readText(newer).error,
            "x.rec: byte 8: recording format version 2, this build reads version 1; nothing in it is usable");
  EXPECT_EQ(readText("").error, "x.rec: byte 0: empty file, not a SutureSim recording; nothing in it is usable");
  EXPECT_NE(readText("exercise: frs-dome-knot\n").error.find("wrong magic"), std::string::npos);
  EXPECT_NE(readRecordingFile(path("none.rec")).error.find("cannot open"), std::string::npos);
}

TEST_F(RecordingTest, TrailingDataAfterTheEnd) {
  writeSession(path("e.rec"), 120, true);
  const RecordingRead r = readText(readBytes(path("e.rec")) + "x");
  EXPECT_NE(r.error.find("data after the end chunk; valid up to step 120 (t = 1.200 s)"), std::string::npos) << r.error;
  EXPECT_TRUE(r.recording->complete);
}

TEST_F(RecordingTest, UnwritablePath) {
  RecordingWriter w(path("no_dir/x.rec"), testHeader());
  EXPECT_NE(w.error().find("cannot create"), std::string::npos) << w.error();
  EXPECT_FALSE(w.addStep(targetsAt(0), [] { return std::uint64_t{0}; }));
}

}  // namespace
}  // namespace exercises
