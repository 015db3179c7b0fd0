#include "sosvr/core/data/depth_encoding.hpp"

#include <cmath>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

void DepthEncoding::validate() const {
  if (type != DepthEncodingType::InverseU16) return;
  if (!std::isfinite(near) || !(near > 0.0)) throw Error("inverse_u16 depth: near must be a finite distance > 0");
  if (std::isnan(far) || !(far > near)) throw Error("inverse_u16 depth: far must be greater than near (or inf)");
}

std::string_view depthEncodingName(DepthEncodingType type) {
  return type == DepthEncodingType::Distance ? "distance" : "inverse_u16";
}

DepthEncodingType parseDepthEncodingType(std::string_view name) {
  if (name == "distance") return DepthEncodingType::Distance;
  if (name == "inverse_u16") return DepthEncodingType::InverseU16;
  throw Error("unknown depth encoding '" + std::string(name) + "' (expected distance or inverse_u16)");
}

float decodeInverseU16(std::uint16_t code, const DepthEncoding& e) {
  const double inverseFar = std::isinf(e.far) ? 0.0 : 1.0 / e.far;
  const double inverse = code / 65535.0 * (1.0 / e.near - inverseFar) + inverseFar;
  return inverse == 0.0 ? INFINITY : static_cast<float>(1.0 / inverse);
}

namespace {

// The code of a distance, given 1/far and 1/near − 1/far.
std::uint16_t inverseCode(float distance, double inverseFar, double range) {
  const double inverse = std::isinf(distance) ? 0.0 : 1.0 / distance;
  const double v = std::round((inverse - inverseFar) / range * 65535.0);
  if (!(v > 0.0)) return 0;
  return v >= 65535.0 ? 65535 : static_cast<std::uint16_t>(v);
}

}  // namespace

std::uint16_t encodeInverseU16(float distance, const DepthEncoding& e) {
  const double inverseFar = std::isinf(e.far) ? 0.0 : 1.0 / e.far;
  return inverseCode(distance, inverseFar, 1.0 / e.near - inverseFar);
}

void encodeInverseU16(std::span<const float> distances, const DepthEncoding& e, std::span<std::uint16_t> codes) {
  if (codes.size() != distances.size()) throw Error("encodeInverseU16: " + std::to_string(distances.size()) + " distances, " +
                                                    std::to_string(codes.size()) + " codes");
  const double inverseFar = std::isinf(e.far) ? 0.0 : 1.0 / e.far;
  const double range = 1.0 / e.near - inverseFar;
  for (size_t i = 0; i < distances.size(); ++i) codes[i] = inverseCode(distances[i], inverseFar, range);
}

}  // namespace sosvr
