#include "engine/xpbd/cosserat_rod.h"

#include <algorithm>
#include <cmath>

#include "engine/collision/closest_point.h"
#include "engine/math/so3.h"

namespace engine::xpbd {
namespace {

// As World: no part of a suture moves this fast; beyond it the step is reported as diverged [m/s].
constexpr Real kDivergenceSpeed = 1e3;

Vec3 bodyX(const Quat& q) { return q * Vec3::UnitX(); }

}  // namespace

SegmentCompliance segmentCompliance(const Material& m, Real l) {
  const Real EA = m.axialStiffness(), kGA = m.shearCoefficient() * m.shearModulus() * m.area();
  const Real GJ = m.shearModulus() * m.polarMoment(), EI = m.bendingStiffness();
  SegmentCompliance c;
  c.stretchShear = Vec3(1 / (l * EA), 1 / (l * kGA), 1 / (l * kGA));
  c.bendTwist = Vec3(1 / (l * GJ), 1 / (l * EI), 1 / (l * EI));
  return c;
}

Vec3 stretchShearStrain(const Vec3& x0, const Vec3& x1, const Quat& q, Real l) {
  return (x1 - x0) / l - bodyX(q);
}

// d1 <- d1 + dtheta x d1, so dGamma = -dtheta x d1 = d1 x dtheta.
Mat3 stretchShearRotationJacobian(const Quat& q) { return skew(bodyX(q)); }

namespace {

Quat relative(const Quat& q0, const Quat& q1) {
  Quat r = q0.conjugate() * q1;
  if (r.w() < 0) r.coeffs() = -r.coeffs();
  return r;
}

}  // namespace

Vec3 darboux(const Quat& q0, const Quat& q1, Real l) { return (2 / l) * relative(q0, q1).vec(); }

// q1 <- exp(dtheta) q1 turns r = conj(q0) q1 into exp(R0^T dtheta) r; the vector part of
// (1, phi/2) r grows by (w phi + phi x v) / 2 = (w I - [v]x) phi / 2.
Mat3 darbouxJacobian(const Quat& q0, const Quat& q1, Real l) {
  const Quat r = relative(q0, q1);
  return (1 / l) * (r.w() * Mat3::Identity() - skew(r.vec())) * q0.toRotationMatrix().transpose();
}

CosseratRod::CosseratRod(const ThreadDef& def, const RodSettings& settings)
    : material_(def.material), settings_(settings), loads_(def.loads), drives_(def.drives) {
  // The Thread lays the nodes along the definition's shape exactly as the beam method does.
  const Thread shape(def);
  const int n = shape.nodeCount(), segs = shape.segmentCount();
  x_.resize(n);
  for (int i = 0; i < n; ++i) x_[i] = shape.nodes()[i].x;
  v_.assign(n, Vec3::Zero());
  xPrevious_ = x_;
  rest_.resize(segs);
  for (int s = 0; s < segs; ++s) rest_[s] = shape.restLength(s);

  // Segment frames: x along the chord, carried by the smallest rotation (no initial twist).
  q_.resize(segs);
  Vec3 previous = Vec3::UnitX();
  Quat q = Quat::Identity();
  for (int s = 0; s < segs; ++s) {
    const Vec3 t = (x_[s + 1] - x_[s]).normalized();
    q = (alignQuat(previous, t) * q).normalized();
    previous = t;
    q_[s] = q;
  }
  qPrevious_ = q_;
  omega_.assign(segs, Vec3::Zero());

  // Lumped masses as the beam thread's; each segment carries its own cross-section inertia.
  const Real rhoA = material_.linearDensity(), rhoI = material_.density * material_.secondMoment();
  std::vector<Real> mass(n, 0);
  for (int s = 0; s < segs; ++s) {
    mass[s] += 0.5 * rhoA * rest_[s];
    mass[s + 1] += 0.5 * rhoA * rest_[s];
  }
  for (const PointMass& p : def.pointMasses) mass[resolveNode(p.node, n)] += p.mass;
  w_.resize(n);
  for (int i = 0; i < n; ++i) w_[i] = 1 / mass[i];
  wq_.resize(segs);
  compliance_.resize(segs);
  for (int s = 0; s < segs; ++s) {
    wq_[s] = Vec3(1 / (2 * rhoI * rest_[s]), 1 / (rhoI * rest_[s]), 1 / (rhoI * rest_[s]));
    compliance_[s] = segmentCompliance(material_, rest_[s]);
  }
  // Orientations live on segments: a rotation clamp ties the segments meeting at the node to
  // their initial frame (holding a segment rigidly instead would stiffen a cantilever of N
  // segments by the missing first half segment, 7% at N = 20).
  for (const Clamp& c : def.clamps) {
    const int i = resolveNode(c.node, n);
    if (c.position) w_[i] = 0;
    if (c.rotation) {
      if (i < segs) rotationClamps_.push_back({i, q_[i], true, Vec3::Zero()});
      if (i > 0) rotationClamps_.push_back({i - 1, q_[i - 1], false, Vec3::Zero()});
    }
  }
  // A driven node is kinematic: infinite mass, its position set every substep.
  for (Drive& d : drives_) {
    d.node = resolveNode(d.node, n);
    w_[d.node] = 0;
    x_[d.node] = d.position(0);
  }
  for (PointLoad& l : loads_) l.node = resolveNode(l.node, n);
  lambdaSS_.assign(segs, Vec3::Zero());
  lambdaBT_.assign(std::max(segs - 1, 0), Vec3::Zero());

  bvh_.build(segs);
  const Real r = 0.5 * material_.collisionDiameter, l = segs > 0 ? rest_[0] : 1;
  minGap_ = 1 + std::max(1, static_cast<int>(std::ceil(kPi * r / l)));
}

Real CosseratRod::totalLength() const {
  Real L = 0;
  for (int s = 0; s < segmentCount(); ++s) L += (x_[s + 1] - x_[s]).norm();
  return L;
}

Mat3 CosseratRod::inverseInertiaWorld(int s) const {
  const Mat3 R = q_[s].toRotationMatrix();
  return R * wq_[s].asDiagonal() * R.transpose();
}

void CosseratRod::rotate(Quat& q, const Vec3& dtheta) {
  // First-order left update q + (0, dtheta/2) q (Kugelstadt and Schoemer 2016, orientation update).
  Quat dq(0, 0.5 * dtheta.x(), 0.5 * dtheta.y(), 0.5 * dtheta.z());
  dq = dq * q;
  q.coeffs() += dq.coeffs();
  q.normalize();
}

// XPBD step for the vector constraint Gamma (Macklin et al. 2016, eq. 18, with the 3x3 block of
// J W J^T + alpha~ solved exactly): dlambda = -(Gamma + alpha~ lambda) / (J W J^T + alpha~).
void CosseratRod::projectStretchShear(int s, Real invH2) {
  const Real l = rest_[s];
  const Real w0 = w_[s], w1 = w_[s + 1];
  const Mat3 Wq = inverseInertiaWorld(s);
  const Mat3 Jq = stretchShearRotationJacobian(q_[s]);
  const Mat3 R = q_[s].toRotationMatrix();
  const Mat3 alpha = R * (invH2 * compliance_[s].stretchShear).asDiagonal() * R.transpose();
  const Vec3 C = stretchShearStrain(x_[s], x_[s + 1], q_[s], l);
  const Mat3 A = ((w0 + w1) / (l * l)) * Mat3::Identity() + Jq * Wq * Jq.transpose() + alpha;
  const Vec3 dl = A.ldlt().solve(-C - alpha * lambdaSS_[s]);
  lambdaSS_[s] += dl;
  x_[s] -= (w0 / l) * dl;
  x_[s + 1] += (w1 / l) * dl;
  rotate(q_[s], Wq * Jq.transpose() * dl);
}

void CosseratRod::projectBendTwist(int s, Real invH2) {
  const Real l = 0.5 * (rest_[s] + rest_[s + 1]);
  const Mat3 W0 = inverseInertiaWorld(s), W1 = inverseInertiaWorld(s + 1);
  const Mat3 J = darbouxJacobian(q_[s], q_[s + 1], l);
  const Mat3 alpha = (invH2 * compliance_[s].bendTwist).asDiagonal();
  const Vec3 C = darboux(q_[s], q_[s + 1], l);
  const Mat3 A = J * (W0 + W1) * J.transpose() + alpha;
  if (A.trace() <= 0) return;
  const Vec3 dl = A.ldlt().solve(-C - alpha * lambdaBT_[s]);
  lambdaBT_[s] += dl;
  rotate(q_[s], -(W0 * J.transpose() * dl));
  rotate(q_[s + 1], W1 * J.transpose() * dl);
}

void CosseratRod::projectClamp(int k, Real invH2) {
  RotationClamp& c = rotationClamps_[k];
  const int s = c.segment;
  const Real l = 0.5 * rest_[s];
  const Mat3 W = inverseInertiaWorld(s);
  // Omega(frame, q) or Omega(q, frame); the segment's Jacobian is +J or -J.
  const Mat3 J = c.before ? darbouxJacobian(c.frame, q_[s], l) : Mat3(-darbouxJacobian(q_[s], c.frame, l));
  const Vec3 C = c.before ? darboux(c.frame, q_[s], l) : darboux(q_[s], c.frame, l);
  const Mat3 alpha = (invH2 * segmentCompliance(material_, l).bendTwist).asDiagonal();
  const Mat3 A = J * W * J.transpose() + alpha;
  const Vec3 dl = A.ldlt().solve(-C - alpha * c.lambda);
  c.lambda += dl;
  rotate(q_[s], W * J.transpose() * dl);
}

void CosseratRod::findContacts(const std::vector<Shape>& shapes, Real h) {
  const int n = nodeCount(), segs = segmentCount();
  const Real r = 0.5 * material_.collisionDiameter;
  Real speed = 0;
  for (const Vec3& v : v_) speed = std::max(speed, v.norm());
  // Candidates within reach of this substep's motion (speculative, no tunnelling at this speed).
  const Real reach = r + 2 * speed * h;
  shapeContacts_.clear();
  if (settings_.contacts) {
    for (int k = 0; k < static_cast<int>(shapes.size()); ++k) {
      for (int i = 0; i < n + segs; ++i) {
        const Vec3 p = i < n ? x_[i] : 0.5 * (x_[i - n] + x_[i - n + 1]);
        if (shapes[k].closest(p).distance < reach + r) shapeContacts_.push_back({i, k, 0});
      }
    }
  }
  selfPairs_.clear();
  if (settings_.selfContact && segs > minGap_) {
    boxes_.resize(segs);
    for (int s = 0; s < segs; ++s) {
      Aabb b;
      b.grow(x_[s]);
      b.grow(x_[s + 1]);
      b.inflate(reach);
      boxes_[s] = b;
    }
    bvh_.refit(boxes_);
    pairs_.clear();
    bvh_.selfPairs(minGap_, pairs_);
    for (const auto& [a, b] : pairs_) selfPairs_.push_back({a, b, 0});
  }
}

// Unilateral C = distance - r >= 0 with zero compliance (lambda clamped at zero), then
// position-based Coulomb friction on the substep's tangential motion (Macklin et al. 2014,
// "Unified particle physics", friction section).
void CosseratRod::projectShapeContact(ShapeContact& c, const std::vector<Shape>& shapes) {
  const int n = nodeCount();
  const Real r = 0.5 * material_.collisionDiameter;
  int i0 = c.node, i1 = c.node;
  Real b0 = 1, b1 = 0;
  if (c.node >= n) {
    i0 = c.node - n;
    i1 = i0 + 1;
    b0 = b1 = 0.5;
  }
  const Real wsum = i0 == i1 ? w_[i0] : b0 * b0 * w_[i0] + b1 * b1 * w_[i1];
  if (wsum <= 0) return;
  const Vec3 p = b0 * x_[i0] + b1 * x_[i1];
  const SurfacePoint sp = shapes[c.shape].closest(p);
  const Real C = sp.distance - r;
  if (C >= 0) return;
  const Real dl = -C / wsum;
  c.lambda += dl;
  Vec3 dx = dl * sp.normal;
  // Friction: undo the tangential motion of the contact point, up to mu times the push.
  const Vec3 moved = p - (b0 * xPrevious_[i0] + b1 * xPrevious_[i1]);
  const Vec3 tangential = moved - sp.normal.dot(moved) * sp.normal;
  const Real t = tangential.norm();
  const Real mu = shapes[c.shape].friction;
  if (t > 0) dx -= tangential * (std::min(mu * (-C) / t, Real(1)) / wsum);
  x_[i0] += b0 * w_[i0] * dx;
  if (i1 != i0) x_[i1] += b1 * w_[i1] * dx;
}

void CosseratRod::projectSelfContact(SelfPair& pr) {
  const Real r = 0.5 * material_.collisionDiameter;
  const int a = pr.a, b = pr.b;
  const SegmentPair cp = closestPointsBetweenSegments(x_[a], x_[a + 1], x_[b], x_[b + 1]);
  const Real C = cp.distance - 2 * r;
  if (C >= 0 || cp.distance < 1e-15) return;
  const Vec3 pa = (1 - cp.s) * x_[a] + cp.s * x_[a + 1], pb = (1 - cp.t) * x_[b] + cp.t * x_[b + 1];
  const Vec3 normal = (pa - pb) / cp.distance;
  const int idx[4] = {a, a + 1, b, b + 1};
  const Real wt[4] = {1 - cp.s, cp.s, -(1 - cp.t), -cp.t};
  Real wsum = 0;
  for (int k = 0; k < 4; ++k) wsum += wt[k] * wt[k] * w_[idx[k]];
  if (wsum <= 0) return;
  const Real dl = -C / wsum;
  pr.lambda += dl;
  Vec3 moved = Vec3::Zero();
  for (int k = 0; k < 4; ++k) moved += wt[k] * (x_[idx[k]] - xPrevious_[idx[k]]);
  const Vec3 tangential = moved - normal.dot(moved) * normal;
  const Real t = tangential.norm();
  Vec3 dx = dl * normal;
  if (t > 0) dx -= tangential * (std::min(settings_.threadFriction * (-C) / t, Real(1)) / wsum);
  for (int k = 0; k < 4; ++k) x_[idx[k]] += wt[k] * w_[idx[k]] * dx;
}

void CosseratRod::substep(Real h, const WorldDef& world, const std::vector<Shape>& shapes, StepReport& report) {
  const int n = nodeCount(), segs = segmentCount();
  const Real tEnd = time_ + h;
  // Implicit mass damping D = alpha M: v <- v / (1 + alpha h).
  const Real damp = 1 / (1 + world.solver.dampingMass * h);
  std::vector<Vec3> force(n, Vec3::Zero());
  std::vector<Vec3> torque(n, Vec3::Zero());
  for (const PointLoad& l : loads_) {
    force[l.node] += l.scale(tEnd) * l.force;
    torque[l.node] += l.scale(tEnd) * l.torque;
  }
  xPrevious_ = x_;
  qPrevious_ = q_;
  for (int i = 0; i < n; ++i) {
    if (w_[i] == 0) {
      v_[i].setZero();
      continue;
    }
    v_[i] = damp * (v_[i] + h * (world.gravity + w_[i] * force[i]));
    x_[i] += h * v_[i];
  }
  for (const Drive& d : drives_) x_[d.node] = d.position(tEnd);
  for (int s = 0; s < segs; ++s) {
    // A node torque acts on the segment after it (the last node's on the last segment).
    const Vec3 tau = torque[s] + (s == segs - 1 ? torque[s + 1] : Vec3::Zero());
    omega_[s] = damp * (omega_[s] + h * (inverseInertiaWorld(s) * tau));
    q_[s] = (expQuat(h * omega_[s]) * q_[s]).normalized();
  }
  findContacts(shapes, h);
  for (Vec3& l : lambdaSS_) l.setZero();
  for (Vec3& l : lambdaBT_) l.setZero();
  for (RotationClamp& c : rotationClamps_) c.lambda.setZero();
  const Real invH2 = 1 / (h * h);
  for (int it = 0; it < settings_.iterations; ++it) {
    for (int s = 0; s < segs; ++s) projectStretchShear(s, invH2);
    for (int k = 0; k < static_cast<int>(rotationClamps_.size()); ++k) projectClamp(k, invH2);
    for (int s = 0; s + 1 < segs; ++s) projectBendTwist(s, invH2);
    for (ShapeContact& c : shapeContacts_) projectShapeContact(c, shapes);
    for (SelfPair& p : selfPairs_) projectSelfContact(p);
  }
  for (int i = 0; i < n; ++i) v_[i] = (x_[i] - xPrevious_[i]) / h;
  for (int s = 0; s < segs; ++s) {
    // omega from q = exp(h omega) q_prev (world frame).
    Quat dq = q_[s] * qPrevious_[s].conjugate();
    if (dq.w() < 0) dq.coeffs() = -dq.coeffs();
    omega_[s] = 2 * dq.vec() / h;
  }
  time_ = tEnd;
  report.contacts = std::max(report.contacts, static_cast<int>(shapeContacts_.size() + selfPairs_.size()));
}

StepReport CosseratRod::step(const WorldDef& world, const std::vector<Shape>& shapes) {
  const std::vector<Vec3> x0 = x_, v0 = v_, w0 = omega_;
  const std::vector<Quat> q0 = q_;
  const Real t0 = time_;
  StepReport report;
  const int sub = std::max(settings_.substeps, 1);
  const Real h = world.timeStep / sub;
  for (int k = 0; k < sub; ++k) substep(h, world, shapes, report);
  report.substeps = sub;
  report.iterations = settings_.iterations * sub;

  bool finite = true;
  for (int i = 0; i < nodeCount(); ++i) {
    finite = finite && x_[i].allFinite() && v_[i].allFinite();
    if (v_[i].norm() > kDivergenceSpeed) report.diverged = true;
  }
  for (const Quat& q : q_) finite = finite && q.coeffs().allFinite();
  if (!finite) {
    x_ = x0;
    v_ = v0;
    omega_ = w0;
    q_ = q0;
    time_ = t0 + world.timeStep;
    report.nanCount = 1;
    report.diverged = true;
  }
  const Real r = 0.5 * material_.collisionDiameter;
  for (int s = 0; s < segmentCount(); ++s) {
    report.maxElongation = std::max(report.maxElongation, std::abs((x_[s + 1] - x_[s]).norm() / rest_[s] - 1));
    // Force on x1: grad C^T lambda / h^2 = lambda / (l h^2) (XPBD multiplier to force).
    report.maxTension = std::max(report.maxTension, lambdaSS_[s].norm() / (rest_[s] * h * h));
  }
  for (const ShapeContact& c : shapeContacts_) {
    const int n = nodeCount();
    const Vec3 p = c.node < n ? x_[c.node] : 0.5 * (x_[c.node - n] + x_[c.node - n + 1]);
    report.maxShapePenetration = std::max(report.maxShapePenetration, r - shapes[c.shape].closest(p).distance);
  }
  for (const SelfPair& p : selfPairs_) {
    const SegmentPair cp = closestPointsBetweenSegments(x_[p.a], x_[p.a + 1], x_[p.b], x_[p.b + 1]);
    report.maxThreadPenetration = std::max(report.maxThreadPenetration, 2 * r - cp.distance);
  }
  report.time = time_;
  return report;
}

}  // namespace engine::xpbd
