#pragma once
// Instrument poses and thread point queries shared by the instrument tests.

#include "engine/collision/contact.h"
#include "engine/math/bezier.h"
#include "tests/engine/solver/thread_fixtures.h"

namespace engine::test {

// An orientation whose x axis (the jaws) is `jaw` and whose z axis (the opening) is `open`.
inline Quat jawFrame(const Vec3& jaw, const Vec3& open) {
  Mat3 R;
  R.col(0) = jaw.normalized();
  R.col(2) = open.normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return Quat(R);
}

// A needle driver whose jaws' middle axis runs along `jaw` through `point` (at mid-jaw), open
// by `angle`.
inline InstrumentDef driverAt(const Vec3& point, const Vec3& jaw, const Vec3& open, Real angle) {
  InstrumentDef d;
  d.pose.orientation = jawFrame(jaw, open);
  d.pose.tip = point + 0.5 * d.geometry.jawLength * jaw.normalized();
  d.pose.jaw = angle;
  return d;
}

// The world position of a thread point.
inline Vec3 threadPoint(const Thread& t, int segment, Real u) { return contactCurve(t, segment, false).position(u); }

// The world position of an instrument's grasp anchor.
inline Vec3 anchorPoint(const InstrumentState& s) { return s.pose.tip + s.pose.orientation * s.grasp.anchor; }

// A zero-gravity world: the instrument scenes measure the instruments' effect alone.
inline WorldDef weightlessWorld() {
  WorldDef w;
  w.gravity.setZero();
  return w;
}

// The 3 cm, 30-segment real thread along x, centred on the origin, of the cut scenes.
inline ThreadDef threeCentimetreThread() {
  ThreadDef d;
  d.material = vicryl30();
  d.length = 0.03;
  d.segments = 30;
  d.start = Vec3(-0.015, 0, 0);
  return d;
}

// A compliant 2 cm, 10-segment thread clamped at its first node, along x, for the rupture scenes:
// compliant, so that the tension is E A times the strain (a rigid thread between a clamp and a
// kinematic body has no finite answer).
inline ThreadDef clampedCompliantThread() {
  ThreadDef d;
  d.material = vicryl30();
  d.length = 0.02;
  d.segments = 10;
  d.compliant = true;
  d.clamps.push_back({0, true, true});
  return d;
}

// A 5-0 thread (0.1 mm) laid half round the upper jaw of closed jaws along y through the origin
// (its axis at z = jaw radius), with 5 mm vertical tails, 50 segments. Not the 3-0: round a 1 mm
// jaw its bending force EI / R^2 (about 1 N) is comparable to the loads and unwinds the wrap
// (measured: 1.2 mm of slip at 0.8 of the capstan limit); the 5-0's is 0.03 N.
inline ThreadDef drapedOverUpperJaw(const InstrumentGeometry& g) {
  Material m = vicryl30();
  m.diameter = m.collisionDiameter = 0.1e-3;
  const Real rj = g.jawRadius, rp = rj + 0.5 * m.collisionDiameter, tail = 0.005;
  std::vector<Vec3> points;
  for (int k = 20; k > 0; --k) points.push_back(Vec3(-rp, 0, rj - tail * k / 20));
  for (int k = 0; k <= 100; ++k) {
    const Real phi = kPi * (1 - Real(k) / 100);
    points.push_back(Vec3(rp * std::cos(phi), 0, rj + rp * std::sin(phi)));
  }
  for (int k = 1; k <= 20; ++k) points.push_back(Vec3(rp, 0, rj - tail * k / 20));
  return alongPolyline(m, points, 50);
}

inline Vec3 centreOfMass(const Thread& t) {
  Vec3 c = Vec3::Zero();
  Real m = 0;
  for (const ThreadNode& n : t.nodes()) c += n.mass * n.x, m += n.mass;
  return c / m;
}

}  // namespace engine::test
