#include "exercises/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace exercises {
namespace {

using engine::Vec3;

// One thread of rupture force 20 N.
struct OneThread {
  std::vector<double> tensions;
  ThreadTensionSample thread;
  StepSample sample;
  explicit OneThread(std::vector<double> t) : tensions(std::move(t)) {
    thread.tensions = tensions;
    thread.ruptureForce = 20;
    sample.threads = std::span<const ThreadTensionSample>(&thread, 1);
  }
};

TEST(Metrics, TensionStatisticsOfThePeakPerStep) {
  MetricsAccumulator acc(0.5, 0.5);
  // Peaks 2, 4, 12, 6: mean 6, population variance (16 + 4 + 36 + 0) / 4 = 14.
  const std::vector<std::vector<double>> steps = {{1, 2, 0.5}, {4, 3}, {12, 11.9}, {6}};
  for (const auto& t : steps) acc.addStep(OneThread(t).sample);
  const Metrics m = acc.metrics();
  EXPECT_EQ(m.steps, 4);
  EXPECT_DOUBLE_EQ(m.time, 2.0);
  EXPECT_DOUBLE_EQ(m.tensionMax, 12);
  EXPECT_DOUBLE_EQ(m.tensionMean, 6);
  EXPECT_NEAR(m.tensionStd, std::sqrt(14.0), 1e-12);
  // Only the third step's peak is over half of 20 N.
  EXPECT_DOUBLE_EQ(m.timeOverWarning, 0.5);
}

// Each thread against its own rupture force.
TEST(Metrics, WarningPerThread) {
  MetricsAccumulator acc(0.1, 0.5);
  const std::vector<double> strong = {8}, weak = {6};
  ThreadTensionSample threads[2];
  threads[0] = {strong, 20};  // 8 N of 20: under its 10 N warning
  threads[1] = {weak, 10};    // 6 N of 10: over its 5 N warning
  StepSample s;
  s.threads = threads;
  acc.addStep(s);
  threads[1].ruptureForce = 20;
  acc.addStep(s);
  EXPECT_DOUBLE_EQ(acc.metrics().timeOverWarning, 0.1);
  EXPECT_DOUBLE_EQ(acc.metrics().tensionMax, 8);
}

TEST(Metrics, EmptyRun) {
  const Metrics m = MetricsAccumulator(1e-3, 1).metrics();
  EXPECT_EQ(m.steps, 0);
  EXPECT_EQ(m.tensionMean, 0);
  EXPECT_EQ(m.tensionStd, 0);
  EXPECT_EQ(m.totalPathLength(), 0);
}

// Welford stays exact where the naive sum of squares loses everything: a large constant tension
// with a tiny wobble.
TEST(Metrics, StableStandardDeviation) {
  MetricsAccumulator acc(1e-3, 0.5);
  const int n = 200000;
  for (int i = 0; i < n; ++i) acc.addStep(OneThread({1e6 + (i % 2 == 0 ? 1e-3 : -1e-3)}).sample);
  EXPECT_NEAR(acc.metrics().tensionStd, 1e-3, 1e-9);
  EXPECT_NEAR(acc.metrics().tensionMean, 1e6, 1e-6);
}

TEST(Metrics, PathLengthAndCollisions) {
  MetricsAccumulator acc(0.1, 1);
  // The left tip walks a 3-4-5 triangle's sides; the right one stays; the scissors touch twice.
  const std::vector<Vec3> left = {Vec3(0, 0, 0), Vec3(0.03, 0, 0), Vec3(0.03, 0.04, 0), Vec3(0, 0, 0)};
  const bool scissors[] = {true, true, false, true};
  for (int i = 0; i < 4; ++i) {
    StepSample s;
    s.tips = {left[static_cast<std::size_t>(i)], Vec3(1, 1, 1), Vec3::Zero()};
    s.colliding = {false, false, scissors[i]};
    s.breaks = i == 2 ? 1 : 0;
    acc.addStep(s);
  }
  const Metrics m = acc.metrics();
  EXPECT_NEAR(m.pathLength[0], 0.12, 1e-15);
  EXPECT_EQ(m.pathLength[1], 0);
  EXPECT_EQ(m.collisions[2], 2);
  EXPECT_NEAR(m.collisionTime[2], 0.3, 1e-15);
  EXPECT_EQ(m.totalCollisions(), 2);
  EXPECT_EQ(m.breakages, 1);
}

// Time with excessive force: an instrument's thread plus obstacle force against the instrument
// warning (5 N), the largest load on one obstacle against the dome warning (2 N), each step of
// 0.1 s counted whole; needle Bent events are summed.
TEST(Metrics, TimeOverTheForceWarnings) {
  MetricsAccumulator acc(0.1, 1, 5.0, 2.0);
  const double thread[] = {1, 4, 0, 6};
  const double obstacle[] = {0, 1, 3, 0};
  for (int i = 0; i < 4; ++i) {
    StepSample s;
    s.contactForce = {thread[i], 0, 0};
    s.obstacleForce = {obstacle[i], 0, 0};
    s.obstacleLoadMax = obstacle[i];
    s.needleBends = i == 3 ? 1 : 0;
    acc.addStep(s);
  }
  const Metrics m = acc.metrics();
  // Steps 1 (4 + 1 = 5 N, at the warning) and 3 (6 N).
  EXPECT_NEAR(m.timeOverForceWarning[0], 0.2, 1e-15);
  EXPECT_EQ(m.timeOverForceWarning[1], 0);
  // Step 2 only (3 N on the dome).
  EXPECT_NEAR(m.timeOverDomeWarning, 0.1, 1e-15);
  EXPECT_EQ(m.needleBends, 1);
}

TEST(Metrics, ScoreIsTheWeightedSum) {
  Metrics m;
  m.time = 100;
  m.timeOverWarning = 2;
  m.breakages = 1;
  m.collisions = {1, 0, 2};
  m.collisionTime = {0.5, 0, 1};
  m.pathLength = {1.0, 0.5, 0};
  ScoringWeights w;
  w.maxScore = 600;
  w.time = 1;
  w.timeOverWarning = 10;
  w.breakage = 100;
  w.collision = 5;
  w.collisionTime = 10;
  w.pathLength = 20;
  const Score s = score(m, w);
  EXPECT_DOUBLE_EQ(s.time, 100);
  EXPECT_DOUBLE_EQ(s.overWarning, 20);
  EXPECT_DOUBLE_EQ(s.breakage, 100);
  EXPECT_DOUBLE_EQ(s.collisions, 15);
  EXPECT_DOUBLE_EQ(s.collisionTime, 15);
  EXPECT_DOUBLE_EQ(s.pathLength, 30);
  EXPECT_DOUBLE_EQ(s.total, 600 - 280);
  m.time = 1000;
  EXPECT_EQ(score(m, w).total, 0);  // never negative
}

}  // namespace
}  // namespace exercises
