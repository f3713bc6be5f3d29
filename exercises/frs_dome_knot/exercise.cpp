#include "exercises/frs_dome_knot/exercise.h"

#include <algorithm>
#include <cmath>

#include "engine/topology/thread_curve.h"
#include "exercises/frs_dome_knot/instrument_obstacles.h"
#include "exercises/frs_dome_knot/world_builder.h"

namespace exercises {

namespace {

// Bezier samples per segment for the knot analysis: 2.5 mm segments give 0.625 mm spacing, about
// the 0.6 mm up to which every knot class is read right (README, "Knot topology").
constexpr int kSamplesPerSegment = 4;

// The eyelets' rings where the world has them now: a mounted eyelet moves (without turning).
KnotRings ringsOf(const FrsDomeKnotConfig& c, const engine::World& world) {
  std::array<EyeletPose, 2> poses;
  std::array<engine::Real, 2> radii{};
  for (int i = 0; i < 2; ++i) {
    const EyeletDef* e = c.geometry.findEyelet(c.eyelets[i]);  // checked by the config loader
    poses[i] = c.geometry.pose(*e);
    poses[i].center = world.shapes()[kEyeletShapes[i]].pose.position;
    radii[i] = e->ringRadius;
  }
  return knotRings(poses, radii);
}

double eyeletGap(const FrsDomeKnotConfig& c, const engine::World& world) {
  const EyeletDef* a = c.geometry.findEyelet(c.eyelets[0]);  // checked by the config loader
  const EyeletDef* b = c.geometry.findEyelet(c.eyelets[1]);
  const engine::Vec3 between =
      world.shapes()[kEyeletShapes[1]].pose.position - world.shapes()[kEyeletShapes[0]].pose.position;
  return between.norm() - a->tubeRadius - b->tubeRadius;
}

// The engine needle of the config's preset, swaged to the thread's last end, the arc in the
// horizontal plane beyond the end; -1 with `error` when the world cannot take it.
int addNeedle(const FrsDomeKnotConfig& c, int thread, engine::World& world, std::string& error) {
  engine::NeedleDef d;
  d.arcRadius = c.needle.radius();
  d.arcAngle = c.needle.arcAngle();
  d.wireRadius = 0.5 * c.needle.wireDiameter;
  const std::vector<engine::ThreadNode>& nodes = world.threads()[thread].nodes();
  const engine::Vec3 end = nodes.back().x;
  const engine::Vec3 outward = (nodes[nodes.size() - 2].x - end).normalized();
  d.pose = engine::needlePoseAtSwage(d, end, outward, engine::Vec3::UnitZ());
  const std::string problem = world.checkNeedle(d, thread, engine::ThreadEnd::Last);
  if (!problem.empty()) {
    error = engine::ConfigError{c.path, c.needleLine, c.needleColumn, "needle '" + c.needle.name + "': " + problem}.str();
    return -1;
  }
  return world.addNeedle(d, thread, engine::ThreadEnd::Last);
}

}  // namespace

std::unique_ptr<FrsDomeKnotExercise> FrsDomeKnotExercise::create(const FrsDomeKnotConfig& config, std::string& error) {
  for (const std::string& name : config.eyelets)
    if (config.geometry.findEyelet(name) == nullptr) {
      error = "no eyelet '" + name + "' in " + config.geometryPath;
      return nullptr;
    }
  const std::optional<FrsDomeKnotWorld> parts = buildFrsDomeKnotWorld(config, error);
  if (!parts) return nullptr;
  std::unique_ptr<FrsDomeKnotExercise> ex(new FrsDomeKnotExercise(config));
  ex->world_ = std::make_unique<engine::World>(parts->def);
  ex->ids_ = populateWorld(*parts, *ex->world_);
  ex->rings_ = ringsOf(config, *ex->world_);
  ex->needle_ = addNeedle(config, 0, *ex->world_, error);
  if (ex->needle_ < 0) return nullptr;
  return ex;
}

FrsDomeKnotExercise::FrsDomeKnotExercise(const FrsDomeKnotConfig& config)
    : config_(config), metrics_(config.timeStep, config.cues) {
  knotOptions_.threadRadius = 0.5 * config.material.collisionDiameter;
  KnotRules rules;
  rules.timeLimit = config.timeLimit;
  progress_ = KnotProgress(rules);
  observeEvery_ = std::max<std::int64_t>(1, std::llround(kObservePeriod / config.timeStep));
}

InstrumentTargets FrsDomeKnotExercise::restingTargets() const {
  InstrumentTargets t;
  for (int i = 0; i < kInstrumentCount; ++i) {
    const engine::InstrumentPose& p = world_->instrument(ids_[i]).pose;
    t[i] = InstrumentTarget{p.tip, p.orientation, p.jaw};
  }
  return t;
}

engine::StepReport FrsDomeKnotExercise::step(const InstrumentTargets& targets) {
  for (int i = 0; i < kInstrumentCount; ++i)
    world_->setInstrumentTarget(ids_[i], engine::InstrumentPose{targets[i].position, targets[i].orientation, targets[i].jaw});
  const engine::StepReport report = world_->step();
  metrics_.addStep(*world_, ids_, instrumentObstacles(*world_, ids_, kDomeShape, config_.geometry.dome.outerRadius()));
  ruptures_ += static_cast<int>(world_->breakEvents().size());
  for (const engine::InstrumentEvent& e : world_->instrumentEvents())
    if (e.kind == engine::InstrumentEventKind::Cut) ++cuts_;
  if (world_->stepCount() % observeEvery_ == 0) observe();
  return report;
}

void FrsDomeKnotExercise::finish() {
  if (world_->stepCount() % observeEvery_ != 0 || observations_ == 0) observe();
}

void FrsDomeKnotExercise::observe() {
  std::vector<std::vector<engine::Vec3>> pieces;
  for (const engine::Thread& t : world_->threads()) pieces.push_back(engine::threadCenterline(t, kSamplesPerSegment));
  if (!world_->mounts().empty()) rings_ = ringsOf(config_, *world_);
  const SutureView view = observeSuture(pieces, rings_, knotOptions_);
  suturePiece_ = view.piece;
  KnotObservation o;
  o.time = world_->time();
  o.eyeletLinking = view.eyeletLinking;
  o.knot = view.knot;
  o.ruptures = ruptures_;
  o.cuts = cuts_;
  progress_.update(o);
  ++observations_;
}

ExerciseScore FrsDomeKnotExercise::score() const {
  const ScoringWeights& w = config_.scoring;
  ExerciseScore s;
  s.metrics = exercises::score(metrics(), w);
  s.airKnot = progress_.airKnot() ? w.airKnot : 0;
  s.loops = w.loop * progress_.loopsFormed();
  s.cutBeforeTied = w.cutBeforeTied * progress_.cutsBeforeTied();
  s.complete = progress_.complete();
  const double penalties = s.metrics.penalties() + s.airKnot + s.loops + s.cutBeforeTied;
  s.total = s.complete ? std::max(0.0, w.maxScore - penalties) : 0.0;
  return s;
}

ExerciseOutcome FrsDomeKnotExercise::outcome() const {
  ExerciseOutcome o;
  o.exercise = kFrsDomeKnotName;
  const engine::SurgicalKnotReport& k = progress_.acceptedKnot();
  o.phase = progress_.phase();
  o.threaded = progress_.threaded();
  o.throws = k.throws;
  o.knotClass = k.knotClass;
  o.tight = progress_.tight();
  o.tightness = k.tightness;
  o.airKnot = progress_.airKnot();
  o.ringDistance = k.ringDistance;
  o.seatDistance = k.seatDistance;
  o.eyeletGap = eyeletGap(config_, *world_);
  o.loops = progress_.loopsFormed();
  o.tailCuts = progress_.tailCuts();
  o.cutsBeforeTied = progress_.cutsBeforeTied();
  o.ruptures = progress_.ruptures();
  o.complete = progress_.complete();
  o.completionTime = progress_.completionTime();
  o.score = score();
  o.events = progress_.events();
  return o;
}

}  // namespace exercises
