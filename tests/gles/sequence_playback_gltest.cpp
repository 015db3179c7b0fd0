// Sequences on the GPU: Y'CbCr planes converted by the upload's shader as core converts them, uploads that never
// write the texture set being drawn, a played frame of a decoded sequence rendering as the still of that frame, and
// memory that stays flat over a thousand-frame loop.
#include <set>

#include <malloc.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__clang__)
#include <sanitizer/allocator_interface.h>
#endif

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "gles/render_fixture.hpp"
#include "scratch_folder.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/video/sequence_encoder.hpp"
#include "sosvr/core/video/video_frame_images.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/sequence_player.hpp"
#include "sosvr/gles/sequence_upload.hpp"

namespace sosvr::gles {
namespace {

namespace fs = std::filesystem;

// Frames `datasets` as an image-pattern sequence in `folder` (inverse_u16 depth, PNG), 30 fps.
void writeImageSequence(const fs::path& folder, std::vector<SosDataset> datasets) {
  fs::create_directories(folder);
  for (size_t k = 0; k < datasets.size(); ++k) {
    datasets[k].manifest.depthEncoding = DepthEncoding::inverseU16(0.3, INFINITY);
    writeSosSequenceFrame(folder, datasets[k], static_cast<std::int64_t>(k));
  }
  writeSosSequenceManifest(folder, datasets[0].manifest, SequenceInfo{FrameRate{30, 1}, static_cast<std::int64_t>(datasets.size()), 0});
}

// A colour texture's sRGB8 codes.
std::vector<std::uint8_t> textureCodes(const Texture2D& texture) {
  Framebuffer framebuffer;
  framebuffer.attach(GL_COLOR_ATTACHMENT0, texture).requireComplete("colour readback");
  const ColorImage image = readSrgb8Color(framebuffer, texture.width(), texture.height());
  std::vector<std::uint8_t> codes(image.rgb.size());
  for (size_t i = 0; i < codes.size(); ++i) codes[i] = linearToSrgb8(image.rgb[i]);
  return codes;
}

DecodedSosFrame yuvFrame(int w, int h, const YuvColour& colour, int seed) {
  DecodedSosFrame frame;
  for (size_t k = 0; k < 4; ++k) {
    std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          rgb[(static_cast<size_t>(y) * w + x) * 3 + c] = static_cast<std::uint8_t>((x * (c + 2) + y * (3 - c) * 5 + seed * 40 + static_cast<int>(k) * 60) % 256);
    DecodedPanorama& p = frame.panoramas[k];
    p.color.width = w, p.color.height = h, p.color.colour = colour;
    rgb8ToYuv420(rgb, w, h, colour, p.color.planes);
    p.depthWidth = w, p.depthHeight = h;
    p.depth.assign(static_cast<size_t>(w) * h, static_cast<std::uint16_t>(1000 + seed));
    DepthImage depth(w, h);
    for (float& d : depth.values) d = decodeInverseU16(static_cast<std::uint16_t>(1000 + seed), DepthEncoding::inverseU16(0.3, INFINITY));
    p.tiles = buildTileGrids(depth);
  }
  frame.frame = seed;
  return frame;
}

TEST(SequenceUpload, YuvPlanesBecomeTheColourCoreConvertsThemTo) {
  // The shader and core's yuv420ToRgb share one affine map and the same bilinear chroma taps; what remains is float32
  // against double and the GPU's sRGB encode, so codes agree within one (measured: at most 1).
  const int w = 67, h = 35;  // odd: the last chroma column and row stand for one luma pixel
  GpuSosDataset dataset(SosParams{}, DatasetSizes{w, h, w, h}, DepthEncoding::inverseU16(0.3, INFINITY), ColorLevels::Base);
  SequenceUpload upload(dataset);
  int seed = 0;
  for (YuvMatrix matrix : {YuvMatrix::Bt601, YuvMatrix::Bt709, YuvMatrix::Bt2020})
    for (YuvRange range : {YuvRange::Limited, YuvRange::Full})
      for (ChromaSiting siting : {ChromaSiting::Left, ChromaSiting::Center, ChromaSiting::TopLeft}) {
        const YuvColour colour{matrix, range, siting};
        const DecodedSosFrame frame = yuvFrame(w, h, colour, seed++);
        upload.upload(frame);
        for (int k = 0; k < 4; ++k) {
          const std::vector<std::uint8_t> gpu = textureCodes(dataset.panorama(k).color);
          const ColorImage cpu = colorImageOf(frame.panoramas[static_cast<size_t>(k)].color);
          int worst = 0;
          for (size_t i = 0; i < cpu.rgb.size(); ++i)
            worst = std::max(worst, std::abs(int(gpu[i]) - int(linearToSrgb8(cpu.rgb[i]))));
          EXPECT_LE(worst, 1) << yuvColourText(colour) << ", panorama " << k;
        }
      }
}

TEST(SequenceUpload, NeverWritesTheTextureSetBeingDrawn) {
  const int w = 64, h = 32;
  GpuSosDataset dataset(SosParams{}, DatasetSizes{w, h, w, h}, DepthEncoding::inverseU16(0.3, INFINITY), ColorLevels::Base);
  SequenceUpload upload(dataset);
  std::set<GLuint> names;
  for (int frame = 0; frame < 6; ++frame) {
    std::array<GLuint, 8> drawn;
    for (int k = 0; k < 4; ++k) {
      drawn[2 * static_cast<size_t>(k)] = dataset.panorama(k).color.id();
      drawn[2 * static_cast<size_t>(k) + 1] = dataset.panorama(k).depth.id();
    }
    upload.frameDrawn();  // a displayed frame read the current set
    upload.upload(yuvFrame(w, h, YuvColour{}, frame));
    for (GLuint written : upload.lastWritten()) {
      EXPECT_EQ(std::count(drawn.begin(), drawn.end(), written), 0) << "frame " << frame << " wrote texture " << written << ", which was being drawn";
      names.insert(written);
    }
    for (int k = 0; k < 4; ++k) EXPECT_EQ(dataset.panorama(k).color.id(), upload.lastWritten()[2 * static_cast<size_t>(k)]);
    EXPECT_EQ(dataset.panorama(0).tiles[0].tiles[0].nearest, decodeInverseU16(static_cast<std::uint16_t>(1000 + frame), DepthEncoding::inverseU16(0.3, INFINITY)));
  }
  EXPECT_EQ(names.size(), 16u);  // two sets of eight textures, reused: nothing allocated per frame
}

TEST(SequencePlayer, AFrameOfADecodedSequenceRendersAsItsStill) {
  test::ScratchFolder scratch;
  std::vector<SosDataset> frames;
  for (const char* scene : {"study", "room"})
    frames.push_back(traceSos(makeBuiltinScene(scene), SosParams{}, test::kTestPanoramaWidth, test::kTestPanoramaWidth / 2, test::traceOptions(1)));
  writeImageSequence(scratch.path() / "images", frames);
  SequenceEncodeOptions lossless;
  lossless.colorCrf = 0;  // x264 lossless: the 4:2:0 planes exactly as encoded
  encodeSequence(scratch.path() / "images", scratch.path() / "video", lossless);

  const EyeCamera eye = test::testEye(Pose{{0.05, 0.02, -0.03}, glm::angleAxis(0.4, glm::dvec3(0, 1, 0))});
  const RenderSettings settings;
  for (std::int64_t k : {0, 1}) {
    const SosDataset still = readSosDataset(scratch.path() / "images", nullptr, k);
    const GpuSosDataset gpu(still);
    SosRenderer reference(gpu, settings);
    reference.renderEye(eye, settings);
    const ColorImage expected = reference.readColor();
    for (const char* kind : {"images", "video"}) {
      SequencePlayer player(scratch.path() / kind, settings, PlaybackOptions{});
      ColorImage played;
      const PlaybackFrame shown = player.step(k * 1'000'000'000 / 30 + 1, [&](SosRenderer& r) {
        r.renderEye(eye, settings);
        played = r.readColor();
      });
      EXPECT_EQ(shown.index, k);
      // Image frames: the same sRGB codes and depth codes of the same encoding (the still's GPU copy re-encodes
      // depth over its own near plane: sub-millimetre moves at silhouettes). Video: 4:2:0 chroma on top.
      const double bound = std::string(kind) == "images" ? 45.0 : 33.0;
      const double measured = psnr(played, expected);
      EXPECT_GT(measured, bound) << kind << " frame " << k;
      std::printf("%s frame %lld against its still: %.2f dB\n", kind, static_cast<long long>(k), measured);
    }
  }
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SOSVR_TEST_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SOSVR_TEST_ASAN 1
#endif

// Bytes the process holds on its heap: the player's buffers, FFmpeg's frames and llvmpipe's textures and pixel
// buffers are all allocated there. Not resident memory: under qemu (the arm64 suite) that counts the emulator's
// growing translation cache, and under AddressSanitizer its quarantine of freed blocks.
std::size_t liveHeapBytes() {
#ifdef SOSVR_TEST_ASAN
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 heap = mallinfo2();
  return heap.uordblks + heap.hblkhd;
#endif
}

TEST(SequencePlayer, MemoryStaysFlatOverAThousandFrameLoop) {
  test::ScratchFolder scratch;
  std::vector<SosDataset> frames;
  for (const char* scene : {"study", "room", "corridor"}) frames.push_back(traceSos(makeBuiltinScene(scene), SosParams{}, 128, 64, test::traceOptions(1)));
  writeImageSequence(scratch.path() / "images", frames);
  encodeSequence(scratch.path() / "images", scratch.path() / "video", SequenceEncodeOptions{});
  RenderSettings settings;
  settings.eyeScale = 1.0;
  SequencePlayer player(scratch.path() / "video", settings, PlaybackOptions{});
  const EyeCamera eye = test::testEye(Pose{}, 32);
  std::size_t warm = 0;
  for (int f = 0; f < 1000; ++f) {
    // Display at the content's 30 Hz: every display frame uploads a new content frame, looping every three. Every
    // 25th is also rendered from the streamed set (rendering all of them tripled the test's time, 190 s under qemu).
    player.step((std::int64_t{f} * 1'000'000'000 + 29) / 30, [&](SosRenderer& r) {
      if (f % 25 == 0) r.renderEye(eye, settings);
    });
    if (f == 100) warm = liveHeapBytes();
  }
  EXPECT_EQ(player.counts().contentFramesShown, 1000);
  EXPECT_EQ(player.counts().held + player.counts().dropped, 0);
  const double grownMb = (static_cast<double>(liveHeapBytes()) - static_cast<double>(warm)) / 1048576.0;
  // The heap is flat to 0.02 MB here: 1 MB is a leak of 1.2 kB per upload, or 28 kB per render.
  EXPECT_LT(grownMb, 1.0) << "the heap grew " << grownMb << " MB over 900 frames after warm-up";
  std::printf("heap after warm-up: %+.2f MB over 900 frames\n", grownMb);
}

}  // namespace
}  // namespace sosvr::gles
