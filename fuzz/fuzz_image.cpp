// Images read from memory, as a dataset's panoramas and ground truth are: the first byte picks the format (the name
// OpenImageIO sees), the rest is the file. Decoding checks the header before allocating; colour conversion, the
// decode to 8-bit codes and the channel reader (Blender's multilayer EXR) follow.
#include <string>

#include "fuzz_target.hpp"
#include "sosvr/core/data/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kNames[] = {"f.png", "f.exr", "f.tif", "f.jpg"};
  const std::string name = kNames[data[0] % 4];
  const auto bytes = sosvr::fuzz::asBytes(data + 1, size - 1);
  // Headers claiming up to the product's 2^28 pixels would make most executions allocate and fill gigabytes; the
  // limit check itself is tested in tests/core/image_hardening_test.cpp.
  const sosvr::ImageLimits limits{512, 1 << 14};
  sosvr::fuzz::expectOnlyErrors([&] {
    const sosvr::DecodedImage image = sosvr::decodeImage(bytes, name, limits);
    if (image.channels >= 3) sosvr::toColorImage(image, name);
  });
  // As a dataset read for upload decodes it: an 8-bit file's codes as stored.
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::decodeImage(bytes, name, limits, sosvr::EightBitSamples::AsCodes); });
  sosvr::fuzz::expectOnlyErrors([&] { sosvr::decodeImageChannels(bytes, name, {"ViewLayer.Depth.Z"}, limits); });
  return 0;
}
