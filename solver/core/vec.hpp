// Small fixed-size vector types used throughout the solver (Eigen).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace fbvv {

using Vec3 = Eigen::Vector3d;  ///< position [m], velocity [m/s], force [N], ...
using Vec2 = Eigen::Vector2d;

}  // namespace fbvv
