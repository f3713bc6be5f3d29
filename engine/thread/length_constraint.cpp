#include "engine/thread/length_constraint.h"

#include "engine/math/so3.h"

namespace engine {

LengthConstraintRow lengthConstraint(const NodeFrame& n0, const NodeFrame& n1, Real restLength) {
  const CubicBezier c = segmentCurve(n0, n1, restLength);
  const auto g = c.lengthGradient();
  LengthConstraintRow row;
  row.length = c.length();
  // g . (-[a]x dtheta) = (a x g) . dtheta
  row.H.segment<3>(0) = (g[0] + g[1]).transpose();
  row.H.segment<3>(3) = (c.p[1] - c.p[0]).cross(g[1]).transpose();
  row.H.segment<3>(6) = (g[2] + g[3]).transpose();
  row.H.segment<3>(9) = (c.p[2] - c.p[3]).cross(g[2]).transpose();
  return row;
}

LengthConstraintRow chordConstraint(const NodeFrame& n0, const NodeFrame& n1) {
  const Vec3 d = n1.x - n0.x;
  LengthConstraintRow row;
  row.length = d.norm();
  const Vec3 n = row.length > 0 ? Vec3(d / row.length) : Vec3::Zero();
  row.H.setZero();
  row.H.segment<3>(0) = -n.transpose();
  row.H.segment<3>(6) = n.transpose();
  return row;
}

}  // namespace engine

namespace engine {

Mat12 lengthCurvature(const NodeFrame& n0, const NodeFrame& n1, Real restLength) {
  const CubicBezier c = segmentCurve(n0, n1, restLength);
  const Mat3 armStart = -skew(c.p[1] - c.p[0]);  // dp1/dtheta0
  const Mat3 armEnd = -skew(c.p[2] - c.p[3]);    // dp2/dtheta1
  Mat12 K = Mat12::Zero();
  for (int k = 0; k < 4; ++k) {
    const Real u = GaussLegendre4::kNodes[k];
    const Vec3 t = c.tangent(u);
    const Real speed = t.norm();
    if (speed <= 0) continue;
    const auto d = bernsteinDerivative(u);
    Eigen::Matrix<Real, 3, 12> G;  // d p'(u) / dq
    G.block<3, 3>(0, 0) = (d[0] + d[1]) * Mat3::Identity();
    G.block<3, 3>(0, 3) = d[1] * armStart;
    G.block<3, 3>(0, 6) = (d[2] + d[3]) * Mat3::Identity();
    G.block<3, 3>(0, 9) = d[2] * armEnd;
    const Row12 tG = (t / speed).transpose() * G;
    K.noalias() += (GaussLegendre4::kWeights[k] / speed) * (G.transpose() * G - tG.transpose() * tG);
  }
  return K;
}

Mat12 chordCurvature(const NodeFrame& n0, const NodeFrame& n1) {
  const Vec3 d = n1.x - n0.x;
  const Real l = d.norm();
  Mat12 K = Mat12::Zero();
  if (l <= 0) return K;
  const Vec3 n = d / l;
  const Mat3 P = (Mat3::Identity() - n * n.transpose()) / l;
  K.block<3, 3>(0, 0) = K.block<3, 3>(6, 6) = P;
  K.block<3, 3>(0, 6) = K.block<3, 3>(6, 0) = -P;
  return K;
}

}  // namespace engine
