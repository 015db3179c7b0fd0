#pragma once
// Constants many tests use, defined once: test files compiled in one batch (SOSVR_UNITY_BUILD) share a namespace.
#include <limits>
#include <numbers>

namespace sosvr::test {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr float kFloatInf = std::numeric_limits<float>::infinity();

}  // namespace sosvr::test
