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
  const Mat3 arm0 = -skew(c.p[1] - c.p[0]);  // dp1/dtheta0
  const Mat3 arm1 = -skew(c.p[2] - c.p[3]);  // dp2/dtheta1
  // d p'(u)/dq = [a I, b arm0, g I, d arm1] with the Bernstein derivative weights; the Hessian of
  // |p'(u)| in p' is (I - t t^T) / |p'|. Summed block by block over the Gauss points.
  Mat3 P = Mat3::Zero(), PA0 = Mat3::Zero(), PA1 = Mat3::Zero();
  Mat3 A0PA0 = Mat3::Zero(), A0PA1 = Mat3::Zero(), A1PA1 = Mat3::Zero();
  Mat3 blocks[4][4];
  for (auto& row : blocks)
    for (Mat3& b : row) b.setZero();
  for (int k = 0; k < 4; ++k) {
    const Real u = GaussLegendre4::kNodes[k];
    const Vec3 t = c.tangent(u);
    const Real speed = t.norm();
    if (speed <= 0) continue;
    const Vec3 unit = t / speed;
    const auto d = bernsteinDerivative(u);
    const Real s[4] = {d[0] + d[1], d[1], d[2] + d[3], d[2]};
    const Real w = GaussLegendre4::kWeights[k] / speed;
    P = w * (Mat3::Identity() - unit * unit.transpose());
    PA0.noalias() = P * arm0;
    PA1.noalias() = P * arm1;
    A0PA0.noalias() = arm0.transpose() * PA0;
    A0PA1.noalias() = arm0.transpose() * PA1;
    A1PA1.noalias() = arm1.transpose() * PA1;
    // Upper triangle of blocks, dof order [x0, theta0, x1, theta1].
    blocks[0][0] += s[0] * s[0] * P;
    blocks[0][1] += s[0] * s[1] * PA0;
    blocks[0][2] += s[0] * s[2] * P;
    blocks[0][3] += s[0] * s[3] * PA1;
    blocks[1][1] += s[1] * s[1] * A0PA0;
    blocks[1][2] += s[1] * s[2] * PA0.transpose();
    blocks[1][3] += s[1] * s[3] * A0PA1;
    blocks[2][2] += s[2] * s[2] * P;
    blocks[2][3] += s[2] * s[3] * PA1;
    blocks[3][3] += s[3] * s[3] * A1PA1;
  }
  Mat12 K;
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) {
      K.block<3, 3>(3 * i, 3 * j) = blocks[i][j];
      if (j != i) K.block<3, 3>(3 * j, 3 * i) = blocks[i][j].transpose();
    }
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
