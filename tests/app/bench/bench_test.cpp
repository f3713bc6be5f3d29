// The speed against accuracy bench: the CLI writes its CSV and chart; this method passes the
// stability scenes at real parameters; each alternative shows its failure mode, against numbers
// measured with `suturesim bench` (README, Speed against accuracy).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include "app/bench/bench_case.h"
#include "app/bench/bench_csv.h"
#include "tests/app/process.h"

namespace app::bench {
namespace {

namespace fs = std::filesystem;

Method method(const std::string& name) {
  for (const Method& m : allMethods({5, 20, 100}))
    if (m.name == name) return m;
  ADD_FAILURE() << "no method " << name;
  return {};
}

Result run(SceneKind scene, const std::string& name, int segments = 40, double h = 1e-3, double duration = 0,
           bool paper = false) {
  const std::string problem = loadBenchMaterials();  // the tests run in the project directory
  EXPECT_EQ(problem, "");
  const Case c{scene, method(name), paper, segments, h, duration};
  const std::vector<engine::Vec3> reference = scene == SceneKind::Pendulum ? pendulumReference(paper)
                                                                           : std::vector<engine::Vec3>{};
  const Result r = runCase(c, scene == SceneKind::Pendulum ? &reference : nullptr);
  std::printf("%s %s: %d steps, %.4f ms/step, tip error %.3e, elongation %.3e, penetration %.3e, %s\n",
              sceneName(scene), name.c_str(), r.steps, r.msPerStep, r.trajectoryError, r.elongation, r.penetration,
              r.failed ? r.reason.c_str() : "ok");
  return r;
}

// The real 0.25 mm thread at h = 1 ms: no failure, elongation under 1e-4 (measured: pendulum
// 1e-7, 5 N and 15 N stretch below 1e-15), and the tip within 1 cm of the converged reference
// (measured 7.6 mm at 40 segments: backward Euler's damping at 1 ms, not the discretisation).
TEST(bench_bezier, PassesTheStabilityScenesAtRealParameters) {
  for (SceneKind s : {SceneKind::Pendulum, SceneKind::Stretch5, SceneKind::Stretch15}) {
    const Result r = run(s, "bezier");
    EXPECT_FALSE(r.failed) << sceneName(s) << ": " << r.reason;
    EXPECT_LT(r.elongation, 1e-4) << sceneName(s);
    EXPECT_GE(r.elongation, 0) << sceneName(s);
    if (s == SceneKind::Pendulum) {
      EXPECT_LT(r.trajectoryError, 1e-2);
    }
  }
}

// And the contact scenes at h = 1 ms (the wrap for 50 ms of its 0.3 s): no failure, elongation
// under 1e-4, penetration under the collision radius, and the knot (assets/scenes/knot-tighten.yaml
// at 80 segments, 0.75 mm, pulled to 10 N) still the same knot at the end.
TEST(bench_bezier, PassesTheContactScenesAtRealParameters) {
  for (auto [scene, segments, duration] : {std::tuple{SceneKind::CylinderWrap, 30, 0.05},
                                           std::tuple{SceneKind::Knot, 80, 0.0},
                                           std::tuple{SceneKind::FastPull, 60, 0.0}}) {
    const Result r = run(scene, "bezier", segments, 1e-3, duration);
    EXPECT_FALSE(r.failed) << sceneName(scene) << ": " << r.reason;
    EXPECT_LT(r.elongation, 1e-4) << sceneName(scene);
    EXPECT_LT(r.penetration, 1.25e-4) << sceneName(scene);
  }
}

// No length constraint: the 15 N stretch lengthens by F / (E A) = 4.37e-2 (measured 4.365e-2).
// In the knot (assets/scenes/knot-tighten.yaml, 80 segments) the start's segments, laid by arc
// length, have Bezier lengths off their rest lengths, and only E A pulls them back: in its first
// 0.1 s (under 0.1 N) a segment is 5.0% off (measured 5.034e-2; the Bezier method 1e-7), and the
// ringing costs 16 ms a step against 0.47 ms (the full run times out in `suturesim bench`).
TEST(bench_alternatives, NoLengthConstraintStretchesInTheKnot) {
  EXPECT_GT(run(SceneKind::Stretch15, "no-length").elongation, 4e-2);
  const Result knot = run(SceneKind::Knot, "no-length", 80, 1e-3, 0.1);
  EXPECT_FALSE(knot.failed) << knot.reason;
  EXPECT_GT(knot.elongation, 3e-2);
}

// Chord-length constraint: it keeps the chords, not the curve the thread is drawn and collides
// with. Wound on the 5 mm cylinder the Bezier segments are longer than their chords by about
// l^2 / (24 R^2) = 7.4e-3 (l = 2.15 mm, R = 5.1 mm): measured 7.6e-3, the Bezier method 6e-9.
// It does not penetrate (7e-6 m, like the Bezier method's 5e-6 m).
TEST(bench_alternatives, ChordConstraintLetsTheCurveStretchOnTheCylinder) {
  const Result chord = run(SceneKind::CylinderWrap, "chord", 30, 1e-3, 0.02);
  EXPECT_FALSE(chord.failed) << chord.reason;
  EXPECT_GT(chord.elongation, 5e-3);
  EXPECT_LT(run(SceneKind::CylinderWrap, "bezier", 30, 1e-3, 0.02).elongation, 1e-6);
}

// Polyline contacts: no failure found. Before the engine's speculative contact margins and
// deeper step subdivision (main, "Contacts: speculative margins from the step's free motion")
// they broke the wound thread within two steps at h = 1 ms; now the wrap, knot and fast pull all
// hold, and on convex obstacles the Bezier curve bulges outside the chords, so it never
// penetrates (measured 0). This pins that it holds.
TEST(bench_alternatives, PolylineContactsHoldTheWoundThread) {
  const Result polyline = run(SceneKind::CylinderWrap, "polyline", 30, 1e-3, 0.02);
  EXPECT_FALSE(polyline.failed) << polyline.reason;
  EXPECT_LT(polyline.penetration, 1.25e-4);
  EXPECT_LT(polyline.elongation, 1e-6);
}

// XPBD at real parameters: at one substep even 100 sweeps let the pendulum stretch past 100%
// (measured: exploded within 70 steps at 5, 20 and 100 sweeps), and 15 N on the light end
// node explodes it; 100 substeps of one sweep swing stably (tip 3.6 mm from the reference at
// 20 segments, elongation 5e-5).
TEST(bench_alternatives, XpbdNeedsSubstepsAtRealParameters) {
  for (const char* name : {"xpbd-i5", "xpbd-i20"}) {
    const Result r = run(SceneKind::Pendulum, name, 20);
    EXPECT_TRUE(r.failed) << name;
    EXPECT_GT(r.elongation, 1) << name;
  }
  EXPECT_TRUE(run(SceneKind::Stretch15, "xpbd-i20", 40, 1e-3, 0.3).failed);
  const Result small = run(SceneKind::Pendulum, "xpbd-i1x100", 20);
  EXPECT_FALSE(small.failed) << small.reason;
  EXPECT_LT(small.trajectoryError, 1e-2);
  EXPECT_LT(small.elongation, 1e-3);
}

// `suturesim bench --quick` writes the CSV (its header, a row per run) and a PNG chart.
TEST(bench_cli, QuickWritesCsvAndPng) {
  const fs::path dir = fs::temp_directory_path() / ("suturesim-bench-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const testing_process::Result r = testing_process::run(
      std::string("'") + SUTURESIM_BINARY + "' bench --quick --csv '" + (dir / "b.csv").string() + "' --plot '" +
          (dir / "b.png").string() + "'",
      dir);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string csv = testing_process::readFile(dir / "b.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), csvHeader());
  EXPECT_EQ(csvHeader(),
            "scene,method,iterations,substeps,material,segments,dt_ms,duration_s,steps,ms_per_step,"
            "trajectory_error_m,elongation,penetration_m,failed,reason");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
  const std::string png = testing_process::readFile(dir / "b.png");
  ASSERT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  fs::remove_all(dir);
}

TEST(bench_cli, BadCommandLinesAreOneLineErrors) {
  const fs::path dir = fs::temp_directory_path();
  for (const std::string args : {"bench --frobnicate", "bench scene.yaml", "bench --csv", "bench --quick=1",
                                 "bench --csv /no/such/folder/b.csv"}) {
    const testing_process::Result r =
        testing_process::run(std::string("'") + SUTURESIM_BINARY + "' " + args, dir);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

// Without gnuplot, --plot fails at once (exit 1, one line), before running the sweep.
TEST(bench_cli, MissingGnuplotFailsBeforeTheSweep) {
  const testing_process::Result r = testing_process::run(
      std::string("SUTURESIM_GNUPLOT=/no/such/gnuplot '") + SUTURESIM_BINARY + "' bench --quick --plot x.png",
      fs::temp_directory_path());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace app::bench
