#pragma once
// Little- and big-endian field readers for report parsers; callers check the span size first.
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>

namespace sosvr::hmd::bytes {

inline uint16_t le16(std::span<const uint8_t> b, size_t at) { return static_cast<uint16_t>(b[at] | (b[at + 1] << 8)); }
inline int16_t le16s(std::span<const uint8_t> b, size_t at) { return static_cast<int16_t>(le16(b, at)); }
inline uint32_t le32(std::span<const uint8_t> b, size_t at) {
  return static_cast<uint32_t>(b[at]) | (static_cast<uint32_t>(b[at + 1]) << 8) | (static_cast<uint32_t>(b[at + 2]) << 16) |
         (static_cast<uint32_t>(b[at + 3]) << 24);
}
inline uint64_t le64(std::span<const uint8_t> b, size_t at) {
  return static_cast<uint64_t>(le32(b, at)) | (static_cast<uint64_t>(le32(b, at + 4)) << 32);
}
inline float leFloat(std::span<const uint8_t> b, size_t at) { return std::bit_cast<float>(le32(b, at)); }

inline void putLe16(uint8_t* out, uint16_t v) {
  out[0] = static_cast<uint8_t>(v);
  out[1] = static_cast<uint8_t>(v >> 8);
}
inline void putLe32(uint8_t* out, uint32_t v) {
  putLe16(out, static_cast<uint16_t>(v));
  putLe16(out + 2, static_cast<uint16_t>(v >> 16));
}
inline void putLe64(uint8_t* out, uint64_t v) {
  putLe32(out, static_cast<uint32_t>(v));
  putLe32(out + 4, static_cast<uint32_t>(v >> 32));
}
inline void putLeFloat(uint8_t* out, float v) { putLe32(out, std::bit_cast<uint32_t>(v)); }

}  // namespace sosvr::hmd::bytes
