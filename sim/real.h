// Scalar and vector types used everywhere in the solver. SI units throughout.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace saw {

using Real = double;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec2 = Eigen::Matrix<Real, 2, 1>;

constexpr Real kPi = 3.14159265358979323846;

}  // namespace saw
