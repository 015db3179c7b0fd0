#pragma once
// Image files through OpenImageIO. Decoding works on bytes in memory (easy to fuzz; no file is touched), checks the
// header before allocating, and reports problems as one line naming the file.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "sosvr/core/data/file_io.hpp"
#include "sosvr/core/data/image.hpp"

namespace sosvr {

/// Largest image accepted, checked from the header before any pixel is allocated: 16384 per side (GL's usual maximum)
/// and 2^28 pixels in all.
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 1LL << 28;
/// The limits a decode checks from the header. The defaults are the product's; a fuzzer passes smaller ones, so
/// that its executions explore the parsers instead of allocating gigabytes for headers that claim them.
struct ImageLimits {
  int maxSide = kMaxImageSide;
  long long maxPixels = kMaxImagePixels;
};

/// Most channels a layered file (a Blender multilayer EXR, say) may have for decodeImageChannels.
inline constexpr size_t kMaxImageChannels = 64;

/// A decoded image: samples in file order, `channels` per pixel, plus what the file stored.
struct DecodedImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  bool storedAsFloat = false;  ///< half/float/double samples (linear); otherwise integer codes (sRGB for colour)
  int bitsPerSample = 0;
  std::vector<float> samples;  ///< integer formats normalized to [0, 1]; empty when `codes` holds the samples
  std::vector<std::uint8_t> codes;  ///< an 8-bit file's codes as stored, when decoded with EightBitSamples::AsCodes
};

/// What a decode makes of a file of 8-bit samples: floats in [0, 1] like any other, or its codes as stored (a
/// quarter of the memory, and what an sRGB texture takes as it is).
enum class EightBitSamples { AsFloats, AsCodes };

/// Throws sosvr::Error("<path>: cannot write this format …") unless the extension is one an image can be written as.
void requireImageFormat(const std::filesystem::path& path);

/// Decodes an image held in memory; `name` (a file name) picks the format and appears in every message.
/// Throws sosvr::Error for an unknown format, a bad or truncated file, or an oversized header.
DecodedImage decodeImage(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits = {},
                         EightBitSamples eightBit = EightBitSamples::AsFloats);

/// Reads and decodes several files on parallel threads (one stderr capture around them all, so that decoding is not
/// serialized): results in `paths` order. A failure throws decodeImage's message for the first failing file in that
/// order, with the library's own last line only when that file alone failed (it cannot be told whose it was otherwise).
std::vector<DecodedImage> decodeImageFiles(const std::vector<std::filesystem::path>& paths, const ImageLimits& limits = {},
                                           EightBitSamples eightBit = EightBitSamples::AsFloats);

/// The channel names of an image in memory (its header only), e.g. "ViewLayer.Combined.R" in a multilayer EXR.
std::vector<std::string> readImageChannelNames(std::span<const std::byte> bytes, const std::string& name);

/// Decodes the named channels, in the order given, from an image with any number of channels (up to
/// kMaxImageChannels). Throws sosvr::Error naming the file and the first channel it lacks.
DecodedImage decodeImageChannels(std::span<const std::byte> bytes, const std::string& name,
                                 const std::vector<std::string>& channels, const ImageLimits& limits = {});

/// Throws sosvr::Error("<name>: colour needs 3 or 4 channels …") unless the image has 3 or 4.
void requireColorChannels(const DecodedImage& image, const std::string& name);

/// Colour from a decoded image with 3 or 4 channels (alpha ignored): integer formats are sRGB-decoded to linear,
/// float formats are taken as linear already.
ColorImage toColorImage(const DecodedImage& image, const std::string& name);

/// Writes linear colour: 8-bit sRGB for PNG/JPEG/TIFF, 32-bit float linear for EXR. Throws sosvr::Error on failure.
void writeColorImage(const std::filesystem::path& path, const ColorImage& image);

/// Writes one float channel (EXR or TIFF), infinities preserved. Throws sosvr::Error on failure.
void writeFloatImage(const std::filesystem::path& path, const DepthImage& image);

/// Writes one 16-bit channel (PNG). Throws sosvr::Error on failure.
void writeU16Image(const std::filesystem::path& path, int width, int height, const std::vector<std::uint16_t>& values);

}  // namespace sosvr
