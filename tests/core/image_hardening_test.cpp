// Hostile image files, as a dataset or a Blender import meets them: each is refused with its exact one-line message,
// naming the file, before any pixel buffer the header asks for is allocated. Messages that come from a library
// (libpng prints its own line on stderr) are folded into that one line.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;

std::string decodeError(const std::vector<std::byte>& bytes, const std::string& name) {
  try {
    decodeImage(bytes, name);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// A small image of each format, as bytes.
std::vector<std::byte> encoded(const std::string& extension, bool depth = false) {
  test::ScratchFolder scratch;
  const fs::path path = scratch.path() / ("image" + extension);
  if (depth) {
    DepthImage d(64, 32);
    for (size_t i = 0; i < d.values.size(); ++i) d.values[i] = 1.0f + static_cast<float>(i % 97) * 0.01f;
    writeFloatImage(path, d);
  } else {
    ColorImage c(64, 32);
    for (size_t i = 0; i < c.rgb.size(); ++i) c.rgb[i] = static_cast<float>((i * 2654435761u) % 251) / 251.0f;  // incompressible
    writeColorImage(path, c);
  }
  return readFileBytes(path);
}

std::vector<std::byte> truncated(std::vector<std::byte> bytes, double keep) {
  bytes.resize(static_cast<size_t>(static_cast<double>(bytes.size()) * keep));
  return bytes;
}

void putBigEndian32(std::vector<std::byte>& b, size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<std::byte>(v >> (24 - 8 * k));
}

void putLittleEndian32(std::vector<std::byte>& b, size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<std::byte>(v >> (8 * k));
}

std::uint32_t crc32(const std::byte* data, size_t n) {  // PNG's CRC (ISO 3309), so the patched header is well-formed
  std::uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= static_cast<std::uint32_t>(data[i]);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

size_t find(const std::vector<std::byte>& b, const std::string& text) {
  for (size_t i = 0; i + text.size() <= b.size(); ++i)
    if (std::memcmp(b.data() + i, text.data(), text.size()) == 0) return i;
  ADD_FAILURE() << "'" << text << "' not in the file";
  return 0;
}

TEST(HostileImages, TruncatedPng) {
  EXPECT_EQ(decodeError(truncated(encoded(".png"), 0.5), "top_left.png"),
            "top_left.png: truncated or corrupt image data (PNG library error) - libpng error: IDAT: Read error: hit end of file");
}

TEST(HostileImages, TruncatedExr) {
  EXPECT_EQ(decodeError(truncated(encoded(".exr", true), 0.5), "top_left_depth.exr"),
            "top_left_depth.exr: truncated or corrupt image data (Failed OpenEXR read: Error reading pixel data from image file "
            "\"top_left_depth.exr\". Unexpected end of file.)");
}

TEST(HostileImages, TruncatedTiff) {  // OpenImageIO writes the directory after the pixels: cut, the header is gone
  EXPECT_EQ(decodeError(truncated(encoded(".tif"), 0.5), "top_left.tif"),
            "top_left.tif: not a readable image (Could not open file: Failed to read directory at offset 690)");
}

TEST(HostileImages, TruncatedInTheHeader) {
  EXPECT_EQ(decodeError(truncated(encoded(".png"), 0.002), "a.png"), "a.png: not a readable image (Not a PNG file)");
  EXPECT_EQ(decodeError(truncated(encoded(".exr", true), 0.02), "a.exr"),
            "a.exr: not a readable image (OpenEXR exception: Cannot read image file \"a.exr\". Unexpected end of file.)");
}

// 100000 × 100000 pixels would be 40 GB as RGBA float: refused from the header, so the test's memory stays small.
TEST(HostileImages, PngHeaderClaimingTenGigapixels) {
  std::vector<std::byte> png = encoded(".png");
  const size_t ihdr = find(png, "IHDR");
  putBigEndian32(png, ihdr + 4, 100000);
  putBigEndian32(png, ihdr + 8, 100000);
  putBigEndian32(png, ihdr + 4 + 13, crc32(png.data() + ihdr, 4 + 13));
  EXPECT_EQ(decodeError(png, "huge.png"), "huge.png: image of 100000x100000 pixels exceeds the limit of 16384 per side and 268435456 in all");
}

// Refused from our own walk of the header: OpenEXR would size its tables from the data window first.
TEST(HostileImages, ExrHeaderClaimingTenGigapixels) {
  std::vector<std::byte> exr = encoded(".exr", true);
  for (const char* window : {"dataWindow", "displayWindow"}) {
    const size_t at = find(exr, window) + std::strlen(window) + 1 + std::strlen("box2i") + 1 + 4;  // name, type, size
    putLittleEndian32(exr, at + 8, 99999);   // xMax
    putLittleEndian32(exr, at + 12, 99999);  // yMax
  }
  const std::string message = decodeError(exr, "huge.exr");
  EXPECT_EQ(message, "huge.exr: image of 100000x100000 pixels exceeds the limit of 16384 per side and 268435456 in all");
}

TEST(HostileImages, TiffHeaderClaimingTenGigapixels) {
  std::vector<std::byte> tif = encoded(".tif");
  ASSERT_EQ(static_cast<char>(tif[0]), 'I');  // little-endian TIFF as OpenImageIO writes it here
  const std::uint32_t ifd = static_cast<std::uint32_t>(tif[4]) | static_cast<std::uint32_t>(tif[5]) << 8 |
                            static_cast<std::uint32_t>(tif[6]) << 16 | static_cast<std::uint32_t>(tif[7]) << 24;
  const unsigned entries = static_cast<unsigned>(tif[ifd]) | static_cast<unsigned>(tif[ifd + 1]) << 8;
  int patched = 0;
  for (unsigned e = 0; e < entries; ++e) {
    const size_t at = ifd + 2 + 12 * e;
    const unsigned tag = static_cast<unsigned>(tif[at]) | static_cast<unsigned>(tif[at + 1]) << 8;
    if (tag != 256 && tag != 257) continue;  // ImageWidth, ImageLength
    tif[at + 2] = std::byte{4}, tif[at + 3] = std::byte{0};  // type LONG
    putLittleEndian32(tif, at + 8, 100000);
    ++patched;
  }
  ASSERT_EQ(patched, 2);
  const std::string message = decodeError(tif, "huge.tif");
  EXPECT_EQ(message, "huge.tif: image of 100000x100000 pixels exceeds the limit of 16384 per side and 268435456 in all");
}

// OpenEXR would allocate an attribute at whatever size the header claims before reading it.
TEST(HostileImages, ExrAttributeClaimingMoreBytesThanTheFileHas) {
  std::vector<std::byte> exr = encoded(".exr", true);
  const size_t at = find(exr, "compression") + std::strlen("compression") + 1 + std::strlen("compression") + 1;
  putLittleEndian32(exr, at, 2000000000);
  EXPECT_EQ(decodeError(exr, "bomb.exr"),
            "bomb.exr: not a readable image (an EXR header attribute claims 2000000000 bytes; the file has " +
                std::to_string(exr.size() - at - 4) + " left)");
}

// A channel list that ends before its stated size: OpenEXR would read on from there and take a channel's bytes
// for the next attribute's size (what fuzz_image found: 335 bytes asking for 1.7 GB).
TEST(HostileImages, ExrAttributeWhoseContentDisagreesWithItsSize) {
  std::vector<std::byte> exr = encoded(".exr", true);
  const size_t at = find(exr, "chlist") + std::strlen("chlist") + 1;
  const std::uint32_t size = static_cast<std::uint32_t>(exr[at]) | static_cast<std::uint32_t>(exr[at + 1]) << 8;
  putLittleEndian32(exr, at, size + 8);
  EXPECT_EQ(decodeError(exr, "skewed.exr"),
            "skewed.exr: not a readable image (the EXR header attribute 'channels' of type chlist holds " + std::to_string(size) +
                " bytes but claims " + std::to_string(size + 8) + ")");
  std::vector<std::byte> fixed = encoded(".exr", true);
  const size_t c = find(fixed, "compression") + 2 * std::strlen("compression") + 2;
  putLittleEndian32(fixed, c, 4);
  EXPECT_EQ(decodeError(fixed, "c.exr"),
            "c.exr: not a readable image (the EXR header attribute 'compression' of type compression holds 1 byte but claims 4)");
}

// A line offset pointing before the file: OpenImageIO 2.4's memory reader read from before its buffer (fuzz_image,
// a heap overflow under ASan). Our reader returns nothing there, and the decode fails with a line.
TEST(HostileImages, ExrLineOffsetBeforeTheFile) {
  std::vector<std::byte> exr = encoded(".exr", true);
  size_t at = 8;  // magic and version, then attributes (name\0 type\0 size value) to an empty name
  while (exr[at] != std::byte{0}) {
    while (exr[at] != std::byte{0}) ++at;
    ++at;
    while (exr[at] != std::byte{0}) ++at;
    ++at;
    const std::uint32_t size = static_cast<std::uint32_t>(exr[at]) | static_cast<std::uint32_t>(exr[at + 1]) << 8 |
                               static_cast<std::uint32_t>(exr[at + 2]) << 16 | static_cast<std::uint32_t>(exr[at + 3]) << 24;
    at += 4 + size;
  }
  ++at;  // the offset table follows: the first chunk's offset becomes -2
  putLittleEndian32(exr, at, 0xFFFFFFFEu);
  putLittleEndian32(exr, at + 4, 0xFFFFFFFFu);
  const std::string message = decodeError(exr, "negative.exr");
  EXPECT_EQ(message.rfind("negative.exr: ", 0), 0u) << message;
}

// OpenImageIO reads a tiled image through a one-tile buffer sized from the header: tiles past the limits are refused
// before it allocates (fuzz_image: a 192-byte TIFF asking for 2.75 GB).
// A 16 × 16 RGB TIFF in tiles of `tile` × `tile` pixels, as bytes.
std::vector<std::byte> tiledTiff(int tile) {
  const test::ScratchFolder scratch;
  const std::string path = (scratch.path() / "tiled.tif").string();
  {
    OIIO::ImageSpec spec(16, 16, 3, OIIO::TypeDesc::UINT8);
    spec.tile_width = spec.tile_height = tile;
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out && out->open(path, spec));
    std::vector<unsigned char> pixels(16 * 16 * 3, 128);
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    out->close();
  }
  return readFileBytes(path);
}

TEST(HostileImages, TiledTiffWithTilesBeyondTheLimits) {
  const std::vector<std::byte> tiff = tiledTiff(512);
  try {
    decodeImage(tiff, "tiled.tif", ImageLimits{64, 4096});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "tiled.tif: tiles of 512x512 pixels exceed the limit of 64 per side and 4096 in all");
  }
  EXPECT_EQ(decodeImage(tiff, "tiled.tif").width, 16);  // within the default limits it reads
}

// A tile length of 0xffffffff reaches OpenImageIO as -1, and its tile loop then stepped for minutes (fuzz_image).
TEST(HostileImages, TiledTiffWithANegativeTileLength) {
  std::vector<std::byte> tiff = tiledTiff(16);
  auto u16 = [&](size_t at) { return static_cast<unsigned>(tiff[at]) | static_cast<unsigned>(tiff[at + 1]) << 8; };
  ASSERT_EQ(u16(0), 0x4949u) << "OpenImageIO writes little-endian TIFF";
  const size_t directory = static_cast<size_t>(u16(4) | u16(6) << 16);
  bool patched = false;
  for (size_t entry = directory + 2; entry + 12 <= directory + 2 + 12 * u16(directory); entry += 12) {
    if (u16(entry) != 323) continue;  // TileLength
    // An entry is tag, type, count, value: libtiff wrote the length as a SHORT; as a LONG it can hold 0xffffffff.
    tiff[entry + 2] = std::byte{4}, tiff[entry + 3] = std::byte{0};
    putLittleEndian32(tiff, entry + 4, 1);
    putLittleEndian32(tiff, entry + 8, 0xffffffffu);
    patched = true;
  }
  ASSERT_TRUE(patched) << "no TileLength tag";
  EXPECT_EQ(decodeError(tiff, "tiled.tif"), "tiled.tif: invalid tile dimensions (16x-1x1)");
}

TEST(HostileImages, EmptyAndUnknown) {
  EXPECT_EQ(decodeError({}, "empty.png"), "empty.png: empty file");
  const std::string text = "GIF89a is not something we read";
  std::vector<std::byte> gif(text.size());
  std::memcpy(gif.data(), text.data(), text.size());
  EXPECT_EQ(decodeError(gif, "noise.xyz"), "noise.xyz: not a readable image (unknown image format '.xyz')");
  EXPECT_EQ(decodeError(gif, "noise"), "noise: no file extension to tell the image format");
  // Content its extension's format rejects is not handed to every other plugin (one takes seconds to refuse).
  EXPECT_EQ(decodeError(gif, "noise.png"), "noise.png: not a readable image (Not a PNG file)");
}

}  // namespace
}  // namespace sosvr
