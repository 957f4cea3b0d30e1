#pragma once
// Image-plane points and offsets (pixels unless a name says otherwise).

#include <Eigen/Core>

namespace overcoat {

using Vec2 = Eigen::Vector2d;

}  // namespace overcoat
