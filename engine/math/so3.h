#pragma once
// Rotations: skew matrices, the SO(3) exponential and logarithm (Rodrigues), interpolation.

#include "engine/math/types.h"

namespace engine {

// [a]x with [a]x b = a x b (the reference paper's matrix has sign typos, see DESIGN.md errata).
Mat3 skew(const Vec3& a);

// exp([w]x): rotation by |w| about w/|w| (Euler-Rodrigues formula).
Mat3 expSO3(const Vec3& w);
Quat expQuat(const Vec3& w);

// Rotation vector w with expSO3(w) = R, |w| in [0, pi].
Vec3 logSO3(const Mat3& R);
Vec3 logQuat(const Quat& q);

// R0 exp(t log(R0^T R1)): geodesic interpolation, t in [0, 1].
Mat3 interpolateRotation(const Mat3& R0, const Mat3& R1, Real t);

// The smallest rotation taking unit vector a onto unit vector b.
Mat3 alignRotation(const Vec3& a, const Vec3& b);
Quat alignQuat(const Vec3& a, const Vec3& b);

}  // namespace engine
