#include "engine/rigid/instrument.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/collision/closest_point.h"
#include "engine/collision/contact.h"
#include "engine/math/so3.h"

namespace engine {
namespace {

// A capsule in the instrument's local frame: axis end points and radius.
struct LocalCapsule {
  Vec3 a, b;
  Real radius;
  Real tilt;  // rotation about local y taking z onto the axis direction [rad]
};

std::array<LocalCapsule, kInstrumentShapes> localCapsules(const InstrumentGeometry& g, Real jaw) {
  const Real L = g.jawLength, rj = g.jawRadius, rs = g.shaftRadius;
  const Real half = 0.5 * jaw;
  // The jaws turn by half the angle each about the hinge (local y); closed, they touch at z = 0.
  const Vec3 up(std::cos(half), 0, std::sin(half)), down(std::cos(half), 0, -std::sin(half));
  const Vec3 hingeUp(-L, 0, rj), hingeDown(-L, 0, -rj);
  return {{
      {Vec3(-L - rs - g.shaftLength, 0, 0), Vec3(-L - rs, 0, 0), rs, 0.5 * kPi},
      {hingeUp, hingeUp + (L - rj) * up, rj, 0.5 * kPi - half},
      {hingeDown, hingeDown + (L - rj) * down, rj, 0.5 * kPi + half},
  }};
}

Shape capsuleAt(const LocalCapsule& c, const InstrumentPose& p) {
  const Mat3 R = p.orientation.toRotationMatrix();
  Shape s;
  s.type = ShapeType::Capsule;
  s.radius = c.radius;
  s.halfLength = 0.5 * (c.b - c.a).norm();
  s.pose.position = p.tip + R * (0.5 * (c.a + c.b));
  s.pose.rotation = R * Eigen::AngleAxis<Real>(c.tilt, Vec3::UnitY()).toRotationMatrix();
  return s;
}

}  // namespace

std::string validateInstrumentDef(const InstrumentDef& d) {
  const InstrumentGeometry& g = d.geometry;
  if (!(g.shaftRadius > 0) || !(g.shaftLength > 0) || !(g.jawLength > 0) || !(g.jawRadius > 0))
    return "instrument dimensions must be positive";
  if (!(g.jawRadius < g.jawLength)) return "instrument jaw radius must be less than the jaw length";
  if (!(d.maxJaw > 0) || !(d.graspAngle > 0 && d.graspAngle < d.maxJaw))
    return "instrument grasp angle must lie between 0 and the largest jaw angle";
  if (!(d.maxSpeed > 0) || !(d.maxAngularSpeed > 0) || !(d.maxJawSpeed > 0))
    return "instrument speed limits must be positive";
  if (!(d.maxJawTorque > 0)) return "instrument jaw torque must be positive";
  if (!(d.friction >= 0)) return "instrument friction must be non-negative";
  if (!d.pose.tip.allFinite() || !(std::abs(d.pose.orientation.norm() - 1) < 1e-6))
    return "instrument pose must be finite with a unit quaternion";
  return {};
}

InstrumentPose limitedStep(const InstrumentDef& def, const InstrumentPose& from, const InstrumentPose& target, Real h) {
  InstrumentPose to;
  const Vec3 d = target.tip - from.tip;
  const Real reach = def.maxSpeed * h;
  to.tip = d.norm() > reach ? Vec3(from.tip + d * (reach / d.norm())) : target.tip;
  const Real angle = from.orientation.angularDistance(target.orientation);
  const Real turn = def.maxAngularSpeed * h;
  to.orientation = angle > turn ? from.orientation.slerp(turn / angle, target.orientation) : target.orientation;
  to.orientation.normalize();
  const Real jaw = std::clamp<Real>(target.jaw, 0, def.maxJaw);
  const Real open = def.maxJawSpeed * h;
  to.jaw = from.jaw + std::clamp<Real>(jaw - from.jaw, -open, open);
  return to;
}

InstrumentPose interpolatePose(const InstrumentPose& a, const InstrumentPose& b, Real t) {
  if (t >= 1) return b;
  InstrumentPose p;
  p.tip = a.tip + t * (b.tip - a.tip);
  p.orientation = a.orientation.slerp(t, b.orientation).normalized();
  p.jaw = a.jaw + t * (b.jaw - a.jaw);
  return p;
}

InstrumentShapes instrumentShapes(const InstrumentDef& def, const InstrumentPose& pose, const InstrumentPose& next,
                                  Real h) {
  const auto now = localCapsules(def.geometry, pose.jaw);
  const auto then = localCapsules(def.geometry, next.jaw);
  InstrumentShapes out;
  for (int k = 0; k < kInstrumentShapes; ++k) {
    out[k] = capsuleAt(now[k], pose);
    out[k].friction = def.friction;
    if (h > 0) {
      const Shape later = capsuleAt(then[k], next);
      out[k].velocity = (later.pose.position - out[k].pose.position) / h;
      out[k].angularVelocity = logSO3(later.pose.rotation * out[k].pose.rotation.transpose()) / h;
    }
  }
  return out;
}

Vec3 jawOpeningRate(const InstrumentDef& def, const InstrumentPose& pose, int part, const Vec3& point) {
  if (part == 0) return Vec3::Zero();
  // localCapsules: the upper jaw turns by +angle/2 about -y through its hinge, the lower by -angle/2.
  const Real side = part == 1 ? 1 : -1;
  const Vec3 hinge(-def.geometry.jawLength, 0, side * def.geometry.jawRadius);
  const Vec3 local = pose.orientation.conjugate() * (point - pose.tip);
  return pose.orientation * Vec3(0, -0.5 * side, 0).cross(local - hinge);
}

JawCapture captureBetweenJaws(const InstrumentDef& def, const InstrumentPose& pose, const std::vector<Thread>& threads,
                              bool polyline) {
  const Real L = def.geometry.jawLength, reach = def.geometry.jawRadius;
  const Mat3 R = pose.orientation.toRotationMatrix();
  const Vec3 a = pose.tip - L * R.col(0), b = pose.tip;
  const CubicBezier axis = lineAsBezier(a, b);
  JawCapture best;
  best.distance = reach;
  for (int k = 0; k < static_cast<int>(threads.size()); ++k) {
    const Thread& t = threads[k];
    for (int i = 0; i < t.segmentCount(); ++i) {
      // A curve stays within its rest length of its chord: far segments are skipped.
      const Vec3& x0 = t.nodes()[i].x;
      const Vec3& x1 = t.nodes()[i + 1].x;
      if (closestPointsBetweenSegments(x0, x1, a, b).distance > reach + t.restLength(i)) continue;
      const CurvePair cp = closestPointsBetweenCurves(contactCurve(t, i, polyline), axis);
      if (cp.distance < best.distance) {
        best.thread = k;
        best.segment = i;
        best.u = cp.u;
        best.distance = cp.distance;
        // Held where it lies. Drawn onto the axis, it jumped sideways by up to a jaw radius in the
        // grasp's first step; drawn onto the faces' middle plane (as free thread is by closing
        // faces), it jumped across it, and where another driver held the stretch straight the
        // inextensible thread could not follow: 1.7 kN in one step as the right driver took the
        // tail's end 4 mm beyond the left's tip, 0.18 mm off its jaws' middle.
        best.anchor = R.transpose() * (contactCurve(t, i, polyline).position(cp.u) - pose.tip);
      }
    }
  }
  return best;
}

}  // namespace engine
