#include "engine/math/so3.h"

#include <cmath>

namespace engine {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(),
       a.z(), 0, -a.x(),
       -a.y(), a.x(), 0;
  return s;
}

Mat3 expSO3(const Vec3& w) {
  const Real theta2 = w.squaredNorm();
  const Mat3 W = skew(w);
  Real a, b;
  if (theta2 < 1e-12) {
    // Taylor series of sin(t)/t and (1-cos(t))/t^2.
    a = 1 - theta2 / 6;
    b = 0.5 - theta2 / 24;
  } else {
    const Real theta = std::sqrt(theta2);
    a = std::sin(theta) / theta;
    b = (1 - std::cos(theta)) / theta2;
  }
  return Mat3::Identity() + a * W + b * W * W;
}

Quat expQuat(const Vec3& w) {
  const Real theta = w.norm();
  const Real half = 0.5 * theta;
  // sin(theta/2)/theta, with its series near zero.
  const Real s = theta < 1e-6 ? 0.5 - theta * theta / 48 : std::sin(half) / theta;
  return Quat(std::cos(half), s * w.x(), s * w.y(), s * w.z());
}

Vec3 logQuat(const Quat& qIn) {
  Quat q = qIn;
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // shortest rotation: angle in [0, pi]
  const Vec3 v = q.vec();
  const Real s = v.norm();
  if (s < 1e-8) return 2 * v / q.w() * (1 - s * s / (3 * q.w() * q.w()));
  const Real angle = 2 * std::atan2(s, q.w());
  return angle / s * v;
}

Vec3 logSO3(const Mat3& R) { return logQuat(Quat(R)); }

Mat3 interpolateRotation(const Mat3& R0, const Mat3& R1, Real t) {
  return R0 * expSO3(t * logSO3(R0.transpose() * R1));
}

Mat3 alignRotation(const Vec3& a, const Vec3& b) { return alignQuat(a, b).toRotationMatrix(); }

Quat alignQuat(const Vec3& a, const Vec3& b) {
  // Half-way quaternion (1 + a.b, a x b), normalised: no trigonometry.
  const Real c = a.dot(b);
  if (c < -1 + 1e-12) {
    const Vec3 p = a.unitOrthogonal();
    return Quat(0, p.x(), p.y(), p.z());
  }
  const Vec3 axis = a.cross(b);
  return Quat(1 + c, axis.x(), axis.y(), axis.z()).normalized();
}

}  // namespace engine
