// Degree <-> radian factors: the one definition for drivers, estimator, tools and tests.
#pragma once

#include <numbers>

namespace lins {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// Single precision (feature extraction works in float): pi and 180 rounded to float first.
inline constexpr float kDegToRadF = std::numbers::pi_v<float> / 180.F;

}  // namespace lins
