// PSNR per plane, WS-PSNR and IV-PSNR against the values the reference software (IVPSNR v7.1) printed for the pairs
// in tests/data/metrics (copied from ../shared/data/metrics, whose README gives the method): every value within
// 1e-5 dB, the bound that README argues for (a wrong tie-break in the window search moves IV-PSNR by 2e-4 dB and more).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/yuv_image.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/view_metrics.hpp"

namespace sosvr {
namespace {

const std::filesystem::path kData = std::filesystem::path(SOSVR_SOURCE_DIR) / "tests/data/metrics";
constexpr double kToleranceDb = 1e-5;

YuvImage load(const std::string& file) {
  const auto path = kData / file;
  return yuvFromDecoded(decodeImage(readFileBytes(path), path.string()), path.string());
}

nlohmann::json expected() {
  std::ifstream in(kData / "expected.json");
  return nlohmann::json::parse(in);
}

TEST(ViewMetrics, ReproduceTheReferenceSoftwareOnEveryPair) {
  const nlohmann::json doc = expected();
  ASSERT_EQ(doc.at("pairs").size(), 6u);
  for (const auto& pair : doc.at("pairs")) {
    const std::string name = pair.at("name");
    const YuvImage ref = load(pair.at("reference")), test = load(pair.at("test"));
    const auto& v = pair.at("values");
    const PlaneScores psnr = planePsnr(ref, test);
    EXPECT_NEAR(psnr.y, v.at("psnr_y").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(psnr.cb, v.at("psnr_u").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(psnr.cr, v.at("psnr_v").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(psnr.combined(), v.at("psnr_yuv").get<double>(), kToleranceDb) << name;
    const auto shift = globalColorShift(ref, test);
    EXPECT_EQ(shift[0], pair.at("global_color_shift")[0].get<int>()) << name;
    EXPECT_EQ(shift[1], pair.at("global_color_shift")[1].get<int>()) << name;
    EXPECT_EQ(shift[2], pair.at("global_color_shift")[2].get<int>()) << name;
    EXPECT_NEAR(ivPsnr(ref, test), v.at("ivpsnr").get<double>(), kToleranceDb) << name;
    if (!pair.at("erp").get<bool>()) continue;
    const PlaneScores ws = wsPsnr(ref, test);
    EXPECT_NEAR(ws.y, v.at("wspsnr_y").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(ws.cb, v.at("wspsnr_u").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(ws.cr, v.at("wspsnr_v").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(ws.combined(), v.at("wspsnr_yuv").get<double>(), kToleranceDb) << name;
    EXPECT_NEAR(ivPsnr(ref, test, true), v.at("ivpsnr_erp").get<double>(), kToleranceDb) << name;
  }
}

// IV-PSNR forgives what it is built to forgive: a shift of up to two pixels and a small global colour offset.
TEST(ViewMetrics, IvPsnrForgivesSmallShiftsAndOffsetsThatPsnrPunishes) {
  const YuvImage ref = load("room0_gt.png");
  YuvImage moved = ref;
  for (int p = 0; p < 3; ++p)
    for (int y = 0; y < ref.height; ++y)
      for (int x = 0; x < ref.width; ++x)
        moved.planes[static_cast<size_t>(p)][static_cast<size_t>(y) * ref.width + x] =
            static_cast<std::uint8_t>(std::min(255, ref.at(p, std::max(0, x - 1), y) + 2));
  EXPECT_LT(planePsnr(ref, moved).combined(), 40.0);
  EXPECT_GT(ivPsnr(ref, moved), 60.0);
  EXPECT_NEAR(planePsnr(ref, ref).y, 10.0 * std::log10(384.0 * 384.0 * 255.0 * 255.0), 1e-9);  // identical: SSE 1
}

// A headset panel's score (IV-PSNR over the pixels the lenses show): a mask of every pixel is the plain metric
// exactly; pixels outside the mask neither count nor shift the colour offset, however wrong they are.
TEST(ViewMetrics, MaskedIvPsnrScoresOnlyThePixelsItKeeps) {
  const YuvImage ref = load("room0_gt.png");
  YuvImage test = load("room0_sosvr.png");
  const std::vector<std::uint8_t> all(static_cast<size_t>(ref.width) * ref.height, 1);
  EXPECT_EQ(ivPsnr(ref, test, false, &all), ivPsnr(ref, test));
  // The right half black in the test and left out: the score is the left half's alone.
  std::vector<std::uint8_t> left(all.size(), 0);
  YuvImage blacked = test;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const size_t i = static_cast<size_t>(y) * ref.width + x;
      left[i] = x < ref.width / 2;
      if (!left[i]) blacked.planes[0][i] = 0, blacked.planes[1][i] = 128, blacked.planes[2][i] = 128;
    }
  EXPECT_EQ(ivPsnr(ref, blacked, false, &left), ivPsnr(ref, test, false, &left));
  EXPECT_GT(ivPsnr(ref, blacked, false, &left), ivPsnr(ref, blacked) + 3.0);
  const std::vector<std::uint8_t> wrongSize(3, 1);
  EXPECT_THROW(ivPsnr(ref, test, false, &wrongSize), Error);
}

TEST(YuvImage, RawFramesParseIn444And420AndWrongSizesAreNamed) {
  const YuvImage ref = load("erp_ref.png");
  std::vector<std::byte> raw;
  for (const auto& plane : ref.planes)
    for (std::uint8_t b : plane) raw.push_back(static_cast<std::byte>(b));
  const YuvImage back = parseRawYuv(raw, ref.width, ref.height, YuvLayout::Yuv444p, "f.yuv");
  EXPECT_EQ(back.planes, ref.planes);
  std::vector<std::byte> small(4 * 4 + 2 * 2 * 2);
  for (size_t i = 0; i < small.size(); ++i) small[i] = static_cast<std::byte>(i);
  const YuvImage up = parseRawYuv(small, 4, 4, YuvLayout::Yuv420p, "s.yuv");
  EXPECT_EQ(up.at(1, 0, 0), 16);  // the first Cb sample covers the top-left 2x2
  EXPECT_EQ(up.at(1, 1, 1), 16);
  EXPECT_EQ(up.at(1, 2, 0), 17);
  EXPECT_EQ(up.at(2, 3, 3), 23);
  try {
    parseRawYuv(small, 4, 4, YuvLayout::Yuv444p, "s.yuv");
    ADD_FAILURE() << "a short frame was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "s.yuv: 24 bytes, but one 4x4 yuv444p frame is 48");
  }
  EXPECT_THROW(planePsnr(ref, up), Error);
}

}  // namespace
}  // namespace sosvr
