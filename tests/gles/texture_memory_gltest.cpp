// What GpuSosDataset::memoryBytes() reports (render's header and bench print it as the SOS's GPU memory, the README
// quotes it) against what the driver really holds. Mesa's software drivers keep a texture's storage in the process's
// own memory, so the resident growth of uploading one is its size, measured apart from the byte counts memoryBytes()
// adds up.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include <gtest/gtest.h>
#include "gl_test_context.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/gles/capabilities.hpp"
#include "sosvr/gles/gl.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {
namespace {

constexpr int kWidth = 4096, kHeight = 2048;  // bench's SOS: large enough that each allocation is its own mapping

double residentBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  long pages = 0, resident = 0;
  const int read = f ? std::fscanf(f, "%ld %ld", &pages, &resident) : 0;
  if (f) std::fclose(f);
  return read == 2 ? static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) : -1.0;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

bool texturesLiveInProcessMemory() {
  const std::string renderer = probeCapabilities().renderer;
  return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
}

// The resident bytes per texel the driver takes for one kWidth × kHeight texture of `internalFormat`, uploaded (the
// source bytes are allocated and touched before the measurement starts).
double measuredBytesPerTexel(GLenum internalFormat, GLenum format, GLenum type, int sourceBytesPerTexel) {
  const std::vector<unsigned char> source(static_cast<size_t>(kWidth) * kHeight * sourceBytesPerTexel, 0x3c);
  const double before = residentBytes();
  Texture2D texture;
  texture.allocate(internalFormat, kWidth, kHeight).setImage(0, format, type, source.data());
  glFinish();
  // Under AddressSanitizer every byte the driver allocates also costs an eighth of a byte of shadow memory (measured:
  // 4.51, 2.25 and 4.50 bytes per texel there, 9/8 of the plain build's), taken out here so the sanitizer stage checks
  // the same storage.
  const double shadow = kAddressSanitizer ? 9.0 / 8.0 : 1.0;
  return (residentBytes() - before) / shadow / (static_cast<double>(kWidth) * kHeight);
}

TEST(TextureMemory, TheDatasetsReportedBytesAreWhatTheDriverHolds) {
  if (!texturesLiveInProcessMemory()) GTEST_SKIP() << "textures are in GPU memory on " << probeCapabilities().renderer;
  // Each format as GpuSosDataset uploads it: sRGB8 colour, 16-bit inverse depth codes, float depth. Measured on
  // llvmpipe and softpipe (Mesa 22.3): 4.01, 2.00 and 4.00 bytes (sRGB8 is stored as RGBX).
  const double srgb8 = measuredBytesPerTexel(GL_SRGB8, GL_RGB, GL_UNSIGNED_BYTE, 3);
  const double r16ui = measuredBytesPerTexel(GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT, 2);
  const double r32f = measuredBytesPerTexel(GL_R32F, GL_RED, GL_FLOAT, 4);
  std::printf("bytes per texel held by the driver: SRGB8 %.3f, R16UI %.3f, R32F %.3f\n", srgb8, r16ui, r32f);
  EXPECT_NO_GL_ERROR();

  SosTexels texels;
  for (PanoramaTexels& p : texels.panoramas) {
    p.color = SrgbImage{kWidth, kHeight, std::vector<std::uint8_t>(static_cast<size_t>(kWidth) * kHeight * 3, 0x80)};
    p.depth = DepthImage(kWidth, kHeight);
    std::fill(p.depth.values.begin(), p.depth.values.end(), 2.0f);
  }
  const double texelsPerSet = 4.0 * kWidth * kHeight;
  // 2% covers the driver's per-texture bookkeeping and the pages the measurement's own allocations touch.
  {
    const GpuSosDataset inverse(texels);
    const double held = texelsPerSet * (srgb8 + r16ui);
    EXPECT_NEAR(static_cast<double>(inverse.memoryBytes()), held, 0.02 * held);
    // The README's figure for bench's 4096×2048 SOS: 192 MiB of textures.
    EXPECT_NEAR(held / 1048576.0, 192.0, 0.02 * 192.0);
  }
  {
    const GpuSosDataset floatDepth(texels, GpuDepthFormat::Float);
    const double held = texelsPerSet * (srgb8 + r32f);
    EXPECT_NEAR(static_cast<double>(floatDepth.memoryBytes()), held, 0.02 * held);
  }
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr::gles
