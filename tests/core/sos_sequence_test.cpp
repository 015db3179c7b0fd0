// SOS sequences on disk: frame patterns, sos.json's "sequence" (parsed, validated, written back), and a frame of an
// image-pattern sequence read as the still dataset it is, with one-line errors for a frame that is not there.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "error_of.hpp"
#include "sosvr/core/data/frame_pattern.hpp"
#include "sosvr/core/data/sos_manifest.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr {
namespace {

using test::errorOf;

namespace fs = std::filesystem;

std::span<const std::byte> bytesOf(const std::string& s) { return std::as_bytes(std::span(s.data(), s.size())); }

// A manifest with the given "sequence" value; colour files are the panorama's name and `colorSuffix`, depth files
// top_left_depth_%05d.exr and so on.
std::string manifestWith(const std::string& sequence, const std::string& colorSuffix = "_%05d.png") {
  std::string panoramas;
  for (const char* name : {"top_left", "top_right", "bottom_left", "bottom_right"}) {
    if (!panoramas.empty()) panoramas += ",";
    panoramas += "\"";
    panoramas += name;
    panoramas += "\": {\"color\": \"";
    panoramas += name;
    panoramas += colorSuffix;
    panoramas += "\", \"depth\": \"";
    panoramas += name;
    panoramas += "_depth_%05d.exr\"}";
  }
  std::string out = R"({"format": "sos", "version": 1, "radius": 0.2, "half_height": 0.1, "depth_encoding": {"type": "distance"},
             "panoramas": {)";
  out += panoramas;
  out += "}, \"sequence\": ";
  out += sequence;
  out += "}";
  return out;
}

TEST(FramePattern, ExpandsOnePlaceholderAndRefusesOthers) {
  EXPECT_EQ(framePatternName("top_left_%05d.png", 7), "top_left_00007.png");
  EXPECT_EQ(framePatternName("f%d.exr", 123456), "f123456.exr");
  EXPECT_EQ(framePatternName("100%%_%03d.png", 12345), "100%_12345.png");  // wider than the padding: all digits
  EXPECT_NE(errorOf([] { validateFramePattern("top_left.png"); }).find("needs exactly one frame number"), std::string::npos);
  EXPECT_NE(errorOf([] { validateFramePattern("%04d_%04d.png"); }).find("not 2"), std::string::npos);
  for (const char* bad : {"%s.png", "%5d.png", "%010d.png", "%0d.png", "50%.png", "%"}) {
    std::string quoted = "'";
    quoted += bad;
    quoted += "'";
    EXPECT_NE(errorOf([&] { validateFramePattern(bad); }).find(quoted), std::string::npos) << bad;
  }
  EXPECT_NE(errorOf([] { framePatternName("%d.png", -1); }).find("negative"), std::string::npos);
}

TEST(SosSequence, TheManifestReadsValidatesAndWritesTheSequence) {
  const SosManifest m = parseSosManifest(bytesOf(manifestWith(R"({"fps": "30000/1001", "frames": 300, "first": 1})")), "seq/sos.json");
  ASSERT_TRUE(m.sequence);
  EXPECT_EQ(m.sequence->rate.numerator, 30000);
  EXPECT_EQ(m.sequence->rate.denominator, 1001);
  EXPECT_EQ(m.sequence->frames, 300);
  EXPECT_EQ(m.sequence->firstNumber, 1);
  EXPECT_EQ(m.filesOf(2, 0).color, "bottom_left_00001.png");
  EXPECT_EQ(m.filesOf(2, 299).depth, "bottom_left_depth_00300.exr");
  EXPECT_NE(errorOf([&] { m.filesOf(0, 300); }).find("frame 300 is outside the sequence's 300 frames (0 to 299)"), std::string::npos);
  const SosManifest back = parseSosManifest(bytesOf(serializeSosManifest(m)), "back");
  ASSERT_TRUE(back.sequence);
  EXPECT_EQ(frameRateText(back.sequence->rate), "30000/1001");
  EXPECT_EQ(back.sequence->frames, 300);
  EXPECT_EQ(back.sequence->firstNumber, 1);
  EXPECT_EQ(back.panoramas[3].color, "bottom_right_%05d.png");
  // A whole-number rate, and "first" left out.
  const SosManifest thirty = parseSosManifest(bytesOf(manifestWith(R"({"fps": 30, "frames": 2})")), "s");
  EXPECT_EQ(thirty.sequence->rate.numerator, 30);
  EXPECT_EQ(thirty.sequence->firstNumber, 0);
  // A still has frame 0 only.
  SosManifest plain = m;
  plain.sequence.reset();
  const SosManifest still = parseSosManifest(bytesOf(serializeSosManifest(plain)), "still");
  EXPECT_FALSE(still.sequence);
  EXPECT_NE(errorOf([&] { still.filesOf(0, 1); }).find("frame 1 of a still dataset"), std::string::npos);
  // A moving scene: frame k shows the scene k/fps seconds into its motion; a still scene, or a still, stays at 0 s.
  EXPECT_EQ(m.sceneSeconds(15), 0.0);
  SosManifest moving = m;
  moving.scene = "room";
  moving.sequence->sceneMoves = true;
  const SosManifest movingBack = parseSosManifest(bytesOf(serializeSosManifest(moving)), "moving");
  EXPECT_TRUE(movingBack.sequence->sceneMoves);
  EXPECT_DOUBLE_EQ(movingBack.sceneSeconds(15), 15.0 * 1001.0 / 30000.0);
  EXPECT_FALSE(back.sequence->sceneMoves);
}

// The sequence writer's files read back frame by frame, in the names docs/sequences.md gives.
TEST(SosSequence, WrittenFramesReadBackAsTheSequence) {
  test::ScratchFolder scratch;
  const std::vector<SosDataset> frames = test::writeSyntheticSequence(scratch.path(), 2, 16, 8, 20, parseFrameRate("25"));
  EXPECT_TRUE(fs::exists(scratch.path() / "bottom_right_depth_00001.png"));
  for (int k = 0; k < 2; ++k) {
    const SosDataset read = readSosDataset(scratch.path(), nullptr, k);
    EXPECT_EQ(read.manifest.panoramas[0].color, "top_left_%05d.png");
    for (size_t i = 0; i < 4; ++i) {
      const auto& depth = read.panoramas[i].depth.values;
      for (size_t t = 0; t < depth.size(); ++t) {
        const float want = decodeInverseU16(encodeInverseU16(frames[k].panoramas[i].depth.values[t], read.manifest.depthEncoding), read.manifest.depthEncoding);
        ASSERT_EQ(depth[t], want) << "frame " << k << " panorama " << i << " texel " << t;
      }
    }
  }
  // A manifest that would not read back is refused before it is written.
  SosManifest noScene = frames[0].manifest;
  noScene.scene.clear();
  EXPECT_NE(errorOf([&] { writeSosSequenceManifest(scratch.path() / "x", noScene, SequenceInfo{parseFrameRate("25"), 2, 0, true}); })
                .find("\"scene_moves\" needs the \"scene\""),
            std::string::npos);
}

TEST(SosSequence, BadSequenceFieldsAreNamedByFileAndField) {
  const std::pair<std::string, std::string> cases[] = {
      {"[]", "s/sos.json: \"sequence\" must be an object"},
      {R"({"frames": 3})", "s/sos.json: sequence: missing \"fps\""},
      {R"({"fps": 0, "frames": 3})", "frame rate '0'"},
      {R"({"fps": 29.97, "frames": 3})", "\"fps\" must be a whole number or a string"},
      {R"({"fps": "30/0", "frames": 3})", "frame rate '30/0'"},
      {R"({"fps": 30})", "s/sos.json: sequence: missing \"frames\""},
      {R"({"fps": 30, "frames": 0})", "\"frames\" must be a whole number from 1 to 10000000"},
      {R"({"fps": 30, "frames": -2})", "\"frames\" must be a whole number"},
      {R"({"fps": 30, "frames": 3, "first": -1})", "\"first\" must be a whole number from 0"},
      {R"({"fps": 30, "frames": 3, "scene_moves": 1})", "s/sos.json: sequence: \"scene_moves\" must be true or false"},
      {R"({"fps": 30, "frames": 3, "scene_moves": true})", "s/sos.json: sequence: \"scene_moves\" needs the \"scene\" that moves"},
  };
  for (const auto& c : cases) {
    const std::string error = errorOf([&] { parseSosManifest(bytesOf(manifestWith(c.first)), "s/sos.json"); });
    EXPECT_NE(error.find(c.second), std::string::npos) << c.first << ": " << error;
  }
  // A file without any '%' names a video stream (read through FFmpeg, checked when read); one with a '%' must be
  // a valid pattern.
  const SosManifest video = parseSosManifest(bytesOf(manifestWith(R"({"fps": 30, "frames": 3})", ".png")), "s/sos.json");
  EXPECT_TRUE(isVideoStreamName(video.panoramas[0].color));
  EXPECT_EQ(video.filesOf(0, 2).color, video.panoramas[0].color);
  const std::string twoNumbers =
      errorOf([] { parseSosManifest(bytesOf(manifestWith(R"({"fps": 30, "frames": 3})", "_%d_%d.png")), "s/sos.json"); });
  EXPECT_NE(twoNumbers.find("s/sos.json: sequence: top_left color: frame pattern 'top_left_%d_%d.png' needs exactly one frame number"),
            std::string::npos)
      << twoNumbers;
  // Video depth carries inverse_u16 codes: a sequence with distance depth cannot name a depth stream.
  std::string distanceVideo = manifestWith(R"({"fps": 30, "frames": 3})");
  for (size_t at = distanceVideo.find("_depth_%05d.exr"); at != std::string::npos; at = distanceVideo.find("_depth_%05d.exr"))
    distanceVideo.replace(at, std::string("_depth_%05d.exr").size(), "_depth.mkv");
  EXPECT_NE(errorOf([&] { parseSosManifest(bytesOf(distanceVideo), "s/sos.json"); })
                .find("s/sos.json: sequence: top_left depth: video depth 'top_left_depth.mkv' carries inverse_u16 codes"),
            std::string::npos);
}

// Three frames written as stills, renamed into patterns: reading frame k of the sequence gives still k's images.
TEST(SosSequence, AFrameOfAnImageSequenceIsThatFramesStill) {
  test::ScratchFolder scratch;
  const fs::path seq = scratch.path() / "seq";
  fs::create_directories(seq);
  std::vector<SosDataset> stills;
  for (int k = 0; k < 3; ++k) {
    stills.push_back(test::syntheticDataset(16, 8, 1, 10 + k));
    const fs::path still = scratch.path() / ("still" + std::to_string(k));
    writeSosDataset(still, stills.back());
    stills.back() = readSosDataset(still);  // as stored (8-bit colour)
    for (const char* name : {"top_left", "top_right", "bottom_left", "bottom_right"}) {
      fs::rename(still / (std::string(name) + ".png"), seq / framePatternName(std::string(name) + "_%03d.png", 10 + k));
      fs::rename(still / (std::string(name) + "_depth.exr"), seq / framePatternName(std::string(name) + "_depth_%03d.exr", 10 + k));
    }
  }
  SosManifest manifest = stills[0].manifest;
  for (size_t i = 0; i < 4; ++i) {
    manifest.panoramas[i].color = std::string(panoramaName(kPanoramas[i])) + "_%03d.png";
    manifest.panoramas[i].depth = std::string(panoramaName(kPanoramas[i])) + "_depth_%03d.exr";
  }
  manifest.sequence = SequenceInfo{parseFrameRate("24"), 3, 10};
  test::writeText(seq / "sos.json", serializeSosManifest(manifest));
  for (int k = 0; k < 3; ++k) {
    const SosDataset frame = readSosDataset(seq, nullptr, k);
    EXPECT_EQ(frame.frame, k);
    for (size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(frame.panoramas[i].color.rgb, stills[static_cast<size_t>(k)].panoramas[i].color.rgb) << k;
      EXPECT_EQ(frame.panoramas[i].depth.values, stills[static_cast<size_t>(k)].panoramas[i].depth.values) << k;
    }
  }
  EXPECT_NE(errorOf([&] { readSosDataset(seq, nullptr, 3); }).find("sos.json: frame 3 is outside the sequence's 3 frames"),
            std::string::npos);
  // A frame's file missing: the error names it.
  fs::remove(seq / "top_right_depth_011.exr");
  EXPECT_NE(errorOf([&] { readSosDataset(seq, nullptr, 1); }).find("top_right_depth_011.exr"), std::string::npos);
  EXPECT_NO_THROW(readSosDataset(seq, nullptr, 2));
  // A frame written back is a still.
  const fs::path written = scratch.path() / "written";
  writeSosDataset(written, readSosDataset(seq, nullptr, 2));
  const SosDataset again = readSosDataset(written);
  EXPECT_FALSE(again.manifest.sequence);
  EXPECT_EQ(again.panoramas[0].color.rgb, stills[2].panoramas[0].color.rgb);
}

}  // namespace
}  // namespace sosvr
