#include "app/session.h"

namespace app {

SceneSession::SceneSession(const engine::Scene& scene, double warningFraction)
    : scene_(scene), world_(scene.world), driver_(world_), metrics_(scene.world.timeStep, warningFraction) {
  for (const engine::ThreadDef& t : scene.threads) world_.createThread(t);
  for (const engine::Shape& s : scene.shapes) world_.addShape(s);
  driver_ = TargetDriver(world_);
}

exercises::InstrumentTargets SceneSession::restingTargets() const { return app::restingTargets(driver_, world_); }

engine::StepReport SceneSession::step(const exercises::InstrumentTargets& targets) {
  const engine::StepReport r = stepWithTargets(driver_, targets, world_);
  // Scenes have no instrument bodies, so no instrument contacts; the tips are the targets.
  metrics_.addStep(world_, targets, {});
  return r;
}

void SceneSession::finish(RunReport& report) {
  report.setFinalState(world_);
  report.setMetrics(metrics_.metrics());
}

ExerciseSession::ExerciseSession(std::unique_ptr<exercises::FrsDomeKnotExercise> exercise, std::string file)
    : exercise_(std::move(exercise)), file_(std::move(file)) {}

RunReport ExerciseSession::makeReport(engine::Real duration) const {
  const exercises::FrsDomeKnotConfig& c = exercise_->config();
  return RunReport(exercises::kFrsDomeKnotName, file_, duration, c.timeStep, {c.segments});
}

void ExerciseSession::finish(RunReport& report) {
  exercise_->finish();
  report.setFinalState(exercise_->world());
  report.setMetrics(exercise_->metrics());
  report.setExercise(exercise_->outcome());
}

std::array<bool, 2> ExerciseSession::holding() const {
  std::array<bool, 2> h{};
  for (const Hand hand : {Hand::Left, Hand::Right}) {
    const int id = exercise_->instruments()[static_cast<int>(instrumentOf(hand))];
    h[static_cast<int>(hand)] = exercise_->world().instrument(id).grasp.active();
  }
  return h;
}

std::optional<Bounds> ExerciseSession::focus() const {
  const std::vector<engine::ThreadNode>& nodes = exercise_->world().threads().front().nodes();
  Bounds b;
  b.lo = b.hi = nodes.front().x;
  for (const engine::ThreadNode& n : nodes) {
    b.lo = b.lo.cwiseMin(n.x);
    b.hi = b.hi.cwiseMax(n.x);
  }
  b.lo -= engine::Vec3(0.03, 0.03, 0.01);
  b.hi += engine::Vec3(0.03, 0.03, 0.04);
  return b;
}

}  // namespace app
