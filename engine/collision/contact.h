#pragma once
// Contacts of threads with themselves, with each other and with rigid shapes, found on the
// continuous Bezier centreline (Jourdes 2022, section 3.4), or on the straight segments between
// nodes for the polyline baseline the paper argues against.

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/collision/segment_bvh.h"
#include "engine/collision/shape.h"
#include "engine/thread/thread.h"

namespace engine {

struct ContactSettings {
  bool enabled = true;
  bool selfContact = true;    ///< thread-thread contacts
  bool polyline = false;      ///< straight segments instead of the Bezier curve (baseline)
  Real tolerance = 0;         ///< epsilon of eq. 15: extra clearance kept between surfaces [m]
  Real margin = 0;            ///< contacts are made this far before touching [m] (0: the radius)
  Real threadFriction = 0.1;  ///< Coulomb coefficient thread on thread
  Real stabilization = 1.0;   ///< fraction of a penetration pushed out per step
};

// A point of a thread's centreline: segment and curve parameter.
struct CurveLocation {
  int thread = 0;
  int segment = 0;
  Real u = 0;
};

struct Contact {
  CurveLocation a;            ///< the thread point the normal points to
  CurveLocation b;            ///< the other thread point (thread-thread contacts)
  int shape = -1;             ///< or the shape (thread-shape contacts)
  int triangle = -1;          ///< mesh triangle
  int feature = 0;            ///< 0 interior (edge-edge); 1, 2: a's start, end node; 3, 4: b's
  Vec3 pointA = Vec3::Zero();  ///< centreline point on a [m]
  Vec3 pointB = Vec3::Zero();  ///< centreline point on b, or the surface point [m]
  Vec3 normal = Vec3::UnitZ();  ///< from b towards a
  Real gap = 0;       ///< n.(pa - pb) - radii - tolerance; negative means penetration [m]
  Real friction = 0;  ///< Coulomb coefficient
  Vec3 impulse = Vec3::Zero();  ///< solved (normal, tangent 1, tangent 2) impulse [N s]

  bool threadThread() const { return shape < 0; }
  // Identifies the same contact in the next step, for warm starting.
  std::uint64_t key() const;
};

// Per-thread broad-phase state, kept between steps.
class ContactDetector {
 public:
  // Finds all contacts at the threads' current positions, including those that the node
  // velocities `motion` (per thread and node: the step's predicted, contact-free motion) would
  // close within the time step h (no tunnelling), reaching at most `sweep`.
  void detect(const std::vector<Thread>& threads, const std::vector<std::vector<Vec3>>& motion,
              const std::vector<Shape>& shapes, const ContactSettings& settings, Real h, Real sweep,
              std::vector<Contact>& out);

 private:
  std::vector<SegmentBvh> trees_;
  std::vector<std::vector<Aabb>> boxes_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<int> hits_;
  std::vector<std::vector<CubicBezier>> curves_;  // contact curve of each segment
  std::vector<int> triangles_;
  // Per shape index: a mesh's triangles in world space, kept while the shape keeps its mesh and
  // pose (the dome never moves; transforming the corners on every query was a quarter of a
  // knot's step).
  struct WorldMesh {
    std::shared_ptr<const TriangleMesh> mesh;  // held, so that its address is not reused
    Pose pose;
    std::vector<WorldTriangle> triangles;
  };
  std::vector<WorldMesh> worldMeshes_;
  const std::vector<WorldTriangle>& worldTriangles(int shapeIndex, const Shape& shape);
};

// The segment's curve used for contacts: the Bezier of eq. 7, or the straight chord.
CubicBezier contactCurve(const Thread& thread, int segment, bool polyline);

}  // namespace engine
