// Datasets read for upload: the textures get exactly what reading the dataset and encoding its colour would give,
// for every colour format and depth encoding, without the linear floats on the way for 8-bit files.
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;

void expectSameTexels(const SosTexels& read, const SosTexels& expected, const std::string& what) {
  EXPECT_EQ(read.sizes(), expected.sizes()) << what;
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(read.panoramas[k].color.codes, expected.panoramas[k].color.codes) << what << ", panorama " << k;
    const auto& a = read.panoramas[k].depth.values;
    const auto& b = expected.panoramas[k].depth.values;
    ASSERT_EQ(a.size(), b.size()) << what;
    for (size_t i = 0; i < a.size(); ++i)  // bit patterns: +inf stays +inf
      ASSERT_EQ(std::bit_cast<std::uint32_t>(a[i]), std::bit_cast<std::uint32_t>(b[i])) << what << ", texel " << i;
  }
}

TEST(SosTexels, ReadGivesExactlyTheDatasetsColourCodesAndDepthInEveryFormat) {
  const test::ScratchFolder scratch;
  int written = 0;
  for (const char* extension : {".png", ".jpg", ".tif", ".exr"})
    for (const bool inverse : {false, true})
      for (const int depthFactor : {1, 2}) {
        SosDataset d = test::syntheticDataset(32, 16, depthFactor);
        if (inverse) d.manifest.depthEncoding = DepthEncoding::inverseU16(0.25, INFINITY);
        d.panoramas[2].color.rgb[7] = 3.5f;  // beyond 1: clamped by the 8-bit formats, kept by EXR until encoded
        const std::string what = std::string(extension) + (inverse ? " inverse_u16" : " distance") + " depth/" + std::to_string(depthFactor);
        const fs::path folder = scratch.path() / ("ds" + std::to_string(written++));
        writeSosDataset(folder, d, {extension});
        SosReadTimes times;
        const SosTexels texels = readSosTexels(folder, &times);
        expectSameTexels(texels, toSosTexels(readSosDataset(folder)), what);
        EXPECT_EQ(texels.manifest.depthEncoding.type, d.manifest.depthEncoding.type) << what;
        EXPECT_GT(times.decodeMs, 0.0) << what;
      }
}

TEST(SosTexels, AnEightBitFilesCodesReachTheTexelsAsStoredAlphaDropped) {
  const test::ScratchFolder scratch;
  const fs::path folder = scratch.path() / "rgba";
  writeSosDataset(folder, test::syntheticDataset(16, 8));
  // top_left.png rewritten as RGBA with every code 0…255 in turn and a varying alpha that must not matter.
  std::vector<std::uint8_t> rgba(16 * 8 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i * 37) % 256);
  {
    OIIO::ImageSpec spec(16, 8, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);  // stored as given, not un-premultiplied on the way
    const std::string path = (folder / "top_left.png").string();
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, rgba.data()) && out->close());
  }
  const SosTexels texels = readSosTexels(folder);
  const std::vector<std::uint8_t>& codes = texels.panoramas[0].color.codes;
  ASSERT_EQ(codes.size(), 16u * 8 * 3);
  for (size_t i = 0; i < 16 * 8; ++i)
    for (size_t c = 0; c < 3; ++c) ASSERT_EQ(codes[i * 3 + c], rgba[i * 4 + c]) << "pixel " << i;
  expectSameTexels(texels, toSosTexels(readSosDataset(folder)), "RGBA PNG");
}

TEST(SosTexels, EncodingLinearColourIsTheNearestCodeAndDecodingIsExact) {
  ColorImage linear(256, 1);
  for (int code = 0; code < 256; ++code) linear.rgb[static_cast<size_t>(code) * 3] = srgb8ToLinear(static_cast<std::uint8_t>(code));
  linear.rgb[1] = -0.5f;
  linear.rgb[2] = 7.0f;
  const SrgbImage codes = encodeSrgb8(linear);
  for (int code = 0; code < 256; ++code) EXPECT_EQ(codes.codes[static_cast<size_t>(code) * 3], code);
  EXPECT_EQ(codes.codes[1], 0);
  EXPECT_EQ(codes.codes[2], 255);
  const ColorImage back = decodeSrgb8(codes);
  EXPECT_EQ(encodeSrgb8(back).codes, codes.codes);
  EXPECT_EQ(back.rgb[3 * 188], srgb8ToLinear(188));
}

}  // namespace
}  // namespace sosvr
