// Lens models, viewer profiles and the distortion mesh: inverses, the shipped profiles, and the mesh's own error.
#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"

namespace sosvr::hmd {
namespace {

const std::string kProfiles = SOSVR_SOURCE_DIR "/profiles/";

ViewerProfile profile(const std::string& name) { return readViewerProfile(kProfiles + name + ".json"); }

TEST(LensModel, ForwardThenInverseIsTheIdentity) {
  for (const std::string name : {"rift_dk2", "rift_cv1", "cardboard_v2"}) {
    const LensModel lens = profile(name).lens;
    double worst = 0.0;
    for (int i = 0; i <= 2000; ++i) {
      const double r = 1.6 * i / 2000.0;
      worst = std::max(worst, std::abs(lens.distortedRadius(lens.undistortedRadius(r)) - r));
      worst = std::max(worst, std::abs(lens.undistortedRadius(lens.distortedRadius(r)) - r));
    }
    EXPECT_LT(worst, 1e-10) << name;  // the issue asks 1e-4; the solver reaches 1e-13 relative
  }
}

TEST(LensModel, PublishedPanotoolsCoefficientsKeepTheRimFixed) {
  // a + b + c + d = 1: a point at the normalization radius stays put (both published sets satisfy it).
  EXPECT_NEAR(profile("rift_dk2").lens.undistortedRadius(1.0), 1.0, 1e-12);
  EXPECT_NEAR(profile("rift_cv1").lens.undistortedRadius(1.0), 1.0, 1e-12);
}

TEST(ViewerProfile, ScreenAndTangentMappingsInvertPerChannel) {
  for (const std::string name : {"rift_dk2", "rift_cv1", "cardboard_v2"}) {
    const ViewerProfile p = profile(name);
    for (Eye eye : {Eye::Left, Eye::Right})
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j <= 20; ++j)
          for (int i = 0; i <= 20; ++i) {
            const glm::dvec2 ndc(-1.0 + i / 10.0, -1.0 + j / 10.0);
            const glm::dvec2 back = screenFromTangent(p, eye, tangentFromScreen(p, eye, ndc, c), c);
            ASSERT_LT(glm::length(back - ndc), 1e-9) << name << " " << c << " " << ndc.x << "," << ndc.y;
          }
  }
}

TEST(ViewerProfile, ChromaticAberrationSpreadsTheChannels) {
  const ViewerProfile p = profile("rift_dk2");
  const glm::dvec2 corner(0.9, 0.9);
  const double red = glm::length(tangentFromScreen(p, Eye::Left, corner, 0));
  const double green = glm::length(tangentFromScreen(p, Eye::Left, corner, 1));
  const double blue = glm::length(tangentFromScreen(p, Eye::Left, corner, 2));
  EXPECT_NEAR(red / green, 0.985, 1e-12);
  EXPECT_NEAR(blue / green, 1.015, 1e-12);
}

TEST(ViewerProfile, EyesMirrorEachOther) {
  const ViewerProfile p = profile("rift_dk2");
  const Fov left = eyeFov(p, Eye::Left), right = eyeFov(p, Eye::Right);
  EXPECT_NEAR(left.angleLeft, -right.angleRight, 1e-12);
  EXPECT_NEAR(left.angleUp, right.angleUp, 1e-12);
  // DK2: about 100° vertically; its lenses sit 0.3 mm outward of the viewport centres, so each eye sees a
  // little more on the nasal side (the left eye's right).
  EXPECT_NEAR((left.angleUp - left.angleDown) * 180 / M_PI, 100.0, 5.0);
  EXPECT_GT(p.lensCenterM(Eye::Left).x * 2, p.viewportWidthM() - 1e-3);
  EXPECT_GT(left.angleRight, -left.angleLeft);
}

TEST(ViewerProfile, BadProfilesNameTheField) {
  auto error = [](const std::string& text) {
    try {
      parseViewerProfile(std::as_bytes(std::span(text)), "v.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string base = R"("screen_size_px": [100, 50], "screen_size_m": [0.1, 0.05], "lens_separation_m": 0.06,
                               "radius_scale_m": 0.03, "image_distance_m": 0.03)";
  EXPECT_EQ(error("{"), "v.json: invalid JSON");
  EXPECT_EQ(error("[]"), "v.json: a viewer profile is a JSON object");
  EXPECT_EQ(error(R"({"name": [1920, 1080], "model": "cardboard"})"), "v.json: 'name' must be a string");  // found by fuzzing
  EXPECT_EQ(error(R"({"model": "fisheye", )" + base + "}"), "v.json: 'model' must be \"panotools\" or \"cardboard\"");
  EXPECT_EQ(error(R"({"model": "cardboard", "coefficients": [1], )" + base + "}"),
            "v.json: 'coefficients' must be an array of 2 numbers");
  EXPECT_EQ(error(R"({"model": "cardboard", "coefficients": [0.3, 0.5], "screen_size_px": [100, 50], "screen_size_m": [0.1, 0.05],
                      "lens_separation_m": 0.06, "image_distance_m": 0.03})"),
            "v.json: 'radius_scale_m' is missing or not a number");
  EXPECT_EQ(error(R"({"model": "cardboard", "coefficients": [0.3, 0.5], "chromatic_aberration": [1, 1, 9], )" + base + "}"),
            "v.json: 'chromatic_aberration' scales must lie in (0.5, 2)");
  // A lens that folds back over the screen has no unique inverse.
  EXPECT_EQ(error(R"({"model": "panotools", "coefficients": [0, -2, 0, 1], )" + base + "}"),
            "v.json: the lens polynomial is not monotonic over the screen");
  EXPECT_EQ(error(R"({"model": "cardboard", "coefficients": [0.3, 0.5], "screen_size_px": [100, 50], "screen_size_m": [0.1, 0.05],
                      "lens_separation_m": 0.2, "radius_scale_m": 0.03, "image_distance_m": 0.03})"),
            "v.json: 'lens_separation_m' is wider than the screen");
}

TEST(DistortionMesh, VerticesCarryTheModelsCoordinatesAndInterpolationErrorIsSmall) {
  const ViewerProfile p = profile("rift_dk2");
  const DistortionMesh mesh = buildDistortionMesh(p, Eye::Left);
  constexpr int n = kDefaultDistortionGrid;
  ASSERT_EQ(mesh.vertices.size(), static_cast<size_t>((n + 1) * (n + 1)));
  ASSERT_EQ(mesh.indices.size(), static_cast<size_t>(n * n * 6));
  const auto& v = mesh.vertices[48 * (n + 1) + 10];
  const glm::dvec2 ndc(v.position[0], v.position[1]);
  const glm::dvec2 uv = eyeUvFromTangent(mesh.eye_fov, tangentFromScreen(p, Eye::Left, ndc, 2));
  EXPECT_NEAR(v.uv_blue[0], uv.x, 1e-6);
  EXPECT_NEAR(v.uv_blue[1], uv.y, 1e-6);
  // Between vertices the GPU interpolates linearly; at quad centres (the worst place) the error, in pixels of a
  // 1344 × 1600 eye buffer and where the buffer is visible, is 0.32 px at the default grid and falls as 1/n².
  const auto worstPx = [&p](const DistortionMesh& m) {
    double worst = 0.0;
    const int stride = m.columns + 1;
    for (int j = 0; j < m.rows; ++j)
      for (int i = 0; i < m.columns; ++i) {
        const auto& a = m.vertices[static_cast<size_t>(j * stride + i)];
        const auto& c = m.vertices[static_cast<size_t>((j + 1) * stride + i + 1)];
        const glm::dvec2 centre((a.position[0] + c.position[0]) / 2, (a.position[1] + c.position[1]) / 2);
        const glm::dvec2 exact = eyeUvFromTangent(m.eye_fov, tangentFromScreen(p, Eye::Left, centre, 1));
        const glm::dvec2 linear((a.uv_green[0] + c.uv_green[0]) / 2, (a.uv_green[1] + c.uv_green[1]) / 2);
        if (exact.x >= 0 && exact.x <= 1 && exact.y >= 0 && exact.y <= 1)
          worst = std::max(worst, glm::length((exact - linear) * glm::dvec2(1344, 1600)));
      }
    return worst;
  };
  const double atDefault = worstPx(mesh), atHalf = worstPx(buildDistortionMesh(p, Eye::Left, n / 2, n / 2));
  EXPECT_LT(atDefault, 0.35);
  EXPECT_NEAR(atHalf / atDefault, 4.0, 0.5);
}

}  // namespace
}  // namespace sosvr::hmd
