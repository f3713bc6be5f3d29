#include "engine/thread/beam_element.h"

#include "engine/math/so3.h"

namespace engine {

Mat12 timoshenkoStiffness(const Material& m, Real l, bool withAxial) {
  const Real E = m.youngModulus, G = m.shearModulus(), A = m.area();
  const Real I = m.secondMoment(), J = m.polarMoment();
  const Real shearArea = m.shearCoefficient() * A;
  const Real phi = 12 * E * I / (G * shearArea * l * l);
  const Real l2 = l * l;

  Mat12 K = Mat12::Zero();
  if (withAxial) {
    const Real ka = E * A / l;
    K(0, 0) = K(6, 6) = ka;
    K(0, 6) = K(6, 0) = -ka;
  }
  const Real kt = G * J / l;
  K(3, 3) = K(9, 9) = kt;
  K(3, 9) = K(9, 3) = -kt;

  const Real k = E * I / (l2 * l * (1 + phi));
  const Real near = (4 + phi) * l2 * k, far = (2 - phi) * l2 * k;
  // Bending in the x-y plane: v (dofs 1, 7) with theta_z (dofs 5, 11), v' = theta_z.
  // Bending in the x-z plane: w (dofs 2, 8) with theta_y (dofs 4, 10), w' = -theta_y.
  for (int plane = 0; plane < 2; ++plane) {
    const int t = plane == 0 ? 1 : 2;  // translation dof
    const int r = plane == 0 ? 5 : 4;  // rotation dof
    const Real s = plane == 0 ? 1 : -1;
    K(t, t) = K(t + 6, t + 6) = 12 * k;
    K(t, t + 6) = K(t + 6, t) = -12 * k;
    K(r, r) = K(r + 6, r + 6) = near;
    K(r, r + 6) = K(r + 6, r) = far;
    const Real c = s * 6 * l * k;
    K(t, r) = K(r, t) = c;
    K(t, r + 6) = K(r + 6, t) = c;
    K(t + 6, r) = K(r, t + 6) = -c;
    K(t + 6, r + 6) = K(r + 6, t + 6) = -c;
  }
  return K;
}

CubicBezier segmentCurve(const NodeFrame& n0, const NodeFrame& n1, Real restLength) {
  const Real third = restLength / 3;
  return CubicBezier{{n0.x, n0.x + third * n0.R.col(0), n1.x - third * n1.R.col(0), n1.x}};
}

NodeFrame corotationalFrame(const CubicBezier& curve, const NodeFrame& n0, const NodeFrame& n1) {
  const Vec3 t = curve.tangent(0.5).normalized();
  // R'_i = R_theta_i R_i aligns each node's axis with t; R_F is halfway on the geodesic between
  // them, R'_0 exp(0.5 log(R'_0^T R'_1)), which for unit quaternions is their normalised sum.
  const Quat q0 = alignQuat(n0.R.col(0), t) * Quat(n0.R);
  Quat q1 = alignQuat(n1.R.col(0), t) * Quat(n1.R);
  if (q0.dot(q1) < 0) q1.coeffs() = -q1.coeffs();
  const Quat half = Quat(q0.coeffs() + q1.coeffs()).normalized();
  return NodeFrame{curve.position(0.5), half.toRotationMatrix()};
}

Vec12 localCoordinates(const NodeFrame& F, const NodeFrame& n0, const NodeFrame& n1) {
  const Mat3 Ft = F.R.transpose();
  Vec12 u;
  u.segment<3>(0) = Ft * (n0.x - F.x);
  u.segment<3>(3) = logSO3(Ft * n0.R);
  u.segment<3>(6) = Ft * (n1.x - F.x);
  u.segment<3>(9) = logSO3(Ft * n1.R);
  return u;
}

BeamElement BeamElement::make(const Material& material, const NodeFrame& rest0,
                              const NodeFrame& rest1, Real restLength, bool withAxial) {
  BeamElement e;
  e.restLength = restLength;
  const CubicBezier curve = segmentCurve(rest0, rest1, restLength);
  e.restLocal = localCoordinates(corotationalFrame(curve, rest0, rest1), rest0, rest1);
  e.stiffness = timoshenkoStiffness(material, restLength, withAxial);
  e.axisymmetric = true;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const Mat3 block = e.stiffness.block<3, 3>(3 * a, 3 * b);
      const Vec3 form(block(1, 1), block(0, 0) - block(1, 1), block(2, 1));
      const Vec3 x = Vec3::UnitX();
      const Mat3 rebuilt = form(0) * Mat3::Identity() + form(1) * x * x.transpose() + form(2) * skew(x);
      e.axisymmetric &= (rebuilt - block).norm() <= 1e-12 * e.stiffness.norm();
      e.blockForm[4 * a + b] = form;
    }
  }
  return e;
}

ElementForces elementForces(const BeamElement& e, const NodeFrame& n0, const NodeFrame& n1) {
  const CubicBezier curve = segmentCurve(n0, n1, e.restLength);
  const NodeFrame F = corotationalFrame(curve, n0, n1);
  const Vec12 du = localCoordinates(F, n0, n1) - e.restLocal;
  const Vec12 fLocal = e.stiffness * du;

  ElementForces out;
  out.energy = 0.5 * du.dot(fLocal);
  out.axialForce = fLocal(6);
  for (int a = 0; a < 4; ++a) out.force.segment<3>(3 * a) = -F.R * fLocal.segment<3>(3 * a);
  // K = T K_e T^T with T = blockdiag(R_F x 4), block by block.
  const Vec3 t = F.R.col(0);
  const Mat3 tt = t * t.transpose(), tx = skew(t);
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      auto block = out.stiffness.block<3, 3>(3 * a, 3 * b);
      if (e.axisymmetric) {
        const Vec3& f = e.blockForm[4 * a + b];
        block = f(0) * Mat3::Identity() + f(1) * tt + f(2) * tx;
      } else {
        block = F.R * e.stiffness.block<3, 3>(3 * a, 3 * b) * F.R.transpose();
      }
    }
  }
  return out;
}

}  // namespace engine
