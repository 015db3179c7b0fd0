// The SOS forward and inverse maps: round trips over many random pixels and depths for each profile, the closed form
// against an independent bisection, and the extremes DESIGN.md lists.
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/test_random.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using test::kInf;
using test::kPi;
const PanoramaGrid kGrid{4096, 2048};
constexpr double kRoundTripPixelBound = 1e-5;

SosParams paramsFor(RadiusProfile profile) {
  SosParams p;
  p.profile = profile;
  return p;
}

// Pixel distance between two samples on the 4096×2048 grid: rows directly, columns wrapped across the seam and scaled by
// cos φ, because near the poles a column step is a tiny angle (the azimuth of a near-pole ray is ill-conditioned).
double pixelError(const PanoramaSample& a, double azimuth, double elevation) {
  const double dy = std::abs(kGrid.rowOf(a.elevation) - kGrid.rowOf(elevation));
  double dx = std::abs(kGrid.columnOf(a.azimuth) - kGrid.columnOf(azimuth));
  dx = std::min(dx, kGrid.width - dx);
  return std::max(dy, dx * std::cos(elevation));
}

double relativeInverseDepthError(double got, double want) {
  if (want == 0.0) return got == 0.0 ? 0.0 : kInf;
  return std::abs(got - want) / want;
}

struct RoundTripStats {
  int samples = 0;
  double maxPixel = 0.0;
  double maxDepth = 0.0;
};

RoundTripStats roundTrip(const SosParams& params, std::uint64_t seed, int count) {
  test::Random rng(seed);
  RoundTripStats stats;
  for (int n = 0; n < count; ++n) {
    const PanoramaId id = kPanoramas[static_cast<size_t>(n % 4)];
    // Continuous pixel coordinates anywhere in the image, with extra weight on the first and last rows and columns
    // (poles and the θ = ±π seam).
    double x = rng.uniform(0.0, kGrid.width);
    double y = rng.uniform(0.0, kGrid.height);
    if (rng.chance(0.05)) y = rng.chance(0.5) ? rng.uniform(0.0, 1.0) : kGrid.height - rng.uniform(0.0, 1.0);
    if (rng.chance(0.05)) x = rng.chance(0.5) ? rng.uniform(0.0, 1e-3) : kGrid.width - rng.uniform(1e-9, 1e-3);
    const double azimuth = kGrid.azimuth(x), elevation = kGrid.elevation(y);
    // Depths from 2 cm to 10 km, and ∞ for one sample in ten.
    const double inverseDepth = rng.chance(0.1) ? 0.0 : 1.0 / rng.logUniform(0.02, 1e4);
    const HomogeneousPoint p = forwardMap(params, id, azimuth, elevation, inverseDepth);
    const auto back = inverseMap(params, id, p);
    EXPECT_TRUE(back.has_value()) << "x=" << x << " y=" << y << " 1/d=" << inverseDepth;
    if (!back) continue;
    ++stats.samples;
    stats.maxPixel = std::max(stats.maxPixel, pixelError(*back, azimuth, elevation));
    stats.maxDepth = std::max(stats.maxDepth, relativeInverseDepthError(back->inverseDepth, inverseDepth));
  }
  return stats;
}

class RoundTrip : public testing::TestWithParam<RadiusProfile> {};

TEST_P(RoundTrip, HundredThousandPixelsAndDepthsComeBack) {
  const RoundTripStats stats = roundTrip(paramsFor(GetParam()), 42, 100'000);
  EXPECT_EQ(stats.samples, 100'000);
  // Double precision: anything above 1e-5 px or 1e-9 relative depth means a wrong formula, not rounding. Most samples
  // come back within 1e-9 px; the worst case is the constant profile near a pole a few cm from the rig, where the
  // inverse recovers d·cos φ ≈ 1e-7 m from R² − ρ² (about 3 of 16 digits lost): 6e-6 px measured.
  EXPECT_LT(stats.maxPixel, kRoundTripPixelBound);
  EXPECT_LT(stats.maxDepth, 1e-9);
}

TEST_P(RoundTrip, DegenerateSosOfZeroRadiusIsAPlainPanorama) {
  SosParams params = paramsFor(GetParam());
  for (double rho : {0.0, 1e-12}) {
    params.radius = rho;
    const RoundTripStats stats = roundTrip(params, 7, 20'000);
    EXPECT_EQ(stats.samples, 20'000);
    EXPECT_LT(stats.maxPixel, kRoundTripPixelBound);
    EXPECT_LT(stats.maxDepth, 1e-9);
  }
  // With ρ = 0 each panorama is an equirect centred on its plane: θ = atan2(x, −z), d = |P − (0, sλ, 0)|.
  params.radius = 0.0;
  const glm::dvec3 p(1.0, 2.0, -3.0);
  const auto s = inverseMap(params, {1, -1}, HomogeneousPoint::finite(p));
  ASSERT_TRUE(s);
  const glm::dvec3 q = p - glm::dvec3(0.0, -params.halfHeight, 0.0);
  EXPECT_NEAR(s->azimuth, std::atan2(q.x, -q.z), 1e-14);
  EXPECT_NEAR(s->elevation, std::atan2(q.y, std::hypot(q.x, q.z)), 1e-14);
  EXPECT_NEAR(1.0 / s->inverseDepth, glm::length(q), 1e-12);
}

TEST_P(RoundTrip, LargerAndSmallerRigsToo) {
  SosParams params = paramsFor(GetParam());
  params.radius = 1.5;
  params.halfHeight = 0.0;
  EXPECT_LT(roundTrip(params, 3, 20'000).maxPixel, kRoundTripPixelBound);
  params.radius = 0.01;
  params.halfHeight = 0.5;
  EXPECT_LT(roundTrip(params, 4, 20'000).maxPixel, kRoundTripPixelBound);
}

INSTANTIATE_TEST_SUITE_P(Profiles, RoundTrip,
                         testing::Values(RadiusProfile::Cosine, RadiusProfile::Constant, RadiusProfile::PoleMerge),
                         [](const auto& info) { return std::string(radiusProfileName(info.param)); });

class Inverse : public testing::TestWithParam<RadiusProfile> {};

// Arbitrary points (not made by the forward map): whatever ray the inverse returns must pass through the point.
TEST_P(Inverse, ReturnedRayPassesThroughArbitraryPoints) {
  const SosParams params = paramsFor(GetParam());
  test::Random rng(11);
  int seen = 0;
  for (int n = 0; n < 50'000; ++n) {
    const PanoramaId id = kPanoramas[static_cast<size_t>(n % 4)];
    const glm::dvec3 p(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    const auto s = inverseMap(params, id, HomogeneousPoint::finite(p));
    if (!s) {
      // Only the constant-radius rays can miss a point, and then only inside their ray-origin circle.
      if (params.profile == RadiusProfile::Constant) {
        EXPECT_LT(std::hypot(p.x, p.z), params.radius);
      } else {
        ADD_FAILURE() << "unseen point " << p.x << "," << p.y << "," << p.z;
      }
      continue;
    }
    ++seen;
    const glm::dvec3 a = rayOrigin(params, id, s->azimuth, s->elevation);
    const glm::dvec3 back = a + rayDirection(s->azimuth, s->elevation) / s->inverseDepth;
    EXPECT_LT(glm::length(back - p), 1e-9 * (1.0 + glm::length(p)));
  }
  EXPECT_GT(seen, 49'000);
}

TEST_P(Inverse, ClosedFormAgreesWithIndependentBisection) {
  const SosParams params = paramsFor(GetParam());
  test::Random rng(12);
  for (int n = 0; n < 20'000; ++n) {
    const PanoramaId id = kPanoramas[static_cast<size_t>(n % 4)];
    const glm::dvec3 v(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const HomogeneousPoint p = rng.chance(0.1) ? HomogeneousPoint::atInfinity(v) : HomogeneousPoint::finite(v);
    const auto closed = inverseMap(params, id, p);
    const auto iterative = inverseMapIterative(params, id, p);
    ASSERT_EQ(closed.has_value(), iterative.has_value());
    if (!closed) continue;
    EXPECT_NEAR(closed->elevation, iterative->elevation, 1e-12);
    EXPECT_NEAR(std::remainder(closed->azimuth - iterative->azimuth, 2 * kPi), 0.0, 1e-9);
    EXPECT_NEAR(closed->inverseDepth, iterative->inverseDepth, 1e-12 * (1.0 + closed->inverseDepth));
  }
}

TEST_P(Inverse, PointsAtInfinityMapByDirectionAlone) {
  const SosParams params = paramsFor(GetParam());
  test::Random rng(13);
  for (int n = 0; n < 10'000; ++n) {
    const double azimuth = rng.uniform(-kPi, kPi), elevation = rng.uniform(-kPi / 2 + 1e-6, kPi / 2 - 1e-6);
    const glm::dvec3 dir = rayDirection(azimuth, elevation) * rng.logUniform(1e-3, 1e3);  // any scale of direction
    for (PanoramaId id : kPanoramas) {
      const auto s = inverseMap(params, id, HomogeneousPoint::atInfinity(dir));
      ASSERT_TRUE(s);
      EXPECT_EQ(s->inverseDepth, 0.0);  // exactly infinite, not just far
      EXPECT_NEAR(s->elevation, elevation, 1e-12);
      EXPECT_NEAR(std::remainder(s->azimuth - azimuth, 2 * kPi), 0.0, 1e-12 / std::cos(elevation));
    }
  }
}

TEST_P(Inverse, FarFiniteDepthsConvergeToInfinity) {
  const SosParams params = paramsFor(GetParam());
  const double azimuth = 0.7, elevation = -0.3;
  for (PanoramaId id : kPanoramas) {
    const auto atInf = inverseMap(params, id, forwardMap(params, id, azimuth, elevation, 0.0));
    const auto far = inverseMap(params, id, forwardMap(params, id, azimuth, elevation, 1e-300));
    ASSERT_TRUE(atInf && far);
    EXPECT_EQ(atInf->inverseDepth, 0.0);
    EXPECT_NEAR(far->inverseDepth, 1e-300, 1e-310);
    EXPECT_DOUBLE_EQ(far->azimuth, atInf->azimuth);
    EXPECT_DOUBLE_EQ(far->elevation, atInf->elevation);
  }
}

TEST_P(Inverse, RejectsInvalidHomogeneousPoints) {
  const SosParams params = paramsFor(GetParam());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(inverseMap(params, {1, 1}, {{0, 0, 0}, 0.0}));  // no direction at all
  EXPECT_FALSE(inverseMap(params, {1, 1}, {{1, 0, 0}, -1.0}));
  EXPECT_FALSE(inverseMap(params, {1, 1}, {{nan, 0, 0}, 1.0}));
  EXPECT_FALSE(inverseMap(params, {1, 1}, {{1, 0, 0}, nan}));
  // The plane centre is a ray origin itself (of the pole rays): no direction records it.
  EXPECT_FALSE(inverseMap(params, {1, 1}, HomogeneousPoint::finite({0, params.halfHeight, 0})));
}

INSTANTIATE_TEST_SUITE_P(Profiles, Inverse,
                         testing::Values(RadiusProfile::Cosine, RadiusProfile::Constant, RadiusProfile::PoleMerge),
                         [](const auto& info) { return std::string(radiusProfileName(info.param)); });

TEST(InverseCosine, SeesEveryPointInsideTheViewingCylinder) {
  // The cosine profile's ray origins fill the disc of radius ρ, so even points inside the cylinder are recorded
  // (by steep rays); the point must be reproduced exactly.
  const SosParams params;
  test::Random rng(14);
  for (int n = 0; n < 10'000; ++n) {
    const double r = rng.uniform(0.0, params.radius), a = rng.uniform(-kPi, kPi);
    const glm::dvec3 p(r * std::sin(a), rng.uniform(-0.09, 0.09), -r * std::cos(a));
    for (PanoramaId id : kPanoramas) {
      const auto s = inverseMap(params, id, HomogeneousPoint::finite(p));
      ASSERT_TRUE(s);
      const glm::dvec3 back =
          rayOrigin(params, id, s->azimuth, s->elevation) + rayDirection(s->azimuth, s->elevation) / s->inverseDepth;
      EXPECT_LT(glm::length(back - p), 1e-10);
    }
  }
}

TEST(InverseConstant, PointsJustOutsideTheRayOriginCircleAreSeenJustInsideAreNot) {
  SosParams params;
  params.profile = RadiusProfile::Constant;
  for (double elevation : {-1.2, 0.0, 0.4}) {
    const double y = std::tan(elevation);  // any height; R decides
    for (PanoramaId id : kPanoramas) {
      const glm::dvec3 outside(0.0, id.plane * params.halfHeight + y, -params.radius * (1.0 + 1e-9));
      const glm::dvec3 inside(0.0, id.plane * params.halfHeight + y, -params.radius * (1.0 - 1e-6));
      const auto s = inverseMap(params, id, HomogeneousPoint::finite(outside));
      ASSERT_TRUE(s);
      // Just outside the circle the ray leaves almost tangentially: α → 90°, so θ is 90° away from the point's azimuth.
      EXPECT_NEAR(std::abs(std::remainder(s->azimuth - 0.0, 2 * kPi)), kPi / 2, 1e-3);
      const glm::dvec3 back =
          rayOrigin(params, id, s->azimuth, s->elevation) + rayDirection(s->azimuth, s->elevation) / s->inverseDepth;
      EXPECT_LT(glm::length(back - outside), 1e-7);
      EXPECT_FALSE(inverseMap(params, id, HomogeneousPoint::finite(inside)));
    }
  }
}

TEST(InversePoleMerge, PointsInsideTheCircleAreSeenByMergedPoleRays) {
  SosParams params;
  params.profile = RadiusProfile::PoleMerge;
  const glm::dvec3 p(0.05, params.halfHeight + 1.0, 0.0);  // high above the top plane, inside the circle
  const auto s = inverseMap(params, {-1, 1}, HomogeneousPoint::finite(p));
  ASSERT_TRUE(s);
  EXPECT_GT(s->elevation, params.poleMergeFrom);
  const glm::dvec3 back =
      rayOrigin(params, {-1, 1}, s->azimuth, s->elevation) + rayDirection(s->azimuth, s->elevation) / s->inverseDepth;
  EXPECT_LT(glm::length(back - p), 1e-9);
  // At the plane's own height, inside the circle, no pole_merge ray passes.
  EXPECT_FALSE(inverseMap(params, {-1, 1}, HomogeneousPoint::finite({0.05, params.halfHeight, 0.0})));
}

TEST(Forward, RayOriginsFollowDesignConventions) {
  const SosParams params;
  // Right eye, top plane, looking forward at the horizon: A = +ρ·t̂ = (ρ, λ, 0), r̂ = (0, 0, −1).
  EXPECT_LT(glm::length(rayOrigin(params, {1, 1}, 0.0, 0.0) - glm::dvec3(0.2, 0.1, 0.0)), 1e-15);
  EXPECT_LT(glm::length(rayOrigin(params, {-1, -1}, 0.0, 0.0) - glm::dvec3(-0.2, -0.1, 0.0)), 1e-15);
  // θ = +π/2 looks right (+x); its right vector is +z (backward).
  EXPECT_LT(glm::length(rayDirection(kPi / 2, 0.0) - glm::dvec3(1, 0, 0)), 1e-15);
  EXPECT_LT(glm::length(rayOrigin(params, {1, 1}, kPi / 2, 0.0) - glm::dvec3(0.0, 0.1, 0.2)), 1e-15);
  // Cosine profile: at φ = 60° the origin radius halves.
  EXPECT_NEAR(glm::length(glm::dvec2(rayOrigin(params, {1, 1}, 0.3, kPi / 3).x, rayOrigin(params, {1, 1}, 0.3, kPi / 3).z)),
              0.1, 1e-15);
  // The stored depth is along the ray from A: P − A = d·r̂.
  const HomogeneousPoint p = forwardMap(params, {1, 1}, 0.3, 0.2, 0.5);
  EXPECT_NEAR(glm::length(p.cartesian() - rayOrigin(params, {1, 1}, 0.3, 0.2)), 2.0, 1e-14);
  EXPECT_TRUE(forwardMap(params, {1, 1}, 0.3, 0.2, 0.0).isAtInfinity());
}

}  // namespace
}  // namespace sosvr
