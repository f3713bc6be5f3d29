#pragma once
// Kinematic instruments (needle drivers, scissors): rigid bodies made of capsules that follow a
// commanded pose (tip, orientation, jaw angle) within speed limits. They push the thread through
// contacts on moving surfaces (Jourdes 2022, section 3.4, with the surface velocity in the
// target), grasp it with bilateral attachment rows, and cut it. Geometry and limits are data.

#include <array>
#include <vector>

#include "engine/collision/shape.h"
#include "engine/math/types.h"
#include "engine/thread/thread.h"

namespace engine {

enum class InstrumentKind { NeedleDriver, Scissors };

// Local frame: origin at the tip (the middle of the closed jaws' ends), x along the jaws towards
// the tip, z the opening direction. The jaws hinge at x = -jawLength; the shaft ends a shaft
// radius behind the hinge (the wrist's clevis), so its cap reaches the hinge.
struct InstrumentGeometry {
  Real shaftRadius = 4e-3;     ///< 8 mm da Vinci-like instrument [m]
  Real shaftLength = 0.06;     ///< modelled length of the shaft behind the wrist [m]
  Real jawLength = 10e-3;      ///< hinge to tip [m]
  Real jawRadius = 1.0e-3;     ///< half thickness of a jaw; the closed jaws touch [m]
};

struct InstrumentPose {
  Vec3 tip = Vec3::Zero();             ///< [m]
  Quat orientation = Quat::Identity();  ///< x axis along the jaws
  Real jaw = 0;                         ///< opening angle between the jaws [rad], 0 closed
};

struct InstrumentDef {
  InstrumentKind kind = InstrumentKind::NeedleDriver;
  InstrumentGeometry geometry;
  InstrumentPose pose;           ///< initial pose
  Real maxJaw = 0.6;             ///< jaw angle range [0, maxJaw] [rad]
  Real graspAngle = 0.15;        ///< below this angle the jaws hold (or the blades cut) [rad]
  Real maxSpeed = 0.5;           ///< fastest tip motion towards the target [m/s]
  Real maxAngularSpeed = 10.0;   ///< fastest turn towards the target [rad/s]
  Real maxJawSpeed = 10.0;       ///< fastest jaw motion [rad/s]
  // The most the drive opens the jaws against: the moment about the jaw angle, a force at each
  // tip times the jaw length (0.02: 2 N at the tips of 10 mm jaws). Grip forces measured at the
  // da Vinci's tips run from 2.26 N (double fenestrated grasper) to 39.9 N (clip applier)
  // (Journal of Endourology 25:523, 2011); the opening force is taken as the weakest of them.
  Real maxJawTorque = 0.02;      ///< [N m]
  Real friction = 0.3;           ///< Coulomb coefficient against the thread
};

// Empty when the definition is usable; otherwise a sentence naming the first problem.
std::string validateInstrumentDef(const InstrumentDef& def);

inline constexpr int kInstrumentShapes = 3;  ///< shaft, upper jaw, lower jaw
using InstrumentShapes = std::array<Shape, kInstrumentShapes>;

// The target clamped to the jaw range and approached from `from` at most at the speed limits
// over h: a teleported target is followed, not jumped to.
InstrumentPose limitedStep(const InstrumentDef& def, const InstrumentPose& from, const InstrumentPose& target, Real h);
// Linear in tip and jaw, geodesic in orientation; t in [0, 1].
InstrumentPose interpolatePose(const InstrumentPose& a, const InstrumentPose& b, Real t);
// The capsules at `pose`, with the velocities of moving from `pose` to `next` in h (h = 0: at
// rest). Each capsule's velocity is its own rigid motion, so an opening jaw moves its surface.
InstrumentShapes instrumentShapes(const InstrumentDef& def, const InstrumentPose& pose, const InstrumentPose& next,
                                  Real h);

// How fast a point on part `part` (0 shaft, 1 upper jaw, 2 lower jaw) at world `point` moves per
// radian of jaw opening: each jaw turns half the angle about its hinge [m/rad]. An impulse on the
// thread dotted with it is the moment the drive exerts.
Vec3 jawOpeningRate(const InstrumentDef& def, const InstrumentPose& pose, int part, const Vec3& point);

// The point between the jaws the thread is held at: in the plane between them (z = 0), where the
// thread crosses it across their width, in the local frame.
struct JawCapture {
  int thread = -1;  ///< -1: no thread within the jaws
  int segment = 0;
  Real u = 0;
  Vec3 anchor = Vec3::Zero();  ///< local frame [m]
  Real distance = 0;           ///< of the thread's centreline from the middle axis [m]
};
// The closest thread point to the jaws' middle axis (hinge to tip), if it lies within the jaw
// gap: closer to the axis than a jaw's half thickness.
JawCapture captureBetweenJaws(const InstrumentDef& def, const InstrumentPose& pose, const std::vector<Thread>& threads,
                              bool polyline);

// A grasp: the thread point (segment, u) tied to a point fixed in the instrument.
struct Grasp {
  int thread = -1;  ///< -1: holding nothing
  int segment = 0;
  Real u = 0;
  Vec3 anchor = Vec3::Zero();  ///< local frame [m]
  /// Across the jaw plane (local z), the offsets from p(u) of the thread points a jaw radius
  /// behind and ahead of it as grasped [m]: the jaw-plane rows keep them, as the anchor keeps the
  /// point (no snap).
  std::array<Real, 2> planeOffset{};
  bool active() const { return thread >= 0; }
};

enum class InstrumentEventKind {
  Grasp,    ///< the jaws closed on the thread
  Release,  ///< the jaws opened and let the thread go
  Drop,     ///< the grasp was lost without opening: the thread broke or was cut there, or the instrument was removed
  Cut,      ///< the scissors cut a thread in two
};

struct InstrumentEvent {
  Real time = 0;  ///< [s]
  InstrumentEventKind kind = InstrumentEventKind::Grasp;
  int instrument = 0;  ///< instrument id
  int thread = 0;      ///< grasped, released, dropped or cut thread
  int segment = 0;     ///< grasp: its segment; cut: the node the thread was cut at
  Real u = 0;          ///< grasp: curve parameter
  int newThread = -1;  ///< cut: the index of the tail piece
};

// What the world keeps of an instrument between steps.
struct InstrumentState {
  InstrumentDef def;
  InstrumentPose pose;    ///< now (the last step's end)
  InstrumentPose target;  ///< as commanded, before the limits
  InstrumentPose goal;    ///< where this step ends (the target under the speed limits)
  Grasp grasp;
  Real contactImpulse = 0;  ///< sum of |normal impulse| of the shape contacts in this step [N s]
  Vec3 graspImpulse = Vec3::Zero();  ///< attachment impulse on the thread in this step [N s]
  Real contactForce = 0;   ///< contactImpulse / h of the last step, for the force cue [N]
  Real graspForce = 0;     ///< |graspImpulse| / h of the last step [N]
  Real jawLoad = 0;  ///< the thread's moment against opening the jaws, times h, in the last solve [N m s]
};

}  // namespace engine
