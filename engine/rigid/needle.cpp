#include "engine/rigid/needle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/collision/closest_point.h"
#include "engine/collision/triangle_mesh.h"
#include "engine/math/so3.h"

namespace engine {
namespace {

// More chords than this would only mean a needle far thinner than its curve.
constexpr int kMaxCapsules = 256;

Shape capsuleBetween(const Vec3& a, const Vec3& b, Real radius, const Pose& pose) {
  Shape s;
  s.type = ShapeType::Capsule;
  s.radius = radius;
  s.halfLength = 0.5 * (b - a).norm();
  s.pose.position = pose.toWorld(0.5 * (a + b));
  const Mat3 axis = Quat::FromTwoVectors(Vec3::UnitZ(), (b - a).normalized()).toRotationMatrix();
  s.pose.rotation = pose.rotation * axis;
  return s;
}

}  // namespace

std::string validateNeedleDef(const NeedleDef& d) {
  if (!(d.arcRadius > 0)) return "needle arc radius must be positive";
  if (!(d.wireRadius > 0)) return "needle wire radius must be positive";
  if (!(d.wireRadius < d.arcRadius)) return "needle wire radius must be less than the arc radius";
  if (!(d.arcAngle > 0 && d.arcAngle < 2 * kPi)) return "needle arc angle must lie between 0 and 2 pi";
  if (!(d.yieldStrength > 0)) return "needle yield strength must be positive";
  if (!(d.friction >= 0)) return "needle friction must be non-negative";
  if (!(d.chordTolerance > 0 && d.chordTolerance <= 1)) return "needle chord tolerance must lie in (0, 1]";
  const Mat3& R = d.pose.rotation;
  if (!d.pose.position.allFinite() || !R.allFinite() || !(R.transpose() * R).isIdentity(1e-9) || !(R.determinant() > 0))
    return "needle pose must be finite with a rotation matrix";
  return {};
}

Vec3 needleArcPoint(const NeedleDef& def, Real a) { return def.arcRadius * Vec3(std::cos(a), std::sin(a), 0); }

Vec3 needleArcTangent(const NeedleDef&, Real a) { return Vec3(-std::sin(a), std::cos(a), 0); }

Real needleNearestAngle(const NeedleDef& def, const Vec3& local) {
  Real a = std::atan2(local.y(), local.x());
  if (a < 0) a += 2 * kPi;
  if (a <= def.arcAngle) return a;
  // Beyond the tip: the nearer end by the angle left over on each side.
  return a - def.arcAngle < 2 * kPi - a ? def.arcAngle : 0;
}

int needleCapsuleCount(const NeedleDef& def) {
  // Sagitta of a chord over da: R (1 - cos(da / 2)).
  const Real c = 1 - def.chordTolerance * def.wireRadius / def.arcRadius;
  const Real halfAngle = std::acos(std::clamp<Real>(c, -1, 1));
  return std::clamp(static_cast<int>(std::ceil(def.arcAngle / (2 * halfAngle))), 1, kMaxCapsules);
}

Real needleCapsuleAngle(const NeedleDef& def, int k) { return def.arcAngle * k / needleCapsuleCount(def); }

std::vector<Shape> needleShapes(const NeedleDef& def, const Pose& pose, const Pose& next, Real h) {
  const int n = needleCapsuleCount(def);
  std::vector<Shape> out;
  out.reserve(n);
  const Vec3 spin = h > 0 ? Vec3(logSO3(next.rotation * pose.rotation.transpose()) / h) : Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const Vec3 a = needleArcPoint(def, def.arcAngle * k / n), b = needleArcPoint(def, def.arcAngle * (k + 1) / n);
    Shape s = capsuleBetween(a, b, def.wireRadius, pose);
    s.friction = def.friction;
    if (h > 0) {
      s.velocity = (next.toWorld(0.5 * (a + b)) - s.pose.position) / h;
      s.angularVelocity = spin;
    }
    out.push_back(s);
  }
  return out;
}

Real needleClearance(const NeedleDef& def, const Pose& pose, const Shape& shape, Real reach) {
  constexpr int kSamples = 4;  // per capsule: 0.18 mm apart on SH-1, under the wire radius
  const int n = needleCapsuleCount(def);
  Real best = std::numeric_limits<Real>::infinity();
  std::vector<int> triangles;
  for (int k = 0; k < n; ++k) {
    const Real a0 = def.arcAngle * k / n, a1 = def.arcAngle * (k + 1) / n;
    const Vec3 p0 = pose.toWorld(needleArcPoint(def, a0)), p1 = pose.toWorld(needleArcPoint(def, a1));
    if (shape.type == ShapeType::Mesh) {
      // The mesh's own tree, in its coordinates: triangles near this capsule only.
      Aabb box;
      box.grow(shape.pose.toLocal(p0));
      box.grow(shape.pose.toLocal(p1));
      box.inflate(def.wireRadius + reach);
      shape.mesh->query(box, triangles);
      if (triangles.empty()) continue;
    }
    for (int i = k == 0 ? 0 : 1; i <= kSamples; ++i) {
      const Vec3 x = p0 + (p1 - p0) * (Real(i) / kSamples);
      Real d = std::numeric_limits<Real>::infinity();
      if (shape.type == ShapeType::Mesh) {
        for (int t : triangles) d = std::min(d, shape.closestOnTriangle(t, x).distance);
      } else {
        d = shape.closest(x).distance;
      }
      best = std::min(best, d - def.wireRadius);
    }
  }
  return best <= reach ? best : std::numeric_limits<Real>::infinity();
}

Real needleYieldMoment(const NeedleDef& def) {
  const Real d = 2 * def.wireRadius;
  return def.yieldStrength * kPi * d * d * d / 32;
}

Real needleBendingMoment(const NeedleDef& def, Real section, bool swageSide, const std::vector<NeedleLoad>& loads) {
  const Vec3 x = needleArcPoint(def, section), t = needleArcTangent(def, section);
  Vec3 M = Vec3::Zero();
  for (const NeedleLoad& l : loads)
    if (swageSide ? l.angle < section : l.angle > section) M += (l.point - x).cross(l.force);
  return (M - M.dot(t) * t).norm();
}

Real needleMaxBendingMoment(const NeedleDef& def, Real grasp, const std::vector<NeedleLoad>& loads) {
  Real worst = std::max(needleBendingMoment(def, grasp, true, loads), needleBendingMoment(def, grasp, false, loads));
  const int n = needleCapsuleCount(def);
  for (int k = 0; k <= n; ++k) {
    const Real a = def.arcAngle * k / n;
    if (a != grasp) worst = std::max(worst, needleBendingMoment(def, a, a < grasp, loads));
  }
  return worst;
}

NeedleCapture captureNeedleBetweenJaws(const InstrumentDef& driver, const InstrumentPose& jaws, const NeedleDef& def,
                                       const Pose& pose) {
  const Real L = driver.geometry.jawLength;
  const Mat3 R = jaws.orientation.toRotationMatrix();
  const Vec3 a = jaws.tip - L * R.col(0), b = jaws.tip;
  NeedleCapture best;
  best.distance = driver.geometry.jawRadius;
  const int n = needleCapsuleCount(def);
  for (int k = 0; k < n; ++k) {
    const Real a0 = def.arcAngle * k / n, a1 = def.arcAngle * (k + 1) / n;
    const Vec3 p0 = pose.toWorld(needleArcPoint(def, a0)), p1 = pose.toWorld(needleArcPoint(def, a1));
    const SegmentPair sp = closestPointsBetweenSegments(p0, p1, a, b);
    if (!(sp.distance < best.distance)) continue;
    best.found = true;
    best.angle = needleNearestAngle(def, pose.toLocal(p0 + sp.s * (p1 - p0)));
    best.distance = sp.distance;
  }
  return best;
}

Pose instrumentFrame(const InstrumentPose& p) {
  Pose f;
  f.position = p.tip;
  f.rotation = p.orientation.toRotationMatrix();
  return f;
}

Pose composePoses(const Pose& outer, const Pose& inner) {
  Pose p;
  p.position = outer.toWorld(inner.position);
  p.rotation = outer.rotation * inner.rotation;
  return p;
}

Pose relativePose(const Pose& outer, const Pose& world) {
  Pose p;
  p.position = outer.toLocal(world.position);
  p.rotation = outer.rotation.transpose() * world.rotation;
  return p;
}

Pose needlePoseAtSwage(const NeedleDef& def, const Vec3& swage, const Vec3& outward, const Vec3& normal) {
  Mat3 R;
  R.col(1) = -outward.normalized();
  R.col(2) = (normal - normal.dot(R.col(1)) * R.col(1)).normalized();
  R.col(0) = R.col(1).cross(R.col(2));
  Pose p;
  p.rotation = R;
  p.position = swage - R * needleArcPoint(def, 0);
  return p;
}

}  // namespace engine
