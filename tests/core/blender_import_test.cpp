// The Blender import without Blender: the manifest parser, Cycles' Z conversions and the multilayer EXR channel
// reader, on constructed inputs. (tests/blender/ checks the same code against real Cycles renders.)
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/dataset_test_util.hpp"
#include "scratch_folder.hpp"
#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/data/blender_sequence.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"

namespace sosvr {
namespace {

std::span<const std::byte> bytesOf(const std::string& s) { return {reinterpret_cast<const std::byte*>(s.data()), s.size()}; }

const std::string kManifest = R"({
  "format": "blender_sos", "version": 1, "blender": "3.4.1",
  "radius": 0.2, "half_height": 0.1, "radius_profile": "pole_merge", "pole_merge_deg": [60, 75],
  "depth": "distance_from_ring_centre", "background_depth": 1e10, "size": [512, 256], "view_layer": "ViewLayer",
  "panoramas": {
    "top_left": {"color": "top_L.exr", "depth": "top_depth_L.exr"},
    "top_right": {"color": "top_R.exr", "depth": "top_depth_R.exr"},
    "bottom_left": {"color": "bottom_L.exr", "depth": "bottom_depth_L.exr"},
    "bottom_right": {"color": "bottom_R.exr", "depth": "bottom_depth_R.exr"}},
  "views": {"width": 96, "height": 80, "fov_deg": [-40, 50, 35, -45], "depth": "camera_z",
    "poses": [{"name": "a", "position": [0.1, 0, 0], "orientation_xyzw": [0, 0, 0, 1],
               "color": "views/a.exr", "depth": "views/a_depth.exr"}]}
})";

// The message a parser throws for `json` ("no error" when it parses).
template <class Parse>
std::string errorOfParse(Parse parse, const std::string& json, const std::string& source) {
  try {
    parse(bytesOf(json), source);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string errorOf(const std::string& json) { return errorOfParse(parseBlenderRender, json, "r/blender_sos.json"); }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(BlenderManifest, ParsesWhatRenderSosWrites) {
  const BlenderRender r = parseBlenderRender(bytesOf(kManifest), "blender_sos.json");
  EXPECT_EQ(r.params.profile, RadiusProfile::PoleMerge);
  EXPECT_DOUBLE_EQ(r.params.poleMergeTo, 75.0 * M_PI / 180.0);
  EXPECT_EQ(r.width, 512);
  EXPECT_EQ(r.panoramas[2].depth, "bottom_depth_L.exr");  // kPanoramas order: bottom_left third
  EXPECT_EQ(r.viewLayer, "ViewLayer");
  ASSERT_EQ(r.views.views.size(), 1u);
  EXPECT_EQ(r.views.views[0].name, "a");
  EXPECT_DOUBLE_EQ(r.views.views[0].pose.position.x, 0.1);
  EXPECT_DOUBLE_EQ(r.views.camera.fov.angleLeft, -40.0 * M_PI / 180.0);
  EXPECT_EQ(r.viewFiles[0].depth, "views/a_depth.exr");
}

TEST(BlenderManifest, EachProblemIsOneLineNamingTheFileAndField) {
  const std::string src = "r/blender_sos.json";
  EXPECT_EQ(errorOf("{"), src + ":1: invalid JSON (syntax error while parsing object key - unexpected end of input; expected string literal)");
  EXPECT_EQ(errorOf(replaced(kManifest, "\"blender_sos\"", "\"sos\"")), src + ": \"format\" must be \"blender_sos\"");
  EXPECT_EQ(errorOf(replaced(kManifest, "\"version\": 1", "\"version\": 2")), src + ": unsupported version 2 (this sosvr reads version 1)");
  EXPECT_EQ(errorOf(replaced(kManifest, "\"pole_merge\", \"pole", "\"cosine\", \"pole")),
            src + ": \"radius_profile\" must be \"constant\" or \"pole_merge\" (what Cycles renders), not \"cosine\"");
  EXPECT_EQ(errorOf(replaced(kManifest, "\"distance_from_ring_centre\"", "\"planar\"")),
            src + ": \"depth\" is \"planar\"; this sosvr reads \"distance_from_ring_centre\"");
  EXPECT_EQ(errorOf(replaced(kManifest, "\"view_layer\": \"ViewLayer\",", "")), src + ": missing \"view_layer\"");
  EXPECT_EQ(errorOf(replaced(kManifest, "[512, 256]", "[512.5, 256]")),
            src + ": size: a size must be a whole number of pixels in 1..16384");
  EXPECT_EQ(errorOf(replaced(kManifest, "\"top_L.exr\"", "\"../top_L.exr\"")),
            src + ": top_left: \"color\" must be a file name inside the dataset folder, not '../top_L.exr'");
  EXPECT_EQ(errorOf(replaced(kManifest, "[60, 75]", "[75, 60]")).rfind(src + ": ", 0), 0u);
  EXPECT_EQ(errorOf(replaced(kManifest, "\"background_depth\": 1e10", "\"background_depth\": -1")),
            src + ": \"background_depth\" must be a finite distance > 0");
  EXPECT_EQ(errorOf(replaced(kManifest, "[0, 0, 0, 1]", "[0, 0, 0, 3]")).rfind(src + ": views: poses[0]: ", 0), 0u);
  EXPECT_EQ(errorOf(replaced(kManifest, "\"name\": \"a\"", "\"name\": \"../a\"")),
            src + ": views: poses[0]: name '../a' is not a plain file name");
  EXPECT_EQ(errorOf(replaced(kManifest, "[-40, 50, 35, -45]", "[50, -40, 35, -45]")).rfind(src + ": views: \"fov_deg\": ", 0), 0u);
  EXPECT_EQ(errorOf(replaced(kManifest, "\"camera_z\"", "\"distance\"")),
            src + ": views: \"depth\" is \"distance\"; this sosvr reads \"camera_z\"");
}

TEST(CyclesDepth, PanoramaZFromTheRingCentreBecomesDistanceFromTheRayOrigin) {
  SosParams params;
  params.profile = RadiusProfile::PoleMerge;  // r(φ) varies by row, 0 at the poles
  const int w = 64, h = 32;
  const PanoramaGrid grid{w, h};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> distance(0.05, 50.0);
  DepthImage z(w, h), expected(w, h);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const double d = distance(random), r = params.rayOriginRadius(grid.elevation(row + 0.5));
      expected.set(col, row, static_cast<float>(d));
      z.set(col, row, static_cast<float>(std::sqrt(d * d + r * r)));  // |P − C|, since A − C ⟂ r̂
    }
  z.set(3, 5, 1e10f);  // Cycles' background
  size_t clamped = 0;
  const DepthImage d = panoramaDistanceFromCycles(z, params, 1e10, &clamped);
  EXPECT_EQ(clamped, 0u);
  EXPECT_TRUE(std::isinf(d.at(3, 5)));
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col)
      if (!(col == 3 && row == 5)) {  // float32 Z: a few ulps of Z, relative to d (worst near d = 0.05 m, r = 0.2 m)
        EXPECT_NEAR(d.at(col, row), expected.at(col, row), 1e-5 * (1.0 + 0.2 / expected.at(col, row)) * expected.at(col, row));
      }
}

TEST(CyclesDepth, ZInsideTheRingIsClampedAndCounted) {
  SosParams params;
  params.profile = RadiusProfile::Constant;
  DepthImage z(4, 2);
  for (float& v : z.values) v = 0.1f;  // closer to C than the ring radius 0.2: no ray of ours reaches it
  size_t clamped = 0;
  const DepthImage d = panoramaDistanceFromCycles(z, params, 1e10, &clamped);
  EXPECT_EQ(clamped, 8u);
  for (float v : d.values) EXPECT_EQ(v, kMinImportedDistance);
}

TEST(CyclesDepth, PerspectiveZAlongTheAxisBecomesEuclideanDistance) {
  GroundTruthCamera camera;
  camera.width = 40, camera.height = 30;
  camera.fov = {-0.7, 0.9, 0.6, -0.8};  // asymmetric, non-square pixels
  const EyeCamera eye{Pose{}, camera.fov, camera.width, camera.height};
  DepthImage z(camera.width, camera.height);
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) z.set(u, v, static_cast<float>(2.0 * -eye.localRay(u + 0.5, v + 0.5).z));
  z.set(0, 0, 1e10f);
  const DepthImage d = viewDistanceFromCycles(z, camera, 1e10);
  EXPECT_TRUE(std::isinf(d.at(0, 0)));
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u)
      if (u || v) {
        EXPECT_NEAR(d.at(u, v), 2.0, 1e-6);  // every pixel of a sphere of radius 2 around the eye
      }
}

TEST(ImageChannels, NamedChannelsOfAMultilayerExrInTheOrderAsked) {
  test::ScratchFolder scratch;
  const auto path = scratch.path() / "layers.exr";
  OIIO::ImageSpec spec(3, 2, 5, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B", "ViewLayer.Combined.A", "ViewLayer.Depth.Z"};
  std::vector<float> pixels(3 * 2 * 5);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<float>(i);
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close());
  const auto bytes = readFileBytes(path);
  const auto names = readImageChannelNames(bytes, "layers.exr");
  EXPECT_EQ(names.size(), 5u);
  const DecodedImage z = decodeImageChannels(bytes, "layers.exr", {"ViewLayer.Depth.Z", "ViewLayer.Combined.R"});
  ASSERT_EQ(z.channels, 2);
  for (size_t p = 0; p < 6; ++p) {
    EXPECT_EQ(z.samples[p * 2], pixels[p * 5 + 4]);  // written as Z: wherever OpenEXR lists it, it reads back as Z
    EXPECT_EQ(z.samples[p * 2 + 1], pixels[p * 5 + 0]);
  }
  try {
    decodeImageChannels(bytes, "layers.exr", {"Scene.Depth.Z"});
    FAIL() << "a missing channel must be an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "layers.exr: no channel 'Scene.Depth.Z'");
  }
  EXPECT_THROW(decodeImage(bytes, "layers.exr"), Error);  // five channels: not a plain colour or depth image
}

const std::string kSequence = R"({
  "format": "blender_sos_sequence", "version": 1, "blender": "3.4.1", "fps": "30000/1001",
  "frame_start": 7, "frame_end": 9, "frames": ["frames/00000", "frames/00001", "frames/00002"]
})";

std::string sequenceErrorOf(const std::string& json) { return errorOfParse(parseBlenderSequence, json, "r/blender_sequence.json"); }

TEST(BlenderSequence, ParsesWhatRenderSosWritesForAnAnimation) {
  const BlenderSequence s = parseBlenderSequence(bytesOf(kSequence), "blender_sequence.json");
  EXPECT_EQ(s.rate.numerator, 30000);
  EXPECT_EQ(s.rate.denominator, 1001);
  EXPECT_EQ(s.frameStart, 7);
  EXPECT_EQ(s.frameEnd, 9);
  EXPECT_EQ(s.frames, (std::vector<std::string>{"frames/00000", "frames/00001", "frames/00002"}));
  EXPECT_EQ(s.blenderVersion, "3.4.1");
}

TEST(BlenderSequence, EachProblemIsOneLineNamingTheFileAndField) {
  const std::string src = "r/blender_sequence.json";
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"blender_sos_sequence\"", "\"blender_sos\"")),
            src + ": \"format\" must be \"blender_sos_sequence\"");
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"version\": 1", "\"version\": 2")),
            src + ": unsupported version 2 (this sosvr reads version 1)");
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"30000/1001\"", "\"0\"")).rfind(src + ": \"fps\": frame rate '0'", 0), 0u);
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"frame_end\": 9", "\"frame_end\": 6")),
            src + ": \"frame_end\" 6 must be at or after \"frame_start\" 7 (at most 10000000 frames)");
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"frame_start\": 7", "\"frame_start\": 7.5")),
            src + ": \"frame_start\" must be a whole frame number");
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, ", \"frames/00002\"", "")),
            src + ": \"frames\" must be an array of 3 folders (frame 7 to 9)");
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"frames/00001\"", "\"../elsewhere\"")),
            src + ": frames[1]: \"folder\" must be a file name inside the dataset folder, not '../elsewhere'");
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"frames/00001\"", "17")).rfind(src + ": frames[1]: ", 0), 0u);
  EXPECT_EQ(sequenceErrorOf(replaced(kSequence, "\"fps\": \"30000/1001\",", "")), src + ": missing \"fps\"");
}

// A still render's folder has no blender_sequence.json: import-blender then reads it as one SOS.
TEST(BlenderSequence, AStillRenderIsNotASequence) {
  test::ScratchFolder folder;
  EXPECT_FALSE(readBlenderSequence(folder.path()));
  std::ofstream(folder.path() / "blender_sequence.json") << kSequence;
  const auto s = readBlenderSequence(folder.path());
  ASSERT_TRUE(s);
  EXPECT_EQ(s->frames.size(), 3u);
}

}  // namespace
}  // namespace sosvr
