// Video streams through FFmpeg: lossless depth bit for bit, colour planes exact at x264's lossless setting and within
// a stated bound when lossy, the stream's colour tags honoured, seeking frame-exact, damage named by file and frame,
// and a sequence's frames the same however many streams decode at a time.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "core/odd_video.hpp"
#include "error_of.hpp"
#include "scratch_folder.hpp"
#include "sosvr/core/playback/sequence_decoder.hpp"
#include "sosvr/core/video/sequence_encoder.hpp"
#include "sosvr/core/video/video_reader.hpp"
#include "sosvr/core/video/video_writer.hpp"
#include "sosvr/core/video/yuv_conversion.hpp"

namespace sosvr {
namespace {

namespace fs = std::filesystem;
using test::errorOf;

VideoFrame depthFrame(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  VideoFrame f;
  f.width = w, f.height = h, f.pixels = VideoPixels::Gray16;
  f.gray.resize(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < f.gray.size(); ++i) f.gray[i] = i % 11 == 0 ? 0 : i % 13 == 0 ? 65535 : static_cast<std::uint16_t>(rng());
  return f;
}

// A smooth colour ramp with a moving edge: what a codec meets in content, not noise.
VideoFrame colourFrame(int w, int h, int k, const YuvColour& colour) {
  std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = (static_cast<size_t>(y) * w + x) * 3;
      const bool inside = (x - 3 * k) % 40 < 20;
      rgb[i] = static_cast<std::uint8_t>(255 * x / (w - 1));
      rgb[i + 1] = static_cast<std::uint8_t>(255 * y / (h - 1));
      rgb[i + 2] = inside ? 200 : 40;
    }
  VideoFrame f;
  f.width = w, f.height = h, f.colour = colour;
  rgb8ToYuv420(rgb, w, h, colour, f.planes);
  return f;
}

std::vector<VideoFrame> writeStream(const fs::path& path, const VideoEncoding& e, int frames, int w, int h) {
  std::vector<VideoFrame> out;
  VideoWriter writer(path, w, h, FrameRate{30000, 1001}, e);
  for (int k = 0; k < frames; ++k) {
    out.push_back(e.pixels == VideoPixels::Gray16 ? depthFrame(w, h, static_cast<unsigned>(k + 1)) : colourFrame(w, h, k, e.colour));
    writer.write(out.back());
  }
  EXPECT_GT(writer.finish(), 0u);
  return out;
}

TEST(YuvConversion, Bt709LimitedCodesOfPrimaries) {
  // ITU-R BT.709's limited-range codes: white 235/128/128, black 16/128/128, red 63/102/240, green 173/42/26.
  const std::vector<std::uint8_t> rgb = {255, 255, 255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 255, 0, 0, 255, 0, 0, 0, 255, 0, 0, 255, 0};
  std::array<std::vector<std::uint8_t>, 3> planes;
  // One row of 2-pixel blocks: 8 pixels wide, 1 high, so each chroma sample is one colour's.
  rgb8ToYuv420(rgb, 8, 1, YuvColour{}, planes);
  EXPECT_EQ(planes[0], (std::vector<std::uint8_t>{235, 235, 16, 16, 63, 63, 173, 173}));
  EXPECT_EQ(planes[1], (std::vector<std::uint8_t>{128, 128, 102, 42}));
  EXPECT_EQ(planes[2], (std::vector<std::uint8_t>{128, 128, 240, 26}));
}

TEST(YuvConversion, MatricesInvertEachOtherForEveryTag) {
  for (YuvMatrix m : {YuvMatrix::Bt601, YuvMatrix::Bt709, YuvMatrix::Bt2020})
    for (YuvRange r : {YuvRange::Limited, YuvRange::Full}) {
      const glm::dmat4 product = yuvToRgb({m, r, ChromaSiting::Center}) * rgbToYuv({m, r, ChromaSiting::Center});
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(product[c][k], c == k ? 1.0 : 0.0, 1e-12);
    }
}

TEST(YuvConversion, RoundTripOfSmoothColourIsWithinTwoCodes) {
  // 4:2:0 keeps chroma at half resolution: on a smooth image the round trip loses only rounding (Y' and chroma
  // codes each half a code: under 2 R'G'B' codes after the matrix's gains of up to 1.9).
  for (ChromaSiting siting : {ChromaSiting::Center, ChromaSiting::Left, ChromaSiting::TopLeft}) {
    const int w = 65, h = 33;  // odd: the last chroma column and row cover one luma pixel
    std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          rgb[(static_cast<size_t>(y) * w + x) * 3 + c] = static_cast<std::uint8_t>(40 + (c + 1) * (x + 2 * y) / 3);
    const YuvColour colour{YuvMatrix::Bt709, YuvRange::Limited, ChromaSiting::Center};
    std::array<std::vector<std::uint8_t>, 3> planes;
    rgb8ToYuv420(rgb, w, h, colour, planes);
    YuvColour read = colour;
    read.siting = siting;
    const std::vector<float> back = yuv420ToRgb(planes, w, h, read);
    double worst = 0.0;
    for (size_t i = 0; i < rgb.size(); ++i) worst = std::max(worst, std::fabs(back[i] * 255.0 - rgb[i]));
    EXPECT_LT(worst, siting == ChromaSiting::Center ? 2.0 : 3.0) << yuvColourText(read);
  }
}

TEST(VideoStream, LosslessDepthIsBitExactThroughFfv1) {
  test::ScratchFolder scratch;
  const fs::path file = scratch.path() / "depth.mkv";
  const VideoEncoding e = depthEncoding(16);
  const std::vector<VideoFrame> source = writeStream(file, e, 5, 67, 35);
  VideoReader reader(file);
  EXPECT_EQ(reader.info().pixelFormat, "gray16le");
  EXPECT_EQ(reader.info().codec, "ffv1");
  EXPECT_EQ(reader.info().rate.numerator, 30000);
  EXPECT_EQ(reader.info().rate.denominator, 1001);
  EXPECT_EQ(reader.info().frames, 5);
  VideoFrame f;
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(reader.read(f));
    EXPECT_EQ(f.index, k);
    EXPECT_EQ(f.gray, source[static_cast<size_t>(k)].gray) << "frame " << k;
  }
  EXPECT_FALSE(reader.read(f));
}

TEST(VideoStream, LossyDepthKeepsItsBitsAndInfinity) {
  // HEVC monochrome 12-bit at CRF 0 (QP 0 is not lossless at 12 bits, whose QP scale starts at -24). Away from the
  // step between infinity and the near surface (which rings), codes come back within a few 12-bit steps (16 units
  // of a 16-bit code each); zero (infinity) stays exactly zero a block away from the step.
  test::ScratchFolder scratch;
  const fs::path file = scratch.path() / "depth12.mkv";
  VideoFrame f;
  f.width = 64, f.height = 32, f.pixels = VideoPixels::Gray16;
  f.gray.resize(64 * 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) f.gray[static_cast<size_t>(y) * 64 + x] = x < 16 ? 0 : static_cast<std::uint16_t>(20000 + 300 * x + 100 * y);
  {
    VideoWriter writer(file, 64, 32, FrameRate{30, 1}, depthEncoding(12, 0));
    writer.write(f);
    writer.finish();
  }
  VideoReader reader(file);
  EXPECT_EQ(reader.info().bits, 12);
  VideoFrame back;
  ASSERT_TRUE(reader.read(back));
  int worst = 0;
  double sum = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 24; x < 64; ++x) {
      const size_t i = static_cast<size_t>(y) * 64 + x;
      worst = std::max(worst, std::abs(int(back.gray[i]) - int(f.gray[i])));
      sum += std::abs(int(back.gray[i]) - int(f.gray[i]));
    }
  EXPECT_LE(worst, 8 * 16);             // measured: 7.4 steps
  EXPECT_LE(sum / (32 * 40), 2 * 16.0);  // measured: 1.4 steps
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(back.gray[static_cast<size_t>(y) * 64 + x], 0) << x << "," << y;
}

TEST(VideoStream, DepthCodesScaleBetweenBitDepths) {
  for (int bits : {10, 12, 16}) {
    EXPECT_EQ(depthCodeToBits(0, bits), 0);
    EXPECT_EQ(depthCodeToBits(65535, bits), (1 << bits) - 1);
    for (int code = 0; code < (1 << bits); code += 7) EXPECT_EQ(depthCodeToBits(depthCodeFromBits(static_cast<std::uint16_t>(code), bits), bits), code);
  }
}

TEST(VideoStream, LosslessH264ColourPlanesAreExactAndTagsSurvive) {
  test::ScratchFolder scratch;
  const fs::path file = scratch.path() / "colour.mkv";
  const YuvColour tags{YuvMatrix::Bt601, YuvRange::Limited, ChromaSiting::Center};
  VideoEncoding e = colourEncoding(VideoCodec::H264, 0, 4);
  e.colour = tags;
  const std::vector<VideoFrame> source = writeStream(file, e, 6, 96, 48);
  VideoReader reader(file);
  EXPECT_EQ(reader.info().codec, "h264");
  EXPECT_EQ(reader.info().colour.matrix, YuvMatrix::Bt601);
  EXPECT_EQ(reader.info().colour.range, YuvRange::Limited);
  EXPECT_EQ(reader.info().colour.siting, ChromaSiting::Center);
  VideoFrame f;
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(reader.read(f));
    for (size_t p = 0; p < 3; ++p) EXPECT_EQ(f.planes[p], source[static_cast<size_t>(k)].planes[p]) << "frame " << k << " plane " << p;
  }
}

TEST(VideoStream, LossyColourStaysCloseForEveryCodec) {
  // CRF 18, "visually lossless" for x264: on this ramp the mean absolute Y' error stays under 1.5 codes.
  for (VideoCodec codec : {VideoCodec::H264, VideoCodec::Hevc, VideoCodec::Av1}) {
    test::ScratchFolder scratch;
    const fs::path file = scratch.path() / "colour.mkv";
    const VideoEncoding e = colourEncoding(codec, 18);
    const std::vector<VideoFrame> source = writeStream(file, e, 3, 128, 64);
    VideoReader reader(file);
    VideoFrame f;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(reader.read(f)) << videoCodecName(codec);
      double sum = 0.0;
      for (size_t i = 0; i < f.planes[0].size(); ++i) sum += std::abs(int(f.planes[0][i]) - int(source[static_cast<size_t>(k)].planes[0][i]));
      EXPECT_LT(sum / static_cast<double>(f.planes[0].size()), 1.5) << videoCodecName(codec) << " frame " << k;
    }
    EXPECT_FALSE(reader.read(f));
  }
}

TEST(VideoStream, SeekingLandsOnTheFrameAsked) {
  test::ScratchFolder scratch;
  const fs::path file = scratch.path() / "colour.mkv";
  const VideoEncoding e = colourEncoding(VideoCodec::H264, 0, 4);  // key frames at 0, 4, 8
  const std::vector<VideoFrame> source = writeStream(file, e, 10, 64, 32);
  VideoReader reader(file);
  VideoFrame f;
  for (std::int64_t k : {6, 0, 9, 4, 3}) {
    reader.seek(k);
    ASSERT_TRUE(reader.read(f));
    EXPECT_EQ(f.index, k);
    EXPECT_EQ(f.planes[0], source[static_cast<size_t>(k)].planes[0]) << "frame " << k;
  }
}

TEST(VideoStream, BadFilesAreOneLineNamingFileAndFrame) {
  test::ScratchFolder scratch;
  EXPECT_EQ(errorOf([&] { VideoReader r(scratch.path() / "none.mkv"); }), (scratch.path() / "none.mkv").string() + ": file not found");
  const fs::path text = scratch.path() / "text.mkv";
  std::ofstream(text) << "not a video";
  EXPECT_NE(errorOf([&] { VideoReader r(text); }).find(text.string() + ": not a video file FFmpeg reads"), std::string::npos);

  // A truncated lossless stream: the frames before the damage decode, then an error or the end of the stream.
  const fs::path file = scratch.path() / "depth.mkv";
  const std::vector<VideoFrame> source = writeStream(file, depthEncoding(16), 6, 64, 64);
  fs::resize_file(file, fs::file_size(file) * 2 / 3);
  VideoReader reader(file);
  VideoFrame f;
  int good = 0;
  const std::string error = errorOf([&] {
    while (reader.read(f)) {
      EXPECT_EQ(f.gray, source[static_cast<size_t>(f.index)].gray) << "frame " << f.index;
      ++good;
    }
  });
  EXPECT_GE(good, 2);
  EXPECT_LT(good, 6);
  if (!error.empty()) {
    EXPECT_EQ(error.rfind(file.string() + ": frame ", 0), 0u) << error;
  }

  EXPECT_NE(errorOf([&] { VideoWriter w(scratch.path() / "x.mkv", 8, 8, FrameRate{}, colourEncoding(VideoCodec::Ffv1, 0)); })
                .find("ffv1 is for lossless depth"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { VideoWriter w(scratch.path() / "x.mkv", 8, 8, FrameRate{}, colourEncoding(VideoCodec::H264, 60)); }).find("CRF 60"),
            std::string::npos);
}

// Files sosvr's writer never makes, refused by name: a pixel format it does not read (4:4:4 colour), and timestamps
// off the declared rate's grid (a variable frame rate), the frames before it decoded.
TEST(VideoStream, AnUnreadPixelFormatAndAVariableFrameRateAreNamed) {
  test::ScratchFolder scratch;
  const fs::path full = scratch.path() / "colour444.mkv";
  test::writeOddVideo(full, {"yuv444p", 32, 16, 30, {0, 33, 67}});
  EXPECT_EQ(errorOf([&] { VideoReader r(full); }),
            full.string() + ": pixel format yuv444p is not read (colour: yuv420p or yuvj420p; depth: gray16le, gray12le, gray10le)");

  const fs::path variable = scratch.path() / "variable.mkv";
  test::writeOddVideo(variable, {"gray16le", 32, 16, 30, {0, 33, 67, 117, 133}});  // the fourth frame 1.5 frames late
  VideoReader reader(variable);
  VideoFrame f;
  int good = 0;
  const std::string error = errorOf([&] {
    while (reader.read(f)) ++good;
  });
  EXPECT_EQ(good, 3);
  EXPECT_EQ(error, variable.string() + ": frame 3: timestamp 0.117 s is off the 30 fps grid (a variable frame rate; sosvr needs a constant one)");
}

// The eight streams decoded one at a time, three at a time or one per core: the same planes, codes and tile grids,
// in and out of order (seeking).
TEST(VideoStream, DecodeThreadsChangeNoFrame) {
  test::ScratchFolder scratch;
  const fs::path images = scratch.path() / "images";
  test::writeSyntheticSequence(images, 3, 32, 16, 40);
  encodeSequence(images, scratch.path() / "video", SequenceEncodeOptions{});
  const auto decodeAll = [&](int threads) {
    auto source = openSequenceSource(scratch.path() / "video", threads);
    std::vector<DecodedSosFrame> out(3);
    for (std::int64_t k : {2, 0, 1}) source->decode(k, out[static_cast<size_t>(k)]);
    return out;
  };
  const std::vector<DecodedSosFrame> one = decodeAll(1);
  for (int threads : {3, 0}) {
    const std::vector<DecodedSosFrame> many = decodeAll(threads);
    for (size_t k = 0; k < 3; ++k)
      for (size_t i = 0; i < 4; ++i) {
        const DecodedPanorama &a = one[k].panoramas[i], &b = many[k].panoramas[i];
        EXPECT_EQ(a.color.planes, b.color.planes) << threads << " threads, frame " << k << " panorama " << i;
        EXPECT_EQ(a.depth, b.depth) << threads << " threads, frame " << k << " panorama " << i;
        for (size_t g = 0; g < 3; ++g) {
          ASSERT_EQ(a.tiles[g].tiles.size(), b.tiles[g].tiles.size());
          for (size_t t = 0; t < a.tiles[g].tiles.size(); ++t) {
            EXPECT_EQ(a.tiles[g].tiles[t].nearest, b.tiles[g].tiles[t].nearest);
            EXPECT_EQ(a.tiles[g].tiles[t].farthest, b.tiles[g].tiles[t].farthest);
          }
        }
      }
  }
  for (int bad : {-1, 65})
    EXPECT_NE(errorOf([&] { openSequenceSource(scratch.path() / "video", bad); }).find("decode threads " + std::to_string(bad) + " is not 0"),
              std::string::npos);
}

}  // namespace
}  // namespace sosvr
