#include "data/exr_header_check.hpp"

#include <algorithm>
#include <cstdint>
#include <map>

#include "data/image_limits.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

// A typed attribute must fill exactly its stated size (see the header).
void checkExrAttributeSize(std::span<const std::byte> value, const std::string& attribute, const std::string& type,
                           const std::string& name) {
  static const std::map<std::string, size_t> kFixed = {
      {"box2i", 16},  {"box2f", 16},      {"v2i", 8},       {"v2f", 8},         {"v2d", 16},        {"v3i", 12},
      {"v3f", 12},    {"v3d", 24},        {"m33f", 36},     {"m33d", 72},       {"m44f", 64},       {"m44d", 128},
      {"int", 4},     {"float", 4},       {"double", 8},    {"rational", 8},    {"timecode", 8},    {"keycode", 28},
      {"chromaticities", 32}, {"tiledesc", 9}, {"compression", 1}, {"lineOrder", 1}, {"envmap", 1}, {"deepImageState", 1}};
  size_t expected = value.size();
  if (const auto it = kFixed.find(type); it != kFixed.end()) {
    expected = it->second;
  } else if (type == "chlist") {  // per channel: name\0, then pixel type, pLinear, 3 reserved, x and y sampling (16)
    size_t at = 0;
    while (at < value.size() && value[at] != std::byte{0}) {
      while (at < value.size() && value[at] != std::byte{0}) ++at;
      at += 1 + 16;
    }
    expected = at + 1;  // the empty name that ends the list
  } else if (type == "preview" && value.size() >= 8) {  // width, height, then RGBA8 pixels
    auto u32 = [&](size_t at) {
      std::uint32_t v = 0;
      for (int k = 3; k >= 0; --k) v = v << 8 | static_cast<std::uint32_t>(value[at + static_cast<size_t>(k)]);
      return static_cast<unsigned long long>(v);
    };
    expected = static_cast<size_t>(std::min<unsigned long long>(8 + 4 * u32(0) * u32(4), ~0ull >> 1));
  }
  if (expected != value.size())
    throw Error(name + ": not a readable image (the EXR header attribute '" + attribute + "' of type " + type + " holds " +
                std::to_string(expected) + (expected == 1 ? " byte" : " bytes") + " but claims " + std::to_string(value.size()) + ")");
}

}  // namespace

void checkExrHeader(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits) {
  constexpr std::uint32_t kMagic = 20000630, kMultiPart = 0x1000;
  auto u32 = [&](size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = v << 8 | static_cast<std::uint32_t>(bytes[at + static_cast<size_t>(k)]);
    return v;
  };
  auto i32 = [&](size_t at) { return static_cast<long long>(static_cast<std::int32_t>(u32(at))); };
  if (bytes.size() < 8 || u32(0) != kMagic) return;  // not EXR: OpenEXR will say so
  const bool multiPart = u32(4) & kMultiPart;
  size_t at = 8;
  auto readString = [&](std::string& out) -> bool {  // a NUL-terminated string within the file
    const size_t start = at;
    while (at < bytes.size() && bytes[at] != std::byte{0}) ++at;
    if (at >= bytes.size()) return false;
    out.assign(reinterpret_cast<const char*>(bytes.data()) + start, at - start);
    ++at;
    return true;
  };
  std::string attribute, type;
  for (;;) {
    if (at >= bytes.size()) return;  // cut short: OpenEXR reports it
    if (bytes[at] == std::byte{0}) {  // the end of one header
      ++at;
      if (!multiPart || (at < bytes.size() && bytes[at] == std::byte{0})) return;
      continue;
    }
    if (!readString(attribute) || !readString(type) || at + 4 > bytes.size()) return;
    const std::uint32_t size = u32(at);
    at += 4;
    if (size > bytes.size() - at)
      throw Error(name + ": not a readable image (an EXR header attribute claims " + std::to_string(size) +
                  " bytes; the file has " + std::to_string(bytes.size() - at) + " left)");
    checkExrAttributeSize(bytes.subspan(at, size), attribute, type, name);
    if (attribute == "dataWindow" && type == "box2i" && size == 16) {
      const long long width = i32(at + 8) - i32(at) + 1, height = i32(at + 12) - i32(at + 4) + 1;
      if (width <= 0 || height <= 0) throw Error(name + ": invalid image dimensions");
      if (exceeds(width, height, limits)) throw Error(tooLarge(name, width, height, limits));
    }
    at += size;
  }
}

}  // namespace sosvr
