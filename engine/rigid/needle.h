#pragma once
// A rigid curved suture needle (a circular arc of round wire, e.g. the SH-1 taper needle of 3-0
// braided sutures): a chain of capsules along the arc that the thread collides with, the thread
// swaged to one end, held by a needle driver's jaws or resting where it was let go. Its bending
// load at the grasp is tracked against the wire's elastic limit.

#include <limits>
#include <string>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/math/types.h"
#include "engine/rigid/instrument.h"

namespace engine {

// Local frame: the arc's centre at the origin, the arc in the xy plane, the swage end at
// (arcRadius, 0, 0), running counter-clockwise about z to the tip at angle arcAngle. At the
// swage the wire points along +y towards the tip; the thread leaves it along -y.
struct NeedleDef {
  Real arcRadius = 0.022 / kPi;  ///< of the centreline: SH-1, 22 mm along a half circle [m]
  Real wireRadius = 0.2e-3;      ///< 0.4 mm wire (assets/needles.yaml, an assumption there) [m]
  Real arcAngle = kPi;           ///< swage to tip, a half circle [rad]
  // Tensile yield of the wire [Pa]. Assumption: ASTM A313 type 302 (300-series) spring wire of
  // 0.4 mm has a tensile strength of at least 308 ksi (2124 MPa, the standard's table as
  // transcribed by interwiregroup.com); A313 gives no yield, taken as 0.75 of it. To be confirmed
  // against a needle bending test (ASTM F1874).
  Real yieldStrength = 1.6e9;
  Real friction = 0.3;  ///< Coulomb coefficient against the thread (assumption: as the jaws)
  // The capsules are chords of the arc; they are as many as keep the chord's sagitta (its
  // largest distance from the arc) under this fraction of the wire radius [-].
  Real chordTolerance = 0.05;
  Pose pose;  ///< initial pose of the local frame
};

// Empty when the definition is usable; otherwise a sentence naming the first problem.
std::string validateNeedleDef(const NeedleDef& def);

// The arc's centreline point and unit tangent (towards the tip) at angle a from the swage, local.
Vec3 needleArcPoint(const NeedleDef& def, Real a);
Vec3 needleArcTangent(const NeedleDef& def, Real a);
// The arc angle of the centreline point nearest to a local point (its angle about z, or the
// nearer end when it lies beyond the arc).
Real needleNearestAngle(const NeedleDef& def, const Vec3& local);
// Number of chord capsules: the fewest with sagitta R (1 - cos(da / 2)) <= chordTolerance r.
int needleCapsuleCount(const NeedleDef& def);
// Capsule k spans angles [k, k + 1] * arcAngle / count.
Real needleCapsuleAngle(const NeedleDef& def, int k);
// The capsules at `pose`, moving rigidly to `next` in h (h = 0: at rest), each with its own
// velocity and angular velocity so that a contact on it gets the surface point's velocity.
std::vector<Shape> needleShapes(const NeedleDef& def, const Pose& pose, const Pose& next, Real h);

// How near the wire's surface comes to a static shape: the least of (surface distance - wire
// radius) over points a quarter capsule apart along the arc, negative when they overlap; +inf
// when it is farther than `reach`. A mesh is a thin shell (its distance is never negative), so
// an overlap shows only while the wire crosses it. Detected, not resolved: the engine has no
// rigid-rigid contact.
Real needleClearance(const NeedleDef& def, const Pose& pose, const Shape& shape, Real reach);

// Elastic limit of the round wire in bending: M_y = sigma_y pi d^3 / 32 (outer fibre at yield,
// section modulus pi d^3 / 32; e.g. Gere and Goodno, Mechanics of Materials, section 5.5) [N m].
Real needleYieldMoment(const NeedleDef& def);

// A force on the needle, in its local frame, at the arc angle it acts at.
struct NeedleLoad {
  Real angle = 0;              ///< where along the arc, from the swage [rad]
  Vec3 point = Vec3::Zero();   ///< application point, local [m]
  Vec3 force = Vec3::Zero();   ///< local [N]
};

// The bending moment of the section at angle `section` from the loads outboard of it, on the
// swage side (angles below it) or the tip side (above): M = sum (p_i - x(section)) x F_i, its
// component normal to the wire's tangent there (the tangential one twists the wire) [N m].
Real needleBendingMoment(const NeedleDef& def, Real section, bool swageSide, const std::vector<NeedleLoad>& loads);
// A needle clamped at `grasp` is two curved cantilevers; the largest bending moment over the
// sections of both (the grasp and every capsule joint), each from the loads beyond it.
Real needleMaxBendingMoment(const NeedleDef& def, Real grasp, const std::vector<NeedleLoad>& loads);

// The needle point between a driver's jaws: its closest arc point to the jaws' middle axis, if
// the centreline passes closer to the axis than a jaw's half thickness (as for the thread).
struct NeedleCapture {
  bool found = false;
  Real angle = 0;     ///< arc angle of the point [rad]
  Real distance = 0;  ///< of the centreline from the jaws' axis [m]
};
NeedleCapture captureNeedleBetweenJaws(const InstrumentDef& driver, const InstrumentPose& jaws, const NeedleDef& def,
                                       const Pose& pose);

// The instrument frame (tip, orientation) as a pose; composition of poses.
Pose instrumentFrame(const InstrumentPose& p);
Pose composePoses(const Pose& outer, const Pose& inner);  ///< inner expressed in outer's frame
Pose relativePose(const Pose& outer, const Pose& world);  ///< world expressed in outer's frame

// A pose that puts the swage at `swage` with the thread leaving it along `outward`, the arc in
// the plane normal to `normal` (made orthogonal to outward); the tip lies on the side opposite
// `outward`.
Pose needlePoseAtSwage(const NeedleDef& def, const Vec3& swage, const Vec3& outward, const Vec3& normal);

// The needle held by a driver: its pose in the jaw frame, fixed from the moment the jaws closed.
struct NeedleGrasp {
  int instrument = -1;  ///< -1: free
  Real angle = 0;       ///< arc angle of the grasp point [rad]
  Pose inJaws;          ///< needle frame in the instrument frame
  bool active() const { return instrument >= 0; }
};

enum class ThreadEnd { First, Last };

enum class NeedleEventKind {
  Grasp,    ///< a driver's jaws closed on it
  Release,  ///< the jaws opened (or the driver was removed): it rests where it is
  Bent,     ///< its bending moment passed the wire's elastic limit (loadFraction > 1)
  Detached, ///< the thread broke or was cut at the swage segment: nothing is attached any more
};

struct NeedleEvent {
  Real time = 0;  ///< [s]
  NeedleEventKind kind = NeedleEventKind::Grasp;
  int needle = 0;       ///< needle id
  int instrument = -1;  ///< grasp, release: the driver
  Real angle = 0;       ///< grasp: arc angle of the grasp point [rad]
  Real moment = 0;      ///< bent: the bending moment [N m]
};

// What the world keeps of a needle between steps.
struct NeedleState {
  NeedleDef def;
  Pose pose;           ///< now (the last step's end)
  NeedleGrasp grasp;   ///< the driver that holds it, if any
  Grasp attachment;    ///< the thread point tied to the swage (anchor: the swage, local)
  std::vector<NeedleLoad> impulses;  ///< this step's loads as impulses [N s], local
  Vec3 swageImpulse = Vec3::Zero();  ///< this step's pull of the thread on the swage, world [N s]
  Real contactImpulse = 0;           ///< this step's sum of |normal impulse| of its contacts [N s]
  Vec3 swageForce = Vec3::Zero();    ///< the thread's pull on the swage, last step, world [N]
  Real contactForce = 0;     ///< sum |normal impulse| / h of the thread contacts, last step [N]
  Real bendingMoment = 0;    ///< largest over the sections, last step [N m] (0 when free)
  Real graspMoment = 0;      ///< of the section at the grasp point, last step [N m]
  Real loadFraction = 0;     ///< bendingMoment / needleYieldMoment: the renderer's cue [-]
  bool bent = false;         ///< it has passed the elastic limit at least once
  Real attachmentError = 0;  ///< distance of the attached thread point from the swage, end of step [m]
  // The static shape (index into World::shapes()) the wire comes nearest to, within 1 mm, at
  // the end of the last step, and that clearance (needleClearance; negative: overlapping) [m].
  int sceneShape = -1;
  Real sceneClearance = std::numeric_limits<Real>::infinity();
};

}  // namespace engine
