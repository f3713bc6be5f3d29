#include "app/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <ostream>
#include <type_traits>

#include "app/atomic_file.h"
#include "app/cli.h"
#include "app/json_writer.h"

namespace app {
namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// The "exercise" object of a report: the knot state machine's end state, score and events.
void writeExercise(JsonWriter& w, const exercises::ExerciseOutcome& o) {
  w.key("exercise").beginObject();
  w.key("name").string(o.exercise);
  w.key("phase").string(exercises::knotPhaseName(o.phase));
  w.key("complete").boolean(o.complete);
  w.key("completion_time");
  if (o.complete)
    w.number(o.completionTime);
  else
    w.null();
  w.key("threaded").boolean(o.threaded);
  w.key("eyelet_gap").number(o.eyeletGap);
  w.key("knot").beginObject();
  w.key("class").string(engine::surgicalKnotClassName(o.knotClass));
  w.key("throws").beginArray();
  for (const engine::Throw& t : o.throws) {
    w.beginObject(true);
    w.key("double").boolean(t.isDouble);
    w.key("handedness").string(t.handedness == engine::Handedness::Right ? "right" : "left");
    w.key("turns").number(t.turns);
    w.endObject();
  }
  w.endArray();
  w.key("tight").boolean(o.tight);
  w.key("tightness").number(o.tightness);
  w.key("air_knot").boolean(o.airKnot);
  w.key("ring_distance").number(o.ringDistance);
  w.key("seat_distance").number(o.seatDistance);
  w.key("loops").integer(o.loops);
  w.endObject();
  w.key("tail_cuts").integer(o.tailCuts);
  w.key("cuts_before_tied").integer(o.cutsBeforeTied);
  w.key("ruptures").integer(o.ruptures);
  w.key("score").beginObject();
  w.key("total").number(o.score.total);
  w.key("time").number(o.score.metrics.time);
  w.key("time_over_warning").number(o.score.metrics.overWarning);
  w.key("breakage").number(o.score.metrics.breakage);
  w.key("collisions").number(o.score.metrics.collisions);
  w.key("collision_time").number(o.score.metrics.collisionTime);
  w.key("path_length").number(o.score.metrics.pathLength);
  w.key("air_knot").number(o.score.airKnot);
  w.key("loops").number(o.score.loops);
  w.key("cut_before_tied").number(o.score.cutBeforeTied);
  w.endObject();
  w.key("events").beginArray();
  for (const exercises::KnotEvent& e : o.events) {
    w.beginObject(true);
    w.key("time").number(e.time);
    w.key("kind").string(exercises::knotEventName(e.kind));
    w.key("detail").string(e.detail);
    w.endObject();
  }
  w.endArray();
  w.endObject();
}

}  // namespace

WallTimeStats wallTimeStats(std::vector<double> samplesMs) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  if (samplesMs.empty()) return WallTimeStats{kNone, kNone, kNone};
  std::sort(samplesMs.begin(), samplesMs.end());
  const std::size_t n = samplesMs.size();
  WallTimeStats s;
  s.median = n % 2 == 1 ? samplesMs[n / 2] : 0.5 * (samplesMs[n / 2 - 1] + samplesMs[n / 2]);
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n)));
  s.p99 = samplesMs[std::clamp<std::size_t>(rank, 1, n) - 1];
  s.mean = std::accumulate(samplesMs.begin(), samplesMs.end(), 0.0) / static_cast<double>(n);
  return s;
}

RunReport::RunReport(const engine::Scene& scene, engine::Real duration)
    : sceneName_(scene.name), sceneFile_(scene.path), duration_(duration), timeStep_(scene.world.timeStep) {
  for (const engine::ThreadDef& t : scene.threads) segments_.push_back(t.segments);
}

RunReport::RunReport(std::string name, std::string file, engine::Real duration, engine::Real timeStep,
                     std::vector<int> segments)
    : sceneName_(std::move(name)),
      sceneFile_(std::move(file)),
      duration_(duration),
      timeStep_(timeStep),
      segments_(std::move(segments)) {}

void RunReport::addStep(const engine::StepReport& step, const std::vector<engine::BreakEvent>& breaks,
                        double wallMs) {
  const bool wasFailed = failed();
  wallMs_.push_back(wallMs);
  health_.maxElongation = std::max(health_.maxElongation, step.maxElongation);
  health_.finalMaxElongation = step.maxElongation;
  health_.maxResidual = std::max(health_.maxResidual, step.residual);
  health_.maxTension = std::max(health_.maxTension, step.maxTension);
  health_.nanCount += step.nanCount;
  health_.divergedSteps += step.diverged ? 1 : 0;
  health_.solverFailures += step.solverFailed ? 1 : 0;
  if (!wasFailed && failed()) firstFailureTime_ = step.time;
  breaks_.insert(breaks_.end(), breaks.begin(), breaks.end());
  simTime_ = step.time;
}

void RunReport::setFinalState(const engine::World& world) {
  simTime_ = world.time();
  final_.clear();
  for (const engine::Thread& thread : world.threads()) {
    ThreadState s;
    for (const engine::ThreadNode& n : thread.nodes()) s.nodes.push_back(n.x);
    for (const engine::ThreadSegment& seg : thread.segments()) s.tension.push_back(seg.tension);
    final_.push_back(std::move(s));
  }
  energy_ = world.energy();
}

bool RunReport::failed() const {
  return health_.nanCount > 0 || health_.divergedSteps > 0 || health_.solverFailures > 0;
}

std::string RunReport::failureReason() const {
  if (!failed()) return {};
  std::string s = "run failed: ";
  std::string sep;
  auto add = [&](std::int64_t n, const char* what) {
    if (n == 0) return;
    s += sep + std::to_string(n) + " " + what;
    sep = ", ";
  };
  add(health_.nanCount, "NaN events");
  add(health_.divergedSteps, "diverged steps");
  add(health_.solverFailures, "solver failures");
  s += " (first at t = " + format("%g", firstFailureTime_) + " s)";
  return s;
}

std::string RunReport::json() const {
  const WallTimeStats wall = wallTime();
  JsonWriter w;
  w.beginObject();
  w.key("version").string(versionText().substr(0, versionText().size() - 1));
  w.key("scene").string(sceneName_);
  w.key("scene_file").string(sceneFile_);
  w.key("duration").number(duration_);
  w.key("sim_time").number(simTime_);
  w.key("steps").integer(steps());
  w.key("time_step").number(timeStep_);
  w.key("segments").beginArray(true);
  for (int n : segments_) w.integer(n);
  w.endArray();
  w.key("wall_time_per_step_ms").beginObject();
  w.key("median").number(wall.median);
  w.key("p99").number(wall.p99);
  w.key("mean").number(wall.mean);
  w.endObject();
  w.key("health").beginObject();
  w.key("max_elongation").number(health_.maxElongation);
  w.key("final_max_elongation").number(health_.finalMaxElongation);
  w.key("max_residual").number(health_.maxResidual);
  w.key("nan_count").integer(health_.nanCount);
  w.key("diverged_steps").integer(health_.divergedSteps);
  w.key("solver_failures").integer(health_.solverFailures);
  w.key("max_tension").number(health_.maxTension);
  w.endObject();
  if (metrics_) {
    const exercises::Metrics& m = *metrics_;
    w.key("metrics").beginObject();
    w.key("tension").beginObject(true);
    w.key("max").number(m.tensionMax);
    w.key("mean").number(m.tensionMean);
    w.key("std").number(m.tensionStd);
    w.endObject();
    w.key("time_over_warning").number(m.timeOverWarning);
    w.key("breakages").integer(m.breakages);
    const auto perInstrument = [&](const char* key, const auto& values) {
      w.key(key).beginObject(true);
      for (int i = 0; i < exercises::kInstrumentCount; ++i) {
        w.key(exercises::kInstrumentNames[static_cast<std::size_t>(i)]);
        if constexpr (std::is_integral_v<std::decay_t<decltype(values[0])>>)
          w.integer(values[static_cast<std::size_t>(i)]);
        else
          w.number(values[static_cast<std::size_t>(i)]);
      }
      w.endObject();
    };
    perInstrument("path_length", m.pathLength);
    perInstrument("collisions", m.collisions);
    perInstrument("collision_time", m.collisionTime);
    perInstrument("time_over_force_warning", m.timeOverForceWarning);
    w.key("time_over_dome_warning").number(m.timeOverDomeWarning);
    w.key("needle_bends").integer(m.needleBends);
    perInstrument("contact_force_max", m.contactForceMax);
    perInstrument("contact_force_mean", m.contactForceMean);
    perInstrument("grasps", m.grasps);
    perInstrument("releases", m.releases);
    perInstrument("drops", m.drops);
    perInstrument("cuts", m.cuts);
    w.endObject();
  }
  if (exercise_) writeExercise(w, *exercise_);
  w.key("failure");
  if (failed())
    w.string(failureReason());
  else
    w.null();
  w.key("breaks").beginArray();
  for (const engine::BreakEvent& e : breaks_) {
    w.beginObject(true);
    w.key("time").number(e.time);
    w.key("thread").integer(e.thread);
    w.key("new_thread").integer(e.newThread);
    w.key("segment").integer(e.segment);
    w.key("tension").number(e.tension);
    w.endObject();
  }
  w.endArray();
  w.key("threads").beginArray();
  for (const ThreadState& t : final_) {
    w.beginObject();
    w.key("nodes").beginArray();
    for (const engine::Vec3& x : t.nodes)
      w.beginArray(true).number(x.x()).number(x.y()).number(x.z()).endArray();
    w.endArray();
    w.key("tension").beginArray(true);
    for (engine::Real f : t.tension) w.number(f);
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.key("energy").beginObject();
  w.key("kinetic").number(energy_.kinetic);
  w.key("potential").number(energy_.potential);
  w.key("elastic").number(energy_.elastic);
  w.endObject();
  w.endObject();
  return w.text();
}

std::string RunReport::summary() const {
  const WallTimeStats wall = wallTime();
  std::string s =
      sceneName_ + ": " + std::to_string(steps()) + " steps, " + format("%g", simTime_) + " s simulated";
  if (steps() > 0)
    s += ", " + format("%.4g", wall.median) + " ms/step median (p99 " + format("%.4g", wall.p99) + " ms)";
  s += "\n";
  s += "health: max elongation " + format("%.3g", health_.maxElongation) + ", max tension " +
       format("%.4g", health_.maxTension) + " N, breaks " + std::to_string(breaks_.size());
  if (failed()) s += ", " + failureReason();
  s += "\n";
  if (exercise_) {
    const exercises::ExerciseOutcome& o = *exercise_;
    s += "exercise: " + std::string(exercises::knotPhaseName(o.phase)) + ", " +
         (o.threaded ? "through both eyelets" : "not through both eyelets") + ", knot " +
         engine::surgicalKnotClassName(o.knotClass) + " (" + std::to_string(o.throws.size()) + " throws" +
         (o.tight ? ", tight" : "") + (o.airKnot ? ", air knot" : "") + "), tails cut " +
         std::to_string(o.tailCuts) + ", score " + format("%.1f", o.score.total) + "\n";
  }
  return s;
}

int writeRunReport(const RunReport& report, const std::string& path, std::ostream& out, std::ostream& err) {
  if (!path.empty()) {
    const std::string problem = writeFileAtomically(path, report.json());
    if (!problem.empty()) {
      err << "suturesim: cannot write the report: " << problem << "\n";
      return kExitRunFailed;
    }
    out << "report: " << path << "\n";
  }
  if (report.failed()) {
    err << "suturesim: " << report.failureReason() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace app
