#pragma once
// Where a kinematic instrument's capsules overlap the static obstacles (the dome mesh, the eyelet
// tori, spheres, planes, capsules, cylinders), and a force estimate for the colour cues
// (Jourdes 2022, section 4.3.2: a rigid object under excessive force changes colour). The thread
// never sees these contacts: an instrument is kinematic and goes where it is commanded, so the
// obstacle cannot push it back; the force is a model, not a solved impulse.

#include <span>
#include <vector>

#include "engine/collision/shape.h"

namespace engine {

// Penalty model of the obstacle's surface: a capsule overlapping it by `depth` is pushed with
// stiffness * depth. The stiffness is an assumption for the cue, not a measured property of any
// dome: 2 N per millimetre of overlap, so that an FRS exercise's warnings (2 N on the dome, 5 N
// on an instrument) come at 0.5 mm and 1.25 mm into the skin with both jaws, a visible overlap
// for a 1 mm jaw radius.
struct ObstacleContactSettings {
  Real stiffness = 2000;     ///< penalty stiffness of the obstacle surface [N/m]
  Real margin = 0;           ///< also report capsules this close to touching (depth > -margin) [m]
  // A mesh is searched this far beyond the capsule's radius: an axis deeper than this inside a
  // closed mesh is not seen. The FRS dome's wall is 3 mm thick: no point is 1.5 mm inside it.
  Real meshSearch = 2e-3;  ///< [m]
};

struct ObstacleContact {
  int capsule = 0;              ///< index into the capsules given
  int shape = 0;                ///< index into the shapes given
  int triangle = -1;            ///< mesh triangle of the closest surface point, -1 otherwise
  Real depth = 0;               ///< overlap: capsule radius minus the axis' signed distance [m], > 0 touching
  Vec3 point = Vec3::Zero();    ///< closest obstacle surface point to the deepest axis point [m]
  Vec3 normal = Vec3::UnitZ();  ///< out of the obstacle, the way the capsule would have to move
  Vec3 axisPoint = Vec3::Zero();  ///< the capsule axis point of least signed distance [m]
  Real force = 0;               ///< stiffness * max(depth, 0) [N]
};

// One contact per (capsule, shape) pair that overlaps (or is within the margin): the capsule
// axis point of least signed distance to the shape. Capsules must be ShapeType::Capsule; shapes
// of any type. Signed distances: exact for spheres, capsules, cylinders and planes (convex, so
// unimodal along the axis); for tori the axis is sampled at a quarter of the ring radius before a
// golden-section refinement; for meshes each candidate triangle's distance is minimised exactly
// (it is convex along a line), and a point is inside a closed, outward-wound mesh when it lies
// behind the face of its closest triangle (of tied triangles, the one it faces most squarely).
// Deterministic: shapes in order, triangles in index order.
std::vector<ObstacleContact> instrumentObstacleContacts(std::span<const Shape> capsules, std::span<const Shape> shapes,
                                                        const ObstacleContactSettings& settings);

// The sum of the contacts' forces [N].
Real totalObstacleForce(const std::vector<ObstacleContact>& contacts);

}  // namespace engine
