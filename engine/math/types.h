#pragma once
// Scalar and fixed-size linear-algebra types used throughout the engine (SI units).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace engine {

using Real = double;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec6 = Eigen::Matrix<Real, 6, 1>;
using Vec12 = Eigen::Matrix<Real, 12, 1>;
using Mat3 = Eigen::Matrix<Real, 3, 3>;
using Mat6 = Eigen::Matrix<Real, 6, 6>;
using Mat12 = Eigen::Matrix<Real, 12, 12>;
using Row12 = Eigen::Matrix<Real, 1, 12>;
using Quat = Eigen::Quaternion<Real>;
using VecX = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
using MatX = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;

inline constexpr Real kPi = 3.14159265358979323846;

}  // namespace engine
