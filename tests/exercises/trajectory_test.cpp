#include "exercises/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/math/so3.h"

namespace exercises {
namespace {

using engine::Quat;
using engine::Vec3;

std::string allErrors(const TrajectoryLoad& load) {
  std::string s;
  for (const engine::ConfigError& e : load.errors) s += e.str() + "\n";
  return s;
}

Trajectory parseOk(const std::string& text) {
  TrajectoryLoad load = parseTrajectory(text, "t.yaml");
  EXPECT_TRUE(load.errors.empty()) << allErrors(load);
  if (!load.trajectory) return Trajectory({});
  return std::move(*load.trajectory);
}

// The only error is at line:column and its message contains `fragment`.
void expectError(const std::string& text, int line, int column, const std::string& fragment) {
  const TrajectoryLoad load = parseTrajectory(text, "t.yaml");
  EXPECT_FALSE(load.trajectory);
  ASSERT_EQ(load.errors.size(), 1u) << allErrors(load);
  const engine::ConfigError& e = load.errors[0];
  EXPECT_EQ(e.file, "t.yaml");
  EXPECT_EQ(e.line, line) << e.str();
  EXPECT_EQ(e.column, column) << e.str();
  EXPECT_NE(e.message.find(fragment), std::string::npos) << e.str();
}

// Four uneven keys of the left driver that move and turn about changing axes.
const char* const kFourKeys = R"(keyframes:
  - {time: 0.0, instrument: left_driver, position: [0, 0, 0], orientation: {axis: [0, 0, 1], angle: 0}, jaw: 0.6}
  - {time: 0.7, instrument: left_driver, position: [0.01, 0.02, 0], orientation: {axis: [0, 0, 1], angle: 0.8}, jaw: 0.1}
  - {time: 1.0, instrument: right_driver, position: [0, 0, 0.1], orientation: {quaternion: [1, 0, 0, 0]}, jaw: 0.3}
  - {time: 1.5, instrument: left_driver, position: [0.03, 0.01, 0.02], orientation: {axis: [1, 1, 0], angle: 1.2}, jaw: 0.0}
  - {time: 3.0, instrument: left_driver, position: [0.0, -0.01, 0.05], orientation: {quaternion: [0.7071, 0, 0.7071, 0]}, jaw: 0.5}
)";

// Body-frame angular velocity of q at t by central differences [rad/s].
Vec3 angularVelocity(const Trajectory& tr, double t, double h) {
  const Quat a = tr.sample(Instrument::LeftDriver, t - h).orientation;
  const Quat b = tr.sample(Instrument::LeftDriver, t + h).orientation;
  return engine::logQuat(a.conjugate() * b) / (2 * h);
}

TEST(Trajectory, HitsEveryKeyExactly) {
  const Trajectory tr = parseOk(kFourKeys);
  ASSERT_EQ(tr.keyframes(Instrument::LeftDriver).size(), 4u);
  for (const Keyframe& k : tr.keyframes(Instrument::LeftDriver)) {
    const InstrumentTarget s = tr.sample(Instrument::LeftDriver, k.time);
    EXPECT_EQ(s.position, k.target.position) << k.time;
    EXPECT_EQ(s.jaw, k.target.jaw) << k.time;
    // Same rotation (q and -q are one rotation).
    EXPECT_NEAR(std::abs(s.orientation.dot(k.target.orientation)), 1.0, 1e-15) << k.time;
  }
  EXPECT_EQ(tr.sample(Instrument::RightDriver, 1.0).position, Vec3(0, 0, 0.1));
}

TEST(Trajectory, HeldBeforeTheFirstAndAfterTheLastKey) {
  const Trajectory tr = parseOk(kFourKeys);
  const InstrumentTarget last = tr.keyframes(Instrument::LeftDriver).back().target;
  const InstrumentTarget after = tr.sample(Instrument::LeftDriver, 10.0);
  EXPECT_EQ(after.position, last.position);
  EXPECT_EQ(after.jaw, last.jaw);
  EXPECT_EQ(tr.sample(Instrument::RightDriver, 0.0).jaw, 0.3);
  EXPECT_DOUBLE_EQ(tr.endTime(), 3.0);
  // Instruments without keyframes keep the caller's targets.
  InstrumentTargets targets;
  targets[2].jaw = 0.42;
  tr.sample(1.2, targets);
  EXPECT_EQ(targets[2].jaw, 0.42);
  EXPECT_EQ(targets[1].position, Vec3(0, 0, 0.1));
}

// Left and right one-sided differences agree at every key: C1 in position, jaw and rotation.
TEST(Trajectory, ContinuouslyDifferentiableAtKeys) {
  const Trajectory tr = parseOk(kFourKeys);
  const double h = 1e-6;
  for (const Keyframe& k : tr.keyframes(Instrument::LeftDriver)) {
    const double t = k.time;
    const InstrumentTarget m = tr.sample(Instrument::LeftDriver, t - h), c = tr.sample(Instrument::LeftDriver, t),
                           p = tr.sample(Instrument::LeftDriver, t + h);
    const Vec3 left = (c.position - m.position) / h, right = (p.position - c.position) / h;
    EXPECT_LT((left - right).norm(), 1e-4) << "position at " << t << ": " << left.transpose() << " vs "
                                           << right.transpose();
    EXPECT_NEAR((c.jaw - m.jaw) / h, (p.jaw - c.jaw) / h, 1e-4) << "jaw at " << t;
    const Vec3 wl = engine::logQuat(m.orientation.conjugate() * c.orientation) / h;
    const Vec3 wr = engine::logQuat(c.orientation.conjugate() * p.orientation) / h;
    EXPECT_LT((wl - wr).norm(), 1e-4) << "angular velocity at " << t << ": " << wl.transpose() << " vs "
                                      << wr.transpose();
  }
}

// The motion really moves between keys: at an inner key a coordinate that keeps going has the
// Catmull-Rom tangent (the slope of the parabola through its neighbours), one that turns back
// there (y) or starts there (z) has none, and the angular velocity there is not zero.
TEST(Trajectory, InnerKeysHaveCatmullRomTangentsUnlessACoordinateTurns) {
  const Trajectory tr = parseOk(kFourKeys);
  const double h = 1e-6, t = 0.7;
  const Vec3 v = (tr.sample(Instrument::LeftDriver, t + h).position - tr.sample(Instrument::LeftDriver, t - h).position) /
                 (2 * h);
  const Vec3 before = Vec3(0.01, 0.02, 0) / 0.7, after = (Vec3(0.03, 0.01, 0.02) - Vec3(0.01, 0.02, 0)) / 0.8;
  EXPECT_NEAR(v.x(), (before.x() * 0.8 + after.x() * 0.7) / 1.5, 1e-6);
  EXPECT_NEAR(v.y(), 0, 1e-6);
  EXPECT_NEAR(v.z(), 0, 1e-6);
  EXPECT_GT(angularVelocity(tr, t, h).norm(), 0.1);
  // Zero rates at the first and last keys.
  EXPECT_LT(angularVelocity(tr, 3.0 - 1e-7, 1e-7).norm(), 1e-3);
}

// Keys far apart in time after a quick move: Catmull-Rom's tangent at the arrival (the parabola
// through a long hold) would carry the tip 4 cm past the key it was sent to and back. A repeated
// key holds the instrument still, and no coordinate leaves the range of the two keys around it.
TEST(Trajectory, ARepeatedKeyHoldsAndNothingOvershoots) {
  const Trajectory tr = parseOk(R"(keyframes:
  - {time: 0.0, instrument: left_driver, position: [0, 0, 0], orientation: {axis: [0, 0, 1], angle: 0}, jaw: 0.6}
  - {time: 0.5, instrument: left_driver, position: [0.03, 0, 0.01], orientation: {axis: [0, 0, 1], angle: 1.0}, jaw: 0.6}
  - {time: 5.0, instrument: left_driver, position: [0.03, 0, 0.01], orientation: {axis: [0, 0, 1], angle: 1.0}, jaw: 0.0}
  - {time: 5.6, instrument: left_driver, position: [0.02, 0.01, 0.04], orientation: {axis: [0, 0, 1], angle: 0.2}, jaw: 0.0}
  - {time: 6.0, instrument: left_driver, position: [0.025, 0.012, 0.05], orientation: {axis: [0, 0, 1], angle: 0.3}, jaw: 0.0}
)");
  const std::vector<Keyframe>& keys = tr.keyframes(Instrument::LeftDriver);
  for (double t = 0.5; t <= 5.0; t += 0.01) {
    const InstrumentTarget s = tr.sample(Instrument::LeftDriver, t);
    EXPECT_LT((s.position - keys[1].target.position).norm(), 1e-15) << t;  // rounding of the Hermite basis
    EXPECT_NEAR(std::abs(s.orientation.dot(keys[1].target.orientation)), 1.0, 1e-12) << t;
  }
  for (std::size_t k = 0; k + 1 < keys.size(); ++k)
    for (int i = 0; i <= 100; ++i) {
      const double t = keys[k].time + (keys[k + 1].time - keys[k].time) * i / 100;
      const Vec3 p = tr.sample(Instrument::LeftDriver, t).position;
      const Vec3 lo = keys[k].target.position.cwiseMin(keys[k + 1].target.position);
      const Vec3 hi = keys[k].target.position.cwiseMax(keys[k + 1].target.position);
      EXPECT_TRUE((p.array() >= lo.array() - 1e-15).all() && (p.array() <= hi.array() + 1e-15).all())
          << "t = " << t << ": " << p.transpose();
    }
}

// Keys 30 degrees apart round a circle: the monotone tangents keep the path within 0.5% of the
// radius (measured 0.17%, as with plain Catmull-Rom: a coordinate turns back only at keys where
// its Catmull-Rom slope is zero anyway).
TEST(Trajectory, KeysRoundACircleStayNearIt) {
  std::string text = "keyframes:\n";
  const double r = 0.01;
  for (int k = 0; k <= 24; ++k) {
    const double a = 2 * 3.14159265358979 * k / 12;
    char line[256];
    std::snprintf(line, sizeof line,
                  "  - {time: %.3f, instrument: left_driver, position: [%.9f, %.9f, 0], orientation: {axis: [0, 0, 1], "
                  "angle: 0}, jaw: 0}\n",
                  0.1 * k, r * std::cos(a), r * std::sin(a));
    text += line;
  }
  const Trajectory tr = parseOk(text);
  double worst = 0;
  for (double t = 0.2; t <= 2.2; t += 0.001)
    worst = std::max(worst, std::abs(tr.sample(Instrument::LeftDriver, t).position.norm() - r));
  EXPECT_LT(worst, 0.005 * r);
}

TEST(Trajectory, SmoothstepJaw) {
  const Trajectory tr = parseOk(kFourKeys);
  // Half way between 0.6 at t = 0 and 0.1 at t = 0.7.
  EXPECT_NEAR(tr.sample(Instrument::LeftDriver, 0.35).jaw, 0.35, 1e-12);
  EXPECT_NEAR(tr.sample(Instrument::LeftDriver, 0.175).jaw, 0.6 - 0.5 * (3 * 0.0625 - 2 * 0.015625), 1e-12);
}

TEST(Trajectory, QuaternionsAndAxisAngleAgree) {
  const Trajectory a = parseOk(
      "keyframes:\n  - {time: 0, instrument: scissors, position: [0, 0, 0], orientation: {axis: [0, 2, 0], angle: 1.0}, jaw: 0}\n");
  const Trajectory b = parseOk(
      "keyframes:\n  - {time: 0, instrument: scissors, position: [0, 0, 0], orientation: {quaternion: [0.8775825618903728, 0, "
      "0.479425538604203, 0]}, jaw: 0}\n");
  EXPECT_NEAR(a.sample(Instrument::Scissors, 0).orientation.angularDistance(b.sample(Instrument::Scissors, 0).orientation),
              0, 1e-12);
}

TEST(TrajectoryErrors, UnknownInstrument) {
  expectError("keyframes:\n  - {time: 0, instrument: left_drivr, position: [0, 0, 0], orientation: {axis: [0, 0, 1], "
              "angle: 0}, jaw: 0}\n",
              2, 27, "unknown keyframes[0].instrument 'left_drivr'; expected left_driver, right_driver or scissors");
}

TEST(TrajectoryErrors, TimesMustIncreasePerInstrument) {
  expectError(R"(keyframes:
  - {time: 1, instrument: left_driver, position: [0, 0, 0], orientation: {axis: [0, 0, 1], angle: 0}, jaw: 0}
  - {time: 0.5, instrument: right_driver, position: [0, 0, 0], orientation: {axis: [0, 0, 1], angle: 0}, jaw: 0}
  - time: 1
    instrument: left_driver
    position: [0, 0, 0]
    orientation: {axis: [0, 0, 1], angle: 0}
    jaw: 0
)",
              4, 11, "keyframes[2].time 1 s must be greater than the previous left_driver keyframe's 1 s (keyframes[0])");
}

TEST(TrajectoryErrors, MissingFields) {
  expectError("keyframes:\n  - {time: 0, instrument: scissors, orientation: {axis: [0, 0, 1], angle: 0}}\n", 2, 5,
              "missing required keys 'position' and 'jaw' in keyframes[0]");
  expectError("keyframes:\n  - {time: 0, instrument: scissors, position: [0, 0, 0], orientation: {axis: [0, 0, 1]}, jaw: 0}\n",
              2, 71, "has 'axis' but no 'angle'");
  expectError("keyframes: []\n", 1, 12, "keyframes is empty");
}

TEST(TrajectoryErrors, WrongTypes) {
  expectError("keyframes:\n  - {time: soon, instrument: scissors, position: [0, 0, 0], orientation: {axis: [0, 0, 1], "
              "angle: 0}, jaw: 0}\n",
              2, 12, "keyframes[0].time must be a number, got 'soon'");
  expectError("keyframes:\n  - {time: 0, instrument: scissors, position: [0, 0], orientation: {axis: [0, 0, 1], "
              "angle: 0}, jaw: 0}\n",
              2, 47, "keyframes[0].position must be a list of 3 numbers");
  expectError("keyframes:\n  - {time: 0, instrument: scissors, position: [0, 0, 0], orientation: {quaternion: [1, 1, 0, 0]}, "
              "jaw: 0}\n",
              2, 84, "must be a unit quaternion");
  expectError("keyframes:\n  - {time: 0, instrument: scissors, position: [0, 0, 0], orientation: {axis: [0, 0, 1], "
              "angle: 0}, jaw: 2}\n",
              2, 105, "jaw must be from 0 (closed) to 0.6 rad");
  expectError("keyframes:\n  - [0, scissors]\n", 2, 5, "keyframes[0] must be a map");
  expectError("keyframes: {\n", 2, 1, "YAML syntax error");
}

TEST(TrajectoryErrors, UnknownTopLevelKey) {
  const TrajectoryLoad load = parseTrajectory("trajectory: []\n", "t.yaml");
  ASSERT_EQ(load.errors.size(), 2u) << allErrors(load);
  EXPECT_EQ(load.errors[0].str(), "t.yaml:1:1: unknown key 'trajectory' in the trajectory; expected keyframes");
  EXPECT_EQ(load.errors[1].str(), "t.yaml:1:1: missing required key 'keyframes' in the trajectory");
}

TEST(TrajectoryErrors, MissingFile) {
  const TrajectoryLoad load = loadTrajectory("tests/exercises/no_such_trajectory.yaml");
  ASSERT_EQ(load.errors.size(), 1u);
  EXPECT_NE(load.errors[0].message.find("cannot open trajectory file"), std::string::npos);
}

}  // namespace
}  // namespace exercises
