#include "app/render/snapshot.h"

#include <algorithm>
#include <limits>
#include <span>

#include "engine/solver/world.h"

namespace app {

double ThreadView::maxTension() const {
  double m = 0;
  for (double t : tension) m = std::max(m, t);
  return m;
}

double ThreadView::totalRestLength() const {
  double l = 0;
  for (double r : restLength) l += r;
  return l;
}

double WorldSnapshot::maxTension() const {
  double m = 0;
  for (const ThreadView& t : threads) m = std::max(m, t.maxTension());
  return m;
}

double WorldSnapshot::ruptureOfMaxTension() const {
  double m = -1, rupture = 0;
  for (const ThreadView& t : threads) {
    if (t.maxTension() > m) {
      m = t.maxTension();
      rupture = t.ruptureForce;
    }
  }
  return rupture;
}

namespace {

// The shape roles and forces: each instrument's capsules (shaft, then the two jaws) against the
// static shapes (Jourdes 2022, section 4.3.2), their penalty forces summed per instrument and per
// obstacle.
void fillShapeCues(const engine::World& world, const engine::ObstacleContactSettings& settings, WorldSnapshot& s) {
  const int count = static_cast<int>(s.shapes.size());
  const int statics = static_cast<int>(world.shapes().size());
  s.shapeCues.assign(count, ShapeCueState{});
  const std::span<const engine::Shape> obstacles(s.shapes.data(), statics);
  // After the static shapes come each instrument's capsules (a needle's shapes may follow).
  for (int first = statics; first + engine::kInstrumentShapes <= count; first += engine::kInstrumentShapes) {
    const int id = world.shapeOwner(first);
    if (id < 0 || !world.hasInstrument(id)) break;
    InstrumentView v;
    v.id = id;
    v.threadForce = world.instrument(id).contactForce;
    const std::span<const engine::Shape> capsules(s.shapes.data() + first, engine::kInstrumentShapes);
    for (engine::ObstacleContact c : engine::instrumentObstacleContacts(capsules, obstacles, settings)) {
      c.capsule += first;
      v.obstacleForce += c.force;
      s.shapeCues[c.shape].force += c.force;
      s.obstacleContacts.push_back(c);
    }
    for (int k = 0; k < engine::kInstrumentShapes; ++k) {
      ShapeCueState& cue = s.shapeCues[first + k];
      cue.role = k == 0 ? ShapeRole::InstrumentShaft : ShapeRole::InstrumentJaw;
      cue.instrument = id;
      cue.force = v.force();
    }
    s.instruments.push_back(v);
  }
  // The needles' chord capsules follow the instruments': each shows its needle's bending load.
  for (int i = statics; i < count; ++i) {
    const int needle = world.shapeNeedle(i);
    if (needle < 0) continue;
    ShapeCueState& cue = s.shapeCues[i];
    cue.role = ShapeRole::Needle;
    cue.loadFraction = world.needle(needle).loadFraction;
  }
}

}  // namespace

WorldSnapshot takeSnapshot(const engine::World& world, const engine::ObstacleContactSettings& obstacles) {
  WorldSnapshot s;
  s.time = world.time();
  s.steps = world.stepCount();
  s.gravity = world.def().gravity;
  s.shapes = world.collisionShapes();  // the static shapes, then the instruments' capsules
  fillShapeCues(world, obstacles, s);
  s.threads.reserve(world.threads().size());
  for (const engine::Thread& thread : world.threads()) {
    ThreadView v;
    v.material = thread.material().name;
    v.collisionRadius = 0.5 * thread.material().collisionDiameter;
    v.ruptureForce = thread.material().ruptureForce;
    v.nodes.reserve(thread.nodes().size());
    v.anchored.reserve(thread.nodes().size());
    for (const engine::ThreadNode& n : thread.nodes()) {
      v.nodes.push_back(n.frame());
      v.anchored.push_back(n.fixedPosition ? 1 : 0);
    }
    for (const engine::Drive& d : thread.drives())
      if (d.node >= 0 && d.node < static_cast<int>(v.anchored.size())) v.anchored[d.node] = 1;
    for (int i = 0; i < thread.segmentCount(); ++i) {
      v.restLength.push_back(thread.restLength(i));
      v.tension.push_back(thread.segments()[i].tension);
    }
    s.threads.push_back(std::move(v));
  }
  return s;
}

Bounds sceneBounds(const WorldSnapshot& snapshot) {
  const double inf = std::numeric_limits<double>::infinity();
  engine::Vec3 lo = engine::Vec3::Constant(inf), hi = engine::Vec3::Constant(-inf);
  auto grow = [&](const engine::Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const engine::Shape& shape : snapshot.shapes) {
    if (shape.type == engine::ShapeType::Plane) continue;
    const auto [a, b] = shape.bounds();
    grow(a);
    grow(b);
  }
  const double g = snapshot.gravity.norm();
  const engine::Vec3 down = g > 0 ? engine::Vec3(snapshot.gravity / g) : engine::Vec3::Zero();
  for (const ThreadView& t : snapshot.threads) {
    for (const engine::NodeFrame& n : t.nodes) grow(n.x);
    if (g == 0) continue;
    const double length = t.totalRestLength();
    // The horizontal directions the thread spans now, from its first to its last node.
    engine::Vec3 span = t.nodes.back().x - t.nodes.front().x;
    span -= span.dot(down) * down;
    const engine::Vec3 side = span.norm() > 1e-9 ? engine::Vec3(span.normalized()) : engine::Vec3::Zero();
    int anchors = 0;
    for (char a : t.anchored) anchors += a ? 1 : 0;
    if (anchors != 1) continue;  // free, or held at two places: it stays near where it is
    for (std::size_t i = 0; i < t.nodes.size(); ++i) {
      if (!t.anchored[i]) continue;
      // Hanging from the anchor, the thread swings in the vertical plane of its span.
      const engine::Vec3 c = t.nodes[i].x;
      grow(c + length * side);
      grow(c - length * side);
      grow(c + length * down);
    }
  }
  if (!(lo.array() <= hi.array()).all()) return {engine::Vec3::Constant(-0.05), engine::Vec3::Constant(0.05)};
  return {lo, hi};
}

}  // namespace app
