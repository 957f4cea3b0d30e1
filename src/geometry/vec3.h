#pragma once
// The library's 3-vector: double precision, world units unless a name says otherwise.

#include <Eigen/Core>

namespace overcoat {
using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Mat4 = Eigen::Matrix4d;
}  // namespace overcoat
