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
  const Mat3 R0 = alignRotation(n0.R.col(0), t) * n0.R;
  const Mat3 R1 = alignRotation(n1.R.col(0), t) * n1.R;
  return NodeFrame{curve.position(0.5), interpolateRotation(R0, R1, 0.5)};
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
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      out.stiffness.block<3, 3>(3 * a, 3 * b) =
          F.R * e.stiffness.block<3, 3>(3 * a, 3 * b) * F.R.transpose();
    }
  }
  return out;
}

}  // namespace engine
