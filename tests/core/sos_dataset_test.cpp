// SOS datasets on disk: exact round trips for both depth encodings, and one clear line for every kind of bad input.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "error_of.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;
using test::ScratchFolder;

using test::errorOf;

// readSosDataset's message; reading the same folder for upload (readSosTexels) must fail with the same line.
std::string readError(const fs::path& folder) {
  const std::string message = errorOf([&] { readSosDataset(folder); });
  EXPECT_EQ(errorOf([&] { readSosTexels(folder); }), message) << "readSosTexels";
  return message;
}

// Colour after an 8-bit sRGB round trip: what a PNG can hold.
float quantized(float linear) { return srgb8ToLinear(linearToSrgb8(linear)); }

TEST(SosDataset, DistanceDepthRoundTripsBitExactInfinityIncluded) {
  ScratchFolder scratch;
  SosDataset d = test::syntheticDataset(32, 16);
  writeSosDataset(scratch.path() / "ds", d);
  const SosDataset back = readSosDataset(scratch.path() / "ds");
  for (size_t k = 0; k < 4; ++k) {
    ASSERT_EQ(back.panoramas[k].depth.values.size(), d.panoramas[k].depth.values.size());
    for (size_t i = 0; i < d.panoramas[k].depth.values.size(); ++i) {
      // Bit-exact: compare the float bit patterns, so +inf must come back as +inf.
      EXPECT_EQ(std::bit_cast<std::uint32_t>(back.panoramas[k].depth.values[i]),
                std::bit_cast<std::uint32_t>(d.panoramas[k].depth.values[i]));
    }
    for (size_t i = 0; i < d.panoramas[k].color.rgb.size(); ++i)
      EXPECT_EQ(back.panoramas[k].color.rgb[i], quantized(d.panoramas[k].color.rgb[i]));
  }
  EXPECT_EQ(back.manifest.params.radius, 0.2);
  EXPECT_EQ(back.manifest.depthEncoding.type, DepthEncodingType::Distance);
}

TEST(SosDataset, InverseU16RoundTripsBitExactInfinityIncluded) {
  ScratchFolder scratch;
  SosDataset d = test::syntheticDataset(32, 16);
  d.manifest.depthEncoding = DepthEncoding::inverseU16(0.2, INFINITY);
  // Depths a 16-bit file can hold exactly: decodes of codes.
  for (auto& p : d.panoramas)
    for (size_t i = 0; i < p.depth.values.size(); ++i)
      p.depth.values[i] = decodeInverseU16(static_cast<std::uint16_t>((i * 2654435761u) % 65536), d.manifest.depthEncoding);
  d.panoramas[0].depth.values[0] = INFINITY;
  writeSosDataset(scratch.path() / "ds", d);
  const SosDataset back = readSosDataset(scratch.path() / "ds");
  EXPECT_EQ(back.manifest.depthEncoding.type, DepthEncodingType::InverseU16);
  EXPECT_TRUE(std::isinf(back.manifest.depthEncoding.far));
  EXPECT_TRUE(std::isinf(back.panoramas[0].depth.values[0]));
  for (size_t k = 0; k < 4; ++k)
    for (size_t i = 0; i < d.panoramas[k].depth.values.size(); ++i)
      EXPECT_EQ(std::bit_cast<std::uint32_t>(back.panoramas[k].depth.values[i]),
                std::bit_cast<std::uint32_t>(d.panoramas[k].depth.values[i]));
}

TEST(SosDataset, LinearExrColourRoundTripsExactly) {
  ScratchFolder scratch;
  SosDataset d = test::syntheticDataset(16, 8);
  d.panoramas[1].color.rgb[5] = 7.5f;  // HDR values survive in EXR (linear, float32)
  writeSosDataset(scratch.path() / "ds", d, {".exr"});
  const SosDataset back = readSosDataset(scratch.path() / "ds");
  EXPECT_EQ(back.manifest.panoramas[1].color, "top_right.exr");
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(back.panoramas[k].color.rgb, d.panoramas[k].color.rgb);
}

TEST(SosDataset, EightBitColourIsSrgbAndRereadsIdentically) {
  ScratchFolder scratch;
  SosDataset d = test::syntheticDataset(16, 8);
  writeSosDataset(scratch.path() / "a", d);
  const SosDataset once = readSosDataset(scratch.path() / "a");
  writeSosDataset(scratch.path() / "b", once);
  const SosDataset twice = readSosDataset(scratch.path() / "b");
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(once.panoramas[k].color.rgb, twice.panoramas[k].color.rgb);
  // The stored code is the sRGB encoding: linear 0.5 is code 188.
  EXPECT_EQ(linearToSrgb8(0.5f), 188);
}

TEST(SosDataset, DepthMayBeAnIntegerFactorSmallerThanColour) {
  ScratchFolder scratch;
  writeSosDataset(scratch.path() / "ds", test::syntheticDataset(64, 32, 4));
  const SosDataset back = readSosDataset(scratch.path() / "ds");
  EXPECT_EQ(back.colorWidth(), 64);
  EXPECT_EQ(back.depthWidth(), 16);
  EXPECT_EQ(back.depthHeight(), 8);
}

TEST(ImageIo, DecodesFromMemoryWithoutTouchingTheFileSystem) {
  // The parsers are pure functions over bytes (fuzzable): the name only picks the format and labels messages.
  ScratchFolder scratch;
  ColorImage c(8, 4);
  for (size_t i = 0; i < c.rgb.size(); ++i) c.rgb[i] = static_cast<float>(i % 5) / 5.0f;
  for (const char* ext : {".png", ".exr", ".tif", ".jpg"}) {
    const auto path = scratch.path() / (std::string("image") + ext);
    writeColorImage(path, c);
    const DecodedImage d = decodeImage(readFileBytes(path), std::string("/nonexistent/elsewhere") + ext);
    EXPECT_EQ(d.width, 8) << ext;
    EXPECT_EQ(d.channels, 3) << ext;
  }
}

class BadDataset : public testing::Test {
 protected:
  void SetUp() override { writeSosDataset(folder(), test::syntheticDataset(16, 8)); }
  fs::path folder() const { return scratch_.path() / "ds"; }
  void replaceManifest(const std::string& from, const std::string& to) {
    std::ifstream in(folder() / "sos.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    test::writeText(folder() / "sos.json", text);
  }
  void expectError(const std::string& fileEnd, const std::string& phrase) {
    const std::string message = readError(folder());
    EXPECT_NE(message.find(fileEnd), std::string::npos) << message;
    EXPECT_NE(message.find(phrase), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
  ScratchFolder scratch_;
};

TEST_F(BadDataset, MissingFolderManifestOrImage) {
  EXPECT_NE(readError(scratch_.path() / "nope").find("dataset folder not found"), std::string::npos);
  fs::remove(folder() / "bottom_right.png");
  expectError("bottom_right.png", "file not found");
  fs::remove(folder() / "sos.json");
  expectError("sos.json", "file not found");
}

TEST_F(BadDataset, TruncatedPng) {
  const auto bytes = readFileBytes(folder() / "top_left.png");
  std::ofstream(folder() / "top_left.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() / 2));
  expectError("top_left.png", "top_left.png: ");
}

TEST_F(BadDataset, TruncatedExr) {
  const auto bytes = readFileBytes(folder() / "top_right_depth.exr");
  std::ofstream(folder() / "top_right_depth.exr", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() - 40));
  expectError("top_right_depth.exr", "top_right_depth.exr: ");
}

// The eight files decode in parallel; where several are bad, the message is always the first's in kPanoramas order
// (colour before depth), never whichever thread failed first.
TEST_F(BadDataset, SeveralBadFilesNameTheFirstEveryTime) {
  test::writeText(folder() / "bottom_right_depth.png", "garbage");
  test::writeText(folder() / "top_right.png", "garbage");
  fs::remove(folder() / "bottom_left.png");
  for (int run = 0; run < 5; ++run) expectError("top_right.png", "not a readable image");
  SosReadTimes times;
  fs::remove(folder() / "top_right.png");
  EXPECT_THROW(readSosDataset(folder(), &times), Error);
  writeSosDataset(folder(), test::syntheticDataset(16, 8));
  readSosDataset(folder(), &times);
  EXPECT_GT(times.decodeMs, 0.0);
  EXPECT_GE(times.convertMs, 0.0);
}

TEST_F(BadDataset, GarbageImage) {
  test::writeText(folder() / "bottom_left.png", "this is not a png at all");
  expectError("bottom_left.png", "not a readable image");
}

TEST_F(BadDataset, PanoramasOfDifferentSizes) {
  ColorImage small(8, 4);
  writeColorImage(folder() / "top_right.png", small);
  expectError("top_right.png", "all four must share one size");
}

TEST_F(BadDataset, DepthNotAnIntegerFactorFromColour) {
  for (const char* name : {"top_left", "top_right", "bottom_left", "bottom_right"})
    writeFloatImage(folder() / (std::string(name) + "_depth.exr"), DepthImage(6, 3));
  expectError("_depth.exr", "not one integer factor apart");
}

TEST_F(BadDataset, WrongChannelCounts) {
  writeFloatImage(folder() / "top_left.png", DepthImage(16, 8));  // PNG with one channel as colour
  expectError("top_left.png", "colour needs 3 or 4 channels");
}

TEST_F(BadDataset, DepthWithThreeChannels) {
  ColorImage rgb(16, 8);
  writeColorImage(folder() / "bottom_left_depth.exr", rgb);
  expectError("bottom_left_depth.exr", "depth needs 1 channel, found 3");
}

TEST_F(BadDataset, NanDepth) {
  DepthImage d(16, 8);
  std::fill(d.values.begin(), d.values.end(), 2.0f);
  d.set(3, 5, NAN);
  writeFloatImage(folder() / "bottom_right_depth.exr", d);
  expectError("bottom_right_depth.exr", "NaN depth at pixel 3,5");
}

TEST_F(BadDataset, NegativeDepth) {
  DepthImage d(16, 8);
  std::fill(d.values.begin(), d.values.end(), 2.0f);
  d.set(0, 7, -1.0f);
  writeFloatImage(folder() / "top_left_depth.exr", d);
  expectError("top_left_depth.exr", "depth at pixel 0,7");
}

TEST_F(BadDataset, UnknownProfile) {
  replaceManifest("\"cosine\"", "\"spiral\"");
  expectError("sos.json", "unknown radius profile 'spiral'");
}

TEST_F(BadDataset, UnknownEncoding) {
  replaceManifest("\"distance\"", "\"log_depth\"");
  expectError("sos.json", "unknown depth encoding 'log_depth'");
}

TEST_F(BadDataset, UnsupportedVersion) {
  replaceManifest("\"version\": 1", "\"version\": 2");
  expectError("sos.json", "unsupported version 2");
}

TEST_F(BadDataset, BadJsonNamesTheLine) {
  replaceManifest("\"radius\": 0.2,", "\"radius\": 0.2,,");
  const std::string message = readError(folder());
  // The radius line of the pretty-printed manifest.
  std::ifstream in(folder() / "sos.json");
  int line = 0, radiusLine = 0;
  for (std::string text; std::getline(in, text);) {
    ++line;
    if (text.find("\"radius\"") != std::string::npos) radiusLine = line;
  }
  EXPECT_NE(message.find("sos.json:" + std::to_string(radiusLine) + ": invalid JSON"), std::string::npos) << message;
}

TEST_F(BadDataset, ANumberTooLargeForAnyTypeIsInvalidJsonNotACrash) {  // found by fuzz_sos_manifest
  replaceManifest("\"version\": 1", "\"version\": 7777777777777777777777777E7777777");
  expectError("sos.json", "invalid JSON (number overflow");
}

TEST_F(BadDataset, InvalidRadiusIsRejectedNotClamped) {
  replaceManifest("\"radius\": 0.2", "\"radius\": -0.2");
  expectError("sos.json", "invalid SOS radius");
}

TEST_F(BadDataset, FileNamesMustStayInsideTheFolder) {
  replaceManifest("\"top_left.png\"", "\"../elsewhere.png\"");
  expectError("sos.json", "inside the dataset folder");
}

TEST(SosDatasetWrite, FailedWriteLeavesNothingBehindAndKeepsTheOldDataset) {
  ScratchFolder scratch;
  SosDataset bad = test::syntheticDataset(16, 8);
  bad.panoramas[2].depth.values[3] = NAN;
  EXPECT_THROW(writeSosDataset(scratch.path() / "ds", bad), Error);
  EXPECT_TRUE(scratch.entries().empty());  // no dataset, no hidden staging folder

  writeSosDataset(scratch.path() / "ds", test::syntheticDataset(16, 8, 1, 3));
  const SosDataset before = readSosDataset(scratch.path() / "ds");
  EXPECT_THROW(writeSosDataset(scratch.path() / "ds", bad), Error);
  EXPECT_EQ(scratch.entries(), std::vector<std::string>{"ds"});
  EXPECT_EQ(readSosDataset(scratch.path() / "ds").panoramas[0].color.rgb, before.panoramas[0].color.rgb);

  // A good write replaces the old dataset entirely.
  writeSosDataset(scratch.path() / "ds", test::syntheticDataset(32, 16));
  EXPECT_EQ(readSosDataset(scratch.path() / "ds").colorWidth(), 32);
  EXPECT_EQ(scratch.entries(), std::vector<std::string>{"ds"});
}

}  // namespace
}  // namespace sosvr
