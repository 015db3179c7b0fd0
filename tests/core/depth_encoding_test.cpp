// inverse_u16: every code decodes to a distance that encodes back to the same code; infinity is exact.
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "sosvr/core/data/depth_encoding.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {
namespace {

TEST(DepthEncoding, EveryCodeRoundTripsWithFarAtInfinity) {
  const DepthEncoding e = DepthEncoding::inverseU16(0.25, INFINITY);
  EXPECT_TRUE(std::isinf(decodeInverseU16(0, e)));  // v = 0 is infinity, exactly
  EXPECT_FLOAT_EQ(decodeInverseU16(65535, e), 0.25f);
  for (int v = 0; v < 65536; ++v) EXPECT_EQ(encodeInverseU16(decodeInverseU16(static_cast<std::uint16_t>(v), e), e), v);
  EXPECT_EQ(encodeInverseU16(INFINITY, e), 0);
}

TEST(DepthEncoding, EveryCodeRoundTripsWithFiniteFar) {
  const DepthEncoding e = DepthEncoding::inverseU16(0.1, 100.0);
  EXPECT_NEAR(decodeInverseU16(0, e), 100.0f, 1e-4);
  for (int v = 0; v < 65536; ++v) EXPECT_EQ(encodeInverseU16(decodeInverseU16(static_cast<std::uint16_t>(v), e), e), v);
  // Out of range distances clamp to the extreme codes rather than wrapping.
  EXPECT_EQ(encodeInverseU16(0.01f, e), 65535);
  EXPECT_EQ(encodeInverseU16(1000.0f, e), 0);
}

TEST(DepthEncoding, FormulaMatchesDesign) {
  // 1/d = v/65535 · (1/near − 1/far) + 1/far
  const DepthEncoding e = DepthEncoding::inverseU16(0.5, 10.0);
  const double expected = 1.0 / (30000.0 / 65535.0 * (2.0 - 0.1) + 0.1);
  EXPECT_NEAR(decodeInverseU16(30000, e), expected, 1e-5);
}

// The batch encoder gives the scalar encoder's code for every distance, between codes, at them, past both ends.
TEST(DepthEncoding, EncodingManyDistancesGivesEachOnesCode) {
  for (const DepthEncoding& e : {DepthEncoding::inverseU16(0.25, INFINITY), DepthEncoding::inverseU16(0.5, 80.0)}) {
    std::vector<float> distances = {INFINITY, 0.0f, 0.01f, 1e9f, static_cast<float>(e.near), static_cast<float>(e.far)};
    for (int v = 0; v < 65536; ++v) {
      const float d = decodeInverseU16(static_cast<std::uint16_t>(v), e);
      distances.push_back(d);
      distances.push_back(std::nextafter(d, 0.0f));
      distances.push_back(d * 1.0000305f);  // about half a code step on
    }
    std::vector<std::uint16_t> codes(distances.size());
    encodeInverseU16(distances, e, codes);
    for (size_t i = 0; i < distances.size(); ++i) ASSERT_EQ(codes[i], encodeInverseU16(distances[i], e)) << distances[i];
    std::vector<std::uint16_t> fewer(3);
    EXPECT_THROW(encodeInverseU16(distances, e, fewer), Error);
  }
}

TEST(DepthEncoding, RejectsBadRanges) {
  EXPECT_THROW(DepthEncoding::inverseU16(0.0, 10.0).validate(), Error);
  EXPECT_THROW(DepthEncoding::inverseU16(5.0, 1.0).validate(), Error);
  EXPECT_THROW(DepthEncoding::inverseU16(NAN, 1.0).validate(), Error);
  EXPECT_NO_THROW(DepthEncoding::inverseU16(0.1, INFINITY).validate());
  EXPECT_THROW(parseDepthEncodingType("log"), Error);
}

}  // namespace
}  // namespace sosvr
