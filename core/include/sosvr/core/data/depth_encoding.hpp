#pragma once
// How depth panoramas are stored (DESIGN.md "Files"): `distance` = float meters along the ray (+∞ allowed), or
// `inverse_u16` = 16-bit codes v with 1/d = v/65535·(1/near − 1/far) + 1/far, far possibly ∞ (v = 0 is then infinity).
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>

namespace sosvr {

enum class DepthEncodingType { Distance, InverseU16 };

/// The depth encoding of a dataset.
struct DepthEncoding {
  DepthEncodingType type = DepthEncodingType::Distance;
  double near = 0.1;    ///< inverse_u16: the distance that code 65535 means
  double far = std::numeric_limits<double>::infinity();  ///< inverse_u16: the distance of code 0; +∞ allowed

  static DepthEncoding distance() { return {}; }
  static DepthEncoding inverseU16(double near, double far) { return {DepthEncodingType::InverseU16, near, far}; }
  /// Throws sosvr::Error unless 0 < near < far (far may be +∞).
  void validate() const;
};

std::string_view depthEncodingName(DepthEncodingType type);
/// "distance" or "inverse_u16"; throws sosvr::Error otherwise.
DepthEncodingType parseDepthEncodingType(std::string_view name);

/// The distance a 16-bit code stands for (exactly +∞ for v = 0 with far = ∞).
float decodeInverseU16(std::uint16_t code, const DepthEncoding& encoding);
/// The nearest code to a distance; distances nearer than `near` clamp to 65535, beyond `far` to 0.
std::uint16_t encodeInverseU16(float distance, const DepthEncoding& encoding);
/// encodeInverseU16 of each distance into `codes` (as many): the same codes, the encoding's constants worked out once.
void encodeInverseU16(std::span<const float> distances, const DepthEncoding& encoding, std::span<std::uint16_t> codes);

}  // namespace sosvr
