#pragma once
// An XPBD Cosserat rod, the position-based alternative to the beam thread for the speed against
// accuracy bench: positions at nodes, one orientation per segment (Kugelstadt and Schoemer 2016,
// "Position and orientation based Cosserat rods"), stretch-shear and bend-twist constraints
// with compliance from the same Material as the beam (XPBD, Macklin, Mueller and Chentanez
// 2016), collisions against the rigid Shapes and with itself as inequality constraints with
// position-based Coulomb friction. Built from the same ThreadDef: clamps, loads with ramps,
// point masses and drives. No wall clock, fixed iteration order: deterministic.

#include <utility>
#include <vector>

#include "engine/collision/segment_bvh.h"
#include "engine/collision/shape.h"
#include "engine/solver/settings.h"
#include "engine/solver/step_report.h"
#include "engine/thread/thread.h"

namespace engine::xpbd {

struct RodSettings {
  int iterations = 10;  ///< constraint sweeps per substep
  int substeps = 1;     ///< substeps per time step (Macklin et al. 2019 "small steps")
  bool contacts = true;     ///< rod-shape contacts
  bool selfContact = true;  ///< segment-segment contacts
  Real threadFriction = 0.1;  ///< Coulomb coefficient rod on rod
};

// Material-frame compliances of one segment of rest length l, from the energy l/2 C^T K C of
// each constraint (Kugelstadt and Schoemer 2016, stretch-shear and bend-twist energies): stretch-shear K = diag(E A, kappa G A, kappa G A),
// bend-twist K = diag(G J, E I, E I); the tangent is the body x axis as in Thread.
struct SegmentCompliance {
  Vec3 stretchShear = Vec3::Zero();  ///< 1 / (l K_ss) [1/N]
  Vec3 bendTwist = Vec3::Zero();     ///< 1 / (l K_bt) [1/(N m^3)]
};
SegmentCompliance segmentCompliance(const Material& m, Real l);

// Stretch-shear strain Gamma = (x1 - x0) / l - d1(q) (Kugelstadt and Schoemer 2016, their d3 is
// the body x axis d1 here) and its Jacobian with respect to a rotation vector dtheta applied
// on the left, q <- exp(dtheta) q: dGamma/dtheta = [d1]x.
Vec3 stretchShearStrain(const Vec3& x0, const Vec3& x1, const Quat& q, Real l);
Mat3 stretchShearRotationJacobian(const Quat& q);

// Darboux vector Omega = (2 / l) Im(conj(q0) q1) in the body frame of q0 (ibid.), the sign of
// conj(q0) q1 chosen with a non-negative real part (the rest shape is straight, Omega0 = 0), and
// its Jacobian with respect to dtheta1 (left rotation of q1); that of dtheta0 is its negative.
Vec3 darboux(const Quat& q0, const Quat& q1, Real l);
Mat3 darbouxJacobian(const Quat& q0, const Quat& q1, Real l);

class CosseratRod {
 public:
  // def must pass validateThreadDef.
  CosseratRod(const ThreadDef& def, const RodSettings& settings);

  // One time step h with `substeps` substeps of `iterations` sweeps each. world supplies gravity
  // and mass damping (solver.dampingMass); shapes are the obstacles. Non-finite results restore
  // the state before the step and are flagged.
  StepReport step(const WorldDef& world, const std::vector<Shape>& shapes);

  Real time() const { return time_; }
  int nodeCount() const { return static_cast<int>(x_.size()); }
  int segmentCount() const { return static_cast<int>(q_.size()); }
  const std::vector<Vec3>& positions() const { return x_; }
  const std::vector<Quat>& orientations() const { return q_; }
  const std::vector<Vec3>& velocities() const { return v_; }
  Real restLength(int segment) const { return rest_[segment]; }
  Real totalLength() const;  ///< sum of the chords [m]
  const Material& material() const { return material_; }
  const RodSettings& settings() const { return settings_; }

 private:
  struct SelfPair {
    int a = 0, b = 0;
    Real lambda = 0;
  };
  struct ShapeContact {
    int node = 0;  ///< node index, or segmentCount() + s for segment s's midpoint
    int shape = 0;
    Real lambda = 0;
  };
  void substep(Real h, const WorldDef& world, const std::vector<Shape>& shapes, StepReport& report);
  void findContacts(const std::vector<Shape>& shapes, Real h);
  void projectStretchShear(int s, Real invH2);
  void projectBendTwist(int s, Real invH2);
  void projectClamp(int k, Real invH2);
  void projectShapeContact(ShapeContact& c, const std::vector<Shape>& shapes);
  void projectSelfContact(SelfPair& p);
  // Left rotation by the small rotation vector dtheta, renormalised.
  static void rotate(Quat& q, const Vec3& dtheta);
  Mat3 inverseInertiaWorld(int s) const;

  Material material_;
  RodSettings settings_;
  std::vector<Vec3> x_, v_, xPrevious_;
  std::vector<Quat> q_, qPrevious_;
  std::vector<Vec3> omega_;   ///< segment angular velocities, world frame [rad/s]
  std::vector<Real> w_;       ///< node inverse masses (0: clamped or driven) [1/kg]
  std::vector<Vec3> wq_;      ///< segment inverse body inertias [1/(kg m^2)]
  std::vector<Real> rest_;    ///< segment rest lengths [m]
  std::vector<SegmentCompliance> compliance_;
  std::vector<Vec3> lambdaSS_, lambdaBT_;
  // A rotation clamp is a bend-twist constraint over half a segment between the clamp's fixed
  // frame and the segment at the clamped node, so that bending starts at the node itself.
  struct RotationClamp {
    int segment = 0;
    Quat frame = Quat::Identity();
    bool before = true;  ///< the clamp's frame precedes the segment along the rod
    Vec3 lambda = Vec3::Zero();
  };
  std::vector<RotationClamp> rotationClamps_;
  std::vector<PointLoad> loads_;
  std::vector<Drive> drives_;
  std::vector<SelfPair> selfPairs_;
  std::vector<ShapeContact> shapeContacts_;
  SegmentBvh bvh_;
  std::vector<Aabb> boxes_;
  std::vector<std::pair<int, int>> pairs_;
  int minGap_ = 2;
  Real time_ = 0;
};

}  // namespace engine::xpbd
