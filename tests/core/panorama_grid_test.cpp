// Pixel ↔ angle conventions of DESIGN.md, checked against hand-computed values.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/geometry/panorama_grid.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using test::kPi;

TEST(PanoramaGrid, PixelCentresFollowTheDesignFormulas) {
  const PanoramaGrid grid{8, 4};
  // Column j centre: θ = 2π(j + 0.5)/w − π. Row i centre: φ = π/2 − π(i + 0.5)/h.
  EXPECT_DOUBLE_EQ(grid.azimuth(0.5), 2 * kPi * 0.5 / 8 - kPi);
  EXPECT_DOUBLE_EQ(grid.elevation(0.5), kPi / 2 - kPi * 0.5 / 4);
  // The image centre looks forward at the horizon.
  EXPECT_DOUBLE_EQ(grid.azimuth(4.0), 0.0);
  EXPECT_DOUBLE_EQ(grid.elevation(2.0), 0.0);
  EXPECT_LT(glm::length(rayDirection(0.0, 0.0) - glm::dvec3(0, 0, -1)), 1e-15);
  // Row 0 is up.
  EXPECT_GT(rayDirection(grid.azimuth(4.0), grid.elevation(0.5)).y, 0.9);
}

TEST(PanoramaGrid, ColumnsWrapAcrossTheSeam) {
  const PanoramaGrid grid{4096, 2048};
  EXPECT_DOUBLE_EQ(grid.columnOf(-kPi), 0.0);
  EXPECT_DOUBLE_EQ(grid.columnOf(kPi), 0.0);  // +π is the same meridian as −π
  EXPECT_NEAR(grid.columnOf(kPi - 1e-9), 4096.0 - 1e-9 * 4096 / (2 * kPi), 1e-6);
  EXPECT_NEAR(grid.columnOf(3 * kPi + 0.1), grid.columnOf(kPi + 0.1), 1e-9);
  for (double theta : {-kPi, -kPi + 1e-15, kPi - 1e-15, kPi, std::nextafter(kPi, 0.0)}) {
    const double x = grid.columnOf(theta);
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 4096.0);
  }
  EXPECT_DOUBLE_EQ(wrapAzimuth(kPi), -kPi);
  EXPECT_DOUBLE_EQ(wrapAzimuth(-3 * kPi / 2), kPi / 2);
}

TEST(PanoramaGrid, AnglesAndPixelsInvertEachOther) {
  const PanoramaGrid grid{4096, 2048};
  for (double x = 0.25; x < 4096; x += 97.3) {
    for (double y = 0.25; y < 2048; y += 61.7) {
      const glm::dvec2 back = grid.pixelOf(grid.azimuth(x), grid.elevation(y));
      EXPECT_NEAR(back.x, x, 1e-9);
      EXPECT_NEAR(back.y, y, 1e-9);
    }
  }
}

TEST(PanoramaGrid, RightVectorIsHorizontalAndPerpendicularToTheRay) {
  for (double theta = -kPi; theta < kPi; theta += 0.37) {
    const glm::dvec3 t = horizontalRight(theta);
    EXPECT_EQ(t.y, 0.0);
    EXPECT_NEAR(glm::dot(t, rayDirection(theta, 0.8)), 0.0, 1e-15);
    // t̂ is to the right of a viewer looking along r̂ with +y up: right × forward = up in a right-handed frame.
    EXPECT_GT(glm::cross(t, rayDirection(theta, 0.0)).y, 0.99);
  }
}

}  // namespace
}  // namespace sosvr
