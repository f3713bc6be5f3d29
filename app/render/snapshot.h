#pragma once
// A copy of what the renderer needs from the world, taken after a step, so that the physics can
// keep stepping while a frame is drawn from it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/rigid/instrument_collision.h"
#include "engine/solver/step_report.h"
#include "engine/thread/beam_element.h"

namespace engine {
class World;
}

namespace app {

struct ThreadView {
  std::string material;
  double collisionRadius = 0;  ///< [m]
  double ruptureForce = 0;     ///< [N]
  std::vector<engine::NodeFrame> nodes;
  std::vector<char> anchored;      ///< per node: clamped in position or driven
  std::vector<double> restLength;  ///< per segment [m]
  std::vector<double> tension;     ///< per segment [N]

  int segmentCount() const { return static_cast<int>(tension.size()); }
  double maxTension() const;
  double totalRestLength() const;
};

// What a shape is, for its colour.
enum class ShapeRole {
  Obstacle,         ///< a static shape: the dome, an eyelet, a floor
  InstrumentShaft,  ///< an instrument's shaft
  InstrumentJaw,    ///< one of an instrument's jaws (its tip)
  Needle,           ///< a piece of a needle: drawn in the needle's colours by its loadFraction
};

// Per shape, parallel to WorldSnapshot::shapes: the data its colour cue reads.
struct ShapeCueState {
  ShapeRole role = ShapeRole::Obstacle;
  int instrument = -1;  ///< owning instrument id, -1 for a static shape
  // Obstacle: the instruments' penalty force on it; shaft and jaws: their instrument's contact
  // force (InstrumentView::force) [N].
  double force = 0;
  // Load over breakage load of the needle this shape is part of [-]: any shape that has one is
  // drawn as a needle (World::needle(id).loadFraction). Empty for every other shape.
  std::optional<double> loadFraction;
};

// An instrument's contact forces, for the tip cue and the panel.
struct InstrumentView {
  int id = 0;
  double threadForce = 0;    ///< World::instrument(id).contactForce: thread contacts [N]
  double obstacleForce = 0;  ///< penalty force of the static shapes it overlaps [N]
  double force() const { return threadForce + obstacleForce; }
};

struct WorldSnapshot {
  double time = 0;  ///< [s]
  std::int64_t steps = 0;
  engine::Vec3 gravity = engine::Vec3::Zero();
  std::vector<ThreadView> threads;
  std::vector<engine::Shape> shapes;  ///< World::collisionShapes(): static shapes and instrument capsules
  std::vector<ShapeCueState> shapeCues;  ///< per shape
  std::vector<InstrumentView> instruments;  ///< in id order
  // Instrument capsules overlapping static shapes: capsule indexes `shapes`, shape the static one.
  std::vector<engine::ObstacleContact> obstacleContacts;
  engine::StepReport lastStep;  ///< health of the step that produced this state
  double stepMs = 0;            ///< wall time of that step [ms]
  int breaks = 0;               ///< breaks since the start

  double maxTension() const;
  // Rupture force of the thread that carries the largest tension (0 without threads).
  double ruptureOfMaxTension() const;
};

// `obstacles` is the penalty model of instrument-obstacle contacts (its stiffness an assumption).
WorldSnapshot takeSnapshot(const engine::World& world, const engine::ObstacleContactSettings& obstacles = {});

// A box around the scene and where its threads can reach: the shapes (planes excepted), every
// node, and, for a thread hanging from one anchored node, the half-disc of its length below that
// node in the vertical plane of the thread's span (where a pendulum swings). An empty world gives a 10 cm box at the origin.
struct Bounds {
  engine::Vec3 lo = engine::Vec3::Zero();
  engine::Vec3 hi = engine::Vec3::Zero();
};
Bounds sceneBounds(const WorldSnapshot& snapshot);

}  // namespace app
