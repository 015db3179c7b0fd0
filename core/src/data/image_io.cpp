#include "sosvr/core/data/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <memory>
#include <set>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "data/bounded_memory_reader.hpp"
#include "data/captured_stderr.hpp"
#include "sosvr/core/render/parallel_rows.hpp"
#include "data/exr_header_check.hpp"
#include "data/image_limits.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {

namespace {

std::string lastLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const size_t nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

void writeWith(const std::filesystem::path& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* data) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) throw Error(path.string() + ": cannot write this format (" + lastLine(OIIO::geterror()) + ")");
  if (!out->open(path.string(), spec)) throw Error(path.string() + ": cannot open for writing: " + lastLine(out->geterror()));
  if (!out->write_image(type, data)) throw Error(path.string() + ": write failed: " + lastLine(out->geterror()));
  if (!out->close()) throw Error(path.string() + ": write failed: " + lastLine(out->geterror()));
}

}  // namespace

namespace {

// The extensions OpenImageIO reads ("format:ext,ext;format:ext"), asked once.
const std::set<std::string>& readableExtensions() {
  static const std::set<std::string> extensions = [] {
    std::set<std::string> out;
    std::string list = OIIO::get_string_attribute("extension_list");
    size_t start = 0;
    while (start < list.size()) {
      const size_t end = std::min(list.find(';', start), list.size());
      const std::string entry = list.substr(start, end - start);
      const size_t colon = entry.find(':');
      for (size_t a = colon == std::string::npos ? 0 : colon + 1; a < entry.size();) {
        const size_t b = std::min(entry.find(',', a), entry.size());
        if (b > a) out.insert(entry.substr(a, b - a));
        a = b + 1;
      }
      start = end + 1;
    }
    return out;
  }();
  return extensions;
}

// An opened image held in memory: the reader outlives the input that reads through it.
struct OpenedImage {
  std::unique_ptr<OIIO::Filesystem::IOMemReader> reader;
  std::unique_ptr<OIIO::ImageInput> input;
};

// Opens the image and checks its header (dimensions, the size limits) before any pixel is allocated.
OpenedImage openImage(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits) {
  if (bytes.empty()) throw Error(name + ": empty file");
  checkExrHeader(bytes, name, limits);
  OpenedImage image;
  image.reader = std::make_unique<BoundedMemoryReader>(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep stored colour, not premultiplied
  // The proxy travels in the configuration: plugins then read the bytes, never the file system.
  void* proxy = image.reader.get();
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  // The plugin comes from the extension alone. Given a file name, OpenImageIO would try every other plugin on content
  // its format rejects, and one of them takes over 3 s to say no: a garbage file would stall each load.
  std::string format = std::filesystem::path(name).extension().string();
  if (format.size() < 2) throw Error(name + ": no file extension to tell the image format");
  format.erase(0, 1);
  std::transform(format.begin(), format.end(), format.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!readableExtensions().count(format)) throw Error(name + ": not a readable image (unknown image format '." + format + "')");
  image.input = OIIO::ImageInput::create(format, false, &config, image.reader.get());
  if (!image.input) {
    OIIO::geterror();  // clear it: the message below says it better
    throw Error(name + ": not a readable image (unknown image format '." + format + "')");
  }
  if (!image.input->supports("ioproxy")) throw Error(name + ": format cannot be read from memory");
  OIIO::ImageSpec opened;
  if (!image.input->open(name, opened, config)) {
    std::string why = lastLine(image.input->geterror());
    throw Error(name + ": not a readable image" + (why.empty() ? "" : " (" + why + ")"));
  }
  const OIIO::ImageSpec& spec = image.input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1 || spec.nchannels <= 0)
    throw Error(name + ": invalid image dimensions");
  if (exceeds(spec.width, spec.height, limits)) throw Error(tooLarge(name, spec.width, spec.height, limits));
  // OpenImageIO reads a tiled image through a buffer of one tile, sized from the header (fuzz_image: a 192-byte TIFF
  // with small pixels and huge tiles asked for 2.75 GB), and steps through the image a tile at a time: a tile length
  // read as negative (a TIFF's 0xffffffff) kept it stepping for minutes (fuzz_image again).
  const bool tiled = spec.tile_width != 0 || spec.tile_height != 0;
  if (tiled && (spec.tile_width <= 0 || spec.tile_height <= 0 || spec.tile_depth != 1))
    throw Error(name + ": invalid tile dimensions (" + std::to_string(spec.tile_width) + "x" + std::to_string(spec.tile_height) +
                "x" + std::to_string(spec.tile_depth) + ")");
  if (tiled && exceeds(spec.tile_width, spec.tile_height, limits))
    throw Error(name + ": tiles of " + std::to_string(spec.tile_width) + "x" + std::to_string(spec.tile_height) +
                " pixels exceed " + limitText(limits));
  return image;
}

// Reads every channel of the opened image as float, or an 8-bit image's as its codes when asked.
DecodedImage readAllChannels(OpenedImage& opened, const std::string& name, EightBitSamples eightBit = EightBitSamples::AsFloats) {
  const OIIO::ImageSpec& spec = opened.input->spec();
  DecodedImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.storedAsFloat = spec.format.is_floating_point();
  image.bitsPerSample = static_cast<int>(spec.format.size() * 8);
  const size_t pixels = static_cast<size_t>(spec.width) * spec.height;
  const auto readInto = [&](void* data) {
    if (opened.input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UNKNOWN, data)) return;
    std::string why = lastLine(opened.input->geterror());
    throw Error(name + ": truncated or corrupt image data" + (why.empty() ? "" : " (" + why + ")"));
  };
  bool allFloat = true, allBytes = true;
  for (int c = 0; c < spec.nchannels; ++c) {
    allFloat = allFloat && spec.channelformat(c) == OIIO::TypeDesc::FLOAT;
    allBytes = allBytes && spec.channelformat(c) == OIIO::TypeDesc::UINT8;
  }
  // Where the file's samples are already what is returned, they are read straight into it: no second copy of the
  // image is made (the memory of a 4096×2048 panorama is touched once instead of twice).
  if (allBytes && eightBit == EightBitSamples::AsCodes) {
    image.codes.resize(pixels * spec.nchannels);
    readInto(image.codes.data());
    opened.input->close();
    return image;
  }
  if (allFloat) {
    image.samples.resize(pixels * spec.nchannels);
    readInto(image.samples.data());
    opened.input->close();
    return image;
  }
  // Read in the file's own sample types, then convert: asked for float, OpenImageIO converts through a 64 MiB
  // scratch buffer whatever the image's size (ImageInput::read_scanlines), a cost paid on every panorama.
  const size_t pixelBytes = spec.pixel_bytes(true);
  std::vector<std::byte> native(pixels * pixelBytes);
  readInto(native.data());
  opened.input->close();
  image.samples.resize(pixels * spec.nchannels);
  const auto sourceX = static_cast<OIIO::stride_t>(pixelBytes);
  const auto targetX = static_cast<OIIO::stride_t>(sizeof(float)) * spec.nchannels;
  for (int c = 0; c < spec.nchannels; ++c) {  // per channel: an EXR may mix half and float channels
    if (!OIIO::convert_image(1, spec.width, spec.height, 1, native.data() + spec.pixel_bytes(0, c, true), spec.channelformat(c),
                             sourceX, sourceX * spec.width, OIIO::AutoStride, image.samples.data() + c, OIIO::TypeDesc::FLOAT,
                             targetX, targetX * spec.width, OIIO::AutoStride))
      throw Error(name + ": unsupported sample type " + spec.channelformat(c).c_str());
  }
  return image;
}

// The named channels of an image with any number of them, in the order asked.
DecodedImage decodeChannels(std::span<const std::byte> bytes, const std::string& name, const std::vector<std::string>& channels,
                            const ImageLimits& limits) {
  OpenedImage opened = openImage(bytes, name, limits);
  const std::vector<std::string>& present = opened.input->spec().channelnames;
  if (present.size() > kMaxImageChannels)
    throw Error(name + ": " + std::to_string(present.size()) + " channels (at most " + std::to_string(kMaxImageChannels) + " read)");
  std::vector<size_t> picked;
  for (const std::string& wanted : channels) {
    const auto it = std::find(present.begin(), present.end(), wanted);
    if (it == present.end()) throw Error(name + ": no channel '" + wanted + "'");
    picked.push_back(static_cast<size_t>(it - present.begin()));
  }
  DecodedImage all = readAllChannels(opened, name);
  DecodedImage image = {all.width, all.height, static_cast<int>(channels.size()), all.storedAsFloat, all.bitsPerSample, {}, {}};
  image.samples.assign(static_cast<size_t>(all.width) * all.height * channels.size(), 0.0f);
  const size_t n = static_cast<size_t>(all.width) * all.height;
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < picked.size(); ++c)
      image.samples[i * picked.size() + c] = all.samples[i * static_cast<size_t>(all.channels) + picked[c]];
  return image;
}

// Runs a decode with stderr captured: a library's own complaint (libpng prints "libpng error: …") joins the one-line
// error instead of appearing as a second line; on success whatever was printed is passed through.
template <class Decode>
auto withLibraryMessages(Decode decode) -> decltype(decode()) {
  CapturedStderr captured;
  try {
    return decode();
  } catch (const Error& e) {
    const std::string said = lastLine(captured.take());
    if (said.empty()) throw;
    throw Error(std::string(e.what()) + " - " + said);
  }
}

DecodedImage decodeUncaptured(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits,
                              EightBitSamples eightBit = EightBitSamples::AsFloats) {
  OpenedImage opened = openImage(bytes, name, limits);
  const int channels = opened.input->spec().nchannels;
  if (channels > 4) throw Error(name + ": " + std::to_string(channels) + " channels (at most 4 supported)");
  return readAllChannels(opened, name, eightBit);
}

}  // namespace

DecodedImage decodeImage(std::span<const std::byte> bytes, const std::string& name, const ImageLimits& limits,
                         EightBitSamples eightBit) {
  return withLibraryMessages([&] { return decodeUncaptured(bytes, name, limits, eightBit); });
}

void requireImageFormat(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".exr") return;
  if (!OIIO::ImageOutput::create(path.string()))
    throw Error(path.string() + ": cannot write this format (an image is written as .png, .exr, .tif or .jpg)");
}

std::vector<DecodedImage> decodeImageFiles(const std::vector<std::filesystem::path>& paths, const ImageLimits& limits,
                                           EightBitSamples eightBit) {
  std::vector<DecodedImage> images(paths.size());
  std::vector<std::exception_ptr> failures(paths.size());
  CapturedStderr captured;
  parallelRows(static_cast<int>(paths.size()), 0, [&](int i) {
    const auto& path = paths[static_cast<size_t>(i)];
    try {
      images[static_cast<size_t>(i)] = decodeUncaptured(readFileBytes(path), path.string(), limits, eightBit);
    } catch (...) {
      failures[static_cast<size_t>(i)] = std::current_exception();
    }
  });
  const auto failed = std::count_if(failures.begin(), failures.end(), [](const auto& f) { return static_cast<bool>(f); });
  for (const auto& failure : failures) {
    if (!failure) continue;
    try {
      std::rethrow_exception(failure);
    } catch (const Error& e) {
      const std::string said = lastLine(captured.take());
      if (failed > 1 || said.empty()) throw;
      throw Error(std::string(e.what()) + " - " + said);
    }
  }
  return images;
}

std::vector<std::string> readImageChannelNames(std::span<const std::byte> bytes, const std::string& name) {
  return withLibraryMessages([&] { return openImage(bytes, name, ImageLimits{}).input->spec().channelnames; });
}

DecodedImage decodeImageChannels(std::span<const std::byte> bytes, const std::string& name,
                                 const std::vector<std::string>& channels, const ImageLimits& limits) {
  return withLibraryMessages([&] { return decodeChannels(bytes, name, channels, limits); });
}

void requireColorChannels(const DecodedImage& image, const std::string& name) {
  if (image.channels != 3 && image.channels != 4)
    throw Error(name + ": colour needs 3 or 4 channels (RGB or RGBA), found " + std::to_string(image.channels));
}

ColorImage toColorImage(const DecodedImage& image, const std::string& name) {
  requireColorChannels(image, name);
  ColorImage out(image.width, image.height);
  const size_t n = static_cast<size_t>(image.width) * image.height;
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      const float v = image.samples[i * static_cast<size_t>(image.channels) + static_cast<size_t>(c)];
      if (!std::isfinite(v)) throw Error(name + ": non-finite colour at pixel " + std::to_string(i % image.width) + "," +
                                         std::to_string(i / image.width));
      out.rgb[i * 3 + static_cast<size_t>(c)] =
          image.storedAsFloat ? v
          : image.bitsPerSample == 8 ? srgb8ToLinear(static_cast<std::uint8_t>(std::lround(v * 255.0f)))
                                     : srgbToLinear(v);
    }
  }
  return out;
}

void writeColorImage(const std::filesystem::path& path, const ColorImage& image) {
  const std::string ext = path.extension().string();
  if (ext == ".exr") {
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
    spec.attribute("compression", "zip");
    writeWith(path, spec, OIIO::TypeDesc::FLOAT, image.rgb.data());
    return;
  }
  std::vector<std::uint8_t> codes(image.rgb.size());
  for (size_t i = 0; i < codes.size(); ++i) codes[i] = linearToSrgb8(image.rgb[i]);
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  if (ext == ".jpg" || ext == ".jpeg") spec.attribute("Compression", "jpeg:95");
  spec.attribute("oiio:ColorSpace", "sRGB");
  writeWith(path, spec, OIIO::TypeDesc::UINT8, codes.data());
}

void writeFloatImage(const std::filesystem::path& path, const DepthImage& image) {
  OIIO::ImageSpec spec(image.width, image.height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  if (path.extension() == ".exr") spec.attribute("compression", "zip");
  writeWith(path, spec, OIIO::TypeDesc::FLOAT, image.values.data());
}

void writeU16Image(const std::filesystem::path& path, int width, int height, const std::vector<std::uint16_t>& values) {
  OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::UINT16);
  writeWith(path, spec, OIIO::TypeDesc::UINT16, values.data());
}

}  // namespace sosvr
