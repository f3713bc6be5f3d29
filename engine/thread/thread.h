#pragma once
// A suture thread: a chain of corotational beam nodes with a length constraint per segment
// (Jourdes 2022, section 3.2-3.3), built from a ThreadDef.

#include <vector>

#include "engine/math/types.h"
#include "engine/thread/beam_element.h"
#include "engine/thread/material.h"

namespace engine {

// Which length each segment keeps.
enum class LengthConstraintKind {
  Bezier,  ///< Bezier arc length, eq. 11-13 (this method)
  Chord,   ///< straight node-to-node distance
  None,    ///< no constraint: the beam's axial stiffness alone
};

// Node indices in definitions may count from the end: -1 is the last node.
struct Clamp {
  int node = 0;
  bool position = true;
  bool rotation = true;
  Vec3 spin = Vec3::Zero();  ///< a rotation clamp turns at this world-frame rate (twisting an end) [rad/s]
};

// A clamped node's rotation turning at a fixed rate.
struct Spin {
  int node = -1;
  Vec3 rate = Vec3::Zero();  ///< [rad/s]
};

struct PointLoad {
  int node = -1;
  Vec3 force = Vec3::Zero();   ///< [N]
  Vec3 torque = Vec3::Zero();  ///< [N m]
  Real rampTime = 0;           ///< the load rises linearly from zero over this time [s]
  Real rampStart = 0;          ///< ... starting at this time; zero before it [s]
  // The fraction of the load applied at time t.
  Real scale(Real t) const {
    if (t < rampStart) return 0;
    return rampTime > 0 && t - rampStart < rampTime ? (t - rampStart) / rampTime : 1;
  }
};

struct PointMass {
  int node = -1;
  Real mass = 0;  ///< added at the node [kg]
};

struct Keyframe {
  Real time = 0;              ///< [s]
  Vec3 position = Vec3::Zero();  ///< [m]
};

// A node's position follows keyframes, linearly interpolated and held after the last one.
struct Drive {
  int node = -1;
  std::vector<Keyframe> keyframes;
  Vec3 position(Real t) const;
};

struct ThreadDef {
  Material material;
  Real length = 0.12;  ///< rest length [m]
  int segments = 40;
  Vec3 start = Vec3::Zero();          ///< first node of the straight initial shape [m]
  Vec3 direction = Vec3::UnitX();     ///< direction of the initial shape
  // Initial shape as a polyline (see initial_shape.h); when given, it replaces start/direction
  // and the nodes are laid along it at equal arc lengths. It must be at least `length` long.
  std::vector<Vec3> centerline;
  LengthConstraintKind lengthConstraint = LengthConstraintKind::Bezier;
  bool compliant = false;  ///< constraint compliance C = L / (E A) (real axial behaviour) or rigid
  // When positive, the thread starts stress-free in its initial shape (the rest shape is the
  // initial one, as a suture taken from its package keeps its coils) and its rest shape relaxes
  // linearly to straight over this time [s]. An initial shape far from equilibrium (a pre-tied
  // knot in a stiff thread) is otherwise released all at once in the first step.
  Real shapeRelaxTime = 0;
  std::vector<Clamp> clamps;
  std::vector<PointLoad> loads;
  std::vector<PointMass> pointMasses;
  std::vector<Drive> drives;
};

struct ThreadNode {
  Vec3 x = Vec3::Zero();  ///< position [m]
  Quat q = Quat::Identity();  ///< orientation; its x axis is the thread tangent
  Vec3 v = Vec3::Zero();  ///< linear velocity [m/s]
  Vec3 w = Vec3::Zero();  ///< angular velocity, world frame [rad/s]
  Real mass = 0;          ///< lumped mass [kg]
  Vec3 inertia = Vec3::Zero();  ///< lumped rotational inertia about the body axes [kg m^2]
  bool fixedPosition = false;
  bool fixedRotation = false;

  NodeFrame frame() const { return NodeFrame{x, q.toRotationMatrix()}; }
};

struct ThreadSegment {
  BeamElement beam;
  Real compliance = 0;  ///< constraint compliance C [m/N]
  Real tension = 0;     ///< length multiplier of the last step, positive when stretched [N]
  Real work = 0;        ///< constraint work of the last step, section 3.5 [J]
};

class Thread {
 public:
  // Builds the thread; def must be valid (validateThreadDef returns no error).
  explicit Thread(const ThreadDef& def);

  const Material& material() const { return material_; }
  LengthConstraintKind lengthConstraint() const { return lengthConstraint_; }
  int nodeCount() const { return static_cast<int>(nodes_.size()); }
  int segmentCount() const { return static_cast<int>(segments_.size()); }
  std::vector<ThreadNode>& nodes() { return nodes_; }
  const std::vector<ThreadNode>& nodes() const { return nodes_; }
  std::vector<ThreadSegment>& segments() { return segments_; }
  const std::vector<ThreadSegment>& segments() const { return segments_; }
  const std::vector<PointLoad>& loads() const { return loads_; }
  const std::vector<Drive>& drives() const { return drives_; }
  const std::vector<Spin>& spins() const { return spins_; }

  // Current arc length of segment i (Bezier, or chord for a chord-constrained thread) [m].
  Real segmentLength(int i) const;
  Real restLength(int i) const { return segments_[i].beam.restLength; }
  // Elastic energy of the beams and of compliant constraints [J].
  Real elasticEnergy() const;

  // Sets the rest shape for time t (ThreadDef::shapeRelaxTime); no effect once it is straight.
  void relaxRestShape(Real t);

  // Cuts segment i out: this thread keeps nodes [0, i], the returned one holds the rest, with the
  // loads, drives and clamps of its nodes. The cut segment's tension is released.
  Thread splitAt(int segment);
  // Cuts the thread at node i (0 < i < nodeCount - 1) without losing material: this thread keeps
  // nodes [0, i], the returned one nodes [i, end] starting with a copy of node i, so that the two
  // rest lengths add up to the original. Node i's mass and inertia are shared between the copies
  // in proportion to the half segments each keeps; loads, drives and spins of nodes after i move.
  Thread splitAtNode(int node);

 private:
  Thread() = default;
  // Both splits: the returned tail holds nodes and segments from `first` on (with the relaxing
  // rest shape), this keeps segments [0, keepSegments) and their nodes; loads, drives and spins
  // on nodes from `moveFrom` on go with the tail.
  Thread detachTail(int first, int keepSegments, int moveFrom);

  Material material_;
  LengthConstraintKind lengthConstraint_ = LengthConstraintKind::Bezier;
  std::vector<ThreadNode> nodes_;
  std::vector<ThreadSegment> segments_;
  std::vector<PointLoad> loads_;
  std::vector<Drive> drives_;
  std::vector<Spin> spins_;
  // Rest coordinates of each element in the initial shape, while it relaxes (else empty).
  std::vector<Vec12> initialRest_;
  Vec12 straightRest_ = Vec12::Zero();  // the straight rest data, the same for every element
  Real shapeRelaxTime_ = 0;
};

// A node index that may count from the end (-1 is the last of `count` nodes) as an index.
inline int resolveNode(int node, int count) { return node < 0 ? count + node : node; }

// Empty when the definition can be built; otherwise a sentence naming the first problem.
std::string validateThreadDef(const ThreadDef& def);

}  // namespace engine
