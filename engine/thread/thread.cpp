#include "engine/thread/thread.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/math/so3.h"
#include "engine/thread/initial_shape.h"
#include "engine/thread/length_constraint.h"

namespace engine {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

Vec3 Drive::position(Real t) const {
  if (t <= keyframes.front().time) return keyframes.front().position;
  for (std::size_t k = 1; k < keyframes.size(); ++k) {
    if (t <= keyframes[k].time) {
      const Keyframe& a = keyframes[k - 1];
      const Keyframe& b = keyframes[k];
      const Real s = (t - a.time) / (b.time - a.time);
      return (1 - s) * a.position + s * b.position;
    }
  }
  return keyframes.back().position;
}

std::string validateThreadDef(const ThreadDef& d) {
  const Material& m = d.material;
  if (!(d.length > 0) || !std::isfinite(d.length)) return "thread length must be positive";
  if (!(d.shapeRelaxTime >= 0) || !std::isfinite(d.shapeRelaxTime)) return "shape relax time must not be negative";
  if (d.segments < 1) return "thread needs at least one segment";
  if (!(m.diameter > 0)) return "material diameter must be positive";
  if (!(m.collisionDiameter > 0)) return "material collision diameter must be positive";
  if (!(m.youngModulus > 0)) return "material Young's modulus must be positive";
  if (!(m.poissonRatio > -1 && m.poissonRatio < 0.5)) return "material Poisson ratio must be in (-1, 0.5)";
  if (!(m.density > 0)) return "material density must be positive";
  if (!(m.ruptureForce > 0)) return "material rupture force must be positive";
  if (!finite(d.start) || !finite(d.direction) || d.direction.norm() < 1e-12)
    return "thread direction must be a non-zero vector";
  if (!d.centerline.empty()) {
    if (d.centerline.size() < 2) return "a centreline needs at least two points";
    for (const Vec3& p : d.centerline)
      if (!finite(p)) return "centreline points must be finite";
    if (polylineLength(d.centerline) < d.length * (1 - 1e-9)) return "the centreline is shorter than the thread";
  }
  const int n = d.segments + 1;
  auto badNode = [n](int node) { const int i = resolveNode(node, n); return i < 0 || i >= n; };
  for (const Clamp& c : d.clamps) {
    if (badNode(c.node)) return "clamp node " + std::to_string(c.node) + " is not on the thread";
    if (!c.spin.allFinite()) return "clamp spin must be finite";
  }
  for (const PointLoad& l : d.loads) {
    if (badNode(l.node)) return "load node " + std::to_string(l.node) + " is not on the thread";
    if (!finite(l.force) || !finite(l.torque) || !(l.rampTime >= 0) || !(l.rampStart >= 0))
      return "load values must be finite, ramp and ramp start >= 0";
  }
  for (const PointMass& p : d.pointMasses) {
    if (badNode(p.node)) return "point mass node " + std::to_string(p.node) + " is not on the thread";
    if (!(p.mass >= 0)) return "point mass must be non-negative";
  }
  for (const Drive& dr : d.drives) {
    if (badNode(dr.node)) return "drive node " + std::to_string(dr.node) + " is not on the thread";
    if (dr.keyframes.empty()) return "a drive needs at least one keyframe";
    for (std::size_t k = 1; k < dr.keyframes.size(); ++k)
      if (!(dr.keyframes[k].time > dr.keyframes[k - 1].time)) return "drive keyframe times must increase";
  }
  return {};
}

namespace {

// Node positions at arc lengths i * length / segments along a polyline.
std::vector<Vec3> resample(const std::vector<Vec3>& line, Real length, int segments) {
  std::vector<Vec3> out;
  std::size_t k = 1;
  Real walked = 0;  // arc length at line[k - 1]
  for (int i = 0; i <= segments; ++i) {
    const Real s = length * i / segments;
    while (k + 1 < line.size() && walked + (line[k] - line[k - 1]).norm() < s) {
      walked += (line[k] - line[k - 1]).norm();
      ++k;
    }
    const Real piece = (line[k] - line[k - 1]).norm();
    const Real f = piece > 0 ? std::clamp<Real>((s - walked) / piece, 0, 1) : 0;
    out.push_back(line[k - 1] + f * (line[k] - line[k - 1]));
  }
  return out;
}

}  // namespace

Thread::Thread(const ThreadDef& d) : material_(d.material), lengthConstraint_(d.lengthConstraint) {
  const int n = d.segments + 1;
  const Real l = d.length / d.segments;
  std::vector<Vec3> x;
  if (d.centerline.empty()) {
    for (int i = 0; i < n; ++i) x.push_back(d.start + (l * i) * d.direction.normalized());
  } else {
    x = resample(d.centerline, d.length, d.segments);
  }

  // Lumped mass and cross-section inertia of half of each adjacent segment; orientations follow
  // the tangent, carried from node to node by the smallest rotation (no initial twist).
  const Real rhoA = material_.linearDensity();
  const Real rhoI = material_.density * material_.secondMoment();
  const Real rhoJ = material_.density * material_.polarMoment();
  nodes_.resize(n);
  Vec3 previous = Vec3::UnitX();
  Quat q = Quat::Identity();
  for (int i = 0; i < n; ++i) {
    ThreadNode& node = nodes_[i];
    node.x = x[i];
    const Vec3 tangent = (x[std::min(i + 1, n - 1)] - x[std::max(i - 1, 0)]).normalized();
    q = (alignQuat(previous, tangent) * q).normalized();
    previous = tangent;
    node.q = q;
    const Real share = (i == 0 || i == n - 1) ? 0.5 * l : l;
    node.mass = rhoA * share;
    node.inertia = Vec3(rhoJ, rhoI, rhoI) * share;
  }

  // The rest shape is straight, so every element has the same rest data.
  const bool axialInBeam = lengthConstraint_ == LengthConstraintKind::None;
  const NodeFrame rest0{Vec3::Zero(), Mat3::Identity()};
  const NodeFrame rest1{Vec3(l, 0, 0), Mat3::Identity()};
  ThreadSegment seg;
  seg.beam = BeamElement::make(material_, rest0, rest1, l, axialInBeam);
  seg.compliance = d.compliant ? l / material_.axialStiffness() : 0;
  segments_.assign(d.segments, seg);
  if (d.shapeRelaxTime > 0) {
    shapeRelaxTime_ = d.shapeRelaxTime;
    straightRest_ = seg.beam.restLocal;
    for (int i = 0; i < d.segments; ++i) {
      const NodeFrame a = nodes_[i].frame(), b = nodes_[i + 1].frame();
      initialRest_.push_back(localCoordinates(corotationalFrame(segmentCurve(a, b, l), a, b), a, b));
    }
    relaxRestShape(0);
  }

  for (const Clamp& c : d.clamps) {
    ThreadNode& node = nodes_[resolveNode(c.node, n)];
    node.fixedPosition |= c.position;
    node.fixedRotation |= c.rotation;
    if (c.rotation && c.spin != Vec3::Zero()) spins_.push_back({resolveNode(c.node, n), c.spin});
  }
  for (const PointMass& p : d.pointMasses) nodes_[resolveNode(p.node, n)].mass += p.mass;
  for (PointLoad load : d.loads) {
    load.node = resolveNode(load.node, n);
    loads_.push_back(load);
  }
  for (Drive drive : d.drives) {
    drive.node = resolveNode(drive.node, n);
    drives_.push_back(drive);
  }
}

Real Thread::segmentLength(int i) const {
  const NodeFrame a = nodes_[i].frame(), b = nodes_[i + 1].frame();
  if (lengthConstraint_ == LengthConstraintKind::Chord) return (b.x - a.x).norm();
  return segmentCurve(a, b, restLength(i)).length();
}

Real Thread::elasticEnergy() const {
  Real e = 0;
  for (int i = 0; i < segmentCount(); ++i) {
    const ThreadSegment& s = segments_[i];
    e += elementForces(s.beam, nodes_[i].frame(), nodes_[i + 1].frame()).energy;
    e += 0.5 * s.compliance * s.tension * s.tension;
  }
  return e;
}

void Thread::relaxRestShape(Real t) {
  if (initialRest_.empty()) return;
  const Real straight = std::min<Real>(1, t / shapeRelaxTime_);
  for (int i = 0; i < segmentCount(); ++i)
    segments_[i].beam.restLocal = (1 - straight) * initialRest_[i] + straight * straightRest_;
  if (straight >= 1) initialRest_.clear();
}

Thread Thread::detachTail(int first, int keepSegments, int moveFrom) {
  Thread tail;
  tail.material_ = material_;
  tail.lengthConstraint_ = lengthConstraint_;
  tail.nodes_.assign(nodes_.begin() + first, nodes_.end());
  tail.segments_.assign(segments_.begin() + first, segments_.end());
  if (!initialRest_.empty()) {
    tail.initialRest_.assign(initialRest_.begin() + first, initialRest_.end());
    tail.straightRest_ = straightRest_;
    tail.shapeRelaxTime_ = shapeRelaxTime_;
    initialRest_.resize(keepSegments);
  }
  nodes_.erase(nodes_.begin() + keepSegments + 1, nodes_.end());
  segments_.erase(segments_.begin() + keepSegments, segments_.end());
  auto moveTo = [first, moveFrom](auto& from, auto& to) {
    for (auto it = from.begin(); it != from.end();) {
      if (it->node >= moveFrom) {
        auto moved = *it;
        moved.node -= first;
        to.push_back(moved);
        it = from.erase(it);
      } else {
        ++it;
      }
    }
  };
  moveTo(loads_, tail.loads_);
  moveTo(drives_, tail.drives_);
  moveTo(spins_, tail.spins_);
  return tail;
}

Thread Thread::splitAt(int segment) {
  // Node masses stay as they were: the cut segment's material goes with its two end nodes.
  return detachTail(segment + 1, segment, segment + 1);
}

Thread Thread::splitAtNode(int node) {
  // The node is copied; loads, drives and spins on it stay with this piece.
  Thread tail = detachTail(node, node, node + 1);
  const Real before = segments_.back().beam.restLength, after = tail.segments_.front().beam.restLength;
  const Real keep = before / (before + after);
  ThreadNode& mine = nodes_.back();
  ThreadNode& theirs = tail.nodes_.front();
  mine.mass *= keep;
  mine.inertia *= keep;
  theirs.mass *= 1 - keep;
  theirs.inertia *= 1 - keep;
  return tail;
}

}  // namespace engine
