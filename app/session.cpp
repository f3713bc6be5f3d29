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
  // The work between the eyelets, where the knot is tied: the middle half of the thread as it
  // starts (straight through both eyelets, centred on them), and the height the drivers lift the
  // strands to. The tails' ends may leave the frame; with the whole thread in it the knot was a
  // few pixels across.
  const std::vector<engine::ThreadNode>& nodes = exercise_->world().threads().front().nodes();
  const std::size_t n = nodes.size();
  Bounds b;
  b.lo = b.hi = nodes[n / 4].x;
  for (std::size_t i = n / 4; i <= 3 * n / 4; ++i) {
    b.lo = b.lo.cwiseMin(nodes[i].x);
    b.hi = b.hi.cwiseMax(nodes[i].x);
  }
  b.lo -= engine::Vec3(0.01, 0.02, 0.01);
  b.hi += engine::Vec3(0.01, 0.02, 0.06);
  return b;
}

}  // namespace app
