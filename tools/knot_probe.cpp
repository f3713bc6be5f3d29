// knot_probe: tries endings of a scripted FRS dome session without replaying its start each time.
//
//   knot_probe BASE.yaml FORK_TIME [KEY=VALUE ...] < requests
//
// Plays the trajectory BASE.yaml through the exercise (assets/exercises/frs-dome-knot.yaml with
// the KEY=VALUE overrides, e.g. thread.segments=240) up to FORK_TIME [s], then reads requests
// from stdin, one a line:
//
//   SCRIPT END OUT [CX CY CZ HALF [T ...]]
//
// and for each forks a child that plays SCRIPT from FORK_TIME to END [s] and writes OUT: the knot
// as read every 0.25 s (class, throws with hand, D for double, and turns; the determinant of the
// thread closed at infinity, 3 for a half knot, 9 for two single throws, and its signature, +2 for
// a left half knot, "(misread)" when the throws read do not make that knot; tightness in thread
// radii, ring distance, ring linking, loops, tension now and the peak since the last line, contact
// force on each instrument, the deepest overlaps of strands and of the thread in a shape and the
// most substeps of a step since the last line), the exercise's events, each step in numerical
// trouble (which kind, its substeps and peak tension), each break and each grasp, release, drop and
// cut as it happens, the outcome, every thread node and the instruments' poses. With a box (centre
// CX CY CZ, half size HALF [m]) it renders it from above, the front and the side at each T and at
// END, to OUT.T.top.png and so on, and writes the nodes and poses at each T too (a STATE line heads
// each set: where the tail lay as the jaws came to it). SCRIPT must have BASE's keyframes up to
// FORK_TIME (a spline also reads the keys after them: fork at the last key two scripts share but
// one). Children run side by side; "quit" waits for them.
// Why: at 240 segments a session plays 3 to 7 simulated seconds a minute, so trying an ending
// from a fork costs minutes instead of the session's whole start.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/render/camera.h"
#include "app/render/image.h"
#include "app/render/offscreen.h"
#include "app/render/snapshot.h"
#include "exercises/frs_dome_knot/exercise.h"
#include "exercises/trajectory.h"

namespace {

using exercises::FrsDomeKnotExercise;

std::string lines(const std::vector<engine::ConfigError>& errors) {
  std::string s;
  for (const engine::ConfigError& e : errors) s += e.str() + "\n";
  return s;
}

struct Shots {
  engine::Vec3 center = engine::Vec3::Zero();
  double half = 0;
  std::vector<double> times;  ///< ascending [s]
  std::string prefix;
};

// The box from above, the front (-y) and the side (+x), each as OUT.T.view.png.
void render(const engine::World& world, const Shots& shots, std::unique_ptr<app::OffscreenRenderer>& gfx) {
  constexpr int kWidth = 700, kHeight = 600;
  std::string error;
  if (!gfx) gfx = app::OffscreenRenderer::create(kWidth, kHeight, 4, error);
  if (!gfx) {
    std::fprintf(stderr, "knot_probe: cannot render: %s\n", error.c_str());
    return;
  }
  const app::Bounds box{shots.center - engine::Vec3::Constant(shots.half), shots.center + engine::Vec3::Constant(shots.half)};
  const app::WorldSnapshot snapshot = app::takeSnapshot(world);
  const struct {
    const char* name;
    float yaw, pitch;
  } views[] = {{"top", -1.5708f, 1.45f}, {"front", -1.5708f, 0.15f}, {"side", 0.0f, 0.15f}};
  for (const auto& v : views) {
    const app::OrbitCamera camera = app::frameBounds(box, static_cast<float>(kWidth) / kHeight, v.yaw, v.pitch);
    const app::Image image = gfx->render(snapshot, app::sceneBounds(snapshot), camera, app::RenderOptions{});
    char name[64];
    std::snprintf(name, sizeof name, ".%.2f.%s.png", world.time(), v.name);
    error = app::writePng(shots.prefix + name, image);
    if (!error.empty()) std::fprintf(stderr, "knot_probe: %s\n", error.c_str());
  }
}

// The deepest overlaps and the most substeps of any step since the last reading.
struct StepPeaks {
  double thread = 0, shape = 0;  ///< [m]
  int substeps = 0;
  void add(const engine::StepReport& r) {
    thread = std::max(thread, static_cast<double>(r.maxThreadPenetration));
    shape = std::max(shape, static_cast<double>(r.maxShapePenetration));
    substeps = std::max(substeps, r.substeps);
  }
};

void logReading(FILE* out, const FrsDomeKnotExercise& ex, double tension, double peak, const StepPeaks& deep) {
  const engine::SurgicalKnotReport& k = ex.progress().lastReading();
  std::fprintf(out, "%.2f %s n=%zu", ex.world().time(), engine::surgicalKnotClassName(k.knotClass), k.throws.size());
  for (const engine::Throw& t : k.throws)
    std::fprintf(out, " [%c%s %.2f]", t.handedness == engine::Handedness::Left ? 'L' : 'R', t.isDouble ? "D" : "", t.turns);
  std::fprintf(out, " det=%lld sig=%d%s tight=%.1f ring=%.2fmm seat=%.2fmm link=%d loops=%zu T=%.2f peak=%.2f force",
               static_cast<long long>(k.topology.determinant), k.topology.signature,
               engine::throwsMatchTopology(k) ? "" : " (misread)", k.tightness, k.ringDistance * 1e3,
               k.seatDistance * 1e3, k.ringLinkingNumber,
               k.loops.size(), tension, peak);
  for (int id : ex.instruments()) std::fprintf(out, " %.2f", ex.world().instrument(id).contactForce);
  // The sprung eyelets: how far each has moved along x from rest, and the gap between them.
  const std::vector<engine::MountedShape>& mounts = ex.world().mounts();
  std::fprintf(out, " eyelets");
  for (const engine::MountedShape& m : mounts)
    std::fprintf(out, " %+.1f", (ex.world().shapes()[m.shape].pose.position.x() - m.rest.x()) * 1e3);
  if (mounts.size() == 2)
    std::fprintf(out, " gap=%.1fmm", (ex.world().shapes()[mounts[1].shape].pose.position -
                                      ex.world().shapes()[mounts[0].shape].pose.position).norm() * 1e3);
  std::fprintf(out, " deep=%.1f/%.1fum sub=%d\n", deep.thread * 1e6, deep.shape * 1e6, deep.substeps);
}

const char* instrumentEventName(engine::InstrumentEventKind kind) {
  switch (kind) {
    case engine::InstrumentEventKind::Grasp: return "GRASP";
    case engine::InstrumentEventKind::Release: return "RELEASE";
    case engine::InstrumentEventKind::Drop: return "DROP";
    case engine::InstrumentEventKind::Cut: return "CUT";
  }
  return "?";
}

// Every thread node and the instruments' poses, headed by the time.
void writeState(FILE* out, const FrsDomeKnotExercise& ex) {
  std::fprintf(out, "STATE %.3f s\n", ex.world().time());
  const std::vector<engine::Thread>& threads = ex.world().threads();
  for (std::size_t t = 0; t < threads.size(); ++t)
    for (std::size_t i = 0; i < threads[t].nodes().size(); ++i) {
      const engine::Vec3& x = threads[t].nodes()[i].x;
      std::fprintf(out, "NODE %zu %zu %.5f %.5f %.5f\n", t, i, x.x(), x.y(), x.z());
    }
  for (const engine::MountedShape& m : ex.world().mounts()) {
    const engine::Pose& p = ex.world().shapes()[m.shape].pose;
    const engine::Vec3 axis = p.rotation * engine::Vec3::UnitZ();
    std::fprintf(out, "MOUNT %d at %.5f %.5f %.5f axis %.4f %.4f %.4f\n", m.shape, p.position.x(), p.position.y(),
                 p.position.z(), axis.x(), axis.y(), axis.z());
  }
  for (int id : ex.instruments()) {
    const engine::InstrumentState& s = ex.world().instrument(id);
    const engine::Vec3 axis = s.pose.orientation * engine::Vec3::UnitX();
    std::fprintf(out, "INSTRUMENT %d tip %.5f %.5f %.5f jaws along %.3f %.3f %.3f jaw %.2f grasp thread %d segment %d u %.2f\n", id,
                 s.pose.tip.x(), s.pose.tip.y(), s.pose.tip.z(), axis.x(), axis.y(), axis.z(), s.pose.jaw, s.grasp.thread,
                 s.grasp.segment, s.grasp.u);
  }
}

// Steps `ex` with `script`'s targets until `until`; logs to `out` when given, renders `shots`.
void play(FrsDomeKnotExercise& ex, const exercises::Trajectory& script, double until, FILE* out, Shots* shots,
          std::unique_ptr<app::OffscreenRenderer>& gfx) {
  exercises::InstrumentTargets targets = ex.restingTargets();
  const double half = 0.5 * ex.config().timeStep;
  double peak = 0, nextLog = std::ceil(ex.world().time() * 4) / 4;
  StepPeaks deep;
  int observations = ex.observations();
  std::size_t events = ex.progress().events().size();
  while (ex.world().time() < until - half) {
    if (shots && !shots->times.empty() && shots->times.front() <= ex.world().time() + half) {
      render(ex.world(), *shots, gfx);
      if (out) writeState(out, ex);
      shots->times.erase(shots->times.begin());
    }
    script.sample(ex.world().time(), targets);
    const engine::StepReport r = ex.step(targets);
    peak = std::max(peak, static_cast<double>(r.maxTension));
    deep.add(r);
    if (!out) continue;
    if (r.diverged || r.solverFailed || r.nanCount > 0)
      std::fprintf(out, "TROUBLE at %.3f s:%s%s%s, %d substeps, tension up to %.3g N\n", r.time,
                   r.diverged ? " diverged" : "", r.solverFailed ? " solve failed" : "",
                   r.nanCount > 0 ? " not finite (state restored)" : "", r.substeps, r.maxTension);
    for (const engine::BreakEvent& b : ex.world().breakEvents())  // this step's
      std::fprintf(out, "BREAK %.4f s thread %d segment %d at %.3g N\n", b.time, b.thread, b.segment, b.tension);
    for (const engine::InstrumentEvent& i : ex.world().instrumentEvents()) {  // this step's
      std::fprintf(out, "%s %.4f s instrument %d thread %d segment %d u %.2f", instrumentEventName(i.kind), i.time,
                   i.instrument, i.thread, i.segment, i.u);
      const engine::Grasp& g = ex.world().instrument(i.instrument).grasp;
      if (i.kind == engine::InstrumentEventKind::Grasp && g.active())  // where in the jaws (x from the tip, z opening)
        std::fprintf(out, " at (%.2f, %.2f, %.2f) mm", g.anchor.x() * 1e3, g.anchor.y() * 1e3, g.anchor.z() * 1e3);
      std::fprintf(out, "\n");
    }
    const auto& e = ex.progress().events();
    for (; events < e.size(); ++events)
      std::fprintf(out, "EVENT %.2f %s %s\n", e[events].time, exercises::knotEventName(e[events].kind), e[events].detail.c_str());
    if (ex.observations() == observations) continue;
    observations = ex.observations();
    if (ex.world().time() < nextLog - half) continue;
    logReading(out, ex, r.maxTension, peak, deep);
    std::fflush(out);
    nextLog += 0.25;
    peak = 0;
    deep = {};
  }
  if (shots && !shots->times.empty()) render(ex.world(), *shots, gfx);
}

void writeFinalState(FILE* out, FrsDomeKnotExercise& ex) {
  ex.finish();
  const exercises::ExerciseOutcome o = ex.outcome();
  std::fprintf(out, "OUTCOME %s tight=%d %.2f r, %.2f mm from the ring, ruptures %d\n", engine::surgicalKnotClassName(o.knotClass),
               static_cast<int>(o.tight), o.tightness, o.ringDistance * 1e3, o.ruptures);
  writeState(out, ex);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: knot_probe BASE.yaml FORK_TIME [KEY=VALUE ...] < requests (see tools/knot_probe.cpp)\n");
    return 2;
  }
  char* endOfTime = nullptr;
  const double forkTime = std::strtod(argv[2], &endOfTime);
  if (endOfTime == argv[2] || *endOfTime != '\0' || !(forkTime >= 0)) {
    std::fprintf(stderr, "knot_probe: FORK_TIME must be a time in seconds, got '%s'\n", argv[2]);
    return 2;
  }
  const std::vector<std::string> overrides(argv + 3, argv + argc);
  const exercises::FrsDomeKnotLoad load = exercises::loadFrsDomeKnotConfig("assets/exercises/frs-dome-knot.yaml", overrides);
  if (!load.config) {
    std::fprintf(stderr, "%s", lines(load.errors).c_str());
    return 1;
  }
  std::string error;
  std::unique_ptr<FrsDomeKnotExercise> ex = FrsDomeKnotExercise::create(*load.config, error);
  const exercises::TrajectoryLoad base = exercises::loadTrajectory(argv[1]);
  if (!ex || !base.trajectory) {
    std::fprintf(stderr, "%s%s", error.c_str(), lines(base.errors).c_str());
    return 1;
  }
  std::unique_ptr<app::OffscreenRenderer> gfx;  // made in each child: a GL context does not survive fork
  play(*ex, *base.trajectory, forkTime, nullptr, nullptr, gfx);
  std::fprintf(stderr, "knot_probe: forking at %.3f s\n", ex->world().time());
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string script, path;
    double end = 0;
    if (!(in >> script) || script == "quit") break;
    if (!(in >> end >> path)) {
      std::fprintf(stderr, "knot_probe: want SCRIPT END OUT [CX CY CZ HALF [T ...]], got: %s\n", line.c_str());
      continue;
    }
    Shots shots;
    shots.prefix = path;
    if (in >> shots.center.x() >> shots.center.y() >> shots.center.z() >> shots.half) {
      for (double t; in >> t;) shots.times.push_back(t);
      shots.times.push_back(end);
      std::sort(shots.times.begin(), shots.times.end());
    }
    while (waitpid(-1, nullptr, WNOHANG) > 0) {
    }
    if (fork() != 0) continue;
    FILE* out = std::fopen(path.c_str(), "w");
    const exercises::TrajectoryLoad next = exercises::loadTrajectory(script);
    if (!out || !next.trajectory) {
      std::fprintf(stderr, "knot_probe: %s: %s", path.c_str(), lines(next.errors).c_str());
      _exit(1);
    }
    play(*ex, *next.trajectory, end, out, shots.half > 0 ? &shots : nullptr, gfx);
    writeFinalState(out, *ex);
    std::fclose(out);
    _exit(0);
  }
  while (wait(nullptr) > 0) {
  }
  return 0;
}
