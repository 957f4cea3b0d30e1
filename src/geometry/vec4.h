#pragma once
// Four doubles: colours (RGBA, 0..1) and homogeneous points.

#include <Eigen/Core>

namespace overcoat {

using Vec4 = Eigen::Vector4d;

}  // namespace overcoat
