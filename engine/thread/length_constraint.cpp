#include "engine/thread/length_constraint.h"

#include "engine/math/so3.h"

namespace engine {

LengthConstraintRow lengthConstraint(const NodeFrame& n0, const NodeFrame& n1, Real restLength,
                                     Mat12* curvature) {
  const CubicBezier c = segmentCurve(n0, n1, restLength);
  const Vec3 a = c.p[1] - c.p[0], b = c.p[2] - c.p[3];
  LengthConstraintRow row;
  std::array<Vec3, 4> g;  // H2
  row.length = c.lengthWithGradient(g);
  if (curvature) {
    // d p'(u)/dq = [s0 I, s1 arm0, s2 I, s3 arm1]; the Hessian of |p'| in p' is
    // (I - t t^T) / |p'|. Upper triangle of 3x3 blocks, dof order [x0, theta0, x1, theta1].
    const Mat3 arm0 = -skew(a), arm1 = -skew(b);  // dp1/dtheta0, dp2/dtheta1
    Mat3 blocks[4][4];
    for (auto& r : blocks)
      for (Mat3& m : r) m.setZero();
    for (int k = 0; k < 4; ++k) {
      const Real u = GaussLegendre4::kNodes[k];
      const Vec3 t = c.tangent(u);
      const Real speed = t.norm();
      if (speed <= 0) continue;  // degenerate curve point: no curvature term
      const Vec3 unit = t / speed;
      const auto d = bernsteinDerivative(u);
      const Real sc[4] = {d[0] + d[1], d[1], d[2] + d[3], d[2]};
      const Mat3 P = (GaussLegendre4::kWeights[k] / speed) * (Mat3::Identity() - unit * unit.transpose());
      const Mat3 PA0 = P * arm0, PA1 = P * arm1;
      blocks[0][0] += sc[0] * sc[0] * P;
      blocks[0][1] += sc[0] * sc[1] * PA0;
      blocks[0][2] += sc[0] * sc[2] * P;
      blocks[0][3] += sc[0] * sc[3] * PA1;
      blocks[1][1] += sc[1] * sc[1] * (arm0.transpose() * PA0);
      blocks[1][2] += sc[1] * sc[2] * PA0.transpose();
      blocks[1][3] += sc[1] * sc[3] * (arm0.transpose() * PA1);
      blocks[2][2] += sc[2] * sc[2] * P;
      blocks[2][3] += sc[2] * sc[3] * PA1;
      blocks[3][3] += sc[3] * sc[3] * (arm1.transpose() * PA1);
    }
    for (int i = 0; i < 4; ++i) {
      for (int j = i; j < 4; ++j) {
        curvature->block<3, 3>(3 * i, 3 * j) = blocks[i][j];
        if (j != i) curvature->block<3, 3>(3 * j, 3 * i) = blocks[i][j].transpose();
      }
    }
  }
  // g . (-[a]x dtheta) = (a x g) . dtheta
  row.H.segment<3>(0) = (g[0] + g[1]).transpose();
  row.H.segment<3>(3) = a.cross(g[1]).transpose();
  row.H.segment<3>(6) = (g[2] + g[3]).transpose();
  row.H.segment<3>(9) = b.cross(g[2]).transpose();
  return row;
}

LengthConstraintRow chordConstraint(const NodeFrame& n0, const NodeFrame& n1, Mat12* curvature) {
  const Vec3 d = n1.x - n0.x;
  LengthConstraintRow row;
  row.length = d.norm();
  const Vec3 n = row.length > 0 ? Vec3(d / row.length) : Vec3::Zero();
  row.H.setZero();
  row.H.segment<3>(0) = -n.transpose();
  row.H.segment<3>(6) = n.transpose();
  if (curvature) {
    curvature->setZero();
    if (row.length > 0) {
      const Mat3 P = (Mat3::Identity() - n * n.transpose()) / row.length;
      curvature->block<3, 3>(0, 0) = curvature->block<3, 3>(6, 6) = P;
      curvature->block<3, 3>(0, 6) = curvature->block<3, 3>(6, 0) = -P;
    }
  }
  return row;
}

}  // namespace engine
